// The flat toroidal Delaunay triangulation of FPO's inner loop (see torus_delaunay.h).
#include "torus_delaunay.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>

namespace tessera::pointsets::detail {

namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using KPoint = Kernel::Point_2;

// Circles of radius >= 0.2 are out of the flat triangulation's scope (see the header).
constexpr double kMaxRadius2 = 0.2 * 0.2;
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
    free_.clear();
    faces_.reserve(faces.size() + 64);
    for (const ExportedFace& e : faces) {
        Face f;
        for (int k = 0; k < 3; ++k) {
            if (e.v[k] < 0 || e.v[k] >= int(pos_.size())) return false;
            f.v[k] = e.v[k], f.nb[k] = e.nb[k];
            f.ox[k] = e.ox[k] - e.ox[0], f.oy[k] = e.oy[k] - e.oy[0];
        }
        if (f.v[0] == f.v[1] || f.v[1] == f.v[2] || f.v[0] == f.v[2]) return false;
        f.stamp = 0;
        Corner c[3];
        for (int k = 0; k < 3; ++k) c[k] = MakeCorner(f.v[k], f.ox[k], f.oy[k]);
        double r2;
        SetCircle(c[0], c[1], c[2], &r2, &f.centre);
        if (r2 == -2) return false;
        f.r2 = r2;
        int id = int(faces_.size());
        faces_.push_back(f);
        for (int k = 0; k < 3; ++k) vface_[f.v[k]] = id;
    }
    for (int v : vface_)
        if (v < 0) return false;
    return true;
}

TorusDelaunay::Corner TorusDelaunay::MakeCorner(int v, int ox, int oy) const {
    return {v, ox, oy, pos_[v].x + double(ox), pos_[v].y + double(oy)};
}

// r2 = -2: the circle is too large (or degenerate) for the flat triangulation; -1: centre
// disallowed.
void TorusDelaunay::SetCircle(const Corner& a, const Corner& b, const Corner& c, double* r2,
                              Point2d* centre) const {
    int v[3] = {a.v, b.v, c.v}, ox[3] = {a.ox, b.ox, c.ox}, oy[3] = {a.oy, b.oy, c.oy};
    Point2d p[3] = {pos_[a.v], pos_[b.v], pos_[c.v]};
    if (!CanonicalCircle(v, p, ox, oy, centre, r2) || !(*r2 < kMaxRadius2)) {
        *r2 = -2;
        return;
    }
    if (disallowed_ && disallowed_->Contains(*centre)) *r2 = -1;
}

int TorusDelaunay::CornerOf(const Face& f, int v) const {
    return f.v[0] == v ? 0 : f.v[1] == v ? 1 : 2;
}

int TorusDelaunay::NewFace() {
    if (!free_.empty()) {
        int f = free_.back();
        free_.pop_back();
        return f;
    }
    faces_.emplace_back();
    faces_.back().stamp = 0;
    return int(faces_.size()) - 1;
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
    unsigned stamp = ++stamp_;
    if (stamp == 0) {
        for (const Face& f : faces_) f.stamp = 0;
        stamp = ++stamp_;
    }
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
                if (F.r2 >= 0 && (best < 0 || BetterCircle(F.r2, F.centre, best, *centre)))
                    best = F.r2, *centre = F.centre, *hint = i;
            }
            f = next;
        } while (f != f0);
    }
    return best;
}

bool TorusDelaunay::GatherStar(int i) {
    ring_.clear(), starFaces_.clear(), outer_.clear(), outerEdge_.clear();
    int f0 = vface_[i], f = f0;
    do {
        const Face& F = faces_[f];
        int k = CornerOf(F, i), a = (k + 1) % 3;
        ring_.push_back(MakeCorner(F.v[a], F.ox[a] - F.ox[k], F.oy[a] - F.oy[k]));
        starFaces_.push_back(f);
        int g = F.nb[k];
        const Face& G = faces_[g];
        int m = G.nb[0] == f ? 0 : G.nb[1] == f ? 1 : G.nb[2] == f ? 2 : -1;
        if (m < 0 || int(ring_.size()) > kMaxHole) return false;
        outer_.push_back(g), outerEdge_.push_back(m);
        f = F.nb[a];
    } while (f != f0);
    return ring_.size() >= 3;
}

bool TorusDelaunay::TriangulateChain(const int* chain, int m, int depth) {
    if (depth > kMaxHole) return false;
    if (m == 3) {
        Tri t{{chain[0], chain[1], chain[2]}, 0, {0, 0}};
        tris_.push_back(t);
        return true;
    }
    const Corner &a = ring_[chain[0]], &b = ring_[chain[1]];
    int best = -1;
    for (int j = 2; j < m; ++j) {
        const Corner& d = ring_[chain[j]];
        if (Orient(a, b, d) <= 0) continue;
        if (best < 0 || InCircle(a, b, ring_[chain[best]], d) > 0) best = j;
    }
    if (best < 0) return false;
    Tri t{{chain[0], chain[1], chain[best]}, 0, {0, 0}};
    tris_.push_back(t);
    if (best >= 3 && !TriangulateChain(chain + 1, best, depth + 1)) return false;
    if (best <= m - 2) {
        int sub[kMaxHole + 1];
        int s = 0;
        for (int j = best; j < m; ++j) sub[s++] = chain[j];
        sub[s++] = chain[0];
        if (!TriangulateChain(sub, s, depth + 1)) return false;
    }
    return true;
}

