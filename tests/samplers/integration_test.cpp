// Unbiasedness and error of every sampler on analytic 2D integrands (no renderer): a disk
// (Heaviside), a soft Gaussian, a bilinear ramp and edges at random orientations (as utk's
// integration tests), through Get2D at dimension pairs 2 and 10 of pixels that hold n = 16, 64
// and 256 samples. Over S seeds: the mean estimate must lie within 4 standard errors of the
// integral; the RMS error is printed as a table (the docs quote it). The image plane is
// checked separately: Σ f(film position / resolution) / (spp · pixels) over every sample of
// the film is unbiased for the same integrands over the film.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "tessera/samplers/hash.h"
#include "tessera/samplers/registry.h"

using namespace tessera::samplers;

namespace {

struct Integrand {
    std::string name;
    std::function<double(double, double)> f;
    double integral;
    bool smooth;
};

// Area of {p in [0,1]^2 : (p - c) . n > 0}: the unit square clipped by a half-plane.
double HalfPlaneArea(double cx, double cy, double nx, double ny) {
    std::vector<std::pair<double, double>> poly = {{0, 0}, {1, 0}, {1, 1}, {0, 1}}, out;
    auto side = [&](const std::pair<double, double>& p) {
        return (p.first - cx) * nx + (p.second - cy) * ny;
    };
    for (size_t i = 0; i < poly.size(); ++i) {
        auto a = poly[i], b = poly[(i + 1) % poly.size()];
        double sa = side(a), sb = side(b);
        if (sa > 0) out.push_back(a);
        if ((sa > 0) != (sb > 0)) {
            double t = sa / (sa - sb);
            out.push_back({a.first + t * (b.first - a.first), a.second + t * (b.second - a.second)});
        }
    }
    double area = 0;
    for (size_t i = 0; i < out.size(); ++i) {
        auto a = out[i], b = out[(i + 1) % out.size()];
        area += a.first * b.second - b.first * a.second;
    }
    return std::abs(area) / 2;
}

std::vector<Integrand> Integrands() {
    std::vector<Integrand> v;
    const double r = 0.3;
    v.push_back({"disk", [r](double x, double y) {
                     return (x - 0.5) * (x - 0.5) + (y - 0.5) * (y - 0.5) < r * r ? 1.0 : 0.0;
                 },
                 M_PI * r * r, false});
    const double s = 0.15;
    const double e = std::erf(0.5 / (s * std::sqrt(2.0)));
    v.push_back({"gaussian",
                 [s](double x, double y) {
                     return std::exp(-((x - 0.5) * (x - 0.5) + (y - 0.5) * (y - 0.5)) / (2 * s * s));
                 },
                 2 * M_PI * s * s * e * e, true});
    v.push_back({"bilinear", [](double x, double y) { return x * y; }, 0.25, true});
    // Edges: four fixed random orientations and offsets (fixed so that the table is stable).
    for (int k = 0; k < 4; ++k) {
        const uint64_t h = Hash(0xed6e, k);
        const double angle = HashToDouble(h) * 2 * M_PI;
        const double cx = 0.25 + 0.5 * HashToDouble(MixBits(h)),
                     cy = 0.25 + 0.5 * HashToDouble(MixBits(h + 1));
        const double nx = std::cos(angle), ny = std::sin(angle);
        v.push_back({"edge" + std::to_string(k),
                     [=](double x, double y) { return (x - cx) * nx + (y - cy) * ny > 0 ? 1.0 : 0.0; },
                     HalfPlaneArea(cx, cy, nx, ny), false});
    }
    return v;
}

std::unique_ptr<Sampler> Make(const std::string& name, int spp, uint64_t seed, Point2i res) {
    SamplerOptions o;
    o.samplesPerPixel = spp;
    o.seed = seed;
    o.resolution = res;
    std::string error;
    auto s = CreateSampler(name, o, &error);
    EXPECT_TRUE(s) << name << ": " << error;
    return s;
}

// A pixel holding exactly n samples (samplers with a varying count: searched on the film).
bool FindPixel(const Sampler& s, int n, Point2i res, Point2i* out) {
    for (int y = 0; y < res.y; ++y)
        for (int x = 0; x < res.x; ++x)
            if (s.SamplesInPixel({x, y}) == n) return *out = {x, y}, true;
    return false;
}

struct Result {
    double rms = 0, bias = 0, stderr_ = 0;
};

constexpr int kSeeds = 96;

// Per sampler, n, dimension pair: RMS error and bias per integrand.
std::map<std::string, Result> Measure(const std::string& sampler, int n, int dimension,
                                      const std::vector<Integrand>& fs) {
    // dart builds its film-wide set per sampler (16 x 16 x 256 points: ~0.3 s CPU); a smaller
    // film still holds pixels with exactly n samples and keeps the test's cost down.
    const Point2i res = sampler == "dart" ? Point2i{8, 8} : Point2i{16, 16};
    std::vector<std::vector<double>> estimates(fs.size());
    for (int seed = 0; seed < kSeeds; ++seed) {
        auto s = Make(sampler, n, 1000 + seed, res);
        Point2i pixel{seed % res.x, (seed / res.x) % res.y};
        if (s->SamplesInPixel(pixel) != n && !FindPixel(*s, n, res, &pixel)) continue;
        std::vector<double> sum(fs.size(), 0.0);
        for (int i = 0; i < n; ++i) {
            s->StartPixelSample(pixel, i, dimension);
            Point2f p = s->Get2D();
            for (size_t k = 0; k < fs.size(); ++k) sum[k] += fs[k].f(p.x, p.y);
        }
        for (size_t k = 0; k < fs.size(); ++k) estimates[k].push_back(sum[k] / n);
    }
    std::map<std::string, Result> out;
    for (size_t k = 0; k < fs.size(); ++k) {
        const std::vector<double>& e = estimates[k];
        EXPECT_GE(e.size(), size_t(kSeeds / 2)) << sampler << " n " << n << ": pixels with n samples";
        double mean = 0, sq = 0, var = 0;
        for (double v : e) {
            mean += v;
            sq += (v - fs[k].integral) * (v - fs[k].integral);
        }
        mean /= e.size();
        for (double v : e) var += (v - mean) * (v - mean);
        var /= std::max<size_t>(e.size() - 1, 1);
        Result r;
        r.rms = std::sqrt(sq / e.size());
        r.bias = mean - fs[k].integral;
        r.stderr_ = std::sqrt(var / e.size());
        out[fs[k].name] = r;
    }
    return out;
}

}  // namespace

