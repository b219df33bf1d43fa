// FPO, capacity-constrained and Lloyd iterations, plain and restricted.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <tbb/task_arena.h>

#include "tessera/pointsets/ccvt.h"
#include "tessera/pointsets/fpo.h"
#include "tessera/pointsets/generators.h"
#include "tessera/pointsets/metrics.h"
#include "tessera/pointsets/region.h"

using namespace tessera::pointsets;

TEST(Fpo, ReachesTheTargetAndStaysIrregular) {
    auto p = RandomPoints(1024, 3);
    FpoOptions o;
    o.targetMindist = 0.9;
    FpoResult r;
    std::string e;
    ASSERT_TRUE(FarthestPointOptimize(p, o, &r, &e)) << e;
    EXPECT_GE(r.mindist, 0.9);
    EXPECT_LT(r.iterations, 60);  // thesis: 13 global iterations to 0.9 for 4096 points
    PointSetStats s;
    ASSERT_TRUE(ComputeStats(p, &s, &e));
    EXPECT_NEAR(s.mindist, r.mindist, 1e-12);
    EXPECT_GT(s.avgMindist, 0.92);
    EXPECT_LT(s.psi, 0.5);
    // The global mindist never decreases from iteration to iteration.
    for (size_t i = 1; i < r.history.size(); ++i)
        EXPECT_GE(r.history[i].mindist, r.history[i - 1].mindist - 1e-12);
}

TEST(Fpo, VariantsAgreeOnceWellDistributed) {
    // Global, local and hybrid reach the same quality; the local one needs more iterations.
    FpoResult rg, rl;
    std::string e;
    auto a = RandomPoints(512, 9), b = a;
    FpoOptions o;
    o.targetMindist = 0.88;
    o.variant = FpoVariant::Global;
    ASSERT_TRUE(FarthestPointOptimize(a, o, &rg, &e));
    o.variant = FpoVariant::Local;
    ASSERT_TRUE(FarthestPointOptimize(b, o, &rl, &e));
    EXPECT_GE(rg.mindist, 0.88);
    EXPECT_GE(rl.mindist, 0.88);
    EXPECT_LE(rg.iterations, rl.iterations);
}

TEST(Fpo, HexagonalLatticeIsStable) {
    auto hex = HexagonalLattice(26, 30);
    auto p = hex;
    FpoOptions o;
    o.maxIterations = 3;
    o.targetMindist = 0;
    std::string e;
    FpoResult r;
    ASSERT_TRUE(FarthestPointOptimize(p, o, &r, &e)) << e;
    double mind, avg;
    Mindists(p, &mind, &avg);
    EXPECT_GT(mind, 0.99);
}

namespace {
DisallowedRegion TileLikeRegion() {
    // A corner octagon across the torus corner and an edge rectangle, as in thesis 4.5.
    return DisallowedRegion({DisallowedRegion::Octagon({0.0, 0.0}, 0.12),
                             DisallowedRegion::Rectangle({0.2, 0.45}, {0.7, 0.55})});
}

// n points: the first `fixed` random anywhere, the rest random outside the region.
std::vector<Point2d> RestrictedStart(const DisallowedRegion& d, size_t n, size_t fixed, uint64_t seed) {
    auto cand = RandomPoints(64 * n, seed);
    std::vector<Point2d> p(cand.begin(), cand.begin() + fixed);
    for (size_t i = fixed; i < cand.size() && p.size() < n; ++i)
        if (!d.Contains(cand[i])) p.push_back(cand[i]);
    return p;
}
}  // namespace

