#pragma once
// Construction of point tile sets (thesis 4.5, Figures 4.10-4.12): C corner octagons, then the
// 2C^2 edge rectangles, then one interior per tile, each optimised with restricted FPO or
// restricted capacity-constrained points, then ranked (A.3) and partitioned (A.2).
//
// Periodic domains (tile units; the optimisers work on the unit torus, so a domain of side L
// is scaled by 1/L, exact for L = 1, 2):
//  - corner c: the unit torus, nt points optimised freely; the octagon of edge d centred on
//    the lattice point is cut out.
//  - horizontal edge (a, b): a 2 x 2 torus whose lattice points at x = 0 carry octagon a and at
//    x = 1 octagon b (both rows). The rest is filled (density nt) and optimised with the
//    octagons fixed and disallowed; the rectangle between (0,0) and (1,0) is cut out. Only a
//    and b are in the domain. Vertical edges likewise, transposed.
//  - tile (nw, sw, se, ne): a 2 x 2 torus holding the tile at [0.5, 1.5]^2 with its full frame
//    (its four octagons and four edge rectangles, both halves, fixed). For FPO, fixed stand-in
//    points of a hexagonal lattice of density nt lie outside the frame (keeping the
//    triangulation small and well conditioned; they are farther than the frame's thickness
//    from every interior point); restricted CCVT needs none, as it puts samples only where
//    the points represent area. The movable interior points are confined to the tile minus
//    the frame (everything else is disallowed). The
//    frame is at least d/2 thick on both sides of every tile border, so no interior point can
//    see past it: the interior depends on the tile's own corners and edges (and the seed)
//    only, and any two interiors of neighbouring tiles are at least d apart.
// Every job is seeded from (seed, job id), so the result does not depend on --jobs or shards.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "tessera/pointsets/fpo.h"
#include "tessera/samplers/point_tile_set.h"
#include "tessera/tiling/tile_set.h"

namespace tessera::pointsets {

using samplers::Point2d;

struct TileSetBuildOptions {
    samplers::TileSetMethod method = samplers::TileSetMethod::Fpo;
    int colors = 2;
    samplers::TileSetKind kind = samplers::TileSetKind::Complete;
    std::vector<tiling::ColorPair> excluded;  // pruned sets
    std::vector<int32_t> tileList;            // compact sets: the tiles (empty: CompactTileSet)
    int pointsPerTile = 64;                   // nt
    uint64_t seed = 1;
    // Target mindist d relative to dmax = sqrt(2 / (sqrt(3) nt)); <= 0: the thesis's choice,
    // 0.925 for FPO and 0.75 for CCVT.
    double relativeEdge = 0;
    // Partition subset sizes K (those that divide nt and are < nt are stored).
    std::vector<int> partitionSizes = {2, 4, 8, 16};
    int ccvtSamplesPerSite = 256;  // CCVT resolution m/n
    int ccvtIterations = 60;       // cap on CCVT iterations per job
    // How CCVT keeps moved sites out of the frame (ccvt.h): the improved step (default), or
    // the thesis's (the segment's last entry into D, with plain centroid steps, relaxation 1),
    // selectable so that Table 4.2 can be reproduced by the thesis's algorithm.
    bool ccvtThesisStep = false;
    int fpoIterations = 60;        // cap on FPO iterations per job
    // Each tile interior is optimised this many times, the first half from seeded fills,
    // the rest from a perturbation of the best so far, and the one whose closest pair is
    // widest is kept (the set's deltaX is that pair; FPO itself raises the average mindist).
    // 1: one fill, the thesis's construction. 0: 16 for FPO, 1 for CCVT (Restarts()).
    int restarts = 0;
    // The FPO variant of the restricted jobs (edges and interiors; corners use the default).
    // Local beats hybrid there: over restarts it reaches a wider closest pair
    // (docs/tilesets.md, "Restarts and the local variant").
    FpoVariant restrictedFpoVariant = FpoVariant::Local;
    int jobs = 0;                  // worker threads; 0: all cores
    int shardIndex = 0, shardCount = 0;  // build only the tiles of this shard (0: all)
    std::string buildText;         // recorded in the header (the command line, version)
};

// The shared regions: points as offsets from the octagon centre (the lattice point) or from
// the edge's first end point, in tile units.
struct TileSetFrame {
    double edge = 0;  // d
    std::vector<std::vector<Point2d>> corners;           // [colour]
    std::vector<std::vector<Point2d>> horizontal, vertical;  // [a * C + b]
};

// Progress: jobs done (weighted by their size), and a detail line.
using BuildProgress = std::function<void(double fraction, const std::string& detail)>;

double OctagonEdge(samplers::TileSetMethod method, int pointsPerTile, double relativeEdge);
int Restarts(const TileSetBuildOptions& options);  // options.restarts, or the method's default

// Builds the set (or one shard of it). The header metrics are left unmeasured.
bool BuildPointTileSet(const TileSetBuildOptions& options, samplers::PointTileSet* out,
                       TileSetFrame* frame, std::string* error,
                       const BuildProgress& progress = nullptr);

// The digest written as frame-digest (FNV-1a 64 of the frame's coordinates' bytes).
uint64_t FrameDigest(const TileSetFrame& frame);

// Region tests in tile units, open sets as in DisallowedRegion: octagon of edge d centred at
// the origin; horizontal edge rectangle (h, 1 - h) x (-d/2, d/2) with h = (1 + sqrt 2) d / 2;
// vertical the transpose.
bool InOctagon(Point2d offset, double d);
bool InHorizontalEdge(Point2d offset, double d);
bool InVerticalEdge(Point2d offset, double d);
// Whether a tile-local point lies in one of the tile's frame regions (octagons at the four
// corners or edge rectangles along the four sides).
bool InTileFrame(Point2d local, double d);

}  // namespace tessera::pointsets