TEST(AnalyticIntegrands, EverySamplerUnbiasedAndTheRmsTable) {
    const std::vector<Integrand> fs = Integrands();
    std::vector<std::string> names;
    for (const SamplerInfo& s : ListSamplers()) names.push_back(s.name);
    // rms[sampler][n][integrand] at dimension pair 2.
    std::map<std::string, std::map<int, std::map<std::string, Result>>> table;
    std::printf("RMS error over %d seeds, dimension pairs 2 | 10 (x 1e-3)\n", kSeeds);
    std::printf("%-14s %4s", "sampler", "n");
    for (const Integrand& f : fs) std::printf(" %15s", f.name.c_str());
    std::printf("\n");
    // Every bias is tested at one z threshold, Sidak-corrected for all comparisons of the
    // run (samplers x 3 n x 2 dimension pairs x integrands) to a 1% family-wise false-alarm
    // rate (about 4.3 sigma for 13 samplers): a plain 4 sigma over ~550 comparisons fails
    // about one run in thirty without any bias.
    const double comparisons = double(names.size()) * 3 * 2 * double(fs.size());
    double zLo = 0, zHi = 10;  // two-sided normal quantile by bisection on erfc
    const double perComparison = 1 - std::pow(0.99, 1 / comparisons);
    for (int i = 0; i < 100; ++i) {
        const double mid = (zLo + zHi) / 2;
        (std::erfc(mid / std::sqrt(2.0)) > perComparison ? zLo : zHi) = mid;
    }
    const double z = (zLo + zHi) / 2;
    std::printf("bias threshold %.2f standard errors (%g comparisons, 1%% family-wise)\n", z,
                comparisons);
    for (const std::string& name : names) {
        for (int n : {16, 64, 256}) {
            auto r2 = Measure(name, n, 2, fs), r10 = Measure(name, n, 10, fs);
            table[name][n] = r2;
            std::printf("%-14s %4d", name.c_str(), n);
            for (const Integrand& f : fs)
                std::printf(" %7.2f|%7.2f", 1e3 * r2[f.name].rms, 1e3 * r10[f.name].rms);
            std::printf("\n");
            for (const auto* r : {&r2, &r10})
                for (const Integrand& f : fs) {
                    const Result& x = r->at(f.name);
                    // Exact estimates (zero spread) must then be exact.
                    EXPECT_LE(std::abs(x.bias), z * x.stderr_ + 1e-6)
                        << name << " n " << n << " " << f.name << " bias " << x.bias;
                }
        }
    }
    // The stratified families beat independent sampling clearly on the smooth integrands at
    // n = 64 (their error falls faster than 1/sqrt(n)); a factor 2 is far outside the
    // seed-to-seed noise of an RMS over 96 seeds (relative standard error ~ 1/sqrt(2*96) = 7%).
    for (const char* better : {"stratified", "sobol", "cmj"})
        for (const char* f : {"gaussian", "bilinear"})
            EXPECT_LT(2 * table[better][64][f].rms, table["independent"][64][f].rms)
                << better << " " << f;
    // fpo-tiled on the smooth Gaussian: 3x below independent at every n, 2x below stratified
    // where the pixel's sets are whole tiles of the shipped sets (n = 16, 64). Not claimed: at
    // n = 256 stratified is as good, and on the bilinear ramp the Cranley-Patterson rotation's
    // wrap-around makes x*y discontinuous on the torus, so stratified (no wrap) wins there.
    // ccvt-tiled is only printed (its shipped sets were rebuilt late; no claim measured yet).
    for (int n : {16, 64, 256})
        EXPECT_LT(3 * table["fpo-tiled"][n]["gaussian"].rms, table["independent"][n]["gaussian"].rms)
            << n;
    for (int n : {16, 64})
        EXPECT_LT(2 * table["fpo-tiled"][n]["gaussian"].rms, table["stratified"][n]["gaussian"].rms)
            << n;
}

