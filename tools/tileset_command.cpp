// tessera tileset build|merge|info|check|stats|export|image: point tile sets (thesis 4.5) --
// corner tiles filled with FPO or capacity-constrained points. File format:
// docs/tileset-format.md; usage and measurements: docs/tilesets.md.
//
//   tessera tileset build --method fpo|ccvt --colors 2 --set complete|compact|pruned
//       [--exclude 0-1] --nt 64 [--seed S] [--jobs N] [--shard i/N] -o set.tset
//       A DAG of C corner, 2C^2 edge and one job per tile on oneTBB, progress with ETA. With
//       --shard i/N only the tiles j = i mod N are built (corners and edges are recomputed by
//       every shard) and a partial file is written; `merge` joins the partial files.
//   tessera tileset merge part-*.tset -o set.tset
//   tessera tileset info FILE       the header
//   tessera tileset check FILE      validate, exact nt, the seam check over every 2x2 block
//   tessera tileset stats FILE... [--tiling packing|stochastic|deterministic] [--size WxH]
//       [--spectrum s.png --rdf r.png --anisotropy a.png]
//   tessera tileset export FILE --tiling ... --size WxH -o points.txt
//   tessera tileset image FILE --tiling ... --size WxH [--borders] -o tiles.png
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <map>
#include <memory>
#include <numeric>
#include <string>
#include <vector>

#include "cli_parse.h"
#include "commands.h"
#include "file_output.h"
#include "image_output.h"
#include "plot.h"
#include "progress.h"
#include "tessera/pointsets/metrics.h"
#include "tessera/pointsets/point_set_io.h"
#include "tessera/pointsets/tile_set_builder.h"
#include "tessera/pointsets/tile_set_metrics.h"
#include "tessera/samplers/point_tile_set.h"
#include "tessera/tiling/deterministic_coloring.h"
#include "tessera/tiling/packing.h"
#include "tessera/tiling/stochastic_coloring.h"