TEST(Region, ContainsWrapsAndLastExitIsOnTheBoundary) {
    DisallowedRegion d = TileLikeRegion();
    EXPECT_TRUE(d.Contains({0.01, 0.01}));
    EXPECT_TRUE(d.Contains({0.99, 0.99}));  // the octagon wraps around the corner
    EXPECT_TRUE(d.Contains({0.5, 0.5}));
    EXPECT_FALSE(d.Contains({0.5, 0.3}));
    // Segment from outside into the rectangle: stops where it enters, just outside.
    Point2d y = d.LastExit({0.5, 0.3}, {0.5, 0.5});
    EXPECT_NEAR(y.y, 0.45, 1e-12);
    EXPECT_FALSE(d.Contains(y));
    // Into the octagon across the seam (unwrapped coordinates).
    EXPECT_FALSE(d.Contains({0.8, 0.0}));
    Point2d z = d.LastExit({0.8, 0.0}, {1.02, 0.0});
    EXPECT_FALSE(d.Contains(z));
    EXPECT_NEAR(z.x, 1.0 - 0.12 / (2 * std::sin(M_PI / 8)) * std::cos(M_PI / 8), 1e-9);
    // Target outside: unchanged.
    Point2d w = d.LastExit({0.5, 0.3}, {0.5, 0.35});
    EXPECT_EQ(w.y, 0.35);
}

TEST(Fpo, RestrictedKeepsFixedPointsAndAvoidsTheRegion) {
    DisallowedRegion d = TileLikeRegion();
    auto p = RestrictedStart(d, 600, 80, 4);
    auto before = p;
    FpoOptions o;
    o.fixedCount = 80;
    o.disallowed = &d;
    o.maxIterations = 30;
    o.targetMindist = 0;
    FpoResult r;
    std::string e;
    ASSERT_TRUE(FarthestPointOptimize(p, o, &r, &e)) << e;
    for (size_t i = 0; i < 80; ++i) EXPECT_EQ(p[i], before[i]);
    for (size_t i = 80; i < p.size(); ++i) EXPECT_FALSE(d.Contains(p[i])) << i;
    size_t moved = 0;
    for (size_t i = 80; i < p.size(); ++i) moved += !(p[i] == before[i]);
    EXPECT_GT(moved, 500u);
    EXPECT_GT(r.avgMindist, r.history[0].avgMindist + 0.2);
    // A movable point inside the region is rejected.
    p[100] = {0.5, 0.5};
    EXPECT_FALSE(FarthestPointOptimize(p, o, &r, &e));
}

TEST(Ccvt, ImprovesUniformityAndEqualisesAreas) {
    auto p = RandomPoints(256, 5);
    CcvtOptions o;
    o.samplesPerSite = 256;
    o.maxIterations = 40;
    CcvtResult r;
    std::string e;
    ASSERT_TRUE(CapacityConstrainedOptimize(p, o, &r, &e)) << e;
    PointSetStats s;
    ASSERT_TRUE(ComputeStats(p, &s, &e));
    EXPECT_GT(s.avgMindist, 0.83);
    EXPECT_GT(s.mindist, 0.5);
    EXPECT_LT(s.energy, 5e-3);  // random: ~0.28
    EXPECT_LT(s.psi, 0.6);      // irregular
}

TEST(Ccvt, RestrictedKeepsFixedPointsAndAvoidsTheRegion) {
    DisallowedRegion d = TileLikeRegion();
    auto p = RestrictedStart(d, 300, 40, 6);
    auto before = p;
    CcvtOptions o;
    o.samplesPerSite = 128;
    o.maxIterations = 25;
    o.fixedCount = 40;
    o.disallowed = &d;
    CcvtResult r;
    std::string e;
    ASSERT_TRUE(CapacityConstrainedOptimize(p, o, &r, &e)) << e;
    for (size_t i = 0; i < 40; ++i) EXPECT_EQ(p[i], before[i]);
    for (size_t i = 40; i < p.size(); ++i) EXPECT_FALSE(d.Contains(p[i])) << i;
    double mind, avg, mind0, avg0;
    Mindists(p, &mind, &avg);
    Mindists(before, &mind0, &avg0);
    EXPECT_GT(avg, avg0 + 0.2);
}

