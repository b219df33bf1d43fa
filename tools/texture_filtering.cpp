// tessera texture filtering dir/ [--res 480x270] [--ref-spp 1024] [--tiles 200]
//                           [--rho rho.png [--seed S]] -o prefix
// The filtering experiment of issue 11: a pinhole camera 1 unit above an infinite plane
// covered by a deterministic corner tiling (one tile per unit; semi-stochastic with --rho,
// which a pruned set's packing needs), looking towards the horizon.
// Each pixel is shaded once at its centre with a trilinear lookup driven by the pixel's
// footprint (finite differences of the plane hits of neighbouring pixel centres), in two ways:
//   packing:  TileTextureMap into the packing texture, one MIP pyramid over the whole texture
//             (what the renderer's TESSERA_corner_tiling does);
//   separate: the same tiles stored apart, each with its own pyramid, lookups clamped to the
//             tile at every level (what a texture atlas without a packing would do);
// against a reference of ref-spp stratified samples per pixel (box filter), each a bilinear
// lookup on level 0 through the tiling. Prints the RMS error of both over the image and by
// distance band, and writes prefix-{reference,packing,separate}.png.
// Registered by AddTextureCommands when the renderer (its MipMap) is built.
#include <CLI/CLI.hpp>

#include <tbb/parallel_for.h>

#include <atomic>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "cli_parse.h"
#include "commands.h"
#include "file_output.h"
#include "progress.h"
#include "tessera/renderer/texture.h"
#include "tessera/textures/image.h"
#include "tessera/textures/synthesis.h"
#include "tessera/textures/tile_directory.h"
#include "tessera/tiling/deterministic_coloring.h"
#include "tessera/tiling/lattice_hash.h"
#include "tessera/tiling/semi_stochastic_coloring.h"
#include "tessera/tiling/tile_texture.h"

