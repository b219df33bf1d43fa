// The comparison samplers of issue 10: pmj02bn (and its generator), dart (and dart throwing),
// the untiled references fpo / ccvt (film-wide point files), and the tile-set partitions in
// trajectory splitting. The registry-wide tests (samplers_test, integration_test,
// correlation_test, splits_options_test, the renderer's) cover them as every other sampler.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <tuple>
#include <set>
#include <string>
#include <vector>

#include "statistics.h"
#include "tessera/samplers/film_point_set.h"
#include "tessera/samplers/pmj02.h"
#include "tessera/samplers/poisson_disk.h"
#include "tessera/samplers/registry.h"
#include "tessera/samplers/tiled_sampler.h"

using namespace tessera::samplers;
using tessera::samplers::testing::ChiSquareThreshold;
using tessera::samplers::testing::ChiSquareUniform;

namespace {

std::unique_ptr<Sampler> Make(const std::string& spec, int spp, uint64_t seed, Point2i res) {
    SamplerOptions o;
    o.samplesPerPixel = spp;
    o.seed = seed;
    o.resolution = res;
    std::string error;
    auto s = CreateSampler(spec, o, &error);
    EXPECT_TRUE(s) << spec << ": " << error;
    return s;
}

bool IsNet(const std::vector<Point2d>& pts) {
    int m = 0;
    while ((size_t(1) << m) < pts.size()) ++m;
    if ((size_t(1) << m) != pts.size()) return false;
    for (int j = 0; j <= m; ++j) {
        const int nx = 1 << j, ny = 1 << (m - j);
        std::vector<int> count(size_t(nx) * ny, 0);
        for (const Point2d& p : pts)
            if (++count[size_t(int(p.y * ny)) * nx + int(p.x * nx)] > 1) return false;
    }
    return true;
}

// Smallest toroidal distance on a w x h torus, relative to dmax of the density.
double RelativeMindist(const std::vector<Point2d>& p, double w, double h) {
    double best = 1e300;
    for (size_t i = 0; i < p.size(); ++i)
        for (size_t j = i + 1; j < p.size(); ++j) {
            double dx = std::abs(p[i].x - p[j].x), dy = std::abs(p[i].y - p[j].y);
            dx = std::min(dx, w - dx);
            dy = std::min(dy, h - dy);
            best = std::min(best, dx * dx + dy * dy);
        }
    const double dmax = std::sqrt(2.0 / (std::sqrt(3.0) * double(p.size()) / (w * h)));
    return std::sqrt(best) / dmax;
}

std::vector<Point2d> ToDouble(const std::vector<FixedPoint2>& f, size_t n) {
    std::vector<Point2d> p;
    for (size_t i = 0; i < n; ++i) p.push_back({f[i].x * 0x1p-32, f[i].y * 0x1p-32});
    return p;
}

}  // namespace

TEST(Pmj02bn, EveryPowerOfTwoPrefixIsANetAndPrefixesDoNotDependOnTheCount) {
    std::vector<FixedPoint2> a, b;
    std::string error;
    ASSERT_TRUE(GeneratePmj02bn(2048, 7, kPmj02bnCandidates, &a, &error)) << error;
    ASSERT_TRUE(GeneratePmj02bn(300, 7, kPmj02bnCandidates, &b, &error)) << error;
    ASSERT_EQ(a.size(), 2048u);
    for (size_t n = 1; n <= a.size(); n *= 2) EXPECT_TRUE(IsNet(ToDouble(a, n))) << n;
    for (size_t i = 0; i < b.size(); ++i) EXPECT_TRUE(a[i].x == b[i].x && a[i].y == b[i].y) << i;
    // A digital shift (xor) keeps the nets: the sampler's randomisation.
    std::vector<FixedPoint2> c = a;
    for (FixedPoint2& p : c) p.x ^= 0x9e3779b9u, p.y ^= 0x7f4a7c15u;
    for (size_t n = 1; n <= c.size(); n *= 2) EXPECT_TRUE(IsNet(ToDouble(c, n))) << n;
    // Another seed, another sequence.
    std::vector<FixedPoint2> d;
    ASSERT_TRUE(GeneratePmj02bn(64, 8, kPmj02bnCandidates, &d, &error));
    EXPECT_FALSE(d[5].x == a[5].x && d[5].y == a[5].y);
}

