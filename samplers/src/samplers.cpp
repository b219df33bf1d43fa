// The runtime samplers and the registry behind `--sampler NAME`.
//
// Conventions shared by every sampler here:
// - Dimensions 0 and 1 are the image plane (GetPixel2D); Get1D/Get2D start at dimension
//   max(2, dimension passed to StartPixelSample). Get2D at dimension d uses the pair (d, d+1).
// - Every value is recomputed from a hash of (pixel, dimension, seed) and the sample index, so
//   values never depend on the order they are asked for (pbrt-v4's design).
// - Floats are produced so that they stay inside the stratum they were generated for.

#include "tessera/samplers/registry.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <mutex>
#include <vector>

#include "sampler_base.h"
#include "dart_sampler.h"
#include "pmj02bn_sampler.h"
#include "tiled_samplers.h"
#include "tessera/samplers/hash.h"
#include "tessera/samplers/low_discrepancy.h"

namespace tessera::samplers {

namespace {

using namespace detail;

// ---- independent --------------------------------------------------------------------------
class IndependentSampler final : public SamplerBase<IndependentSampler> {
  public:
    using SamplerBase::SamplerBase;
    std::string Name() const override { return "independent"; }
    float Sample1D(int d) const { return HashToFloat(SampleDimensionHash(d)); }
    Point2f Sample2D(int d) const {
        uint64_t h = SampleDimensionHash(d);
        return {static_cast<float>(h >> 40) * 0x1p-24f,
                static_cast<float>((h >> 16) & 0xffffff) * 0x1p-24f};
    }
};

// ---- stratified ---------------------------------------------------------------------------
class StratifiedSampler final : public SamplerBase<StratifiedSampler> {
  public:
    explicit StratifiedSampler(const SamplerOptions& o) : SamplerBase(o) {
        SplitStrata(spp_, &nx_, &ny_);
    }
    std::string Name() const override { return "stratified"; }
    float Sample1D(int d) const {
        const int n = PixelCount(spp_);
        return Stratified1D(SetIndex(d, sampleIndex_ % n), SetSize(d, n), DimensionHash(d));
    }
    Point2f Sample2D(int d) const {
        const int n = PixelCount(spp_);
        if (!Split(d) && n == spp_)
            return Stratified2D(sampleIndex_, spp_, nx_, ny_, DimensionHash(d));
        int sx, sy;
        SplitStrata(SetSize(d, n), &sx, &sy);
        return Stratified2D(SetIndex(d, sampleIndex_ % n), SetSize(d, n), sx, sy,
                            DimensionHash(d));
    }

  private:
    int nx_ = 1, ny_ = 1;
};

// ---- halton -------------------------------------------------------------------------------
// pbrt-v4's HaltonSampler: one Halton sequence over the image. Dimensions 0 and 1 (bases 2
// and 3) are scaled by 2^j x 3^k >= min(resolution, 128) so that each pixel of a block of
// 2^j x 3^k pixels owns one residue class of indices modulo 2^j 3^k; the i-th sample of a
// pixel is found by the Chinese remainder theorem. The image plane is unscrambled (the scaling
// relies on the digits); all other dimensions use random digit permutations chosen by the
// seed. Unlike pbrt, whose pattern repeats every 128 pixels, block t of the film takes samples
// t*spp ... t*spp + spp-1 of its pixels' residue classes, so no two pixels share values.
constexpr int kMaxHaltonResolution = 128;
constexpr int kHaltonDimensions = 256;  // primes used; higher dimensions wrap to 2

void ExtendedGcd(int64_t a, int64_t b, int64_t* x, int64_t* y) {
    if (b == 0) {
        *x = 1;
        *y = 0;
        return;
    }
    int64_t d = a / b, xp, yp;
    ExtendedGcd(b, a % b, &xp, &yp);
    *x = yp;
    *y = xp - d * yp;
}

int64_t MultiplicativeInverse(int64_t a, int64_t n) {
    int64_t x, y;
    ExtendedGcd(a, n, &x, &y);
    return ((x % n) + n) % n;
}

class HaltonSampler final : public SamplerBase<HaltonSampler> {
  public:
    explicit HaltonSampler(const SamplerOptions& o) : SamplerBase(o) {
        const int res[2] = {o.resolution.x, o.resolution.y};
        for (int i = 0; i < 2; ++i) {
            int base = i == 0 ? 2 : 3, scale = 1, exp = 0;
            while (scale < std::min(res[i], kMaxHaltonResolution)) {
                scale *= base;
                ++exp;
            }
            baseScales_[i] = scale;
            baseExponents_[i] = exp;
        }
        blocksX_ = std::max(1, (res[0] + baseScales_[0] - 1) / baseScales_[0]);
        multInverse_[0] = MultiplicativeInverse(baseScales_[1], baseScales_[0]);
        multInverse_[1] = MultiplicativeInverse(baseScales_[0], baseScales_[1]);
        auto perms = std::make_shared<std::vector<DigitPermutation>>();
        perms->reserve(kHaltonDimensions);
        for (int d = 0; d < kHaltonDimensions; ++d)
            perms->emplace_back(Prime(d), Hash(o.seed, d, 0x4a17));
        permutations_ = std::move(perms);
    }
    std::string Name() const override { return "halton"; }

