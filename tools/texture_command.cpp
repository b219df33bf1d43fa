// tessera texture build|synth|viewer: texture tile sets from exemplars (thesis 3.2), packing
// textures, synthesis previews with their measures, and a WebGL2 viewer page (A.1).
//
//   tessera texture build --exemplar a.png [--exemplar b.png ...] --colors C
//                         --set complete|compact|pruned [--pairs 0-1,...|--rho rho.png]
//                         [--tile-size T] [--seed S] [--merge cut|blend] [--packing FILE]
//                         [--layout packing|atlas] -o dir/
//   tessera texture synth dir/ --method deterministic|stochastic|semistochastic|unmatched
//                         --size 10x10 [--rho rho.png] [--seed S] [--measure]
//                         [--tiling XxY --origin x,y] -o big.png
//   tessera texture viewer dir/ [--size XxY] -o viewer.html
#include <CLI/CLI.hpp>

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <tuple>
#include <string>
#include <vector>

#include "cli_parse.h"
#include "commands.h"
#include "file_output.h"
#include "progress.h"
#include "pruned_packing_sat.h"
#include "tessera/textures/image.h"
#include "tessera/textures/packing_texture.h"
#include "tessera/textures/synthesis.h"
#include "tessera/textures/texture_metrics.h"
#include "tessera/textures/tile_construction.h"
#include "tessera/textures/tile_directory.h"
#include "tessera/tiling/packing.h"
#include "tessera/tiling/pruned_packing.h"
#include "tessera/tiling/semi_stochastic_coloring.h"
#include "tessera/tiling/tile_texture.h"
#include "tessera/tiling/tile_set.h"
#include "texture_viewer.h"


