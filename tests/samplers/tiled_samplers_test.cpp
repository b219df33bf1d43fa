// fpo-tiled / ccvt-tiled with the shipped tile sets (data/tilesets, made by `tessera tileset
// build`): image-plane counts and seams, per-pixel set quality at whole-tile counts, options.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "tessera/samplers/point_tile_set.h"
#include "tessera/samplers/registry.h"
#include "tessera/samplers/tiled_sampler.h"

using namespace tessera::samplers;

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

std::string Shipped(const std::string& file) { return ShippedTileSetDirectory() + "/" + file; }

PointTileSetHeader HeaderOf(const std::string& file) {
    PointTileSet set;
    std::string error;
    EXPECT_TRUE(ReadPointTileSet(Shipped(file), &set, &error)) << error;
    return set.Header();
}

// Smallest distance between two points, relative to dmax of the density (n / area).
double RelativeMindist(const std::vector<Point2d>& p, double area, bool torus) {
    double best = 1e300;
    for (size_t i = 0; i < p.size(); ++i)
        for (size_t j = i + 1; j < p.size(); ++j) {
            double dx = std::abs(p[i].x - p[j].x), dy = std::abs(p[i].y - p[j].y);
            if (torus) dx = std::min(dx, 1 - dx), dy = std::min(dy, 1 - dy);
            best = std::min(best, dx * dx + dy * dy);
        }
    const double dmax = std::sqrt(2.0 / (std::sqrt(3.0) * double(p.size()) / area));
    return std::sqrt(best) / dmax;
}

}  // namespace

TEST(TiledSampler, MeanCountIsSppAndTheDistributionIsReported) {
    const Point2i res{64, 48};
    for (int spp : {1, 4, 16}) {
        std::map<int, int> histogram;
        double sum = 0, sq = 0;
        const int seeds = 4;
        for (int seed = 0; seed < seeds; ++seed) {
            auto s = Make("fpo-tiled", spp, seed, res);
            double total = 0;
            for (int y = 0; y < res.y; ++y)
                for (int x = 0; x < res.x; ++x) {
                    const int n = s->SamplesInPixel({x, y});
                    ++histogram[n];
                    total += n;
                }
            const double mean = total / (res.x * res.y);
            sum += mean;
            sq += mean * mean;
        }
        const double mean = sum / seeds, sd = std::sqrt(std::max(0.0, sq / seeds - mean * mean));
        std::printf("spp %2d: mean count %.4f (over %d seeds, sd of the film mean %.4f); pixels "
                    "with n samples:", spp, mean, seeds, sd);
        for (auto [n, c] : histogram) std::printf(" %d:%d", n, c);
        std::printf("\n");
        // Each film mean is the tiling's density over W x H pixels: exact up to the border
        // tiles, i.e. within a few percent over 3072 pixels.
        EXPECT_NEAR(mean, spp, 0.03 * spp + 4 * sd / std::sqrt(double(seeds)));
        if (spp == 1) {  // nt / spp = 64: tiles of 8 x 8 pixels
            EXPECT_GT(histogram[0], 0);
        }
    }
}

TEST(TiledSampler, FilmSetHasNoSeamsAndTheTileSetsMindist) {
    // Every image-plane point of a 48 x 40 film at spp 4, as one open-domain set: its mindist
    // (relative to dmax of spp per pixel) is never less than the tile set's worst case over
    // any tiling, min(seam mindist over all 2x2 blocks, mindist inside a tile): the tiling
    // has no seams. (The packing's mindist is min(inside, the packing's own seams) >= that
    // worst case, so min(header.mindist, header.seamMindist) is it.)
    const PointTileSetHeader header = HeaderOf("fpo-c2-complete-nt64.tset");
    const Point2i res{48, 40};
    auto s = Make("fpo-tiled", 4, 3, res);
    std::vector<Point2d> pts;
    for (int y = 0; y < res.y; ++y)
        for (int x = 0; x < res.x; ++x)
            for (int i = 0, n = s->SamplesInPixel({x, y}); i < n; ++i) {
                s->StartPixelSample({x, y}, i);
                Point2f p = s->GetPixel2D();
                ASSERT_TRUE(p.x >= 0 && p.x < 1 && p.y >= 0 && p.y < 1);
                pts.push_back({x + double(p.x), y + double(p.y)});
            }
    // Relative to dmax of the nominal density (4 per pixel), as the tile set's numbers are.
    const double mind = RelativeMindist(pts, double(pts.size()) / 4.0, false);
    std::printf("film set: %zu points, deltaX %.4f; tile set mindist %.4f seam-mindist %.4f\n",
                pts.size(), mind, header.mindist, header.seamMindist);
    EXPECT_GE(mind, std::min(header.seamMindist, header.mindist) * (1 - 1e-3));
    EXPECT_LE(mind, header.mindist * 1.05);
}

