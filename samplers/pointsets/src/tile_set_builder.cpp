// Point tile-set construction (thesis 4.5): a DAG of corner, edge and tile jobs on oneTBB.
#include "tessera/pointsets/tile_set_builder.h"

#include <tbb/task_arena.h>
#include <tbb/task_group.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <limits>
#include <mutex>

#include "tessera/pointsets/ccvt.h"
#include "tessera/pointsets/fpo.h"
#include "tessera/pointsets/generators.h"
#include "tessera/pointsets/metrics.h"
#include "tessera/pointsets/partition.h"
#include "tessera/pointsets/rank.h"
#include "tessera/pointsets/region.h"
#include "tessera/tiling/corner_tile.h"
#include "tessera/tiling/lattice_hash.h"

namespace tessera::pointsets {

using samplers::PointTile;
using samplers::PointTileSet;
using samplers::PointTileSetHeader;
using samplers::TileSetMethod;

namespace {

constexpr double kSqrt2 = 1.41421356237309504880;

double HalfWidth(double d) { return (1 + kSqrt2) * d / 2; }  // octagon half width h

// Job ids (seeds and digests): corners, horizontal edges, vertical edges, tiles.
enum JobKind : uint64_t { kCornerJob = 1, kHorizontalJob = 2, kVerticalJob = 3, kTileJob = 4 };
uint64_t JobSeed(uint64_t seed, JobKind kind, uint64_t id) {
    return tiling::MixBits(tiling::MixBits(seed ^ 0x7e55e7a5eedULL) + kind * 0x9e3779b97f4a7c15ULL +
                           id);
}

// Offset of p from c on a torus of side L, in [-L/2, L/2).
Point2d TorusOffset(Point2d p, Point2d c, double L) {
    auto w = [L](double v) {
        v -= L * std::floor(v / L + 0.5);
        return v >= L / 2 ? v - L : v;
    };
    return {w(p.x - c.x), w(p.y - c.y)};
}

Point2d Wrap(Point2d p, double L) {
    auto w = [L](double v) {
        v -= L * std::floor(v / L);
        return v >= L ? 0.0 : v;
    };
    return {w(p.x), w(p.y)};
}

// A negative offset whose tile-local form 1 + v would round to 1 becomes 0, so every stored
// coordinate is in [0, 1) and the point belongs to one tile only.
double Canonical(double v) { return (v < 0 && 1.0 + v >= 1.0) ? 0.0 : v; }

ConvexPolygon OctagonPolygon(Point2d c, double d, double scale) {
    const double h = HalfWidth(d), e = d / 2;
    const Point2d v[8] = {{h, -e}, {h, e}, {e, h}, {-e, h}, {-h, e}, {-h, -e}, {-e, -h}, {e, -h}};
    ConvexPolygon poly;
    for (const Point2d& o : v) poly.vertices.push_back({(c.x + o.x) * scale, (c.y + o.y) * scale});
    return poly;
}

ConvexPolygon RectPolygon(Point2d lo, Point2d hi, double scale) {
    return DisallowedRegion::Rectangle({lo.x * scale, lo.y * scale}, {hi.x * scale, hi.y * scale});
}

// The edge rectangle, `grow` longer at both ends (into the octagons).
ConvexPolygon HorizontalEdgePolygon(Point2d a, double d, double scale, double grow = 0) {
    const double h = HalfWidth(d) - grow;
    return RectPolygon({a.x + h, a.y - d / 2}, {a.x + 1 - h, a.y + d / 2}, scale);
}
ConvexPolygon VerticalEdgePolygon(Point2d a, double d, double scale, double grow = 0) {
    const double h = HalfWidth(d) - grow;
    return RectPolygon({a.x - d / 2, a.y + h}, {a.x + d / 2, a.y + 1 - h}, scale);
}

struct Optimization {
    TileSetMethod method;
    int pointsPerTile;
    const TileSetBuildOptions* options;
};

// Optimises points on a torus of side L (tile units); the first `fixed` stay put.
// `tileDensity` (tile interiors): CCVT samples at the density nt per tile (CcvtOptions::
// sampleDensity; otherwise spread over the area the points represent) and, with the improved
// step, the area polish.
bool Optimize(const Optimization& opt, std::vector<Point2d>& points, size_t fixed, double L,
              const DisallowedRegion* region, uint64_t seed, std::string* error,
              bool tileDensity = false) {
    const double s = 1.0 / L;
    for (Point2d& p : points) p = {p.x * s, p.y * s};
    bool ok;
    if (opt.method == TileSetMethod::Fpo) {
        FpoOptions o;
        o.targetMindist = 0;  // the fixed points set deltaX; stop on the gain
        // Edges and interiors (fixed points) use the restricted variant; corners the default.
        if (fixed > 0) o.variant = opt.options->restrictedFpoVariant;
        o.minGain = 1e-7;
        o.maxIterations = opt.options->fpoIterations;
        o.fixedCount = fixed;
        o.disallowed = region;
        // The shipped tile sets were built with the arithmetic of before issue 16; the flat
        // triangulation would be faster but gives other (equally good) bits.
        o.triangulation = FpoTriangulation::CgalLegacy;
        ok = FarthestPointOptimize(points, o, nullptr, error);
    } else {
        CcvtOptions o;
        o.samplesPerSite = opt.options->ccvtSamplesPerSite;
        o.maxIterations = opt.options->ccvtIterations;
        o.seed = seed;
        if (opt.options->ccvtThesisStep) {
            o.restrictedStep = CcvtRestrictedStep::Thesis;
            o.relaxation = 1.0;  // the thesis moves a site to its centroid
        }
        o.fixedCount = fixed;
        o.disallowed = region;
        if (tileDensity) o.sampleDensity = L * L * opt.pointsPerTile;
        // The improved step polishes the interior's Voronoi areas and spacing (ccvt.h,
        // areaPolishSteps).
        if (tileDensity && !opt.options->ccvtThesisStep) {
            // 40 steps with the spacing term 3 (docs/tilesets.md, Table 4.2: at C = 2, nt = 16,
            // seeds 1-3, spacing 0 gives E' 7.3e-3 and mean mindist 0.77; 1: 5.9e-3, 0.84;
            // 3: 6.5e-3, 0.851, measured before the repair and the density dmax; the thesis:
            // 7.34e-3, 0.849).
            o.areaPolishSteps = 40;
            o.areaPolishSpacing = 3;
        }
        ok = CapacityConstrainedOptimize(points, o, nullptr, error);
    }
    for (Point2d& p : points) p = {p.x * L, p.y * L};
    return ok;
}

// Uniform points on the L-torus outside `region` (scaled coordinates), seeded.
std::vector<Point2d> FillOutside(size_t n, double L, const DisallowedRegion& region,
                                 uint64_t seed) {
    tiling::SplitMix64 rng(seed);
    std::vector<Point2d> out;
    out.reserve(n);
    while (out.size() < n) {
        Point2d p{tiling::ToUnitDouble(rng.Next()), tiling::ToUnitDouble(rng.Next())};
        if (!region.Contains(p)) out.push_back({p.x * L, p.y * L});
    }
    return out;
}

class Builder {
  public:
    Builder(const TileSetBuildOptions& o, TileSetFrame* frame)
        : o_(o), C_(o.colors), nt_(o.pointsPerTile), frame_(*frame) {
        d_ = OctagonEdge(o.method, nt_, o.relativeEdge);
        frame_.edge = d_;
        frame_.corners.assign(size_t(C_), {});
        frame_.horizontal.assign(size_t(C_ * C_), {});
        frame_.vertical.assign(size_t(C_ * C_), {});
        opt_ = {o.method, nt_, &o_};
    }

