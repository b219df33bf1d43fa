#include "tessera/renderer/texture.h"

#include "tessera/imageio/quiet_stderr.h"
#include "tessera/imageio/image_io.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace tessera::renderer {

namespace {

// Maps an integer texel coordinate into [0, n) according to the wrap mode.
int WrapIndex(int i, int n, TextureImage::Wrap wrap) {
    switch (wrap) {
    case TextureImage::Wrap::ClampToEdge:
        return std::clamp(i, 0, n - 1);
    case TextureImage::Wrap::MirroredRepeat: {
        // Period 2n: 0..n-1 forwards, then n-1..0.
        int64_t period = 2 * int64_t(n);
        int64_t m = ((int64_t(i) % period) + period) % period;
        return int(m < n ? m : period - 1 - m);
    }
    case TextureImage::Wrap::Repeat:
    default:
        return int(((int64_t(i) % n) + n) % n);
    }
}

// Brings a texture coordinate into a range where the conversion to int cannot overflow,
// without changing which texels the wrap mode selects.
float ReduceCoordinate(float t, TextureImage::Wrap wrap) {
    if (!std::isfinite(t)) return 0.0f;
    switch (wrap) {
    case TextureImage::Wrap::ClampToEdge:
        return std::clamp(t, -1.0f, 2.0f);
    case TextureImage::Wrap::MirroredRepeat:
        return t - 2.0f * std::floor(t * 0.5f);
    case TextureImage::Wrap::Repeat:
    default:
        return t - std::floor(t);
    }
}

// One output texel of a 1D box reduction: up to three source texels with their weights.
struct BoxTaps {
    int first = 0, count = 0;
    float weight[3] = {0.0f, 0.0f, 0.0f};
};

// The ceil(n / 2) output texels of a row of n: output k covers [k r, (k + 1) r) of the source
// with r = n / ceil(n / 2) in (1, 2] source texels and weighs each source texel by its overlap
// (exactly 1/2, 1/2 for even n).
std::vector<BoxTaps> BoxReduction(int n) {
    const int m = n > 1 ? (n + 1) / 2 : 1;
    const double r = double(n) / double(m);
    std::vector<BoxTaps> taps(static_cast<size_t>(m));
    for (int k = 0; k < m; ++k) {
        const double lo = k * r, hi = (k + 1) * r;
        BoxTaps& t = taps[size_t(k)];
        t.first = int(std::floor(lo));
        for (int i = t.first; i < n && double(i) < hi && t.count < 3; ++i) {
            double overlap = std::min(hi, double(i + 1)) - std::max(lo, double(i));
            t.weight[t.count++] = float(overlap / r);
        }
    }
    return taps;
}

// Runs body(begin, end) over [0, n), in parallel when the work is large (the result of each
// index does not depend on the split).
template <class Body>
void ForRows(int n, size_t texelsPerRow, const Body& body) {
    if (size_t(n) * texelsPerRow < (size_t(1) << 16)) {
        body(0, n);
        return;
    }
    tbb::parallel_for(tbb::blocked_range<int>(0, n, 16),
                      [&](const tbb::blocked_range<int>& r) { body(r.begin(), r.end()); });
}

std::string LowerExtension(const std::string& name) {
    size_t slash = name.find_last_of("/\\");
    size_t dot = name.find_last_of('.');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
    std::string ext = name.substr(dot);
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    return ext;
}

// A file name whose extension matches the content, so that OpenImageIO tries the right
// reader first (it falls back to trying all readers).
std::string FormatName(const unsigned char* data, size_t size, const std::string& hint) {
    if (size >= 8 && data[0] == 0x89 && data[1] == 'P' && data[2] == 'N' && data[3] == 'G')
        return "image.png";
    if (size >= 3 && data[0] == 0xFF && data[1] == 0xD8 && data[2] == 0xFF) return "image.jpg";
    std::string ext = LowerExtension(hint);
    return ext.empty() ? std::string("image") : "image" + ext;
}

}  // namespace

float SrgbToLinear(float v) {
    if (v <= 0.04045f) return v / 12.92f;
    return std::pow((v + 0.055f) / 1.055f, 2.4f);
}

glm::vec4 TexelAt(const TextureImage& image, int x, int y) {
    if (image.width <= 0 || image.height <= 0) return glm::vec4(1.0f);
    int xi = WrapIndex(x, image.width, image.wrapS);
    int yi = WrapIndex(y, image.height, image.wrapT);
    return image.texels[size_t(yi) * size_t(image.width) + size_t(xi)];
}

