#pragma once
// Farthest-point optimisation (thesis 4.4) on the unit torus, with the restricted variant of
// 4.5 (the first `fixedCount` points stay put, no point is moved into the disallowed region).
//
// Each step removes a point x from the toroidal Delaunay triangulation and re-inserts it at
// the centre of the largest empty circle (largest circumcircle of a Delaunay triangle) if that
// circle is larger than x's local mindist; one full iteration moves every point once.
//  - Global: the largest empty circle over the whole set. The circumradii are kept in a
//    max-heap keyed by vertex (the largest circumradius among its incident triangles), updated
//    for the vertices whose stars change (the ring of the removed and of the inserted point):
//    O(log n) per move, O(n log n) per iteration.
//  - Local: only the triangles incident to x's neighbours (O(1) per move, O(n) per iteration).
//  - Hybrid (default, the thesis's fastest): global for the first iterations, then local.
//
// Restricted (fixedCount > 0 or a disallowed region D): deltaX, the target and the stopping
// rule refer to the points being optimised and the area they fill. deltaX is the smallest
// local mindist of a MOVABLE point (its nearest neighbour may be fixed; distances between two
// fixed points cannot change and are not counted), the mean is over the movable points, and
// both are relative to RestrictedMaxMindist: the hexagonal maximum for the points outside D
// spread over the allowed area 1 - |D|. When D is filled with fixed points at the same
// density (the tile construction), that is the ordinary dmax of n points; when D is empty
// (e.g. `--region rect:0,0,0.95,0.95`) it is the density of the allowed region, so the target
// stays reachable however large D is. Empty parts of D are filled with ghost vertices deep
// inside D (3 dmax from its boundary and from every point), which keep the triangulation
// small there and the cost per iteration independent of D's size; they change no empty
// circle or local mindist below 3 dmax.
#include <string>
#include <vector>

#include "tessera/pointsets/progress.h"
#include "tessera/pointsets/region.h"
#include "tessera/samplers/point.h"

namespace tessera::pointsets {

enum class FpoVariant { Global, Local, Hybrid };

// Which triangulation runs the optimisation.
enum class FpoTriangulation {
    // tessera's flat toroidal triangulation once CGAL's is 1-sheeted (any well-spread set of
    // more than a few dozen points; CGAL's before and wherever the flat one cannot go on).
    Flat,
    // CGAL's throughout, with the same arithmetic: bit for bit the result of Flat with
    // parallelStrips off (the reference Flat is tested against).
    Cgal,
    // CGAL's throughout with the arithmetic of before issue 16 (circles from the corners in
    // CGAL's order): reproduces the sets built then bit for bit -- the tile-set builder uses
    // it so that the shipped tile sets still rebuild byte for byte.
    CgalLegacy,
};

struct FpoOptions {
    FpoVariant variant = FpoVariant::Hybrid;
    double targetMindist = 0.925;  // stop once deltaX (relative) reaches this; <= 0: off
    double minGain = 1e-9;         // stop once iterations gain less in avg mindist (relative)...
    int minGainPatience = 3;       // ...this many in a row
    int maxIterations = 2000;      // hard cap on full iterations
    // Hybrid: switch from global to local once an iteration's gain in relative average
    // mindist falls below this (the global search then rarely finds a far-away target).
    double hybridSwitchGain = 0.002;
    // Restricted runs also stop once deltaX has not grown by restrictedMinGain for this many
    // iterations (fixed points can make the target unreachable); 0: off.
    int restrictedPatience = 40;
    double restrictedMinGain = 1e-3;
    size_t fixedCount = 0;                        // the first points are not moved
    const DisallowedRegion* disallowed = nullptr;  // moved points never enter it
    FpoTriangulation triangulation = FpoTriangulation::Flat;
    // Local iterations on the flat triangulation move the points strip by strip (horizontal
    // strips of the torus, even ones then odd ones, in parallel with oneTBB; the result is the
    // same for any thread count) where the set is large enough for 4 strips (about 3500
    // points); false: one point after the other in index order, as the CGAL paths do.
    bool parallelStrips = true;
    // Over-relaxed local moves (successive over-relaxation, as in Gauss-Seidel): a local
    // move on the flat triangulation whose best circle is in the point's own hole puts the
    // point at x + w (c - x) instead of at the centre c, provided the point keeps its ring
    // (its Delaunay neighbours), its new nearest neighbour is farther than its old one and
    // the place is allowed; else at c, as plain FPO does. The fixed points are FPO's
    // (w (c - x) = 0 iff c = x); from random points it needs about a third of the iterations
    // to the target (4096 points, 6 seeds, with the hybrid's switch at 0.002: 38 instead of
    // 113 iterations on average, mean delta_x 0.9332 instead of 0.9326, psi 0.429 instead of
    // 0.423; see docs/pointset-optimizers.md). 1: plain FPO (with hybridSwitchGain, the
    // points of before bit for bit). Only the hybrid's local phase of unrestricted runs on
    // the flat triangulation uses it: Global and Local are the thesis's variants as before
    // (Local from random points, over-relaxed, came out too regular: psi 0.452 for seed 1),
    // restricted runs and the CGAL paths are plain FPO. In [1, 2).
    double overRelaxation = 1.5;
    // Hybrid with over-relaxed local moves (unrestricted, flat): the switch from global to
    // local at this gain instead of hybridSwitchGain (the over-relaxed local moves spread the
    // points out faster; 4096 random points: after 2 global iterations instead of ~6, 33
    // iterations in all instead of 38, 26% less CPU, the same quality).
    double overRelaxedSwitchGain = 0.1;
};

struct FpoIterationStats {
    int iteration = 0;
    double mindist = 0, avgMindist = 0;  // relative (deltaX, mean delta_x)
    double seconds = 0;                  // since the start
};

struct FpoResult {
    int iterations = 0;
    double mindist = 0, avgMindist = 0;  // final, relative
    std::vector<FpoIterationStats> history;  // one entry per iteration (0 = input)
};

// Optimises `points` in place. Points must be in [0,1)^2, pairwise distinct, at least 3;
// restricted: the movable ones outside the region. Deterministic (no randomness involved).
bool FarthestPointOptimize(std::vector<Point2d>& points, const FpoOptions& options,
                           FpoResult* result, std::string* error,
                           const ProgressCallback& progress = nullptr);

}  // namespace tessera::pointsets
