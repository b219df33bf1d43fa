// fpo-tiled and ccvt-tiled: the image plane from one corner tiling over the film, every
// further dimension from per-pixel toroidal tiled sets (tiled_sampler.h describes both).
//
// Pairing: image sample i of a pixel holding n samples takes point PermutationElement(i, n)
// of each dimension's set, a permutation per pixel and dimension (hashed), so the dimensions
// are decorrelated from each other and from the image-plane order. Split K ways (partitioned)
// the set holds n*K points and image sample i owns the K consecutive points from
// PermutationElement(i, n) * K: consecutive points lie in consecutive tile slots, i.e. in
// tiles spread over the lattice, and the union is the whole set. 1D dimensions: jittered
// strata over the set's size, shuffled per pixel and dimension (as `stratified`).
// Latinize (thesis A.4, option latinize=on) is applied to each assembled per-pixel set, never
// per tile, which would break the shared octagons; those sets are then built whole, once per
// (pixel, dimension) and kept while the pixel is rendered.

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <mutex>
#include <optional>

#include "sampler_base.h"
#include "tessera/samplers/film_point_set.h"
#include "tessera/samplers/post_process.h"
#include "tessera/samplers/tiled_sampler.h"
#include "tiled_samplers.h"

namespace tessera::samplers {

using namespace detail;

// ---- TileTable ------------------------------------------------------------------------------
bool TileTable::Build(const PointTileSet& set, const std::string& name, std::string* error) {
    const int c = set.Colors(), nt = set.PointsPerTile();
    const int64_t count = tiling::CompleteTileCount(c);
    if (static_cast<int64_t>(set.TileIndices().size()) != count) {
        *error = name + ": the tiled samplers need a complete tile set (all C^4 = " +
                 std::to_string(count) + " tiles), this one holds " +
                 std::to_string(set.TileIndices().size());
        return false;
    }
    if (nt < 1) {
        *error = name + ": no points per tile";
        return false;
    }
    colors_ = c;
    nt_ = nt;
    method_ = set.Header().method;
    name_ = name;
    points_.assign(static_cast<size_t>(count * nt), Point2d{});
    for (int64_t i = 0; i < count; ++i) {
        const PointTile* tile = set.Tile(i);
        if (!tile || static_cast<int>(tile->points.size()) != nt) {
            *error = name + ": tile " + std::to_string(i) + " missing or not of nt points";
            return false;
        }
        std::copy(tile->points.begin(), tile->points.end(), points_.begin() + i * nt);
    }
    // Partitions: per size K, every tile's point indices grouped by subset (rank order inside).
    partitionSizes_ = set.Header().partitionSizes;
    subsets_.assign(partitionSizes_.size(), std::vector<uint16_t>(static_cast<size_t>(count * nt)));
    for (size_t j = 0; j < partitionSizes_.size(); ++j) {
        const int k = partitionSizes_[j];
        for (int64_t i = 0; i < count; ++i) {
            const PointTile* tile = set.Tile(i);
            if (tile->partitions.size() != partitionSizes_.size()) {
                *error = name + ": tile " + std::to_string(i) + " lacks its partitions";
                return false;
            }
            std::vector<int> fill(static_cast<size_t>(nt / k), 0);
            for (int q = 0; q < nt; ++q) {
                const int sub = tile->partitions[j][size_t(q)];
                subsets_[j][size_t(i * nt + int64_t(sub) * k + fill[size_t(sub)]++)] =
                    static_cast<uint16_t>(q);
            }
        }
    }
    // Ranked-prefix quality of the one-colour tiles, incrementally: nearest[i] is point i's
    // squared toroidal distance to its nearest neighbour among the first k points.
    prefixQuality_.assign(static_cast<size_t>(nt) + 1, 0.0);
    for (int col = 0; col < c; ++col) {
        const Point2d* p = Points(tiling::TileIndex(col, col, col, col, c));
        std::vector<double> nearest(static_cast<size_t>(nt), 1e300);
        double sum = 0;  // of sqrt(nearest[i]) over i < k, k >= 2
        for (int k = 1; k <= nt; ++k) {
            const int q = k - 1;
            for (int i = 0; i < q; ++i) {
                double dx = std::abs(p[i].x - p[q].x), dy = std::abs(p[i].y - p[q].y);
                dx = std::min(dx, 1 - dx), dy = std::min(dy, 1 - dy);
                const double d2 = dx * dx + dy * dy;
                if (d2 < nearest[size_t(i)]) {
                    if (k > 2) sum -= std::sqrt(nearest[size_t(i)]);
                    nearest[size_t(i)] = d2;
                    if (k > 2) sum += std::sqrt(d2);
                }
                nearest[size_t(q)] = std::min(nearest[size_t(q)], d2);
            }
            if (k == 2) sum = std::sqrt(nearest[0]) + std::sqrt(nearest[1]);
            else if (k > 2) sum += std::sqrt(nearest[size_t(q)]);
            const double dmax = std::sqrt(2.0 / (std::sqrt(3.0) * k));
            prefixQuality_[size_t(k)] += k == 1 ? 1.0 / c : sum / k / dmax / c;
        }
    }
    const double packing = set.Header().avgMindist;
    tilingQuality_ = std::isfinite(packing) ? packing : prefixQuality_[size_t(nt)];
    return true;
}

std::shared_ptr<const TileTable> LoadTileTable(const std::string& path, std::string* error) {
    static std::mutex mutex;
    static std::map<std::string, std::shared_ptr<const TileTable>> cache;
    std::lock_guard<std::mutex> lock(mutex);
    auto it = cache.find(path);
    if (it != cache.end()) return it->second;
    PointTileSet set;
    if (!ReadPointTileSet(path, &set, error)) return nullptr;
    auto table = std::make_shared<TileTable>();
    if (!table->Build(set, path, error)) return nullptr;
    cache[path] = table;
    return table;
}

// The tables of a `tileset=A.tset+B.tset+...` list, in order; empty with *error if one fails.
static std::vector<std::shared_ptr<const TileTable>> LoadTileTables(const std::string& list, std::string* error) {
    std::vector<std::shared_ptr<const TileTable>> tables;
    for (size_t start = 0; start <= list.size();) {
        const size_t plus = list.find('+', start);
        const std::string path = list.substr(start, plus == std::string::npos ? plus : plus - start);
        if (path.empty()) {
            *error = "'" + list + "': an empty file name in the tile-set list (A.tset+B.tset+...)";
            return {};
        }
        auto table = LoadTileTable(path, error);
        if (!table) return {};
        tables.push_back(std::move(table));
        if (plus == std::string::npos) break;
        start = plus + 1;
    }
    return tables;
}

// ---- FilmTiling -----------------------------------------------------------------------------
bool FilmTiling::Setup(std::shared_ptr<const TileTable> table, int spp, uint64_t seed,
                       TilingMethod method, Point2i resolution, std::string* error) {
    table_ = std::move(table);
    method_ = method;
    size_ = std::sqrt(static_cast<double>(table_->PointsPerTile()) / spp);
    const uint64_t h = Hash(seed, 0x7f4a7c15u, 0x1f2d);
    offsetX_ = HashToDouble(h) * size_;
    offsetY_ = HashToDouble(MixBits(h)) * size_;
    if (method == TilingMethod::Stochastic) {
        stochastic_ = tiling::StochasticColoring(table_->Colors(), seed);
        return true;
    }
    if (method == TilingMethod::Periodic) return true;
    const int64_t tx = static_cast<int64_t>(std::ceil(resolution.x / size_)) + 2;
    const int64_t ty = static_cast<int64_t>(std::ceil(resolution.y / size_)) + 2;
    return tiling::DeterministicColoring::Create(table_->Colors(), tx, ty, &deterministic_,
                                                 error);
}

int64_t FilmTiling::TileIndex(int64_t tx, int64_t ty) const {
    if (method_ == TilingMethod::Periodic) return 0;  // the tile (0, 0, 0, 0) everywhere
    const uint32_t x = static_cast<uint32_t>(tx), y = static_cast<uint32_t>(ty);
    const tiling::CornerColors cc = method_ == TilingMethod::Stochastic
                                        ? stochastic_.TileCorners(x, y)
                                        : deterministic_.TileCorners(x, y);
    return tiling::TileIndex(cc, table_->Colors());
}

int FilmTiling::PixelPoints(Point2i pixel, std::vector<Point2f>* out) const {
    // Tile (tx, ty) covers film [tx s - ox, (tx + 1) s - ox) x [ty s - oy, (ty + 1) s - oy).
    const int64_t x0 = static_cast<int64_t>(std::floor((pixel.x + offsetX_) / size_));
    const int64_t x1 = static_cast<int64_t>(std::floor((pixel.x + 1 + offsetX_) / size_));
    const int64_t y0 = static_cast<int64_t>(std::floor((pixel.y + offsetY_) / size_));
    const int64_t y1 = static_cast<int64_t>(std::floor((pixel.y + 1 + offsetY_) / size_));
    const int nt = table_->PointsPerTile();
    int count = 0;
    for (int64_t ty = y0; ty <= y1; ++ty) {
        for (int64_t tx = x0; tx <= x1; ++tx) {
            // Negative tiles (pixels left of or below the film) wrap in the colour function.
            const Point2d* pts = table_->Points(TileIndex(tx, ty));
            for (int k = 0; k < nt; ++k) {
                const double fx = (tx + pts[k].x) * size_ - offsetX_ - pixel.x;
                const double fy = (ty + pts[k].y) * size_ - offsetY_ - pixel.y;
                if (fx < 0 || fx >= 1 || fy < 0 || fy >= 1) continue;
                ++count;
                if (out)
                    out->push_back({std::min(static_cast<float>(fx), kOneMinusEpsilonF),
                                    std::min(static_cast<float>(fy), kOneMinusEpsilonF)});
            }
        }
    }
    return count;
}

// ---- ToroidalTiledSet -----------------------------------------------------------------------
ToroidalTiledSet::ToroidalTiledSet(const TileTable& table, int n, uint64_t key)
    : table_(&table), n_(std::max(n, 1)), key_(key) {
    const int nt = table.PointsPerTile();
    a_ = 1;
    while (int64_t(a_) * a_ * nt < n_) ++a_;
    powerOfTwo_ = (a_ & (a_ - 1)) == 0;
    while ((1 << log2A_) < a_) ++log2A_;
    inverseA_ = 1.0 / a_;
    // The rotation: 32 bits per axis from one hash (finer than the float output).
    const uint64_t h = MixBits(key ^ 0x2545f4914f6cdd1dull);
    shiftX_ = static_cast<double>(h >> 32) * 0x1p-32;
    shiftY_ = static_cast<double>(h & 0xffffffffu) * 0x1p-32;
}

Point2d ToroidalTiledSet::Point(int j) const {
    const uint32_t uj = static_cast<uint32_t>(j);
    uint32_t slot, u, v;
    int rank;
    if (a_ == 1) {
        slot = u = v = 0;
        rank = j;
    } else if (powerOfTwo_) {
        // a^2 = 4^k slots: mask and shift instead of divisions. Slot -> cell of the slot-th
        // point of a scrambled (0,2)-sequence: a bijection onto the a x a cells (the first 4^k
        // points form a (0,2k,2)-net).
        slot = uj & ((1u << (2 * log2A_)) - 1);
        rank = static_cast<int>(uj >> (2 * log2A_));
        const uint32_t s32 = static_cast<uint32_t>(key_ >> 32), t32 = static_cast<uint32_t>(key_);
        u = FastOwenSobol32(slot, 0, s32 ^ 0x68bc21ebu) >> (32 - log2A_);
        v = FastOwenSobol32(slot, 1, t32 ^ 0x02e5be93u) >> (32 - log2A_);
    } else {
        const uint32_t slots = static_cast<uint32_t>(a_) * static_cast<uint32_t>(a_);
        slot = uj % slots;
        rank = static_cast<int>(uj / slots);
        const uint32_t cell = PermutationElement(slot, slots, static_cast<uint32_t>(key_ >> 17));
        u = cell % static_cast<uint32_t>(a_);
        v = cell / static_cast<uint32_t>(a_);
    }
    const Point2d& p = table_->Points(TileAt(u, v))[rank];
    return Place(u, v, p);
}

int64_t ToroidalTiledSet::TileAt(uint32_t u, uint32_t v) const {
    // Corner colours on the periodic a x a lattice (one mix per lattice point; the colour from
    // the top bits by multiply-shift, no division).
    const uint64_t c = static_cast<uint64_t>(table_->Colors());
    auto color = [&](uint32_t x, uint32_t y) {
        x = x == static_cast<uint32_t>(a_) ? 0 : x;
        y = y == static_cast<uint32_t>(a_) ? 0 : y;
        const uint64_t h = MixBits(key_ + kGolden * (uint64_t(x) + 1) + kGolden2 * (uint64_t(y) + 1));
        return static_cast<int>(((h >> 32) * c) >> 32);
    };
    if (a_ == 1) {
        const int k = color(0, 0);  // one lattice point: the tile (k, k, k, k)
        return tiling::TileIndex(k, k, k, k, int(c));
    }
    return tiling::TileIndex(color(u, v + 1), color(u, v), color(u + 1, v), color(u + 1, v + 1),
                             int(c));
}

Point2d ToroidalTiledSet::Place(uint32_t u, uint32_t v, Point2d p) const {
    double x = (u + p.x) * inverseA_ + shiftX_, y = (v + p.y) * inverseA_ + shiftY_;
    x = x >= 1 ? x - 1 : x;  // both terms lie in [0, 1): one wrap at most
    y = y >= 1 ? y - 1 : y;
    return {x < 1 ? x : 0, y < 1 ? y : 0};
}

namespace {

// ---- the sampler ----------------------------------------------------------------------------
class TiledSampler final : public SamplerBase<TiledSampler> {
  public:
    // The image plane is `film` (a corner tiling) unless `filmSet` is given (the untiled
    // references fpo and ccvt: one precomputed set over the film).
    TiledSampler(const SamplerOptions& o, std::string name, FilmTiling film,
                 std::shared_ptr<const FilmPointSet> filmSet,
                 std::vector<std::shared_ptr<const TileTable>> integration, bool latinize)
        : SamplerBase(o),
          name_(std::move(name)),
          film_(std::move(film)),
          filmSet_(std::move(filmSet)),
          integration_(std::move(integration)),
          latinize_(latinize) {
        auto choice = std::make_shared<std::vector<const TileTable*>>(kChoiceCache + 1);
        for (int m = 1; m <= kChoiceCache; ++m) (*choice)[size_t(m)] = ChooseSet(m);
        choice_ = std::move(choice);
    }
    std::string Name() const override { return name_; }

