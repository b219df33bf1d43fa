// pmj02bn: progressive multi-jittered (0,2) sequences with blue-noise selection, used the way
// pbrt-v4's PMJ02BNSampler uses its tables (pmj02.h generates the sequences).
//
// Image plane: one sequence spans a tile of T x T pixels (T the largest power of two with
// T^2 spp <= 4096): its first T^2 spp points, bucketed by pixel. A pixel's samples are the
// points of its bucket, in an order shuffled per pixel. Every tile of the film picks one of
// the kPmj02bnSets sequences and a random digital shift (xor of the 32-bit coordinates) from
// a hash of (tile, seed): the shift keeps every elementary-interval count, so for a
// power-of-two spp every pixel (a dyadic box of the tile) holds exactly spp points and the
// tile's set stays a (0,m,2)-net, while every point is uniform over seeds (unbiased). pbrt
// repeats one unshifted tile over the film; for other spp the counts per pixel vary around spp
// (the tile holds T^2 spp points, a prefix of the sequence).
// Further dimension pairs: n = SamplesInPixel samples take the first n points of a sequence
// chosen per pixel and dimension, the index shuffled by a per-pixel, per-dimension permutation
// (as pbrt), randomised by a digital shift per pixel and dimension where pbrt adds a
// blue-noise-texture Cranley-Patterson offset (the shift keeps the strata exact). Split K
// ways (partitioned) image sample i takes the K consecutive points from
// PermutationElement(i, n) K. 1D: jittered strata shuffled per pixel and dimension.

#include "pmj02bn_sampler.h"

#include <algorithm>

#include "sampler_base.h"
#include "tessera/samplers/pmj02.h"

namespace tessera::samplers::detail {

namespace {

constexpr int kMaxImageTable = 4096;

// The image plane's sequences bucketed by pixel of a T x T tile (shared by clones).
struct PixelTables {
    int log2T = 0, tile = 1;
    // Per sequence: CSR of point indices per bucket (bucket = row * T + column).
    std::vector<uint32_t> start[kPmj02bnSets];
    std::vector<uint32_t> index[kPmj02bnSets];
    std::shared_ptr<const std::vector<FixedPoint2>> points[kPmj02bnSets];
};

class Pmj02bnSampler final : public SamplerBase<Pmj02bnSampler> {
  public:
    Pmj02bnSampler(const SamplerOptions& o, std::shared_ptr<const PixelTables> tables)
        : SamplerBase(o), tables_(std::move(tables)) {
        for (int s = 0; s < kPmj02bnSets; ++s) sequences_[s] = tables_->points[s];
    }
    std::string Name() const override { return "pmj02bn"; }

    int SamplesInPixel(Point2i pixel) const override {
        const PixelBucket b = Bucket(pixel);
        return static_cast<int>(b.end - b.begin);
    }
    void OnStartPixelSample() {
        if (cacheValid_ && pixel_ == cachedPixel_) return;
        cachedPixel_ = pixel_;
        cacheValid_ = true;
        bucket_ = Bucket(pixel_);
    }
    Point2f GetPixel2D() override {
        const uint32_t count = bucket_.end - bucket_.begin;
        if (count == 0) return {0.5f, 0.5f};  // no sample here; callers stay below the count
        const uint32_t k = PermutationElement(static_cast<uint32_t>(sampleIndex_) % count, count,
                                              static_cast<uint32_t>(pixelHash_ >> 32));
        const int s = bucket_.set;
        const FixedPoint2 p = (*tables_->points[s])[tables_->index[s][bucket_.begin + k]];
        // The tile's digital shift, then the bits below the pixel's position in the tile.
        const int l = tables_->log2T;
        const uint32_t x = (p.x ^ bucket_.shift.x) << l, y = (p.y ^ bucket_.shift.y) << l;
        return {ToFloat(x * 0x1p-32), ToFloat(y * 0x1p-32)};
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
        const int s = static_cast<int>((h & 0xffff) % kPmj02bnSets);
        if (!sequences_[s] || sequences_[s]->size() < size_t(m))
            sequences_[s] = Pmj02bnSequence(s, size_t(m));  // larger sets: shared, on demand
        const FixedPoint2 p = (*sequences_[s])[size_t(j)];
        const uint64_t r = MixBits(h ^ 0x3c6ef372fe94f82bull);
        return {ToFloat((p.x ^ static_cast<uint32_t>(r >> 32)) * 0x1p-32),
                ToFloat((p.y ^ static_cast<uint32_t>(r)) * 0x1p-32)};
    }

