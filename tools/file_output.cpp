#include "file_output.h"

#include <pthread.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <set>
#include <thread>

#include "commands.h"
#include "messages.h"

namespace tessera::tools {
namespace fs = std::filesystem;

namespace {

// The temporaries that exist now, for the signal thread.
std::mutex& RegistryMutex() {
    static std::mutex m;
    return m;
}
std::set<std::string>& Registry() {
    static std::set<std::string> r;
    return r;
}
void Register(const std::string& tmp) {
    std::lock_guard<std::mutex> lock(RegistryMutex());
    Registry().insert(tmp);
}
void Unregister(const std::string& tmp) {
    std::lock_guard<std::mutex> lock(RegistryMutex());
    Registry().erase(tmp);
}

std::string Extension(const std::string& path) {
    return fs::path(path).extension().string();
}

// Removes `tmp` and anything a library wrote beside it on its way ("<tmp>.tmp-<pid>...").
void RemoveTemporary(const std::string& tmp) {
    std::remove(tmp.c_str());
    fs::path p(tmp);
    fs::path dir = p.parent_path().empty() ? fs::path(".") : p.parent_path();
    const std::string prefix = p.filename().string() + ".tmp-";
    std::error_code ec;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
        if (it->path().filename().string().rfind(prefix, 0) == 0) fs::remove(it->path(), ec);
}

}  // namespace

void RemoveStaleTemporaries(const std::string& path) {
    fs::path p(path);
    fs::path dir = p.parent_path().empty() ? fs::path(".") : p.parent_path();
    const std::string prefix = p.filename().string() + ".tmp-";
    std::error_code ec;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        if (name.rfind(prefix, 0) != 0) continue;
        size_t digits = name.find_first_not_of("0123456789", prefix.size());
        std::string pidText = name.substr(prefix.size(), digits - prefix.size());
        if (pidText.empty() || pidText.size() > 9) continue;
        pid_t pid = pid_t(std::stol(pidText));
        if (pid == getpid()) continue;
        if (kill(pid, 0) == 0 || errno != ESRCH) continue;  // alive (or not ours to judge)
        std::error_code rmEc;
        fs::remove(it->path(), rmEc);
    }
}

OutputFiles::~OutputFiles() {
    for (const auto& [tmp, path] : staged_) {
        RemoveTemporary(tmp);
        Unregister(tmp);
    }
}

std::string OutputFiles::Stage(const std::string& path) {
    RemoveStaleTemporaries(path);
    std::string tmp = path + ".tmp-" + std::to_string(getpid()) + Extension(path);
    Register(tmp);
    staged_.emplace_back(tmp, path);
    return tmp;
}

void OutputFiles::Commit() {
    // A rename can still fail after this, but not because a temporary or its folder vanished
    // after it was written (the folder removed during a long render): none is renamed then.
    for (const auto& [tmp, path] : staged_) {
        std::error_code ec;
        if (!fs::is_regular_file(tmp, ec))
            throw CommandError(path + ": cannot write: " +
                               (ec ? ec.message() : std::string("temporary file vanished")));
    }
    while (!staged_.empty()) {
        auto [tmp, path] = staged_.front();
        if (std::rename(tmp.c_str(), path.c_str()) != 0)
            throw CommandError(path + ": cannot write: " + std::strerror(errno));
        Unregister(tmp);
        staged_.erase(staged_.begin());
    }
}

void WriteFileAtomically(const std::string& path, const std::string& content,
                         OutputFiles* batch) {
    OutputFiles single;
    OutputFiles& files = batch ? *batch : single;
    std::string tmp = files.Stage(path);
    std::FILE* f = std::fopen(tmp.c_str(), "wb");
    if (!f) throw CommandError(path + ": cannot write: " + std::strerror(errno));
    bool ok = std::fwrite(content.data(), 1, content.size(), f) == content.size();
    ok = (std::fclose(f) == 0) && ok;
    if (!ok) throw CommandError(path + ": cannot write: " + std::strerror(errno));
    if (!batch) single.Commit();
}

void CheckWritable(const std::string& path, const std::string& flag) {
    std::error_code ec;
    fs::path dir = fs::path(path).parent_path();
    if (dir.empty()) dir = ".";
    if (!fs::is_directory(dir, ec))
        throw CommandError(flag + " " + Quote(path) + ": directory " + Quote(dir.string()) +
                           " does not exist");
    if (access(dir.c_str(), W_OK) != 0)
        throw CommandError(flag + " " + Quote(path) + ": directory " + Quote(dir.string()) +
                           " is not writable");
    if (fs::is_directory(path, ec)) throw CommandError(flag + " " + Quote(path) + ": is a directory");
}

void InstallTempFileCleanup() {
    static sigset_t signals;
    sigemptyset(&signals);
    sigaddset(&signals, SIGINT);
    sigaddset(&signals, SIGTERM);
    sigaddset(&signals, SIGHUP);
    if (pthread_sigmask(SIG_BLOCK, &signals, nullptr) != 0) return;
    std::thread([] {
        int sig = 0;
        if (sigwait(&signals, &sig) != 0) return;
        {
            // Not in a signal handler: this thread may lock, allocate and list directories.
            std::lock_guard<std::mutex> lock(RegistryMutex());
            for (const std::string& tmp : Registry()) RemoveTemporary(tmp);
        }
        // End the process by the signal itself, so the caller sees what happened.
        signal(sig, SIG_DFL);
        pthread_sigmask(SIG_UNBLOCK, &signals, nullptr);
        raise(sig);
        _exit(128 + sig);
    }).detach();
}

}  // namespace tessera::tools
