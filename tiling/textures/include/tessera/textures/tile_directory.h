#pragma once
// A built texture tile set on disk (`tessera texture build -o dir/`):
//   dir/tiles.json    the description (below)
//   dir/tiles.png     the packing texture, 8-bit sRGB (what glTF scenes reference)
//   dir/tiles.exr     the same, linear half float
//   dir/sources.png   per pixel where it came from (corner patch NW/SW/SE/NE = 0, 64, 128,
//                     191 grey, cover patch 255), same layout: the cuts, for pictures and
//                     seam measures
//   dir/packing.txt   layout "packing": the packing (packing.h file format) that lays out
//                     tiles.png (pruned sets: a pruned packing, pruned_packing.h, whose
//                     duplicate tiles are identical copies); layout "atlas" (pruned sets, for
//                     comparison) has its grid in tiles.json instead ("grid": W x H tile
//                     indices, top row first, -1 = empty cell)
// tiles.json:
//   { "format": "tessera-texture-tiles", "version": 1, "colors": C,
//     "set": "complete" | "compact" | "pruned", "excludedPairs": [[a, b], ...] (pruned),
//     "tileSize": T, "seed": S, "merge": "cut" | "blend",
//     "layout": "packing" | "atlas", "packing": "packing.txt" | "grid": [...],
//     "packingSource": "<file>",
//     "width": W, "height": H (grid, tiles), "texture": "tiles.png", "textureExr": "tiles.exr",
//     "sources": "sources.png", "exemplars": ["<file>", ...],
//     "cornerPatches": [{"exemplar": e, "x": x, "y": y}, ...] (per colour) }

#include <cstdint>
#include <string>
#include <vector>

#include "tessera/textures/image.h"
#include "tessera/textures/tile_construction.h"
#include "tessera/tiling/packing.h"
#include "tessera/tiling/tile_set.h"

namespace tessera::textures {

struct TileDirectoryInfo {
    int colors = 0, tileSize = 0;
    std::string set = "complete";  // complete | compact | pruned
    std::vector<tiling::ColorPair> excludedPairs;
    uint64_t seed = 0;
    std::string merge = "cut";
    std::string layout = "packing";  // packing | atlas
    std::string packingSource;       // where the packing came from (informative)
    std::vector<std::string> exemplars;
    std::vector<TexturePatch> cornerPatches;
    tiling::Packing grid;
};

// Writes the files above into `dir` (created if missing); each file is written to a
// temporary name and renamed. Returns false with a message naming the file.
bool WriteTileDirectory(const std::string& dir, const TileDirectoryInfo& info,
                        const TextureTileSet& tiles, std::string* error);

struct TileDirectory {
    TileDirectoryInfo info;
    std::string dir;
    Image texture;                             // tiles.png
    std::vector<Image> tiles;                  // per tile index (C^4; empty if not in the set)
    std::vector<std::vector<uint8_t>> sources; // per tile index, T x T PixelSource (or empty)
    tiling::TileSet tileSet;                   // the tiles present
};

// Reads and checks a directory (description, packing grid, texture size, tile set).
// Messages name the file: "<dir>/tiles.json: ...".
bool ReadTileDirectory(const std::string& dir, TileDirectory* out, std::string* error);

}  // namespace tessera::textures
