#pragma once
// The toroidal Delaunay triangulation of points in [0,1)^2, a thin wrapper over CGAL's
// Periodic_2_Delaunay_triangulation_2 (EPICK kernel) so that CGAL is compiled in one
// translation unit only. Vertices keep the index of the point they were built from; a vertex
// can be removed and re-inserted elsewhere under the same index (what FPO does).

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "tessera/pointsets/region.h"
#include "tessera/samplers/point.h"

namespace tessera::pointsets::detail {

using samplers::Point2d;

// A triangle of the triangulation, its corners unwrapped to lie near a chosen point.
struct StarTriangle {
    int index[3];
    Point2d p[3];
};

// One face of the triangulation: corner vertices (counter-clockwise), the neighbour opposite
// each corner (an index into the exported list) and each corner's unwrap offset (corner k
// lies at the vertex's canonical position + (ox[k], oy[k])).
struct ExportedFace {
    int v[3];
    int nb[3];
    int ox[3], oy[3];
};

class PeriodicDelaunay {
  public:
    PeriodicDelaunay();
    ~PeriodicDelaunay();
    PeriodicDelaunay(const PeriodicDelaunay&) = delete;
    PeriodicDelaunay& operator=(const PeriodicDelaunay&) = delete;

    // Builds the triangulation of `points` (all in [0,1)^2, pairwise distinct); vertex i is
    // points[i]. Returns false (with a message) for duplicate points.
    bool Build(const std::vector<Point2d>& points, std::string* error);

    int Size() const;                  // number of point indices (present or removed)
    bool Present(int i) const;         // not currently removed
    Point2d Position(int i) const;     // canonical position in [0,1)^2
    bool IsOneSheet() const;
    // Ring and BestCircle with the arithmetic of before issue 16 (circles from the corners in
    // CGAL's face order, ties to the first found): FpoTriangulation::CgalLegacy.
    void SetLegacyArithmetic(bool legacy);           // CGAL's 1-sheeted covering (true for most n >= ~50)

    // Neighbours of vertex i in counter-clockwise order, unwrapped to lie near Position(i).
    void Neighbours(int i, std::vector<int>* index, std::vector<Point2d>* position) const;
    // Triangles incident to vertex i in counter-clockwise order; corner 0 is i itself at
    // Position(i) (then the two others counter-clockwise).
    void IncidentTriangles(int i, std::vector<StarTriangle>* triangles) const;

    // Ring of vertex i (neighbour indices, any order) and the squared distance to the nearest.
    void Ring(int i, std::vector<int>* index, double* nearest2) const;
    // Over the triangles incident to any of `vertices` (each triangle once): the largest
    // squared circumradius whose centre is not in `disallowed` (may be null). Returns -1 if
    // there is none; *centre (wrapped into [0,1)^2) and *hint (a corner of that triangle).
    // Circles are cached per triangle: pass the same `disallowed` for the triangulation's
    // lifetime (until the next Build).
    double BestCircle(const std::vector<int>& vertices, const DisallowedRegion* disallowed,
                      Point2d* centre, int* hint) const;

    void Remove(int i);
    // Re-inserts removed vertex i at p (in [0,1)^2), starting the point location at vertex
    // `hint` (-1: none). Returns false if p coincides with an existing vertex (nothing done).
    bool Insert(int i, Point2d p, int hint);

    // The triangulation as flat faces (see ExportedFace), for TorusDelaunay. Returns false
    // unless CGAL's triangulation is 1-sheeted.
    bool Export(std::vector<ExportedFace>* faces) const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// Circumcircle of a triangle (unwrapped corners): centre (not wrapped) and squared radius.
// Returns false for a degenerate triangle.
inline bool Circumcircle(const Point2d& a, const Point2d& b, const Point2d& c, Point2d* centre,
                         double* radius2) {
    double bx = b.x - a.x, by = b.y - a.y, cx = c.x - a.x, cy = c.y - a.y;
    double d = 2.0 * (bx * cy - by * cx);
    if (d == 0.0) return false;
    double b2 = bx * bx + by * by, c2 = cx * cx + cy * cy;
    double ux = (cy * b2 - by * c2) / d, uy = (bx * c2 - cx * b2) / d;
    *centre = {a.x + ux, a.y + uy};
    *radius2 = ux * ux + uy * uy;
    return true;
}

// The circumcircle FPO uses, computed the same way whatever the face's corner order or
// unwrapping (so the CGAL and the flat triangulation agree bit for bit): from the corner with
// the smallest vertex index at its canonical position, the others in counter-clockwise order
// unwrapped by their offsets relative to it. The centre is wrapped into [0,1)^2.
inline bool CanonicalCircle(const int v[3], const Point2d p[3], const int ox[3], const int oy[3],
                            Point2d* centre, double* radius2) {
    int a = 0;
    if (v[1] < v[a]) a = 1;
    if (v[2] < v[a]) a = 2;
    int b = (a + 1) % 3, c = (a + 2) % 3;
    Point2d pb{p[b].x + double(ox[b] - ox[a]), p[b].y + double(oy[b] - oy[a])};
    Point2d pc{p[c].x + double(ox[c] - ox[a]), p[c].y + double(oy[c] - oy[a])};
    Point2d cc;
    if (!Circumcircle(p[a], pb, pc, &cc, radius2)) return false;
    Point2d w{cc.x - std::floor(cc.x), cc.y - std::floor(cc.y)};
    if (w.x >= 1) w.x = 0;
    if (w.y >= 1) w.y = 0;
    *centre = w;
    return true;
}

// Squared distance from vertex p (canonical position, offset op) to q (offset oq), the same
// arithmetic in both triangulations.
inline double UnwrappedDistance2(Point2d p, int opx, int opy, Point2d q, int oqx, int oqy) {
    double dx = (q.x + double(oqx - opx)) - p.x, dy = (q.y + double(oqy - opy)) - p.y;
    return dx * dx + dy * dy;
}

// The order of candidate circles in BestCircle: the larger radius, ties to the smaller centre
// (lexicographically), so the answer does not depend on the order the faces are visited in.
inline bool BetterCircle(double r2, Point2d c, double bestR2, Point2d bestC) {
    if (r2 != bestR2) return r2 > bestR2;
    return c.x < bestC.x || (c.x == bestC.x && c.y < bestC.y);
}

}  // namespace tessera::pointsets::detail