TEST(TiledSampler, PerPixelMeanMindistDoesNotDipPastWholeTiles) {
    // Issue 10: with only nt = 16 and 64 tiles, a pixel holding just more than a whole-tile
    // count (n = 17, 65, 145) drew short ranked prefixes of 2 x 2 or 3 x 3 tiles and its mean
    // mindist fell from ~0.91 to 0.65-0.70. With the default sizes (nt = 8 .. 64) and the
    // quality-based choice it stays high for every n from 8 to 256 (measured minimum 0.83
    // over 8 pixels, `tessera samplers sets`); 0.78 leaves room for the 3 pixels used here.
    for (const char* sampler : {"fpo-tiled", "ccvt-tiled"}) {
        auto s = Make(sampler, 16, 5, {16, 16});
        double worst = 1e300;
        int worstN = 0;
        for (int n = 8; n <= 256; ++n) {
            double sum = 0;
            int sets = 0;
            for (Point2i pixel : {Point2i{0, 0}, Point2i{7, 3}, Point2i{11, 14}}) {
                std::vector<Point2d> pts;
                for (int i = 0; i < n; ++i) {
                    s->StartPixelSample(pixel, i, 2);
                    s->SetPixelSampleCount(n);
                    const Point2f p = s->Get2D();
                    pts.push_back({p.x, p.y});
                }
                double mean = 0;
                for (size_t i = 0; i < pts.size(); ++i) {
                    double best = 1e300;
                    for (size_t j = 0; j < pts.size(); ++j) {
                        if (j == i) continue;
                        double dx = std::abs(pts[i].x - pts[j].x), dy = std::abs(pts[i].y - pts[j].y);
                        dx = std::min(dx, 1 - dx), dy = std::min(dy, 1 - dy);
                        best = std::min(best, dx * dx + dy * dy);
                    }
                    mean += std::sqrt(best);
                }
                const double dmax = std::sqrt(2.0 / (std::sqrt(3.0) * n));
                sum += mean / n / dmax;
                ++sets;
            }
            if (sum / sets < worst) worst = sum / sets, worstN = n;
        }
        std::printf("%s: lowest mean mindist of the per-pixel sets over n = 8..256: %.4f at n = %d\n",
                    sampler, worst, worstN);
        // CCVT sets are less spread than FPO ones by construction (header mean ~0.80-0.84).
        EXPECT_GT(worst, std::string(sampler) == "fpo-tiled" ? 0.78 : 0.70) << sampler;
    }
}

TEST(TiledSampler, WholeTilePixelSetsKeepTheTileSetsMindist) {
    // A pixel holding n = nt samples of a default set draws each dimension pair from whole
    // tiles (one tile of nt = n on the 1 x 1 lattice), Cranley-Patterson rotated: the toroidal
    // mindist is at least the set's worst case min(seam mindist, mindist inside a tile). (A
    // set choice that took a prefix of a larger set instead would fall below it.)
    auto s = Make("fpo-tiled", 16, 1, {32, 32});
    for (int n : {8, 16, 24, 40, 64}) {
        const PointTileSetHeader h = HeaderOf("fpo-c2-complete-nt" + std::to_string(n) + ".tset");
        for (Point2i pixel : {Point2i{0, 0}, Point2i{5, 9}})
            for (int d : {2, 12}) {
                std::vector<Point2d> pts;
                for (int i = 0; i < n; ++i) {
                    s->StartPixelSample(pixel, i, d);
                    s->SetPixelSampleCount(n);
                    Point2f p = s->Get2D();
                    pts.push_back({p.x, p.y});
                }
                EXPECT_GE(RelativeMindist(pts, 1.0, true), std::min(h.seamMindist, h.mindist) * (1 - 1e-3))
                    << "n " << n << " dimension " << d;
            }
    }
}