glm::vec4 SampleTexture(const TextureImage& image, glm::vec2 uv) {
    if (image.width <= 0 || image.height <= 0 ||
        image.texels.size() != size_t(image.width) * size_t(image.height))
        return glm::vec4(1.0f);
    float u = ReduceCoordinate(uv.x, image.wrapS);
    float v = ReduceCoordinate(uv.y, image.wrapT);
    // Continuous texel coordinates with texel centres at integer + 0.5.
    float x = u * float(image.width) - 0.5f;
    float y = v * float(image.height) - 0.5f;
    float x0f = std::floor(x), y0f = std::floor(y);
    float fx = x - x0f, fy = y - y0f;
    int x0 = int(x0f), y0 = int(y0f);
    glm::vec4 t00, t10, t01, t11;
    if (x0 >= 0 && y0 >= 0 && x0 + 1 < image.width && y0 + 1 < image.height) {
        // Inside the image: the same texels without the wrap arithmetic (integer division).
        const glm::vec4* row0 = &image.texels[size_t(y0) * size_t(image.width) + size_t(x0)];
        const glm::vec4* row1 = row0 + image.width;
        t00 = row0[0];
        t10 = row0[1];
        t01 = row1[0];
        t11 = row1[1];
    } else {
        t00 = TexelAt(image, x0, y0);
        t10 = TexelAt(image, x0 + 1, y0);
        t01 = TexelAt(image, x0, y0 + 1);
        t11 = TexelAt(image, x0 + 1, y0 + 1);
    }
    return (1.0f - fy) * ((1.0f - fx) * t00 + fx * t10) + fy * ((1.0f - fx) * t01 + fx * t11);
}

TextureImage DownsampleBox(const TextureImage& image) {
    const int w = image.width, h = image.height;
    if (w <= 1 && h <= 1) return image;
    const std::vector<BoxTaps> tx = BoxReduction(w), ty = BoxReduction(h);
    const int w2 = int(tx.size()), h2 = int(ty.size());
    // Separable: rows first (w -> w2), then columns (h -> h2).
    std::vector<glm::vec4> rows(size_t(w2) * size_t(h));
    ForRows(h, size_t(w2), [&](int y0, int y1) {
        for (int y = y0; y < y1; ++y) {
            const glm::vec4* src = &image.texels[size_t(y) * size_t(w)];
            for (int x = 0; x < w2; ++x) {
                const BoxTaps& t = tx[size_t(x)];
                glm::vec4 sum(0.0f);
                for (int i = 0; i < t.count; ++i) sum += t.weight[i] * src[t.first + i];
                rows[size_t(y) * size_t(w2) + size_t(x)] = sum;
            }
        }
    });
    TextureImage out;
    out.name = image.name;
    out.width = w2;
    out.height = h2;
    out.wrapS = image.wrapS;
    out.wrapT = image.wrapT;
    out.texels.resize(size_t(w2) * size_t(h2));
    ForRows(h2, size_t(w2) * 2, [&](int y0, int y1) {
        for (int y = y0; y < y1; ++y) {
            const BoxTaps& t = ty[size_t(y)];
            glm::vec4* dst = &out.texels[size_t(y) * size_t(w2)];
            for (int x = 0; x < w2; ++x) dst[x] = glm::vec4(0.0f);
            for (int i = 0; i < t.count; ++i) {
                const glm::vec4* src = &rows[size_t(t.first + i) * size_t(w2)];
                for (int x = 0; x < w2; ++x) dst[x] += t.weight[i] * src[x];
            }
        }
    });
    return out;
}

MipMap::MipMap(const TextureImage& image) {
    if (image.width <= 0 || image.height <= 0 ||
        image.texels.size() != size_t(image.width) * size_t(image.height))
        return;
    base_ = &image;
    int levels = 0;
    for (int w = image.width, h = image.height; w > 1 || h > 1; w = (w + 1) / 2, h = (h + 1) / 2)
        ++levels;
    levels_.reserve(size_t(levels));
    for (int i = 0; i < levels; ++i)
        levels_.push_back(DownsampleBox(i == 0 ? image : levels_.back()));
}

float MipMap::Lod(const TextureFootprint& footprint) const {
    if (!base_) return 0.0f;
    const glm::vec2 size(float(base_->width), float(base_->height));
    const glm::vec2 dx = footprint.duvdx * size, dy = footprint.duvdy * size;
    const float rho2 = std::max(glm::dot(dx, dx), glm::dot(dy, dy));
    if (std::isnan(rho2)) return 0.0f;
    return 0.5f * std::log2(rho2);  // log2 of the longer vector; -inf for a zero footprint
}