    double Edge() const { return d_; }

    bool Corner(int c, std::string* error) {
        std::vector<Point2d> pts = RandomPoints(size_t(nt_), JobSeed(o_.seed, kCornerJob, c));
        if (!Optimize(opt_, pts, 0, 1.0, nullptr, JobSeed(o_.seed, kCornerJob, c) + 1, error))
            return Fail("corner " + std::to_string(c), error);
        std::vector<Point2d> cut;
        for (const Point2d& p : pts) {
            Point2d off = TorusOffset(p, {0, 0}, 1.0);
            if (InOctagon(off, d_)) cut.push_back({Canonical(off.x), Canonical(off.y)});
        }
        frame_.corners[size_t(c)] = std::move(cut);
        return true;
    }

    // Horizontal (a at x = 0, b at x = 1) or vertical (a at y = 0, b at y = 1) edge.
    bool Edge(bool horizontal, int a, int b, std::string* error) {
        const JobKind kind = horizontal ? kHorizontalJob : kVerticalJob;
        const uint64_t seed = JobSeed(o_.seed, kind, uint64_t(a * C_ + b));
        const double L = 2, s = 0.5;
        std::vector<Point2d> pts;
        std::vector<ConvexPolygon> polys;
        for (int i = 0; i < 2; ++i)
            for (int j = 0; j < 2; ++j) {
                const Point2d c{double(i), double(j)};
                const int colour = (horizontal ? i : j) == 0 ? a : b;
                for (const Point2d& off : frame_.corners[size_t(colour)])
                    pts.push_back(Wrap({c.x + off.x, c.y + off.y}, L));
                polys.push_back(OctagonPolygon(c, d_, s));
            }
        const size_t fixed = pts.size();
        const DisallowedRegion region(polys);
        const long long fill = 4LL * nt_ - (long long)fixed;
        if (fill < 3) return Fail("edge: nt too small for the octagons", error);
        for (const Point2d& p : FillOutside(size_t(fill), L, region, seed)) pts.push_back(p);
        if (!Optimize(opt_, pts, fixed, L, &region, seed + 1, error))
            return Fail(std::string(horizontal ? "horizontal" : "vertical") + " edge " +
                            std::to_string(a) + "-" + std::to_string(b),
                        error);
        std::vector<Point2d> cut;
        for (size_t k = fixed; k < pts.size(); ++k) {
            const Point2d off = TorusOffset(pts[k], {0, 0}, L);
            if (horizontal ? InHorizontalEdge(off, d_) : InVerticalEdge(off, d_))
                cut.push_back({Canonical(off.x), Canonical(off.y)});
        }
        (horizontal ? frame_.horizontal : frame_.vertical)[size_t(a * C_ + b)] = std::move(cut);
        return true;
    }