    void OnStartPixelSample() {
        const uint64_t stride = uint64_t(baseScales_[0]) * baseScales_[1];
        uint64_t index = 0;
        const int pm[2] = {Mod(pixel_.x, baseScales_[0]), Mod(pixel_.y, baseScales_[1])};
        if (stride > 1) {
            for (int i = 0; i < 2; ++i) {
                uint64_t offset = InverseRadicalInverse(pm[i], i == 0 ? 2 : 3, baseExponents_[i]);
                index += offset * (stride / baseScales_[i]) * multInverse_[i];
            }
            index %= stride;
        }
        // Pixels outside the film (negative or beyond) fall into blocks by floor division.
        const int64_t bx = (int64_t(pixel_.x) - pm[0]) / baseScales_[0];
        const int64_t by = (int64_t(pixel_.y) - pm[1]) / baseScales_[1];
        const uint64_t block = static_cast<uint64_t>(std::abs(by) * blocksX_ + std::abs(bx));
        haltonIndex_ = index + (block * spp_ + uint64_t(sampleIndex_ % spp_)) * stride;
    }
    // Split, integrator sample j of K uses index haltonIndex_ * K + j (both split modes).
    float Sample1D(int d) const {
        const uint64_t index = Split(d) ? haltonIndex_ * uint64_t(splits_) + uint64_t(split_)
                                        : haltonIndex_;
        return ToFloat(Permutation(d).RadicalInverse(index));
    }
    Point2f Sample2D(int d) const {
        if (d == 0) {
            // Image plane: the digits beyond the pixel's scale give the position inside it.
            return {ToFloat(RadicalInverse(2, haltonIndex_ >> baseExponents_[0])),
                    ToFloat(RadicalInverse(3, haltonIndex_ / baseScales_[1]))};
        }
        return {Sample1D(d), Sample1D(d + 1)};
    }

  private:
    const DigitPermutation& Permutation(int d) const {
        if (d >= kHaltonDimensions) d = 2 + (d - 2) % (kHaltonDimensions - 2);
        return (*permutations_)[d];
    }
    int baseScales_[2] = {1, 1}, baseExponents_[2] = {0, 0}, blocksX_ = 1;
    int64_t multInverse_[2] = {0, 0};
    uint64_t haltonIndex_ = 0;
    std::shared_ptr<const std::vector<DigitPermutation>> permutations_;  // shared by clones
};

// ---- sobol (padded (0,2)-sequence) ----------------------------------------------------------
// pbrt-v4's PaddedSobolSampler: every 2D dimension pair of a pixel is its own Owen-scrambled
// (0,2)-sequence; the sample index is shuffled per pixel and dimension so that the pairs are
// decorrelated ("padding"). For a power-of-two spp each pair is a (0,m,2)-net in every pixel.
// Split K ways (partitioned), the pixel's n*K points are the first n*K of the sequence and image
// sample i takes the block PermutationElement(i, n)*K .. +K-1: the shuffle permutes whole
// blocks, so for a power-of-two K every block is a (0,log2 K,2)-net (thesis 5.4, [KG12]).
class SobolSampler final : public SamplerBase<SobolSampler> {
  public:
    explicit SobolSampler(const SamplerOptions& o)
        : SamplerBase(o),
          mask_(PermutationMask(static_cast<uint32_t>(spp_))),
          chunked_(spp_ <= kMaxChunkedCount && mask_ + 1 == static_cast<uint32_t>(spp_)) {}
    std::string Name() const override { return "sobol"; }
    // The image sample's position in the pixel's set, once per image sample instead of one
    // integer division per dimension.
    void OnStartPixelSample() {
        UpdateIndex();
        if (cachedPixelHash_ != pixelHash_) {  // another pixel: its dimension hashes differ
            cachedPixelHash_ = pixelHash_;
            cachedDimensions_ = 0;
            chunkX_ = chunkY_ = 0;
        }
        const uint32_t chunk = index_ & ~uint32_t(kShuffledSobolBlock - 1);
        if (chunk != chunkFirst_) {  // the next 16 image samples: their values differ
            chunkFirst_ = chunk;
            chunkX_ = chunkY_ = 0;
        }
    }
    void SetPixelSampleCount(int n) override {
        SamplerBase::SetPixelSampleCount(n);
        UpdateIndex();
    }
    float Sample1D(int d) const {
        if (Chunked(d)) return Chunk(d, false)[0][index_ - chunkFirst_];
        uint64_t h = PixelDimensionHash(d);
        uint32_t index = Split(d) ? SplitIndex(h) : PermutedIndex(h);
        return FixedToUnitFloat(FastOwenSobol32(index, 0, ScrambleX(h)));
    }
    Point2f Sample2D(int d) const {
        if (Chunked(d)) {
            const uint32_t k = index_ - chunkFirst_;
            const auto& xy = Chunk(d, true);
            return {xy[0][k], xy[1][k]};
        }
        uint64_t h = PixelDimensionHash(d);
        uint32_t index = Split(d) ? SplitIndex(h) : PermutedIndex(h);
        return {FixedToUnitFloat(FastOwenSobol32(index, 0, ScrambleX(h))),
                FixedToUnitFloat(FastOwenSobol32(index, 1, ScrambleY(h)))};
    }

