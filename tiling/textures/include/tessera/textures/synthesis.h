#pragma once
// Synthesis previews (what thesis Figures 3.4-3.6 show): an X x Y tiling of a texture tile set
// pasted into one image, at MIP level 0 (tile (x, y), y up, lands at image block
// (x, Y - 1 - y): the image is the tiling seen with glTF's v = 0 at the top, the orientation of
// tile_texture.h's TexCoordAxis::YDown).

#include <cstdint>
#include <string>
#include <vector>

#include "tessera/textures/image.h"
#include "tessera/textures/tile_directory.h"
#include "tessera/tiling/semi_stochastic_coloring.h"

namespace tessera::textures {

// How tiles are arranged.
enum class TilingMethod {
    Deterministic,   // Halton colour function (complete sets)
    Stochastic,      // hash colour function (complete sets); scanline tiling (compact, pruned)
    SemiStochastic,  // rho-driven colour function (complete sets, or pruned ones it fits)
    Unmatched,       // tiles at random, corners ignored (the seam measure's worst case)
};
bool ParseTilingMethod(const std::string& name, TilingMethod* out, std::string* error);
const char* TilingMethodName(TilingMethod method);

// A colour probability grid from an image's luma (tiling::ColorRampGrid).
tiling::ColorProbabilityGrid RhoFromImage(const Image& image, int colors);

// Tile indices of an X x Y tiling (row-major, row 0 = bottom), each one a tile of `set`.
// Fails with a message when the method cannot tile the set (deterministic on a compact set,
// a rho whose colour pairs the pruned set excludes, no rho for semi-stochastic).
bool MakeTileGrid(const tiling::TileSet& set, TilingMethod method, int tilesX, int tilesY,
                  uint64_t seed, const tiling::ColorProbabilityGrid* rho,
                  std::vector<int32_t>* grid, std::string* error);

// Tiles (x0 .. x0 + wx - 1, y0 .. y0 + wy - 1) of an X x Y tiling (a window far out in a large
// tiling, as the thesis's figures are cut-outs of much larger tilings): direct colour
// functions (deterministic, stochastic) on complete sets; otherwise the window must be the
// whole tiling (MakeTileGrid).
bool MakeTileWindow(const tiling::TileSet& set, TilingMethod method, int64_t tilingX,
                    int64_t tilingY, int64_t x0, int64_t y0, int wx, int wy, uint64_t seed,
                    const tiling::ColorProbabilityGrid* rho, std::vector<int32_t>* grid,
                    std::string* error);

// The thesis's local-repetition measure NI (2.4 "Evaluation", tiling/local_repetition.h) of
// a tile grid: the mean number of identically coloured 8-neighbours of its lattice points.
double LatticeIdenticalNeighbors(const std::vector<int32_t>& grid, int tilesX, int tilesY,
                                 int colors);

// Pastes the tiles (per tile index, tileSize x tileSize) of the grid into one image.
Image SynthesizeImage(const std::vector<Image>& tiles, int tileSize, int tilesX, int tilesY,
                      const std::vector<int32_t>& grid);
// The same for the per-pixel sources (PixelSource), one byte per pixel.
std::vector<uint8_t> SynthesizeSources(const std::vector<std::vector<uint8_t>>& sources,
                                       int tileSize, int tilesX, int tilesY,
                                       const std::vector<int32_t>& grid);

}  // namespace tessera::textures