namespace tessera::tools {
namespace {

using namespace tessera::pointsets;
using samplers::PointTileSet;
using samplers::PointTileSetHeader;

constexpr const char* kVersion = "tessera-0.1.0";

struct BuildOptions {
    std::string method = "fpo", set = "complete", exclude, output, shard;
    int colors = 2, nt = 64, jobs = 0, ccvtSamples = 256, iterations = 0, restarts = 0;
    std::string fpoVariant = "local";
    uint64_t seed = 1;
    double edge = 0;
    std::string ccvtStep = "improved";
    std::string partitions = "2,4,8,16";
    bool quiet = false, noMetrics = false;
};

struct MergeOptions {
    std::vector<std::string> inputs;
    std::string output;
    bool quiet = false;
};

struct FileOptions {
    std::vector<std::string> inputs;
    std::string tiling = "packing", size, output, spectrum, rdf, anisotropy, radial;
    uint64_t seed = 1;
    bool borders = false;
    int pixelsPerTile = 128;
    double window = 5.0;
};

PointTileSet ReadOrThrow(const std::string& path) {
    PointTileSet set;
    std::string error;
    if (!samplers::ReadPointTileSet(path, &set, &error)) throw CommandError(error);
    return set;
}

std::string Fixed(double v, int digits = 4) {
    if (std::isnan(v)) return "-";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.*f", digits, v);
    return buf;
}

// The shipped packing of the set's kind (each tile once, toroidal).
bool LoadPacking(const PointTileSet& set, tiling::Packing* packing, std::string* error) {
    const auto kind = set.Header().kind;
    if (kind == samplers::TileSetKind::Pruned) {
        if (error) *error = "no shipped packing for pruned sets";
        return false;
    }
    const std::string path = std::string(TESSERA_DATA_DIR) + "/packings/" +
                             samplers::TileSetKindName(kind) + "_c" + std::to_string(set.Colors()) +
                             ".txt";
    if (!tiling::ReadPacking(path, packing, error)) return false;
    tiling::PackingKind pk;
    if (!tiling::ValidatePacking(*packing, &pk, error)) return false;
    std::vector<int32_t> tiles = packing->rows;
    std::sort(tiles.begin(), tiles.end());
    if (tiles != set.TileIndices()) {
        if (error) *error = path + ": holds other tiles than the set";
        return false;
    }
    return true;
}

// Header metrics of a whole set (what build and merge write).
void MeasureHeader(PointTileSet* set) {
    PointTileSetHeader& h = set->MutableHeader();
    tiling::Packing packing;
    std::string error;
    std::vector<Point2d> pts;
    int side = 0;
    if (LoadPacking(*set, &packing, &error) && PackingPoints(*set, packing, &pts, &side, &error)) {
        double m, a;
        Mindists(pts, &m, &a);
        // Relative to dmax of the whole arrangement (density nt per tile).
        h.mindist = m, h.avgMindist = a;
    }
    SeamReport seam;
    if (SeamCheck(*set, &seam, &error)) h.seamMindist = seam.seamMindist;
}

std::vector<int> ParsePartitionSizes(const std::string& text) {
    std::vector<int> ks;
    if (text.empty() || text == "-") return ks;
    size_t i = 0;
    while (i <= text.size()) {
        const size_t j = std::min(text.find(',', i), text.size());
        const std::string tok = text.substr(i, j - i);
        char* end = nullptr;
        const long k = std::strtol(tok.c_str(), &end, 10);
        if (tok.empty() || *end || k < 2 || k > 65536)
            throw CommandError("--partitions " + text + ": expected sizes K >= 2 separated by ','");
        ks.push_back(int(k));
        i = j + 1;
    }
    return ks;
}

void RunBuild(const BuildOptions& o) {
    TileSetBuildOptions b;
    if (!samplers::ParseTileSetMethod(o.method, &b.method))
        throw CommandError("--method " + o.method + ": expected fpo or ccvt");
    if (!samplers::ParseTileSetKind(o.set, &b.kind))
        throw CommandError("--set " + o.set + ": expected complete, compact or pruned");
    if (o.colors < 2 || o.colors > samplers::kMaxTileSetColors)
        throw CommandError("--colors " + std::to_string(o.colors) + ": expected 2.." +
                           std::to_string(samplers::kMaxTileSetColors));
    b.colors = o.colors;
    if (!o.exclude.empty()) {
        if (b.kind != samplers::TileSetKind::Pruned)
            throw CommandError("--exclude: only for --set pruned");
        std::string error;
        if (!tiling::ParseColorPairs(o.exclude, o.colors, &b.excluded, &error))
            throw CommandError("--exclude " + o.exclude + ": " + error);
    } else if (b.kind == samplers::TileSetKind::Pruned) {
        throw CommandError("--set pruned: needs --exclude a-b[,c-d...]");
    }
    if (b.kind == samplers::TileSetKind::Compact) {
        // The tiles of the shipped compact packing, so that the set can be measured on it (as
        // the thesis did) and laid out by it; the canonical compact set if there is none.
        const std::string path = std::string(TESSERA_DATA_DIR) + "/packings/compact_c" +
                                 std::to_string(o.colors) + ".txt";
        tiling::Packing packing;
        std::string error;
        tiling::PackingKind pk;
        if (std::ifstream(path).good()) {
            if (!tiling::ReadPacking(path, &packing, &error) ||
                !tiling::ValidatePacking(packing, &pk, &error))
                throw CommandError(error);
            b.tileList = packing.rows;
            std::sort(b.tileList.begin(), b.tileList.end());
        }
    }
    if (o.nt < 4 || o.nt > samplers::kMaxPointsPerTile)
        throw CommandError("--nt " + std::to_string(o.nt) + ": expected 4..65536");
    b.pointsPerTile = o.nt;
    b.seed = o.seed;
    if (!(o.edge >= 0 && o.edge < 2)) throw CommandError("--edge: expected a value in [0, 2)");
    b.relativeEdge = o.edge;
    b.partitionSizes = ParsePartitionSizes(o.partitions);
    if (o.ccvtSamples < 16 || o.ccvtSamples > 1 << 16)
        throw CommandError("--ccvt-samples: expected 16..65536");
    b.ccvtSamplesPerSite = o.ccvtSamples;
    if (o.ccvtStep != "improved" && o.ccvtStep != "thesis")
        throw CommandError("--ccvt-step " + o.ccvtStep + ": expected improved or thesis");
    b.ccvtThesisStep = o.ccvtStep == "thesis";
    if (o.iterations < 0 || o.iterations > 100000) throw CommandError("--iterations: expected 0..100000");
    if (o.iterations > 0) b.fpoIterations = b.ccvtIterations = o.iterations;
    if (o.restarts < 0 || o.restarts > 256) throw CommandError("--restarts: expected 0..256");
    b.restarts = o.restarts;
    if (o.fpoVariant == "local") b.restrictedFpoVariant = pointsets::FpoVariant::Local;
    else if (o.fpoVariant == "global") b.restrictedFpoVariant = pointsets::FpoVariant::Global;
    else if (o.fpoVariant == "hybrid") b.restrictedFpoVariant = pointsets::FpoVariant::Hybrid;
    else throw CommandError("--fpo-variant " + o.fpoVariant + ": expected local, global or hybrid");
    if (o.jobs < 0 || o.jobs > 1024) throw CommandError("--jobs: expected 0..1024");
    b.jobs = o.jobs;
    if (!o.shard.empty()) {
        const auto [i, n] = ParseIntPair(o.shard, '/', "--shard", 0, 1 << 20);
        if (n < 1 || i >= n) throw CommandError("--shard " + o.shard + ": expected i/N with 0 <= i < N");
        b.shardIndex = i;
        b.shardCount = n;
    }
    // What rebuilds the set bit for bit (nothing about jobs, shards or the output name).
    char edgeText[40] = "";
    if (o.edge > 0) std::snprintf(edgeText, sizeof edgeText, " --edge %.17g", o.edge);
    b.buildText = std::string(kVersion) + ": tileset build --method " + o.method + " --colors " +
                  std::to_string(o.colors) + " --set " + o.set +
                  (o.exclude.empty() ? "" : " --exclude " + o.exclude) + " --nt " +
                  std::to_string(o.nt) + " --seed " + std::to_string(o.seed) + edgeText +
                  " --partitions " + (o.partitions.empty() ? "-" : o.partitions) +
                  (b.method == samplers::TileSetMethod::Ccvt
                       ? " --ccvt-samples " + std::to_string(o.ccvtSamples) +
                             (o.ccvtStep != "improved" ? " --ccvt-step " + o.ccvtStep : std::string())
                       : "") +
                  (o.iterations > 0 ? " --iterations " + std::to_string(o.iterations) : "") +
                  (o.restarts > 0 ? " --restarts " + std::to_string(o.restarts) : "") +
                  (o.fpoVariant != "local" ? " --fpo-variant " + o.fpoVariant : "");
    CheckWritable(o.output, "-o");

    const auto wall0 = std::chrono::steady_clock::now();
    const std::clock_t cpu0 = std::clock();
    std::unique_ptr<ProgressLine> line;
    if (!o.quiet) line = std::make_unique<ProgressLine>("tileset build");
    PointTileSet set;
    TileSetFrame frame;
    std::string error;
    const bool ok = BuildPointTileSet(b, &set, &frame, &error, [&](double f, const std::string& d) {
        if (line) line->Update(f, d);
    });
    if (!ok) throw CommandError("tileset build: " + error);
    if (line) line->Finish();
    if (b.shardCount == 0 && !o.noMetrics) MeasureHeader(&set);
    if (!samplers::WritePointTileSet(set, o.output, &error)) throw CommandError(error);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    const double cpu = double(std::clock() - cpu0) / CLOCKS_PER_SEC;
    const auto& h = set.Header();
    std::printf("%s: %zu tiles, nt %d, d %.5f; deltaX %s, mean delta_x %s, seam %s (relative); "
                "wall %.2f s, cpu %.2f s\n",
                o.output.c_str(), set.TileIndices().size(), h.pointsPerTile, h.octagonEdge,
                Fixed(h.mindist).c_str(), Fixed(h.avgMindist).c_str(),
                Fixed(h.seamMindist).c_str(), wall, cpu);
}

void RunMerge(const MergeOptions& o) {
    if (o.inputs.empty()) throw CommandError("merge: no input files");
    CheckWritable(o.output, "-o");
    std::vector<PointTileSet> parts;
    for (const std::string& path : o.inputs) parts.push_back(ReadOrThrow(path));
    const PointTileSetHeader& h0 = parts[0].Header();
    if (h0.shardCount == 0) throw CommandError(o.inputs[0] + ": not a partial file (no shard)");
    const int N = h0.shardCount;
    std::vector<int> seen(size_t(N), -1);
    auto comparable = [](PointTileSetHeader h) {
        h.shardIndex = 0;
        PointTileSet s;
        s.SetHeader(h);
        return samplers::SerializePointTileSet(s);
    };
    const std::string ref = comparable(h0);
    for (size_t k = 0; k < parts.size(); ++k) {
        const PointTileSetHeader& h = parts[k].Header();
        if (h.shardCount != N)
            throw CommandError(o.inputs[k] + ": shard " + std::to_string(h.shardIndex) + "/" +
                               std::to_string(h.shardCount) + " of a build split " +
                               std::to_string(h.shardCount) + " ways, not " + std::to_string(N));
        if (h.frameDigest != h0.frameDigest)
            throw CommandError(o.inputs[k] + ": its corners and edges differ from " + o.inputs[0] +
                               "'s (frame-digest): shards of different builds");
        if (comparable(h) != ref)
            throw CommandError(o.inputs[k] + ": header differs from " + o.inputs[0] +
                               "'s (method, colours, set, nt, seed or options): shards of different builds");
        if (seen[size_t(h.shardIndex)] >= 0)
            throw CommandError(o.inputs[k] + ": shard " + std::to_string(h.shardIndex) +
                               " also given as " + o.inputs[size_t(seen[size_t(h.shardIndex)])]);
        seen[size_t(h.shardIndex)] = int(k);
    }
    for (int i = 0; i < N; ++i)
        if (seen[size_t(i)] < 0)
            throw CommandError("merge: shard " + std::to_string(i) + "/" + std::to_string(N) + " is missing");
    PointTileSetHeader h = h0;
    h.shardIndex = h.shardCount = 0;
    PointTileSet set;
    set.SetHeader(h);
    for (const PointTileSet& p : parts)
        for (const samplers::PointTile* t : p.Tiles()) set.AddTile(*t);
    MeasureHeader(&set);
    std::string error;
    if (!samplers::WritePointTileSet(set, o.output, &error)) throw CommandError(error);
    if (!o.quiet)
        std::printf("%s: %zu tiles from %d shards; deltaX %s, seam %s\n", o.output.c_str(),
                    set.TileIndices().size(), N, Fixed(set.Header().mindist).c_str(),
                    Fixed(set.Header().seamMindist).c_str());
}

void RunInfo(const FileOptions& o) {
    for (const std::string& path : o.inputs) {
        const PointTileSet set = ReadOrThrow(path);
        const auto& h = set.Header();
        std::printf("%s\n", path.c_str());
        std::printf("  format      %d\n", h.formatVersion);
        std::printf("  method      %s\n", samplers::TileSetMethodName(h.method));
        std::printf("  set         %s, C = %d%s, %zu tiles%s\n", samplers::TileSetKindName(h.kind),
                    h.colors, h.excluded.empty() ? "" : " (pruned)", set.TileIndices().size(),
                    h.shardCount ? (" (shard " + std::to_string(h.shardIndex) + "/" +
                                    std::to_string(h.shardCount) + ")").c_str()
                                 : "");
        std::printf("  nt          %d\n", h.pointsPerTile);
        std::printf("  d           %.6f (%.4f dmax)\n", h.octagonEdge,
                    h.octagonEdge / MaxMindist(size_t(h.pointsPerTile)));
        std::printf("  seed        %llu\n", (unsigned long long)h.seed);
        std::string ks;
        for (int k : h.partitionSizes) ks += (ks.empty() ? "" : ",") + std::to_string(k);
        std::printf("  partitions  %s\n", ks.empty() ? "-" : ks.c_str());
        std::printf("  build       %s\n", h.buildOptions.c_str());
        std::printf("  deltaX %s, mean delta_x %s (packing), seam %s (relative to dmax)\n",
                    Fixed(h.mindist).c_str(), Fixed(h.avgMindist).c_str(),
                    Fixed(h.seamMindist).c_str());
    }
}

void RunCheck(const FileOptions& o) {
    for (const std::string& path : o.inputs) {
        const PointTileSet set = ReadOrThrow(path);  // validates everything the format promises
        SeamReport seam;
        std::string error;
        if (!SeamCheck(set, &seam, &error)) throw CommandError(path + ": " + error);
        size_t interiorInFrame = 0;
        const double d = set.Header().octagonEdge;
        (void)d;
        std::printf("%s: valid; %zu tiles x %d points; seam mindist %.4f dmax over %lld 2x2 blocks "
                    "(worst between tiles %d and %d); within tiles %.4f\n",
                    path.c_str(), set.TileIndices().size(), set.PointsPerTile(), seam.seamMindist,
                    (long long)seam.blocks, seam.worstA, seam.worstB, seam.withinMindist);
        (void)interiorInFrame;
    }
}

// The tiling of --tiling/--size: tile index per (x, y), and the torus side.
struct Tiling {
    int width = 0, height = 0;
    std::function<int64_t(int, int)> at;
};

Tiling MakeTiling(const PointTileSet& set, const FileOptions& o, const std::string& path) {
    Tiling t;
    if (o.tiling == "packing") {
        tiling::Packing packing;
        std::string error;
        if (!LoadPacking(set, &packing, &error)) throw CommandError(path + ": --tiling packing: " + error);
        const int L = std::lcm(packing.width, packing.height);
        t.width = t.height = L;
        if (!o.size.empty()) throw CommandError("--size: not used with --tiling packing");
        t.at = [packing](int x, int y) { return int64_t(packing.At(x % packing.width, y % packing.height)); };
        return t;
    }
    const auto [w, h] = o.size.empty() ? std::pair<int, int>{64, 64} : ParseIntPair(o.size, 'x', "--size", 1, 4096);
    t.width = w, t.height = h;
    const int C = set.Colors();
    if (set.Header().kind != samplers::TileSetKind::Complete)
        throw CommandError("--tiling " + o.tiling + ": needs a complete set (" + path + " is " +
                           samplers::TileSetKindName(set.Header().kind) + ")");
    // Colours periodic mod (W, H): the tiling wraps on the W x H torus.
    if (o.tiling == "stochastic") {
        auto h1 = std::make_shared<tiling::StochasticColoring>(C, o.seed);
        t.at = [h1, C, w = w, h = h](int x, int y) {
            auto col = [&](int px, int py) { return h1->Color(uint32_t(px % w), uint32_t(py % h)); };
            return tiling::TileIndex(col(x, y + 1), col(x, y), col(x + 1, y), col(x + 1, y + 1), C);
        };
    } else if (o.tiling == "deterministic") {
        auto h1 = std::make_shared<tiling::DeterministicColoring>();
        std::string error;
        if (!tiling::DeterministicColoring::Create(C, w, h, h1.get(), &error))
            throw CommandError("--tiling deterministic: " + error);
        t.at = [h1, C, w = w, h = h](int x, int y) {
            auto col = [&](int px, int py) { return h1->Color(uint32_t(px % w), uint32_t(py % h)); };
            return tiling::TileIndex(col(x, y + 1), col(x, y), col(x + 1, y), col(x + 1, y + 1), C);
        };
    } else {
        throw CommandError("--tiling " + o.tiling + ": expected packing, stochastic or deterministic");
    }
    return t;
}

std::vector<Point2d> TilingOrThrow(const PointTileSet& set, const Tiling& t, const std::string& path) {
    std::vector<Point2d> pts;
    std::string error;
    if (!TilingPoints(set, t.width, t.height, t.at, &pts, &error)) throw CommandError(path + ": " + error);
    return pts;
}

// Power at the tile-grid frequencies: the spectrum's integer frequencies that are non-zero
// multiples of the tile frequency (a tiling of L x L tiles on the unit torus has tile
// frequency L), averaged, against the mean power over all frequencies of the same radius band.
struct GridPower {
    double power = 0;  // mean periodogram at the grid frequencies within the window
    int count = 0;
};
GridPower TileGridPower(const PowerSpectrum& ps, int L) {
    GridPower g;
    const int W = ps.halfWidth, side = 2 * W + 1;
    for (int fy = -W; fy <= W; ++fy)
        for (int fx = -W; fx <= W; ++fx) {
            if ((fx == 0 && fy == 0) || fx % L != 0 || fy % L != 0) continue;
            g.power += ps.power[size_t(fy + W) * side + size_t(fx + W)];
            ++g.count;
        }
    if (g.count) g.power /= g.count;
    return g;
}

void RunStats(const FileOptions& o) {
    for (const auto& [path, flag] : {std::pair{o.spectrum, "--spectrum"}, {o.rdf, "--rdf"},
                                     {o.anisotropy, "--anisotropy"}, {o.radial, "--radial"}})
        if (!path.empty()) CheckWritable(path, flag);
    std::vector<std::vector<Point2d>> sets;
    int L = 0;
    std::printf("%-40s %7s %8s %8s %8s %10s\n", "set", "n", "deltaX", "mean", "psi", "E'");
    for (const std::string& path : o.inputs) {
        const PointTileSet set = ReadOrThrow(path);
        const Tiling t = MakeTiling(set, o, path);
        if (t.width != t.height) throw CommandError("--size: the metrics need a square tiling (W = H)");
        std::vector<Point2d> pts = TilingOrThrow(set, t, path);
        const bool pictures = !o.rdf.empty() || !o.spectrum.empty() || !o.anisotropy.empty() ||
                              !o.radial.empty();
        if (pictures && !sets.empty() && pts.size() != sets[0].size())
            throw CommandError(path + ": " + std::to_string(pts.size()) + " points, the first set has " +
                               std::to_string(sets[0].size()) + " (the pictures average sets of equal n)");
        PointSetStats s;
        std::string error;
        if (!ComputeStats(pts, &s, &error)) throw CommandError(path + ": " + error);
        std::printf("%-40s %7zu %8.4f %8.4f %8.4f %10.3e\n", path.c_str(), s.n, s.mindist,
                    s.avgMindist, s.psi, s.energy);
        sets.push_back(std::move(pts));
        L = t.width;
    }
    if (!o.rdf.empty()) {
        RadialDistribution rdf = ComputeRdf(sets, 4.0, 0.05);
        PlotOptions po;
        po.title = "RDF of tiled sets (" + std::to_string(sets.size()) + " sets)";
        po.xLabel = "r / dmax";
        po.yLabel = "g(r)";
        po.yReference = 1.0;
        WritePlot(o.rdf, {{"RDF", rdf.radius, rdf.g}}, po);
    }
    if (!o.spectrum.empty() || !o.anisotropy.empty() || !o.radial.empty()) {
        PowerSpectrum ps;
        std::string error;
        if (!ComputePowerSpectrum(sets, &ps, &error, o.window)) throw CommandError("spectrum: " + error);
        if (!o.spectrum.empty()) {
            const int side = 2 * ps.halfWidth + 1;
            std::vector<float> img(ps.power.size());
            for (int y = 0; y < side; ++y)
                for (int x = 0; x < side; ++x)
                    img[size_t(y) * side + x] = SpectrumToneMap(ps.power[size_t(side - 1 - y) * side + x]);
            WriteImage(o.spectrum, side, side, 1, img);
        }
        if (!o.radial.empty()) {
            PlotOptions po;
            po.title = "Radially averaged power spectrum";
            po.xLabel = "frequency * dmax";
            po.yLabel = "power";
            po.yReference = 1.0;
            WritePlot(o.radial, {{"P(f)", ps.radialFrequency, ps.radialPower}}, po);
        }
        if (!o.anisotropy.empty()) {
            PlotOptions po;
            po.title = "Anisotropy";
            po.xLabel = "frequency * dmax";
            po.yLabel = "anisotropy / dB";
            po.yReference = -10 * std::log10(double(ps.sets));
            WritePlot(o.anisotropy, {{"A(f)", ps.radialFrequency, ps.anisotropyDb}}, po);
        }
        const GridPower g = TileGridPower(ps, L);
        std::printf("tile-grid power: mean periodogram %.3f at the %d non-zero multiples of the tile "
                    "frequency (%d) within |f| <= %d (1 = white noise)\n",
                    g.power, g.count, L, ps.halfWidth);
    }
}

void RunExport(const FileOptions& o) {
    if (o.inputs.size() != 1) throw CommandError("export: give one tile-set file");
    CheckWritable(o.output, "-o");
    const PointTileSet set = ReadOrThrow(o.inputs[0]);
    const Tiling t = MakeTiling(set, o, o.inputs[0]);
    const std::vector<Point2d> pts = TilingOrThrow(set, t, o.inputs[0]);
    WriteFileAtomically(o.output, FormatPointSet(pts, {"tileset " + o.inputs[0] + " tiling " + o.tiling +
                                                        " " + std::to_string(t.width) + "x" +
                                                        std::to_string(t.height) + " (unit square)"}));
    std::printf("%s: %zu points\n", o.output.c_str(), pts.size());
}

void RunImage(const FileOptions& o) {
    if (o.inputs.size() != 1) throw CommandError("image: give one tile-set file");
    CheckWritable(o.output, "-o");
    if (o.pixelsPerTile < 8 || o.pixelsPerTile > 2048) throw CommandError("--tile-pixels: expected 8..2048");
    const PointTileSet set = ReadOrThrow(o.inputs[0]);
    const Tiling t = MakeTiling(set, o, o.inputs[0]);
    const int P = o.pixelsPerTile, W = t.width * P, H = t.height * P;
    if (int64_t(W) * H > (int64_t(1) << 26)) throw CommandError("--size: picture too large");
    std::vector<float> rgb(size_t(W) * H * 3, 1.0f);
    const double dotRadius = std::max(1.0, 0.12 * P * MaxMindist(size_t(set.PointsPerTile())));
    const double d = set.Header().octagonEdge;
    for (int ty = 0; ty < t.height; ++ty)
        for (int tx = 0; tx < t.width; ++tx) {
            const samplers::PointTile* tile = set.Tile(t.at(tx, ty));
            if (!tile) throw CommandError(o.inputs[0] + ": tiling needs a tile the set lacks");
            const int x0 = tx * P, y0 = (t.height - 1 - ty) * P;  // row 0 at the top
            for (int py = 0; py < P; ++py)
                for (int px = 0; px < P; ++px) {
                    const Point2d q{(px + 0.5) / P, 1 - (py + 0.5) / P};
                    float* c = &rgb[(size_t(y0 + py) * W + size_t(x0 + px)) * 3];
                    if (o.borders && InTileFrame(q, d)) c[0] = 0.85f, c[1] = 0.92f, c[2] = 1.0f;
                    if (o.borders && (px == 0 || py == 0)) c[0] = 0.4f, c[1] = 0.4f, c[2] = 0.4f;
                }
            for (const Point2d& p : tile->points) {
                const double cx = x0 + p.x * P, cy = y0 + (1 - p.y) * P;
                for (int py = int(cy - dotRadius - 1); py <= int(cy + dotRadius + 1); ++py)
                    for (int px = int(cx - dotRadius - 1); px <= int(cx + dotRadius + 1); ++px) {
                        if (px < 0 || py < 0 || px >= W || py >= H) continue;
                        const double r = std::hypot(px + 0.5 - cx, py + 0.5 - cy);
                        const float a = float(std::clamp(dotRadius + 0.5 - r, 0.0, 1.0));
                        float* c = &rgb[(size_t(py) * W + size_t(px)) * 3];
                        for (int k = 0; k < 3; ++k) c[k] *= 1 - a;
                    }
            }
        }
    WriteImage(o.output, W, H, 3, rgb);
    std::printf("%s: %d x %d tiles, %d x %d pixels\n", o.output.c_str(), t.width, t.height, W, H);
}

void AddTilingFlags(CLI::App* c, FileOptions* o) {
    c->add_option("--tiling", o->tiling, "packing (each tile once, toroidal), stochastic or deterministic");
    c->add_option("--size", o->size, "WxH tiles (stochastic, deterministic; colours periodic mod W, H)");
    c->add_option("--seed", o->seed, "Seed of the stochastic colouring");
}

}  // namespace

void AddTilesetCommands(CLI::App& app) {
    CLI::App* ts = app.add_subcommand("tileset", "Point tile sets: build, merge, inspect, measure");
    ts->require_subcommand(1);

    auto bo = std::make_shared<BuildOptions>();
    CLI::App* build = ts->add_subcommand("build", "Build a point tile set (thesis 4.5)");
    build->add_option("--method", bo->method, "fpo or ccvt");
    build->add_option("--colors", bo->colors, "Number of corner colours C");
    build->add_option("--set", bo->set, "complete, compact or pruned");
    build->add_option("--exclude", bo->exclude, "Pruned: excluded colour pairs, e.g. 0-1,2-3");
    build->add_option("--nt", bo->nt, "Points per tile");
    build->add_option("--seed", bo->seed, "Seed (every job is seeded from it and its job id)");
    build->add_option("--edge", bo->edge, "Octagon edge d relative to dmax (0: 0.925 FPO, 0.75 CCVT)");
    build->add_option("--partitions", bo->partitions, "Partition subset sizes K (or -)");
    build->add_option("--ccvt-samples", bo->ccvtSamples, "CCVT samples per site");
    build->add_option("--ccvt-step", bo->ccvtStep, "CCVT restricted step: improved or thesis (4.5)");
    build->add_option("--iterations", bo->iterations, "Cap on optimiser iterations per job (0: default)");
    build->add_option("--restarts", bo->restarts, "Optimise each tile interior K times, keep the widest closest pair (0: 16 FPO, 1 CCVT)");
    build->add_option("--fpo-variant", bo->fpoVariant, "FPO variant of the edges and interiors: local, global or hybrid");
    build->add_option("--jobs", bo->jobs, "Worker threads (0: all cores); the output does not depend on it");
    build->add_option("--shard", bo->shard, "i/N: build only shard i of N (a partial file for merge)");
    build->add_flag("--no-metrics", bo->noMetrics, "Do not measure the header metrics");
    build->add_flag("-q,--quiet", bo->quiet, "No progress line");
    build->add_option("-o,--output", bo->output, "Output .tset")->required();
    build->callback([bo] { RunBuild(*bo); });

    auto mo = std::make_shared<MergeOptions>();
    CLI::App* merge = ts->add_subcommand("merge", "Join the partial files of a sharded build");
    merge->add_option("inputs", mo->inputs, "Partial .tset files")->required();
    merge->add_option("-o,--output", mo->output, "Output .tset")->required();
    merge->add_flag("-q,--quiet", mo->quiet, "No summary line");
    merge->callback([mo] { RunMerge(*mo); });

    auto fo = std::make_shared<FileOptions>();
    CLI::App* info = ts->add_subcommand("info", "Print a tile set's header");
    info->add_option("inputs", fo->inputs, ".tset files")->required();
    info->callback([fo] { RunInfo(*fo); });
    CLI::App* check = ts->add_subcommand("check", "Validate a tile set and run the seam check");
    check->add_option("inputs", fo->inputs, ".tset files")->required();
    check->callback([fo] { RunCheck(*fo); });
    CLI::App* stats = ts->add_subcommand("stats", "Metrics of tilings of tile sets");
    stats->add_option("inputs", fo->inputs, ".tset files")->required();
    AddTilingFlags(stats, fo.get());
    stats->add_option("--spectrum", fo->spectrum, "Averaged power spectrum picture (PNG)");
    stats->add_option("--radial", fo->radial, "Radially averaged power spectrum plot (PNG)");
    stats->add_option("--rdf", fo->rdf, "Radial distribution function plot (PNG)");
    stats->add_option("--anisotropy", fo->anisotropy, "Anisotropy plot (PNG)");
    stats->add_option("--window", fo->window, "Spectrum half-width: frequencies up to window/dmax");
    stats->callback([fo] { RunStats(*fo); });
    CLI::App* exp = ts->add_subcommand("export", "Write the points of a tiling");
    exp->add_option("inputs", fo->inputs, ".tset file")->required();
    AddTilingFlags(exp, fo.get());
    exp->add_option("-o,--output", fo->output, "Output point-set text file")->required();
    exp->callback([fo] { RunExport(*fo); });
    CLI::App* image = ts->add_subcommand("image", "Picture of a tiling (Figures 4.13-4.15)");
    image->add_option("inputs", fo->inputs, ".tset file")->required();
    AddTilingFlags(image, fo.get());
    image->add_flag("--borders", fo->borders, "Draw tile borders and the octagon/edge regions");
    image->add_option("--tile-pixels", fo->pixelsPerTile, "Pixels per tile side");
    image->add_option("-o,--output", fo->output, "Output picture (PNG)")->required();
    image->callback([fo] { RunImage(*fo); });
}

}  // namespace tessera::tools
