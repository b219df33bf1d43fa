#pragma once
// EXR files written with OpenEXR itself, in the loader: a render's EXR then needs neither the
// image module nor OpenImageIO's ~250 libraries (~0.25 s of CPU per process to load). The
// header matches what OpenImageIO writes for the same OutputSpec (windows, channels in the
// given order, compression, the attributes by name and type, DateTime as capDate), so reading
// a file back through OpenImageIO gives the same spec and pixels. What it does not handle
// (other pixel types, OpenImageIO's renamed attributes, default channel names) goes to the
// module's writer, as before.

#include <functional>
#include <memory>
#include <string>

#include "tessera/imageio/image_io.h"

namespace tessera::imageio::internal {

// Whether `path` names an EXR file (its extension, any case).
bool IsExrPath(const std::string& path);

// The module's writer for the same path, made only when a spec needs it.
using OutputFallback = std::function<std::unique_ptr<ImageOutput>(std::string* error)>;
std::unique_ptr<ImageOutput> CreateExrOutput(OutputFallback fallback);

// Whether the OpenEXR writer handles `spec` itself (exposed for tests).
bool ExrWriterHandles(const OutputSpec& spec);

}  // namespace tessera::imageio::internal
