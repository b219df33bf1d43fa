// The flat toroidal Delaunay triangulation of FPO's inner loop (see torus_delaunay.h).
#include "torus_delaunay.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>

namespace tessera::pointsets::detail {

namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using KPoint = Kernel::Point_2;

// Circles of radius >= 1/6 are out of the flat triangulation's scope (see the header).
constexpr double kMaxRadius2 = 1.0 / 36;
constexpr int kMaxHole = 64;

template <class C>
KPoint P(const C& c) {
    return KPoint(c.x, c.y);
}
// The predicates: a floating-point evaluation with Shewchuk's static error bounds (the sign is
// certain when the determinant exceeds them), else CGAL's exact evaluation on the same
// doubles -- so the answer is always the exact one.
// > 0: counter-clockwise.
template <class A, class B, class C>
int Orient(const A& a, const B& b, const C& c) {
    double l = (a.x - c.x) * (b.y - c.y), r = (a.y - c.y) * (b.x - c.x), det = l - r;
    double bound = 3.331e-16 * (std::fabs(l) + std::fabs(r));
    if (det > bound) return 1;
    if (-det > bound) return -1;
    return int(CGAL::orientation(P(a), P(b), P(c)));
}
// > 0: d strictly inside the circle of the counter-clockwise a, b, c.
template <class A, class B, class C, class D>
int InCircle(const A& a, const B& b, const C& c, const D& d) {
    double adx = a.x - d.x, ady = a.y - d.y, bdx = b.x - d.x, bdy = b.y - d.y;
    double cdx = c.x - d.x, cdy = c.y - d.y;
    double bc = bdx * cdy, cb = cdx * bdy, al = adx * adx + ady * ady;
    double ca = cdx * ady, ac = adx * cdy, bl = bdx * bdx + bdy * bdy;
    double ab = adx * bdy, ba = bdx * ady, cl = cdx * cdx + cdy * cdy;
    double det = al * (bc - cb) + bl * (ca - ac) + cl * (ab - ba);
    double permanent = (std::fabs(bc) + std::fabs(cb)) * al + (std::fabs(ca) + std::fabs(ac)) * bl +
                       (std::fabs(ab) + std::fabs(ba)) * cl;
    double bound = 1.1103e-15 * permanent;
    if (det > bound) return 1;
    if (-det > bound) return -1;
    return int(CGAL::side_of_oriented_circle(P(a), P(b), P(c), P(d)));
}
struct XY {
    double x, y;
};
}  // namespace

bool TorusDelaunay::Init(const std::vector<Point2d>& positions,
                         const std::vector<ExportedFace>& faces,
                         const DisallowedRegion* disallowed) {
    pos_ = positions;
    disallowed_ = disallowed;
    vface_.assign(pos_.size(), -1);
    faces_.clear();
    main_ = Scratch();
    main_.stamp = 1;
    bound2_ = 0;
    faces_.reserve(faces.size() + 64);
    for (const ExportedFace& e : faces) {
        Face f;
        for (int k = 0; k < 3; ++k) {
            if (e.v[k] < 0 || e.v[k] >= int(pos_.size())) return false;
            f.v[k] = e.v[k], f.nb[k] = e.nb[k];
            f.ox[k] = int8_t(e.ox[k] - e.ox[0]), f.oy[k] = int8_t(e.oy[k] - e.oy[0]);
        }
        if (f.v[0] == f.v[1] || f.v[1] == f.v[2] || f.v[0] == f.v[2]) return false;
        f.stamp = 0;
        Corner c[3];
        for (int k = 0; k < 3; ++k) c[k] = MakeCorner(f.v[k], f.ox[k], f.oy[k]);
        double allowedR2;
        if (!SetCircle(c[0], c[1], c[2], main_, &allowedR2, &f.r2, &f.centre)) return false;
        f.allowed = allowedR2 >= 0;
        int id = int(faces_.size());
        faces_.push_back(f);
        bound2_ = std::max(bound2_, f.r2);
        for (int k = 0; k < 3; ++k) vface_[f.v[k]] = id;
    }
    for (int v : vface_)
        if (v < 0) return false;
    return true;
}

