// The only translation unit of tessera::pointsets that includes CGAL (compile time: CGAL
// headers are heavy; everything else talks to the triangulation through PeriodicDelaunay).
#include "periodic_delaunay.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Periodic_2_Delaunay_triangulation_2.h>
#include <CGAL/Periodic_2_Delaunay_triangulation_traits_2.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/Spatial_sort_traits_adapter_2.h>
#include <CGAL/property_map.h>
#include <CGAL/spatial_sort.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>

namespace tessera::pointsets::detail {

namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Gt = CGAL::Periodic_2_Delaunay_triangulation_traits_2<Kernel>;
using Vb = CGAL::Triangulation_vertex_base_with_info_2<int, Gt,
                                                       CGAL::Periodic_2_triangulation_vertex_base_2<Gt>>;
// Faces carry a visit stamp so that a query can visit each triangle once (0 for new faces)
// and their circumcircle, computed on first use. FPO asks for the same triangles' circles
// again and again (every vertex of a changed star is re-scored). CGAL's removal reuses
// faces (flips set vertices in place), so the cache remembers the corners it was computed
// for (vertices and periodic offsets) and is recomputed when they differ.
struct VisitStamp {
    unsigned v = 0;
    signed char state = 0;  // 0: not computed, 1: circle with centre allowed, -1: none
    double r2 = 0;
    Point2d centre{0, 0};  // wrapped into [0,1)^2
    const void* corner[3] = {nullptr, nullptr, nullptr};
    int offset[3] = {0, 0, 0};
    int id = 0;  // index in Export
};
using Fb = CGAL::Triangulation_face_base_with_info_2<VisitStamp, Gt,
                                                     CGAL::Periodic_2_triangulation_face_base_2<Gt>>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using CgalTriangulation = CGAL::Periodic_2_Delaunay_triangulation_2<Gt, Tds>;
// Exposes the dummy-point insertion that CGAL's own range insertion uses.
class Triangulation : public CgalTriangulation {
  public:
    explicit Triangulation(const Iso_rectangle& domain) : CgalTriangulation(domain) {}
    using CgalTriangulation::insert_dummy_points;
};
using Vertex_handle = Triangulation::Vertex_handle;
using Face_handle = Triangulation::Face_handle;
using CgalPoint = Triangulation::Point;
}  // namespace

struct PeriodicDelaunay::Impl {
    Triangulation tr{Triangulation::Iso_rectangle(0, 0, 1, 1)};
    std::vector<Vertex_handle> vertex;  // by index; null when removed
    std::vector<Point2d> position;
    mutable unsigned stamp = 0;
    bool legacy = false;

    Vertex_handle Original(Vertex_handle v) const { return tr.get_original_vertex(v); }

    // The three corners of f unwrapped so that corner `k` sits at `anchor`.
    void Corners(Face_handle f, int k, Point2d anchor, StarTriangle* t) const {
        CgalPoint pk = tr.point(f, k);
        double ox = anchor.x - pk.x(), oy = anchor.y - pk.y();
        for (int j = 0; j < 3; ++j) {
            int c = (k + j) % 3;
            CgalPoint p = tr.point(f, c);
            t->index[j] = Original(f->vertex(c))->info();
            t->p[j] = {p.x() + ox, p.y() + oy};
        }
    }
};

PeriodicDelaunay::PeriodicDelaunay() : impl_(std::make_unique<Impl>()) {}
PeriodicDelaunay::~PeriodicDelaunay() = default;