  private:
    // The seeds a dimension's hash h gives: the index permutation's (its low half), the x and
    // the y scramble's (its high half, and the high half of an odd multiple).
    static uint32_t PermutationSeed(uint64_t h) { return uint32_t(h); }
    static uint32_t ScrambleX(uint64_t h) { return uint32_t(h >> 32); }
    static uint32_t ScrambleY(uint64_t h) { return static_cast<uint32_t>((h * kGolden2) >> 32); }

    // Without splitting, for a power-of-two count up to kMaxChunkedCount: the values of a
    // dimension computed for 16 image samples of the pixel at once on first use
    // (ShuffledFastOwenSobolBlock), then looked up by the others. The same values as the
    // computation one at a time below; image samples come in order, so a chunk is filled once.
    static constexpr int kMaxChunkedCount = 256;
    bool Chunked(int d) const {
        return chunked_ && count_ == spp_ && d < kCachedDimensions && !Split(d);
    }
    // The chunk's x values of dimension d ([0]), and its y values ([1]) too if `both`.
    using ChunkValues = float[2][kShuffledSobolBlock];
    const ChunkValues& Chunk(int d, bool both) const {
        const uint64_t bit = uint64_t(1) << d;
        if (!(chunkX_ & bit) || (both && !(chunkY_ & bit))) {
            const uint64_t h = PixelDimensionHash(d);
            ShuffledFastOwenSobolBlock(chunk_[d][0], both ? chunk_[d][1] : nullptr, chunkFirst_,
                                       mask_, PermutationSeed(h), ScrambleX(h), ScrambleY(h));
            chunkX_ |= bit;
            if (both) chunkY_ |= bit;
        }
        return chunk_[d];
    }

    // DimensionHash(d), kept per pixel for the first 64 dimensions: every image sample of a
    // pixel draws the same dimensions with the same hashes (unless split independently,
    // where the hash takes the sample too).
    uint64_t PixelDimensionHash(int d) const {
        if (d >= kCachedDimensions || d < 0 || IndependentSplit(d)) return DimensionHash(d);
        const uint64_t bit = uint64_t(1) << d;
        if (!(cachedDimensions_ & bit)) {
            dimensionHash_[d] = DimensionHash(d);
            cachedDimensions_ |= bit;
        }
        return dimensionHash_[d];
    }
    void UpdateIndex() {
        count_ = PixelCount(spp_);
        index_ = static_cast<uint32_t>(sampleIndex_ % count_);
    }
    uint32_t PermutedIndex(uint64_t h) const {
        const int n = count_;
        const uint32_t i = index_;
        if (n == spp_)
            return PermutationElementMasked(i, static_cast<uint32_t>(n), mask_, PermutationSeed(h));
        return PermutationElement(i, static_cast<uint32_t>(n), PermutationSeed(h));
    }
    uint32_t SplitIndex(uint64_t h) const {
        const uint32_t k = static_cast<uint32_t>(splits_);
        if (splitMode_ == SplitMode::Independent)
            return PermutationElement(static_cast<uint32_t>(split_), k, PermutationSeed(h));
        return PermutedIndex(h) * k + static_cast<uint32_t>(split_);
    }

    uint32_t mask_;  // PermutationMask(spp_)
    int count_ = 1;       // PixelCount(spp_), set by UpdateIndex
    uint32_t index_ = 0;  // sampleIndex_ % count_
    static constexpr int kCachedDimensions = 64;
    uint64_t cachedPixelHash_ = 0;             // the pixel hash the cache belongs to
    mutable uint64_t cachedDimensions_ = 0;    // bit d: dimensionHash_[d] is valid
    mutable uint64_t dimensionHash_[kCachedDimensions] = {};
    bool chunked_;                 // spp_ a power of two <= kMaxChunkedCount
    uint32_t chunkFirst_ = ~0u;    // first image sample of the chunk in chunk_
    mutable uint64_t chunkX_ = 0, chunkY_ = 0;  // bit d: chunk_[d][0] (x), chunk_[d][1] (y) valid
    mutable ChunkValues chunk_[kCachedDimensions] = {};
};

// ---- zsobol -------------------------------------------------------------------------------
// pbrt-v4's ZSobolSampler (Ahmed and Wonka 2020): one global Sobol sequence whose indices are
// assigned to pixels in Morton (Z) order, spp consecutive indices per pixel, with the base-4
// digits of the index randomly permuted per dimension (each digit's permutation chosen by the
// digits above it). Pixels then receive blocks of the sequence that are well spread over the
// image, and each pixel's block of 2^m points is a (0,m,2)-net in every 2D dimension.
uint64_t LeftShift2(uint64_t x) {
    x &= 0xffffffff;
    x = (x ^ (x << 16)) & 0x0000ffff0000ffffull;
    x = (x ^ (x << 8)) & 0x00ff00ff00ff00ffull;
    x = (x ^ (x << 4)) & 0x0f0f0f0f0f0f0f0full;
    x = (x ^ (x << 2)) & 0x3333333333333333ull;
    x = (x ^ (x << 1)) & 0x5555555555555555ull;
    return x;
}

uint64_t EncodeMorton2(uint32_t x, uint32_t y) { return (LeftShift2(y) << 1) | LeftShift2(x); }

int Log2Ceil(uint64_t v) {
    int r = 0;
    while ((uint64_t(1) << r) < v) ++r;
    return r;
}

class ZSobolSampler final : public SamplerBase<ZSobolSampler> {
  public:
    explicit ZSobolSampler(const SamplerOptions& o) : SamplerBase(o) {
        log2Spp_ = Log2Ceil(static_cast<uint64_t>(spp_));
        int log2Res = Log2Ceil(static_cast<uint64_t>(std::max(o.resolution.x, o.resolution.y)));
        nBase4Digits_ = log2Res + (log2Spp_ + 1) / 2;
    }
    std::string Name() const override { return "zsobol"; }