TorusDelaunay::Corner TorusDelaunay::MakeCorner(int v, int ox, int oy) const {
    return {v, ox, oy, pos_[v].x + double(ox), pos_[v].y + double(oy)};
}

bool TorusDelaunay::SetCircle(const Corner& a, const Corner& b, const Corner& c,
                              const Scratch& s, double* r2, double* rad2, Point2d* centre,
                              bool hole) const {
    int v[3] = {a.v, b.v, c.v}, ox[3] = {a.ox, b.ox, c.ox}, oy[3] = {a.oy, b.oy, c.oy};
    Point2d p[3] = {pos_[a.v], pos_[b.v], pos_[c.v]};
    if (!CanonicalCircle(v, p, ox, oy, centre, rad2) || !(*rad2 < kMaxRadius2)) return false;
    if (s.guarded && !(*rad2 <= (hole ? 4 : 1) * s.maxRadius2)) return false;
    *r2 = disallowed_ && disallowed_->Contains(*centre) ? -1 : *rad2;
    return true;
}

int TorusDelaunay::CornerOf(const Face& f, int v) const {
    return f.v[0] == v ? 0 : f.v[1] == v ? 1 : 2;
}

int TorusDelaunay::NewFace(Scratch& s) {
    if (!s.free.empty()) {
        int f = s.free.back();
        s.free.pop_back();
        return f;
    }
    if (s.guarded) return -1;  // the face array is shared: no growth in parallel
    faces_.emplace_back();
    faces_.back().stamp = 0;
    return int(faces_.size()) - 1;
}

void TorusDelaunay::Reclaim(Scratch& s) {
    main_.free.insert(main_.free.end(), s.free.begin(), s.free.end());
    s.free.clear();
}

double TorusDelaunay::MaxRadius2() const {
    double m = 0;
    for (const Face& f : faces_)
        if (f.v[0] >= 0) m = std::max(m, f.r2);
    return m;
}

void TorusDelaunay::Ring(int i, std::vector<int>* index, double* nearest2) const {
    index->clear();
    double best = 1e300;
    int f0 = vface_[i], f = f0;
    do {
        const Face& F = faces_[f];
        int k = CornerOf(F, i), a = (k + 1) % 3;
        double d2 = UnwrappedDistance2(pos_[i], F.ox[k], F.oy[k], pos_[F.v[a]], F.ox[a], F.oy[a]);
        best = std::min(best, d2);
        index->push_back(F.v[a]);
        f = F.nb[a];
    } while (f != f0);
    *nearest2 = best;
}

double TorusDelaunay::BestCircle(const std::vector<int>& vertices, Point2d* centre,
                                 int* hint) const {
    uint64_t stamp = main_.stamp++;
    double best = -1;
    for (int i : vertices) {
        if (vface_[i] < 0) continue;
        int f0 = vface_[i], f = f0;
        do {
            const Face& F = faces_[f];
            int k = CornerOf(F, i);
            int next = F.nb[(k + 1) % 3];
            if (F.stamp != stamp) {
                F.stamp = stamp;
                if (F.allowed && (best < 0 || BetterCircle(F.r2, F.centre, best, *centre)))
                    best = F.r2, *centre = F.centre, *hint = i;
            }
            f = next;
        } while (f != f0);
    }
    return best;
}

bool TorusDelaunay::GatherStar(int i, Scratch& s) {
    s.ring.clear(), s.starFaces.clear(), s.outer.clear(), s.outerEdge.clear();
    int f0 = vface_[i], f = f0;
    do {
        const Face& F = faces_[f];
        int k = CornerOf(F, i), a = (k + 1) % 3;
        s.ring.push_back(MakeCorner(F.v[a], F.ox[a] - F.ox[k], F.oy[a] - F.oy[k]));
        s.starFaces.push_back(f);
        int g = F.nb[k];
        const Face& G = faces_[g];
        int m = G.nb[0] == f ? 0 : G.nb[1] == f ? 1 : G.nb[2] == f ? 2 : -1;
        if (m < 0 || int(s.ring.size()) > kMaxHole) return false;
        s.outer.push_back(g), s.outerEdge.push_back(m);
        f = F.nb[a];
    } while (f != f0);
    return s.ring.size() >= 3;
}

