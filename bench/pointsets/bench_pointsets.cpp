// Speed of the point-set optimisers and metrics. FPO is serial; CCVT runs in parallel (its
// rows report wall time and the CPU time of the whole process).
//   build/bench/pointsets/bench_pointsets --benchmark_repetitions=3
//       --benchmark_report_aggregates_only=true
//   ... --benchmark_filter='FpoToTarget'   (the speed targets)
#include <benchmark/benchmark.h>

#include <cmath>

#include "tessera/pointsets/ccvt.h"
#include "tessera/pointsets/fpo.h"
#include "tessera/pointsets/generators.h"
#include "tessera/pointsets/metrics.h"
#include "tessera/pointsets/region.h"

using namespace tessera::pointsets;

namespace {

void RunFpo(benchmark::State& state, FpoVariant variant, double target, int maxIterations,
            double overRelaxation = FpoOptions().overRelaxation) {
    size_t n = size_t(state.range(0));
    FpoResult result;
    uint64_t seed = 1;
    for (auto _ : state) {
        state.PauseTiming();
        std::vector<Point2d> points = RandomPoints(n, seed++);
        state.ResumeTiming();
        FpoOptions options;
        options.variant = variant;
        options.targetMindist = target;
        options.maxIterations = maxIterations;
        options.overRelaxation = overRelaxation;
        std::string error;
        if (!FarthestPointOptimize(points, options, &result, &error)) state.SkipWithError(error.c_str());
    }
    state.counters["iterations"] = result.iterations;
    state.counters["deltaX"] = result.mindist;
    state.counters["avgMindist"] = result.avgMindist;
}

// The speed targets: 4096 random points to deltaX >= 0.925, 65536 and 262144 to >= 0.92.
// variant 3: the hybrid as before the over-relaxation (FpoOptions::overRelaxation = 1).
void BM_FpoToTarget(benchmark::State& s) {
    int v = int(s.range(1));
    RunFpo(s, v == 3 ? FpoVariant::Hybrid : FpoVariant(v), s.range(0) > 8192 ? 0.92 : 0.925, 5000,
           v == 3 ? 1.0 : FpoOptions().overRelaxation);
}
// Wall time and the CPU time of the whole process (the default's local iterations run strip
// by strip on all threads; `taskset -c 0` gives the one-thread figures).
BENCHMARK(BM_FpoToTarget)
    ->ArgNames({"n", "variant"})  // variant 0 global, 1 local, 2 hybrid (default), 3 plain hybrid
    ->Args({4096, 2})->Args({4096, 0})->Args({4096, 1})->Args({4096, 3})
    ->Args({65536, 2})->Args({65536, 3})->Args({262144, 2})->Args({262144, 3})
    ->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime()->MeasureProcessCPUTime();

// FPO from random points (n = range 0, seed = range 2) with options `o`; the counters give the
// iterations and the quality of the result (deltaX, mean delta_x, psi).
void FpoQualityRun(benchmark::State& s, FpoOptions o) {
    FpoResult result;
    std::vector<Point2d> points;
    o.maxIterations = 5000;
    for (auto _ : s) {
        points = RandomPoints(size_t(s.range(0)), uint64_t(s.range(2)));
        std::string error;
        if (!FarthestPointOptimize(points, o, &result, &error)) s.SkipWithError(error.c_str());
    }
    PointSetStats st;
    std::string error;
    ComputeStats(points, &st, &error);
    s.counters["iterations"] = result.iterations;
    s.counters["deltaX"] = st.mindist;
    s.counters["avgMindist"] = st.avgMindist;
    s.counters["psi"] = st.psi;
}

// Quality of the default against the arithmetic and order of before issue 16
// (FpoTriangulation::CgalLegacy, the same points as then) from the same random points:
// deltaX, mean delta_x and psi (bond-orientational order) of the result, per seed.
void BM_FpoQuality(benchmark::State& s) {
    FpoOptions o;
    if (s.range(1) == 1) o.triangulation = FpoTriangulation::CgalLegacy;
    FpoQualityRun(s, o);
}
BENCHMARK(BM_FpoQuality)
    ->ArgNames({"n", "legacy", "seed"})  // legacy 1: before issue 16
    ->ArgsProduct({{4096}, {1, 0}, {1, 2, 3, 4, 5}})
    ->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime()->MeasureProcessCPUTime();

// Over-relaxation of the local moves (FpoOptions::overRelaxation, in tenths; 10 = plain FPO,
// the default before) from the same random points, per seed: iterations to deltaX 0.925 and
// the quality of the result (deltaX, mean delta_x, psi).
void BM_FpoOverRelaxation(benchmark::State& s) {
    FpoOptions o;
    o.overRelaxation = double(s.range(1)) / 10;
    FpoQualityRun(s, o);
}
BENCHMARK(BM_FpoOverRelaxation)
    ->ArgNames({"n", "omega10", "seed"})
    ->ArgsProduct({{4096}, {10, 15}, {1, 2, 3, 4, 5, 6, 7, 8}})
    ->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime()->MeasureProcessCPUTime();

// The hybrid's switch from global to local (gain threshold in 1/10000 of dmax per
// iteration; the default is 20): 4096 random points to deltaX 0.925.
void BM_FpoHybridSwitch(benchmark::State& s) {
    FpoResult result;
    for (auto _ : s) {
        std::vector<Point2d> points = RandomPoints(size_t(s.range(1)), 1);
        FpoOptions o;
        o.hybridSwitchGain = double(s.range(0)) * 1e-4;
        o.maxIterations = 5000;
        std::string error;
        if (!FarthestPointOptimize(points, o, &result, &error)) s.SkipWithError(error.c_str());
    }
    s.counters["iterations"] = result.iterations;
    s.counters["deltaX"] = result.mindist;
    s.counters["avgMindist"] = result.avgMindist;
}
BENCHMARK(BM_FpoHybridSwitch)->ArgNames({"switchGain", "n"})
    ->ArgsProduct({{20, 100, 300, 1000, 100000}, {4096}})
    ->Unit(benchmark::kSecond)->Iterations(1);

// Time per full iteration against n (from random points, first 5 iterations).
void BM_FpoIterations(benchmark::State& s) {
    RunFpo(s, FpoVariant(s.range(1)), 0, 5);
    s.SetItemsProcessed(s.iterations() * 5);  // items = full iterations
}
BENCHMARK(BM_FpoIterations)
    ->ArgNames({"n", "variant"})
    ->Args({1024, 0})->Args({4096, 0})->Args({16384, 0})->Args({65536, 0})
    ->Args({1024, 1})->Args({4096, 1})->Args({16384, 1})->Args({65536, 1})
    ->Unit(benchmark::kMillisecond)->Iterations(1);

// Capacity-constrained points: 4096 at 1024 samples per site (the target), and the growth
// with the resolution m/n at a fixed iteration count.
void BM_Ccvt(benchmark::State& s) {
    size_t n = size_t(s.range(0));
    CcvtResult result;
    uint64_t seed = uint64_t(s.range(4));
    std::vector<Point2d> points;
    for (auto _ : s) {
        s.PauseTiming();
        points = RandomPoints(n, seed);
        s.ResumeTiming();
        CcvtOptions options;
        options.samplesPerSite = int(s.range(1));
        if (s.range(2) > 0) options.maxIterations = int(s.range(2));
        options.schedule = CcvtSchedule(s.range(3));
        options.seed = seed;
        std::string error;
        if (!CapacityConstrainedOptimize(points, options, &result, &error)) s.SkipWithError(error.c_str());
    }
    s.counters["iterations"] = result.iterations;
    s.counters["deltaX"] = result.mindist;
    s.counters["avgMindist"] = result.avgMindist;
    PointSetStats stats;
    std::string error;
    if (ComputeStats(points, &stats, &error)) s.counters["energy"] = stats.energy;
}
// schedule: 0 auto (regions from n = 864), 1 sorted (the order before issue 16), 2 regions.
// Time against m/n: the n:1024 rows (20 iterations), as in docs/pointset-optimizers.md.
BENCHMARK(BM_Ccvt)
    ->ArgNames({"n", "samplesPerSite", "iterations", "schedule", "seed"})  // iterations 0: the default cap
    ->Args({4096, 1024, 0, 0, 1})->Args({4096, 1024, 0, 1, 1})
    ->Args({1024, 256, 20, 0, 1})->Args({1024, 1024, 20, 0, 1})->Args({1024, 4096, 20, 0, 1})
    ->Args({1024, 256, 20, 1, 1})->Args({1024, 1024, 20, 1, 1})->Args({1024, 4096, 20, 1, 1})
    ->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime()->MeasureProcessCPUTime();
// Quality of the two schedules over seeds (the same start points for both).
BENCHMARK(BM_Ccvt)
    ->Name("BM_CcvtSeeds")
    ->ArgNames({"n", "samplesPerSite", "iterations", "schedule", "seed"})
    ->ArgsProduct({{4096}, {1024}, {0}, {1, 2}, {1, 2, 3, 4}})
    ->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime()->MeasureProcessCPUTime();

// The tile-set builder's case (thesis 4.5): the interior of a tile between the fixed points
// of its frame (corner octagon and edge rectangles of a reference set, d = 0.925 dmax for
// FPO, 0.75 dmax for CCVT), a few hundred points, called thousands of times. Counters: the
// whole set's deltaX (frame and interior together, relative to dmax(n)), the movable
// points' restricted deltaX, and E' of the whole set.
struct TileFrame {
    DisallowedRegion region;
    std::vector<Point2d> points;  // fixed first
    size_t fixed = 0;
};
TileFrame MakeTileFrame(const std::vector<Point2d>& reference, double dNormalised, uint64_t seed) {
    double d = dNormalised * MaxMindist(reference.size());
    double halfWidth = 0.5 * (1 - (1 + std::sqrt(2.0)) * d);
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

void TileCounters(benchmark::State& s, const std::vector<Point2d>& points, double restricted) {
    PointSetStats stats;
    std::string error;
    ComputeStats(points, &stats, &error);
    s.counters["deltaX"] = stats.mindist;
    s.counters["avgMindist"] = stats.avgMindist;
    s.counters["energy"] = stats.energy;
    s.counters["restrictedDeltaX"] = restricted;
}

// Arguments: n, restricted step (0 thesis, 1 improved), seed.
void BM_CcvtTileInterior(benchmark::State& s) {
    size_t n = size_t(s.range(0));
    uint64_t seed = uint64_t(s.range(2));
    CcvtOptions ro;
    ro.samplesPerSite = 1024;
    ro.seed = seed;
    std::vector<Point2d> reference = RandomPoints(n, seed);
    std::string error;
    CapacityConstrainedOptimize(reference, ro, nullptr, &error);
    TileFrame t = MakeTileFrame(reference, 0.75, seed + 1000);
    std::vector<Point2d> points;
    CcvtResult result;
    for (auto _ : s) {
        points = t.points;
        CcvtOptions o = ro;
        o.seed = seed + 2000;
        o.fixedCount = t.fixed;
        o.disallowed = &t.region;
        o.restrictedStep = s.range(1) ? CcvtRestrictedStep::Improved : CcvtRestrictedStep::Thesis;
        if (!CapacityConstrainedOptimize(points, o, &result, &error)) s.SkipWithError(error.c_str());
    }
    TileCounters(s, points, result.mindist);
    s.counters["iterations"] = result.iterations;
}
BENCHMARK(BM_CcvtTileInterior)
    ->ArgNames({"n", "improved", "seed"})
    ->ArgsProduct({{256}, {0, 1}, {1, 2, 3, 4, 5, 6, 7, 8, 9, 10}})
    ->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime()->MeasureProcessCPUTime();

void BM_FpoTileInterior(benchmark::State& s) {
    size_t n = size_t(s.range(0));
    uint64_t seed = uint64_t(s.range(1));
    std::vector<Point2d> reference = RandomPoints(n, seed);
    std::string error;
    FarthestPointOptimize(reference, FpoOptions(), nullptr, &error);
    TileFrame t = MakeTileFrame(reference, 0.925, seed + 1000);
    std::vector<Point2d> points;
    FpoResult result;
    for (auto _ : s) {
        points = t.points;
        FpoOptions o;
        o.fixedCount = t.fixed;
        o.disallowed = &t.region;
        if (!FarthestPointOptimize(points, o, &result, &error)) s.SkipWithError(error.c_str());
    }
    TileCounters(s, points, result.mindist);
    s.counters["iterations"] = result.iterations;
}
BENCHMARK(BM_FpoTileInterior)
    ->ArgNames({"n", "seed"})
    ->ArgsProduct({{256}, {1, 2, 3}})
    ->Unit(benchmark::kMillisecond);

// Restricted FPO: cost of 20 full iterations of 4096 points against the size of an empty
// disallowed square [0, a]^2 (a = 0: unrestricted). Issue 9: 7x at a = 0.3 before the ghost
// vertices.
void BM_FpoRestrictedIterations(benchmark::State& s) {
    double a = double(s.range(0)) / 100;
    DisallowedRegion region;
    if (a > 0) region = DisallowedRegion({DisallowedRegion::Rectangle({0, 0}, {a, a})});
    std::vector<Point2d> pool = RandomPoints(64 * 4096, 5), start;
    for (const Point2d& p : pool)
        if (start.size() < 4096 && !region.Contains(p)) start.push_back(p);
    FpoResult result;
    for (auto _ : s) {
        std::vector<Point2d> points = start;
        FpoOptions o;
        o.variant = FpoVariant::Global;
        o.targetMindist = 0;
        o.maxIterations = 20;
        o.disallowed = a > 0 ? &region : nullptr;
        std::string error;
        if (!FarthestPointOptimize(points, o, &result, &error)) s.SkipWithError(error.c_str());
    }
    s.counters["deltaX"] = result.mindist;
}
BENCHMARK(BM_FpoRestrictedIterations)->ArgName("squarePercent")->Arg(0)->Arg(30)->Arg(60)->Arg(90)
    ->Unit(benchmark::kMillisecond)->Iterations(1);

// All four measures of 65536 points (one toroidal Delaunay triangulation).
void BM_Stats(benchmark::State& s) {
    std::vector<Point2d> points = RandomPoints(size_t(s.range(0)), 3);
    PointSetStats stats;
    for (auto _ : s) {
        std::string error;
        if (!ComputeStats(points, &stats, &error)) s.SkipWithError(error.c_str());
        benchmark::DoNotOptimize(stats);
    }
    s.counters["psi"] = stats.psi;
}
BENCHMARK(BM_Stats)->Arg(4096)->Arg(65536)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
