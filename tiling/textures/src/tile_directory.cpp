#include "tessera/textures/tile_directory.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tessera/textures/packing_texture.h"
#include "tessera/tiling/pruned_packing.h"

namespace tessera::textures {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

bool WriteTextAtomically(const std::string& path, const std::string& text, std::string* error) {
    const fs::path p(path);
    const std::string tmp = (p.parent_path() / (".tmp-" + p.filename().string())).string();
    {
        std::ofstream f(tmp, std::ios::binary);
        f << text;
        if (!f.good()) {
            if (error) *error = path + ": cannot write";
            std::remove(tmp.c_str());
            return false;
        }
    }
    std::error_code ec;
    fs::rename(tmp, path, ec);
    if (ec) {
        if (error) *error = path + ": cannot write: " + ec.message();
        std::remove(tmp.c_str());
        return false;
    }
    return true;
}

uint8_t SourceFromGrey(float v) { return uint8_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 4.0f)); }

}  // namespace

bool WriteTileDirectory(const std::string& dir, const TileDirectoryInfo& info,
                        const TextureTileSet& tiles, std::string* error) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) {
        if (error) *error = dir + ": cannot create the directory: " + ec.message();
        return false;
    }
    Image texture, sources;
    std::string why;
    if (!AssembleLayoutTexture(tiles, info.grid, &texture, &why) ||
        !AssembleSourceTexture(tiles, info.grid, &sources, &why)) {
        if (error) *error = dir + ": " + why;
        return false;
    }
    const std::string d = (fs::path(dir) / "").string();
    for (const auto& [name, img] : {std::pair<std::string, const Image*>{"tiles.png", &texture},
                                    {"tiles.exr", &texture},
                                    {"sources.png", &sources}})
        if (!WriteImageFile(d + name, *img, &why)) {
            if (error) *error = d + name + ": " + why;
            return false;
        }
    if (info.layout == "packing") {
        std::string comment = " Layout of the texture tile set in tiles.png";
        if (!info.packingSource.empty()) comment += "\n From: " + info.packingSource;
        if (!WriteTextAtomically(d + "packing.txt", tiling::FormatPacking(info.grid, comment),
                                 error))
            return false;
    }
    json j;
    j["format"] = "tessera-texture-tiles";
    j["version"] = 1;
    j["colors"] = info.colors;
    j["set"] = info.set;
    if (!info.excludedPairs.empty()) {
        json pairs = json::array();
        for (const auto& p : info.excludedPairs) pairs.push_back({p.a, p.b});
        j["excludedPairs"] = pairs;
    }
    j["tileSize"] = info.tileSize;
    j["seed"] = info.seed;
    j["merge"] = info.merge;
    j["layout"] = info.layout;
    if (info.layout == "packing") j["packing"] = "packing.txt";
    else j["grid"] = info.grid.rows;
    if (!info.packingSource.empty()) j["packingSource"] = info.packingSource;
    j["width"] = info.grid.width;
    j["height"] = info.grid.height;
    j["tiles"] = tiles.tiles.size();
    j["texture"] = "tiles.png";
    j["textureExr"] = "tiles.exr";
    j["sources"] = "sources.png";
    j["exemplars"] = info.exemplars;
    json patches = json::array();
    for (const TexturePatch& p : info.cornerPatches)
        patches.push_back({{"exemplar", p.exemplar}, {"x", p.x}, {"y", p.y}});
    j["cornerPatches"] = patches;
    return WriteTextAtomically(d + "tiles.json", j.dump(2) + "\n", error);
}