  private:
    // A pixel's points: its tile's sequence and shift, its range in that sequence's buckets.
    struct PixelBucket {
        int set = 0;
        FixedPoint2 shift;
        uint32_t begin = 0, end = 0;
    };
    int Count() const {
        return PixelCount(std::max<int>(static_cast<int>(bucket_.end - bucket_.begin), 1));
    }
    PixelBucket Bucket(Point2i pixel) const {
        const int t = tables_->tile, l = tables_->log2T;
        const int64_t tx = FloorDiv(pixel.x, t), ty = FloorDiv(pixel.y, t);
        const uint64_t h = Hash(uint64_t(tx), uint64_t(ty), seed_, 0x706d6a42u);
        const int s = static_cast<int>((h & 0xffff) % kPmj02bnSets);
        const uint64_t r = MixBits(h);
        const FixedPoint2 sh{static_cast<uint32_t>(r >> 32), static_cast<uint32_t>(r)};
        const uint32_t lx = static_cast<uint32_t>(pixel.x - tx * t) ^ (l ? sh.x >> (32 - l) : 0);
        const uint32_t ly = static_cast<uint32_t>(pixel.y - ty * t) ^ (l ? sh.y >> (32 - l) : 0);
        const uint32_t b = ly * uint32_t(t) + lx;
        return {s, sh, tables_->start[s][b], tables_->start[s][b + 1]};
    }
    static int64_t FloorDiv(int64_t a, int64_t b) {
        int64_t q = a / b;
        return (a % b != 0 && a < 0) ? q - 1 : q;
    }

    std::shared_ptr<const PixelTables> tables_;
    std::shared_ptr<const std::vector<FixedPoint2>> sequences_[kPmj02bnSets];  // per clone
    bool cacheValid_ = false;
    Point2i cachedPixel_;
    PixelBucket bucket_;
};

}  // namespace

std::unique_ptr<Sampler> CreatePmj02bnSampler(const SamplerOptions& o, std::string* error) {
    auto tables = std::make_shared<PixelTables>();
    while (int64_t(4) << (2 * tables->log2T) <= kMaxImageTable / std::max(o.samplesPerPixel, 1))
        ++tables->log2T;
    tables->tile = 1 << tables->log2T;
    const int t = tables->tile, l = tables->log2T;
    const size_t count = size_t(t) * t * size_t(o.samplesPerPixel);
    for (int s = 0; s < kPmj02bnSets; ++s) {
        auto points = Pmj02bnSequence(s, count);
        if (points->size() < count) {
            *error = "sampler 'pmj02bn': could not generate its sequences";
            return nullptr;
        }
        tables->points[s] = points;
        std::vector<uint32_t>& start = tables->start[s];
        start.assign(size_t(t) * t + 1, 0);
        auto bucket = [&](FixedPoint2 p) {
            return l ? (p.y >> (32 - l)) * uint32_t(t) + (p.x >> (32 - l)) : 0u;
        };
        for (size_t i = 0; i < count; ++i) ++start[bucket((*points)[i]) + 1];
        for (size_t b = 0; b + 1 < start.size(); ++b) start[b + 1] += start[b];
        std::vector<uint32_t> fill(start.begin(), start.end() - 1);
        tables->index[s].assign(count, 0);
        for (size_t i = 0; i < count; ++i)
            tables->index[s][fill[bucket((*points)[i])]++] = static_cast<uint32_t>(i);
    }
    return std::make_unique<Pmj02bnSampler>(o, std::move(tables));
}

}  // namespace tessera::samplers::detail