    // The points of the tile's frame that lie in the tile, tile-local.
    std::vector<Point2d> FrameInTile(const tiling::CornerColors& cc) const {
        std::vector<Point2d> out;
        for (const Point2d& o : frame_.corners[size_t(cc.sw())])
            if (o.x >= 0 && o.y >= 0) out.push_back({o.x, o.y});
        for (const Point2d& o : frame_.corners[size_t(cc.se())])
            if (o.x < 0 && o.y >= 0) out.push_back({1 + o.x, o.y});
        for (const Point2d& o : frame_.corners[size_t(cc.nw())])
            if (o.x >= 0 && o.y < 0) out.push_back({o.x, 1 + o.y});
        for (const Point2d& o : frame_.corners[size_t(cc.ne())])
            if (o.x < 0 && o.y < 0) out.push_back({1 + o.x, 1 + o.y});
        for (const Point2d& o : frame_.horizontal[size_t(cc.sw() * C_ + cc.se())])
            if (o.y >= 0) out.push_back({o.x, o.y});
        for (const Point2d& o : frame_.horizontal[size_t(cc.nw() * C_ + cc.ne())])
            if (o.y < 0) out.push_back({o.x, 1 + o.y});
        for (const Point2d& o : frame_.vertical[size_t(cc.sw() * C_ + cc.nw())])
            if (o.x >= 0) out.push_back({o.x, o.y});
        for (const Point2d& o : frame_.vertical[size_t(cc.se() * C_ + cc.ne())])
            if (o.x < 0) out.push_back({1 + o.x, o.y});
        return out;
    }

