// Farthest-point optimisation: global (heap of circumradii), local, hybrid; restricted.
#include "tessera/pointsets/fpo.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <queue>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "periodic_delaunay.h"
#include "torus_delaunay.h"
#include "torus.h"

namespace tessera::pointsets {

using detail::Circumcircle;
using detail::PeriodicDelaunay;
using detail::StarTriangle;
using detail::TorusDelaunay;

namespace {

struct HeapEntry {
    double radius2;
    int vertex;
    uint32_t stamp;
    bool operator<(const HeapEntry& o) const {
        if (radius2 != o.radius2) return radius2 < o.radius2;
        return vertex > o.vertex;  // ties: lower index first (deterministic)
    }
};

class Optimizer {
  public:
    Optimizer(std::vector<Point2d>& points, const FpoOptions& options)
        : points_(points), options_(options), n_(int(points.size())) {}

    bool Run(FpoResult* result, std::string* error, const ProgressCallback& progress) {
        auto start = std::chrono::steady_clock::now();
        const DisallowedRegion* d = options_.disallowed;
        restricted_ = options_.fixedCount > 0 || (d && !d->Empty());
        double dmax = RestrictedMaxMindist(points_, options_.fixedCount, d);
        std::vector<Point2d> all = points_;
        if (d && !d->Empty()) {
            // Ghost vertices in the deep interior of D, away from every point: without them a
            // large empty D leaves huge triangles, CGAL falls back to its 9-sheeted covering
            // and converts back and forth as points move (the cost grew with D). They are
            // `depth` from D's boundary and from every point, so no empty circle of radius
            // below `depth` centred outside D and no local mindist below it changes.
            double depth = 3 * dmax;
            double spacing = std::min(0.1, std::max(dmax, std::sqrt(d->Area() / double(n_))));
            std::vector<Point2d> deep = d->DeepPoints(spacing, depth);
            detail::TorusGrid grid(points_, std::max(1, int(1.0 / depth)));
            for (const Point2d& g : deep) {
                bool near = false;
                grid.ForEachWithin(g, depth, [&](int, double) { near = true; });
                if (!near) all.push_back(g);
            }
        }
        if (!dt_.Build(all, error)) return false;
        total_ = int(all.size());
        // The flat triangulation takes over once CGAL's is 1-sheeted with small circles (any
        // well-spread set of more than a few dozen points); CGAL stays for the rest.
        std::vector<detail::ExportedFace> faces;
        dt_.SetLegacyArithmetic(options_.triangulation == FpoTriangulation::CgalLegacy);
        flat_ = options_.triangulation == FpoTriangulation::Flat && dt_.Export(&faces) &&
                flatDt_.Init(all, faces, d);
        // Over-relaxed local moves: the hybrid's local phase of unrestricted runs only (the
        // local variant from random points gets irregular enough to pass psi 0.45).
        bool overRelaxed = flat_ && !restricted_ && options_.variant == FpoVariant::Hybrid &&
                           options_.overRelaxation > 1;
        flatDt_.SetOverRelaxation(overRelaxed ? options_.overRelaxation : 1.0);
        FpoResult res;
        auto measure = [&](int it) {
            FpoIterationStats s;
            s.iteration = it;
            Measure(&s.mindist, &s.avgMindist);
            s.mindist /= dmax, s.avgMindist /= dmax;
            s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            res.history.push_back(s);
            return s;
        };
        FpoIterationStats last = measure(0);
        // Over-relaxed local moves spread the points well sooner: the hybrid switches earlier.
        double switchGain = overRelaxed ? options_.overRelaxedSwitchGain : options_.hybridSwitchGain;
        bool global = options_.variant != FpoVariant::Local;
        if (global) BuildHeap();
        int it = 0, stalled = 0, sinceBest = 0;
        double bestMindist = last.mindist;
        if (restricted_ && int(options_.fixedCount) >= n_) {  // nothing to move
            res.iterations = 0;
            res.mindist = last.mindist, res.avgMindist = last.avgMindist;
            if (result) *result = std::move(res);
            return true;
        }
        while (it < options_.maxIterations) {
            if (options_.targetMindist > 0 && last.mindist >= options_.targetMindist) break;
            if (flat_) flatDt_.RefreshRadiusBound();
            if (global || !flat_ || !options_.parallelStrips || !StripIteration())
                for (int i = int(options_.fixedCount); i < n_; ++i) MovePoint(i, global);
            ++it;
            FpoIterationStats s = measure(it);
            double gain = s.avgMindist - last.avgMindist;
            last = s;
            if (progress) {
                char buf[160];
                std::snprintf(buf, sizeof buf, "iteration %d  deltaX %.4f  avg %.4f  %s", it,
                              s.mindist, s.avgMindist, global ? "global" : "local");
                double f = double(it) / options_.maxIterations;
                if (options_.targetMindist > 0)
                    f = std::max(f, std::min(1.0, s.mindist / options_.targetMindist));
                progress(std::min(f, 1.0), buf);
            }
            // The average mindist is not strictly monotone (a moved point can shorten its new
            // neighbours' mindists), so a stall must persist a few iterations.
            stalled = gain < options_.minGain ? stalled + 1 : 0;
            if (stalled >= options_.minGainPatience) break;
            // Restricted: fixed points can make the target unreachable (a gap between them
            // that no movable point can fill well); stop once deltaX has stalled.
            if (s.mindist >= bestMindist + options_.restrictedMinGain)
                bestMindist = s.mindist, sinceBest = 0;
            else ++sinceBest;
            if (restricted_ && options_.restrictedPatience > 0 &&
                sinceBest >= options_.restrictedPatience)
                break;
            if (global && options_.variant == FpoVariant::Hybrid && gain < switchGain) global = false;
        }
        for (int i = 0; i < n_; ++i) points_[i] = Position(i);
        res.iterations = it;
        res.mindist = last.mindist;
        res.avgMindist = last.avgMindist;
        if (result) *result = std::move(res);
        return true;
    }

