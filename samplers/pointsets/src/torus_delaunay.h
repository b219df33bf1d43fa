#pragma once
// A flat toroidal Delaunay triangulation for FPO's inner loop: faces in one array (corner
// vertices, neighbours, integer unwrap offsets, circumcircle computed once at creation),
// started from CGAL's triangulation once that is 1-sheeted (PeriodicDelaunay::Export) and
// then updated by FPO's two operations only: removing a vertex (the Delaunay triangulation
// of its star polygon, a 4-10 vertex problem solved directly) and inserting one (point
// location by walking, Bowyer-Watson cavity). Predicates are CGAL's exact ones (EPICK) on
// coordinates unwrapped around the operation's point.
//
// It serves only triangulations whose circumcircles all stay below radius 1/6 (edges < 1/3:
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
    struct Corner;
    struct Tri;
    struct Edge;

  public:
    // Per-thread working memory of the operations. Moves in parallel (LocalMove with a
    // scratch each) must touch disjoint parts of the triangulation: see Guard.
    struct Scratch {
        std::vector<Corner> ring;
        std::vector<int> starFaces, outer, outerEdge;
        std::vector<Tri> tris;
        std::vector<int> cavity, cavityTx, cavityTy;
        std::vector<Edge> boundary;
        std::vector<int> free;  // faces this scratch may reuse
        uint64_t stamp = 0;     // the next visit stamp to use
        // Guarded (parallel) moves: no face of circumradius^2 above maxRadius2 is created
        // (the move is refused instead), and no point location by walking.
        double maxRadius2 = 0;
        bool guarded = false;
        int holeFaces = 0;  // LocalMove: the hole's triangles are starFaces[0, holeFaces)
    };

    // From CGAL's export (vertices 0..positions.size()-1 all present). Returns false if some
    // circle is too large (the caller keeps using CGAL).
    bool Init(const std::vector<Point2d>& positions, const std::vector<ExportedFace>& faces,
              const DisallowedRegion* disallowed);

    int Size() const { return int(pos_.size()); }
    bool Present(int i) const { return vface_[i] >= 0; }
    Point2d Position(int i) const { return pos_[i]; }
    // The largest squared circumradius of any face (allowed centre or not).
    double MaxRadius2() const;
    // An upper bound of MaxRadius2 kept by the serial operations (LocalMove skips the scan
    // around the ring when the hole's circle exceeds it); made exact again here.
    void RefreshRadiusBound() { bound2_ = MaxRadius2(); }

    // As PeriodicDelaunay's (same canonical arithmetic, same tie rule).
    void Ring(int i, std::vector<int>* index, double* nearest2) const;
    double BestCircle(const std::vector<int>& vertices, Point2d* centre, int* hint) const;

    // The local FPO step for vertex i, the same as remove, BestCircle over the former
    // neighbours, re-insert at the best centre if its radius exceeds i's nearest-neighbour
    // distance (else where it was); but the hole's own Delaunay triangles are evaluated
    // before anything changes, so a point that stays costs no update. *moved tells which.
    // Returns false where it could not proceed (nothing changed).
    bool LocalMove(int i, bool* moved) { return LocalMove(i, moved, main_); }
    bool LocalMove(int i, bool* moved, Scratch& s);
    // Over-relaxation of LocalMove (FpoOptions::overRelaxation; 1: plain FPO).
    void SetOverRelaxation(double omega) { omega_ = omega; }
    // Hands the faces a parallel scratch kept back to the shared pool.
    void Reclaim(Scratch& s);
    // Visit stamps: reserve `count` for parallel moves (stamp base returned).
    uint64_t ReserveStamps(uint64_t count) {
        uint64_t base = main_.stamp;
        main_.stamp += count;
        return base;
    }

    // Returns false (nothing changed) where the flat triangulation cannot proceed.
    bool Remove(int i) { return Remove(i, main_); }
    // Returns false with *coincides = true if p is an existing vertex (nothing changed),
    // false with *coincides = false where the flat triangulation cannot proceed.
    // `start` >= 0: a face whose circumcircle contains p (no point location then).
    bool Insert(int i, Point2d p, int hint, bool* coincides, int start = -1) {
        return Insert(i, p, hint, coincides, start, main_);
    }

  private:
    // One cache line: the scans are bound by memory.
    struct alignas(64) Face {
        int v[3];  // v[0] = -1: free
        int nb[3];
        int8_t ox[3], oy[3];  // unwrap offsets (corner k at pos[v[k]] + (ox[k], oy[k]))
        bool allowed;         // the centre is not disallowed
        double r2;            // circumcircle (canonical)
        Point2d centre;
        mutable uint64_t stamp;
    };
    // A vertex unwrapped into the current operation's frame.
    struct Corner {
        int v, ox, oy;
        double x, y;
    };
    struct Tri {
        int c[3];  // indices into the operation's corner list
        double r2, rad2;
        Point2d centre;
    };
    struct Edge {
        Corner a, b;
        int outer, outerEdge;
    };

    bool Remove(int i, Scratch& s);
    bool Insert(int i, Point2d p, int hint, bool* coincides, int start, Scratch& s);
    // false: too large (or degenerate) for the flat triangulation or the guard.
    // A hole's triangle (`hole`) may reach twice the guard's radius while its point moves
    // (no empty circle grows beyond that when one point is removed).
    bool SetCircle(const Corner& a, const Corner& b, const Corner& c, const Scratch& s,
                   double* r2, double* rad2, Point2d* centre, bool hole = false) const;
    Corner MakeCorner(int v, int ox, int oy) const;
    int CornerOf(const Face& f, int v) const;
    int NewFace(Scratch& s);
    // The star of i unwrapped around pos_[i]: s.ring (ccw), s.starFaces, s.outer/outerEdge.
    bool GatherStar(int i, Scratch& s);
    // Delaunay triangulation of the polygon s.ring (ccw) into s.tris.
    bool TriangulateHole(Scratch& s);
    bool TriangulateChain(const int* chain, int m, int depth, Scratch& s);
    void CommitHole(int i, Scratch& s);
    // LocalMove's common case: i moves to p inside its own hole and keeps its ring (the star's
    // faces are rewritten in place, no hole commit and no insertion). false: not that case,
    // nothing changed.
    bool MoveWithinStar(int i, Point2d p, Scratch& s);

    std::vector<Point2d> pos_;
    std::vector<int> vface_;  // an incident face, -1: removed
    std::vector<Face> faces_;
    const DisallowedRegion* disallowed_ = nullptr;
    double omega_ = 1.0;
    double bound2_ = 0;  // >= every face's r2 outside parallel phases (RefreshRadiusBound)
    mutable Scratch main_;  // serial operations (its free list is the shared pool)
};

}  // namespace tessera::pointsets::detail