glm::vec4 MipMap::Trilinear(glm::vec2 uv, float lod) const {
    const int n = Levels();
    if (n == 0) return glm::vec4(1.0f);
    if (!(lod > 0.0f)) return SampleTexture(*base_, uv);  // also NaN
    if (lod >= float(n - 1)) return SampleTexture(Level(n - 1), uv);
    const int level = int(lod);
    const float t = lod - float(level);
    return (1.0f - t) * SampleTexture(Level(level), uv) + t * SampleTexture(Level(level + 1), uv);
}

glm::vec4 SampleTexture(const MipMap& mipmap, glm::vec2 uv, const TextureFootprint& footprint) {
    return mipmap.Filter(uv, footprint);
}

bool DecodeTextureImage(const unsigned char* data, size_t size, const std::string& nameHint,
                        bool srgb, size_t maxTexels, TextureImage* image, std::string* error) {
    auto fail = [&](const std::string& message) {
        if (error) *error = message;
        return false;
    };
    if (data == nullptr || size == 0) return fail("empty image data");
    imageio::QuietStderr quiet;  // libpng prints its own error lines; geterror() has them too
    std::string name = FormatName(data, size, nameHint);
    // glTF colour and alpha are independent (unassociated): no premultiplication on read.
    std::string openError;
    auto input = imageio::OpenMemoryInput(data, size, name, &openError);
    if (!input) {
        std::string& why = openError;
        why.erase(std::remove(why.begin(), why.end(), '\n'), why.end());
        return fail("cannot decode image" + (why.empty() ? std::string() : " (" + why + ")"));
    }
    const imageio::ImageSpec& spec = input->spec();
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0 || spec.depth != 1)
        return fail("image has no usable pixels");
    size_t texels = size_t(spec.width) * size_t(spec.height);
    if (texels > maxTexels)
        return fail("image of " + std::to_string(spec.width) + "x" +
                    std::to_string(spec.height) + " texels exceeds the limit");
    const int channels = std::min(spec.nchannels, 4);
    image->width = spec.width;
    image->height = spec.height;
    image->texels.resize(texels);
    // Expands 1-4 channels to RGBA, `colour` mapping R, G, B and `linear` alpha.
    auto store = [&](auto* pixels, auto colour, auto linear) {
        for (size_t i = 0; i < texels; ++i) {
            const auto* p = &pixels[i * size_t(channels)];
            glm::vec4 t;
            if (channels <= 2) {
                float g = colour(p[0]);
                t = glm::vec4(g, g, g, channels == 2 ? linear(p[1]) : 1.0f);
            } else {
                t = glm::vec4(colour(p[0]), colour(p[1]), colour(p[2]),
                              channels == 4 ? linear(p[3]) : 1.0f);
            }
            image->texels[i] = t;
        }
    };
    auto readError = [&]() {
        std::string why = input->geterror();
        why.erase(std::remove(why.begin(), why.end(), '\n'), why.end());
        return fail("cannot decode image" + (why.empty() ? std::string() : " (" + why + ")"));
    };
    if (spec.format == imageio::PixelType::UInt8) {
        // 8-bit data (most PNG and JPEG textures): exact table lookups instead of pow().
        std::vector<unsigned char> pixels(texels * size_t(channels));
        if (!input->ReadImage(channels, imageio::PixelType::UInt8, pixels.data()))
            return readError();
        float table[256], unit[256];
        for (int v = 0; v < 256; ++v) {
            unit[v] = float(v) / 255.0f;
            table[v] = srgb ? SrgbToLinear(unit[v]) : unit[v];
        }
        store(pixels.data(), [&](unsigned char v) { return table[v]; },
              [&](unsigned char v) { return unit[v]; });
    } else {
        std::vector<float> pixels(texels * size_t(channels));
        if (!input->ReadImage(channels, imageio::PixelType::Float, pixels.data()))
            return readError();
        store(
            pixels.data(),
            [srgb](float v) {
                if (!std::isfinite(v)) return 0.0f;
                return srgb ? SrgbToLinear(std::clamp(v, 0.0f, 1.0f)) : v;
            },
            [](float v) { return std::isfinite(v) ? v : 1.0f; });
    }
    input->close();
    return true;
}

}  // namespace tessera::renderer
