#pragma once
// A flat toroidal Delaunay triangulation for FPO's inner loop: faces in one array (corner
// vertices, neighbours, integer unwrap offsets, circumcircle computed once at creation),
// started from CGAL's triangulation once that is 1-sheeted (PeriodicDelaunay::Export) and
// then updated by FPO's two operations only: removing a vertex (the Delaunay triangulation
// of its star polygon, a 4-10 vertex problem solved directly) and inserting one (point
// location by walking, Bowyer-Watson cavity). Predicates are CGAL's exact ones (EPICK) on
// coordinates unwrapped around the operation's point.
//
// It serves only triangulations whose circumcircles all stay below radius 0.2 (edges < 0.4:
// every unwrapped copy is unambiguous, no face has a repeated vertex); an operation that
// would break that, or meets anything unexpected, returns false and changes nothing, and
// FPO then goes back to CGAL (fpo.cpp). Circles and distances are computed with the same
// canonical arithmetic as PeriodicDelaunay (CanonicalCircle, UnwrappedDelta), so the two give
// bit-identical FPO results.

#include <cstdint>
#include <vector>

#include "periodic_delaunay.h"

namespace tessera::pointsets::detail {

class TorusDelaunay {
  public:
    // From CGAL's export (vertices 0..positions.size()-1 all present). Returns false if some
    // circle is too large (the caller keeps using CGAL).
    bool Init(const std::vector<Point2d>& positions, const std::vector<ExportedFace>& faces,
              const DisallowedRegion* disallowed);

    int Size() const { return int(pos_.size()); }
    bool Present(int i) const { return vface_[i] >= 0; }
    Point2d Position(int i) const { return pos_[i]; }

    // As PeriodicDelaunay's (same canonical arithmetic, same tie rule).
    void Ring(int i, std::vector<int>* index, double* nearest2) const;
    double BestCircle(const std::vector<int>& vertices, Point2d* centre, int* hint) const;

    // The local FPO step for vertex i without touching the triangulation unless i moves:
    // the largest allowed circle over the triangles incident to i's neighbours once i is
    // removed (the star polygon's own Delaunay triangles, then the unchanged ones around it),
    // compared with i's nearest-neighbour distance; if larger, i is moved to its centre.
    // *moved tells which. Returns false (nothing changed) where the flat triangulation cannot
    // proceed.
    bool LocalMove(int i, bool* moved);

    // Returns false (nothing changed) where the flat triangulation cannot proceed.
    bool Remove(int i);
    // Returns false with *coincides = true if p is an existing vertex (nothing changed),
    // false with *coincides = false where the flat triangulation cannot proceed.
    bool Insert(int i, Point2d p, int hint, bool* coincides);

  private:
    struct Face {
        int v[3];
        int nb[3];
        int ox[3], oy[3];  // unwrap offsets (corner k at pos[v[k]] + (ox[k], oy[k]))
        double r2;         // circumcircle (canonical), -1: none or centre disallowed
        Point2d centre;
        mutable unsigned stamp;
    };
    // A vertex unwrapped into the current operation's frame.
    struct Corner {
        int v, ox, oy;
        double x, y;
    };
    struct Tri {
        int c[3];  // indices into the operation's corner list
        double r2;
        Point2d centre;
    };

    void SetCircle(const Corner& a, const Corner& b, const Corner& c, double* r2,
                   Point2d* centre) const;
    Corner MakeCorner(int v, int ox, int oy) const;
    int CornerOf(const Face& f, int v) const;
    int NewFace();
    // The star of i unwrapped around pos_[i]: ring_ (ccw), starFaces_, outer_/outerEdge_.
    bool GatherStar(int i);
    // Delaunay triangulation of the polygon ring_ (ccw) into tris_.
    bool TriangulateHole();
    bool TriangulateChain(const int* chain, int m, int depth);
    void CommitHole(int i);

    std::vector<Point2d> pos_;
    std::vector<int> vface_;  // an incident face, -1: removed
    std::vector<Face> faces_;
    std::vector<int> free_;
    const DisallowedRegion* disallowed_ = nullptr;
    mutable unsigned stamp_ = 0;

    // Scratch of one operation.
    std::vector<Corner> ring_;
    std::vector<int> starFaces_, outer_, outerEdge_;
    std::vector<Tri> tris_;
    std::vector<int> cavity_, cavityTx_, cavityTy_;
    struct Edge {
        Corner a, b;
        int outer, outerEdge;
    };
    std::vector<Edge> boundary_;
    std::vector<int> ringIndex_;
};

}  // namespace tessera::pointsets::detail