namespace {
// A tile's frame as in the construction of thesis 4.5, on the unit torus: the corner octagon
// (edge d) and the two edge rectangles of height d along the tile's borders, d = 0.75 dmax
// (the CCVT choice). The fixed points are those of an optimised reference set inside the
// frame; the interior gets random points, as many as the reference has there.
struct TileFrame {
    DisallowedRegion region;
    std::vector<Point2d> points;  // fixed first
    size_t fixed = 0;
};
TileFrame MakeTileFrame(const std::vector<Point2d>& reference, double dNormalised, uint64_t seed) {
    double d = dNormalised * MaxMindist(reference.size());
    double halfWidth = 0.5 * (1 - (1 + std::sqrt(2.0)) * d);  // rectangles between the octagons
    TileFrame t;
    t.region = DisallowedRegion({DisallowedRegion::Octagon({0, 0}, d),
                                 DisallowedRegion::Rectangle({0.5 - halfWidth, -0.5 * d},
                                                             {0.5 + halfWidth, 0.5 * d}),
                                 DisallowedRegion::Rectangle({-0.5 * d, 0.5 - halfWidth},
                                                             {0.5 * d, 0.5 + halfWidth})});
    for (const Point2d& p : reference)
        if (t.region.Contains(p)) t.points.push_back(p);
    t.fixed = t.points.size();
    auto cand = RandomPoints(8 * reference.size(), seed);
    for (size_t k = 0; k < cand.size() && t.points.size() < reference.size(); ++k)
        if (!t.region.Contains(cand[k])) t.points.push_back(cand[k]);
    return t;
}

// CCVT options of the restricted tests, and a converged CCVT reference of 256 points.
CcvtOptions RestrictedTestOptions() {
    CcvtOptions o;
    o.samplesPerSite = 256;
    o.maxIterations = 40;
    return o;
}
std::vector<Point2d> ConvergedCcvtReference(uint64_t seed) {
    auto reference = RandomPoints(256, seed);
    std::string e;
    EXPECT_TRUE(CapacityConstrainedOptimize(reference, RestrictedTestOptions(), nullptr, &e)) << e;
    return reference;
}

// Optimises the frame's interior with o (fixedCount and region set here) and checks what every
// restricted run must keep: the fixed points where they were, the others out of the region.
std::vector<Point2d> OptimizeTileInterior(const TileFrame& t, CcvtOptions o, CcvtResult* r) {
    auto p = t.points;
    o.fixedCount = t.fixed;
    o.disallowed = &t.region;
    std::string e;
    EXPECT_TRUE(CapacityConstrainedOptimize(p, o, r, &e)) << e;
    for (size_t i = 0; i < t.fixed; ++i) EXPECT_EQ(p[i], t.points[i]);
    for (size_t i = t.fixed; i < p.size(); ++i) EXPECT_FALSE(t.region.Contains(p[i])) << i;
    return p;
}
}  // namespace

TEST(Ccvt, RestrictedEmptyRegionDoesNotStackPointsOnItsBoundary) {
    // Issue 9: a disallowed square holding no fixed points used to own samples, so the sites
    // next to it were clamped onto its edge (deltaX 0.0027 at n = 1024). It holds no samples
    // now; deltaX is checked, not only the mean.
    DisallowedRegion d({DisallowedRegion::Rectangle({0.4, 0.4}, {0.6, 0.6})});
    auto p = RestrictedStart(d, 256, 0, 11);
    CcvtOptions o;
    o.samplesPerSite = 256;
    o.maxIterations = 40;
    o.disallowed = &d;
    CcvtResult r;
    std::string e;
    ASSERT_TRUE(CapacityConstrainedOptimize(p, o, &r, &e)) << e;
    for (const Point2d& q : p) EXPECT_FALSE(d.Contains(q));
    double mind, avg;
    Mindists(p, &mind, &avg);
    EXPECT_GT(mind, 0.6);  // whole-torus deltaX
    EXPECT_GT(r.mindist, 0.6);  // relative to the allowed area
    // Few sites on the square's boundary (a stacked run had ~50 of 1024 there).
    int onEdge = 0;
    for (const Point2d& q : p)
        onEdge += (q.x > 0.4 - 1e-9 && q.x < 0.6 + 1e-9 && q.y > 0.4 - 1e-9 && q.y < 0.6 + 1e-9);
    EXPECT_LE(onEdge, 2);
}