TEST(Pmj02bn, PixelsHoldSppAndTheirSetsAreNets) {
    for (int spp : {1, 4, 16, 64}) {
        auto s = Make("pmj02bn", spp, 3, {12, 10});
        for (Point2i p : {Point2i{0, 0}, Point2i{5, 7}, Point2i{11, 9}}) {
            ASSERT_EQ(s->SamplesInPixel(p), spp) << spp;
            std::vector<Point2d> lens;
            std::set<std::pair<float, float>> image;
            for (int i = 0; i < spp; ++i) {
                s->StartPixelSample(p, i);
                Point2f f = s->GetPixel2D();
                ASSERT_TRUE(f.x >= 0 && f.x < 1 && f.y >= 0 && f.y < 1);
                image.insert({f.x, f.y});
                Point2f u = s->Get2D();
                lens.push_back({u.x, u.y});
            }
            EXPECT_EQ(image.size(), size_t(spp));  // every point of the pixel's bucket once
            EXPECT_TRUE(IsNet(lens)) << "spp " << spp;
        }
    }
    // spp not a power of two: counts vary, their mean over a whole tile is spp.
    auto s = Make("pmj02bn", 6, 3, {64, 64});
    long total = 0;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) total += s->SamplesInPixel({x, y});
    EXPECT_EQ(total, 6L * 64 * 64);
}

TEST(DartThrowing, ReachesTheCountAtTheRadiusOnAnyTorus) {
    for (auto [w, h, n] : {std::tuple<double, double, size_t>{1, 1, 1024}, {5, 3, 1500}, {2, 7, 999}}) {
        std::vector<Point2d> p;
        std::string error;
        ASSERT_TRUE(DartThrowing(w, h, n, 0.75, 11, &p, &error)) << error;
        ASSERT_EQ(p.size(), n);
        for (const Point2d& q : p) ASSERT_TRUE(q.x >= 0 && q.x < w && q.y >= 0 && q.y < h);
        EXPECT_GE(RelativeMindist(p, w, h), 0.75 - 1e-9) << w << "x" << h;
        std::vector<Point2d> again;
        ASSERT_TRUE(DartThrowing(w, h, n, 0.75, 11, &again, &error));
        EXPECT_TRUE(p == again);  // deterministic
    }
    std::vector<Point2d> p;
    std::string error;
    EXPECT_FALSE(DartThrowing(1, 1, 4096, 0.9, 1, &p, &error));  // beyond saturation
    EXPECT_NE(error.find("saturated"), std::string::npos) << error;
}

TEST(DartSampler, FilmSetKeepsTheRadiusAcrossPixelsAndCountsAverageSpp) {
    const Point2i res{20, 14};
    const int spp = 4;
    auto s = Make("dart", spp, 5, res);
    std::vector<Point2d> film;
    for (int y = 0; y < res.y; ++y)
        for (int x = 0; x < res.x; ++x)
            for (int i = 0, n = s->SamplesInPixel({x, y}); i < n; ++i) {
                s->StartPixelSample({x, y}, i);
                Point2f f = s->GetPixel2D();
                film.push_back({x + double(f.x), y + double(f.y)});
            }
    EXPECT_EQ(film.size(), size_t(res.x) * res.y * spp);
    // The film is one Poisson-disk set (the film as a torus), floats rounding ~1e-6.
    EXPECT_GE(RelativeMindist(film, res.x, res.y), 0.75 - 1e-4);
    std::string error;
    SamplerOptions o;
    o.resolution = res;
    EXPECT_EQ(CreateSampler("dart:radius=0.9", o, &error), nullptr);
    EXPECT_NE(error.find("radius=0.9"), std::string::npos) << error;
}

TEST(FilmWideReference, ReadsThePointFileAndRejectsBadOnesInOneLine) {
    // The checked-in test set (tests/samplers/film_point_sets.cpp) over a 16 x 16 film at
    // 16 spp: exactly the 4096 points, each once.
    for (const char* name : {"fpo", "ccvt"}) {
        auto s = Make(name, 16, 2, {16, 16});
        long total = 0;
        for (int y = 0; y < 16; ++y)
            for (int x = 0; x < 16; ++x) total += s->SamplesInPixel({x, y});
        EXPECT_EQ(total, 4096) << name;
    }
    std::vector<Point2d> p;
    std::string error;
    EXPECT_FALSE(ParsePointFile("# c\n0.5 0.5\n0.25 1.5\n", "f.txt", &p, &error));
    EXPECT_EQ(error, "f.txt:3: coordinate 1.5 outside [0, 1)");
    EXPECT_FALSE(ParsePointFile("3\n0.5 0.5\n", "f.txt", &p, &error));
    EXPECT_NE(error.find("declares 3 points"), std::string::npos) << error;
    EXPECT_FALSE(ParsePointFile("0.5 x\n", "f.txt", &p, &error));
    EXPECT_NE(error.find("'x' is not a number"), std::string::npos) << error;
    ASSERT_TRUE(ParsePointFile("2\n0.5 0.5\n0 0.75\n", "f.txt", &p, &error)) << error;
    EXPECT_EQ(p.size(), 2u);
    SamplerOptions o;
    o.resolution = {8, 8};
    EXPECT_EQ(CreateSampler("fpo:points=/nonexistent/film.txt", o, &error), nullptr);
    EXPECT_EQ(error, "/nonexistent/film.txt: cannot open");
}

