#pragma once
// The boundary between the loader (linked into every program) and the OpenImageIO code (the
// module tessera-imageio.so, or linked in through tessera::imageio_linked): one table of
// functions. Both sides are built together by the same compiler from this header, so C++
// types cross it; kAbi and the version string catch a module left over from another build.

#include "tessera/imageio/image_io.h"

namespace tessera::imageio::internal {

constexpr int kAbi = 1;

struct Module {
    int abi;
    const char* version;  // TESSERA_VERSION of the build
    std::unique_ptr<ImageInput> (*openInput)(const std::string& path, std::string* error);
    std::unique_ptr<ImageInput> (*openMemoryInput)(const unsigned char* data, size_t size,
                                                   const std::string& name, std::string* error);
    std::unique_ptr<ImageOutput> (*createOutput)(const std::string& path, std::string* error);
    std::unique_ptr<Canvas> (*createCanvas)(int width, int height, std::string* error);
};

// The module's only exported symbol.
#define TESSERA_IMAGEIO_ENTRY "tessera_imageio_module_v1"
extern "C" const Module* tessera_imageio_module_v1();

// Called by the linked-in variant's static initialiser: the loader then uses it and never
// looks for the file.
bool RegisterLinkedModule(const Module* module);

}  // namespace tessera::imageio::internal