bool TorusDelaunay::TriangulateChain(const int* chain, int m, int depth, Scratch& s) {
    if (depth > kMaxHole) return false;
    if (m == 3) {
        s.tris.push_back({{chain[0], chain[1], chain[2]}, 0, 0, {0, 0}});
        return true;
    }
    const Corner &a = s.ring[chain[0]], &b = s.ring[chain[1]];
    int best = -1;
    for (int j = 2; j < m; ++j) {
        const Corner& d = s.ring[chain[j]];
        if (Orient(a, b, d) <= 0) continue;
        if (best < 0 || InCircle(a, b, s.ring[chain[best]], d) > 0) best = j;
    }
    if (best < 0) return false;
    s.tris.push_back({{chain[0], chain[1], chain[best]}, 0, 0, {0, 0}});
    if (best >= 3 && !TriangulateChain(chain + 1, best, depth + 1, s)) return false;
    if (best <= m - 2) {
        int sub[kMaxHole + 1];
        int n = 0;
        for (int j = best; j < m; ++j) sub[n++] = chain[j];
        sub[n++] = chain[0];
        if (!TriangulateChain(sub, n, depth + 1, s)) return false;
    }
    return true;
}

bool TorusDelaunay::TriangulateHole(Scratch& s) {
    s.tris.clear();
    int k = int(s.ring.size());
    int chain[kMaxHole + 1];
    for (int j = 0; j < k; ++j) chain[j] = j;
    if (!TriangulateChain(chain, k, 0, s) || int(s.tris.size()) != k - 2) return false;
    for (Tri& t : s.tris)
        if (!SetCircle(s.ring[t.c[0]], s.ring[t.c[1]], s.ring[t.c[2]], s, &t.r2, &t.rad2, &t.centre, true))
            return false;
    return true;
}

void TorusDelaunay::CommitHole(int i, Scratch& s) {
    int k = int(s.ring.size());
    // k star faces become the k - 2 triangles of the hole (the first ones keep their places).
    int nt = int(s.tris.size());
    int ids[kMaxHole];
    for (int t = 0; t < nt; ++t) ids[t] = s.starFaces[t];
    for (int t = nt; t < k; ++t) {
        faces_[s.starFaces[t]].v[0] = -1;
        s.free.push_back(s.starFaces[t]);
    }
    for (int t = 0; t < nt; ++t) {
        Face& F = faces_[ids[t]];
        const Tri& T = s.tris[t];
        const Corner& c0 = s.ring[T.c[0]];
        for (int m = 0; m < 3; ++m) {
            const Corner& c = s.ring[T.c[m]];
            F.v[m] = c.v, F.ox[m] = int8_t(c.ox - c0.ox), F.oy[m] = int8_t(c.oy - c0.oy);
        }
        F.r2 = T.rad2, F.allowed = T.r2 >= 0, F.centre = T.centre;
        if (!s.guarded) bound2_ = std::max(bound2_, T.rad2);
        F.stamp = 0;
        for (int m = 0; m < 3; ++m) {
            int p = T.c[(m + 1) % 3], q = T.c[(m + 2) % 3];
            if (q == (p + 1) % k) {  // a side of the polygon: the outer face
                F.nb[m] = s.outer[p];
                faces_[s.outer[p]].nb[s.outerEdge[p]] = ids[t];
            } else {
                F.nb[m] = -1;
                for (int u = 0; u < nt && F.nb[m] < 0; ++u) {
                    if (u == t) continue;
                    const Tri& U = s.tris[u];
                    for (int e = 0; e < 3; ++e)
                        if (U.c[e] == q && U.c[(e + 1) % 3] == p) F.nb[m] = ids[u];
                }
            }
        }
        for (int m = 0; m < 3; ++m) vface_[F.v[m]] = ids[t];
    }
    vface_[i] = -1;
}