TEST(AnalyticIntegrands, FilmWideImagePlaneEstimatorUnbiased) {
    // Σ f(x / res) / (spp · W · H) over every image-plane sample: unbiased for samplers whose
    // count per pixel varies too (their mean count is spp).
    const std::vector<Integrand> fs = Integrands();
    const Point2i res{24, 20};
    const int spp = 4, seeds = 24;
    for (const SamplerInfo& info : ListSamplers()) {
        // Halton's image plane is not randomised (its pixel mapping needs the plain digits):
        // the same points for every seed, nothing to average.
        if (info.name == "halton") continue;
        std::vector<std::vector<double>> est(fs.size());
        for (int seed = 0; seed < seeds; ++seed) {
            auto s = Make(info.name, spp, 77 + seed, res);
            std::vector<double> sum(fs.size(), 0.0);
            for (int y = 0; y < res.y; ++y)
                for (int x = 0; x < res.x; ++x)
                    for (int i = 0, n = s->SamplesInPixel({x, y}); i < n; ++i) {
                        s->StartPixelSample({x, y}, i);
                        Point2f p = s->GetPixel2D();
                        const double fx = (x + p.x) / res.x, fy = (y + p.y) / res.y;
                        for (size_t k = 0; k < fs.size(); ++k) sum[k] += fs[k].f(fx, fy);
                    }
            for (size_t k = 0; k < fs.size(); ++k)
                est[k].push_back(sum[k] / (double(spp) * res.x * res.y));
        }
        for (size_t k = 0; k < fs.size(); ++k) {
            double mean = 0, var = 0;
            for (double v : est[k]) mean += v;
            mean /= seeds;
            for (double v : est[k]) var += (v - mean) * (v - mean);
            const double se = std::sqrt(var / (seeds - 1) / seeds);
            EXPECT_LE(std::abs(mean - fs[k].integral), 4 * se + 1e-6)
                << info.name << " " << fs[k].name << " mean " << mean << " integral "
                << fs[k].integral;
        }
    }
}
