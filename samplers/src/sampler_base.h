#pragma once
// Internal to tessera::samplers: the helpers and the base class every runtime sampler shares
// (samplers.cpp, tiled_samplers.cpp). Not installed.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <string>

#include "tessera/samplers/hash.h"
#include "tessera/samplers/low_discrepancy.h"
#include "tessera/samplers/sampler.h"

namespace tessera::samplers::detail {

// A sampler's options after the registry checked the keys: key -> value.
using Parameters = std::map<std::string, std::string>;

inline int Mod(int a, int n) {
    int r = a % n;
    return r < 0 ? r + n : r;
}

// (cell + jitter) / n as a float that floor(double(v) * n) puts back into `cell`. Float
// rounding of the quotient could otherwise land exactly on a stratum boundary.
inline float StratumToFloat(int cell, double jitter, int n) {
    float v = static_cast<float>((cell + jitter) / n);
    while (v > 0 && static_cast<double>(v) * n >= cell + 1) v = std::nextafter(v, 0.0f);
    while (static_cast<double>(v) * n < cell) v = std::nextafter(v, 1.0f);
    return std::min(v, kOneMinusEpsilonF);
}

inline float ToFloat(double v) { return std::min(static_cast<float>(v), kOneMinusEpsilonF); }

// The most square factorisation n = nx * ny with nx <= ny.
inline void SplitStrata(int n, int* nx, int* ny) {
    int x = static_cast<int>(std::sqrt(static_cast<double>(n)));
    while (x > 1 && n % x != 0) --x;
    *nx = std::max(x, 1);
    *ny = n / *nx;
}

// Odd constants for counter-based streams: MixBits(key + constant * counter).
constexpr uint64_t kGolden = 0x9e3779b97f4a7c15ull;
constexpr uint64_t kGolden2 = 0xd1b54a32d192ed03ull;

// Jittered strata of n samples in one pixel and dimension, shuffled by `hash`: sample i gets
// stratum PermutationElement(i, n) and a jitter from the hash of (hash, i).
inline float Stratified1D(int i, int n, uint64_t hash) {
    int stratum = static_cast<int>(PermutationElement(static_cast<uint32_t>(i % n), n,
                                                      static_cast<uint32_t>(hash)));
    return StratumToFloat(stratum, HashToDouble(MixBits(hash + kGolden2 * uint64_t(i + 1))), n);
}

inline Point2f Stratified2D(int i, int n, int nx, int ny, uint64_t hash) {
    int stratum = static_cast<int>(PermutationElement(static_cast<uint32_t>(i % n), n,
                                                      static_cast<uint32_t>(hash)));
    uint64_t j = MixBits(hash + kGolden2 * uint64_t(i + 1));
    double jx = static_cast<double>(j >> 40) * 0x1p-24;
    double jy = static_cast<double>((j >> 16) & 0xffffff) * 0x1p-24;
    return {StratumToFloat(stratum % nx, jx, nx), StratumToFloat(stratum / nx, jy, ny)};
}

// State and bookkeeping every sampler shares; Derived provides Sample1D(d) and Sample2D(d).
template <typename Derived>
class SamplerBase : public Sampler {
  public:
    explicit SamplerBase(const SamplerOptions& o)
        : spp_(o.samplesPerPixel), seed_(o.seed), resolution_(o.resolution) {}

    int SamplesPerPixel() const override { return spp_; }

