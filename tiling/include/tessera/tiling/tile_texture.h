#pragma once
// Tile-based texture lookup (thesis 3.4 and the GLSL of A.1): texture coordinates (t, s) over a
// tiling of X x Y tiles are mapped into a packing texture of W x H tiles (packing.h) that
// holds every tile once:
//   1. (x, y) = (floor(t X), floor(s Y)), (u', v') = ({t X}, {s Y});
//   2. tile index i of tile (x, y): from a direct colour function's corners, or stored;
//   3. (x', y') = position of tile i in the packing;
//   4. (u, v) = ((x' + u') / W, (y' + v') / H).
// Derivatives: du/dt = X / W and dv/ds = Y / H (A.1 passes dFdx(coords) / tpsize to
// textureGrad, coords = (t X, s Y)), so a filtered lookup scales the incoming texture-
// coordinate derivatives by (scaleU, scaleV).
//
// A direct colour function produces every one of the C^4 corner combinations, so it needs a
// COMPLETE packing; a compact packing (2 C^3 tiles) goes with a stored scanline tiling
// (scanline_tiling.h) made from the packing's own tile set; a pruned packing
// (pruned_packing.h) with a bounded tiling checked tile by tile (ForBoundedColorFunction).
//
// Orientation. The thesis and the packing files have y up: packing row y = 0 is the BOTTOM
// row (the file lists rows top first, Packing::At(x, y) counts from the bottom) and tile
// (x, y) has its south corners at lattice row y. With TexCoordAxis::YUp (OpenGL, the
// thesis), s and v grow upwards and v = 0 is the packing texture's bottom edge. With
// TexCoordAxis::YDown (glTF, images: v = 0 is the top row of the image) both the incoming s and
// the outgoing v are measured downwards: the lookup works on 1 - s and returns 1 - v, so the
// packing texture is the image whose top pixel row shows the packing's first listed row. The
// derivative scales are the same in both conventions (both axes flip together).
// Coordinates outside [0, 1) repeat the tiling (tile x taken modulo X, y modulo Y); the
// tiling is not periodic, so the repeated copies meet at a visible seam like any tiled texture
// repeated beyond its extent.

#include <cstdint>
#include <string>
#include <vector>

#include "tessera/tiling/color_function.h"
#include "tessera/tiling/packing.h"
#include "tessera/tiling/scanline_tiling.h"
#include "tessera/tiling/tile_set.h"

namespace tessera::tiling {

enum class TexCoordAxis { YUp, YDown };

struct TileTextureCoord {
    double u = 0, v = 0;            // coordinates in the packing texture, [0, 1]
    double scaleU = 1, scaleV = 1;  // du/dt = X / W, dv/ds = Y / H
    int tileX = 0, tileY = 0;       // the tile of the tiling (y up)
    int32_t tile = 0;               // its index
    int packingX = 0, packingY = 0;  // where it sits in the packing (y up)
};

// The distinct tiles of a packing, as a tile set (for the scanline tiling of a compact one).
TileSet TileSetOfPacking(const Packing& packing);

class TileTextureMap {
  public:
    // Direct tiling: `colors`-colour function h over X x Y tiles with a complete packing.
    static bool ForColorFunction(const Packing& completePacking, ColorFunction h, int tilesX,
                                 int tilesY, TileTextureMap* out, std::string* error);
    // Stored tiling: every tile of `tiling` must be in the packing (e.g. a compact packing and
    // a ScanlineTiling of TileSetOfPacking(packing)).
    static bool ForStoredTiling(const Packing& packing, const ScanlineTiling& tiling,
                                TileTextureMap* out, std::string* error);

    // Any packing (a pruned one, duplicates allowed: the first copy in the bottom row first
    // is used) with a colour function that is checked on every tile of the X x Y tiling
    // (X Y <= kMaxCheckedTiles): e.g. a semi-stochastic tiling whose rho never lets the
    // pruned set's excluded pairs meet. Fails naming the first tile the packing lacks.
    static constexpr int64_t kMaxCheckedTiles = int64_t(1) << 26;
    static bool ForBoundedColorFunction(const Packing& packing, ColorFunction h, int tilesX,
                                        int tilesY, TileTextureMap* out, std::string* error);

    TileTextureCoord Lookup(double t, double s, TexCoordAxis axis = TexCoordAxis::YUp) const;

    int tilesX() const { return tilesX_; }
    int tilesY() const { return tilesY_; }
    int32_t TileAt(int x, int y) const;  // tile index of tile (x, y), y up

  private:
    bool SetPacking(const Packing& packing, bool allowDuplicates, std::string* error);

    int colors_ = 0, tilesX_ = 0, tilesY_ = 0;
    int packingW_ = 0, packingH_ = 0;
    std::vector<int32_t> position_;  // tile index -> py * W + px (y up), -1 if absent
    ColorFunction h_;
    std::vector<int32_t> storedTiles_;  // a copy, so the map owns what it reads
};

}  // namespace tessera::tiling
