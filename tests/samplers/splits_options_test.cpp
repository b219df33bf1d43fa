// Sampler options ("name:key=value"), trajectory splitting (StartSplit), --pixel-sampler
// (CombineSamplers) and cmj's multi-jittered pattern.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "tessera/samplers/registry.h"

using namespace tessera::samplers;

namespace {

std::unique_ptr<Sampler> Make(const std::string& name, int spp, uint64_t seed = 5,
                              Point2i res = {16, 12}) {
    SamplerOptions o;
    o.samplesPerPixel = spp;
    o.seed = seed;
    o.resolution = res;
    std::string error;
    auto s = CreateSampler(name, o, &error);
    EXPECT_TRUE(s) << name << ": " << error;
    return s;
}

// True if every elementary interval of 2^m points holds one point.
bool IsNet(const std::vector<Point2f>& pts) {
    int m = 0;
    while ((size_t(1) << m) < pts.size()) ++m;
    if ((size_t(1) << m) != pts.size()) return false;
    for (int j = 0; j <= m; ++j) {
        const int nx = 1 << j, ny = 1 << (m - j);
        std::vector<int> count(size_t(nx) * ny, 0);
        for (const Point2f& p : pts)
            if (++count[size_t(int(double(p.y) * ny)) * nx + int(double(p.x) * nx)] > 1) return false;
    }
    return true;
}

// The K integrator-sample points of image sample i at dimension pair 2.
std::vector<Point2f> SplitPoints(Sampler& s, Point2i pixel, int i, int k, SplitMode mode) {
    std::vector<Point2f> pts;
    for (int j = 0; j < k; ++j) {
        s.StartPixelSample(pixel, i);
        s.GetPixel2D();
        s.StartSplit(j, k, 2, mode);
        pts.push_back(s.Get2D());
    }
    return pts;
}

}  // namespace

TEST(SamplerOptions, UnknownKeysAndBadValuesRejectedInOneLine) {
    SamplerOptions o;
    o.resolution = {8, 8};
    std::string error;
    EXPECT_EQ(CreateSampler("cmj:foo=1", o, &error), nullptr);
    EXPECT_NE(error.find("unknown option 'foo'"), std::string::npos) << error;
    EXPECT_NE(error.find("takes no options"), std::string::npos) << error;
    EXPECT_EQ(error.find('\n'), std::string::npos);
    o.parameters = {"bar=2"};
    EXPECT_EQ(CreateSampler("sobol", o, &error), nullptr);
    EXPECT_NE(error.find("'bar'"), std::string::npos) << error;
    o.parameters.clear();
    EXPECT_EQ(CreateSampler("nosuch:x=1", o, &error), nullptr);
    EXPECT_NE(error.find("unknown sampler 'nosuch'"), std::string::npos) << error;
    // A sampler without options, given none through the colon syntax, is fine.
    EXPECT_NE(CreateSampler("cmj", o, &error), nullptr);
}

TEST(SamplerOptions, EveryListedOptionHasValuesAndDescription) {
    for (const SamplerInfo& s : ListSamplers())
        for (const SamplerOptionInfo& o : s.options) {
            EXPECT_FALSE(o.key.empty()) << s.name;
            EXPECT_EQ(o.key.find_first_of("=,:"), std::string::npos) << s.name;
            EXPECT_FALSE(o.values.empty()) << s.name << " " << o.key;
            EXPECT_FALSE(o.description.empty()) << s.name << " " << o.key;
        }
}

TEST(CmjSampler, MultiJitteredInEveryPixelAndDimension) {
    // spp = 12 = 3 x 4 cells: one point per cell and one per each of the 12 fine columns and
    // 12 fine rows.
    auto s = Make("cmj", 12);
    for (Point2i p : {Point2i{0, 0}, Point2i{7, 3}})
        for (int d : {2, 8}) {
            std::set<int> cells, cols, rows;
            for (int i = 0; i < 12; ++i) {
                s->StartPixelSample(p, i, d);
                Point2f v = s->Get2D();
                cells.insert(int(v.x * 3) * 4 + int(v.y * 4));
                cols.insert(int(double(v.x) * 12));
                rows.insert(int(double(v.y) * 12));
            }
            EXPECT_EQ(cells.size(), 12u);
            EXPECT_EQ(cols.size(), 12u);
            EXPECT_EQ(rows.size(), 12u);
        }
}

TEST(Splits, SobolBlocksAreNetsAndSoIsTheirUnion) {
    // spp 8, K = 4: each image sample's 4 points are a (0,2,2)-net, the 32 together a
    // (0,5,2)-net (consecutive blocks of the sequence, blocks shuffled per pixel).
    auto s = Make("sobol", 8);
    for (Point2i p : {Point2i{1, 1}, Point2i{9, 4}}) {
        std::vector<Point2f> all;
        for (int i = 0; i < 8; ++i) {
            auto block = SplitPoints(*s, p, i, 4, SplitMode::Partitioned);
            EXPECT_TRUE(IsNet(block)) << "image sample " << i;
            all.insert(all.end(), block.begin(), block.end());
        }
        EXPECT_TRUE(IsNet(all));
        // Independent: each image sample's set is a net of its own, but the union is not one
        // set: some of its 32 points share an elementary interval.
        std::vector<Point2f> indep;
        for (int i = 0; i < 8; ++i) {
            auto set = SplitPoints(*s, p, i, 4, SplitMode::Independent);
            EXPECT_TRUE(IsNet(set));
            indep.insert(indep.end(), set.begin(), set.end());
        }
        EXPECT_FALSE(IsNet(indep));
    }
}