    void OnStartPixelSample() {
        const int res = 1 << (nBase4Digits_ - (log2Spp_ + 1) / 2);
        uint64_t morton = EncodeMorton2(static_cast<uint32_t>(Mod(pixel_.x, res)),
                                        static_cast<uint32_t>(Mod(pixel_.y, res)));
        mortonIndex_ = (morton << log2Spp_) | static_cast<uint64_t>(sampleIndex_ % (1 << log2Spp_));
    }
    float Sample1D(int d) const {
        uint64_t index = SplitIndex(d);
        uint64_t h = Hash(d, seed_);
        return FixedToUnitFloat(FastOwenSobol32(uint32_t(index), 0, uint32_t(h)));
    }
    Point2f Sample2D(int d) const {
        uint64_t index = SplitIndex(d);
        uint64_t h = Hash(d, seed_);
        // Dimension 0 of the Sobol sequence only sees the low 32 bits of the index.
        return {FixedToUnitFloat(FastOwenSobol32(uint32_t(index), 0, uint32_t(h))),
                FixedToUnitFloat(FastOwenScramble32(Sobol32Index64(index, 1), uint32_t(h >> 32)))};
    }

  private:
    // Split K ways, the pixel's block of the sequence grows K-fold: integrator sample j of
    // image sample i takes index (permuted index of i) * K + j (both split modes).
    uint64_t SplitIndex(int d) const {
        const uint64_t index = SampleIndex(d);
        return Split(d) ? index * uint64_t(splits_) + uint64_t(split_) : index;
    }
    // The Morton index with each base-4 digit permuted by a choice among the 24 permutations
    // of {0,1,2,3}, keyed by the digits above it, the dimension and the seed.
    uint64_t SampleIndex(int dimension) const {
        static const uint8_t kPermutations[24][4] = {
            {0, 1, 2, 3}, {0, 1, 3, 2}, {0, 2, 1, 3}, {0, 2, 3, 1}, {0, 3, 2, 1}, {0, 3, 1, 2},
            {1, 0, 2, 3}, {1, 0, 3, 2}, {1, 2, 0, 3}, {1, 2, 3, 0}, {1, 3, 2, 0}, {1, 3, 0, 2},
            {2, 1, 0, 3}, {2, 1, 3, 0}, {2, 0, 1, 3}, {2, 0, 3, 1}, {2, 3, 0, 1}, {2, 3, 1, 0},
            {3, 1, 2, 0}, {3, 1, 0, 2}, {3, 2, 1, 0}, {3, 2, 0, 1}, {3, 0, 2, 1}, {3, 0, 1, 2}};
        const bool oddLog2 = log2Spp_ & 1;  // then the last digit is a single bit
        const uint64_t dimSeed = Hash(dimension, seed_, 0x2e0b);
        uint64_t index = 0;
        const int lastDigit = oddLog2 ? 1 : 0;
        for (int i = nBase4Digits_ - 1; i >= lastDigit; --i) {
            int shift = 2 * i - (oddLog2 ? 1 : 0);
            int digit = static_cast<int>((mortonIndex_ >> shift) & 3);
            uint64_t higher = mortonIndex_ >> (shift + 2);
            int p = static_cast<int>((MixBits(higher ^ dimSeed) >> 24) % 24);
            index |= uint64_t(kPermutations[p][digit]) << shift;
        }
        if (oddLog2) {
            uint64_t bit = mortonIndex_ & 1;
            index |= bit ^ (MixBits((mortonIndex_ >> 1) ^ dimSeed) & 1);
        }
        return index;
    }