    bool Tile(int32_t index, PointTile* tile, std::string* error) {
        const tiling::CornerColors cc = tiling::TileCorners(index, C_);
        const uint64_t seed = JobSeed(o_.seed, kTileJob, uint64_t(index));
        const double L = 2, s = 0.5, h = HalfWidth(d_);
        const Point2d O{0.5, 0.5};
        std::vector<Point2d> local = FrameInTile(cc);
        if (int(local.size()) >= nt_)
            return Fail("tile " + std::to_string(index) + ": the frame alone holds " +
                            std::to_string(local.size()) + " points (nt too small)",
                        error);
        // The full frame, fixed, in the 2x2 domain.
        std::vector<Point2d> pts;
        std::vector<ConvexPolygon> polys;
        auto corner = [&](int colour, Point2d c) {
            for (const Point2d& o : frame_.corners[size_t(colour)]) pts.push_back({c.x + o.x, c.y + o.y});
            polys.push_back(OctagonPolygon(c, d_, s));
        };
        corner(cc.sw(), O);
        corner(cc.se(), {O.x + 1, O.y});
        corner(cc.nw(), {O.x, O.y + 1});
        corner(cc.ne(), {O.x + 1, O.y + 1});
        auto edge = [&](bool horizontal, int a, int b, Point2d c) {
            const auto& e = (horizontal ? frame_.horizontal : frame_.vertical)[size_t(a * C_ + b)];
            for (const Point2d& o : e) pts.push_back({c.x + o.x, c.y + o.y});
            // CCVT: the rectangle reaches d/4 into both octagons, so the region has no crack
            // where the two open polygons meet (a moved site was once left exactly on it:
            // outside both, inside the frame). FPO keeps the plain rectangle (its shipped bits).
            const double grow = opt_.method == TileSetMethod::Ccvt ? d_ / 4 : 0;
            polys.push_back(horizontal ? HorizontalEdgePolygon(c, d_, s, grow)
                                       : VerticalEdgePolygon(c, d_, s, grow));
        };
        edge(true, cc.sw(), cc.se(), O);
        edge(true, cc.nw(), cc.ne(), {O.x, O.y + 1});
        edge(false, cc.sw(), cc.nw(), O);
        edge(false, cc.se(), cc.ne(), {O.x + 1, O.y});
        // Everything outside the tile is disallowed (the two bands cover the 2x2 torus minus
        // [0.5, 1.5]^2; they overlap the frame, which does not matter).
        polys.push_back(RectPolygon({1.5, -0.5}, {2.5, 2.5}, s));
        polys.push_back(RectPolygon({0.5, 1.5}, {1.5, 2.5}, s));
        const DisallowedRegion region(polys);
        const size_t frameCount = pts.size();
        // Stand-ins outside the frame's bounding box: a hexagonal lattice of density nt.
        const double lo = O.x - h, hi = O.x + 1 + h;
        // FPO only: restricted CCVT spreads its samples over the area the points represent
        // (ccvt.h), so empty parts of D hold no samples and need no stand-ins.
        static const std::vector<Point2d> kNone;
        for (const Point2d& q : opt_.method == TileSetMethod::Fpo ? StandIns() : kNone) {
            const Point2d p{q.x * L, q.y * L};
            if (p.x > lo && p.x < hi && p.y > lo && p.y < hi) continue;
            pts.push_back(p);
        }
        const size_t fixed = pts.size();
        const size_t fill = size_t(nt_) - local.size();
        // Restarts: the interior is optimised from several seeded fills and the one whose
        // closest pair (interior against interior and frame) is widest is kept. That pair is
        // the tile's contribution to the set's deltaX; FPO itself raises the average mindist.
        std::vector<Point2d> best;
        double bestScore = -1;
        const int restarts = Restarts(o_);
        for (int r = 0; r < restarts; ++r) {
            const uint64_t trialSeed = r == 0 ? seed : tiling::MixBits(seed + uint64_t(r));
            std::vector<Point2d> trial(pts.begin(), pts.begin() + ptrdiff_t(fixed));
            tiling::SplitMix64 rng(trialSeed);
            // The later half of the restarts perturb the best interior so far (a basin hop of
            // a tenth of dmax) instead of starting afresh: large interiors gain more that way.
            if (r > 0 && 2 * r >= restarts) {
                const double a = 0.1 * MaxMindist(size_t(nt_));
                for (size_t k = fixed; k < best.size(); ++k) {
                    Point2d p{best[k].x + a * (2 * tiling::ToUnitDouble(rng.Next()) - 1),
                              best[k].y + a * (2 * tiling::ToUnitDouble(rng.Next()) - 1)};
                    if (region.Contains({p.x * s, p.y * s})) p = best[k];
                    trial.push_back(p);
                }
            }
            while (trial.size() < fixed + fill) {
                const Point2d p{O.x + tiling::ToUnitDouble(rng.Next()), O.y + tiling::ToUnitDouble(rng.Next())};
                if (!region.Contains({p.x * s, p.y * s})) trial.push_back(p);
            }
            if (!Optimize(opt_, trial, fixed, L, &region, trialSeed + 1, error, true))
                return Fail("tile " + std::to_string(index), error);
            const double score = restarts > 1 ? ClosestInteriorPair(trial, frameCount, fixed) : 0;
            if (score > bestScore) {
                bestScore = score;
                best = trial;
            }
        }
        pts = std::move(best);
        for (size_t k = fixed; k < pts.size(); ++k) {
            const Point2d p{pts[k].x - O.x, pts[k].y - O.y};
            // The restricted optimisers may leave a point on the frame's boundary (the thesis's
            // CCVT step stops sites where they meet D); computed in the optimiser's scaled
            // coordinates, that point can land a rounding error inside the frame here, so the
            // frame is tested shrunk by a relative 1e-9.
            if (!(p.x > 0 && p.x < 1 && p.y > 0 && p.y < 1) || InTileFrame(p, d_ * (1 - 1e-9)))
                return Fail("tile " + std::to_string(index) + ": an interior point left the interior",
                            error);
            local.push_back(p);
        }
        // Rank order (A.3) and partitions (A.2), on the tile as a unit torus.
        tile->index = index;
        tile->points = RankPoints(local, seed + 2);
        tile->partitions.clear();
        for (int K : PartitionSizes()) {
            PartitionResult part;
            if (!PartitionPoints(tile->points, nt_ / K, seed + 3 + uint64_t(K), &part, error))
                return Fail("tile " + std::to_string(index) + ": partition K=" + std::to_string(K),
                            error);
            std::vector<uint16_t> subset(part.subset.begin(), part.subset.end());
            tile->partitions.push_back(std::move(subset));
        }
        return true;
    }