TEST(Splits, IndependentSplitsGiveEveryImageSampleItsOwnPoints) {
    // With independent splitting every image sample of a pixel draws its own K points (and 1D
    // values): no two of the pixel's n * K may coincide. The tiled samplers once kept a
    // dimension's set per pixel by size alone and gave all n image samples the first one's.
    for (const SamplerInfo& info : ListSamplers()) {
        auto s = Make(info.name, 8);
        const Point2i pixel{5, 3};
        const int n = s->SamplesInPixel(pixel), k = 2;
        ASSERT_GE(n, 4) << info.name;
        std::set<std::pair<float, float>> points;
        std::set<float> values;
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < k; ++j) {
                s->StartPixelSample(pixel, i);
                s->GetPixel2D();
                s->StartSplit(j, k, 2, SplitMode::Independent);
                const Point2f p = s->Get2D();
                points.insert({p.x, p.y});
                values.insert(s->Get1D());
            }
        EXPECT_EQ(points.size(), size_t(n * k)) << info.name << ": 2D points of " << n << " x " << k;
        EXPECT_EQ(values.size(), size_t(n * k)) << info.name << ": 1D values of " << n << " x " << k;
    }
}

TEST(Splits, DimensionsBeforeTheSplitUnchanged) {
    // The camera dimensions (before StartSplit) are the unsplit sampler's; values after it are
    // pure functions of (pixel, sample, split, dimension).
    for (const SamplerInfo& info : ListSamplers()) {
        if (!info.options.empty()) continue;  // tiled samplers: covered with their tile sets
        auto s = Make(info.name, 4);
        s->StartPixelSample({3, 2}, 1);
        s->GetPixel2D();
        Point2f lens = s->Get2D();
        s->StartSplit(2, 3, s->CurrentDimension());
        Point2f a = s->Get2D();
        float b = s->Get1D();
        s->StartPixelSample({3, 2}, 1);
        s->GetPixel2D();
        Point2f lens2 = s->Get2D();
        EXPECT_EQ(lens.x, lens2.x) << info.name;
        EXPECT_EQ(lens.y, lens2.y) << info.name;
        s->StartSplit(0, 3, 4);
        s->StartSplit(2, 3, 4);
        Point2f a2 = s->Get2D();
        EXPECT_EQ(a.x, a2.x) << info.name;
        EXPECT_EQ(b, s->Get1D()) << info.name;
        // Different splits give different values.
        s->StartSplit(1, 3, 4);
        EXPECT_NE(s->Get2D().x, a.x) << info.name;
    }
}

TEST(Splits, StratifiedUnionCoversEveryStratum) {
    // stratified, n = 4 image samples x K = 4: the 16 points are the 4 x 4 jittered strata.
    auto s = Make("stratified", 4);
    std::set<int> strata;
    for (int i = 0; i < 4; ++i)
        for (Point2f v : SplitPoints(*s, {2, 2}, i, 4, SplitMode::Partitioned))
            strata.insert(int(v.x * 4) * 4 + int(v.y * 4));
    EXPECT_EQ(strata.size(), 16u);
}

TEST(CombineSamplers, ImagePlaneFromOneRestFromTheOther) {
    auto pixel = Make("global-jitter", 4), rest = Make("sobol", 4);
    auto combined = CombineSamplers(Make("global-jitter", 4), Make("sobol", 4));
    EXPECT_EQ(combined->Name(), "global-jitter+sobol");
    std::set<float> firstDims;
    for (Point2i p : {Point2i{0, 0}, Point2i{5, 7}}) {
        const int n = pixel->SamplesInPixel(p);
        EXPECT_EQ(combined->SamplesInPixel(p), n);
        for (int i = 0; i < n; ++i) {
            pixel->StartPixelSample(p, i);
            combined->StartPixelSample(p, i);
            Point2f a = pixel->GetPixel2D(), b = combined->GetPixel2D();
            EXPECT_EQ(a.x, b.x);
            EXPECT_EQ(a.y, b.y);
            rest->StartPixelSample(p, i);
            rest->SetPixelSampleCount(n);
            Point2f r = rest->Get2D(), c = combined->Get2D();
            EXPECT_EQ(r.x, c.x);
            EXPECT_EQ(r.y, c.y);
            firstDims.insert(c.x);
            // Skipping passes to the rest's sampler.
            rest->SkipDimensions(1);
            combined->SkipDimensions(1);
            EXPECT_EQ(combined->CurrentDimension(), rest->CurrentDimension());
            EXPECT_EQ(combined->Get1D(), rest->Get1D());
        }
    }
    // Sized for the pixel's real count: no value repeats (sobol would wrap at its own spp).
    EXPECT_EQ(firstDims.size(), size_t(pixel->SamplesInPixel({0, 0}) +
                                       pixel->SamplesInPixel({5, 7})));
}
