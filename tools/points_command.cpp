// tessera points gen|stats|post|draw|table: 2D point sets in the unit torus (thesis 4.1-4.4,
// A.2-A.4, 5.1-5.2) from tessera::pointsets.
//
//   tessera points gen --method fpo -n 4096 --seed 1 -o fpo.txt [--png fpo.png]
//       Methods: random jitter dart bestcandidate lloyd halton sobol sobol-owen hexgrid rank1
//       fpo ccvt. Iterative methods start from random points (or --from FILE) and show a
//       progress line (iteration, deltaX, mean delta_x, elapsed); the summary line has the
//       time. Restricted runs: --fixed M keeps the first M points, --region adds a disallowed
//       region ("oct:cx,cy,edge" and "rect:x0,y0,x1,y1", separated by ';').
//   tessera points stats a.txt [b.txt ...] [--spectrum s.png --rdf r.png --radial p.png]
//       deltaX, mean delta_x, psi (consecutive-neighbour form, and bond-angle form), E',
//       star discrepancy; averages over the sets; the pictures average over all sets.
//   tessera points post in.txt --rank | --latinize | --partition M | --rotate dx,dy -o out.txt
//   tessera points draw set.txt -o set.png [--size 512]
//   tessera points gallery -n 1024 -o gallery.png      (Figure 4.2)
//   tessera points table --methods random,dart,fpo,ccvt -n 4096 --sets 10
//       The averages of Table 4.1 (and Table A.1 with --latinize), measured, beside the
//       thesis's values.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "commands.h"
#include "file_output.h"
#include "image_output.h"
#include "limits.h"
#include "messages.h"
#include "plot.h"
#include "progress.h"
#include "tessera/pointsets/ccvt.h"
#include "tessera/pointsets/fpo.h"
#include "tessera/pointsets/generators.h"
#include "tessera/pointsets/metrics.h"
#include "tessera/pointsets/partition.h"
#include "tessera/pointsets/point_set_io.h"
#include "tessera/pointsets/rank.h"
#include "tessera/pointsets/region.h"
#include "tessera/samplers/post_process.h"