bool PeriodicDelaunay::Build(const std::vector<Point2d>& points, std::string* error) {
    Impl& m = *impl_;
    m.tr.clear();
    m.vertex.assign(points.size(), Vertex_handle());
    m.position = points;
    // Same scheme as CGAL's range insertion (dummy points make the triangulation 1-sheeted
    // from the start), but one point at a time so every vertex gets its index.
    std::vector<Vertex_handle> dummies = m.tr.insert_dummy_points();
    for (Vertex_handle d : dummies) d->info() = -1;
    std::set<Vertex_handle> dummySet(dummies.begin(), dummies.end());
    std::vector<std::size_t> order(points.size());
    std::iota(order.begin(), order.end(), std::size_t(0));
    std::vector<CgalPoint> cp;
    cp.reserve(points.size());
    for (const Point2d& p : points) cp.emplace_back(p.x, p.y);
    using SortTraits =
        CGAL::Spatial_sort_traits_adapter_2<Kernel, CGAL::Pointer_property_map<CgalPoint>::type>;
    CGAL::spatial_sort(order.begin(), order.end(), SortTraits(CGAL::make_property_map(cp)));
    Face_handle hint;
    for (std::size_t oi : order) {
        int i = int(oi);
        Triangulation::Locate_type lt;
        int li;
        hint = m.tr.locate(cp[i], lt, li, hint);
        Vertex_handle v;
        if (lt == Triangulation::VERTEX) {
            v = m.Original(hint->vertex(li));
            if (v->info() != -1 || !dummySet.count(v)) {
                if (error)
                    *error = "points " + std::to_string(v->info()) + " and " + std::to_string(i) +
                             " coincide";
                return false;
            }
            dummySet.erase(v);
        } else {
            v = m.tr.insert(cp[i], lt, hint, li);
        }
        v->info() = i;
        m.vertex[i] = v;
        hint = v->face();
    }
    for (Vertex_handle d : dummySet) m.tr.remove(d);
    return true;
}

int PeriodicDelaunay::Size() const { return int(impl_->vertex.size()); }
bool PeriodicDelaunay::Present(int i) const { return impl_->vertex[i] != Vertex_handle(); }
Point2d PeriodicDelaunay::Position(int i) const { return impl_->position[i]; }
void PeriodicDelaunay::SetLegacyArithmetic(bool legacy) { impl_->legacy = legacy; }
bool PeriodicDelaunay::IsOneSheet() const { return impl_->tr.is_1_cover(); }

void PeriodicDelaunay::IncidentTriangles(int i, std::vector<StarTriangle>* triangles) const {
    const Impl& m = *impl_;
    triangles->clear();
    Vertex_handle v = m.vertex[i];
    auto fc = m.tr.incident_faces(v), done = fc;
    do {
        Face_handle f = fc;
        int k = f->index(v);
        StarTriangle t;
        m.Corners(f, k, m.position[i], &t);
        triangles->push_back(t);
    } while (++fc != done);
}

void PeriodicDelaunay::Neighbours(int i, std::vector<int>* index,
                                  std::vector<Point2d>* position) const {
    const Impl& m = *impl_;
    index->clear();
    position->clear();
    Vertex_handle v = m.vertex[i];
    // Around v counter-clockwise: in each incident face (ccw order), the corner ccw after v.
    auto fc = m.tr.incident_faces(v), done = fc;
    do {
        Face_handle f = fc;
        int k = f->index(v);
        StarTriangle t;
        m.Corners(f, k, m.position[i], &t);
        index->push_back(t.index[1]);
        position->push_back(t.p[1]);
    } while (++fc != done);
}

void PeriodicDelaunay::Ring(int i, std::vector<int>* index, double* nearest2) const {
    const Impl& m = *impl_;
    index->clear();
    Vertex_handle v = m.vertex[i];
    double best = 1e300;
    auto fc = m.tr.incident_faces(v), done = fc;
    do {
        Face_handle f = fc;
        int k = f->index(v), c = (k + 1) % 3;
        double d2;
        if (m.legacy) {
            CgalPoint pk = m.tr.point(f, k), pc = m.tr.point(f, c);
            double dx = pc.x() - pk.x(), dy = pc.y() - pk.y();
            d2 = dx * dx + dy * dy;
        } else {
            auto pk = m.tr.periodic_point(f, k), pc = m.tr.periodic_point(f, c);
            d2 = UnwrappedDistance2({pk.first.x(), pk.first.y()}, pk.second.x(), pk.second.y(),
                                    {pc.first.x(), pc.first.y()}, pc.second.x(), pc.second.y());
        }
        best = std::min(best, d2);
        index->push_back(m.Original(f->vertex(c))->info());
    } while (++fc != done);
    *nearest2 = best;
}