    // The smallest distance from an interior point (pts[fixed..]) to any other interior or
    // frame point (pts[0, frameCount)); the stand-ins between are farther than the frame.
    static double ClosestInteriorPair(const std::vector<Point2d>& pts, size_t frameCount,
                                      size_t fixed) {
        double best = std::numeric_limits<double>::infinity();
        for (size_t k = fixed; k < pts.size(); ++k) {
            auto consider = [&](size_t j) {
                const double dx = pts[k].x - pts[j].x, dy = pts[k].y - pts[j].y;
                best = std::min(best, dx * dx + dy * dy);
            };
            for (size_t j = 0; j < frameCount; ++j) consider(j);
            for (size_t j = k + 1; j < pts.size(); ++j) consider(j);
        }
        return std::sqrt(best);
    }

    std::vector<int> PartitionSizes() const {
        std::vector<int> ks;
        for (int K : o_.partitionSizes)
            if (K >= 2 && K < nt_ && nt_ % K == 0 && nt_ / K <= 65536) ks.push_back(K);
        std::sort(ks.begin(), ks.end());
        ks.erase(std::unique(ks.begin(), ks.end()), ks.end());
        return ks;
    }

  private:
    // A hexagonal lattice of density about nt on the 2x2 domain (in unit-torus coordinates).
    const std::vector<Point2d>& StandIns() {
        std::call_once(standInsOnce_, [this] {
            const double spacing = MaxMindist(size_t(nt_)) / 2;  // on the unit torus of 4 nt
            int cols = std::max(2, int(std::lround(1 / spacing)));
            int rows = std::max(2, int(std::lround(1 / (spacing * std::sqrt(3.0) / 2))));
            rows += rows % 2;
            standIns_ = HexagonalLattice(cols, rows);
        });
        return standIns_;
    }