TEST(Ccvt, RestrictedTileFrameKeepsTheGlobalMindist) {
    // The interior of a tile between fixed frame points (thesis 4.5): the improved step keeps
    // deltaX high (of the movable points, and of the whole set up to the frame's own); the
    // thesis's step loses it at the frame's border, as its Table 4.2 reports.
    const auto reference = ConvergedCcvtReference(21);
    TileFrame t = MakeTileFrame(reference, 0.75, 22);
    ASSERT_GT(t.fixed, 20u);
    double whole[2], movable[2];
    for (int step = 0; step < 2; ++step) {
        CcvtOptions o = RestrictedTestOptions();
        o.restrictedStep = step ? CcvtRestrictedStep::Improved : CcvtRestrictedStep::Thesis;
        CcvtResult r;
        const auto p = OptimizeTileInterior(t, o, &r);
        double avg;
        Mindists(p, &whole[step], &avg);
        EXPECT_GT(avg, 0.83) << step;
        movable[step] = r.mindist;
    }
    // deltaX of the pairs with a movable point (fixed pairs come from the reference set).
    EXPECT_GT(movable[1], 0.6);
    EXPECT_GT(movable[1], movable[0]);
    double refMin, refAvg;
    Mindists(reference, &refMin, &refAvg);
    EXPECT_GE(whole[1], std::min(refMin, 0.6));
}

TEST(Ccvt, RestrictedAreaPolishEqualisesTheCellsNextToTheFrame) {
    // Fixed sites' capacity cells need not be their Voronoi cells, so a converged restricted
    // tessellation leaves the movable cells next to the frame 10-15% off (docs/tilesets.md,
    // Table 4.2). The polish (with the tile builder's settings) lowers E' of the whole set and
    // keeps the spacing and the region.
    const auto reference = ConvergedCcvtReference(31);
    TileFrame t = MakeTileFrame(reference, 0.75, 32);
    PointSetStats stats[2];
    double movable[2];
    for (int polish = 0; polish < 2; ++polish) {
        CcvtOptions o = RestrictedTestOptions();
        o.sampleDensity = double(reference.size());
        o.areaPolishSteps = polish ? 40 : 0;
        o.areaPolishSpacing = 3;
        CcvtResult r;
        const auto p = OptimizeTileInterior(t, o, &r);
        std::string e;
        ASSERT_TRUE(ComputeStats(p, &stats[polish], &e)) << e;
        movable[polish] = r.mindist;
    }
    std::printf("E' %.3e -> %.3e, mean mindist %.4f -> %.4f, movable deltaX %.4f -> %.4f\n",
                stats[0].energy, stats[1].energy, stats[0].avgMindist, stats[1].avgMindist,
                movable[0], movable[1]);
    EXPECT_LT(stats[1].energy, 0.5 * stats[0].energy);  // measured 5.49e-3 -> 1.79e-3
    EXPECT_GT(stats[1].avgMindist, 0.87);  // 0.846 -> 0.893
    EXPECT_GE(movable[1], std::min(movable[0], 0.7) - 1e-9);
}

TEST(Ccvt, RestrictedRefusesARegionThatLeavesTooLittleArea) {
    // 2% of the torus left and no fixed points: the samples would need 50x the memory.
    DisallowedRegion d({DisallowedRegion::Rectangle({0, 0}, {0.99, 0.99})});
    auto p = RestrictedStart(d, 100, 0, 3);
    ASSERT_EQ(p.size(), 100u);
    CcvtOptions o;
    o.samplesPerSite = 64;
    o.disallowed = &d;
    std::string e;
    EXPECT_FALSE(CapacityConstrainedOptimize(p, o, nullptr, &e));
    EXPECT_NE(e.find("too little area"), std::string::npos) << e;
}

