#pragma once
// libpng's default error handler (which OpenImageIO 2.4 keeps) writes "libpng error: ..." to
// stderr itself; the message also reaches OpenImageIO's geterror(), which the caller reports in
// its one line. While a QuietStderr exists, file descriptor 2 points to /dev/null. Reference
// counted, so nested and concurrent decodes are safe; other threads' stderr output in that
// window is lost (decoding happens while loading, before progress lines).
#include <fcntl.h>
#include <cstdio>
#include <unistd.h>

#include <mutex>

namespace tessera::imageio {

class QuietStderr {
  public:
    QuietStderr() {
        std::lock_guard<std::mutex> lock(Mutex());
        if (Count()++ == 0) {
            std::fflush(stderr);
            SavedFd() = dup(2);
            int null = open("/dev/null", O_WRONLY);
            if (null >= 0) {
                dup2(null, 2);
                close(null);
            }
        }
    }
    ~QuietStderr() {
        std::lock_guard<std::mutex> lock(Mutex());
        if (--Count() == 0 && SavedFd() >= 0) {
            dup2(SavedFd(), 2);
            close(SavedFd());
            SavedFd() = -1;
        }
    }
    QuietStderr(const QuietStderr&) = delete;
    QuietStderr& operator=(const QuietStderr&) = delete;

  private:
    static std::mutex& Mutex() {
        static std::mutex m;
        return m;
    }
    static int& Count() {
        static int c = 0;
        return c;
    }
    static int& SavedFd() {
        static int fd = -1;
        return fd;
    }
};

}  // namespace tessera::imageio