TEST(TiledSampler, OptionsAndBadTileSets) {
    const Point2i res{16, 16};
    SamplerOptions o;
    o.samplesPerPixel = 4;
    o.resolution = res;
    std::string error;
    EXPECT_EQ(CreateSampler("fpo-tiled:tiling=hexagonal", o, &error), nullptr);
    EXPECT_NE(error.find("tiling=hexagonal"), std::string::npos) << error;
    EXPECT_EQ(CreateSampler("fpo-tiled:latinize=maybe", o, &error), nullptr);
    EXPECT_NE(error.find("latinize"), std::string::npos) << error;
    EXPECT_EQ(CreateSampler("fpo-tiled:image=/nonexistent/x.tset", o, &error), nullptr);
    EXPECT_NE(error.find("/nonexistent/x.tset"), std::string::npos) << error;
    EXPECT_EQ(error.find('\n'), std::string::npos) << error;
    EXPECT_EQ(CreateSampler("fpo-tiled:tileset=" + Shipped("fpo-c2-complete-nt16.tset") + "+", o, &error), nullptr);
    EXPECT_NE(error.find("an empty file name"), std::string::npos) << error;
    EXPECT_EQ(CreateSampler("ccvt-tiled:colour=2", o, &error), nullptr);
    EXPECT_NE(error.find("valid: image, tileset, tiling, latinize"), std::string::npos) << error;
    // Deterministic tiling and latinize work and differ from the defaults.
    auto a = Make("fpo-tiled", 4, 1, res);
    auto b = Make("fpo-tiled:tiling=deterministic,latinize=on", 4, 1, res);
    int differ = 0, total = 0;
    for (int y = 0; y < res.y; ++y)
        for (int x = 0; x < res.x; ++x) differ += a->SamplesInPixel({x, y}) != b->SamplesInPixel({x, y}), ++total;
    EXPECT_GT(differ, 0);
    // Latinized per-pixel sets: one point per row and column stratum of n.
    const int n = b->SamplesInPixel({3, 3});
    ASSERT_GT(n, 1);
    std::vector<int> rows(n, 0), cols(n, 0);
    for (int i = 0; i < n; ++i) {
        b->StartPixelSample({3, 3}, i, 2);
        Point2f p = b->Get2D();
        ++cols[int(double(p.x) * n)];
        ++rows[int(double(p.y) * n)];
    }
    for (int k = 0; k < n; ++k) EXPECT_EQ(rows[k] * cols[k], 1) << k;
}

TEST(TiledSampler, SplitsPartitionThePixelSet) {
    // n image samples x K splits: the n*K points are the pixel's tiled set of n*K points, each
    // image sample owning K of them (all distinct); independent splits give each image sample a
    // set of K points of its own.
    auto s = Make("fpo-tiled", 4, 2, {16, 16});
    const Point2i pixel{4, 4};
    const int n = s->SamplesInPixel(pixel), k = 4;
    ASSERT_GT(n, 0);
    std::vector<Point2d> all;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < k; ++j) {
            s->StartPixelSample(pixel, i);
            s->GetPixel2D();
            s->StartSplit(j, k, 2);
            Point2f p = s->Get2D();
            all.push_back({p.x, p.y});
        }
    std::vector<Point2d> sorted = all;
    std::sort(sorted.begin(), sorted.end(), [](Point2d a, Point2d b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
    EXPECT_EQ(std::unique(sorted.begin(), sorted.end()) - sorted.begin(), long(all.size()));
    // The union is as well spread as the tiled set of n*K points (mindist well above random's
    // ~ 0.1 for tens of points).
    EXPECT_GT(RelativeMindist(all, 1.0, true), 0.3);
}