TEST(Ccvt, SameResultWhateverTheThreadCount) {
    // Re-jittering and centroids run in parallel, and with the Regions schedule the exchanges
    // too (regions of one colour at a time); nothing depends on the threads. Restricted and
    // unrestricted, both schedules, 1, 2 and 4 threads.
    DisallowedRegion d = TileLikeRegion();
    auto restrictedStart = RestrictedStart(d, 300, 40, 7);
    auto plainStart = RandomPoints(1200, 8);
    for (int restricted = 0; restricted < 2; ++restricted)
        for (CcvtSchedule schedule : {CcvtSchedule::Sorted, CcvtSchedule::Regions}) {
            std::vector<std::vector<Point2d>> out;
            for (int threads : {1, 2, 4}) {
                auto p = restricted ? restrictedStart : plainStart;
                CcvtOptions o;
                o.schedule = schedule;
                o.samplesPerSite = restricted ? 128 : 64;
                o.maxIterations = 8;
                if (restricted) o.fixedCount = 40, o.disallowed = &d;
                std::string e;
                bool ok = false;
                tbb::task_arena arena(threads);
                arena.execute([&] { ok = CapacityConstrainedOptimize(p, o, nullptr, &e); });
                ASSERT_TRUE(ok) << e;
                EXPECT_NE(p, restricted ? restrictedStart : plainStart);  // the points moved
                out.push_back(p);
            }
            EXPECT_EQ(out[0], out[1]) << "restricted " << restricted << " schedule " << int(schedule);
            EXPECT_EQ(out[0], out[2]) << "restricted " << restricted << " schedule " << int(schedule);
        }
}

TEST(Ccvt, RegionsScheduleMatchesTheSortedQuality) {
    // Another exchange order, the same fixed points in distribution: mean and minimum
    // distance and energy within a few percent of the sorted order's, from the same start.
    auto start = RandomPoints(1500, 11);
    PointSetStats stats[2];
    for (int k = 0; k < 2; ++k) {
        auto p = start;
        CcvtOptions o;
        o.schedule = k ? CcvtSchedule::Regions : CcvtSchedule::Sorted;
        o.samplesPerSite = 128;
        o.maxIterations = 40;
        std::string e;
        ASSERT_TRUE(CapacityConstrainedOptimize(p, o, nullptr, &e)) << e;
        ASSERT_TRUE(ComputeStats(p, &stats[k], &e)) << e;
    }
    EXPECT_GT(stats[0].avgMindist, 0.85);
    EXPECT_NEAR(stats[1].avgMindist, stats[0].avgMindist, 0.01);
    EXPECT_GT(stats[1].mindist, stats[0].mindist - 0.08);
    EXPECT_LT(stats[1].energy, stats[0].energy * 1.1);
}

TEST(Ccvt, RestrictedIsDeterministic) {
    DisallowedRegion d = TileLikeRegion();
    auto a = RestrictedStart(d, 200, 30, 6), b = a;
    CcvtOptions o;
    o.samplesPerSite = 64;
    o.maxIterations = 10;
    o.fixedCount = 30;
    o.disallowed = &d;
    std::string e;
    ASSERT_TRUE(CapacityConstrainedOptimize(a, o, nullptr, &e)) << e;
    ASSERT_TRUE(CapacityConstrainedOptimize(b, o, nullptr, &e)) << e;
    EXPECT_EQ(a, b);
}

TEST(Fpo, RestrictedLargeRegionReachesItsTargetOnTheAllowedArea) {
    // Issue 9: with D = 90% of the torus a target relative to the whole torus can never be
    // reached; relative to the allowed area (RestrictedMaxMindist) it is, in few iterations.
    DisallowedRegion d({DisallowedRegion::Rectangle({0, 0}, {0.95, 0.95})});
    EXPECT_NEAR(d.AllowedArea(), 1 - 0.95 * 0.95, 1e-6);
    auto p = RestrictedStart(d, 512, 0, 12);
    FpoOptions o;
    o.disallowed = &d;
    o.targetMindist = 0.9;
    o.maxIterations = 300;
    FpoResult r;
    std::string e;
    ASSERT_TRUE(FarthestPointOptimize(p, o, &r, &e)) << e;
    EXPECT_GE(r.mindist, 0.9);
    EXPECT_LT(r.iterations, 300);
    for (const Point2d& q : p) EXPECT_FALSE(d.Contains(q));
    // deltaX as documented: the movable points' smallest local mindist over the allowed dmax.
    double dmaxA = RestrictedMaxMindist(p, 0, &d);
    EXPECT_NEAR(dmaxA, std::sqrt(2.0 * (1 - 0.95 * 0.95) / (std::sqrt(3.0) * 512)), 1e-6);
    std::vector<double> local = LocalMindists(p);
    double mn = 1e300;
    for (double v : local) mn = std::min(mn, v);
    EXPECT_NEAR(r.mindist, mn / dmaxA, 1e-9);
}