bool TorusDelaunay::TriangulateHole() {
    tris_.clear();
    int k = int(ring_.size());
    int chain[kMaxHole + 1];
    for (int j = 0; j < k; ++j) chain[j] = j;
    if (!TriangulateChain(chain, k, 0) || int(tris_.size()) != k - 2) return false;
    for (Tri& t : tris_) {
        SetCircle(ring_[t.c[0]], ring_[t.c[1]], ring_[t.c[2]], &t.r2, &t.centre);
        if (t.r2 == -2) return false;
    }
    return true;
}

void TorusDelaunay::CommitHole(int i) {
    int k = int(ring_.size());
    // k star faces become the k - 2 triangles of the hole.
    int nt = int(tris_.size());
    int ids[kMaxHole];
    for (int t = 0; t < nt; ++t) ids[t] = starFaces_[t];
    for (int t = nt; t < k; ++t) free_.push_back(starFaces_[t]);
    for (int t = 0; t < nt; ++t) {
        Face& F = faces_[ids[t]];
        const Tri& T = tris_[t];
        const Corner& c0 = ring_[T.c[0]];
        for (int m = 0; m < 3; ++m) {
            const Corner& c = ring_[T.c[m]];
            F.v[m] = c.v, F.ox[m] = c.ox - c0.ox, F.oy[m] = c.oy - c0.oy;
        }
        F.r2 = T.r2, F.centre = T.centre;
        F.stamp = 0;
        for (int m = 0; m < 3; ++m) {
            int p = T.c[(m + 1) % 3], q = T.c[(m + 2) % 3];
            if (q == (p + 1) % k) {  // a side of the polygon: the outer face
                F.nb[m] = outer_[p];
                faces_[outer_[p]].nb[outerEdge_[p]] = ids[t];
            } else {
                F.nb[m] = -1;
                for (int u = 0; u < nt && F.nb[m] < 0; ++u) {
                    if (u == t) continue;
                    const Tri& U = tris_[u];
                    for (int e = 0; e < 3; ++e)
                        if (U.c[e] == q && U.c[(e + 1) % 3] == p) F.nb[m] = ids[u];
                }
            }
        }
        for (int m = 0; m < 3; ++m) vface_[F.v[m]] = ids[t];
    }
    vface_[i] = -1;
}

bool TorusDelaunay::Remove(int i) {
    if (vface_[i] < 0 || !GatherStar(i) || !TriangulateHole()) return false;
    CommitHole(i);
    return true;
}

bool TorusDelaunay::LocalMove(int i, bool* moved) {
    *moved = false;
    if (vface_[i] < 0 || !GatherStar(i) || !TriangulateHole()) return false;
    // i's nearest neighbour.
    double dx2 = 1e300;
    const Face& S = faces_[starFaces_[0]];
    int k0 = CornerOf(S, i);
    for (const Corner& c : ring_)
        dx2 = std::min(dx2, UnwrappedDistance2(pos_[i], 0, 0, pos_[c.v], c.ox, c.oy));
    (void)k0;
    // The hole's triangles, then the unchanged faces around the ring vertices (not i's star).
    double best = -1;
    Point2d centre{0, 0};
    int hint = -1;
    for (const Tri& t : tris_)
        if (t.r2 >= 0 && (best < 0 || BetterCircle(t.r2, t.centre, best, centre)))
            best = t.r2, centre = t.centre, hint = ring_[t.c[0]].v;
    unsigned stamp = ++stamp_;
    if (stamp == 0) {
        for (const Face& f : faces_) f.stamp = 0;
        stamp = ++stamp_;
    }
    for (int f : starFaces_) faces_[f].stamp = stamp;
    for (const Corner& c : ring_) {
        int f0 = vface_[c.v], f = f0;
        do {
            const Face& F = faces_[f];
            int k = CornerOf(F, c.v);
            if (F.stamp != stamp) {
                F.stamp = stamp;
                if (F.r2 >= 0 && (best < 0 || BetterCircle(F.r2, F.centre, best, centre)))
                    best = F.r2, centre = F.centre, hint = c.v;
            }
            f = F.nb[(k + 1) % 3];
        } while (f != f0);
    }
    if (!(best > dx2) || centre == pos_[i]) return true;  // stays: nothing to change
    CommitHole(i);
    bool coincides = false;
    if (Insert(i, centre, hint, &coincides)) {
        *moved = true;
        return true;
    }
    // Put i back where it was (always possible: its old star is the hole's complement).
    Point2d x = pos_[i];
    if (Insert(i, x, ring_.empty() ? -1 : ring_[0].v, &coincides)) return coincides ? false : true;
    return false;
}