bool TorusDelaunay::Remove(int i, Scratch& s) {
    if (vface_[i] < 0 || !GatherStar(i, s) || !TriangulateHole(s)) return false;
    CommitHole(i, s);
    return true;
}

bool TorusDelaunay::LocalMove(int i, bool* moved, Scratch& s) {
    *moved = false;
    if (vface_[i] < 0 || !GatherStar(i, s) || !TriangulateHole(s)) return false;
    // i's nearest neighbour.
    double dx2 = 1e300;
    for (const Corner& c : s.ring)
        dx2 = std::min(dx2, UnwrappedDistance2(pos_[i], 0, 0, pos_[c.v], c.ox, c.oy));
    // The hole's triangles, then the unchanged faces around the ring vertices (not i's star).
    double best = -1;
    Point2d centre{0, 0};
    int hint = -1;
    int bestFace = -1;  // the hole's triangle t: -2 - t
    for (size_t t = 0; t < s.tris.size(); ++t) {
        const Tri& T = s.tris[t];
        if (T.r2 >= 0 && (best < 0 || BetterCircle(T.r2, T.centre, best, centre)))
            best = T.r2, centre = T.centre, hint = s.ring[T.c[0]].v, bestFace = -2 - int(t);
    }
    // No face is larger than the bound (guarded moves: the guard's radius -- none is created
    // larger, and the strips start only when none is; else bound2_), so a hole circle beyond
    // it cannot be beaten (nor tied) by the faces around the ring: their scan would change
    // nothing.
    bool scan = !(best > (s.guarded ? s.maxRadius2 : bound2_));
    uint64_t stamp = s.stamp++;
    if (scan)
        for (int f : s.starFaces) faces_[f].stamp = stamp;
    for (const Corner& c : s.ring) {
        if (!scan) break;
        int f0 = vface_[c.v], f = f0;
        do {
            const Face& F = faces_[f];
            int k = CornerOf(F, c.v);
            if (F.stamp != stamp) {
                F.stamp = stamp;
                if (F.allowed && (best < 0 || BetterCircle(F.r2, F.centre, best, centre)))
                    best = F.r2, centre = F.centre, hint = c.v, bestFace = f;
            }
            f = F.nb[(k + 1) % 3];
        } while (f != f0);
    }
    if (!(best > dx2) || centre == pos_[i]) return true;  // stays: nothing to change
    // The target in i's own hole, with the same star (the common case once the set is spread
    // out): the star's faces are rewritten in place.
    // Over-relaxed (omega_ > 1): the point goes omega_ times as far from x as the centre,
    // where that keeps its ring, leaves its new nearest neighbour farther than the old one and
    // its place allowed; else to the centre.
    if (bestFace <= -2 && omega_ != 1.0) {
        Point2d x = pos_[i];
        double ux = centre.x - x.x, uy = centre.y - x.y;
        ux -= std::round(ux), uy -= std::round(uy);
        Point2d q{x.x + omega_ * ux, x.y + omega_ * uy};
        if (q.x >= 0 && q.x < 1 && q.y >= 0 && q.y < 1 && !(disallowed_ && disallowed_->Contains(q))) {
            double near2 = 1e300;
            for (const Corner& c : s.ring)
                near2 = std::min(near2, UnwrappedDistance2(q, 0, 0, pos_[c.v], c.ox, c.oy));
            if (near2 > dx2 && MoveWithinStar(i, q, s)) {
                *moved = true;
                return true;
            }
        }
    }
    if (bestFace <= -2 && MoveWithinStar(i, centre, s)) {
        *moved = true;
        return true;
    }
    // The hole's triangles take the first star faces' places (CommitHole).
    if (bestFace <= -2) bestFace = s.starFaces[-2 - bestFace];
    CommitHole(i, s);
    bool coincides = false;
    s.holeFaces = int(s.tris.size());
    bool inserted = Insert(i, centre, hint, &coincides, bestFace, s);
    s.holeFaces = 0;
    if (inserted) {
        *moved = true;
        return true;
    }
    // Put i back where it was: its old star fills the hole again (the same faces, so within
    // any guard they were within). A target on an existing vertex means no move, as in
    // CGAL's triangulation; anything else is for the caller to redo.
    bool stays = coincides;
    Point2d x = pos_[i];
    int back = s.ring[0].v;
    if (!Insert(i, x, back, &coincides, -1, s)) return false;
    return stays;
}