    int SamplesInPixel(Point2i pixel) const override { return ImagePoints(pixel, nullptr); }
    void OnStartPixelSample() {
        if (!cacheValid_ || !(pixel_ == cachedPixel_)) {
            cachedPoints_.clear();
            ImagePoints(pixel_, &cachedPoints_);
            cachedPixel_ = pixel_;
            cacheValid_ = true;
            latinSets_.clear();
            for (Dimension& dim : dimensions_) dim.set.reset(), dim.pairing.v.clear(), dim.strata.v.clear();
        }
    }
    Point2f GetPixel2D() override {
        if (cachedPoints_.empty()) return {0.5f, 0.5f};  // no sample here; callers stay below n
        return cachedPoints_[sampleIndex_ % cachedPoints_.size()];
    }
    // Jittered strata over the set's size m, shuffled: (stratum + jitter) / m, computed with a
    // multiplication (the render asks for several 1D values per bounce).
    float Sample1D(int d) {
        const int n = Count();
        const uint32_t m = static_cast<uint32_t>(SetSize(d, n));
        const uint32_t i = static_cast<uint32_t>(SetIndex(d, sampleIndex_ % n));
        const uint64_t h = DimensionHash(d);
        const uint32_t stratum = Shuffle(d, &Dimension::strata, m, h)[i];
        const double jitter = HashToDouble(MixBits(h + kGolden2 * uint64_t(i + 1)));
        return ToFloat((stratum + jitter) * (1.0 / m));
    }
    Point2f Sample2D(int d) {
        const int n = Count();
        const uint64_t h = DimensionHash(d);
        const int i = static_cast<int>(
            Shuffle(d, &Dimension::pairing, static_cast<uint32_t>(n), h >> 32)[sampleIndex_ % n]);
        const int m = SetSize(d, n), j = SetIndex(d, i);
        if (latinize_) {
            const std::vector<Point2d>& set = LatinSet(d, m, h);
            return ToFloat2(set[j]);
        }
        if (Split(d) && splitMode_ == SplitMode::Partitioned) {
            const PartitionPlan plan = PlanFor(n, splits_);
            if (plan.table) return ToFloat2(PartitionPoint(plan, h, i, split_));
        }
        return ToFloat2(SetOf(d, m, h).Point(j));
    }

