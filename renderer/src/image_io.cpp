#include "tessera/renderer/image_io.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "tessera/imageio/image_io.h"

namespace tessera::renderer {

namespace {

// "<path>.tmp-<pid><ext>": the extension stays last, as some writers look at it.
std::string TempName(const std::string& path) {
    auto dot = path.find_last_of('.'), slash = path.find_last_of('/');
    std::string ext = (dot != std::string::npos && (slash == std::string::npos || dot > slash))
                          ? path.substr(dot)
                          : "";
    return path + ".tmp-" + std::to_string(getpid()) + ext;
}

// Writes `spec` + `pixels` (of `type`) to a temporary file and renames it over `path`.
bool WriteAtomically(const std::string& path, const imageio::OutputSpec& spec,
                     imageio::PixelType type, const void* pixels, std::string* error) {
    auto fail = [&](const std::string& why) {
        if (error) *error = path + ": cannot write: " + why;
        return false;
    };
    // The format follows the final name.
    std::string why;
    auto out = imageio::CreateOutput(path, &why);
    if (!out) return fail(why.empty() ? "no image writer for this extension" : why);
    std::string tmp = TempName(path);
    bool ok = out->open(tmp, spec) && out->WriteImage(type, pixels);
    why = out->geterror();
    ok = out->close() && ok;
    if (why.empty()) why = out->geterror();
    out.reset();
    if (ok && std::rename(tmp.c_str(), path.c_str()) != 0) {
        why = "cannot rename " + tmp;
        ok = false;
    }
    if (!ok) {
        std::remove(tmp.c_str());
        return fail(why.empty() ? "write failed" : why);
    }
    return true;
}

bool CheckImage(const std::string& path, const FloatImage& image, size_t minChannels,
                std::string* error) {
    size_t nc = image.channels.size();
    if (image.width <= 0 || image.height <= 0 || nc < minChannels ||
        image.pixels.size() != size_t(image.width) * size_t(image.height) * nc) {
        if (error) *error = path + ": cannot write: inconsistent image size or channels";
        return false;
    }
    return true;
}

}  // namespace

float LinearToSrgb(float linear) {
    float v = std::clamp(linear, 0.0f, 1.0f);
    if (!(v == v)) v = 0.0f;  // NaN
    return v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
}

uint8_t EncodeSrgb8(float linear) {
    if (!(linear == linear)) linear = 0.0f;
    return static_cast<uint8_t>(std::lround(LinearToSrgb(linear) * 255.0f));
}

bool WriteExr(const std::string& path, const FloatImage& image, const ImageAttributes& attributes,
              std::string* error) {
    if (!CheckImage(path, image, 1, error)) return false;
    imageio::OutputSpec spec;
    spec.width = image.width, spec.height = image.height;
    spec.nchannels = int(image.channels.size());
    spec.format = imageio::PixelType::Float;
    spec.x = image.originX;
    spec.y = image.originY;
    spec.full_width = image.fullWidth > 0 ? image.fullWidth : image.width;
    spec.full_height = image.fullHeight > 0 ? image.fullHeight : image.height;
    spec.channelnames = image.channels;
    spec.alpha_channel = -1;
    using imageio::Attribute;
    spec.attributes = {Attribute::String("compression", "zip"),
                       Attribute::String("Software", "tessera 0.1.0")};
    for (const auto& [name, value] : attributes.ints)
        spec.attributes.push_back(Attribute::Int(name, value));
    for (const auto& [name, value] : attributes.floats)
        spec.attributes.push_back(Attribute::Float(name, value));
    for (const auto& [name, value] : attributes.strings)
        spec.attributes.push_back(Attribute::String(name, value));
    return WriteAtomically(path, spec, imageio::PixelType::Float, image.pixels.data(), error);
}

bool WritePngSrgb(const std::string& path, const FloatImage& image, float exposure,
                  std::string* error) {
    if (!CheckImage(path, image, 3, error)) return false;
    size_t nc = image.channels.size(), n = size_t(image.width) * size_t(image.height);
    float scale = std::exp2(exposure);
    std::vector<uint8_t> bytes(n * 3);
    for (size_t i = 0; i < n; ++i)
        for (size_t c = 0; c < 3; ++c) bytes[3 * i + c] = EncodeSrgb8(image.pixels[nc * i + c] * scale);
    imageio::OutputSpec spec;
    spec.width = image.width, spec.height = image.height, spec.nchannels = 3;
    spec.format = imageio::PixelType::UInt8;
    spec.attributes = {imageio::Attribute::String("oiio:ColorSpace", "sRGB"),
                       imageio::Attribute::String("Software", "tessera 0.1.0")};
    return WriteAtomically(path, spec, imageio::PixelType::UInt8, bytes.data(), error);
}

}  // namespace tessera::renderer