    static bool Fail(const std::string& what, std::string* error) {
        if (error) *error = what + (error->empty() ? "" : ": " + *error);
        return false;
    }

    const TileSetBuildOptions& o_;
    int C_, nt_;
    double d_ = 0;
    TileSetFrame& frame_;
    Optimization opt_{};
    std::once_flag standInsOnce_;
    std::vector<Point2d> standIns_;
};

}  // namespace

int Restarts(const TileSetBuildOptions& o) {
    return o.restarts > 0 ? o.restarts : (o.method == TileSetMethod::Fpo ? 16 : 1);
}

double OctagonEdge(TileSetMethod method, int pointsPerTile, double relativeEdge) {
    const double rel = relativeEdge > 0 ? relativeEdge : (method == TileSetMethod::Fpo ? 0.925 : 0.75);
    return rel * MaxMindist(size_t(pointsPerTile));
}

bool InOctagon(Point2d o, double d) {
    const double h = HalfWidth(d);
    const double ax = std::fabs(o.x), ay = std::fabs(o.y);
    return ax < h && ay < h && ax + ay < h + d / 2;
}

bool InHorizontalEdge(Point2d o, double d) {
    const double h = HalfWidth(d);
    return o.x > h && o.x < 1 - h && std::fabs(o.y) < d / 2;
}

bool InVerticalEdge(Point2d o, double d) { return InHorizontalEdge({o.y, o.x}, d); }

bool InTileFrame(Point2d p, double d) {
    for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j)
            if (InOctagon({p.x - i, p.y - j}, d)) return true;
    return InHorizontalEdge(p, d) || InHorizontalEdge({p.x, p.y - 1}, d) ||
           InVerticalEdge(p, d) || InVerticalEdge({p.x - 1, p.y}, d);
}

uint64_t FrameDigest(const TileSetFrame& frame) {
    uint64_t h = 1469598103934665603ull;
    auto bytes = [&](const void* p, size_t n) {
        const unsigned char* c = static_cast<const unsigned char*>(p);
        for (size_t i = 0; i < n; ++i) h = (h ^ c[i]) * 1099511628211ull;
    };
    auto list = [&](const std::vector<std::vector<Point2d>>& regions) {
        for (const auto& r : regions) {
            const uint64_t n = r.size();
            bytes(&n, sizeof n);
            for (const Point2d& p : r) bytes(&p, sizeof p);
        }
    };
    bytes(&frame.edge, sizeof frame.edge);
    list(frame.corners);
    list(frame.horizontal);
    list(frame.vertical);
    return h;
}