  private:
    // Per dimension of the current pixel, kept while the pixel is rendered (its n samples ask
    // for the same things n times): the toroidal set of a pair (m points, key h), the pairing
    // of image samples with its points and the order of the 1D strata. Both orders are
    // Fisher-Yates shuffles seeded from the dimension's hash: a few nanoseconds per element,
    // where a cycle-walking permutation per element cost a third of the sampler's time.
    // Each entry is reused only for the same size and key: with independent splitting the key
    // changes with every image sample of the pixel, and each sample must get its own set.
    struct Order {
        std::vector<uint32_t> v;
        uint64_t key = 0;
    };
    struct Dimension {
        std::optional<ToroidalTiledSet> set;
        uint64_t setKey = 0;
        Order pairing, strata;
    };
    static constexpr int kCachedDimensions = 128;
    const ToroidalTiledSet& SetOf(int d, int m, uint64_t h) {
        const bool cached = d >= 0 && d < kCachedDimensions;
        Dimension& dim = cached ? dimensions_[size_t(d)] : scratch_;
        if (!cached || !dim.set || dim.set->Size() != m || dim.setKey != h) {
            dim.set.emplace(SetFor(m), m, h);
            dim.setKey = h;
        }
        return *dim.set;
    }
    const uint32_t* Shuffle(int d, Order Dimension::*which, uint32_t n, uint64_t key) {
        const bool cached = d >= 0 && d < kCachedDimensions;
        Order& o = (cached ? dimensions_[size_t(d)] : scratch_).*which;
        if (!cached || o.v.size() != n || o.key != key) {
            o.v.resize(n);
            o.key = key;
            for (uint32_t k = 0; k < n; ++k) o.v[k] = k;
            tiling::SplitMix64 rng(MixBits(key ^ 0x5851f42d4c957f2dull));
            for (uint32_t k = n; k > 1; --k) std::swap(o.v[k - 1], o.v[size_t(rng.Below(k))]);
        }
        return o.v.data();
    }
    int ImagePoints(Point2i pixel, std::vector<Point2f>* out) const {
        return filmSet_ ? filmSet_->PixelPoints(pixel, out) : film_.PixelPoints(pixel, out);
    }
    int Count() const { return PixelCount(std::max<int>(static_cast<int>(cachedPoints_.size()), 1)); }
    static Point2f ToFloat2(Point2d p) {
        return {std::min(static_cast<float>(p.x), kOneMinusEpsilonF),
                std::min(static_cast<float>(p.y), kOneMinusEpsilonF)};
    }
    // The latinized set of dimension d (size m, key h), built whole once per pixel.
    const std::vector<Point2d>& LatinSet(int d, int m, uint64_t h) {
        for (const LatinEntry& e : latinSets_)
            if (e.key == h && e.size == m) return e.points;
        LatinEntry e{h, m, {}};
        ToroidalTiledSet set(SetFor(m), m, h);
        e.points.resize(static_cast<size_t>(m));
        for (int k = 0; k < m; ++k) e.points[k] = set.Point(k);
        Latinize(e.points, MixBits(h + 0x1a71));
        if (latinSets_.size() > 64) latinSets_.clear();
        latinSets_.push_back(std::move(e));
        return latinSets_.back().points;
    }

