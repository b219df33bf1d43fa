#include "corner_tiling_extension.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "tessera/renderer/texture.h"
#include "tessera/tiling/deterministic_coloring.h"
#include "tessera/tiling/pruned_packing.h"
#include "tessera/tiling/scanline_tiling.h"
#include "tessera/tiling/semi_stochastic_coloring.h"
#include "tessera/tiling/stochastic_coloring.h"

namespace tessera::renderer {

namespace {

bool Fail(std::string* error, const std::string& what) {
    if (error) *error = what;
    return false;
}

bool ResolveFile(const std::string& uri, const std::string& baseDir, bool allowFiles,
                 const char* key, std::string* path, std::string* error) {
    if (!allowFiles) return Fail(error, std::string(key) + " '" + uri.substr(0, 80) +
                                            "': no file access for this scene");
    if (uri.empty() || uri.rfind("data:", 0) == 0)
        return Fail(error, std::string(key) + " must be a file name relative to the glTF file");
    namespace fs = std::filesystem;
    const fs::path p = fs::path(baseDir) / uri;
    std::error_code ec;
    if (!fs::is_regular_file(p, ec))
        return Fail(error, std::string(key) + " '" + uri.substr(0, 120) + "': no such file");
    *path = p.string();
    return true;
}

bool StringMember(const tinygltf::Value& v, const char* key, std::string* out, std::string* error) {
    if (!v.Has(key)) return true;
    const tinygltf::Value& s = v.Get(key);
    if (!s.IsString()) return Fail(error, std::string(key) + " must be a string");
    *out = s.Get<std::string>();
    return true;
}

bool IntMember(const tinygltf::Value& v, const char* key, int64_t lo, int64_t hi, int64_t* out,
               std::string* error) {
    if (!v.Has(key)) return true;
    const tinygltf::Value& n = v.Get(key);
    const double d = n.IsNumber() ? n.GetNumberAsDouble() : -1e300;
    if (!n.IsNumber() || d != std::floor(d) || d < double(lo) || d > double(hi))
        return Fail(error, std::string(key) + " must be an integer in [" + std::to_string(lo) +
                               ", " + std::to_string(hi) + "]");
    *out = int64_t(d);
    return true;
}

}  // namespace

bool ParseCornerTilingExtension(const tinygltf::Value& ext, const std::string& baseDir,
                                bool allowFiles,
                                std::shared_ptr<const tiling::TileTextureMap>* out,
                                std::string* error) {
    if (!ext.IsObject()) return Fail(error, "must be an object");
    for (const std::string& key : ext.Keys())
        if (key != "packing" && key != "tiles" && key != "method" && key != "seed" &&
            key != "rho" && key != "colors" && key != "set" && key != "extras")
            return Fail(error, "unknown member '" + key.substr(0, 40) + "'");
    std::string packingUri, method = "deterministic", set, rhoUri;
    if (!ext.Has("packing")) return Fail(error, "packing (a packing file) is required");
    if (!StringMember(ext, "packing", &packingUri, error) ||
        !StringMember(ext, "method", &method, error) || !StringMember(ext, "set", &set, error) ||
        !StringMember(ext, "rho", &rhoUri, error))
        return false;
    if (!ext.Has("tiles")) return Fail(error, "tiles [X, Y] is required");
    const tinygltf::Value& tiles = ext.Get("tiles");
    int64_t size[2] = {0, 0};
    bool ok = tiles.IsArray() && tiles.ArrayLen() == 2;
    for (int k = 0; ok && k < 2; ++k) {
        const tinygltf::Value& v = tiles.Get(k);
        const double d = v.IsNumber() ? v.GetNumberAsDouble() : 0;
        ok = v.IsNumber() && d == std::floor(d) && d >= 1 && d <= 2147483647.0;
        size[k] = int64_t(d);
    }
    if (!ok) return Fail(error, "tiles must be [X, Y] with integers in [1, 2^31 - 1]");
    int64_t seed = 0, colors = -1;
    if (!IntMember(ext, "seed", 0, int64_t(1) << 53, &seed, error) ||
        !IntMember(ext, "colors", 2, tiling::kMaxColors, &colors, error))
        return false;

    std::string path;
    if (!ResolveFile(packingUri, baseDir, allowFiles, "packing", &path, error)) return false;
    tiling::Packing packing;
    tiling::PackingKind kind = tiling::PackingKind::Complete;
    std::string why;
    if (!tiling::ReadPacking(path, &packing, &why)) return Fail(error, "packing: " + why);
    // A complete or compact packing (each tile once), else a pruned one (pruned_packing.h).
    bool pruned = false;
    if (!tiling::ValidatePacking(packing, &kind, &why)) {
        tiling::PrunedPackingInfo info;
        std::string prunedWhy;
        if (!tiling::ValidatePrunedPacking(packing, &info, &prunedWhy) ||
            info.excludedPairs.empty())
            return Fail(error, "packing: " + why);
        pruned = true;
    }
    const std::string kindName = pruned ? "pruned" : tiling::PackingKindName(kind);
    if (colors >= 0 && colors != packing.colors)
        return Fail(error, "colors " + std::to_string(colors) + " but the packing has " +
                               std::to_string(packing.colors));
    if (!set.empty() && set != kindName)
        return Fail(error, "set '" + set.substr(0, 20) + "' but the packing is " + kindName);
    const int c = packing.colors;
    const int tx = int(size[0]), ty = int(size[1]);
    auto map = std::make_shared<tiling::TileTextureMap>();
    if (pruned && method != "semistochastic")
        return Fail(error, "method '" + method.substr(0, 20) +
                               "' needs a complete packing; a pruned one takes semistochastic");
    if (!pruned && kind == tiling::PackingKind::Compact) {
        if (method != "stochastic")
            return Fail(error, "method '" + method.substr(0, 20) +
                                   "' needs a complete packing; a compact one takes stochastic");
        if (size[0] * size[1] > (int64_t(1) << 24))
            return Fail(error, "tiles: a compact set's stored tiling is limited to 2^24 tiles");
        tiling::ScanlineTiling s;
        if (!tiling::ScanlineTiling::Generate(tiling::TileSetOfPacking(packing), tx, ty,
                                              uint64_t(seed), &s, &why) ||
            !tiling::TileTextureMap::ForStoredTiling(packing, s, map.get(), &why))
            return Fail(error, why);
    } else if (method == "deterministic") {
        tiling::DeterministicColoring h;
        if (!tiling::DeterministicColoring::Create(c, size[0], size[1], &h, &why))
            return Fail(error, "tiles: " + why);
        if (!tiling::TileTextureMap::ForColorFunction(packing, h, tx, ty, map.get(), &why))
            return Fail(error, why);
    } else if (method == "stochastic") {
        if (!tiling::TileTextureMap::ForColorFunction(
                packing, tiling::StochasticColoring(c, uint64_t(seed)), tx, ty, map.get(), &why))
            return Fail(error, why);
    } else if (method == "semistochastic") {
        if (rhoUri.empty()) return Fail(error, "method semistochastic needs rho (a grey image)");
        std::string rhoPath;
        if (!ResolveFile(rhoUri, baseDir, allowFiles, "rho", &rhoPath, error)) return false;
        std::ifstream f(rhoPath, std::ios::binary);
        std::stringstream ss;
        ss << f.rdbuf();
        const std::string bytes = ss.str();
        TextureImage image;
        if (!DecodeTextureImage(reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size(),
                                rhoPath, false, size_t(1) << 24, &image, &why))
            return Fail(error, "rho '" + rhoUri.substr(0, 80) + "': " + why);
        std::vector<float> grey(image.texels.size());
        for (size_t i = 0; i < grey.size(); ++i)
            grey[i] = 0.2126f * image.texels[i].r + 0.7152f * image.texels[i].g +
                      0.0722f * image.texels[i].b;
        tiling::SemiStochasticColoring h;
        if (!tiling::SemiStochasticColoring::FromGrid(
                tiling::ColorRampGrid(grey.data(), image.width, image.height, c), size[0],
                size[1], uint64_t(seed), &h, &why))
            return Fail(error, "rho: " + why);
        // On a pruned packing every tile of the tiling is checked against the packing: the
        // rho must never let the excluded pairs meet on this X x Y tiling.
        if (pruned ? !tiling::TileTextureMap::ForBoundedColorFunction(packing, h, tx, ty,
                                                                       map.get(), &why)
                   : !tiling::TileTextureMap::ForColorFunction(packing, h, tx, ty, map.get(),
                                                               &why))
            return Fail(error, (pruned ? "rho: " : "") + why);
    } else {
        return Fail(error, "method '" + method.substr(0, 20) +
                               "' is not deterministic, stochastic or semistochastic");
    }
    *out = std::move(map);
    return true;
}

}  // namespace tessera::renderer
