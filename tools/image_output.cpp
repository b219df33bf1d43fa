#include "image_output.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>

#include "tessera/imageio/image_io.h"

#include "commands.h"
#include "file_output.h"
#include "limits.h"
#include "messages.h"
#include "tessera/imageio/quiet_stderr.h"

namespace tessera::tools {

void WriteImage(const std::string& path, int width, int height, int channels,
                const std::vector<float>& pixels, OutputFiles* batch) {
    if (width <= 0 || height <= 0 || size_t(width) * height * channels != pixels.size())
        throw CommandError(path + ": internal error: image size does not match its pixels");
    std::string ext = std::filesystem::path(path).extension().string();
    std::string why;
    if (!imageio::Load(&why)) throw CommandError(path + ": cannot write: " + why);
    auto out = imageio::CreateOutput(path, &why);
    if (!out) throw CommandError(path + ": cannot write: unknown image format '" + ext + "'");
    imageio::OutputSpec spec;
    spec.width = width, spec.height = height, spec.nchannels = channels;
    spec.format = (ext == ".exr" || ext == ".hdr") ? imageio::PixelType::Float
                                                   : imageio::PixelType::UInt8;
    OutputFiles single;
    OutputFiles& files = batch ? *batch : single;
    std::string tmp = files.Stage(path);  // keeps the extension last for OpenImageIO
    bool ok = out->open(tmp, spec) &&
              out->WriteImage(imageio::PixelType::Float, pixels.data()) && out->close();
    if (!ok) {
        why = out->geterror();
        throw CommandError(path + ": cannot write: " + OneLine(why.empty() ? "write failed" : why));
    }
    if (!batch) single.Commit();
}

ImageData ReadImage(const std::string& path) {
    imageio::QuietStderr quiet;  // libpng prints its own error lines; geterror() has them too
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
        throw CommandError(path + ": is a directory, not an image");
    std::string why;
    auto in = imageio::OpenInput(path, &why);
    if (!in) {
        throw CommandError(path + ": cannot read image: " + (why.empty() ? "unknown" : why));
        // (main() prints every message as one escaped line; decoders may add several.)
    }
    const imageio::ImageSpec& spec = in->spec();
    ImageData img;
    img.width = spec.width;
    img.height = spec.height;
    img.channels = spec.nchannels;
    CheckMemory(double(img.width) * img.height * img.channels * sizeof(float), path);
    img.pixels.resize(size_t(img.width) * img.height * img.channels);
    if (!in->ReadImage(img.channels, imageio::PixelType::Float, img.pixels.data()))
        throw CommandError(path + ": cannot read image: " + in->geterror());
    return img;
}

}  // namespace tessera::tools