bool TorusDelaunay::MoveWithinStar(int i, Point2d p, Scratch& s) {
    // Removing i and inserting it at p gives back a star on the same ring exactly when p lies
    // strictly inside the circle of every triangle of the hole (the Bowyer-Watson cavity
    // takes the whole hole) and strictly outside that of every face across the ring (the
    // cavity goes no further). The predicates are those Insert would evaluate, on the same
    // doubles: the corners in the frame where p sits at p, which is i's frame unless the move
    // crosses the torus's edge (left to Insert). Anything else: false, nothing changed.
    const Point2d x = pos_[i];
    if (std::lround(p.x - x.x) != 0 || std::lround(p.y - x.y) != 0) return false;
    XY q{p.x, p.y};
    int k = int(s.ring.size());
    for (const Tri& T : s.tris)
        if (InCircle(s.ring[T.c[0]], s.ring[T.c[1]], s.ring[T.c[2]], q) <= 0) return false;
    for (int j = 0; j < k; ++j) {
        const Corner &a = s.ring[j], &b = s.ring[j + 1 == k ? 0 : j + 1];
        const Face& G = faces_[s.outer[j]];
        int m = s.outerEdge[j], ka = CornerOf(G, a.v);
        Corner w = MakeCorner(G.v[m], a.ox + G.ox[m] - G.ox[ka], a.oy + G.oy[m] - G.oy[ka]);
        if (InCircle(b, a, w, q) > 0) return false;
        if (Orient(a, b, q) <= 0) return false;
    }
    // The new faces (i, ring[j], ring[j + 1]), checked as Insert checks them.
    Tri t[kMaxHole];
    Corner ci{i, 0, 0, p.x, p.y};
    pos_[i] = p;
    for (int j = 0; j < k; ++j)
        if (!SetCircle(ci, s.ring[j], s.ring[j + 1 == k ? 0 : j + 1], s, &t[j].r2, &t[j].rad2, &t[j].centre)) {
            pos_[i] = x;
            return false;
        }
    for (int j = 0; j < k; ++j) {
        const Corner &a = s.ring[j], &b = s.ring[j + 1 == k ? 0 : j + 1];
        Face& F = faces_[s.starFaces[j]];
        F.v[0] = i, F.v[1] = a.v, F.v[2] = b.v;
        F.ox[0] = 0, F.oy[0] = 0;
        F.ox[1] = int8_t(a.ox), F.oy[1] = int8_t(a.oy);
        F.ox[2] = int8_t(b.ox), F.oy[2] = int8_t(b.oy);
        F.nb[0] = s.outer[j];
        F.nb[1] = s.starFaces[j + 1 == k ? 0 : j + 1];
        F.nb[2] = s.starFaces[j == 0 ? k - 1 : j - 1];
        F.r2 = t[j].rad2, F.allowed = t[j].r2 >= 0, F.centre = t[j].centre;
        if (!s.guarded) bound2_ = std::max(bound2_, t[j].rad2);
        F.stamp = 0;
    }
    return true;
}