bool ReadTileDirectory(const std::string& dir, TileDirectory* out, std::string* error) {
    const std::string d = (fs::path(dir) / "").string();
    const std::string jsonPath = d + "tiles.json";
    auto fail = [&](const std::string& file, const std::string& what) {
        if (error) *error = file + ": " + what;
        return false;
    };
    std::ifstream f(jsonPath, std::ios::binary);
    if (!f) return fail(jsonPath, "cannot read (not a texture tile directory?)");
    std::stringstream ss;
    ss << f.rdbuf();
    json j = json::parse(ss.str(), nullptr, false);
    if (j.is_discarded() || !j.is_object()) return fail(jsonPath, "not valid JSON");
    TileDirectory r;
    r.dir = dir;
    TileDirectoryInfo& info = r.info;
    try {
        if (j.value("format", "") != "tessera-texture-tiles")
            return fail(jsonPath, "format is not \"tessera-texture-tiles\"");
        if (j.value("version", 0) != 1) return fail(jsonPath, "unsupported version");
        info.colors = j.at("colors").get<int>();
        info.set = j.at("set").get<std::string>();
        info.tileSize = j.at("tileSize").get<int>();
        info.seed = j.value("seed", uint64_t(0));
        info.merge = j.value("merge", std::string("cut"));
        info.layout = j.at("layout").get<std::string>();
        info.packingSource = j.value("packingSource", std::string());
        if (j.contains("exemplars")) info.exemplars = j.at("exemplars").get<std::vector<std::string>>();
        if (j.contains("excludedPairs"))
            for (const auto& p : j.at("excludedPairs"))
                info.excludedPairs.push_back({p.at(0).get<int>(), p.at(1).get<int>()});
        if (j.contains("cornerPatches"))
            for (const auto& p : j.at("cornerPatches"))
                info.cornerPatches.push_back(
                    {p.at("exemplar").get<int>(), p.at("x").get<int>(), p.at("y").get<int>()});
    } catch (const std::exception& e) {
        return fail(jsonPath, std::string("bad value: ") + e.what());
    }
    std::string why;
    if (!tiling::CheckColorCount(info.colors, &why)) return fail(jsonPath, why);
    if (info.tileSize < 4 || info.tileSize > 4096) return fail(jsonPath, "tileSize out of range");
    if (info.set != "complete" && info.set != "compact" && info.set != "pruned")
        return fail(jsonPath, "set must be complete, compact or pruned");
    if (info.layout != "packing" && info.layout != "atlas")
        return fail(jsonPath, "layout must be packing or atlas");
    const std::string packingPath =
        info.layout == "packing" ? d + j.value("packing", std::string("packing.txt")) : jsonPath;
    if (info.layout == "packing") {
        if (!tiling::ReadPacking(packingPath, &info.grid, &why)) return fail(packingPath, why);
    } else {
        try {
            info.grid.colors = info.colors;
            info.grid.width = j.at("width").get<int>();
            info.grid.height = j.at("height").get<int>();
            info.grid.rows = j.at("grid").get<std::vector<int32_t>>();
        } catch (const std::exception& e) {
            return fail(jsonPath, std::string("bad atlas grid: ") + e.what());
        }
        if (info.grid.width < 1 || info.grid.height < 1 || info.grid.width > 65536 ||
            info.grid.height > 65536 ||
            info.grid.rows.size() != size_t(info.grid.width) * size_t(info.grid.height))
            return fail(jsonPath, "atlas grid size does not match width x height");
    }
    if (info.grid.colors != info.colors)
        return fail(packingPath, "has " + std::to_string(info.grid.colors) +
                                     " colours, tiles.json says " + std::to_string(info.colors));
    const bool prunedPacking = info.layout == "packing" && info.set == "pruned";
    if (prunedPacking) {
        // Duplicates allowed; the distinct tiles must be the pruned set of tiles.json's pairs.
        tiling::PrunedPackingInfo pi;
        if (!tiling::ValidatePrunedPacking(info.grid, &pi, &why)) return fail(packingPath, why);
        tiling::TileSet expected;
        if (info.excludedPairs.empty() ||
            !tiling::PrunedTileSet(info.colors, info.excludedPairs, &expected, &why) ||
            expected.tiles != pi.set.tiles)
            return fail(packingPath, "does not hold the pruned set of tiles.json's excludedPairs");
    } else if (info.layout == "packing") {
        tiling::PackingKind kind;
        if (!tiling::ValidatePacking(info.grid, &kind, &why)) return fail(packingPath, why);
        if (info.set != tiling::PackingKindName(kind))
            return fail(packingPath, std::string("is a ") + tiling::PackingKindName(kind) +
                                         " packing, tiles.json says " + info.set);
    }
    for (int32_t t : info.grid.rows) {
        if (t < -1 || t >= tiling::CompleteTileCount(info.colors))
            return fail(packingPath, "tile index " + std::to_string(t) + " out of range");
        if (t >= 0) r.tileSet.tiles.push_back(t);
    }
    r.tileSet.colors = info.colors;
    std::sort(r.tileSet.tiles.begin(), r.tileSet.tiles.end());
    if (prunedPacking)
        r.tileSet.tiles.erase(std::unique(r.tileSet.tiles.begin(), r.tileSet.tiles.end()),
                              r.tileSet.tiles.end());
    else if (std::adjacent_find(r.tileSet.tiles.begin(), r.tileSet.tiles.end()) != r.tileSet.tiles.end())
        return fail(packingPath, "holds a tile twice");
    const std::string texPath = d + j.value("texture", std::string("tiles.png"));
    if (!ReadImageFile(texPath, &r.texture, &why)) return fail(texPath, why);
    if (!ExtractTiles(r.texture, info.grid, info.tileSize, &r.tiles, &why))
        return fail(texPath, why);
    const std::string srcPath = d + j.value("sources", std::string("sources.png"));
    r.sources.assign(r.tiles.size(), {});
    if (fs::exists(srcPath)) {
        Image src;
        std::vector<Image> srcTiles;
        if (!ReadImageFile(srcPath, &src, &why) ||
            !ExtractTiles(src, info.grid, info.tileSize, &srcTiles, &why))
            return fail(srcPath, why);
        for (size_t i = 0; i < srcTiles.size(); ++i) {
            if (srcTiles[i].Empty()) continue;
            std::vector<uint8_t>& s = r.sources[i];
            s.resize(size_t(info.tileSize) * size_t(info.tileSize));
            for (size_t k = 0; k < s.size(); ++k) s[k] = SourceFromGrey(srcTiles[i].rgb[3 * k]);
        }
    }
    *out = std::move(r);
    return true;
}

}  // namespace tessera::textures