  private:
    // The triangulation in use: the flat one while it can, else CGAL's.
    Point2d Position(int i) const { return flat_ ? flatDt_.Position(i) : dt_.Position(i); }
    bool Present(int i) const { return flat_ ? flatDt_.Present(i) : dt_.Present(i); }
    void Ring(int i, std::vector<int>* index, double* nearest2) const {
        if (flat_) flatDt_.Ring(i, index, nearest2);
        else dt_.Ring(i, index, nearest2);
    }
    double BestCircle(const std::vector<int>& vertices, Point2d* centre, int* hint) const {
        return flat_ ? flatDt_.BestCircle(vertices, centre, hint)
                     : dt_.BestCircle(vertices, options_.disallowed, centre, hint);
    }

    // Over the points being optimised (restricted: the movable ones; their nearest neighbour
    // may be any point). The flat triangulation is read in parallel, the sum taken in order.
    void Measure(double* mindist, double* avg) {
        double mn = 1e300, sum = 0;
        int first = restricted_ ? int(options_.fixedCount) : 0;
        if (first >= n_) first = 0;
        local_.resize(n_);
        if (flat_) {
            tbb::parallel_for(tbb::blocked_range<int>(first, n_, 1024), [&](const tbb::blocked_range<int>& r) {
                std::vector<int> index;
                for (int i = r.begin(); i < r.end(); ++i) flatDt_.Ring(i, &index, &local_[i]);
            });
        } else {
            for (int i = first; i < n_; ++i) Ring(i, &ringIndex_, &local_[i]);
        }
        for (int i = first; i < n_; ++i) {
            double best = std::sqrt(local_[i]);
            mn = std::min(mn, best);
            sum += best;
        }
        *mindist = mn;
        *avg = sum / (n_ - first);
    }