namespace tessera::tools {
namespace {

struct FilteringOptions {
    std::string dir;
    std::string res = "480x270";
    int refSpp = 1024;
    int tiles = 200;
    std::string rho;    // semi-stochastic tiling (default: deterministic)
    uint64_t seed = 1;
    std::string output;
};

renderer::TextureImage ToLinear(const textures::Image& img) {
    renderer::TextureImage t;
    t.width = img.width;
    t.height = img.height;
    t.texels.resize(size_t(img.width) * size_t(img.height));
    for (size_t i = 0; i < t.texels.size(); ++i)
        t.texels[i] = glm::vec4(textures::SrgbToLinear(img.rgb[3 * i]),
                                textures::SrgbToLinear(img.rgb[3 * i + 1]),
                                textures::SrgbToLinear(img.rgb[3 * i + 2]), 1.0f);
    return t;
}

void RunFiltering(const FilteringOptions& o) {
    textures::TileDirectory d;
    std::string why;
    if (!textures::ReadTileDirectory(o.dir, &d, &why)) throw CommandError(why);
    if (d.info.layout != "packing" || d.info.set == "compact")
        throw CommandError(o.dir + ": needs a complete or pruned set in a packing layout");
    if (d.info.set == "pruned" && o.rho.empty())
        throw CommandError("--rho: a pruned set needs a semi-stochastic tiling (a rho image)");
    const auto [w, h] = ParseIntPair(o.res, 'x', "--res", 8, 4096);
    if (o.refSpp < 1 || o.refSpp > 65536)
        throw CommandError("--ref-spp " + std::to_string(o.refSpp) + ": must be in [1, 65536]");
    if (o.tiles < 2) throw CommandError("--tiles: must be >= 2");
    for (const char* k : {"-reference.png", "-packing.png", "-separate.png"})
        CheckWritable(o.output + k, "-o");
    const int c = d.info.colors, X = o.tiles;
    tiling::TileTextureMap map;
    if (o.rho.empty()) {
        tiling::DeterministicColoring hc;
        if (!tiling::DeterministicColoring::Create(c, X, X, &hc, &why)) throw CommandError(why);
        if (!tiling::TileTextureMap::ForColorFunction(d.info.grid, hc, X, X, &map, &why))
            throw CommandError(why);
    } else {
        // Semi-stochastic over the rho (any packing the tiling's tiles are in: pruned too).
        textures::Image rhoImage;
        if (!textures::ReadImageFile(o.rho, &rhoImage, &why))
            throw CommandError("--rho " + o.rho + ": " + why);
        tiling::SemiStochasticColoring hs;
        if (!tiling::SemiStochasticColoring::FromGrid(textures::RhoFromImage(rhoImage, c), X, X,
                                                      o.seed, &hs, &why) ||
            !tiling::TileTextureMap::ForBoundedColorFunction(d.info.grid, hs, X, X, &map, &why))
            throw CommandError("--rho " + o.rho + ": " + why);
    }
    const renderer::TextureImage packingTex = ToLinear(d.texture);
    const renderer::MipMap packingMip(packingTex);
    std::vector<renderer::TextureImage> tileTex(d.tiles.size());
    std::vector<renderer::MipMap> tileMip(d.tiles.size());
    for (size_t i = 0; i < d.tiles.size(); ++i) {
        if (d.tiles[i].Empty()) continue;
        tileTex[i] = ToLinear(d.tiles[i]);
        tileTex[i].wrapS = tileTex[i].wrapT = renderer::TextureImage::Wrap::ClampToEdge;
    }
    for (size_t i = 0; i < d.tiles.size(); ++i)
        if (!d.tiles[i].Empty()) tileMip[i] = renderer::MipMap(tileTex[i]);

    // Camera at (0, 1, 0) (plane y = 0), looking along -z, tilted down by 4 degrees, vertical
    // field of view 30 degrees. The plane's (x, z) maps to tiling coordinates
    // t = x / X + 0.5, s = -z / X (glTF-like, v down the image = towards the camera).
    const double fov = 30.0 * M_PI / 180.0, tilt = 4.0 * M_PI / 180.0;
    const double th = std::tan(0.5 * fov), aspect = double(w) / h;
    auto hitUv = [&](double px, double py, glm::dvec2* uv) {
        const double sx = (2.0 * px / w - 1.0) * th * aspect, sy = (1.0 - 2.0 * py / h) * th;
        // Direction (sx, sy, -1) rotated down by tilt about x.
        const double dy = sy * std::cos(tilt) - std::sin(tilt);
        const double dz = -sy * std::sin(tilt) - std::cos(tilt);
        if (!(dy < -1e-9)) return false;
        const double t = -1.0 / dy;
        *uv = glm::dvec2((sx * t) / X + 0.5, -(dz * t) / X);
        return true;
    };
    auto wrap01 = [](double v) { return v - std::floor(v); };
    // Level-0 bilinear through the tiling (the reference's lookup).
    auto reference = [&](glm::dvec2 uv) {
        const tiling::TileTextureCoord tc =
            map.Lookup(wrap01(uv.x), wrap01(uv.y), tiling::TexCoordAxis::YDown);
        return glm::vec3(renderer::SampleTexture(packingTex, glm::vec2(float(tc.u), float(tc.v))));
    };
    std::vector<glm::vec3> ref(size_t(w) * size_t(h), glm::vec3(0.0f)), pk = ref, sep = ref;
    std::vector<float> distance(size_t(w) * size_t(h), -1.0f);
    const int n = int(std::lround(std::sqrt(double(o.refSpp))));
    ProgressLine progress("texture filtering");
    std::atomic<int> rowsDone{0};
    tbb::parallel_for(0, h, [&](int y) {
        for (int x = 0; x < w; ++x) {
            const size_t i = size_t(y) * size_t(w) + size_t(x);
            glm::dvec2 uv, ux, uy;
            if (!hitUv(x + 0.5, y + 0.5, &uv) || !hitUv(x + 1.5, y + 0.5, &ux) ||
                !hitUv(x + 0.5, y + 1.5, &uy))
                continue;
            distance[i] = float(glm::length(uv - glm::dvec2(0.5, 0.0)) * X);
            // Reference: n x n stratified (jittered by a fixed hash) samples in the pixel.
            glm::dvec3 sum(0.0);
            int count = 0;
            for (int a = 0; a < n; ++a)
                for (int b = 0; b < n; ++b) {
                    const uint64_t r = tiling::LatticeHash(uint64_t(i), uint64_t(a * n + b), 77);
                    const double jx = (a + tiling::ToUnitDouble(r)) / n;
                    const double jy = (b + tiling::ToUnitDouble(tiling::MixBits(r))) / n;
                    glm::dvec2 s;
                    if (!hitUv(x + jx, y + jy, &s)) continue;
                    sum += glm::dvec3(reference(s));
                    ++count;
                }
            ref[i] = glm::vec3(count ? sum / double(count) : glm::dvec3(0.0));
            const glm::dvec2 dx = ux - uv, dy = uy - uv;
            const tiling::TileTextureCoord tc =
                map.Lookup(wrap01(uv.x), wrap01(uv.y), tiling::TexCoordAxis::YDown);
            renderer::TextureFootprint fp;
            fp.duvdx = glm::vec2(float(dx.x * tc.scaleU), float(dx.y * tc.scaleV));
            fp.duvdy = glm::vec2(float(dy.x * tc.scaleU), float(dy.y * tc.scaleV));
            pk[i] = glm::vec3(packingMip.Filter(glm::vec2(float(tc.u), float(tc.v)), fp));
            // Separate tiles: the tile's own pyramid, its own UV square.
            const double ft = wrap01(uv.x) * X, fs = wrap01(uv.y) * X;
            const glm::vec2 tuv(float(ft - std::floor(ft)), float(fs - std::floor(fs)));
            renderer::TextureFootprint ft2;
            ft2.duvdx = glm::vec2(float(dx.x * X), float(dx.y * X));
            ft2.duvdy = glm::vec2(float(dy.x * X), float(dy.y * X));
            sep[i] = glm::vec3(tileMip[size_t(tc.tile)].Filter(tuv, ft2));
        }
        progress.Update(double(++rowsDone) / h);
    });
    progress.Finish();
    // RMS by distance band (in tiles from the camera's foot point).
    const double bands[] = {0, 5, 20, 80, 1e30};
    std::printf("%-18s %10s %10s %10s\n", "distance (tiles)", "pixels", "packing", "separate");
    for (int b = -1; b < 4; ++b) {
        double e1 = 0, e2 = 0;
        long cnt = 0;
        for (size_t i = 0; i < ref.size(); ++i) {
            if (distance[i] < 0) continue;
            if (b >= 0 && !(distance[i] >= bands[b] && distance[i] < bands[b + 1])) continue;
            const glm::vec3 a = pk[i] - ref[i], s = sep[i] - ref[i];
            e1 += glm::dot(a, a) / 3.0;
            e2 += glm::dot(s, s) / 3.0;
            ++cnt;
        }
        char label[64];
        if (b < 0) std::snprintf(label, sizeof label, "all");
        else if (b == 3) std::snprintf(label, sizeof label, ">= %.0f", bands[b]);
        else std::snprintf(label, sizeof label, "%.0f - %.0f", bands[b], bands[b + 1]);
        std::printf("%-18s %10ld %10.5f %10.5f\n", label, cnt, cnt ? std::sqrt(e1 / cnt) : 0.0,
                    cnt ? std::sqrt(e2 / cnt) : 0.0);
    }
    std::printf("(RMS of linear RGB against a %d-sample box-filtered reference; tile %d texels, "
                "pyramid levels %d)\n", n * n, d.info.tileSize, packingMip.Levels());
    auto write = [&](const std::vector<glm::vec3>& px, const std::string& path) {
        textures::Image img(w, h);
        for (size_t i = 0; i < px.size(); ++i)
            for (int k = 0; k < 3; ++k) img.rgb[3 * i + size_t(k)] = textures::LinearToSrgb(px[i][k]);
        if (!textures::WriteImageFile(path, img, &why)) throw CommandError(path + ": " + why);
    };
    write(ref, o.output + "-reference.png");
    write(pk, o.output + "-packing.png");
    write(sep, o.output + "-separate.png");
}

}  // namespace

void AddTextureFilteringCommand(CLI::App& texture) {
    auto o = std::make_shared<FilteringOptions>();
    CLI::App* cmd = texture.add_subcommand(
        "filtering", "Grazing-view filtering experiment: packing texture vs separate tiles "
                     "against a supersampled reference");
    cmd->add_option("dir", o->dir, "Texture tile directory (complete or pruned set)")->required();
    cmd->add_option("--res", o->res, "Image size WIDTHxHEIGHT");
    cmd->add_option("--ref-spp", o->refSpp, "Reference samples per pixel (a square number)");
    cmd->add_option("--tiles", o->tiles, "Tiling size (tiles per side, one per unit)");
    cmd->add_option("--rho", o->rho,
                    "Semi-stochastic tiling of this colour probability image (pruned sets "
                    "need it; default: deterministic)");
    cmd->add_option("--seed", o->seed, "Semi-stochastic seed");
    cmd->add_option("-o,--output", o->output, "Output prefix for the three pictures")->required();
    cmd->callback([o] { RunFiltering(*o); });
}

}  // namespace tessera::tools
