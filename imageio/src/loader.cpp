// The loader side of tessera::imageio: finds the module relative to the running executable
// (never through an absolute build path) and forwards every call to it, but EXR writing,
// which OpenEXR does here (exr_output.h).
#include <dlfcn.h>
#include <unistd.h>

#include <cstring>
#include <mutex>

#include "exr_output.h"
#include "module.h"

namespace tessera::imageio {
namespace internal {
namespace {

const Module*& Linked() {
    static const Module* module = nullptr;
    return module;
}

// The directory of the running executable (symbolic links resolved), "" if unknown.
std::string ExecutableDir() {
    std::string buf(4096, '\0');
    ssize_t n = readlink("/proc/self/exe", buf.data(), buf.size() - 1);
    if (n <= 0) return "";
    buf.resize(size_t(n));
    size_t slash = buf.find_last_of('/');
    return slash == std::string::npos ? std::string() : buf.substr(0, slash);
}

const Module* Check(const Module* module, const std::string& where, std::string* error) {
    if (!module || module->abi != kAbi || std::strcmp(module->version, TESSERA_VERSION) != 0) {
        *error = where + " is from another tessera build (want version " TESSERA_VERSION
                         ", interface " + std::to_string(kAbi) + ")";
        return nullptr;
    }
    return module;
}

// The module file: beside the executable (the build tree), else where `cmake --install` puts
// it relative to the installed executable (TESSERA_IMAGEIO_INSTALL_RELDIR, e.g.
// ../lib/tessera). "" with *error if it is in neither place.
std::string ModulePath(std::string* error) {
    const std::string dir = ExecutableDir();
    if (dir.empty()) {
        *error = "image module " TESSERA_IMAGEIO_MODULE_NAME
                 ": cannot find the executable's directory (/proc/self/exe)";
        return "";
    }
    const std::string candidates[] = {
        dir + "/" TESSERA_IMAGEIO_MODULE_NAME,
        dir + "/" TESSERA_IMAGEIO_INSTALL_RELDIR "/" TESSERA_IMAGEIO_MODULE_NAME};
    for (const std::string& path : candidates)
        if (access(path.c_str(), F_OK) == 0) return path;
    *error = "image module " TESSERA_IMAGEIO_MODULE_NAME " not found (looked in " + dir +
             " and " + dir + "/" TESSERA_IMAGEIO_INSTALL_RELDIR ")";
    return "";
}

const Module* Open(std::string* error) {
    if (Linked()) return Linked();
    const std::string path = ModulePath(error);
    if (path.empty()) return nullptr;
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
        const char* message = dlerror();
        std::string why = message ? message : "cannot be loaded";
        if (why.rfind(path + ": ", 0) == 0) why.erase(0, path.size() + 2);  // dlerror repeats it
        *error = "image module " + path + ": " + why;
        return nullptr;
    }
    using Entry = const Module* (*)();
    auto entry = reinterpret_cast<Entry>(dlsym(handle, TESSERA_IMAGEIO_ENTRY));
    if (!entry) {
        *error = "image module " + path + ": no " TESSERA_IMAGEIO_ENTRY;
        return nullptr;
    }
    return Check(entry(), "image module " + path, error);  // never unloaded
}

// Loaded once per process; a failure is remembered and reported again.
const Module* Get(std::string* error) {
    static std::once_flag once;
    static const Module* module = nullptr;
    static std::string failure;
    std::call_once(once, [] { module = Open(&failure); });
    if (!module && error) *error = failure;
    return module;
}

}  // namespace

bool RegisterLinkedModule(const Module* module) {
    Linked() = module;
    return true;
}

}  // namespace internal

std::unique_ptr<ImageInput> OpenInput(const std::string& path, std::string* error) {
    std::string ignored;
    if (!error) error = &ignored;
    const internal::Module* m = internal::Get(error);
    return m ? m->openInput(path, error) : nullptr;
}

std::unique_ptr<ImageInput> OpenMemoryInput(const unsigned char* data, size_t size,
                                            const std::string& name, std::string* error) {
    std::string ignored;
    if (!error) error = &ignored;
    const internal::Module* m = internal::Get(error);
    return m ? m->openMemoryInput(data, size, name, error) : nullptr;
}

std::unique_ptr<ImageOutput> CreateOutput(const std::string& path, std::string* error) {
    auto fromModule = [path](std::string* why) -> std::unique_ptr<ImageOutput> {
        const internal::Module* m = internal::Get(why);
        return m ? m->createOutput(path, why) : nullptr;
    };
    if (internal::IsExrPath(path)) return internal::CreateExrOutput(fromModule);
    std::string ignored;
    return fromModule(error ? error : &ignored);
}

bool NeedsModuleToWrite(const std::string& path) { return !internal::IsExrPath(path); }

std::unique_ptr<Canvas> CreateCanvas(int width, int height, std::string* error) {
    std::string ignored;
    if (!error) error = &ignored;
    const internal::Module* m = internal::Get(error);
    return m ? m->createCanvas(width, height, error) : nullptr;
}

bool Find(std::string* error) {
    std::string ignored;
    return internal::Linked() || !internal::ModulePath(error ? error : &ignored).empty();
}

bool Load(std::string* error) { return internal::Get(error) != nullptr; }

}  // namespace tessera::imageio