bool TorusDelaunay::Insert(int i, Point2d p, int hint, bool* coincides, int start, Scratch& s) {
    *coincides = false;
    // Start: a face of the hint vertex (or any live face).
    int f = -1;
    if (hint >= 0 && vface_[hint] >= 0) f = vface_[hint];
    if (f < 0 && !s.guarded)
        for (int v : vface_)
            if (v >= 0) {
                f = v;
                break;
            }
    if (f < 0) return false;
    // Face f in the frame where p sits at p: corner k at pos + o + (tx, ty).
    const Face* F = &faces_[f];
    int tx = int(std::lround(p.x - (pos_[F->v[0]].x + F->ox[0])));
    int ty = int(std::lround(p.y - (pos_[F->v[0]].y + F->oy[0])));
    XY q{p.x, p.y};
    auto corner = [&](const Face& G, int k, int gx, int gy) {
        return MakeCorner(G.v[k], G.ox[k] + gx, G.oy[k] + gy);
    };
    // The frame shift of neighbour g of face (G, gx, gy) across edge e.
    auto neighbourShift = [&](const Face& G, int gx, int gy, int e, int* nx, int* ny) {
        int u = G.v[(e + 1) % 3];
        const Face& H = faces_[G.nb[e]];
        int j = CornerOf(H, u);
        *nx = gx + G.ox[(e + 1) % 3] - H.ox[j];
        *ny = gy + G.oy[(e + 1) % 3] - H.oy[j];
    };
    // A face whose circle contains p (FPO's target is a face's circumcentre) starts the
    // cavity directly: no point location.
    if (start >= 0) {
        if (faces_[start].v[0] < 0) return false;
        const Face& S = faces_[start];
        int sx = int(std::lround(p.x - (pos_[S.v[0]].x + S.ox[0])));
        int sy = int(std::lround(p.y - (pos_[S.v[0]].y + S.oy[0])));
        Corner c[3] = {corner(S, 0, sx, sy), corner(S, 1, sx, sy), corner(S, 2, sx, sy)};
        if (InCircle(c[0], c[1], c[2], q) > 0) f = start, F = &S, tx = sx, ty = sy;
        else if (s.guarded) return false;  // no walks far afield in parallel
        else start = -1;
    }
    int steps = 0;
    // Guarded: only a short walk (putting a point back into its hole).
    int maxSteps = s.guarded ? 2 * kMaxHole : 4 * int(faces_.size()) + 16;
    for (; start < 0;) {
        if (++steps > maxSteps) return false;
        Corner c[3] = {corner(*F, 0, tx, ty), corner(*F, 1, tx, ty), corner(*F, 2, tx, ty)};
        int cross = -1;
        for (int e = 0; e < 3 && cross < 0; ++e)
            if (Orient(c[(e + 1) % 3], c[(e + 2) % 3], q) < 0) cross = e;
        if (cross < 0) {
            for (int k = 0; k < 3; ++k)
                if (c[k].x == q.x && c[k].y == q.y) {
                    *coincides = true;
                    return false;
                }
            break;
        }
        int nx, ny;
        neighbourShift(*F, tx, ty, cross, &nx, &ny);
        f = F->nb[cross];
        F = &faces_[f];
        tx = nx, ty = ny;
    }
    // Bowyer-Watson cavity: the faces whose circumcircle contains p, grown from f.
    uint64_t stamp = s.stamp++;
    s.cavity.assign(1, f), s.cavityTx.assign(1, tx), s.cavityTy.assign(1, ty);
    faces_[f].stamp = stamp;
    s.boundary.clear();
    for (size_t h = 0; h < s.cavity.size(); ++h) {
        const Face& G = faces_[s.cavity[h]];
        int gx = s.cavityTx[h], gy = s.cavityTy[h];
        for (int e = 0; e < 3; ++e) {
            int g = G.nb[e];
            int nx, ny;
            neighbourShift(G, gx, gy, e, &nx, &ny);
            const Face& H = faces_[g];
            if (H.stamp == stamp) {  // in the cavity already (in the same frame)
                for (size_t u = 0; u < s.cavity.size(); ++u)
                    if (s.cavity[u] == g && (s.cavityTx[u] != nx || s.cavityTy[u] != ny)) return false;
                continue;
            }
            Corner hc[3] = {corner(H, 0, nx, ny), corner(H, 1, nx, ny), corner(H, 2, nx, ny)};
            if (InCircle(hc[0], hc[1], hc[2], q) > 0) {
                if (s.cavity.size() >= size_t(kMaxHole)) return false;
                H.stamp = stamp;
                s.cavity.push_back(g), s.cavityTx.push_back(nx), s.cavityTy.push_back(ny);
            } else {
                int m = H.nb[0] == s.cavity[h] ? 0 : H.nb[1] == s.cavity[h] ? 1 : H.nb[2] == s.cavity[h] ? 2 : -1;
                if (m < 0) return false;
                s.boundary.push_back({corner(G, (e + 1) % 3, gx, gy), corner(G, (e + 2) % 3, gx, gy), g, m});
            }
        }
    }
    // Faces rejected from one cavity face may have been added from another later: drop
    // boundary edges whose outer face ended up in the cavity.
    size_t nb = 0;
    for (size_t e = 0; e < s.boundary.size(); ++e)
        if (faces_[s.boundary[e].outer].stamp != stamp) s.boundary[nb++] = s.boundary[e];
    s.boundary.resize(nb);
    int nn = int(s.boundary.size());
    if (nn != int(s.cavity.size()) + 2 || nn > kMaxHole) return false;
    if (s.guarded) {
        if (int(s.free.size()) < 2) return false;
        // The hole's triangles that stay must be within the guard too.
        for (int t = 0; t < s.holeFaces; ++t) {
            const Face& H = faces_[s.starFaces[t]];
            if (H.stamp != stamp && !(H.r2 <= s.maxRadius2)) return false;
        }
    }
    // New faces (i, a, b) per boundary edge; check before changing anything.
    Corner ci{i, 0, 0, p.x, p.y};
    Point2d saved = pos_[i];
    pos_[i] = p;
    s.tris.clear();
    for (const Edge& e : s.boundary) {
        Tri t{{0, 0, 0}, 0, 0, {0, 0}};
        if (Orient(e.a, e.b, q) <= 0 || !SetCircle(ci, e.a, e.b, s, &t.r2, &t.rad2, &t.centre)) {
            pos_[i] = saved;
            return false;
        }
        s.tris.push_back(t);
    }
    // Commit.
    int ids[kMaxHole];
    for (int t = 0; t < nn; ++t) ids[t] = t < int(s.cavity.size()) ? s.cavity[t] : NewFace(s);
    for (int t = 0; t < nn; ++t) {
        const Edge& e = s.boundary[t];
        Face& N = faces_[ids[t]];
        N.v[0] = i, N.v[1] = e.a.v, N.v[2] = e.b.v;
        N.ox[0] = 0, N.oy[0] = 0;
        N.ox[1] = int8_t(e.a.ox), N.oy[1] = int8_t(e.a.oy);
        N.ox[2] = int8_t(e.b.ox), N.oy[2] = int8_t(e.b.oy);
        N.r2 = s.tris[t].rad2, N.allowed = s.tris[t].r2 >= 0, N.centre = s.tris[t].centre;
        if (!s.guarded) bound2_ = std::max(bound2_, s.tris[t].rad2);
        N.stamp = 0;
        N.nb[0] = e.outer;
        faces_[e.outer].nb[e.outerEdge] = ids[t];
        N.nb[1] = N.nb[2] = -1;
        for (int u = 0; u < nn; ++u) {
            if (s.boundary[u].a.v == e.b.v) N.nb[1] = ids[u];  // edge (b, i)
            if (s.boundary[u].b.v == e.a.v) N.nb[2] = ids[u];  // edge (i, a)
        }
        vface_[e.a.v] = ids[t];
        vface_[e.b.v] = ids[t];
    }
    vface_[i] = ids[0];
    return true;
}

}  // namespace tessera::pointsets::detail
