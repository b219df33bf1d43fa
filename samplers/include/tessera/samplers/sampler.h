#pragma once
// The runtime sampler interface (pbrt-like, random access).
//
// A render asks, for each pixel p and each sample index i < SamplesInPixel(p):
//   StartPixelSample(p, i);  GetPixel2D();  then Get1D()/Get2D() dimension by dimension.
// Every value is a pure function of (seed, pixel, sample index, dimension): asking in another
// order, from another thread or from a clone gives the same numbers. SamplesInPixel may vary
// from pixel to pixel (image-plane point sets spanning the whole film put a varying number of
// points in each pixel); the film normalises by summed filter weights, so that is unbiased.
//
// Dimensions: 0 and 1 are the image plane. GetPixel2D() always returns them and does not move
// the current dimension; Get1D()/Get2D() start at dimension max(2, dimension) as passed to
// StartPixelSample, Get2D() at dimension d returning the pair (d, d+1). Sample indices must
// be < SamplesInPixel(pixel) (larger ones wrap). The samplers are listed and created by name
// in registry.h.
//
// Trajectory splitting (thesis 5.4): an integrator that takes K integrator samples per image
// sample calls StartSplit(j, K, d) for j = 0..K-1 after the camera dimensions, d being
// CurrentDimension() at that point. From then on the values of dimension >= d come from sets
// of n*K points per pixel and dimension (n = SamplesInPixel), and image sample i owns K of
// them: with SplitMode::Partitioned the K points of every image sample are well distributed
// and so is their union (a partition of the pixel's set); with SplitMode::Independent each
// image sample gets its own well-distributed set of K points, unrelated to the others (the
// thesis's "no partition" variant). Any sampler supports both (see samplers.cpp).

#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "tessera/samplers/point.h"

namespace tessera::samplers {

// What every sampler is created from.
struct SamplerOptions {
    int samplesPerPixel = 16;   // nominal density; SamplesInPixel() averages to this
    uint64_t seed = 0;          // decorrelates whole renders
    Point2i resolution{0, 0};   // film size in pixels (image-plane point sets need it)
    // Sampler-specific options "key=value" (as after the name in "fpo-tiled:key=value,...");
    // each sampler lists the keys it accepts (registry.h), others are rejected.
    std::vector<std::string> parameters;
};

enum class SplitMode { Partitioned, Independent };

class Sampler {
  public:
    virtual ~Sampler();

    // Registry name, e.g. "sobol".
    virtual std::string Name() const = 0;
    // The nominal samples per pixel this sampler was created with.
    virtual int SamplesPerPixel() const = 0;
    // Samples that fall into this pixel; constant (== SamplesPerPixel) for most samplers.
    virtual int SamplesInPixel(Point2i pixel) const { return SamplesPerPixel(); }

    // Positions the sampler at sample `sampleIndex` of `pixel`, at `dimension`.
    virtual void StartPixelSample(Point2i pixel, int sampleIndex, int dimension = 0) = 0;
    // Values in [0, 1); each call consumes one (Get1D) or two (Get2D) dimensions.
    virtual float Get1D() = 0;
    virtual Point2f Get2D() = 0;
    // The image-plane position of the current sample, relative to the pixel's lower corner.
    // Lies in [0, 1)^2 for pixel-bound samplers; always inside the pixel.
    virtual Point2f GetPixel2D() = 0;

    // When another sampler supplies the image plane (--pixel-sampler): the number of image
    // samples the current pixel really has (call after StartPixelSample); per-pixel sets of
    // the further dimensions are then sized for it instead of this sampler's own count.
    virtual void SetPixelSampleCount(int n) = 0;

    // The dimension the next Get1D/Get2D will use.
    virtual int CurrentDimension() const = 0;
    // Moves past n dimensions without using them (a pinhole camera's lens sample, the lobe
    // choice of a one-lobe BSDF): the dimensions after them keep their values, so skipping
    // and drawing give the same image, and a sampler need not compute what nobody reads.
    virtual void SkipDimensions(int n) {
        for (int k = 0; k < n; ++k) Get1D();
    }
    // Integrator sample `split` of `splits` of the current image sample, from `dimension` on
    // (see the comment at the top). StartPixelSample ends splitting.
    virtual void StartSplit(int split, int splits, int dimension,
                            SplitMode mode = SplitMode::Partitioned) = 0;

    // An independent copy (one per render thread).
    virtual std::unique_ptr<Sampler> Clone() const = 0;
};

// Film position of an image-plane sample: pixel + offset, rounded so that it stays inside the
// pixel. (float(x) + offset alone rounds up to x + 1 for offsets within half an ulp of 1, which
// for x >= 1 happens to about 2^-24 x of all samples.)
inline Point2f PixelToFilm(Point2i pixel, Point2f offset) {
    auto inside = [](int p, float u) {
        float v = static_cast<float>(p) + u;
        const float end = static_cast<float>(p + 1);
        return v < end ? v : std::nextafter(end, static_cast<float>(p));
    };
    return {inside(pixel.x, offset.x), inside(pixel.y, offset.y)};
}

}  // namespace tessera::samplers