TEST(FilmWideReference, NoSeamsInsideTheFilm) {
    // A film no larger than the set's square: the image plane is the optimised set itself,
    // shifted, so its open-domain mindist is the set's (no seams; FPO's ~0.9 dmax).
    const Point2i res{16, 16};
    auto s = Make("fpo", 16, 9, res);
    std::vector<Point2d> film;
    for (int y = 0; y < res.y; ++y)
        for (int x = 0; x < res.x; ++x)
            for (int i = 0, n = s->SamplesInPixel({x, y}); i < n; ++i) {
                s->StartPixelSample({x, y}, i);
                Point2f f = s->GetPixel2D();
                film.push_back({x + double(f.x), y + double(f.y)});
            }
    std::vector<Point2d> file;
    std::string error;
    ASSERT_TRUE(ReadPointFile(std::string(TESSERA_FILM_POINTS_DIR) + "/film-fpo-4096.txt", &file, &error)) << error;
    const double set = RelativeMindist(file, 1, 1);
    EXPECT_GT(set, 0.8);
    EXPECT_NEAR(RelativeMindist(film, res.x, res.y), set, 1e-3);
}

TEST(FilmWideReference, InPixelOffsetsUniformWhenTheSetCoversTheFilm) {
    // 32 x 32 pixels at 4 spp: the 4096-point set covers the film once. Chi-square of the
    // in-pixel offsets (64 bins per axis, false-alarm rate ~1e-6), as EverySampler's.
    for (const char* name : {"fpo", "ccvt"}) {
        auto s = Make(name, 4, 3, {32, 32});
        std::vector<int> offX(64), offY(64);
        for (int y = 0; y < 32; ++y)
            for (int x = 0; x < 32; ++x)
                for (int i = 0, n = s->SamplesInPixel({x, y}); i < n; ++i) {
                    s->StartPixelSample({x, y}, i);
                    Point2f f = s->GetPixel2D();
                    ++offX[int(f.x * 64)];
                    ++offY[int(f.y * 64)];
                }
        EXPECT_LT(ChiSquareUniform(offX), ChiSquareThreshold(63)) << name;
        EXPECT_LT(ChiSquareUniform(offY), ChiSquareThreshold(63)) << name;
    }
}

TEST(TilePartitions, EachImageSampleGetsAStoredSubsetAndTheUnionIsTheTile) {
    // n = 16 image samples x K = 4 splits = 64 points = one nt = 64 tile: image sample i takes
    // one subset of the tile's stored partition into 16 subsets of 4 (thesis A.2).
    auto s = Make("fpo-tiled", 16, 4, {8, 8});
    const Point2i pixel{3, 3};
    std::vector<Point2d> all;
    double worstSubset = 1e300;
    for (int i = 0; i < 16; ++i) {
        std::vector<Point2d> subset;
        for (int j = 0; j < 4; ++j) {
            s->StartPixelSample(pixel, i);
            s->SetPixelSampleCount(16);
            s->GetPixel2D();
            s->StartSplit(j, 4, 2);
            Point2f u = s->Get2D();
            subset.push_back({u.x, u.y});
        }
        worstSubset = std::min(worstSubset, RelativeMindist(subset, 1, 1));
        all.insert(all.end(), subset.begin(), subset.end());
    }
    std::set<std::pair<double, double>> distinct;
    for (const Point2d& p : all) distinct.insert({p.x, p.y});
    EXPECT_EQ(distinct.size(), 64u);
    // The union is a whole FPO tile (rotated): its mindist is the tile set's, far above the
    // ~0.3 of 64 random points; each subset of 4 is spread (relative to dmax of 4 points).
    EXPECT_GT(RelativeMindist(all, 1, 1), 0.6);
    EXPECT_GT(worstSubset, 0.45);
    // What the partition buys: blocks of 4 consecutive ranks of the same tiles (the scheme
    // without partitions) are far less spread.
    std::string error;
    auto table = LoadTileTable(ShippedTileSetDirectory() + "/fpo-c2-complete-nt64.tset", &error);
    ASSERT_TRUE(table) << error;
    double worstBlock = 1e300;
    for (int64_t t = 0; t < 16; ++t)
        for (int b = 0; b < 16; ++b) {
            std::vector<Point2d> block(table->Points(t) + 4 * b, table->Points(t) + 4 * b + 4);
            worstBlock = std::min(worstBlock, RelativeMindist(block, 1, 1));
        }
    EXPECT_GT(worstSubset, worstBlock + 0.1);
    std::printf("partitioned splits: union deltaX %.3f, worst subset of 4 deltaX %.3f "
                "(ranked blocks of 4: %.3f)\n", RelativeMindist(all, 1, 1), worstSubset, worstBlock);
}