    std::string name_;
    FilmTiling film_;
    std::shared_ptr<const FilmPointSet> filmSet_;
    // The tile set a set of m points is made from: the one whose a x a lattice (a the
    // smallest with a^2 nt >= m) promises the best-spread set, by TileTable::PrefixQuality:
    // exactly for a single tile (a = 1: its ranked prefix of m points); for a >= 2 the
    // estimate TilingQuality() sqrt(m / (a^2 nt)), a lower bound for a whole tiling's quality
    // -- dropping the last-ranked points never shortens a nearest-neighbour distance, only
    // dmax grows -- which is tight for nearly whole
    // lattices and favours them, as it should: whole tiles integrate far better than short
    // ranked prefixes (docs/samplers-tiled.md). Ties to the smaller covering, then the larger
    // nt. With the default sets (nt = 8 .. 64) nearly every m gets a whole or almost whole
    // tiling, so the per-pixel mindist no longer dips past whole-tile counts. Chosen once per
    // m up to kChoiceCache, on the fly beyond.
    static constexpr int kChoiceCache = 1024;
    const TileTable* ChooseSet(int m) const {
        const TileTable* best = nullptr;
        double bestScore = 0;
        int64_t bestCover = 0;
        for (const auto& t : integration_) {
            const int64_t nt = t->PointsPerTile();
            int64_t a = 1;
            while (a * a * nt < m) ++a;
            const int64_t cover = a * a * nt;
            const double score = a == 1 ? t->PrefixQuality(m)
                                        : t->TilingQuality() * std::sqrt(double(m) / double(cover));
            if (!best || score > bestScore ||
                (score == bestScore && (cover < bestCover ||
                                        (cover == bestCover && nt > best->PointsPerTile())))) {
                best = t.get(), bestScore = score, bestCover = cover;
            }
        }
        return best;
    }
    const TileTable& SetFor(int m) const {
        if (m >= 1 && m <= kChoiceCache) return *(*choice_)[size_t(m)];
        return *ChooseSet(std::max(m, 1));
    }
    // Trajectory splitting with the tile sets' partitions (thesis A.2): the pixel's n image
    // samples, K integrator samples each, draw on a x a whole tiles (a^2 divides K) whose
    // stored partition into subsets of K' = K / a^2 points has at least n subsets per tile
    // (K' = 1: single points, by rank). Image sample i (permuted) takes subset s_t(i) of every
    // tile t, so its K points are K' well-distributed points in each of the a^2 tiles spread
    // over the torus; the union of all image samples is whole subsets of every tile (all of
    // the tiles' points when n K = a^2 nt). Of the possible plans the one wasting least
    // (a^2 nt - n K), ties to the larger nt; no plan (K' not stored): the ranked-prefix blocks.
    struct PartitionPlan {
        const TileTable* table = nullptr;
        int a = 1, partition = -1, subsetSize = 1;  // partition -1: K' = 1
    };
    PartitionPlan PlanFor(int n, int k) const {
        if (planValid_ && planN_ == n && planK_ == k) return plan_;
        PartitionPlan best;
        int64_t bestWaste = 0;
        for (const auto& t : integration_) {
            const int nt = t->PointsPerTile();
            for (int a = 1; a * a <= k; ++a) {
                if (k % (a * a) != 0) continue;
                const int kk = k / (a * a);
                int partition = -1;
                if (kk > 1) {
                    const std::vector<int>& sizes = t->PartitionSizes();
                    for (size_t q = 0; q < sizes.size(); ++q)
                        if (sizes[q] == kk) partition = static_cast<int>(q);
                    if (partition < 0) continue;
                }
                if (int64_t(nt) / kk < n) continue;  // fewer subsets per tile than samples
                const int64_t waste = int64_t(a) * a * nt - int64_t(n) * k;
                if (!best.table || waste < bestWaste ||
                    (waste == bestWaste && nt > best.table->PointsPerTile())) {
                    best = {t.get(), a, partition, kk};
                    bestWaste = waste;
                }
            }
        }
        planValid_ = true;
        planN_ = n;
        planK_ = k;
        plan_ = best;
        return best;
    }
    // Integrator sample `split` of image sample i (its permuted index) under `plan`.
    Point2d PartitionPoint(const PartitionPlan& plan, uint64_t h, int i, int split) const {
        const int a2 = plan.a * plan.a, nt = plan.table->PointsPerTile();
        ToroidalTiledSet set(*plan.table, a2 * nt, h);
        const int t = split % a2, q = split / a2;
        const uint32_t u = static_cast<uint32_t>(t % plan.a), v = static_cast<uint32_t>(t / plan.a);
        const int64_t tile = set.TileAt(u, v);
        int point;
        if (plan.partition < 0) {
            point = i;  // single points: rank i, so the union is every tile's ranked prefix
        } else {
            const uint32_t subsets = static_cast<uint32_t>(nt / plan.subsetSize);
            const int s = static_cast<int>(PermutationElement(
                static_cast<uint32_t>(i), subsets, static_cast<uint32_t>(MixBits(h + uint64_t(t) + 1))));
            point = plan.table->Subset(tile, plan.partition, s)[q];
        }
        return set.Place(u, v, plan.table->Points(tile)[point]);
    }
    std::vector<std::shared_ptr<const TileTable>> integration_;
    std::shared_ptr<const std::vector<const TileTable*>> choice_;  // ChooseSet(m), shared by clones
    bool latinize_;
    mutable bool planValid_ = false;  // the last plan (per clone)
    mutable int planN_ = 0, planK_ = 0;
    mutable PartitionPlan plan_;
    bool cacheValid_ = false;
    Point2i cachedPixel_;
    std::vector<Point2f> cachedPoints_;
    struct LatinEntry {
        uint64_t key;
        int size;
        std::vector<Point2d> points;
    };
    std::vector<LatinEntry> latinSets_;
    std::array<Dimension, kCachedDimensions> dimensions_;
    Dimension scratch_;  // dimensions beyond the cache
};

bool ParseOnOff(const std::string& v, bool* out) {
    if (v == "on" || v == "true" || v == "1") return *out = true, true;
    if (v == "off" || v == "false" || v == "0") return *out = false, true;
    return false;
}

}  // namespace

namespace detail {

namespace {
// The shipped sizes of the default further-dimension sets: whole tilings a^2 nt of these lie
// within about 12 % above any count from 8 to 256 and beyond, so a per-pixel set is nearly
// always (almost) whole tiles; nt = 16 is the thesis's choice (5.4). Below nt = 8 the corner
// octagons do not fit.
constexpr int kDefaultSetSizes[] = {8, 10, 12, 14, 16, 20, 24, 28, 32, 40, 48, 56, 64};
}  // namespace

std::vector<SamplerOptionInfo> TiledSamplerOptions(TileSetMethod method) {
    std::string sizes;
    for (int nt : kDefaultSetSizes) sizes += (sizes.empty() ? "" : ",") + std::to_string(nt);
    return {
        {"image", "FILE (default " + DefaultTileSetFile(method, true) + ")",
         "tile set of the image plane (complete)"},
        {"tileset", "FILE[+FILE...] (default the shipped " +
                        std::string(method == TileSetMethod::Fpo ? "fpo" : "ccvt") +
                        "-c2-complete-nt{" + sizes + "}.tset)",
         "tile sets of every further dimension (complete; per set size the one whose tiling is "
         "best spread)"},
        {"tiling", "stochastic|deterministic|periodic (default stochastic)",
         "colour function of the image-plane tiling (periodic: one tile repeated)"},
        {"latinize", "on|off (default off)", "latinize each per-pixel set (thesis A.4)"},
    };
}

std::string DefaultTileSetFile(TileSetMethod method, bool imagePlane) {
    // The thesis's choices: FPO tiles on the image plane (5.3), nt = 16 tiles for integration
    // (5.4). fpo-tiled integrates with FPO tiles, ccvt-tiled with capacity-constrained ones.
    if (imagePlane) return "fpo-c2-complete-nt64.tset";
    return method == TileSetMethod::Fpo ? "fpo-c2-complete-nt16.tset" : "ccvt-c2-complete-nt16.tset";
}

std::vector<std::string> DefaultTileSetFiles(TileSetMethod method) {
    const std::string m = method == TileSetMethod::Fpo ? "fpo" : "ccvt";
    std::vector<std::string> files;
    for (int nt : kDefaultSetSizes) files.push_back(m + "-c2-complete-nt" + std::to_string(nt) + ".tset");
    return files;
}

std::unique_ptr<Sampler> CreateTiledSampler(TileSetMethod method, const SamplerOptions& o,
                                            const Parameters& p, std::string* error) {
    const bool periodic = p.count("periodic") > 0;  // set by the registry for fpo-periodic
    const std::string name =
        periodic ? "fpo-periodic" : method == TileSetMethod::Fpo ? "fpo-tiled" : "ccvt-tiled";
    auto get = [&](const char* key, const std::string& fallback) {
        auto it = p.find(key);
        return it == p.end() ? fallback : it->second;
    };
    const std::string dir = ShippedTileSetDirectory() + "/";
    const std::string imagePath = get("image", dir + DefaultTileSetFile(method, true));
    std::string defaultSets;
    for (const std::string& f : DefaultTileSetFiles(method))
        defaultSets += (defaultSets.empty() ? "" : "+") + dir + f;
    const std::string setPath = get("tileset", defaultSets);
    TilingMethod tiling;
    const std::string t = get("tiling", periodic ? "periodic" : "stochastic");
    if (t == "periodic") {
        tiling = TilingMethod::Periodic;
    } else if (t == "stochastic") {
        tiling = TilingMethod::Stochastic;
    } else if (t == "deterministic") {
        tiling = TilingMethod::Deterministic;
    } else {
        *error = "sampler '" + name + "': tiling=" + t + ": expected stochastic, deterministic or periodic";
        return nullptr;
    }
    bool latinize = false;
    if (!ParseOnOff(get("latinize", "off"), &latinize)) {
        *error = "sampler '" + name + "': latinize=" + get("latinize", "") + ": expected on or off";
        return nullptr;
    }
    std::shared_ptr<const TileTable> image = LoadTileTable(imagePath, error);
    if (!image) return nullptr;
    std::vector<std::shared_ptr<const TileTable>> integration = LoadTileTables(setPath, error);
    if (integration.empty()) return nullptr;
    FilmTiling film;
    if (!film.Setup(image, o.samplesPerPixel, o.seed, tiling, o.resolution, error)) {
        *error = "sampler '" + name + "': " + *error;
        return nullptr;
    }
    return std::make_unique<TiledSampler>(o, name, std::move(film), nullptr,
                                          std::move(integration), latinize);
}

std::vector<SamplerOptionInfo> FilmWideSamplerOptions(TileSetMethod method) {
    std::vector<SamplerOptionInfo> options = {
        {"points", "FILE (default: built and cached by the tessera tool)",
         std::string("the film-wide ") + (method == TileSetMethod::Fpo ? "FPO" : "CCVT") +
             " point set: a periodic unit-square set of W H spp points (max(W,H)^2 spp for a "
             "non-square film)"}};
    for (const SamplerOptionInfo& i : TiledSamplerOptions(method))
        if (i.key == "tileset" || i.key == "latinize") options.push_back(i);
    return options;
}

std::unique_ptr<Sampler> CreateFilmWideSampler(TileSetMethod method, const SamplerOptions& o,
                                               const Parameters& p, std::string* error) {
    const std::string name = method == TileSetMethod::Fpo ? "fpo" : "ccvt";
    // Without points=FILE: the provider's set for a square of L = max(W, H) pixels.
    std::string pointFile;
    if (auto it = p.find("points"); it != p.end()) {
        pointFile = it->second;
    } else {
        const uint64_t side = uint64_t(std::max(o.resolution.x, o.resolution.y));
        pointFile = ProvideFilmPointSet(name, side * side * uint64_t(o.samplesPerPixel), o.seed, error);
        if (pointFile.empty()) {
            *error = "sampler '" + name + "': " + *error;
            return nullptr;
        }
    }
    // The further dimensions exactly as the tiled samplers'.
    Parameters rest;
    for (const char* key : {"tileset", "latinize"})
        if (p.count(key)) rest[key] = p.at(key);
    std::vector<Point2d> unit;
    if (!ReadPointFile(pointFile, &unit, error)) return nullptr;
    // The set spans a square of side sqrt(M / spp) pixels (spp per pixel), shifted as a whole
    // by a seeded offset (so seeds decorrelate renders and every point is uniform).
    const double side = std::sqrt(double(unit.size()) / o.samplesPerPixel);
    const uint64_t h = Hash(o.seed, 0x66696c6du);
    auto film = std::make_shared<FilmPointSet>();
    film->BuildFromUnitSquare(unit, side, {HashToDouble(h) * side, HashToDouble(MixBits(h)) * side},
                              o.resolution);
    const std::string dir = ShippedTileSetDirectory() + "/";
    std::string defaultSets;
    for (const std::string& f : DefaultTileSetFiles(method))
        defaultSets += (defaultSets.empty() ? "" : "+") + dir + f;
    const std::string setPath = rest.count("tileset") ? rest["tileset"] : defaultSets;
    bool latinize = false;
    if (rest.count("latinize") && !ParseOnOff(rest["latinize"], &latinize)) {
        *error = "sampler '" + name + "': latinize=" + rest["latinize"] + ": expected on or off";
        return nullptr;
    }
    std::vector<std::shared_ptr<const TileTable>> integration = LoadTileTables(setPath, error);
    if (integration.empty()) return nullptr;
    return std::make_unique<TiledSampler>(o, name, FilmTiling(), std::move(film),
                                          std::move(integration), latinize);
}

}  // namespace detail
}  // namespace tessera::samplers
