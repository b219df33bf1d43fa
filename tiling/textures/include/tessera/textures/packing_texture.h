#pragma once
// Packing textures: every texture tile of a set once in one image, laid out by a grid of tile
// indices (a tiling::Packing, rows listed top first like the image).
//
//  - layout "packing": a shipped packing (data/packings/) for complete or compact sets, a
//    pruned packing found by SAT for pruned sets (tiling/pruned_packing.h; a few tiles twice).
//    Neighbours in the packing match toroidally, so a filtered lookup that reaches over a
//    tile's border (bilinear, and MIP levels above 0) finds the content that a real neighbour
//    in the tiling would show around the shared corners and edges.
//  - layout "atlas": pruned sets, kept for comparison (`texture build --layout atlas`): the
//    tiles in index order on a near-square grid, unused cells black. Neighbours do not match,
//    so lookups must be clamped to the tile (the filtering experiment's "separate" tiles);
//    that costs blur-free borders at coarse MIP levels, where a tile shrinks to a few texels.
//
// The packing texture's image has the packing's first listed row at the top, tile images
// upright (their row 0 is the tile's north side): the orientation of tile_texture.h's
// TexCoordAxis::YDown.

#include <cstdint>
#include <string>
#include <vector>

#include "tessera/textures/image.h"
#include "tessera/textures/tile_construction.h"
#include "tessera/tiling/packing.h"

namespace tessera::textures {

// A near-square W x H grid (W >= H, W H >= tile count, H = floor(sqrt(n)) or so) holding
// the set's tiles in index order, rows top first; cells past the end hold -1.
tiling::Packing AtlasGrid(const tiling::TileSet& set);

// The image of the grid: cell (x, r) (r = listed row) shows tile grid.rows[r W + x]; cells
// with -1 are black. Fails if a tile of the grid is missing from `tiles`.
bool AssembleLayoutTexture(const TextureTileSet& tiles, const tiling::Packing& grid,
                           Image* out, std::string* error);
// The same for the per-pixel sources (PixelSource as grey levels 0..4 / 4), for pictures
// and for the seam measures of a synthesis read back from disk.
bool AssembleSourceTexture(const TextureTileSet& tiles, const tiling::Packing& grid,
                           Image* out, std::string* error);

// Tile images cut back out of a layout texture: result[index] for every tile of the grid
// (empty images elsewhere), a vector of C^4 entries.
bool ExtractTiles(const Image& texture, const tiling::Packing& grid, int tileSize,
                  std::vector<Image>* tiles, std::string* error);

}  // namespace tessera::textures