    int log2Spp_ = 0, nBase4Digits_ = 0;
    uint64_t mortonIndex_ = 0;
};

// ---- cmj ----------------------------------------------------------------------------------
// Kensler's correlated multi-jittered sampling (2013; Mitsuba's `multijitter`): n = m x k
// samples (the most square factorisation of the set size) whose cells form an m x k grid and
// which are at the same time one per column of the fine n x n grid and one per row of it
// (multi-jittered), the sub-cell offsets shuffled per row and per column of the grid
// ("correlated": one permutation per axis, not one per cell). Every pixel and dimension pair
// gets its own pattern (pattern seed = DimensionHash), and sample i takes cell
// PermutationElement(i, n): each sample is uniform over [0,1)^2, so estimates are unbiased.
// 1D dimensions: jittered strata (as `stratified`).
class CmjSampler final : public SamplerBase<CmjSampler> {
  public:
    using SamplerBase::SamplerBase;
    std::string Name() const override { return "cmj"; }
    float Sample1D(int d) const {
        const int n = PixelCount(spp_);
        return Stratified1D(SetIndex(d, sampleIndex_ % n), SetSize(d, n), DimensionHash(d));
    }
    Point2f Sample2D(int d) const {
        const int n = SetSize(d, PixelCount(spp_));
        const int i = SetIndex(d, sampleIndex_ % PixelCount(spp_));
        int m, k;  // m columns, k rows of cells
        SplitStrata(n, &m, &k);
        const uint64_t p = DimensionHash(d);
        const uint32_t p32 = static_cast<uint32_t>(p), q32 = static_cast<uint32_t>(p >> 32);
        const uint32_t s = PermutationElement(static_cast<uint32_t>(i), uint32_t(n), p32 ^ 0x51633e2du);
        const uint32_t col = s % uint32_t(m), row = s / uint32_t(m);
        // Offsets inside the cell: the row's permutation of columns gives x's fine stratum,
        // the column's permutation of rows gives y's.
        const uint32_t sx = PermutationElement(col, uint32_t(m), q32 * 0xa511e9b3u);
        const uint32_t sy = PermutationElement(row, uint32_t(k), q32 * 0x63d83595u);
        const uint64_t j = MixBits(p + kGolden2 * uint64_t(s + 1));
        const double jx = static_cast<double>(j >> 40) * 0x1p-24;
        const double jy = static_cast<double>((j >> 16) & 0xffffff) * 0x1p-24;
        // x in fine column col*k + sy of n, y in fine row row*m + sx of n.
        return {StratumToFloat(int(col * uint32_t(k) + sy), jx, n),
                StratumToFloat(int(row * uint32_t(m) + sx), jy, n)};
    }
};

// ---- global-jitter ------------------------------------------------------------------------
// Jittered strata over the whole image plane, independent of pixel boundaries: the film is
// covered by (W a) x (H b) cells of a x b per pixel area (a b = spp), shifted as a whole by a
// seeded offset and wrapped around the image, one uniform point per cell. A cell straddles
// pixels, so a pixel gets a varying number of points: spp on average, between (a-1)(b-1) and
// (a+1)(b+1) — so possibly none when a = 1 (spp < 4 or prime), which the film must handle.
// Sample i of pixel p is the i-th such point in the order of the cells. The other dimensions
// are per-pixel jittered strata of SamplesInPixel(p) samples (like `stratified`).
class GlobalJitterSampler final : public SamplerBase<GlobalJitterSampler> {
  public:
    explicit GlobalJitterSampler(const SamplerOptions& o) : SamplerBase(o) {
        SplitStrata(spp_, &a_, &b_);
        nx_ = int64_t(resolution_.x) * a_;
        ny_ = int64_t(resolution_.y) * b_;
        uint64_t h = Hash(seed_, 0x6a09e667);
        shiftX_ = HashToDouble(h);
        shiftY_ = HashToDouble(MixBits(h));
    }
    std::string Name() const override { return "global-jitter"; }

    int SamplesInPixel(Point2i pixel) const override {
        int n = 0;
        ForEachPoint(Wrap(pixel), [&](double, double) { ++n; });
        return n;
    }

    void OnStartPixelSample() {
        Point2i p = Wrap(pixel_);
        if (!cacheValid_ || !(p == cachedPixel_)) {
            cachedPoints_.clear();
            ForEachPoint(p, [&](double x, double y) { cachedPoints_.push_back({x, y}); });
            cachedPixel_ = p;
            cacheValid_ = true;
            count_ = static_cast<int>(cachedPoints_.size());
            SplitStrata(std::max(count_, 1), &cx_, &cy_);
        }
    }
    Point2f GetPixel2D() override {
        if (count_ == 0) return {0.5f, 0.5f};  // no sample here: callers ask only below count
        const Point2d& q = cachedPoints_[sampleIndex_ % count_];
        return {static_cast<float>(q.x), static_cast<float>(q.y)};
    }
    float Sample1D(int d) const {
        const int n = PixelCount(std::max(count_, 1));
        return Stratified1D(SetIndex(d, sampleIndex_ % n), SetSize(d, n), DimensionHash(d));
    }
    Point2f Sample2D(int d) const {
        const int n = PixelCount(std::max(count_, 1));
        if (!Split(d) && n == std::max(count_, 1)) return Stratified2D(sampleIndex_, n, cx_, cy_, DimensionHash(d));
        int sx, sy;
        SplitStrata(SetSize(d, n), &sx, &sy);
        return Stratified2D(SetIndex(d, sampleIndex_ % n), SetSize(d, n), sx, sy,
                            DimensionHash(d));
    }