TEST(Fpo, RestrictedTileFrameReachesTheTarget) {
    auto reference = RandomPoints(256, 31);
    FpoOptions ro;
    std::string e;
    ASSERT_TRUE(FarthestPointOptimize(reference, ro, nullptr, &e)) << e;
    TileFrame t = MakeTileFrame(reference, 0.925, 32);
    auto p = t.points;
    FpoOptions o;
    o.fixedCount = t.fixed;
    o.disallowed = &t.region;
    o.targetMindist = 0.9;
    o.maxIterations = 200;
    FpoResult r;
    ASSERT_TRUE(FarthestPointOptimize(p, o, &r, &e)) << e;
    EXPECT_GE(r.mindist, 0.9);
    for (size_t i = 0; i < t.fixed; ++i) EXPECT_EQ(p[i], t.points[i]);
    for (size_t i = t.fixed; i < p.size(); ++i) EXPECT_FALSE(t.region.Contains(p[i])) << i;
}

// The flat triangulation (the default once CGAL's is 1-sheeted) gives the same points, bit
// for bit, as CGAL's throughout: every variant, plain and restricted (fixed points, a
// disallowed region with ghost vertices), and a set too small for the flat one (CGAL only).
TEST(Fpo, FlatTriangulationMatchesCgalBitForBit) {
    struct Case {
        size_t n;
        uint64_t seed;
        FpoVariant variant;
    };
    for (Case c : {Case{800, 3, FpoVariant::Hybrid}, Case{400, 4, FpoVariant::Global},
                   Case{400, 5, FpoVariant::Local}, Case{40, 6, FpoVariant::Hybrid},
                   Case{12, 7, FpoVariant::Global}}) {
        auto a = RandomPoints(c.n, c.seed), b = a;
        FpoOptions o;
        o.variant = c.variant;
        o.maxIterations = 60;
        o.parallelStrips = false;  // index order, as CGAL's path
        o.overRelaxation = 1;      // plain FPO, as CGAL's path
        FpoResult ra, rb;
        std::string e;
        ASSERT_TRUE(FarthestPointOptimize(a, o, &ra, &e)) << e;
        o.triangulation = FpoTriangulation::Cgal;
        ASSERT_TRUE(FarthestPointOptimize(b, o, &rb, &e)) << e;
        EXPECT_EQ(a, b) << c.n;
        EXPECT_EQ(ra.iterations, rb.iterations) << c.n;
        EXPECT_EQ(ra.mindist, rb.mindist) << c.n;
        EXPECT_GT(ra.iterations, 3) << c.n;
    }
    // An empty disc of radius 0.163: circles up to the edge of both the flat triangulation's
    // scope (1/6) and CGAL's 1-sheeted covering.
    for (FpoVariant v : {FpoVariant::Local, FpoVariant::Global}) {
        std::vector<Point2d> a;
        for (const Point2d& p : RandomPoints(3000, 13))
            if (std::hypot(p.x - 0.5, p.y - 0.5) > 0.163) a.push_back(p);
        auto b = a;
        FpoOptions o;
        o.variant = v;
        o.maxIterations = 10;
        o.parallelStrips = false;
        o.overRelaxation = 1;
        std::string e;
        ASSERT_TRUE(FarthestPointOptimize(a, o, nullptr, &e)) << e;
        o.triangulation = FpoTriangulation::Cgal;
        ASSERT_TRUE(FarthestPointOptimize(b, o, nullptr, &e)) << e;
        EXPECT_EQ(a, b);
    }
    auto reference = RandomPoints(256, 31);
    std::string e;
    ASSERT_TRUE(FarthestPointOptimize(reference, FpoOptions(), nullptr, &e)) << e;
    TileFrame t = MakeTileFrame(reference, 0.925, 32);
    for (FpoVariant v : {FpoVariant::Hybrid, FpoVariant::Global}) {
        auto a = t.points, b = t.points;
        FpoOptions o;
        o.variant = v;
        o.parallelStrips = false;
        o.fixedCount = t.fixed;
        o.disallowed = &t.region;
        o.maxIterations = 40;
        ASSERT_TRUE(FarthestPointOptimize(a, o, nullptr, &e)) << e;
        o.triangulation = FpoTriangulation::Cgal;
        ASSERT_TRUE(FarthestPointOptimize(b, o, nullptr, &e)) << e;
        EXPECT_EQ(a, b);
        size_t moved = 0;
        for (size_t i = t.fixed; i < a.size(); ++i) moved += !(a[i] == t.points[i]);
        EXPECT_GT(moved, (a.size() - t.fixed) / 2);
    }
}

