#include "tessera/renderer/film.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

#include "tessera/renderer/image_io.h"

namespace tessera::renderer {

namespace {

// Pixels whose centre lies within the radius of a sample in [x, x + 1): the centre c = i + 0.5
// must satisfy p - c in [-r, r), so the reach beyond the sample's own pixel is ceil(r + 0.5) - 1.
int FilterMargin(const Filter& filter) {
    return std::max(0, int(std::ceil(double(filter.radius) + 0.5)) - 1);
}

Bounds2i Grow(const Bounds2i& b, int m) { return {b.x0 - m, b.y0 - m, b.x1 + m, b.y1 + m}; }

Bounds2i Intersect(const Bounds2i& a, const Bounds2i& b) {
    Bounds2i r{std::max(a.x0, b.x0), std::max(a.y0, b.y0), std::min(a.x1, b.x1),
               std::min(a.y1, b.y1)};
    if (r.Empty()) return {};
    return r;
}

size_t Area(const Bounds2i& b) { return b.Empty() ? 0 : size_t(b.Width()) * size_t(b.Height()); }

double Luminance(const glm::vec3& c) {
    return 0.2126 * double(c.r) + 0.7152 * double(c.g) + 0.0722 * double(c.b);
}

constexpr int kMaxTaps = 64;  // per axis; wider filters evaluate weights on the fly

}  // namespace

// ---- FilmTile ----------------------------------------------------------------------------

FilmTile::FilmTile(const Bounds2i& pixelBounds, const Filter& filter, bool aovs)
    : bounds_(pixelBounds), padded_(Grow(pixelBounds, FilterMargin(filter))), filter_(filter),
      aovs_(aovs) {
    size_t paddedArea = Area(padded_), area = Area(bounds_);
    weightedSum_.assign(paddedArea, glm::dvec3(0.0));
    weightSum_.assign(paddedArea, 0.0);
    count_.assign(area, 0);
    if (aovs_) {
        albedoSum_.assign(area, glm::dvec3(0.0));
        normalSum_.assign(area, glm::dvec3(0.0));
        depthSum_.assign(area, 0.0);
        lumMean_.assign(area, 0.0);
        lumM2_.assign(area, 0.0);
    }
    // Tabulated Gaussian, spacing sigma / 512: linear interpolation is then within
    // 0.8 * 2^-21 of the exact weight (h^2 / 8 times the largest |g''| = norm / sigma^2),
    // far below what a splat weight needs; a few thousand exps per tile instead of eight
    // per sample. Absurdly wide radii keep the per-tap exp.
    const double r = filter.radius, sigma = filter.sigma;
    if (filter.kind == Filter::Kind::Gaussian && sigma > 0.0 && r > 0.0 && r / sigma <= 64.0) {
        gaussianScale_ = 512.0 / sigma;
        const int n = int(std::ceil(r * gaussianScale_)) + 2;
        const double s2 = 2.0 * sigma * sigma;
        const double norm = 1.0 / std::sqrt(3.14159265358979323846 * s2);
        const double edge = std::exp(-r * r / s2);
        gaussianTable_.resize(size_t(n));
        for (int i = 0; i < n; ++i) {
            double d = std::min(r, i / gaussianScale_);
            gaussianTable_[size_t(i)] = norm * std::max(0.0, std::exp(-d * d / s2) - edge);
        }
    }
}

// Tabulated Gaussian taps d0, d0 - 1, ... (see the constructor); 0 outside [-r, r).
static void GaussianTaps(const std::vector<double>& table, double scale, double r, double d0,
                         int n, double* w) {
    for (int k = 0; k < n; ++k) {
        double d = d0 - k;
        if (!(d >= -r && d < r)) {
            w[k] = 0.0;
            continue;
        }
        double t = std::abs(d) * scale;
        size_t i = size_t(t);
        double f = t - double(i);
        w[k] = table[i] + f * (table[i + 1] - table[i]);
    }
}

// The 1D filter weights of taps d0, d0 - 1, ..., d0 - (n - 1) (offsets from successive pixel
// centres), equal to Filter::Evaluate1D up to float rounding but with fewer transcendental
// calls: one exp per tap for the Gaussian, three trigonometric calls per axis for Lanczos
// (sin(pi (d - k)) alternates in sign; sin / cos of pi (d - k) / a follow by rotation).
static void FilterTaps(const Filter& f, double d0, int n, double* w) {
    const double r = f.radius;
    switch (f.kind) {
    case Filter::Kind::Box:
        for (int k = 0; k < n; ++k) {
            double d = d0 - k;
            w[k] = (d >= -r && d < r) ? 1.0 : 0.0;
        }
        return;
    case Filter::Kind::Tent:
        for (int k = 0; k < n; ++k) {
            double d = d0 - k;
            w[k] = (d >= -r && d < r) ? std::max(0.0, 1.0 - std::abs(d) / r) : 0.0;
        }
        return;
    case Filter::Kind::Gaussian: {
        const double s2 = 2.0 * double(f.sigma) * double(f.sigma);
        const double norm = 1.0 / std::sqrt(3.14159265358979323846 * s2);
        const float edge = std::exp(float(-r * r / s2));
        for (int k = 0; k < n; ++k) {
            double d = d0 - k;
            w[k] = (d >= -r && d < r)
                       ? norm * std::max(0.0, double(std::exp(float(-d * d / s2)) - edge))
                       : 0.0;
        }
        return;
    }
    case Filter::Kind::Lanczos: {
        constexpr double kPi = 3.14159265358979323846;
        const double a = r, step = kPi / a;
        double s1 = std::sin(kPi * d0);  // sin(pi (d0 - k)) = (-1)^k s1
        double sa = std::sin(kPi * d0 / a), ca = std::cos(kPi * d0 / a);
        const double cs = std::cos(step), ss = std::sin(step);
        for (int k = 0; k < n; ++k) {
            double d = d0 - k;
            if (!(d >= -r && d < r)) {
                w[k] = 0.0;
            } else if (std::abs(d) < 1e-3) {
                w[k] = f.Evaluate1D(float(d));
            } else {
                double sk = (k & 1) ? -s1 : s1;
                w[k] = sk * sa / (kPi * d * step * d);
            }
            // Rotate (sa, ca) from angle pi d / a to pi (d - 1) / a.
            double nsa = sa * cs - ca * ss, nca = ca * cs + sa * ss;
            sa = nsa, ca = nca;
        }
        return;
    }
    }
}

void FilmTile::AddSample(samplers::Point2f pFilm, const glm::vec3& L, const SampleAovs* aovs) {
    if (bounds_.Empty()) return;
    const double px = pFilm.x, py = pFilm.y, r = filter_.radius;
    // Pixels i with p - (i + 0.5) in [-r, r): i in (p - r - 0.5, p + r - 0.5].
    int ix0 = std::max(padded_.x0, int(std::floor(px - r - 0.5)) + 1);
    int ix1 = std::min(padded_.x1 - 1, int(std::floor(px + r - 0.5)));
    int iy0 = std::max(padded_.y0, int(std::floor(py - r - 0.5)) + 1);
    int iy1 = std::min(padded_.y1 - 1, int(std::floor(py + r - 0.5)));
    const int stride = padded_.Width();
    const glm::dvec3 Ld(L);
    // Offsets are taken in float, as Filter::Evaluate takes them.
    auto offset = [](double p, int i) { return double(float(p - (i + 0.5))); };
    if (ix1 - ix0 < kMaxTaps && iy1 - iy0 < kMaxTaps) {
        double wx[kMaxTaps], wy[kMaxTaps];
        if (!gaussianTable_.empty()) {
            GaussianTaps(gaussianTable_, gaussianScale_, r, offset(px, ix0), ix1 - ix0 + 1, wx);
            GaussianTaps(gaussianTable_, gaussianScale_, r, offset(py, iy0), iy1 - iy0 + 1, wy);
        } else {
            FilterTaps(filter_, offset(px, ix0), ix1 - ix0 + 1, wx);
            FilterTaps(filter_, offset(py, iy0), iy1 - iy0 + 1, wy);
        }
        for (int j = iy0; j <= iy1; ++j) {
            size_t row = size_t(j - padded_.y0) * stride - padded_.x0;
            for (int i = ix0; i <= ix1; ++i) {
                double w = wx[i - ix0] * wy[j - iy0];
                if (w == 0.0) continue;
                weightedSum_[row + i] += w * Ld;
                weightSum_[row + i] += w;
            }
        }
    } else {
        for (int j = iy0; j <= iy1; ++j) {
            size_t row = size_t(j - padded_.y0) * stride - padded_.x0;
            double wyj = filter_.Evaluate1D(float(py - (j + 0.5)));
            for (int i = ix0; i <= ix1; ++i) {
                double w = double(filter_.Evaluate1D(float(px - (i + 0.5)))) * wyj;
                if (w == 0.0) continue;
                weightedSum_[row + i] += w * Ld;
                weightSum_[row + i] += w;
            }
        }
    }

    // Per-pixel statistics go to the pixel containing the sample (clamped: a float position
    // may round onto the far edge of its pixel).
    int x = std::clamp(int(std::floor(px)), bounds_.x0, bounds_.x1 - 1);
    int y = std::clamp(int(std::floor(py)), bounds_.y0, bounds_.y1 - 1);
    size_t k = size_t(y - bounds_.y0) * bounds_.Width() + size_t(x - bounds_.x0);
    uint32_t n = ++count_[k];
    if (aovs_) {
        if (aovs) {
            albedoSum_[k] += glm::dvec3(aovs->albedo);
            normalSum_[k] += glm::dvec3(aovs->normal);
            depthSum_[k] += aovs->depth;
        }
        double lum = Luminance(L), delta = lum - lumMean_[k];
        lumMean_[k] += delta / n;
        lumM2_[k] += delta * (lum - lumMean_[k]);
    }
}

// ---- Film --------------------------------------------------------------------------------

Film::Film(const FilmOptions& options) : options_(options) {
    Bounds2i full{0, 0, std::max(0, options.resolution.x), std::max(0, options.resolution.y)};
    crop_ = options.crop.Empty() ? full : Intersect(options.crop, full);
    size_t n = Area(crop_);
    weightedSum_.assign(n, glm::dvec3(0.0));
    weightSum_.assign(n, 0.0);
    count_.assign(n, 0);
    if (options_.aovs) {
        albedoSum_.assign(n, glm::dvec3(0.0));
        normalSum_.assign(n, glm::dvec3(0.0));
        depthSum_.assign(n, 0.0);
        lumMean_.assign(n, 0.0);
        lumM2_.assign(n, 0.0);
    }
}

Bounds2i Film::CropBounds() const { return crop_; }

Bounds2i Film::SampleBounds() const {
    Bounds2i full{0, 0, std::max(0, options_.resolution.x), std::max(0, options_.resolution.y)};
    if (crop_.Empty()) return {};
    // One pixel more than the filter margin: a sample whose position rounds onto the far edge
    // of its pixel reaches one pixel further.
    return Intersect(Grow(crop_, FilterMargin(options_.filter) + 1), full);
}

std::vector<Bounds2i> Film::TileBounds(int tileSize) const {
    tileSize = std::max(1, tileSize);
    std::vector<Bounds2i> tiles;
    const Bounds2i s = SampleBounds();
    if (s.Empty()) return tiles;
    // The full image's tile grid (origin 0, 0) clipped to the sampled pixels: every crop pixel
    // then receives the same splats from the same tiles in the same order as in the full render.
    const int tx0 = s.x0 / tileSize * tileSize, ty0 = s.y0 / tileSize * tileSize;
    for (int y = ty0; y < s.y1; y += tileSize)
        for (int x = tx0; x < s.x1; x += tileSize)
            tiles.push_back({std::max(x, s.x0), std::max(y, s.y0),
                             std::min(x + tileSize, s.x1), std::min(y + tileSize, s.y1)});
    return tiles;
}

FilmTile Film::MakeTile(const Bounds2i& pixelBounds) const {
    return FilmTile(pixelBounds, options_.filter, options_.aovs);
}

size_t Film::Index(int x, int y) const {
    return size_t(y - crop_.y0) * size_t(crop_.Width()) + size_t(x - crop_.x0);
}

void Film::MergeTile(const FilmTile& tile) {
    Bounds2i reach = Intersect(tile.padded_, crop_);
    const int stride = tile.padded_.Width();
    for (int y = reach.y0; y < reach.y1; ++y)
        for (int x = reach.x0; x < reach.x1; ++x) {
            size_t t = size_t(y - tile.padded_.y0) * stride + size_t(x - tile.padded_.x0);
            size_t k = Index(x, y);
            weightedSum_[k] += tile.weightedSum_[t];
            weightSum_[k] += tile.weightSum_[t];
        }
    Bounds2i own = Intersect(tile.bounds_, crop_);
    const bool aovs = options_.aovs && tile.aovs_;
    for (int y = own.y0; y < own.y1; ++y)
        for (int x = own.x0; x < own.x1; ++x) {
            size_t t = size_t(y - tile.bounds_.y0) * tile.bounds_.Width() +
                       size_t(x - tile.bounds_.x0);
            size_t k = Index(x, y);
            uint32_t na = count_[k], nb = tile.count_[t];
            count_[k] = na + nb;
            if (!aovs || nb == 0) continue;
            albedoSum_[k] += tile.albedoSum_[t];
            normalSum_[k] += tile.normalSum_[t];
            depthSum_[k] += tile.depthSum_[t];
            // Chan et al.'s combination of two Welford accumulators (exact copy when na == 0).
            double n = double(na) + double(nb), delta = tile.lumMean_[t] - lumMean_[k];
            lumM2_[k] += tile.lumM2_[t] + delta * delta * double(na) * double(nb) / n;
            lumMean_[k] = na == 0 ? tile.lumMean_[t] : lumMean_[k] + delta * double(nb) / n;
        }
}

static bool Inside(const Bounds2i& b, int x, int y) {
    return x >= b.x0 && x < b.x1 && y >= b.y0 && y < b.y1;
}

glm::vec3 Film::Pixel(int x, int y) const {
    if (!Inside(crop_, x, y)) return glm::vec3(0.0f);
    size_t k = Index(x, y);
    double w = weightSum_[k];
    if (w == 0.0) return glm::vec3(0.0f);
    return glm::vec3(weightedSum_[k] / w);
}

uint32_t Film::SampleCount(int x, int y) const {
    return Inside(crop_, x, y) ? count_[Index(x, y)] : 0;
}

double Film::WeightSum(int x, int y) const {
    return Inside(crop_, x, y) ? weightSum_[Index(x, y)] : 0.0;
}

glm::vec3 Film::Albedo(int x, int y) const {
    if (!options_.aovs || !Inside(crop_, x, y)) return glm::vec3(0.0f);
    size_t k = Index(x, y);
    return count_[k] ? glm::vec3(albedoSum_[k] / double(count_[k])) : glm::vec3(0.0f);
}

glm::vec3 Film::Normal(int x, int y) const {
    if (!options_.aovs || !Inside(crop_, x, y)) return glm::vec3(0.0f);
    glm::dvec3 n = normalSum_[Index(x, y)];
    double len = glm::length(n);
    return len > 0.0 ? glm::vec3(n / len) : glm::vec3(0.0f);
}

float Film::Depth(int x, int y) const {
    if (!options_.aovs || !Inside(crop_, x, y)) return 0.0f;
    size_t k = Index(x, y);
    return count_[k] ? float(depthSum_[k] / double(count_[k])) : 0.0f;
}

float Film::Variance(int x, int y) const {
    if (!options_.aovs || !Inside(crop_, x, y)) return 0.0f;
    size_t k = Index(x, y);
    double n = count_[k];
    return n >= 2 ? float(lumM2_[k] / (n - 1.0) / n) : 0.0f;
}

namespace {

std::string LowerExtension(const std::string& path) {
    auto slash = path.find_last_of('/');
    auto dot = path.find_last_of('.');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
    std::string ext = path.substr(dot);
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    return ext;
}

}  // namespace

bool CheckImageExtension(const std::string& path, std::string* error) {
    std::string ext = LowerExtension(path);
    if (ext == ".exr" || ext == ".png") return true;
    if (error)
        *error = path + ": unsupported image extension '" + ext + "' (valid: .exr, .png)";
    return false;
}

bool Film::Write(const std::string& path, const ImageMetadata& meta, float exposure,
                 std::string* error) const {
    if (!CheckImageExtension(path, error)) return false;
    const bool exr = LowerExtension(path) == ".exr";
    const bool aovs = exr && options_.aovs;
    FloatImage image;
    image.width = crop_.Width();
    image.height = crop_.Height();
    image.originX = crop_.x0;
    image.originY = crop_.y0;
    image.fullWidth = options_.resolution.x;
    image.fullHeight = options_.resolution.y;
    image.channels = {"R", "G", "B"};
    if (aovs)
        image.channels.insert(image.channels.end(),
                              {"albedo.R", "albedo.G", "albedo.B", "normal.X", "normal.Y",
                               "normal.Z", "depth.Z", "sampleCount", "variance"});
    const size_t nc = image.channels.size();
    image.pixels.resize(Area(crop_) * nc);
    for (int y = crop_.y0; y < crop_.y1; ++y)
        for (int x = crop_.x0; x < crop_.x1; ++x) {
            float* p = &image.pixels[Index(x, y) * nc];
            glm::vec3 c = Pixel(x, y);
            p[0] = c.r, p[1] = c.g, p[2] = c.b;
            if (!aovs) continue;
            glm::vec3 a = Albedo(x, y), n = Normal(x, y);
            p[3] = a.r, p[4] = a.g, p[5] = a.b;
            p[6] = n.x, p[7] = n.y, p[8] = n.z;
            p[9] = Depth(x, y);
            p[10] = float(SampleCount(x, y));
            p[11] = Variance(x, y);
        }
    if (!exr) return WritePngSrgb(path, image, exposure, error);
    ImageAttributes attributes;
    attributes.ints.push_back({"tessera:spp", meta.spp});
    attributes.floats.push_back({"tessera:renderSeconds", float(meta.renderSeconds)});
    attributes.strings.push_back({"tessera:sampler", meta.sampler});
    attributes.strings.push_back({"tessera:integrator", meta.integrator});
    attributes.strings.push_back({"tessera:scene", meta.scene});
    attributes.strings.push_back({"tessera:seed", std::to_string(meta.seed)});
    attributes.strings.push_back({"tessera:filter", FilterSpec(options_.filter)});
    return WriteExr(path, image, attributes, error);
}

// ---- OrderedTileMerger -------------------------------------------------------------------

void OrderedTileMerger::Submit(size_t tileIndex, FilmTile tile) {
    std::lock_guard<std::mutex> lock(mutex_);
    pending_.emplace(tileIndex, std::move(tile));
    // Merging happens under the lock, in index order, by whichever thread completes the run.
    for (auto it = pending_.begin(); it != pending_.end() && it->first == next_;
         it = pending_.begin()) {
        film_->MergeTile(it->second);
        pending_.erase(it);
        ++next_;
    }
}

size_t OrderedTileMerger::MergedCount() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return next_;
}

}  // namespace tessera::renderer