bool BuildPointTileSet(const TileSetBuildOptions& o, PointTileSet* out, TileSetFrame* frameOut,
                       std::string* error, const BuildProgress& progress) {
    TileSetFrame localFrame;
    TileSetFrame* frame = frameOut ? frameOut : &localFrame;
    if (o.pointsPerTile < 4 || o.pointsPerTile > samplers::kMaxPointsPerTile) {
        if (error) *error = "nt must be in [4, 65536]";
        return false;
    }
    const double d = OctagonEdge(o.method, o.pointsPerTile, o.relativeEdge);
    if (!((1 + kSqrt2) * d < 1)) {
        if (error) *error = "nt " + std::to_string(o.pointsPerTile) +
                            " is too small: the corner octagons would overlap";
        return false;
    }
    PointTileSetHeader header;
    header.method = o.method;
    header.colors = o.colors;
    header.kind = o.kind;
    header.excluded = o.excluded;
    header.tileList = o.tileList;
    header.pointsPerTile = o.pointsPerTile;
    header.octagonEdge = d;
    header.seed = o.seed;
    header.buildOptions = o.buildText;
    header.shardIndex = o.shardIndex;
    header.shardCount = o.shardCount;
    std::vector<int32_t> tiles;
    if (!samplers::DeclaredTileIndices(header, &tiles, error)) return false;

    Builder builder(o, frame);
    header.partitionSizes = builder.PartitionSizes();
    const int C = o.colors;
    const size_t edges = size_t(C * C);
    // Dependencies: edge (a, b) waits for its end corners, a tile for its distinct edges.
    std::vector<std::atomic<int>> edgePending(2 * edges);
    for (int a = 0; a < C; ++a)
        for (int b = 0; b < C; ++b)
            for (int v = 0; v < 2; ++v) edgePending[v * edges + size_t(a * C + b)] = a == b ? 1 : 2;
    std::vector<std::vector<size_t>> tilesOfEdge(2 * edges);
    std::vector<std::atomic<int>> tilePending(tiles.size());
    for (size_t t = 0; t < tiles.size(); ++t) {
        const tiling::CornerColors cc = tiling::TileCorners(tiles[t], C);
        std::vector<size_t> e = {size_t(cc.sw() * C + cc.se()), size_t(cc.nw() * C + cc.ne()),
                                 edges + size_t(cc.sw() * C + cc.nw()),
                                 edges + size_t(cc.se() * C + cc.ne())};
        std::sort(e.begin(), e.end());
        e.erase(std::unique(e.begin(), e.end()), e.end());
        tilePending[t] = int(e.size());
        for (size_t k : e) tilesOfEdge[k].push_back(t);
    }
    std::vector<PointTile> built(tiles.size());
    // Weights for the progress fraction (a tile job costs about an edge's third).
    const double total = C * 1.0 + 2.0 * edges * 3.0 + tiles.size() * 1.0;
    std::atomic<long long> doneTenths{0};
    std::atomic<bool> failed{false};
    std::mutex errorMutex;
    std::string firstError;
    std::atomic<int> jobsDone{0};
    const int jobCount = C + int(2 * edges) + int(tiles.size());
    auto finish = [&](double weight, bool ok, const std::string& why) {
        if (!ok) {
            std::lock_guard<std::mutex> lock(errorMutex);
            if (!failed.exchange(true)) firstError = why;
        }
        const long long t = doneTenths += (long long)(weight * 10);
        const int j = ++jobsDone;
        if (progress)
            progress(std::min(1.0, t / (10 * total)),
                     std::to_string(j) + "/" + std::to_string(jobCount) + " jobs");
    };

    tbb::task_arena arena(o.jobs > 0 ? o.jobs : tbb::task_arena::automatic);
    arena.execute([&] {
        tbb::task_group group;
        std::function<void(size_t)> runTile = [&](size_t t) {
            if (failed) return finish(1, true, "");
            std::string why;
            const bool ok = builder.Tile(tiles[t], &built[t], &why);
            finish(1, ok, why);
        };
        std::function<void(size_t)> runEdge = [&](size_t e) {
            if (failed) return finish(3, true, "");
            std::string why;
            const bool horizontal = e < edges;
            const size_t k = e % edges;
            const bool ok = builder.Edge(horizontal, int(k) / C, int(k) % C, &why);
            finish(3, ok, why);
            if (!ok) return;
            for (size_t t : tilesOfEdge[e])
                if (--tilePending[t] == 0) group.run([&runTile, t] { runTile(t); });
        };
        for (int c = 0; c < C; ++c)
            group.run([&, c] {
                std::string why;
                const bool ok = !failed && builder.Corner(c, &why);
                finish(1, ok || failed, why);
                if (!ok) return;
                for (int other = 0; other < C; ++other)
                    for (int v = 0; v < 2; ++v)
                        for (size_t e : {v * edges + size_t(c * C + other), v * edges + size_t(other * C + c)}) {
                            if (other == c && e != v * edges + size_t(c * C + other)) continue;
                            if (--edgePending[e] == 0) group.run([&runEdge, e] { runEdge(e); });
                        }
            });
        group.wait();
    });
    if (failed) {
        if (error) *error = firstError;
        return false;
    }
    header.frameDigest = FrameDigest(*frame);
    PointTileSet set;
    set.SetHeader(header);
    for (PointTile& t : built) set.AddTile(std::move(t));
    *out = std::move(set);
    return true;
}

}  // namespace tessera::pointsets