  private:
    Point2i Wrap(Point2i p) const { return {Mod(p.x, resolution_.x), Mod(p.y, resolution_.y)}; }

    // Calls f(x, y) (offsets inside the pixel, as floats already in [0, 1)) for every point
    // falling into pixel p, in cell order. Candidates: the a+1 cell columns and b+1 rows
    // whose shifted extent can reach the pixel.
    template <typename F>
    void ForEachPoint(Point2i p, F&& f) const {
        const int64_t colsN = std::min<int64_t>(a_ + 1, nx_), rowsN = std::min<int64_t>(b_ + 1, ny_);
        for (int64_t r = 0; r < rowsN; ++r) {
            int64_t cy = ModL(int64_t(p.y) * b_ - 1 + r, ny_);
            for (int64_t c = 0; c < colsN; ++c) {
                int64_t cx = ModL(int64_t(p.x) * a_ - 1 + c, nx_);
                uint64_t h = Hash(seed_, cx, cy);
                // Position in cell units: cell + shift + jitter, shift + jitter in [0, 2).
                double fx = shiftX_ + static_cast<double>(h >> 40) * 0x1p-24;
                double fy = shiftY_ + static_cast<double>((h >> 16) & 0xffffff) * 0x1p-24;
                int64_t ix = ModL(cx + static_cast<int64_t>(fx), nx_);
                int64_t iy = ModL(cy + static_cast<int64_t>(fy), ny_);
                if (ix / a_ != p.x || iy / b_ != p.y) continue;
                f(static_cast<double>(StratumToFloat(static_cast<int>(ix % a_), fx - std::floor(fx), a_)),
                  static_cast<double>(StratumToFloat(static_cast<int>(iy % b_), fy - std::floor(fy), b_)));
            }
        }
    }
    static int64_t ModL(int64_t v, int64_t n) {
        int64_t r = v % n;
        return r < 0 ? r + n : r;
    }

    int a_ = 1, b_ = 1;       // strata per pixel in x and y
    int64_t nx_ = 0, ny_ = 0;  // strata over the image
    double shiftX_ = 0, shiftY_ = 0;
    // Cache of the current pixel's points (per clone; values do not depend on it).
    bool cacheValid_ = false;
    Point2i cachedPixel_;
    std::vector<Point2d> cachedPoints_;
    int count_ = 0, cx_ = 1, cy_ = 1;
};

// ---- pixel sampler + sampler ---------------------------------------------------------------
// --pixel-sampler: the image plane (SamplesInPixel, GetPixel2D) of one sampler, every further
// dimension of another, which is told each pixel's real sample count.
class CombinedSampler final : public Sampler {
  public:
    CombinedSampler(std::unique_ptr<Sampler> pixel, std::unique_ptr<Sampler> rest)
        : pixel_(std::move(pixel)), rest_(std::move(rest)) {}
    std::string Name() const override { return pixel_->Name() + "+" + rest_->Name(); }
    int SamplesPerPixel() const override { return pixel_->SamplesPerPixel(); }
    int SamplesInPixel(Point2i p) const override { return pixel_->SamplesInPixel(p); }
    void StartPixelSample(Point2i pixel, int sampleIndex, int dimension) override {
        if (!countValid_ || !(pixel == countPixel_)) {
            count_ = pixel_->SamplesInPixel(pixel);
            countPixel_ = pixel;
            countValid_ = true;
        }
        pixel_->StartPixelSample(pixel, sampleIndex, 0);
        rest_->StartPixelSample(pixel, sampleIndex, dimension);
        rest_->SetPixelSampleCount(count_);
    }
    void SetPixelSampleCount(int n) override { rest_->SetPixelSampleCount(n); }
    float Get1D() override { return rest_->Get1D(); }
    Point2f Get2D() override { return rest_->Get2D(); }
    Point2f GetPixel2D() override { return pixel_->GetPixel2D(); }
    int CurrentDimension() const override { return rest_->CurrentDimension(); }
    void SkipDimensions(int n) override { rest_->SkipDimensions(n); }
    void StartSplit(int split, int splits, int dimension, SplitMode mode) override {
        rest_->StartSplit(split, splits, dimension, mode);
    }
    std::unique_ptr<Sampler> Clone() const override {
        return std::make_unique<CombinedSampler>(pixel_->Clone(), rest_->Clone());
    }