namespace tessera::tools {
namespace {

using namespace tessera::pointsets;
using samplers::Point2d;

const char* kMethods =
    "random jitter dart bestcandidate lloyd halton sobol sobol-owen hexgrid rank1 fpo ccvt";

struct MethodOptions {
    std::string method = "fpo";
    size_t n = 4096;
    uint64_t seed = 1;
    std::string from;               // initial points for lloyd/fpo/ccvt
    double threshold = 0.75;        // dart
    double candidates = 1.0;        // bestcandidate: candidates per placed point
    int iterations = 0;             // 0: the method's default cap
    double target = 0.925;          // fpo: target deltaX (0: off)
    double minGain = 1e-9;          // fpo
    std::string variant = "hybrid";  // fpo
    double overRelaxation = 1.5;    // fpo: local moves' over-relaxation (1: plain FPO)
    int samplesPerSite = 1024;      // ccvt
    std::string restrictedStep = "improved";  // ccvt restricted: thesis or improved
    std::string schedule = "auto";            // ccvt: auto, sorted or regions
    size_t fixed = 0;               // restricted: first points fixed
    std::string region;             // restricted: disallowed region
    bool nGiven = false;            // -n on the command line (with --from it must agree)
};

struct GenOptions {
    MethodOptions m;
    std::string output, png;
    bool quiet = false;
};

struct StatsOptions {
    std::vector<std::string> inputs;
    std::string spectrum, rdf, radial, anisotropy;
    double rdfMax = 4.0, rdfBin = 0.05;
    double window = 5.0;
    bool noDiscrepancy = false;
    bool exact = false;  // every measure with 17 significant digits (an exact double round trip)
    std::string open;  // "WxH": open domain (no wrap), points scaled by W and H
};

struct PostOptions {
    std::string input, output;
    bool rank = false, latinize = false;
    int partition = 0;
    std::string rotate;
    uint64_t seed = 1;
};

struct DrawOptions {
    std::string input, output;
    int size = 512;
    double dot = 0;  // 0: from n
};

struct GalleryOptions {
    std::string methods = "jitter,dart,bestcandidate,sobol-owen,lloyd,ccvt,fpo,random";
    size_t n = 1024;
    uint64_t seed = 1;
    int panel = 256;
    std::string output;
};

struct TableOptions {
    std::string methods = "random,jitter,dart,bestcandidate,lloyd,halton,sobol-owen,ccvt,fpo";
    size_t n = 4096;
    int sets = 10;
    uint64_t seed = 1;
    bool latinize = false;
    int samplesPerSite = 1024;
    int jobs = 1;
    std::string output;
};

DisallowedRegion ParseRegion(const std::string& text) {
    std::vector<ConvexPolygon> polys;
    std::stringstream ss(text);
    std::string item;
    const std::string form = "expected 'oct:cx,cy,edge' or 'rect:x0,y0,x1,y1'";
    while (std::getline(ss, item, ';')) {
        if (item.empty()) continue;
        size_t colon = item.find(':');
        std::string kind = item.substr(0, colon);
        std::vector<double> v;
        if (colon != std::string::npos) {
            std::stringstream vs(item.substr(colon + 1));
            std::string num;
            while (std::getline(vs, num, ',')) {
                char* end = nullptr;
                double x = std::strtod(num.c_str(), &end);
                if (num.empty() || end == num.c_str() || *end != '\0' || !std::isfinite(x) ||
                    std::abs(x) > 1e3)
                    throw CommandError("--region " + Quote(item) + ": " + Quote(num) +
                                       " is not a finite number in [-1000, 1000]");
                v.push_back(x);
            }
        }
        if (kind == "oct" && v.size() == 3) {
            if (!(v[2] > 0 && v[2] < 1))
                throw CommandError("--region " + Quote(item) + ": the edge must be in (0, 1)");
            polys.push_back(DisallowedRegion::Octagon({v[0], v[1]}, v[2]));
        } else if (kind == "rect" && v.size() == 4) {
            if (!(v[0] < v[2] && v[1] < v[3] && v[2] - v[0] <= 1 && v[3] - v[1] <= 1))
                throw CommandError("--region " + Quote(item) +
                                   ": need x0 < x1 and y0 < y1, each side at most 1");
            polys.push_back(DisallowedRegion::Rectangle({v[0], v[1]}, {v[2], v[3]}));
        } else {
            throw CommandError("--region " + Quote(item) + ": " + form);
        }
    }
    return DisallowedRegion(std::move(polys));
}

std::vector<Point2d> ReadPointsOrThrow(const std::string& path, std::vector<std::string>* comments = nullptr) {
    PointSetFile file;
    std::string error;
    if (!ReadPointSet(path, &file, &error)) throw CommandError(error);
    if (comments) *comments = file.comments;
    return file.points;
}

// Generates one set; `header` receives the file header, `summary` a one-line report.
std::vector<Point2d> Generate(const MethodOptions& o, ProgressLine* progressLine,
                              std::vector<std::string>* header, std::string* summary) {
    const std::string& m = o.method;
    std::string error;
    std::vector<Point2d> points;
    ProgressCallback progress;
    if (progressLine)
        progress = [progressLine](double f, const std::string& d) { progressLine->Update(f, d); };
    auto start = std::chrono::steady_clock::now();
    char buf[256];
    std::string detail;
    bool iterative = m == "lloyd" || m == "fpo" || m == "ccvt";
    if (o.n < 1) throw CommandError("-n: need at least one point");
    // Optimisers keep a triangulation (a few hundred bytes per point); a restricted random
    // start draws from a pool of 64 n points.
    CheckMemory(double(o.n) * (o.region.empty() ? 512.0 : 1536.0), "-n " + std::to_string(o.n));
    std::vector<Point2d> initial;
    if (iterative) {
        if (!o.from.empty()) {
            initial = ReadPointsOrThrow(o.from);
            if (o.nGiven && initial.size() != o.n)
                throw CommandError("-n " + std::to_string(o.n) + ": --from " + o.from + " has " +
                                   std::to_string(initial.size()) +
                                   " points (leave out -n, or give the same count)");
        } else {
            initial = RandomPoints(o.n, o.seed);
        }
    }
    DisallowedRegion region;
    if (!o.region.empty()) region = ParseRegion(o.region);
    if (!region.Empty() && o.from.empty()) {
        // Random start for a restricted run: the movable points are drawn outside D.
        std::vector<Point2d> pool = RandomPoints(64 * o.n + 1024, o.seed);
        initial.assign(pool.begin(), pool.begin() + std::min(o.fixed, o.n));
        for (size_t k = initial.size(); k < pool.size() && initial.size() < o.n; ++k)
            if (!region.Contains(pool[k])) initial.push_back(pool[k]);
        if (initial.size() < o.n) throw CommandError("--region: covers (almost) the whole torus");
    }
    if ((o.fixed > 0 || !o.region.empty()) && m != "fpo" && m != "ccvt")
        throw CommandError("--fixed/--region: only fpo and ccvt have restricted variants");
    if (o.fixed > initial.size() && iterative)
        throw CommandError("--fixed: " + std::to_string(o.fixed) + " exceeds the number of points");
    if (m == "random") {
        points = RandomPoints(o.n, o.seed);
    } else if (m == "jitter") {
        points = JitteredPoints(o.n, o.seed);
    } else if (m == "dart") {
        if (!DartThrowing(o.n, o.threshold, o.seed, &points, &error, 0, progress))
            throw CommandError("--method dart: " + error);
        std::snprintf(buf, sizeof buf, "threshold %.3f", o.threshold);
        detail = buf;
    } else if (m == "bestcandidate") {
        if (!(o.candidates > 0)) throw CommandError("--candidates: must be positive");
        points = BestCandidate(o.n, o.seed, o.candidates, progress);
    } else if (m == "halton") {
        points = HaltonPoints(o.n, o.seed);
    } else if (m == "sobol") {
        points = SobolPoints(o.n, 0);
    } else if (m == "sobol-owen") {
        points = SobolPoints(o.n, o.seed == 0 ? 1 : o.seed);
    } else if (m == "hexgrid") {
        int cols, rows;
        if (!HexagonalLatticeSize(o.n, &cols, &rows))
            throw CommandError("-n " + std::to_string(o.n) +
                               ": no cols x rows (rows even) near the hexagonal aspect; try e.g. 780 "
                               "(26 x 30) or 4020 (60 x 67 is odd: use 4056 = 52 x 78)");
        points = HexagonalLattice(cols, rows);
        detail = std::to_string(cols) + " x " + std::to_string(rows);
    } else if (m == "rank1") {
        int g = 0;
        points = Rank1Lattice(o.n, &g);
        detail = "generator (1, " + std::to_string(g) + ")";
    } else if (m == "lloyd") {
        points = initial;
        int done = 0;
        if (!LloydRelax(points, o.iterations > 0 ? o.iterations : 500, 1e-6, &done, &error, progress))
            throw CommandError("--method lloyd: " + error);
        detail = std::to_string(done) + " iterations";
    } else if (m == "fpo") {
        points = initial;
        FpoOptions fo;
        if (o.variant == "global") fo.variant = FpoVariant::Global;
        else if (o.variant == "local") fo.variant = FpoVariant::Local;
        else if (o.variant == "hybrid") fo.variant = FpoVariant::Hybrid;
        else throw CommandError("--variant: expected global, local or hybrid, got '" + o.variant + "'");
        fo.targetMindist = o.target;
        fo.minGain = o.minGain;
        if (!(o.overRelaxation >= 1 && o.overRelaxation < 2))
            throw CommandError("--over-relaxation " + FormatNumber(o.overRelaxation) +
                               ": must be in [1, 2)");
        fo.overRelaxation = o.overRelaxation;
        if (o.iterations > 0) fo.maxIterations = o.iterations;
        fo.fixedCount = o.fixed;
        if (!region.Empty()) fo.disallowed = &region;
        FpoResult r;
        if (!FarthestPointOptimize(points, fo, &r, &error, progress))
            throw CommandError("--method fpo: " + error);
        if (fo.fixedCount > 0 || fo.disallowed)
            std::snprintf(buf, sizeof buf, "%s, %d iterations, movable deltaX %.4f of the allowed area",
                          o.variant.c_str(), r.iterations, r.mindist);
        else
            std::snprintf(buf, sizeof buf, "%s, %d iterations", o.variant.c_str(), r.iterations);
        detail = buf;
    } else if (m == "ccvt") {
        points = initial;
        CcvtOptions co;
        co.samplesPerSite = o.samplesPerSite;
        if (o.iterations > 0) co.maxIterations = o.iterations;
        co.seed = o.seed;
        co.fixedCount = o.fixed;
        if (!region.Empty()) co.disallowed = &region;
        if (o.restrictedStep == "thesis") co.restrictedStep = CcvtRestrictedStep::Thesis;
        else if (o.restrictedStep == "improved") co.restrictedStep = CcvtRestrictedStep::Improved;
        else throw CommandError("--restricted-step: expected thesis or improved, got '" + o.restrictedStep + "'");
        if (o.schedule == "auto") co.schedule = CcvtSchedule::Auto;
        else if (o.schedule == "sorted") co.schedule = CcvtSchedule::Sorted;
        else if (o.schedule == "regions") co.schedule = CcvtSchedule::Regions;
        else throw CommandError("--schedule: expected auto, sorted or regions, got '" + o.schedule + "'");
        CcvtResult r;
        if (!CapacityConstrainedOptimize(points, co, &r, &error, progress))
            throw CommandError("--method ccvt: " + error);
        if (co.fixedCount > 0 || co.disallowed)
            std::snprintf(buf, sizeof buf, "%d samples/site, %d iterations, %s step, movable deltaX %.4f of the allowed area",
                          o.samplesPerSite, r.iterations, o.restrictedStep.c_str(), r.mindist);
        else
            std::snprintf(buf, sizeof buf, "%d samples/site, %d iterations", o.samplesPerSite, r.iterations);
        detail = buf;
    } else {
        throw CommandError("--method: unknown method '" + m + "' (valid: " + kMethods + ")");
    }
    double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    double mind, avg;
    Mindists(points, &mind, &avg);
    header->clear();
    header->push_back("tessera point set");
    header->push_back("method " + m + (detail.empty() ? "" : " (" + detail + ")"));
    header->push_back("n " + std::to_string(points.size()));
    header->push_back("seed " + std::to_string(o.seed));
    if (!o.from.empty()) header->push_back("from " + o.from);
    if (o.fixed) header->push_back("fixed " + std::to_string(o.fixed));
    if (!o.region.empty()) header->push_back("region " + o.region);
    std::snprintf(buf, sizeof buf, "%s: %zu points%s%s, deltaX %.4f, mean delta_x %.4f, %.3f s",
                  m.c_str(), points.size(), detail.empty() ? "" : ", ", detail.c_str(), mind, avg,
                  seconds);
    *summary = buf;
    return points;
}

void WritePointsPicture(const std::string& path, const std::vector<Point2d>& points, int size,
                        double dot) {
    if (dot <= 0) dot = std::clamp(0.25 * size * MaxMindist(points.size()), 0.8, 4.0);
    std::vector<float> gray = RenderPoints(points, size, dot);
    WriteImage(path, size, size, 1, gray);
}

void RunGen(const GenOptions& o) {
    CheckWritable(o.output, "-o");
    if (!o.png.empty()) CheckWritable(o.png, "--png");
    std::unique_ptr<ProgressLine> progress;
    if (!o.quiet) progress = std::make_unique<ProgressLine>("points gen " + o.m.method);
    std::vector<std::string> header;
    std::string summary;
    std::vector<Point2d> points = Generate(o.m, progress.get(), &header, &summary);
    if (progress) progress->Finish();
    WriteFileAtomically(o.output, FormatPointSet(points, header));
    if (!o.png.empty()) WritePointsPicture(o.png, points, 512, 0);
    std::printf("%s\n", summary.c_str());
}

// Open-domain nearest-neighbour distances (no wrap) of points in [0,W) x [0,H), in units of
// dmax = sqrt(2 / (sqrt(3) rho)) of the density rho = n / (W H): deltaX and mean delta_x. A
// uniform grid of cells about the mean spacing keeps it O(n) for well-spread sets.
void OpenDomainMindist(const std::vector<Point2d>& pts, double w, double h, double* minRel,
                       double* meanRel) {
    const size_t n = pts.size();
    const double dmax = std::sqrt(2.0 / (std::sqrt(3.0) * double(n) / (w * h)));
    const double cell = std::max(dmax, 1e-12);
    const int64_t gx = std::max<int64_t>(1, int64_t(std::ceil(w / cell)));
    const int64_t gy = std::max<int64_t>(1, int64_t(std::ceil(h / cell)));
    std::vector<std::vector<uint32_t>> grid(size_t(gx * gy));
    auto cx = [&](double x) { return std::clamp<int64_t>(int64_t(x / cell), 0, gx - 1); };
    auto cy = [&](double y) { return std::clamp<int64_t>(int64_t(y / cell), 0, gy - 1); };
    for (size_t i = 0; i < n; ++i) grid[size_t(cy(pts[i].y) * gx + cx(pts[i].x))].push_back(uint32_t(i));
    double mn = 1e300, sum = 0;
    for (size_t i = 0; i < n; ++i) {
        double best = 1e300;
        const int64_t x0 = cx(pts[i].x), y0 = cy(pts[i].y);
        // Rings of cells until the nearest found lies within the searched radius.
        for (int64_t r = 1;; ++r) {
            for (int64_t y = std::max<int64_t>(0, y0 - r); y <= std::min(gy - 1, y0 + r); ++y)
                for (int64_t x = std::max<int64_t>(0, x0 - r); x <= std::min(gx - 1, x0 + r); ++x)
                    for (uint32_t j : grid[size_t(y * gx + x)]) {
                        if (j == i) continue;
                        const double dx = pts[i].x - pts[j].x, dy = pts[i].y - pts[j].y;
                        best = std::min(best, dx * dx + dy * dy);
                    }
            if (best <= double(r * r) * cell * cell || (r > gx && r > gy)) break;
        }
        best = std::sqrt(best);
        mn = std::min(mn, best);
        sum += best;
    }
    *minRel = mn / dmax;
    *meanRel = sum / double(n) / dmax;
}

void RunOpenStats(const StatsOptions& o) {
    const size_t x = o.open.find('x');
    char* end = nullptr;
    const double w = std::strtod(o.open.c_str(), &end);
    const double h = x == std::string::npos ? 0 : std::strtod(o.open.c_str() + x + 1, nullptr);
    if (x == std::string::npos || end != o.open.c_str() + x || !(w > 0) || !(h > 0))
        throw CommandError("--open " + o.open + ": expected WxH with W, H > 0");
    std::printf("%-28s %9s %8s %8s   (open domain %gx%g, distances / dmax)\n", "set", "n",
                "deltaX", "avg", w, h);
    for (const std::string& in : o.inputs) {
        std::vector<Point2d> pts = ReadPointsOrThrow(in);
        if (pts.size() < 2) throw CommandError(in + ": needs at least 2 points");
        for (Point2d& p : pts) p = {p.x * w, p.y * h};
        double mn, mean;
        OpenDomainMindist(pts, w, h, &mn, &mean);
        std::printf("%-28s %9zu %8.4f %8.4f\n", in.c_str(), pts.size(), mn, mean);
    }
}

void RunStats(const StatsOptions& o) {
    if (!o.open.empty()) return RunOpenStats(o);
    for (const auto& [path, flag] : {std::pair{o.spectrum, "--spectrum"}, {o.rdf, "--rdf"},
                                     {o.radial, "--radial"}, {o.anisotropy, "--anisotropy"}})
        if (!path.empty()) CheckWritable(path, flag);
    // Finite values are checked centrally (cli_parse.h); the ranges here.
    if (!(o.rdfMax > 0 && o.rdfMax <= 100))
        throw CommandError("--rdf-max " + FormatNumber(o.rdfMax) + ": must be in (0, 100]");
    if (!(o.rdfBin >= 1e-4 && o.rdfBin <= o.rdfMax))
        throw CommandError("--rdf-bin " + FormatNumber(o.rdfBin) +
                           ": must be in [0.0001, --rdf-max]");
    if (!(o.window > 0 && o.window <= 50))
        throw CommandError("--window " + FormatNumber(o.window) + ": must be in (0, 50]");
    std::vector<std::vector<Point2d>> sets;
    for (const std::string& in : o.inputs) sets.push_back(ReadPointsOrThrow(in));
    const bool spectrum = !o.spectrum.empty() || !o.radial.empty() || !o.anisotropy.empty();
    for (size_t s = 1; s < sets.size() && spectrum; ++s)
        if (sets[s].size() != sets[0].size())
            throw CommandError(o.inputs[s] + ": has " + std::to_string(sets[s].size()) +
                               " points, " + o.inputs[0] + " " + std::to_string(sets[0].size()) +
                               "; spectra average sets of the same size");
    // All pictures appear together, or none.
    OutputFiles outputs;
    std::printf("%-28s %7s %8s %8s %8s %8s %10s %10s %8s\n", "set", "n", "deltaX", "avg", "psi",
                "psiBond", "E'", "D*", "time/s");
    PointSetStats sum;
    double sumDisc = 0;
    int discCount = 0;
    for (size_t s = 0; s < sets.size(); ++s) {
        auto t0 = std::chrono::steady_clock::now();
        PointSetStats st;
        std::string error;
        if (!ComputeStats(sets[s], &st, &error)) throw CommandError(o.inputs[s] + ": " + error);
        double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        double disc = -1;
        if (!o.noDiscrepancy && StarDiscrepancy(sets[s], &disc, &error)) sumDisc += disc, ++discCount;
        char discText[32] = "-";
        if (disc >= 0) std::snprintf(discText, sizeof discText, o.exact ? "%.17g" : "%.3e", disc);
        if (o.exact)
            std::printf("%-28s %7zu %.17g %.17g %.17g %.17g %.17g %s %8.3f\n", o.inputs[s].c_str(),
                        st.n, st.mindist, st.avgMindist, st.psi, st.psiBond, st.energy, discText,
                        seconds);
        else
            std::printf("%-28s %7zu %8.4f %8.4f %8.4f %8.4f %10.3e %10s %8.3f\n", o.inputs[s].c_str(),
                        st.n, st.mindist, st.avgMindist, st.psi, st.psiBond, st.energy, discText,
                        seconds);
        sum.mindist += st.mindist, sum.avgMindist += st.avgMindist, sum.psi += st.psi;
        sum.psiBond += st.psiBond, sum.energy += st.energy;
    }
    if (sets.size() > 1) {
        double k = double(sets.size());
        char discText[32] = "-";
        if (discCount) std::snprintf(discText, sizeof discText, "%.3e", sumDisc / discCount);
        std::printf("%-28s %7s %8.4f %8.4f %8.4f %8.4f %10.3e %10s\n", "average", "",
                    sum.mindist / k, sum.avgMindist / k, sum.psi / k, sum.psiBond / k,
                    sum.energy / k, discText);
    }
    if (!o.rdf.empty()) {
        RadialDistribution rdf = ComputeRdf(sets, o.rdfMax, o.rdfBin);
        PlotOptions po;
        po.title = "Radial distribution function (" + std::to_string(sets.size()) + " sets)";
        po.xLabel = "r / dmax";
        po.yLabel = "g(r)";
        po.yReference = 1.0;
        WritePlot(o.rdf, {{"RDF", rdf.radius, rdf.g}}, po, &outputs);
        size_t peak = size_t(std::max_element(rdf.g.begin(), rdf.g.end()) - rdf.g.begin());
        std::printf("rdf: peak g = %.2f at r = %.3f dmax; mean g over r in [2, %.1f] = %.3f\n",
                    rdf.g[peak], rdf.radius[peak], o.rdfMax,
                    [&] {
                        double s = 0;
                        int c = 0;
                        for (size_t i = 0; i < rdf.g.size(); ++i)
                            if (rdf.radius[i] >= 2) s += rdf.g[i], ++c;
                        return c ? s / c : 0.0;
                    }());
    }
    if (!o.spectrum.empty() || !o.radial.empty() || !o.anisotropy.empty()) {
        PowerSpectrum ps;
        std::string error;
        auto t0 = std::chrono::steady_clock::now();
        if (!ComputePowerSpectrum(sets, &ps, &error, o.window))
            throw CommandError("spectrum: " + error);
        double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::printf("spectrum: %d sets, frequencies [-%d, %d]^2, %.2f s\n", ps.sets, ps.halfWidth,
                    ps.halfWidth, seconds);
        if (!o.spectrum.empty()) {
            int side = 2 * ps.halfWidth + 1;
            std::vector<float> img(ps.power.size());
            for (size_t i = 0; i < img.size(); ++i) img[i] = SpectrumToneMap(ps.power[i]);
            // Row 0 of the picture is the highest fy.
            std::vector<float> flipped(img.size());
            for (int y = 0; y < side; ++y)
                std::copy(img.begin() + size_t(side - 1 - y) * side,
                          img.begin() + size_t(side - y) * side, flipped.begin() + size_t(y) * side);
            WriteImage(o.spectrum, side, side, 1, flipped, &outputs);
        }
        if (!o.radial.empty()) {
            PlotOptions po;
            po.title = "Radially averaged power spectrum (" + std::to_string(ps.sets) + " sets)";
            po.xLabel = "frequency * dmax";
            po.yLabel = "power";
            po.yReference = 1.0;
            WritePlot(o.radial, {{"P(f)", ps.radialFrequency, ps.radialPower}}, po, &outputs);
        }
        if (!o.anisotropy.empty()) {
            PlotOptions po;
            po.title = "Anisotropy (" + std::to_string(ps.sets) + " sets)";
            po.xLabel = "frequency * dmax";
            po.yLabel = "anisotropy / dB";
            po.yReference = -10 * std::log10(double(ps.sets));
            WritePlot(o.anisotropy, {{"A(f)", ps.radialFrequency, ps.anisotropyDb}}, po,
                      &outputs);
        }
        // Numbers behind the radial plot: low-frequency power and the principal peak.
        double low = 0;
        int lowCount = 0;
        size_t peak = 0;
        for (size_t i = 0; i < ps.radialPower.size(); ++i) {
            if (ps.radialFrequency[i] < 0.5) low += ps.radialPower[i], ++lowCount;
            if (ps.radialPower[i] > ps.radialPower[peak]) peak = i;
        }
        if (!ps.radialPower.empty())
            std::printf("radial power: mean %.3f below f*dmax = 0.5, peak %.2f at f*dmax = %.3f\n",
                        lowCount ? low / lowCount : 0.0, ps.radialPower[peak], ps.radialFrequency[peak]);
    }
    outputs.Commit();
}

void RunPost(const PostOptions& o) {
    int ops = int(o.rank) + int(o.latinize) + int(o.partition > 0) + int(!o.rotate.empty());
    if (ops != 1) throw CommandError("post: give exactly one of --rank, --latinize, --partition, --rotate");
    CheckWritable(o.output, "-o");
    std::vector<std::string> comments;
    std::vector<Point2d> points = ReadPointsOrThrow(o.input, &comments);
    std::vector<std::string> header = comments;
    char buf[200];
    if (o.rank) {
        points = RankPoints(points, o.seed);
        header.push_back("post rank (seed " + std::to_string(o.seed) + "): every prefix well distributed");
        for (size_t k = 4; k <= points.size(); k *= 2) {
            std::vector<Point2d> prefix(points.begin(), points.begin() + k);
            double m, a;
            Mindists(prefix, &m, &a);
            std::printf("prefix %6zu: deltaX %.4f  mean delta_x %.4f\n", k, m, a);
        }
    } else if (o.latinize) {
        samplers::Latinize(points, o.seed);
        header.push_back("post latinize (seed " + std::to_string(o.seed) + ")");
    } else if (o.partition > 0) {
        PartitionResult r;
        std::string error;
        ProgressLine progress("points partition");
        if (!PartitionPoints(points, o.partition, o.seed, &r, &error, 10000,
                             [&](double f, const std::string& d) { progress.Update(f, d); }))
            throw CommandError("--partition: " + error);
        progress.Finish();
        std::vector<Point2d> grouped;
        for (int s = 0; s < o.partition; ++s)
            for (size_t i = 0; i < points.size(); ++i)
                if (r.subset[i] == s) grouped.push_back(points[i]);
        points = grouped;
        std::snprintf(buf, sizeof buf, "post partition %d: subsets of %zu consecutive points", o.partition,
                      points.size() / o.partition);
        header.push_back(buf);
        double mean = 0;
        for (int s = 0; s < o.partition; ++s) {
            std::printf("subset %d: mean delta_x %.4f\n", s, r.avgMindist[s]);
            mean += r.avgMindist[s];
        }
        std::printf("partition: %d iterations, %lld swaps, mean subset mean delta_x %.4f\n",
                    r.iterations, r.swaps, mean / o.partition);
    } else {
        double dx, dy;
        char extra;
        // Beyond 1e3 the torus wrap loses the offset's fraction (1e300 puts every x at 0).
        if (std::sscanf(o.rotate.c_str(), "%lf,%lf%c", &dx, &dy, &extra) != 2 ||
            !(std::abs(dx) <= 1e3 && std::abs(dy) <= 1e3))
            throw CommandError("--rotate " + Quote(o.rotate) +
                               ": expected dx,dy, finite numbers in [-1000, 1000]");
        samplers::CranleyPattersonRotate(points, {dx, dy});
        header.push_back("post rotate " + o.rotate);
    }
    WriteFileAtomically(o.output, FormatPointSet(points, header));
}

struct ThesisRow {
    double mindist, avg, psi, energy;  // energy < 0: not given
};
const std::map<std::string, ThesisRow>& ThesisTable() {
    static const std::map<std::string, ThesisRow> t = {
        {"random", {0.010, 0.464, 0.365, -1}},       {"jitter", {0.049, 0.586, 0.363, -1}},
        {"dart", {0.750, 0.805, 0.367, -1}},         {"bestcandidate", {0.751, 0.839, 0.396, -1}},
        {"ccvt", {0.764, 0.891, 0.519, 1.49e-3}},    {"lloyd", {0.795, 0.939, 0.804, -1}},
        {"fpo", {0.930, 0.932, 0.426, -1}},          {"random+lat", {0.018, 0.469, 0.364, -1}},
        {"fpo+lat", {0.772, 0.895, 0.423, -1}},      {"ccvt+lat", {0.692, 0.879, 0.511, 2.10e-3}},
    };
    return t;
}

void RunTable(const TableOptions& o) {
    if (!o.output.empty()) CheckWritable(o.output, "-o");
    if (o.sets < 1 || o.sets > 10000)
        throw CommandError("--sets " + std::to_string(o.sets) + ": must be in 1..10000");
    std::vector<std::string> methods;
    {
        std::stringstream ss(o.methods);
        std::string m;
        while (std::getline(ss, m, ',')) methods.push_back(m);
    }
    std::string table;
    char buf[400];
    std::snprintf(buf, sizeof buf,
                  "| method | deltaX | mean delta_x | psi | E' | thesis deltaX | thesis mean | "
                  "thesis psi | thesis E' | s per set |\n|---|---|---|---|---|---|---|---|---|---|\n");
    table += buf;
    std::printf("%s", buf);
    for (const std::string& method : methods) {
        PointSetStats sum[2];
        double seconds = 0;
        ProgressLine progress("points table " + method);
        // Sets are independent: `jobs` threads take every jobs-th set; the sums are formed
        // in set order afterwards, so the table does not depend on the thread count.
        std::vector<PointSetStats> per(size_t(o.sets) * 2);
        std::vector<double> time(o.sets, 0.0);
        std::vector<std::string> failure(o.sets);
        std::mutex progressMutex;
        int done = 0;
        auto work = [&](int t) {
            for (int s = t; s < o.sets; s += o.jobs) {
                try {
                    MethodOptions mo;
                    mo.method = method;
                    mo.n = o.n;
                    mo.seed = o.seed + uint64_t(s);
                    mo.samplesPerSite = o.samplesPerSite;
                    std::vector<std::string> header;
                    std::string summary;
                    auto t0 = std::chrono::steady_clock::now();
                    std::vector<Point2d> points = Generate(mo, nullptr, &header, &summary);
                    time[s] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
                    for (int lat = 0; lat <= int(o.latinize); ++lat) {
                        if (lat) samplers::Latinize(points, mo.seed);
                        std::string error;
                        if (!ComputeStats(points, &per[size_t(s) * 2 + lat], &error))
                            throw CommandError(method + ": " + error);
                    }
                } catch (const std::exception& e) {
                    failure[s] = e.what();
                }
                std::lock_guard<std::mutex> lock(progressMutex);
                ++done;
                progress.Update(double(done) / o.sets, std::to_string(done) + " sets");
            }
        };
        std::vector<std::thread> threads;
        for (int t = 1; t < o.jobs; ++t) threads.emplace_back(work, t);
        work(0);
        for (auto& th : threads) th.join();
        for (int s = 0; s < o.sets; ++s) {
            if (!failure[s].empty()) throw CommandError(failure[s]);
            seconds += time[s];
            for (int lat = 0; lat <= int(o.latinize); ++lat) {
                const PointSetStats& st = per[size_t(s) * 2 + lat];
                sum[lat].mindist += st.mindist, sum[lat].avgMindist += st.avgMindist;
                sum[lat].psi += st.psi, sum[lat].energy += st.energy;
            }
        }
        progress.Finish();
        for (int lat = 0; lat <= int(o.latinize); ++lat) {
            double k = o.sets;
            std::string key = method + (lat ? "+lat" : "");
            auto it = ThesisTable().find(key);
            std::string thesis = "| | | | ";
            if (it != ThesisTable().end()) {
                char t[160];
                char e[32] = "";
                if (it->second.energy > 0) std::snprintf(e, sizeof e, "%.2e", it->second.energy);
                std::snprintf(t, sizeof t, "| %.3f | %.3f | %.3f | %s ", it->second.mindist,
                              it->second.avg, it->second.psi, e);
                thesis = t;
            }
            std::snprintf(buf, sizeof buf, "| %s | %.3f | %.3f | %.3f | %.2e %s| %.2f |\n", key.c_str(),
                          sum[lat].mindist / k, sum[lat].avgMindist / k, sum[lat].psi / k,
                          sum[lat].energy / k, thesis.c_str(), lat ? 0.0 : seconds / k);
            table += buf;
            std::printf("%s", buf);
            std::fflush(stdout);
        }
    }
    std::snprintf(buf, sizeof buf, "\n%d sets of %zu points per method, seeds %llu..%llu.\n", o.sets,
                  o.n, (unsigned long long)o.seed, (unsigned long long)(o.seed + o.sets - 1));
    table += buf;
    if (!o.output.empty()) WriteFileAtomically(o.output, table);
}

// Figure 4.2: one panel per method, left to right and top to bottom, 4 per row.
void RunGallery(const GalleryOptions& o) {
    CheckWritable(o.output, "-o");
    if (o.panel < 16 || o.panel > 4096)
        throw CommandError("--panel " + std::to_string(o.panel) + ": must be in 16..4096");
    std::vector<std::string> methods;
    std::stringstream ss(o.methods);
    for (std::string m; std::getline(ss, m, ',');) methods.push_back(m);
    if (methods.empty()) throw CommandError("--methods: empty list");
    int cols = std::min<int>(4, int(methods.size()));
    int rows = (int(methods.size()) + cols - 1) / cols;
    int gap = 8, w = cols * o.panel + (cols + 1) * gap, h = rows * o.panel + (rows + 1) * gap;
    std::vector<float> img(size_t(w) * h * 3, 0.85f);
    ProgressLine progress("points gallery");
    for (size_t k = 0; k < methods.size(); ++k) {
        MethodOptions mo;
        mo.method = methods[k];
        mo.n = o.n;
        mo.seed = o.seed;
        std::vector<std::string> header;
        std::string summary;
        std::vector<Point2d> points = Generate(mo, nullptr, &header, &summary);
        PointSetStats st;
        std::string error;
        if (!ComputeStats(points, &st, &error)) throw CommandError(methods[k] + ": " + error);
        std::printf("panel %zu (row %zu, column %zu): %-14s deltaX %.3f  psi %.3f\n", k + 1,
                    k / cols + 1, k % cols + 1, methods[k].c_str(), st.mindist, st.psi);
        std::vector<float> panel = RenderPoints(points, o.panel, 1.2);
        int x0 = gap + int(k % cols) * (o.panel + gap), y0 = gap + int(k / cols) * (o.panel + gap);
        for (int y = 0; y < o.panel; ++y)
            for (int x = 0; x < o.panel; ++x)
                for (int c = 0; c < 3; ++c)
                    img[(size_t(y0 + y) * w + x0 + x) * 3 + c] = panel[size_t(y) * o.panel + x];
        progress.Update(double(k + 1) / methods.size(), methods[k]);
    }
    progress.Finish();
    WriteImage(o.output, w, h, 3, img);
}

void AddMethodOptions(CLI::App* c, MethodOptions* m) {
    c->add_option("--method,-m", m->method, std::string("Generator: ") + kMethods);
    c->add_option("-n", m->n, "Number of points")
        ->each([m](const std::string&) { m->nGiven = true; });
    c->add_option("--seed", m->seed, "Seed");
    c->add_option("--from", m->from, "lloyd/fpo/ccvt: start from this point file instead of random");
    c->add_option("--threshold", m->threshold, "dart: relative distance threshold (of dmax)");
    c->add_option("--candidates", m->candidates, "bestcandidate: candidates per placed point");
    c->add_option("--iterations", m->iterations,
                  "Iteration cap (0: lloyd 500, fpo 2000, ccvt 80)");
    c->add_option("--target", m->target, "fpo: stop at this relative deltaX (0: off)");
    c->add_option("--min-gain", m->minGain, "fpo: stop when mean delta_x gains less (3 in a row)");
    c->add_option("--variant", m->variant, "fpo: global, local or hybrid");
    c->add_option("--over-relaxation", m->overRelaxation,
                  "fpo: over-relaxation of the local moves, in [1, 2) (1: plain FPO, the points of before)");
    c->add_option("--samples-per-site", m->samplesPerSite, "ccvt: discrete resolution m/n");
    c->add_option("--restricted-step", m->restrictedStep,
                  "ccvt restricted: thesis (segment meets D) or improved (default; clearance from fixed points)");
    c->add_option("--schedule", m->schedule,
                  "ccvt: order of the pair exchanges, sorted (index order, serial), regions (parallel "
                  "by regions of the torus) or auto (default: regions from about 1000 points)");
    c->add_option("--fixed", m->fixed, "fpo/ccvt restricted: the first M points stay fixed");
    c->add_option("--region", m->region,
                  "fpo/ccvt restricted: disallowed region, 'oct:cx,cy,edge;rect:x0,y0,x1,y1'");
}

}  // namespace

void AddPointsCommands(CLI::App& app) {
    CLI::App* points = app.add_subcommand("points", "2D point sets: generate, measure, post-process");
    points->require_subcommand(1);

    auto go = std::make_shared<GenOptions>();
    CLI::App* gen = points->add_subcommand("gen", "Generate a point set in the unit torus");
    AddMethodOptions(gen, &go->m);
    gen->add_option("-o,--output", go->output, "Output point file")->required();
    gen->add_option("--png", go->png, "Also draw the points into this picture");
    gen->add_flag("--quiet,-q", go->quiet, "No progress line");
    gen->callback([go] { RunGen(*go); });

    auto so = std::make_shared<StatsOptions>();
    CLI::App* stats = points->add_subcommand("stats", "Measures of point sets (and averages)");
    stats->add_option("inputs", so->inputs, "Point files")->required();
    stats->add_option("--spectrum", so->spectrum, "Averaged power spectrum picture (PNG)");
    stats->add_option("--rdf", so->rdf, "Radial distribution function plot (PNG)");
    stats->add_option("--radial", so->radial, "Radially averaged power spectrum plot (PNG)");
    stats->add_option("--anisotropy", so->anisotropy, "Anisotropy plot in dB (PNG)");
    stats->add_option("--rdf-max", so->rdfMax, "RDF range in units of dmax");
    stats->add_option("--rdf-bin", so->rdfBin, "RDF ring width in units of dmax");
    stats->add_option("--window", so->window, "Spectrum half-width w: frequencies up to w/dmax");
    stats->add_flag("--no-discrepancy", so->noDiscrepancy, "Skip the (quadratic) star discrepancy");
    stats->add_flag("--exact", so->exact,
                    "Print every measure with 17 significant digits (exact doubles, for comparisons)");
    stats->add_option("--open", so->open,
                      "Open domain WxH (no wrap): points scaled by W and H, only deltaX and mean "
                      "delta_x in units of dmax of the density (for film-wide sets, e.g. "
                      "`tessera samplers film` output with the film's resolution)");
    stats->callback([so] { RunStats(*so); });

    auto po = std::make_shared<PostOptions>();
    CLI::App* post = points->add_subcommand("post", "Post-process a point set");
    post->add_option("input", po->input, "Point file")->required();
    post->add_option("-o,--output", po->output, "Output point file")->required();
    post->add_flag("--rank", po->rank, "Farthest-point ranking (thesis A.3)");
    post->add_flag("--latinize", po->latinize, "Latin-hypercube property (thesis A.4)");
    post->add_option("--partition", po->partition,
                     "Partition into M equal subsets (thesis A.2), written consecutively");
    post->add_option("--rotate", po->rotate, "Cranley-Patterson rotation by dx,dy");
    post->add_option("--seed", po->seed, "Seed (rank starts, latinize jitter, partition start)");
    post->callback([po] { RunPost(*po); });

    auto dopt = std::make_shared<DrawOptions>();
    CLI::App* draw = points->add_subcommand("draw", "Draw a point set as a picture");
    draw->add_option("input", dopt->input, "Point file")->required();
    draw->add_option("-o,--output", dopt->output, "Picture (PNG)")->required();
    draw->add_option("--size", dopt->size, "Picture side in pixels");
    draw->add_option("--dot", dopt->dot, "Dot radius in pixels (0: from the number of points)");
    draw->callback([dopt] {
        CheckWritable(dopt->output, "-o");
        if (dopt->size < 16 || dopt->size > 8192) throw CommandError("--size: must be in 16..8192");
        WritePointsPicture(dopt->output, ReadPointsOrThrow(dopt->input), dopt->size, dopt->dot);
    });

    auto gopt = std::make_shared<GalleryOptions>();
    CLI::App* gallery = points->add_subcommand("gallery", "Figure 4.2: one panel per method");
    gallery->add_option("--methods", gopt->methods, "Comma-separated methods, 4 panels per row");
    gallery->add_option("-n", gopt->n, "Points per panel");
    gallery->add_option("--seed", gopt->seed, "Seed");
    gallery->add_option("--panel", gopt->panel, "Panel side in pixels");
    gallery->add_option("-o,--output", gopt->output, "Picture (PNG)")->required();
    gallery->callback([gopt] { RunGallery(*gopt); });

    auto to = std::make_shared<TableOptions>();
    CLI::App* table = points->add_subcommand("table", "Table 4.1: measures per method, averaged over sets");
    table->add_option("--methods", to->methods, "Comma-separated methods");
    table->add_option("-n", to->n, "Points per set");
    table->add_option("--sets", to->sets, "Sets per method (seeds seed..seed+sets-1)");
    table->add_option("--seed", to->seed, "First seed");
    table->add_flag("--latinize", to->latinize, "Also latinized variants (Table A.1)");
    table->add_option("--samples-per-site", to->samplesPerSite, "ccvt resolution");
    table->add_option("--jobs,-j", to->jobs, "Sets generated in parallel (same result)")
        ->check(CLI::Range(1, 64));
    table->add_option("-o,--output", to->output, "Also write the Markdown table here");
    table->callback([to] { RunTable(*to); });
}

}  // namespace tessera::tools
