#pragma once
// Packings of pruned tile sets (tile_set.h; thesis 2.4 "Pruned Tile Sets"). The thesis packs
// complete and compact sets only (3.3). A pruned set's tile count M_k is often prime or
// near-prime (M_1 = 31 for C = 3, 146 = 2 x 73 for C = 4), and on a torus of height 2 a tile
// (a, b, a, b) would meet itself, so an arrangement holding every tile exactly once often
// does not exist. A pruned packing is therefore a W x H arrangement that matches toroidally
// like any packing, whose tiles all belong to the set, and that holds every tile of the set at
// least once: W H - M duplicates (as few as the search finds; tools/pruned_packing_sat.h).
// Its neighbours match, so a filtered lookup reaching over a tile's border finds the corner
// and edge content that any neighbour in a tiling shows, as in a complete packing.
//
// Same file format as packing.h (the set is the distinct tiles of the file).

#include <cstdint>
#include <string>
#include <vector>

#include "tessera/tiling/packing.h"
#include "tessera/tiling/tile_set.h"

namespace tessera::tiling {

// Colour pairs (a < b) that no tile of `set` carries (TileHasPair).
std::vector<ColorPair> PairsAbsentFrom(const TileSet& set);

struct PrunedPackingInfo {
    TileSet set;                          // the distinct tiles
    std::vector<ColorPair> excludedPairs; // PairsAbsentFrom(set)
    int64_t duplicates = 0;               // W H - set size
};

// Checks a packing as a pruned packing: indices in range, toroidal corner matching, and the
// distinct tiles are exactly the pruned set of the pairs none of them carries (so every tile
// of that set is present). Duplicates are allowed. A complete packing passes (no pairs).
bool ValidatePrunedPacking(const Packing& packing, PrunedPackingInfo* info, std::string* error);

// Shapes W x H (W >= H >= 2, W <= maxAspect H) with W H >= tileCount, by increasing area
// W H, then increasing W - H; at most `count` of them. The candidates a pruned-packing search
// tries in turn.
std::vector<std::pair<int, int>> PrunedPackingShapes(int64_t tileCount, double maxAspect,
                                                     int count);

}  // namespace tessera::tiling