// The default local iterations move strip by strip in parallel: the same points for 1, 2
// and 4 threads, and the quality of the index-order run (from the same start).
TEST(Fpo, ParallelStripsAreTheSameForAnyThreadCount) {
    auto start = RandomPoints(4096, 21);
    std::vector<std::vector<Point2d>> out;
    std::vector<FpoResult> res;
    for (int threads : {1, 2, 4}) {
        auto p = start;
        FpoOptions o;
        o.targetMindist = 0.9;
        FpoResult r;
        std::string e;
        bool ok = false;
        tbb::task_arena arena(threads);
        arena.execute([&] { ok = FarthestPointOptimize(p, o, &r, &e); });
        ASSERT_TRUE(ok) << e;
        out.push_back(p);
        res.push_back(r);
    }
    EXPECT_EQ(out[0], out[1]);
    EXPECT_EQ(out[0], out[2]);
    EXPECT_EQ(res[0].iterations, res[1].iterations);
    auto q = start;
    FpoOptions o;
    o.targetMindist = 0.9;
    o.parallelStrips = false;
    FpoResult r;
    std::string e;
    ASSERT_TRUE(FarthestPointOptimize(q, o, &r, &e)) << e;
    EXPECT_NE(q, out[0]);  // the strips did run (another order of moves)
    EXPECT_GE(res[0].mindist, 0.9);
    EXPECT_NEAR(res[0].avgMindist, r.avgMindist, 0.002);
    EXPECT_LE(res[0].iterations, r.iterations + 10);
}