    // One local iteration strip by strip (FpoOptions::parallelStrips): the torus is cut into G
    // horizontal strips (G even), the points are assigned to them by position at the start,
    // and the even strips are processed, then the odd ones; within a strip, in index order.
    // Strips of one parity are processed in parallel. Why that is safe and deterministic: let
    // rcap be the largest circumradius at the start. A move is refused (and the point left for
    // later) if it would leave a face with a larger circumradius (the hole of a removed point
    // may reach 2 rcap meanwhile: no empty circle grows more when one point goes), so every
    // face a move reads or writes has its corners within 8 rcap of the moved point (star 2,
    // target 4, cavity 6, the cavity's neighbours 8). With strips wider than 16 rcap, moves in
    // two strips of one parity touch disjoint faces and vertices: the result is that of the
    // strips one after the other, whatever the thread count. The refused points then move
    // serially, unguarded, strip by strip in index order. Returns false (nothing done) where
    // there would be fewer than 4 strips (below about 3500 points).
    bool StripIteration() {
        double rcap2 = flatDt_.MaxRadius2(), rcap = std::sqrt(rcap2);
        int G = 2 * int(std::floor(1.0 / (32.0 * rcap)));
        if (G >= 4 && !(1.0 / G > 16.0 * rcap)) G -= 2;
        if (G < 4) return false;
        strips_.resize(G);
        for (auto& st : strips_) st.clear();
        for (int i = int(options_.fixedCount); i < n_; ++i)
            strips_[std::min(G - 1, int(flatDt_.Position(i).y * G))].push_back(i);
        scratch_.resize(G / 2);
        deferred_.resize(G);
        for (int colour = 0; colour < 2; ++colour) {
            bool parallel = flat_ && flatDt_.MaxRadius2() <= rcap2;
            if (parallel) {
                uint64_t base = flatDt_.ReserveStamps(4 * uint64_t(total_) + 4);
                tbb::parallel_for(0, G / 2, [&](int h) {
                    int g = 2 * h + colour;
                    TorusDelaunay::Scratch& sc = scratch_[h];
                    sc.guarded = true;
                    sc.maxRadius2 = rcap2;
                    deferred_[g].clear();
                    for (int i : strips_[g]) {
                        sc.stamp = base + 4 * uint64_t(i);
                        bool moved;
                        if (!flatDt_.LocalMove(i, &moved, sc)) deferred_[g].push_back(i);
                    }
                });
                for (auto& sc : scratch_) flatDt_.Reclaim(sc);
            }
            for (int g = colour; g < G; g += 2)
                for (int i : parallel ? deferred_[g] : strips_[g]) MovePoint(i, false);
        }
        return true;
    }

    void Push(int v) {
        Point2d c;
        int hint;
        one_[0] = v;
        double r2 = BestCircle(one_, &c, &hint);
        ++stamp_[v];
        if (r2 > 0) heap_.push({r2, v, stamp_[v]});
    }

    void BuildHeap() {
        stamp_.assign(total_, 0);
        heap_ = {};
        for (int v = 0; v < total_; ++v)
            if (Present(v)) Push(v);
    }

    // The flat triangulation cannot go on (never seen for well-spread sets): CGAL's takes over
    // from the current positions (the same triangulation, so the same result follows).
    void LeaveFlat(bool global) {
        std::vector<Point2d> all(total_);
        for (int v = 0; v < total_; ++v) all[v] = flatDt_.Position(v);
        std::string error;
        dt_.Build(all, &error);
        flat_ = false;
        if (global) BuildHeap();
    }

    void MovePoint(int i, bool global) {
        if (flat_) {
            if (!global) {
                bool moved;
                if (flatDt_.LocalMove(i, &moved)) return;
            } else if (MoveGlobalFlat(i)) {
                return;
            }
            LeaveFlat(global);
        }
        MovePointCgal(i, global);
    }

    // The global step on the flat triangulation; false: it could not proceed (i is then
    // back where it was).
    bool MoveGlobalFlat(int i) {
        Point2d x = flatDt_.Position(i);
        double dx2;
        flatDt_.Ring(i, &ring_, &dx2);
        if (!flatDt_.Remove(i)) return false;
        double best = dx2;
        Point2d target = x;
        int hint = ring_[0];
        for (int r : ring_) Push(r);
        while (!heap_.empty()) {
            HeapEntry e = heap_.top();
            if (e.stamp != stamp_[e.vertex] || !flatDt_.Present(e.vertex)) {
                heap_.pop();
                continue;
            }
            if (e.radius2 > best) {
                one_[0] = e.vertex;
                Point2d c;
                int h;
                best = flatDt_.BestCircle(one_, &c, &h);
                target = c, hint = e.vertex;
            }
            break;
        }
        bool coincides = false;
        bool moved = !(target == x) && flatDt_.Insert(i, target, hint, &coincides);
        if (!moved && !(target == x) && !coincides) {  // the flat triangulation gave up
            flatDt_.Insert(i, x, ring_[0], &coincides);
            return false;
        }
        if (!moved && !flatDt_.Insert(i, x, ring_[0], &coincides)) return false;
        Push(i);
        flatDt_.Ring(i, &ring_, &dx2);
        for (int r : ring_) Push(r);
        if (heap_.size() > size_t(8 * total_ + 64)) BuildHeap();
        return true;
    }