double PeriodicDelaunay::BestCircle(const std::vector<int>& vertices,
                                    const DisallowedRegion* disallowed, Point2d* centre,
                                    int* hint) const {
    const Impl& m = *impl_;
    unsigned stamp = ++m.stamp;
    if (stamp == 0) {  // wrapped around: clear all marks
        for (auto f = m.tr.faces_begin(); f != m.tr.faces_end(); ++f) f->info().v = 0;
        stamp = ++m.stamp;
    }
    double best = -1;
    for (int i : vertices) {
        Vertex_handle v = m.vertex[i];
        if (v == Vertex_handle()) continue;
        auto fc = m.tr.incident_faces(v), done = fc;
        do {
            Face_handle f = fc;
            if (f->info().v == stamp) continue;
            f->info().v = stamp;
            VisitStamp& info = f->info();
            bool same = info.state != 0;
            for (int k = 0; k < 3 && same; ++k)
                same = info.corner[k] == &*f->vertex(k) && info.offset[k] == f->offset(k);
            if (!same) {
                for (int k = 0; k < 3; ++k) info.corner[k] = &*f->vertex(k), info.offset[k] = f->offset(k);
                int vi[3], ox[3], oy[3];
                Point2d p[3];
                for (int k = 0; k < 3; ++k) {
                    auto pp = m.tr.periodic_point(f, k);
                    vi[k] = m.Original(f->vertex(k))->info();
                    p[k] = {pp.first.x(), pp.first.y()};
                    ox[k] = pp.second.x(), oy[k] = pp.second.y();
                }
                Point2d w;
                double r2;
                info.state = -1;
                bool ok;
                if (m.legacy) {  // the corners as CGAL's face holds them
                    CgalPoint a = m.tr.point(f, 0), b = m.tr.point(f, 1), c = m.tr.point(f, 2);
                    Point2d cc;
                    ok = Circumcircle({a.x(), a.y()}, {b.x(), b.y()}, {c.x(), c.y()}, &cc, &r2);
                    w = {cc.x - std::floor(cc.x), cc.y - std::floor(cc.y)};
                    if (w.x >= 1) w.x = 0;
                    if (w.y >= 1) w.y = 0;
                } else {
                    ok = CanonicalCircle(vi, p, ox, oy, &w, &r2);
                }
                if (ok && !(disallowed && disallowed->Contains(w)))
                    info.state = 1, info.r2 = r2, info.centre = w;
            }
            if (info.state < 0) continue;
            if (m.legacy ? info.r2 <= best : !(best < 0 || BetterCircle(info.r2, info.centre, best, *centre)))
                continue;
            best = info.r2, *centre = info.centre, *hint = i;
        } while (++fc != done);
    }
    return best;
}

bool PeriodicDelaunay::Export(std::vector<ExportedFace>* faces) const {
    const Impl& m = *impl_;
    faces->clear();
    if (!m.tr.is_1_cover()) return false;
    int id = 0;
    for (auto f = m.tr.faces_begin(); f != m.tr.faces_end(); ++f) f->info().id = id++;
    for (auto f = m.tr.faces_begin(); f != m.tr.faces_end(); ++f) {
        ExportedFace e;
        for (int k = 0; k < 3; ++k) {
            auto pp = m.tr.periodic_point(f, k);
            e.v[k] = m.Original(f->vertex(k))->info();
            e.nb[k] = f->neighbor(k)->info().id;
            e.ox[k] = pp.second.x(), e.oy[k] = pp.second.y();
        }
        faces->push_back(e);
    }
    return true;
}

void PeriodicDelaunay::Remove(int i) {
    Impl& m = *impl_;
    m.tr.remove(m.vertex[i]);
    m.vertex[i] = Vertex_handle();
}

bool PeriodicDelaunay::Insert(int i, Point2d p, int hint) {
    Impl& m = *impl_;
    Face_handle start;
    if (hint >= 0 && m.vertex[hint] != Vertex_handle()) start = m.vertex[hint]->face();
    CgalPoint q(p.x, p.y);
    Triangulation::Locate_type lt;
    int li;
    Face_handle f = m.tr.locate(q, lt, li, start);
    if (lt == Triangulation::VERTEX) return false;
    Vertex_handle v = m.tr.insert(q, lt, f, li);
    v->info() = i;
    m.vertex[i] = v;
    m.position[i] = p;
    return true;
}

}  // namespace tessera::pointsets::detail
