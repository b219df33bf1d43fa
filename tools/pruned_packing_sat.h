#pragma once
// Pruned packings (tiling/pruned_packing.h) by SAT (CaDiCaL, kept in the tool like
// packing_sat.h). Variables: one-hot vertex colours of the W x H torus lattice; no face may
// carry an excluded colour pair on any two of its corners (that is exactly "the face's tile
// is in the pruned set"); per face and tile of the set an indicator y <-> the four corner
// colours, and every tile at least once (an OR over the faces). Symmetry breaking: face
// (0, 0) carries the one-colour tile (0,0,0,0), which every pruned set holds (translation).
//
// FindPrunedPacking tries the shapes of tiling::PrunedPackingShapes in turn (least area
// first, then most square) and returns the first that is satisfiable. Each attempt is
// bounded by a CONFLICT count, not by time, so the same options give the same packing on
// any machine and at any load.

#include <functional>
#include <string>
#include <vector>

#include "tessera/tiling/packing.h"
#include "tessera/tiling/tile_set.h"

namespace tessera::tools {

enum class PrunedSatStatus { Found, Unsatisfiable, GaveUp };

struct PrunedSatAttempt {
    int width = 0, height = 0;
    PrunedSatStatus status = PrunedSatStatus::GaveUp;
    double seconds = 0;
};

// One shape. conflictLimit < 0: no limit.
PrunedSatAttempt SolvePrunedPackingSat(const tiling::TileSet& set,
                                       const std::vector<tiling::ColorPair>& excluded, int width,
                                       int height, int conflictLimit, tiling::Packing* out);

struct PrunedPackingSearch {
    double maxAspect = 2.0;         // W <= maxAspect H
    int maxShapes = 40;             // shapes tried at most
    int conflictLimit = 20000;      // per shape (a few CPU seconds)
    // Called before each shape (index, count, W, H); for a progress line.
    std::function<void(int index, int count, int width, int height)> progress;
};

// The pruned set of `excluded` over `colors` colours packed into the first satisfiable shape.
// Fails (with the shapes tried) when none of them is found within the limits.
bool FindPrunedPacking(int colors, const std::vector<tiling::ColorPair>& excluded,
                       const PrunedPackingSearch& search, tiling::Packing* out,
                       std::vector<PrunedSatAttempt>* attempts, std::string* error);

}  // namespace tessera::tools