    void MovePointCgal(int i, bool global) {
        Point2d x = dt_.Position(i);
        double dx2;
        dt_.Ring(i, &ring_, &dx2);
        dt_.Remove(i);
        double best = dx2;
        Point2d target = x;
        int hint = ring_.empty() ? -1 : ring_[0];
        if (global) {
            for (int r : ring_) Push(r);
            while (!heap_.empty()) {
                HeapEntry e = heap_.top();
                if (e.stamp != stamp_[e.vertex] || !dt_.Present(e.vertex)) {
                    heap_.pop();
                    continue;
                }
                if (e.radius2 > best) {
                    one_[0] = e.vertex;
                    Point2d c;
                    int h;
                    best = dt_.BestCircle(one_, options_.disallowed, &c, &h);
                    target = c, hint = e.vertex;
                }
                break;
            }
        } else {
            // Local: the triangles incident to x's former neighbours.
            Point2d c;
            int h;
            double r2 = dt_.BestCircle(ring_, options_.disallowed, &c, &h);
            if (r2 > best) best = r2, target = c, hint = h;
        }
        bool moved = !(target == x) && dt_.Insert(i, target, hint);
        if (!moved) dt_.Insert(i, x, ring_.empty() ? -1 : ring_[0]);
        if (global) {
            Push(i);
            dt_.Ring(i, &ring_, &dx2);
            for (int r : ring_) Push(r);
            if (heap_.size() > size_t(8 * total_ + 64)) BuildHeap();
        }
    }

    std::vector<Point2d>& points_;
    const FpoOptions& options_;
    int n_;
    int total_ = 0;  // vertices: the n points, then the ghosts
    bool restricted_ = false;
    PeriodicDelaunay dt_;
    TorusDelaunay flatDt_;
    bool flat_ = false;
    std::vector<double> local_;  // squared local mindists (Measure)
    std::vector<std::vector<int>> strips_;
    std::vector<TorusDelaunay::Scratch> scratch_;
    std::vector<std::vector<int>> deferred_;
    std::priority_queue<HeapEntry> heap_;
    std::vector<uint32_t> stamp_;
    std::vector<int> ringIndex_, ring_, one_ = std::vector<int>(1);
    std::vector<Point2d> ringPos_;
    std::vector<StarTriangle> tris_;
};

}  // namespace

bool FarthestPointOptimize(std::vector<Point2d>& points, const FpoOptions& options,
                           FpoResult* result, std::string* error, const ProgressCallback& progress) {
    if (points.size() < 3) {
        if (error) *error = "farthest-point optimisation needs at least 3 points";
        return false;
    }
    for (size_t i = 0; i < points.size(); ++i) {
        const Point2d& p = points[i];
        if (!(p.x >= 0 && p.x < 1 && p.y >= 0 && p.y < 1)) {
            if (error) *error = "point " + std::to_string(i) + " is outside [0,1)^2";
            return false;
        }
        if (options.disallowed && i >= options.fixedCount && options.disallowed->Contains(p)) {
            if (error) *error = "movable point " + std::to_string(i) + " lies in the disallowed region";
            return false;
        }
    }
    if (!(options.overRelaxation >= 1 && options.overRelaxation < 2)) {
        if (error) *error = "over-relaxation must be in [1, 2)";
        return false;
    }
    Optimizer opt(points, options);
    return opt.Run(result, error, progress);
}

}  // namespace tessera::pointsets