    void StartPixelSample(Point2i pixel, int sampleIndex, int dimension) override {
        // A render asks for all samples of a pixel in a row: hash the pixel once.
        if (!pixelHashValid_ || pixel.x != pixel_.x || pixel.y != pixel_.y) {
            pixelHash_ = Hash(PackPixel(pixel.x, pixel.y), seed_);
            pixelHashValid_ = true;
        }
        pixel_ = pixel;
        sampleIndex_ = sampleIndex;
        dimension_ = std::max(2, dimension);
        sampleHash_ = MixBits(pixelHash_ + kGolden2 * uint64_t(uint32_t(sampleIndex) + 1));
        split_ = 0;
        splits_ = 1;
        splitDimension_ = kNoSplit;
        countOverride_ = 0;
        Self().OnStartPixelSample();
    }
    void SetPixelSampleCount(int n) override { countOverride_ = std::max(n, 1); }
    int CurrentDimension() const override { return dimension_; }
    void SkipDimensions(int n) override { dimension_ += std::max(n, 0); }
    void StartSplit(int split, int splits, int dimension, SplitMode mode) override {
        splits_ = std::max(splits, 1);
        split_ = Mod(split, splits_);
        splitDimension_ = std::max(2, dimension);
        splitMode_ = mode;
        dimension_ = splitDimension_;
        splitHash_ = MixBits(sampleHash_ + kGolden * uint64_t(uint32_t(split_) + 1) + 0x51);
    }
    float Get1D() override { return Self().Sample1D(dimension_++); }
    Point2f Get2D() override {
        Point2f v = Self().Sample2D(dimension_);
        dimension_ += 2;
        return v;
    }
    Point2f GetPixel2D() override { return Self().Sample2D(0); }
    std::unique_ptr<Sampler> Clone() const override {
        return std::make_unique<Derived>(static_cast<const Derived&>(*this));
    }

  protected:
    void OnStartPixelSample() {}
    // Hash of (pixel, seed, dimension): the per-dimension randomisation of this pixel's set.
    // Split independently, every image sample has a set of its own: the hash takes the
    // sample index too.
    uint64_t DimensionHash(int d) const {
        const uint64_t h = IndependentSplit(d) ? sampleHash_ ^ 0x5bd1e995ull : pixelHash_;
        return MixBits(h + kGolden * uint64_t(d + 1));
    }
    // Hash of (pixel, seed, sample index, split, dimension).
    uint64_t SampleDimensionHash(int d) const {
        return MixBits((Split(d) ? splitHash_ : sampleHash_) + kGolden * uint64_t(d + 1));
    }

    // The set a per-pixel sampler draws dimension d from, for n image samples in the pixel:
    // its size, and the position in it of the current (image sample i, split) -- i being the
    // sampler's own (possibly permuted) image-sample index. Without splitting: n and i.
    // Partitioned: n*K points, image sample i owning the block i*K .. i*K + K-1 (samplers whose
    // blocks are well distributed -- sobol's (0,m,2)-nets, the tiled sets' interleaved tiles --
    // make each block good; the union is the whole set). Independent: K points, index split.
    bool Split(int d) const { return d >= splitDimension_; }
    // Image samples of the current pixel: `own` unless SetPixelSampleCount said otherwise.
    int PixelCount(int own) const { return countOverride_ > 0 ? countOverride_ : own; }
    bool IndependentSplit(int d) const { return Split(d) && splitMode_ == SplitMode::Independent; }
    int SetSize(int d, int n) const {
        if (!Split(d)) return n;
        return splitMode_ == SplitMode::Partitioned ? n * splits_ : splits_;
    }
    int SetIndex(int d, int i) const {
        if (!Split(d)) return i;
        return splitMode_ == SplitMode::Partitioned ? i * splits_ + split_ : split_;
    }

    int spp_;
    uint64_t seed_;
    Point2i resolution_;
    Point2i pixel_;
    int sampleIndex_ = 0;
    int dimension_ = 2;
    uint64_t pixelHash_ = 0, sampleHash_ = 0;
    bool pixelHashValid_ = false;  // pixelHash_ belongs to pixel_
    static constexpr int kNoSplit = 1 << 30;
    int split_ = 0, splits_ = 1, splitDimension_ = kNoSplit;
    SplitMode splitMode_ = SplitMode::Partitioned;
    uint64_t splitHash_ = 0;
    int countOverride_ = 0;  // SetPixelSampleCount; 0: none

  private:
    Derived& Self() { return static_cast<Derived&>(*this); }
};

}  // namespace tessera::samplers::detail
