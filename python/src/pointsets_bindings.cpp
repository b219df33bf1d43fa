// tessera.pointsets: the offline generators, optimisers (FPO, capacity-constrained points,
// Lloyd), post-processes and metrics of tessera::pointsets on numpy arrays of shape (n, 2) in
// the unit torus. Long calls release the GIL and stop on Ctrl-C.

#include <string>
#include <vector>

#include <nanobind/stl/optional.h>
#include <nanobind/stl/pair.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/tuple.h>
#include <nanobind/stl/vector.h>

#include "bindings.h"
#include "tessera/pointsets/ccvt.h"
#include "tessera/pointsets/fpo.h"
#include "tessera/pointsets/generators.h"
#include "tessera/pointsets/metrics.h"
#include "tessera/pointsets/partition.h"
#include "tessera/pointsets/rank.h"
#include "tessera/pointsets/region.h"
#include "tessera/samplers/post_process.h"

namespace tessera::python {

namespace {

using namespace tessera::pointsets;

void CheckCount(long long n) {
    if (n < 1 || n > (1ll << 26))
        RaiseValueError("n: must be in [1, 2^26], got " + std::to_string(n));
}

void CheckUnitSquare(const std::vector<Point2d>& points, const char* what) {
    for (size_t i = 0; i < points.size(); ++i) {
        const Point2d p = points[i];
        if (!(p.x >= 0 && p.x < 1 && p.y >= 0 && p.y < 1))
            RaiseValueError(std::string(what) + ": point " + std::to_string(i) +
                            " lies outside [0, 1)^2");
    }
}

// A region given as a sequence of convex polygons, each an array of shape (k, 2) listed
// counter-clockwise (octagon() and rectangle() make them).
DisallowedRegion ToRegion(const std::optional<std::vector<PointArrayIn>>& polygons) {
    std::vector<ConvexPolygon> out;
    if (polygons)
        for (const auto& a : *polygons) {
            ConvexPolygon poly;
            poly.vertices = ToPoints(a);
            if (poly.vertices.size() < 3) RaiseValueError("region: a polygon needs at least 3 vertices");
            for (const auto& v : poly.vertices)
                if (!std::isfinite(v.x) || !std::isfinite(v.y))
                    RaiseValueError("region: vertex coordinates must be finite");
            out.push_back(std::move(poly));
        }
    return DisallowedRegion(std::move(out));
}

std::vector<std::vector<Point2d>> ToSets(const std::vector<PointArrayIn>& arrays) {
    std::vector<std::vector<Point2d>> sets;
    for (const auto& a : arrays) sets.push_back(ToPoints(a));
    if (sets.empty()) RaiseValueError("sets: need at least one point set");
    for (const auto& s : sets) {
        if (s.size() != sets[0].size()) RaiseValueError("sets: every set must have the same n");
        CheckUnitSquare(s, "sets");
    }
    return sets;
}

nb::dict FpoInfo(const FpoResult& r) {
    nb::dict d;
    d["iterations"] = r.iterations;
    d["mindist"] = r.mindist;
    d["avg_mindist"] = r.avgMindist;
    return d;
}

std::pair<PointArrayOut, nb::dict> Fpo(const PointArrayIn& initial, const std::string& variant,
                                       double target, double minGain, int maxIterations,
                                       double overRelaxation, size_t fixed,
                                       const std::optional<std::vector<PointArrayIn>>& region,
                                       nb::object progress) {
    std::vector<Point2d> points = ToPoints(initial);
    CheckUnitSquare(points, "points");
    FpoOptions o;
    if (variant == "global") o.variant = FpoVariant::Global;
    else if (variant == "local") o.variant = FpoVariant::Local;
    else if (variant == "hybrid") o.variant = FpoVariant::Hybrid;
    else RaiseValueError("variant: expected 'global', 'local' or 'hybrid', got '" + variant + "'");
    o.targetMindist = target;
    o.minGain = minGain;
    o.maxIterations = maxIterations;
    if (!(overRelaxation >= 1 && overRelaxation < 2))
        RaiseValueError("over_relaxation: must be in [1, 2), got " + std::to_string(overRelaxation));
    o.overRelaxation = overRelaxation;
    o.fixedCount = fixed;
    const DisallowedRegion d = ToRegion(region);
    if (!d.Empty()) o.disallowed = &d;
    FpoResult r;
    std::string error;
    auto callback = InterruptibleProgress(std::move(progress));
    const bool ok = WithoutGil([&] { return FarthestPointOptimize(points, o, &r, &error, callback); });
    if (!ok) RaiseValueError(error);
    return {FromPoints(std::move(points)), FpoInfo(r)};
}

std::pair<PointArrayOut, nb::dict> Ccvt(const PointArrayIn& initial, int samplesPerSite,
                                        int maxIterations, uint64_t seed, size_t fixed,
                                        const std::optional<std::vector<PointArrayIn>>& region,
                                        nb::object progress) {
    std::vector<Point2d> points = ToPoints(initial);
    CheckUnitSquare(points, "points");
    CcvtOptions o;
    o.samplesPerSite = samplesPerSite;
    o.maxIterations = maxIterations;
    o.seed = seed;
    o.fixedCount = fixed;
    const DisallowedRegion d = ToRegion(region);
    if (!d.Empty()) o.disallowed = &d;
    CcvtResult r;
    std::string error;
    auto callback = InterruptibleProgress(std::move(progress));
    const bool ok =
        WithoutGil([&] { return CapacityConstrainedOptimize(points, o, &r, &error, callback); });
    if (!ok) RaiseValueError(error);
    nb::dict info;
    info["iterations"] = r.iterations;
    info["mindist"] = r.mindist;
    info["avg_mindist"] = r.avgMindist;
    return {FromPoints(std::move(points)), info};
}

PointArrayOut Lloyd(const PointArrayIn& initial, int iterations, double tolerance,
                    nb::object progress) {
    std::vector<Point2d> points = ToPoints(initial);
    CheckUnitSquare(points, "points");
    int done = 0;
    std::string error;
    auto callback = InterruptibleProgress(std::move(progress));
    const bool ok =
        WithoutGil([&] { return LloydRelax(points, iterations, tolerance, &done, &error, callback); });
    if (!ok) RaiseValueError(error);
    return FromPoints(std::move(points));
}

nb::dict Stats(const PointArrayIn& array, bool discrepancy) {
    std::vector<Point2d> points = ToPoints(array);
    CheckUnitSquare(points, "points");
    PointSetStats s;
    std::string error;
    double dstar = -1;
    bool ok = WithoutGil([&] {
        if (!ComputeStats(points, &s, &error)) return false;
        if (discrepancy && !StarDiscrepancy(points, &dstar, &error)) return false;
        return true;
    });
    if (!ok) RaiseValueError(error);
    nb::dict d;
    d["n"] = s.n;
    d["mindist"] = s.mindist;
    d["avg_mindist"] = s.avgMindist;
    d["psi"] = s.psi;
    d["psi_bond"] = s.psiBond;
    d["energy"] = s.energy;
    if (discrepancy) d["star_discrepancy"] = dstar;
    return d;
}

}  // namespace

void BindPointsets(nb::module_& m) {
    m.doc() = "Point sets in the unit torus [0,1)^2 (thesis chapter 4, appendix A): generators, "
              "farthest-point optimization, capacity-constrained points, rank, partition, "
              "latinize and the metrics of 4.1, 5.1 and 5.2. Arrays have shape (n, 2).";

    m.def("random", [](long long n, uint64_t seed) { CheckCount(n); return FromPoints(RandomPoints(size_t(n), seed)); },
          nb::arg("n"), nb::arg("seed") = 1, "n independent uniform points (a Poisson process conditioned on n).");
    m.def("jitter", [](long long n, uint64_t seed) { CheckCount(n); return FromPoints(JitteredPoints(size_t(n), seed)); },
          nb::arg("n"), nb::arg("seed") = 1, "Jittered grid: one uniform point per cell of a near-square grid.");
    m.def("dart", [](long long n, double threshold, uint64_t seed) {
              CheckCount(n);
              if (!(threshold > 0 && threshold < 1)) RaiseValueError("threshold: must be in (0, 1)");
              std::vector<Point2d> p;
              std::string error;
              bool ok = WithoutGil([&] { return DartThrowing(size_t(n), threshold, seed, &p, &error); });
              if (!ok) RaiseValueError(error);
              return FromPoints(std::move(p));
          },
          nb::arg("n"), nb::arg("threshold") = 0.75, nb::arg("seed") = 1,
          "Dart throwing (Poisson disk): candidates closer than threshold * dmax to an accepted point are rejected.");
    m.def("best_candidate", [](long long n, uint64_t seed, double k) {
              CheckCount(n);
              if (!(k > 0)) RaiseValueError("candidates: must be > 0");
              return FromPoints(WithoutGil([&] { return BestCandidate(size_t(n), seed, k); }));
          },
          nb::arg("n"), nb::arg("seed") = 1, nb::arg("candidates") = 1.0,
          "Mitchell's best-candidate points (candidates * k + 1 candidates for point k).");
    m.def("halton", [](long long n, uint64_t seed) { CheckCount(n); return FromPoints(HaltonPoints(size_t(n), seed)); },
          nb::arg("n"), nb::arg("seed") = 0, "Halton (2, 3); seed != 0 applies random digit permutations.");
    m.def("sobol", [](long long n, uint64_t seed) { CheckCount(n); return FromPoints(SobolPoints(size_t(n), seed)); },
          nb::arg("n"), nb::arg("seed") = 0, "The first n points of the Sobol (0,2)-sequence; seed != 0 Owen-scrambles them.");
    m.def("hexgrid", [](int cols, int rows) {
              if (cols < 1 || rows < 2 || rows % 2 != 0 || (long long)cols * rows > (1ll << 26))
                  RaiseValueError("hexgrid: need cols >= 1 and an even rows >= 2");
              return FromPoints(HexagonalLattice(cols, rows));
          },
          nb::arg("cols"), nb::arg("rows"), "Hexagonal lattice of cols x rows points that wraps on the torus.");
    m.def("rank1", [](long long n) { CheckCount(n); return FromPoints(Rank1Lattice(size_t(n))); },
          nb::arg("n"), "Rank-1 (Korobov) lattice with the largest toroidal mindist.");

    m.def("fpo", &Fpo, nb::arg("points"), nb::arg("variant") = "hybrid", nb::arg("target") = 0.925,
          nb::arg("min_gain") = 1e-9, nb::arg("max_iterations") = 2000,
          nb::arg("over_relaxation") = 1.5, nb::arg("fixed") = 0,
          nb::arg("region") = nb::none(), nb::arg("progress") = nb::none(),
          "Farthest-point optimization (thesis 4.4) of the initial points: every point in turn "
          "moves to the centre of the largest empty circle. Stops at the target global mindist "
          "deltaX (relative to dmax; 0 = off), when the average mindist gains less than min_gain "
          "three times in a row, or at max_iterations. over_relaxation: of the hybrid's local "
          "moves, in [1, 2) (1: plain FPO; the tool's --over-relaxation). Restricted (4.5): the first `fixed` points "
          "stay put and no point is moved into `region`. Returns (points, info).");
    m.def("ccvt", &Ccvt, nb::arg("points"), nb::arg("samples_per_site") = 1024,
          nb::arg("max_iterations") = 80, nb::arg("seed") = 1, nb::arg("fixed") = 0,
          nb::arg("region") = nb::none(), nb::arg("progress") = nb::none(),
          "Capacity-constrained points (thesis 4.3, Balzer-Heck): Lloyd-like iterations on a "
          "capacity-constrained Voronoi tessellation of samples_per_site * n jittered samples. "
          "Restricted (4.5) as fpo(). Returns (points, info).");
    m.def("lloyd", &Lloyd, nb::arg("points"), nb::arg("iterations") = 500, nb::arg("tolerance") = 1e-6,
          nb::arg("progress") = nb::none(),
          "Lloyd's method (centroidal Voronoi tessellation) on the torus.");

    m.def("octagon", [](std::pair<double, double> c, double edge) {
              if (!(edge > 0) || !std::isfinite(edge)) RaiseValueError("edge: must be a positive number");
              return FromPoints(std::move(DisallowedRegion::Octagon({c.first, c.second}, edge).vertices));
          },
          nb::arg("centre"), nb::arg("edge"),
          "The regular octagon of edge length `edge` centred on a tile corner (thesis Fig. 4.10), as a region polygon.");
    m.def("rectangle", [](std::pair<double, double> lo, std::pair<double, double> hi) {
              if (!(hi.first > lo.first && hi.second > lo.second)) RaiseValueError("rectangle: need lower < upper");
              return FromPoints(std::move(
                  DisallowedRegion::Rectangle({lo.first, lo.second}, {hi.first, hi.second}).vertices));
          },
          nb::arg("lower"), nb::arg("upper"), "An axis-aligned rectangle as a region polygon.");

    m.def("rank", [](const PointArrayIn& a, uint64_t seed) {
              auto p = ToPoints(a);
              CheckUnitSquare(p, "points");
              return FromPoints(WithoutGil([&] { return RankPoints(p, seed); }));
          },
          nb::arg("points"), nb::arg("seed") = 1,
          "Rank (thesis A.3): the points reordered so that every prefix is well distributed.");
    m.def("partition", [](const PointArrayIn& a, int subsets, uint64_t seed, int maxIterations) {
              auto p = ToPoints(a);
              CheckUnitSquare(p, "points");
              PartitionResult r;
              std::string error;
              bool ok = WithoutGil([&] { return PartitionPoints(p, subsets, seed, &r, &error, maxIterations); });
              if (!ok) RaiseValueError(error);
              std::vector<int32_t> subset(r.subset.begin(), r.subset.end());
              const size_t n = subset.size();
              nb::dict info;
              info["iterations"] = r.iterations;
              info["swaps"] = r.swaps;
              info["avg_mindist"] = r.avgMindist;
              return std::make_pair(OwnedArray(std::move(subset), {n}), info);
          },
          nb::arg("points"), nb::arg("subsets"), nb::arg("seed") = 1, nb::arg("max_iterations") = 10000,
          "Partition (thesis A.2, optimized partition with most-beneficial swaps) into `subsets` "
          "equal subsets whose average mindists are high. Returns (subset of every point, info).");
    m.def("latinize", [](const PointArrayIn& a, uint64_t seed) {
              auto p = ToPoints(a);
              CheckUnitSquare(p, "points");
              samplers::Latinize(p, seed);
              return FromPoints(std::move(p));
          },
          nb::arg("points"), nb::arg("seed") = 1,
          "Latinize (thesis A.4): the least movement that gives every row and column stratum one point.");
    m.def("rotate", [](const PointArrayIn& a, std::pair<double, double> shift) {
              if (!std::isfinite(shift.first) || !std::isfinite(shift.second))
                  RaiseValueError("shift: must be finite");
              auto p = ToPoints(a);
              samplers::CranleyPattersonRotate(p, {shift.first, shift.second});
              return FromPoints(std::move(p));
          },
          nb::arg("points"), nb::arg("shift"), "Cranley-Patterson rotation: a toroidal shift of every point.");

    m.def("stats", &Stats, nb::arg("points"), nb::arg("discrepancy") = true,
          "Metrics (thesis 4.1): global mindist deltaX ('mindist') and average mindist "
          "('avg_mindist') relative to dmax = sqrt(2 / (sqrt(3) n)), bond-orientational order psi "
          "('psi', consecutive-neighbour form; 'psi_bond', bond-angle form), CCVT energy E' "
          "('energy') and the exact star discrepancy (n <= 20000).");
    m.def("rdf", [](const std::vector<PointArrayIn>& arrays, double maxRadius, double binWidth) {
              if (!(binWidth > 1e-4 && binWidth <= maxRadius && maxRadius <= 64))
                  RaiseValueError("rdf: need 1e-4 < bin_width <= max_radius <= 64");
              auto sets = ToSets(arrays);
              RadialDistribution r = WithoutGil([&] { return ComputeRdf(sets, maxRadius, binWidth); });
              const size_t n = r.radius.size();
              return std::make_pair(OwnedArray(std::move(r.radius), {n}), OwnedArray(std::move(r.g), {n}));
          },
          nb::arg("sets"), nb::arg("max_radius") = 4.0, nb::arg("bin_width") = 0.05,
          "Radial distribution function (thesis 5.1) over sets of equal n: (radius in units of "
          "dmax, g), normalised so that random points give 1.");
    m.def("spectrum", [](const std::vector<PointArrayIn>& arrays, double window, double ringWidth) {
              if (!(window > 0 && window <= 64 && ringWidth > 0)) RaiseValueError("spectrum: need 0 < window <= 64, ring_width > 0");
              auto sets = ToSets(arrays);
              PowerSpectrum s;
              std::string error;
              bool ok = WithoutGil([&] { return ComputePowerSpectrum(sets, &s, &error, window, ringWidth); });
              if (!ok) RaiseValueError(error);
              const size_t side = size_t(2 * s.halfWidth + 1), rings = s.radialFrequency.size();
              nb::dict d;
              d["power"] = OwnedArray(std::move(s.power), {side, side});
              d["radial_frequency"] = OwnedArray(std::move(s.radialFrequency), {rings});
              d["radial_power"] = OwnedArray(std::move(s.radialPower), {rings});
              d["anisotropy_db"] = OwnedArray(std::move(s.anisotropyDb), {rings});
              d["half_width"] = s.halfWidth;
              return d;
          },
          nb::arg("sets"), nb::arg("window") = 5.0, nb::arg("ring_width") = 2.0,
          "Power spectrum (thesis 5.2): averaged periodograms at integer frequencies up to "
          "window/dmax ('power', row 0 = fy = -W, DC removed), its radial mean and anisotropy in dB.");
}

}  // namespace tessera::python