  private:
    std::unique_ptr<Sampler> pixel_, rest_;
    bool countValid_ = false;
    Point2i countPixel_;
    int count_ = 1;
};

// ---- the registry ---------------------------------------------------------------------------
struct Entry {
    SamplerInfo info;
    bool needsResolution;
    std::function<std::unique_ptr<Sampler>(const SamplerOptions&, const Parameters&,
                                           std::string*)>
        create;
};

template <typename T>
std::unique_ptr<Sampler> Make(const SamplerOptions& o, const Parameters&, std::string*) {
    return std::make_unique<T>(o);
}

const std::vector<Entry>& Table() {
    static const std::vector<Entry> table = {
        {{"sobol", "Owen-scrambled (0,2)-sequence per dimension pair, shuffled per pixel "
                   "(pbrt's PaddedSobol); default", {}, ""},
         false, Make<SobolSampler>},
        {{"zsobol", "one Owen-scrambled Sobol sequence over the image in Morton order, "
                    "base-4 digit permutations (pbrt's ZSobol)", {}, ""},
         true, Make<ZSobolSampler>},
        {{"halton", "one Halton sequence over the image (pbrt's pixel scaling), random digit "
                    "permutations", {}, ""},
         true, Make<HaltonSampler>},
        {{"stratified", "jittered strata per pixel (nx*ny = spp, 1D: spp strata), shuffled per "
                        "pixel and dimension", {}, ""},
         false, Make<StratifiedSampler>},
        {{"cmj", "Kensler's correlated multi-jittered sampling per pixel and dimension pair "
                 "(Mitsuba's multijitter)", {}, ""},
         false, Make<CmjSampler>},
        {{"pmj02bn", "progressive multi-jittered (0,2) sequences with blue-noise selection "
                     "(Christensen et al. 2018; pbrt's PMJ02BN): image plane over tiles of pixels, "
                     "digitally shifted", {}, ""},
         false,
         [](const SamplerOptions& o, const Parameters&, std::string* e) {
             return CreatePmj02bnSampler(o, e);
         }},
        {{"independent", "uniform random values, independent per pixel, sample and dimension",
          {}, ""},
         false, Make<IndependentSampler>},
        {{"global-jitter", "jittered strata over the whole image plane, across pixel borders: "
                           "samples per pixel vary", {}, ""},
         true, Make<GlobalJitterSampler>},
        {{"fpo-tiled", "image plane: one corner tiling of FPO tiles over the film (spp per pixel "
                       "on average); further dimensions: per-pixel toroidal tiled sets, "
                       "Cranley-Patterson rotated (thesis 5.3, 5.4)",
          TiledSamplerOptions(TileSetMethod::Fpo), ""},
         true,
         [](const SamplerOptions& o, const Parameters& p, std::string* e) {
             return CreateTiledSampler(TileSetMethod::Fpo, o, p, e);
         }},
        {{"fpo-periodic", "as fpo-tiled with one FPO tile repeated over the film (tiling=periodic; "
                          "the thesis's Fig. 5.14 first column)",
          [] {
              auto o = TiledSamplerOptions(TileSetMethod::Fpo);
              o.erase(std::remove_if(o.begin(), o.end(),
                                     [](const SamplerOptionInfo& i) { return i.key == "tiling"; }),
                      o.end());
              return o;
          }(), ""},
         true,
         [](const SamplerOptions& o, const Parameters& p, std::string* e) {
             Parameters q = p;
             q["periodic"] = "on";
             return CreateTiledSampler(TileSetMethod::Fpo, o, q, e);
         }},
        {{"ccvt-tiled", "as fpo-tiled, but the further dimensions from capacity-constrained "
                        "(CCVT) tiles (the thesis's 5.4)",
          TiledSamplerOptions(TileSetMethod::Ccvt), ""},
         true,
         [](const SamplerOptions& o, const Parameters& p, std::string* e) {
             return CreateTiledSampler(TileSetMethod::Ccvt, o, p, e);
         }},
        {{"fpo", "untiled reference: one FPO set over the whole film (points=FILE, built and "
                 "cached by the tool), further dimensions as fpo-tiled (Fig. 5.13)",
          FilmWideSamplerOptions(TileSetMethod::Fpo), "fpo"},
         true,
         [](const SamplerOptions& o, const Parameters& p, std::string* e) {
             return CreateFilmWideSampler(TileSetMethod::Fpo, o, p, e);
         }},
        {{"ccvt", "untiled reference: one capacity-constrained set over the whole film "
                  "(points=FILE, built and cached by the tool), further dimensions as ccvt-tiled",
          FilmWideSamplerOptions(TileSetMethod::Ccvt), "ccvt"},
         true,
         [](const SamplerOptions& o, const Parameters& p, std::string* e) {
             return CreateFilmWideSampler(TileSetMethod::Ccvt, o, p, e);
         }},
        {{"dart", "dart throwing (Poisson disk, relative radius 0.75): one set over the whole "
                  "film, per-pixel toroidal dart sets Cranley-Patterson rotated for the rest",
          DartSamplerOptions(), ""},
         true, CreateDartSampler},
    };
    return table;
}

// "name:k=v,k=v" -> name and "k=v" items.
void SplitSpec(const std::string& spec, std::string* name, std::vector<std::string>* items) {
    const size_t colon = spec.find(':');
    *name = spec.substr(0, colon);
    if (colon == std::string::npos) return;
    size_t start = colon + 1;
    while (start <= spec.size()) {
        size_t comma = spec.find(',', start);
        items->push_back(spec.substr(start, comma == std::string::npos ? comma : comma - start));
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
}

}  // namespace

const std::vector<SamplerInfo>& ListSamplers() {
    static const std::vector<SamplerInfo> infos = [] {
        std::vector<SamplerInfo> v;
        for (const Entry& e : Table()) v.push_back(e.info);
        return v;
    }();
    return infos;
}

std::unique_ptr<Sampler> CreateSampler(const std::string& spec, const SamplerOptions& options,
                                       std::string* error) {
    auto fail = [&](const std::string& message) {
        if (error) *error = message;
        return std::unique_ptr<Sampler>();
    };
    std::string name;
    std::vector<std::string> items;
    SplitSpec(spec, &name, &items);
    items.insert(items.end(), options.parameters.begin(), options.parameters.end());
    const Entry* entry = nullptr;
    for (const Entry& e : Table())
        if (e.info.name == name) entry = &e;
    if (!entry) {
        std::string valid;
        for (const Entry& e : Table()) valid += (valid.empty() ? "" : ", ") + e.info.name;
        return fail("unknown sampler '" + name + "' (valid: " + valid + ")");
    }
    Parameters parameters;
    for (const std::string& item : items) {
        const size_t eq = item.find('=');
        const std::string key = item.substr(0, eq);
        bool known = false;
        for (const SamplerOptionInfo& o : entry->info.options) known |= o.key == key;
        if (!known) {
            std::string valid;
            for (const SamplerOptionInfo& o : entry->info.options)
                valid += (valid.empty() ? "" : ", ") + o.key;
            return fail("sampler '" + name + "': unknown option '" + key + "' (" +
                        (valid.empty() ? std::string("it takes no options")
                                       : "valid: " + valid) + ")");
        }
        if (eq == std::string::npos || eq + 1 == item.size())
            return fail("sampler '" + name + "': option '" + key + "' needs a value (" + key +
                        "=VALUE)");
        if (parameters.count(key))
            return fail("sampler '" + name + "': option '" + key + "' given twice");
        parameters[key] = item.substr(eq + 1);
    }
    constexpr int kMaxSpp = 1 << 20;
    if (options.samplesPerPixel < 1 || options.samplesPerPixel > kMaxSpp)
        return fail("samples per pixel must be in [1, " + std::to_string(kMaxSpp) + "], got " +
                    std::to_string(options.samplesPerPixel));
    if (options.resolution.x < 0 || options.resolution.y < 0 ||
        (entry->needsResolution && (options.resolution.x == 0 || options.resolution.y == 0)))
        return fail("sampler '" + name + "' needs a positive film resolution, got " +
                    std::to_string(options.resolution.x) + "x" +
                    std::to_string(options.resolution.y));
    if (options.resolution.x > (1 << 24) || options.resolution.y > (1 << 24))
        return fail("film resolution too large for the samplers (max 16777216 per side)");
    // Index spaces of the image-plane sequences must fit in 64 bits.
    const uint64_t w = static_cast<uint64_t>(std::max(options.resolution.x, 1));
    const uint64_t h = static_cast<uint64_t>(std::max(options.resolution.y, 1));
    const uint64_t spp = static_cast<uint64_t>(options.samplesPerPixel);
    if (name == "zsobol" &&
        2 * Log2Ceil(std::max(w, h)) + Log2Ceil(spp) + 1 > 64)
        return fail("zsobol: film resolution x samples per pixel too large for a 64-bit index");
    if (name == "halton" && (w / 128 + 1) * (h / 243 + 1) * spp > (uint64_t(1) << 48))
        return fail("halton: film resolution x samples per pixel too large for a 64-bit index");
    return entry->create(options, parameters, error);
}

namespace {
// Function-local statics: a provider may be installed from another translation unit's static
// initialiser, before this one's globals would be constructed.
std::mutex& ProviderMutex() {
    static std::mutex m;
    return m;
}
FilmPointSetProvider& Provider() {
    static FilmPointSetProvider p;
    return p;
}
}  // namespace

void SetFilmPointSetProvider(FilmPointSetProvider p) {
    std::lock_guard<std::mutex> lock(ProviderMutex());
    Provider() = std::move(p);
}

namespace detail {
std::string ProvideFilmPointSet(const std::string& method, uint64_t count, uint64_t seed,
                                std::string* error) {
    FilmPointSetProvider p;
    {
        std::lock_guard<std::mutex> lock(ProviderMutex());
        p = Provider();
    }
    if (!p) {
        *error = "needs points=FILE, a film-wide " + method +
                 " point set (the tessera tool builds and caches one)";
        return "";
    }
    return p(method, count, seed, error);
}
}  // namespace detail

std::unique_ptr<Sampler> CombineSamplers(std::unique_ptr<Sampler> pixel,
                                         std::unique_ptr<Sampler> rest) {
    return std::make_unique<CombinedSampler>(std::move(pixel), std::move(rest));
}

}  // namespace tessera::samplers