// Over-relaxed local moves (the default, FpoOptions::overRelaxation 1.5) reach the target in
// far fewer iterations than plain FPO from the same random points, with the thesis's quality
// (Table 4.1: mean delta_x ~0.93, psi ~0.43, irregular); 1 is plain FPO; restricted runs and
// the local variant are plain FPO whatever the option; values outside [1, 2) are refused.
TEST(Fpo, OverRelaxationNeedsFewerIterationsForTheSameQuality) {
    auto start = RandomPoints(4096, 8);
    FpoResult plain, over;
    std::string e;
    auto p = start, q = start;
    FpoOptions o;
    o.overRelaxation = 1;
    ASSERT_TRUE(FarthestPointOptimize(p, o, &plain, &e)) << e;
    o.overRelaxation = 1.5;
    ASSERT_TRUE(FarthestPointOptimize(q, o, &over, &e)) << e;
    EXPECT_NE(p, q);
    EXPECT_GE(plain.mindist, 0.925);
    EXPECT_GE(over.mindist, 0.925);
    EXPECT_LT(over.iterations * 2, plain.iterations) << over.iterations << " " << plain.iterations;
    PointSetStats sp, sq;
    ASSERT_TRUE(ComputeStats(p, &sp, &e)) << e;
    ASSERT_TRUE(ComputeStats(q, &sq, &e)) << e;
    EXPECT_GE(sq.mindist, 0.925);
    EXPECT_GE(sq.avgMindist, 0.930);
    EXPECT_GE(sq.avgMindist, sp.avgMindist - 0.001);
    EXPECT_LE(sq.psi, 0.45);
    EXPECT_NEAR(sq.psi, sp.psi, 0.02);

    // Runs that must ignore the option: the same points with w = 1 and with w.
    auto sameWithAndWithout = [&](const std::vector<Point2d>& from, FpoOptions with, double w) {
        auto a = from, b = from;
        with.overRelaxation = 1;
        EXPECT_TRUE(FarthestPointOptimize(a, with, nullptr, &e)) << e;
        with.overRelaxation = w;
        EXPECT_TRUE(FarthestPointOptimize(b, with, nullptr, &e)) << e;
        return a == b;
    };
    auto reference = RandomPoints(256, 31);
    ASSERT_TRUE(FarthestPointOptimize(reference, FpoOptions(), nullptr, &e)) << e;
    TileFrame t = MakeTileFrame(reference, 0.925, 32);
    FpoOptions r;
    r.fixedCount = t.fixed;
    r.disallowed = &t.region;
    r.maxIterations = 30;
    EXPECT_TRUE(sameWithAndWithout(t.points, r, 1.9)) << "restricted";
    // The local variant stays the thesis's (only the hybrid's local phase is over-relaxed).
    FpoOptions lo;
    lo.variant = FpoVariant::Local;
    lo.maxIterations = 20;
    EXPECT_TRUE(sameWithAndWithout(RandomPoints(1024, 9), lo, 1.5)) << "local";

    for (double w : {0.5, 0.999, 2.0, std::nan("")}) {
        auto c = RandomPoints(64, 1);
        FpoOptions bad;
        bad.overRelaxation = w;
        e.clear();
        EXPECT_FALSE(FarthestPointOptimize(c, bad, nullptr, &e)) << w;
        EXPECT_NE(e.find("over-relaxation"), std::string::npos) << e;
    }
}

TEST(Region, AreaOfOverlappingWrappedPolygons) {
    // An octagon across the torus corner (wraps into four pieces) and a rectangle overlapping it.
    double edge = 0.2;
    DisallowedRegion oct({DisallowedRegion::Octagon({0, 0}, edge)});
    EXPECT_NEAR(oct.Area(), 2 * (1 + std::sqrt(2.0)) * edge * edge, 1e-6);
    DisallowedRegion both({DisallowedRegion::Octagon({0, 0}, edge),
                           DisallowedRegion::Rectangle({-0.1, -0.1}, {0.5, 0.1})});
    // The rectangle's part outside the octagon: [0.1 + ..., 0.5] x [-0.1, 0.1] is outside
    // when x > the octagon's half-width at |y| <= 0.1 (inradius 0.2414 > 0.1: the edge x = r).
    double inradius = edge * (1 + std::sqrt(2.0)) / 2;
    EXPECT_NEAR(both.Area(), oct.Area() + (0.5 - inradius) * 0.2, 1e-6);
    // Box test: a box far away is outside, one overlapping is not.
    EXPECT_TRUE(both.BoxOutside({0.6, 0.6}, {0.7, 0.7}));
    EXPECT_FALSE(both.BoxOutside({0.45, 0.05}, {0.55, 0.15}));
    EXPECT_FALSE(both.BoxOutside({0.95, 0.95}, {0.97, 0.97}));  // the wrapped octagon
    for (const Point2d& q : both.DeepPoints(0.02, 0.05)) EXPECT_TRUE(both.Contains(q));
}

TEST(Lloyd, ConvergesTowardsRegularity) {
    auto p = RandomPoints(400, 8);
    int done = 0;
    std::string e;
    ASSERT_TRUE(LloydRelax(p, 300, 1e-7, &done, &e)) << e;
    PointSetStats s;
    ASSERT_TRUE(ComputeStats(p, &s, &e));
    EXPECT_GT(s.psi, 0.7);  // the regularity the thesis warns about
    EXPECT_GT(s.avgMindist, 0.9);
}