namespace tessera::tools {
namespace {

namespace fs = std::filesystem;
using namespace tessera::textures;

struct BuildOptions {
    std::vector<std::string> exemplars;
    int colors = 2;
    std::string set = "complete";
    std::string pairs;
    std::string rho;
    std::string size = "10x10";  // tiling size the rho is meant for (pruned by --rho)
    int tileSize = 0;            // 0: half the smallest exemplar side
    uint64_t seed = 1;
    std::string merge = "cut";
    std::string packing;         // default: data/packings/<set>_c<C>.txt; pruned: searched
    std::string layout = "packing";  // pruned sets: packing (searched) or atlas (comparison)
    std::string output;
};

struct SynthOptions {
    std::string dir;
    std::string method = "deterministic";
    std::string size = "10x10";
    std::string rho;
    uint64_t seed = 1;
    bool measure = false;
    std::string sources;  // optional: the per-pixel source picture
    std::string tiling;   // the whole tiling XxY of which --size is a window (default: --size)
    std::string origin;   // the window's first tile x,y (y up)
    std::string output;
};

Image ReadExemplar(const std::string& path, const std::string& flag) {
    Image img;
    std::string why;
    if (!ReadImageFile(path, &img, &why)) throw CommandError(flag + " " + path + ": " + why);
    return img;
}

tiling::ColorProbabilityGrid ReadRho(const std::string& path, int colors) {
    return RhoFromImage(ReadExemplar(path, "--rho"), colors);
}

// data/pruned-packings/pruned_c<C>_<a>-<b>[,<a>-<b>...].txt (pairs a < b, in order): the
// shipped pruned packings (tessera tiling pack --set pruned), used before searching.
std::string ShippedPrunedPacking(int colors, std::vector<tiling::ColorPair> pairs) {
    for (auto& p : pairs)
        if (p.a > p.b) std::swap(p.a, p.b);
    std::sort(pairs.begin(), pairs.end(),
              [](const auto& x, const auto& y) { return x.a != y.a ? x.a < y.a : x.b < y.b; });
    std::string name = "pruned_c" + std::to_string(colors) + "_";
    for (size_t i = 0; i < pairs.size(); ++i)
        name += (i ? "," : "") + std::to_string(pairs[i].a) + "-" + std::to_string(pairs[i].b);
    return std::string(TESSERA_DATA_DIR) + "/pruned-packings/" + name + ".txt";
}

// Writes dir through a temporary sibling directory, so that a failed build leaves nothing.
void ReplaceDirectory(const std::string& tmp, const std::string& dir) {
    std::error_code ec;
    if (fs::exists(dir, ec)) {
        if (!fs::is_directory(dir) ||
            (!fs::is_empty(dir) && !fs::exists(fs::path(dir) / "tiles.json")))
            throw CommandError("-o " + dir + ": exists and is not a texture tile directory");
        fs::remove_all(dir, ec);
    }
    fs::rename(tmp, dir, ec);
    if (ec) {
        fs::remove_all(tmp);
        throw CommandError("-o " + dir + ": cannot write: " + ec.message());
    }
}

void RunBuild(const BuildOptions& o) {
    std::string why;
    if (o.exemplars.empty()) throw CommandError("--exemplar: at least one exemplar is needed");
    if (!tiling::CheckColorCount(o.colors, &why)) throw CommandError("--colors: " + why);
    if (o.colors > 10 && o.set != "pruned")
        throw CommandError("--colors " + std::to_string(o.colors) +
                           ": shipped packings go up to C = 10");
    std::vector<Image> exemplars;
    for (const std::string& e : o.exemplars) exemplars.push_back(ReadExemplar(e, "--exemplar"));
    int tileSize = o.tileSize;
    if (tileSize == 0) {
        int side = 1 << 30;
        for (const Image& e : exemplars) side = std::min({side, e.width, e.height});
        tileSize = side / 2;
    }
    if (tileSize < 4 || tileSize > 4096)
        throw CommandError("--tile-size " + std::to_string(tileSize) + ": must be in [4, 4096]");
    TileConstructionOptions options;
    options.tileSize = tileSize;
    options.seed = o.seed;
    if (o.merge == "cut") options.merge = MergeMode::Cut;
    else if (o.merge == "blend") options.merge = MergeMode::Blend;
    else throw CommandError("--merge " + o.merge + ": expected cut or blend");

    TileDirectoryInfo info;
    info.colors = o.colors;
    info.tileSize = tileSize;
    info.seed = o.seed;
    info.merge = o.merge;
    info.set = o.set;
    for (const std::string& e : o.exemplars) info.exemplars.push_back(fs::path(e).filename().string());
    tiling::TileSet set;
    if (o.layout != "packing" && o.layout != "atlas")
        throw CommandError("--layout " + o.layout + ": expected packing or atlas");
    if (o.layout == "atlas" && o.set != "pruned")
        throw CommandError("--layout atlas: only for --set pruned");
    if (o.set == "complete" || o.set == "compact") {
        if (!o.pairs.empty() || !o.rho.empty())
            throw CommandError("--pairs/--rho: only for --set pruned");
        const std::string packingPath =
            !o.packing.empty() ? o.packing
                               : std::string(TESSERA_DATA_DIR) + "/packings/" + o.set + "_c" +
                                     std::to_string(o.colors) + ".txt";
        if (!tiling::ReadPacking(packingPath, &info.grid, &why)) throw CommandError("--packing " + why);
        tiling::PackingKind kind;
        if (!tiling::ValidatePacking(info.grid, &kind, &why)) throw CommandError("--packing " + why);
        if (info.grid.colors != o.colors || o.set != tiling::PackingKindName(kind))
            throw CommandError("--packing " + packingPath + ": is a " +
                               tiling::PackingKindName(kind) + " packing over " +
                               std::to_string(info.grid.colors) + " colours, not " + o.set +
                               " over " + std::to_string(o.colors));
        info.layout = "packing";
        info.packingSource = fs::path(packingPath).filename().string();
        set = tiling::TileSetOfPacking(info.grid);
    } else if (o.set == "pruned") {
        std::vector<tiling::ColorPair> pairs;
        if (!o.pairs.empty() == !o.rho.empty())
            throw CommandError("--set pruned: give exactly one of --pairs and --rho");
        if (!o.pairs.empty()) {
            if (!tiling::ParseColorPairs(o.pairs, o.colors, &pairs, &why))
                throw CommandError("--pairs " + o.pairs + ": " + why);
        } else {
            const auto [sx, sy] = ParseIntPair(o.size, 'x', "--size", 1, 1 << 20);
            tiling::SemiStochasticColoring h;
            if (!tiling::SemiStochasticColoring::FromGrid(ReadRho(o.rho, o.colors), sx, sy, o.seed,
                                                          &h, &why))
                throw CommandError("--rho " + o.rho + ": " + why);
            pairs = tiling::NeverAdjacentPairs(h);
            if (pairs.empty())
                throw CommandError("--rho " + o.rho +
                                   ": every colour pair can meet; nothing to prune (use --set "
                                   "complete)");
        }
        if (!tiling::PrunedTileSet(o.colors, pairs, &set, &why))
            throw CommandError("--pairs: " + why);
        info.excludedPairs = pairs;
        if (o.layout == "atlas") {
            info.layout = "atlas";
            info.grid = AtlasGrid(set);
        } else if (!o.packing.empty() || fs::exists(ShippedPrunedPacking(o.colors, pairs))) {
            // A given or shipped pruned packing: it must hold exactly this pruned set.
            const std::string path =
                !o.packing.empty() ? o.packing : ShippedPrunedPacking(o.colors, pairs);
            tiling::PrunedPackingInfo pi;
            if (!tiling::ReadPacking(path, &info.grid, &why) ||
                !tiling::ValidatePrunedPacking(info.grid, &pi, &why))
                throw CommandError("--packing " + why);
            if (info.grid.colors != o.colors || pi.set.tiles != set.tiles)
                throw CommandError("--packing " + path +
                                   ": does not hold the pruned set of these pairs");
            info.layout = "packing";
            info.packingSource = fs::path(path).filename().string();
        } else {
            // No shipped packing: find one (pruned_packing_sat.h).
            ProgressLine progress("pruned packing");
            PrunedPackingSearch search;
            search.progress = [&](int i, int n, int w, int h) {
                progress.Update(double(i) / n, "SAT " + std::to_string(w) + "x" + std::to_string(h));
            };
            std::vector<PrunedSatAttempt> attempts;
            if (!FindPrunedPacking(o.colors, pairs, search, &info.grid, &attempts, &why))
                throw CommandError("--set pruned: " + why);
            progress.Finish(std::to_string(info.grid.width) + "x" +
                            std::to_string(info.grid.height) + " after " +
                            std::to_string(attempts.size()) + " shapes");
            info.layout = "packing";
            info.packingSource = "SAT search (tools/pruned_packing_sat.cpp), " +
                                 std::to_string(info.grid.width) + "x" +
                                 std::to_string(info.grid.height) + ", " +
                                 std::to_string(info.grid.TileCount() - set.size()) +
                                 " duplicate tiles";
        }
    } else {
        throw CommandError("--set " + o.set + ": expected complete, compact or pruned");
    }
    if (o.output.empty()) throw CommandError("-o: an output directory is needed");
    const std::string dir = fs::path(o.output).lexically_normal().string();
    CheckWritable(fs::path(dir).has_filename() ? dir : dir.substr(0, dir.size() - 1), "-o");

    TextureTileSet tiles;
    ProgressLine progress("texture build");
    if (!BuildTextureTiles(exemplars, set, options, &tiles, &why,
                           [&](double f) { progress.Update(f); }))
        throw CommandError("--exemplar: " + why);
    const double seconds = progress.ElapsedSeconds();
    progress.Finish();
    info.cornerPatches = tiles.cornerPatches;
    std::string clean = dir;
    while (clean.size() > 1 && clean.back() == '/') clean.pop_back();
    const std::string tmp = clean + ".tmp-" + std::to_string(getpid());
    if (!WriteTileDirectory(tmp, info, tiles, &why)) {
        std::error_code ec;
        fs::remove_all(tmp, ec);
        throw CommandError(why);
    }
    // The exemplars travel with the set (their licences are the user's business).
    ReplaceDirectory(tmp, clean);
    double err = 0;
    for (const TextureTile& t : tiles.tiles) err += t.coverError;
    std::printf("%s: %zu %s tiles of %dx%d over C = %d (%s layout %dx%d tiles, %dx%d texels), "
                "mean cover MSE %.5f, %.2f s\n",
                clean.c_str(), tiles.tiles.size(), o.set.c_str(), tileSize, tileSize, o.colors,
                info.layout.c_str(), info.grid.width, info.grid.height,
                info.grid.width * tileSize, info.grid.height * tileSize,
                err / double(std::max<size_t>(1, tiles.tiles.size())), seconds);
}

TileDirectory ReadDirectory(const std::string& dir) {
    TileDirectory d;
    std::string why;
    if (!ReadTileDirectory(dir, &d, &why)) throw CommandError(why);
    return d;
}

void RunSynth(const SynthOptions& o) {
    TileDirectory d = ReadDirectory(o.dir);
    TilingMethod method;
    std::string why;
    if (!ParseTilingMethod(o.method, &method, &why)) throw CommandError("--method: " + why);
    const auto [sx, sy] = ParseIntPair(o.size, 'x', "--size", 1, 4096);
    const int t = d.info.tileSize;
    if (int64_t(sx) * t * int64_t(sy) * t > (int64_t(1) << 28))
        throw CommandError("--size " + o.size + ": the image would exceed 2^28 pixels");
    CheckWritable(o.output, "-o");
    if (!o.sources.empty()) CheckWritable(o.sources, "--sources");
    std::unique_ptr<tiling::ColorProbabilityGrid> rho;
    if (!o.rho.empty())
        rho = std::make_unique<tiling::ColorProbabilityGrid>(ReadRho(o.rho, d.info.colors));
    // A window of a larger tiling: --tiling XxY (default: the window) at --origin x,y.
    int64_t tilingX = sx, tilingY = sy, x0 = 0, y0 = 0;
    if (!o.tiling.empty())
        std::tie(tilingX, tilingY) = ParseIntPair(o.tiling, 'x', "--tiling", 1, 2147483647);
    if (!o.origin.empty()) std::tie(x0, y0) = ParseIntPair(o.origin, ',', "--origin", 0, 2147483647);
    if (x0 + sx > tilingX || y0 + sy > tilingY)
        throw CommandError("--origin " + (o.origin.empty() ? "0,0" : o.origin) + ": the " + o.size +
                           " window does not fit into the tiling");
    std::vector<int32_t> grid;
    if (!MakeTileWindow(d.tileSet, method, tilingX, tilingY, x0, y0, sx, sy, o.seed, rho.get(),
                        &grid, &why))
        throw CommandError("--method " + o.method + ": " + why);
    const Image img = SynthesizeImage(d.tiles, t, sx, sy, grid);
    if (!WriteImageFile(o.output, img, &why)) throw CommandError(o.output + ": " + why);
    std::vector<uint8_t> src;
    const bool haveSources = !d.sources.empty() && !d.sources[size_t(d.tileSet.tiles[0])].empty();
    if (haveSources) src = SynthesizeSources(d.sources, t, sx, sy, grid);
    if (!o.sources.empty()) {
        if (!haveSources) throw CommandError(o.dir + ": has no sources.png");
        Image s(img.width, img.height);
        for (size_t i = 0; i < src.size(); ++i)
            s.rgb[3 * i] = s.rgb[3 * i + 1] = s.rgb[3 * i + 2] = src[i] / 4.0f;
        if (!WriteImageFile(o.sources, s, &why)) throw CommandError(o.sources + ": " + why);
    }
    std::printf("%s: %dx%d tiles (%dx%d pixels), %s tiling of %s (C = %d, %lld tiles)\n",
                o.output.c_str(), sx, sy, img.width, img.height, o.method.c_str(),
                o.dir.c_str(), d.info.colors, static_cast<long long>(d.tileSet.size()));
    if (o.measure) {
        if (!haveSources) throw CommandError(o.dir + ": has no sources.png for the seam measure");
        const SeamMeasures m = MeasureSeams(img, src, t);
        int dx = 0, dy = 0;
        const double peak = LargestAutocorrelationPeak(img, t, &dx, &dy);
        std::printf("seams: cut %.3f (%lld pairs)  midpoint %.3f (%lld)  tile border %.3f (%lld)"
                    "  [ratio to interior msd %.3g]\n",
                    m.cut, static_cast<long long>(m.cutPairs), m.midpoint,
                    static_cast<long long>(m.midpointPairs), m.border,
                    static_cast<long long>(m.borderPairs), m.interior);
        std::printf("repetition: autocorrelation peak %.4f at (%d, %d) for shifts >= %d px; "
                    "identical 8-neighbour tiles %.4f\n",
                    peak, dx, dy, t, IdenticalNeighbourFraction(grid, sx, sy));
        std::printf("local repetition (thesis 2.4): NI %.4f identically coloured 8-neighbours "
                    "per lattice point (8/C = %.4f for random colours)\n",
                    LatticeIdenticalNeighbors(grid, sx, sy, d.info.colors),
                    8.0 / d.info.colors);
    }
}

}  // namespace

void AddTextureCommands(CLI::App& app) {
    CLI::App* texture = app.add_subcommand(
        "texture", "Texture tiles from exemplars (thesis 3.2), packing textures, previews");
    texture->require_subcommand(1);

    auto b = std::make_shared<BuildOptions>();
    CLI::App* build = texture->add_subcommand(
        "build", "Build a texture tile set from exemplar images into a directory");
    build->add_option("--exemplar", b->exemplars, "Exemplar image (repeatable; round robin)")
        ->required();
    build->add_option("--colors", b->colors, "Number of corner colours C");
    build->add_option("--set", b->set, "complete, compact or pruned");
    build->add_option("--pairs", b->pairs, "pruned: excluded colour pairs, e.g. 0-2,1-3");
    build->add_option("--rho", b->rho,
                      "pruned: prune the pairs this colour probability image never lets meet");
    build->add_option("--size", b->size, "pruned by --rho: the tiling size XxY it is for");
    build->add_option("--tile-size", b->tileSize, "Tile side in pixels (0: half the exemplar)");
    build->add_option("--seed", b->seed, "Seed of the patch locations");
    build->add_option("--merge", b->merge, "cut (minimum-error cut) or blend (comparison)");
    build->add_option("--packing", b->packing,
                      "Packing file (default: the shipped one; pruned sets: found by SAT)");
    build->add_option("--layout", b->layout,
                      "pruned: packing (default) or atlas (separate tiles, for comparison)");
    build->add_option("-o,--output", b->output, "Output directory")->required();
    build->callback([b] { RunBuild(*b); });

    auto s = std::make_shared<SynthOptions>();
    CLI::App* synth = texture->add_subcommand(
        "synth", "Paste a tiling of a texture tile set into one image (a preview at MIP 0)");
    synth->add_option("dir", s->dir, "Texture tile directory (texture build -o)")->required();
    synth->add_option("--method", s->method,
                      "deterministic, stochastic, semistochastic or unmatched");
    synth->add_option("--size", s->size, "Tiling size in tiles XxY");
    synth->add_option("--rho", s->rho, "semistochastic: colour probability image (grey ramp)");
    synth->add_option("--seed", s->seed, "Seed (stochastic, semistochastic, unmatched)");
    synth->add_flag("--measure", s->measure,
                    "Print seam visibility and repetition measures of the result");
    synth->add_option("--sources", s->sources, "Also write the per-pixel source picture");
    synth->add_option("--tiling", s->tiling,
                      "A larger tiling XxY of which --size is a window (direct colour functions)");
    synth->add_option("--origin", s->origin, "The window's first tile x,y in that tiling (y up)");
    synth->add_option("-o,--output", s->output, "Output image (.png, .exr)")->required();
    synth->callback([s] { RunSynth(*s); });

    AddTextureViewerCommand(*texture);
#ifdef TESSERA_HAVE_TEXTURE_FILTERING_COMMAND
    AddTextureFilteringCommand(*texture);
#endif


}

}  // namespace tessera::tools
