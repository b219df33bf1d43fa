#include "tessera/textures/image.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "tessera/imageio/image_io.h"

namespace tessera::textures {

std::vector<float> Grayscale(const Image& image) {
    std::vector<float> g(size_t(image.width) * size_t(image.height));
    for (size_t i = 0; i < g.size(); ++i) {
        const float* p = &image.rgb[3 * i];
        g[i] = 0.2126f * p[0] + 0.7152f * p[1] + 0.0722f * p[2];
    }
    return g;
}

Image Crop(const Image& image, int x, int y, int w, int h) {
    Image out(w, h);
    for (int r = 0; r < h; ++r)
        std::copy_n(image.At(x, y + r), size_t(w) * 3, out.At(0, r));
    return out;
}

void Paste(const Image& block, int x, int y, Image* image) {
    for (int r = 0; r < block.height; ++r)
        std::copy_n(block.At(0, r), size_t(block.width) * 3, image->At(x, y + r));
}

float SrgbToLinear(float v) {
    return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
}
float LinearToSrgb(float v) {
    v = std::clamp(v, 0.0f, 1.0f);
    return v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
}

namespace {
bool IsLinearFormat(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return ext == ".exr" || ext == ".hdr";
}
}  // namespace

bool ReadImageFile(const std::string& path, Image* out, std::string* error) {
    std::string why;
    auto in = imageio::OpenInput(path, &why);
    if (!in) {
        if (error) *error = "cannot read image: " + why;
        return false;
    }
    const imageio::ImageSpec& spec = in->spec();
    const int w = spec.width, h = spec.height, n = spec.nchannels;
    if (w < 1 || h < 1 || n < 1 || int64_t(w) * h > (int64_t(1) << 28)) {
        if (error) *error = "unsupported image size " + std::to_string(w) + "x" + std::to_string(h);
        return false;
    }
    std::vector<float> px(size_t(w) * size_t(h) * size_t(n));
    if (!in->ReadImage(n, imageio::PixelType::Float, px.data())) {
        if (error) *error = "cannot decode image: " + in->geterror();
        return false;
    }
    const bool linear = IsLinearFormat(path);
    Image img(w, h);
    for (size_t i = 0; i < size_t(w) * size_t(h); ++i)
        for (int c = 0; c < 3; ++c) {
            float v = px[i * size_t(n) + size_t(n >= 3 ? c : 0)];
            if (!std::isfinite(v)) v = 0.0f;
            img.rgb[3 * i + size_t(c)] = linear ? LinearToSrgb(v) : std::clamp(v, 0.0f, 1.0f);
        }
    *out = std::move(img);
    return true;
}

bool WriteImageFile(const std::string& path, const Image& image, std::string* error) {
    const bool linear = IsLinearFormat(path);
    std::vector<float> px = image.rgb;
    if (linear)
        for (float& v : px) v = SrgbToLinear(v);
    // Keep the extension so that OpenImageIO picks the format from the temporary name.
    const std::filesystem::path p(path);
    const std::string tmp = (p.parent_path() / (".tmp-" + p.filename().string())).string();
    std::string why;
    auto outFile = imageio::CreateOutput(path, &why);
    if (!outFile) {
        if (error) *error = "cannot write image: " + why;
        return false;
    }
    imageio::OutputSpec spec;
    spec.width = image.width, spec.height = image.height, spec.nchannels = 3;
    spec.format = linear ? imageio::PixelType::Half : imageio::PixelType::UInt8;
    if (linear) spec.attributes.push_back(imageio::Attribute::String("compression", "zip"));
    if (!outFile->open(tmp, spec) ||
        !outFile->WriteImage(imageio::PixelType::Float, px.data()) || !outFile->close()) {
        if (error) *error = "cannot write image: " + outFile->geterror();
        std::remove(tmp.c_str());
        return false;
    }
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) {
        if (error) *error = "cannot write image: " + ec.message();
        std::remove(tmp.c_str());
        return false;
    }
    return true;
}

}  // namespace tessera::textures