bool TorusDelaunay::Insert(int i, Point2d p, int hint, bool* coincides) {
    *coincides = false;
    // Start: a face of the hint vertex (or any live face).
    int f = -1;
    if (hint >= 0 && vface_[hint] >= 0) f = vface_[hint];
    if (f < 0)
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
    int steps = 0;
    for (;;) {
        if (++steps > 4 * int(faces_.size()) + 16) return false;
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
    unsigned stamp = ++stamp_;
    if (stamp == 0) {
        for (const Face& g : faces_) g.stamp = 0;
        stamp = ++stamp_;
    }
    cavity_.assign(1, f), cavityTx_.assign(1, tx), cavityTy_.assign(1, ty);
    faces_[f].stamp = stamp;
    boundary_.clear();
    for (size_t h = 0; h < cavity_.size(); ++h) {
        const Face& G = faces_[cavity_[h]];
        int gx = cavityTx_[h], gy = cavityTy_[h];
        for (int e = 0; e < 3; ++e) {
            int g = G.nb[e];
            int nx, ny;
            neighbourShift(G, gx, gy, e, &nx, &ny);
            const Face& H = faces_[g];
            if (H.stamp == stamp) {
                // Already in the cavity (the same frame, or the triangulation is too small).
                bool inCavity = false;
                for (size_t u = 0; u < cavity_.size(); ++u)
                    if (cavity_[u] == g) {
                        inCavity = true;
                        if (cavityTx_[u] != nx || cavityTy_[u] != ny) return false;
                    }
                if (inCavity) continue;
            }
            Corner hc[3] = {corner(H, 0, nx, ny), corner(H, 1, nx, ny), corner(H, 2, nx, ny)};
            if (InCircle(hc[0], hc[1], hc[2], q) > 0) {
                if (H.stamp == stamp) return false;
                if (cavity_.size() >= size_t(kMaxHole)) return false;
                H.stamp = stamp;
                cavity_.push_back(g), cavityTx_.push_back(nx), cavityTy_.push_back(ny);
            } else {
                int m = H.nb[0] == cavity_[h] ? 0 : H.nb[1] == cavity_[h] ? 1 : H.nb[2] == cavity_[h] ? 2 : -1;
                if (m < 0) return false;
                boundary_.push_back({corner(G, (e + 1) % 3, gx, gy), corner(G, (e + 2) % 3, gx, gy), g, m});
            }
        }
    }
    // Faces rejected from one cavity face may have been added from another later: drop
    // boundary edges whose outer face ended up in the cavity.
    size_t nb = 0;
    for (size_t e = 0; e < boundary_.size(); ++e) {
        bool inside = false;
        for (int c : cavity_) inside = inside || c == boundary_[e].outer;
        if (!inside) boundary_[nb++] = boundary_[e];
    }
    boundary_.resize(nb);
    int nn = int(boundary_.size());
    if (nn != int(cavity_.size()) + 2) return false;
    // New faces (i, a, b) per boundary edge; check before changing anything.
    Corner ci{i, 0, 0, p.x, p.y};
    Point2d saved = pos_[i];
    pos_[i] = p;
    tris_.clear();
    for (const Edge& e : boundary_) {
        if (Orient(e.a, e.b, q) <= 0) {
            pos_[i] = saved;
            return false;
        }
        Tri t{{0, 0, 0}, 0, {0, 0}};
        SetCircle(ci, e.a, e.b, &t.r2, &t.centre);
        if (t.r2 == -2) {
            pos_[i] = saved;
            return false;
        }
        tris_.push_back(t);
    }
    // Commit.
    int ids[kMaxHole + 2];
    for (int t = 0; t < nn; ++t) ids[t] = t < int(cavity_.size()) ? cavity_[t] : NewFace();
    for (int t = 0; t < nn; ++t) {
        const Edge& e = boundary_[t];
        Face& N = faces_[ids[t]];
        N.v[0] = i, N.v[1] = e.a.v, N.v[2] = e.b.v;
        N.ox[0] = 0, N.oy[0] = 0;
        N.ox[1] = e.a.ox, N.oy[1] = e.a.oy;
        N.ox[2] = e.b.ox, N.oy[2] = e.b.oy;
        N.r2 = tris_[t].r2, N.centre = tris_[t].centre;
        N.stamp = 0;
        N.nb[0] = e.outer;
        faces_[e.outer].nb[e.outerEdge] = ids[t];
        N.nb[1] = N.nb[2] = -1;
        for (int u = 0; u < nn; ++u) {
            if (boundary_[u].a.v == e.b.v) N.nb[1] = ids[u];  // edge (b, i)
            if (boundary_[u].b.v == e.a.v) N.nb[2] = ids[u];  // edge (i, a)
        }
        vface_[e.a.v] = ids[t];
        vface_[e.b.v] = ids[t];
    }
    vface_[i] = ids[0];
    return true;
}

}  // namespace tessera::pointsets::detail
