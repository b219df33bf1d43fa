#pragma once
// Capacity-constrained points (thesis 4.3): Lloyd-like iterations on a discrete capacity-
// constrained Voronoi tessellation (Balzer-Heck), with the restricted variant of 4.5.
//
// The density is represented by m = n * samplesPerSite jittered samples; every site owns
// exactly samplesPerSite of them. The assignment is optimised by the pairwise median swap of
// Li et al. 2010: for two neighbouring sites (Delaunay neighbours), the optimal exchange that
// keeps both capacities is a partition of their pooled samples by the projection onto the
// line between the sites, instead of Balzer-Heck's one-by-one swaps. It is found without
// sorting the pool: only samples beyond the other block's extreme key can change owner, and
// those are exchanged largest-of-i against smallest-of-j while that lowers the energy (vector
// scans for the usual few, linear-time selection for many), which gives the same partition.
// A pair is looked at again only when a sample that entered one of its blocks (from another
// pair) lies beyond the key that split the pair last time (exact: the same exchanges as
// looking at every pair whose blocks changed).
// Then every movable site moves to the centroid of its samples.
//
// Restricted (thesis 4.5; fixedCount > 0 and/or a disallowed region D): the tessellation is
// built for all sites, fixed and movable, over the area the points represent: the allowed
// region plus the parts of D within dmax of a fixed point (at most c samples per fixed
// point, its nearest); parts of D holding no fixed points hold no samples, and the m = n c
// samples are spread over the rest (so capacities refer to the area the points represent).
// How moved sites stay out of D: CcvtRestrictedStep below. Restricted runs report deltaX and
// the mean over the movable sites, relative to RestrictedMaxMindist (region.h), as FPO does.

#include <cstdint>
#include <string>
#include <vector>

#include "tessera/pointsets/progress.h"
#include "tessera/pointsets/region.h"
#include "tessera/samplers/point.h"

