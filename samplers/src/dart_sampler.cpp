// dart: the Poisson-disk baseline the thesis compares FPO against (5.3: edges, depth of field).
//
// Image plane: one dart-throwing set over the whole film (poisson_disk.h): W H spp points on
// the W x H film taken as a torus (so the process is translation invariant and every point
// uniform: unbiased), every mutual distance >= radius * dmax (default radius 0.75, the
// thesis's delta_darts), built when the sampler is created (film-sized; shared by clones).
// A pixel's samples are its points, in generation order.
// Further dimension pairs: as the thesis's lens sampling (5.3), the n samples of a pixel use
// one toroidal dart-throwing set of n points (one per set size n and seed, built on first use
// and shared), Cranley-Patterson rotated per pixel and dimension, paired with the image
// samples by a per-pixel, per-dimension permutation. Split K ways (partitioned): the set of
// n K points, image sample i owning the K consecutive points from PermutationElement(i, n) K
// (consecutive dart points are unrelated: a partition, not optimised). 1D: jittered strata.
// Small n can saturate before n points at 0.75 (e.g. n = 3); such a set is thrown again with
// other seeds, then at a radius lowered in steps of 0.05.

#include "dart_sampler.h"

#include <map>
#include <mutex>

#include "tessera/samplers/film_point_set.h"
#include "tessera/samplers/poisson_disk.h"

namespace tessera::samplers::detail {

namespace {

// Per set size: the toroidal dart set of the further dimensions (shared by clones).
class DartSets {
  public:
    DartSets(uint64_t seed, double radius) : seed_(seed), radius_(radius) {}
    std::shared_ptr<const std::vector<Point2d>> Get(int n) {
        std::lock_guard<std::mutex> lock(mutex_);
        auto& slot = sets_[n];
        if (!slot) {
            auto set = std::make_shared<std::vector<Point2d>>();
            std::string error;
            bool ok = false;
            for (double r = radius_; !ok && r > -0.01; r -= 0.05)
                for (int attempt = 0; attempt < 16 && !ok; ++attempt)
                    ok = DartThrowing(1, 1, size_t(n), std::max(r, 0.0), Hash(seed_, n, attempt, 0xd5),
                                      set.get(), &error);
            slot = std::move(set);
        }
        return slot;
    }

  private:
    uint64_t seed_;
    double radius_;
    std::mutex mutex_;
    std::map<int, std::shared_ptr<const std::vector<Point2d>>> sets_;
};

class DartSampler final : public SamplerBase<DartSampler> {
  public:
    DartSampler(const SamplerOptions& o, std::shared_ptr<const FilmPointSet> film,
                std::shared_ptr<DartSets> sets)
        : SamplerBase(o), film_(std::move(film)), sets_(std::move(sets)) {}
    std::string Name() const override { return "dart"; }
    int SamplesInPixel(Point2i pixel) const override { return film_->PixelPoints(pixel, nullptr); }
    void OnStartPixelSample() {
        if (cacheValid_ && pixel_ == cachedPixel_) return;
        cachedPoints_.clear();
        film_->PixelPoints(pixel_, &cachedPoints_);
        cachedPixel_ = pixel_;
        cacheValid_ = true;
    }
    Point2f GetPixel2D() override {
        if (cachedPoints_.empty()) return {0.5f, 0.5f};  // no sample here; callers stay below n
        return cachedPoints_[sampleIndex_ % cachedPoints_.size()];
    }
    float Sample1D(int d) const {
        const int n = Count();
        return Stratified1D(SetIndex(d, sampleIndex_ % n), SetSize(d, n), DimensionHash(d));
    }
    Point2f Sample2D(int d) {
        const int n = Count();
        const uint64_t h = DimensionHash(d);
        const int i = static_cast<int>(PermutationElement(static_cast<uint32_t>(sampleIndex_ % n),
                                                          static_cast<uint32_t>(n),
                                                          static_cast<uint32_t>(h >> 32)));
        const int m = SetSize(d, n), j = SetIndex(d, i);
        if (!(m == setSize_ && set_)) {
            set_ = sets_->Get(m);
            setSize_ = m;
        }
        const Point2d p = (*set_)[size_t(j)];
        const uint64_t r = MixBits(h ^ 0x2545f4914f6cdd1dull);
        double x = p.x + static_cast<double>(r >> 32) * 0x1p-32;
        double y = p.y + static_cast<double>(r & 0xffffffffu) * 0x1p-32;
        x = x >= 1 ? x - 1 : x;
        y = y >= 1 ? y - 1 : y;
        return {ToFloat(x), ToFloat(y)};
    }

  private:
    int Count() const { return PixelCount(std::max<int>(static_cast<int>(cachedPoints_.size()), 1)); }

    std::shared_ptr<const FilmPointSet> film_;
    std::shared_ptr<DartSets> sets_;
    bool cacheValid_ = false;
    Point2i cachedPixel_;
    std::vector<Point2f> cachedPoints_;
    std::shared_ptr<const std::vector<Point2d>> set_;  // the last set used (per clone)
    int setSize_ = 0;
};

}  // namespace

std::vector<SamplerOptionInfo> DartSamplerOptions() {
    return {{"radius", "0..0.77 (default 0.75)",
             "minimum distance relative to the hexagonal spacing dmax (the thesis's 0.75)"}};
}

std::unique_ptr<Sampler> CreateDartSampler(const SamplerOptions& o, const Parameters& p,
                                           std::string* error) {
    double radius = 0.75;
    if (auto it = p.find("radius"); it != p.end()) {
        char* end = nullptr;
        radius = std::strtod(it->second.c_str(), &end);
        if (end == it->second.c_str() || *end != '\0' || !(radius >= 0 && radius <= 0.77)) {
            *error = "sampler 'dart': radius=" + it->second + ": expected a number in [0, 0.77]";
            return nullptr;
        }
    }
    const size_t n = size_t(o.resolution.x) * size_t(o.resolution.y) * size_t(o.samplesPerPixel);
    if (n > (size_t(1) << 31)) {
        *error = "sampler 'dart': film x spp too large for a film-wide set (" + std::to_string(n) + " points)";
        return nullptr;
    }
    std::vector<Point2d> points;
    if (!DartThrowing(o.resolution.x, o.resolution.y, n, radius, Hash(o.seed, 0x66696c6du), &points,
                      error)) {
        *error = "sampler 'dart': " + *error;
        return nullptr;
    }
    auto film = std::make_shared<FilmPointSet>();
    film->Build(points, o.resolution);
    return std::make_unique<DartSampler>(o, std::move(film), std::make_shared<DartSets>(o.seed, radius));
}

}  // namespace tessera::samplers::detail