namespace tessera::pointsets {

// How a movable site is kept out of the disallowed region D (runs with a region; with fixed
// points but no region the step is the unrestricted one).
//  - Thesis (4.5): a step whose target lies in D stops where the segment site -> target last
//    enters D. Sites next to D own samples inside it (the fixed points there compete for
//    them), are pulled onto D's boundary and can end up close to the fixed points (the
//    thesis's tiled deltaX of 0.29-0.54, Table 4.2).
//  - Improved (default): the same, but a relaxed step into D falls back to the plain
//    centroid first, and a moved site keeps `fixedClearance` dmax from every fixed site: a
//    target inside such a disc is pushed out radially; if that lands in D or another disc (a
//    wedge), it takes the nearest clear point outside D on the disc's circle, else the
//    candidate farthest from the fixed sites if that is farther than the site is now. Close
//    fixed-movable pairs are what the thesis's step loses deltaX to; the movable-movable
//    distances are kept by the capacity constraint itself. Measured on tile interiors
//    (docs/pointset-optimizers.md, 10 seeds): deltaX 0.705 (worst 0.697) instead of 0.501
//    (worst 0.388), E' 4.79e-3 instead of 5.06e-3. (Pinning D's samples to the fixed points
//    was tried too: no gain in deltaX without the discs, and E' grew by 10-30%.) With a
//    sampleDensity (the tile builder's interiors) it ends with the area polish below.
enum class CcvtRestrictedStep { Thesis, Improved };

// How the pair exchanges of a sweep are ordered. Both are deterministic whatever the thread
// count; they visit the pairs in different orders, so they give different points (of the
// same quality, docs/pointset-optimizers.md).
//  - Sorted: the Delaunay edges in index order, one after the other (the only order before
//    issue 16; small sets and the tile-set builds, whose shipped files it reproduces).
//  - Regions: the torus is cut into a G x G grid of regions (G a multiple of 3, about 24
//    sites a region); an edge belongs to the region of its lower-index site. Regions of one
//    of the 3 x 3 colours are 3 apart, so the edges of different regions of one colour touch
//    disjoint sites: they run in parallel (oneTBB), one colour after the other, each region's
//    edges in index order; the few edges between non-adjacent regions follow, serially. A
//    region's blocks stay in cache, unlike the whole set's in the sorted order.
enum class CcvtSchedule { Auto, Sorted, Regions };

struct CcvtOptions {
    int samplesPerSite = 1024;  // resolution m/n (the thesis used 16384)
    int maxIterations = 80;     // cap on Lloyd-like iterations
    // Stop when no sample changed owner and no site moved more than this (relative to dmax).
    double tolerance = 1e-4;
    uint64_t seed = 1;                             // of the jittered samples
    // Draw the samples anew inside their strata every iteration (seeded): the sites do not
    // stall in the gaps of one discrete sample set, so low resolutions behave like high ones.
    bool rejitter = true;
    // Swap sweeps per iteration (each visits every neighbouring pair whose blocks changed);
    // the sites follow their blocks, so the first, far-from-capacity iterations need not
    // converge fully.
    int maxSweeps = 8;
    // Over-relaxed site steps (site += relaxation * (centroid - site)): the same fixed points,
    // reached in fewer iterations.
    double relaxation = 1.8;
    size_t fixedCount = 0;                         // the first sites are not moved
    const DisallowedRegion* disallowed = nullptr;  // moved sites never enter it
    // Order of the pair exchanges (CcvtSchedule); Auto: Regions for sets large enough to have
    // a grid of at least 6 x 6 regions (about 1000 sites), Sorted below.
    CcvtSchedule schedule = CcvtSchedule::Auto;
    CcvtRestrictedStep restrictedStep = CcvtRestrictedStep::Improved;
    // Improved step: moved sites keep at least this distance (relative to dmax) from every
    // fixed site; a step into that disc is pushed out radially (0: off).
    double fixedClearance = 0.7;
    // Restricted runs with a region: the density (points per unit area of the torus) the
    // samples stand for. 0: the n c samples are spread over the area the points represent, so
    // a site's capacity cell covers that area over n (too small when the allowed area holds
    // more movable points than its share, too large when fewer). > 0: the samples are drawn
    // at this density times c, all outside D are kept and of D's (within reach of a fixed
    // point) those nearest to their fixed point, as many as make n c: every capacity cell
    // covers 1 / density (falls back to 0's rule when the draw cannot make n c). dmax of the
    // restricted run (clearance, polish, reported mindists) is then that density's.
    double sampleDensity = 0;
    // Improved step with a sampleDensity: after the iterations, up to this many gradient
    // steps on F = sum over movable i of (A_i - 1/density)^2 (A_i: ordinary Voronoi areas, what
    // E' measures) plus the spacing term below. Fixed sites' capacity cells need not be their
    // Voronoi cells (their weights are free), so a converged restricted tessellation leaves the
    // cells next to them 10-15% off and pulls movable sites up to the clearance. A step moves
    // a site by at most areaPolishMove dmax, is halved until F falls, never lets the closest
    // pair of a movable site fall below min(before, clearance), and a site that would enter D
    // or a fixed site's disc stays (0: off; the tile builder: 40 steps, spacing 3). Then a
    // movable site nearer than the clearance to another site moves to the circumcentre of one
    // of its Delaunay triangles (outside D and the discs) farthest from all others, if that
    // is farther (up to 8 such moves).
    int areaPolishSteps = 0;
    double areaPolishMove = 0.05;
    // Spacing term: areaPolishSpacing / density^2 ((r0 - d) / r0)^2 for every Delaunay pair
    // holding a movable site closer than r0 = areaPolishRadius dmax.
    double areaPolishSpacing = 0;
    double areaPolishRadius = 0.9;
};

struct CcvtIterationStats {
    int iteration = 0;
    double mindist = 0, avgMindist = 0;  // relative
    double maxMove = 0;                  // largest site displacement, relative to dmax
    long long swaps = 0;                 // pair exchanges that changed an assignment
    double seconds = 0;
};

struct CcvtResult {
    int iterations = 0;
    double mindist = 0, avgMindist = 0;
    std::vector<CcvtIterationStats> history;
};

// Optimises the sites in place (in [0,1)^2, n >= 3). Deterministic for given options.
bool CapacityConstrainedOptimize(std::vector<Point2d>& sites, const CcvtOptions& options,
                                 CcvtResult* result, std::string* error,
                                 const ProgressCallback& progress = nullptr);

// Lloyd's method (CVT; thesis 4.3): every site moves to the centroid of its ordinary
// toroidal Voronoi cell, `iterations` times (or until no site moves more than
// tolerance * dmax). Converges towards regular, hexagonal arrangements.
bool LloydRelax(std::vector<Point2d>& sites, int iterations, double tolerance, int* done,
                std::string* error, const ProgressCallback& progress = nullptr);

}  // namespace tessera::pointsets
