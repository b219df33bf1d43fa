// pmj02bn generation (pmj02.h describes the construction).

#include "tessera/samplers/pmj02.h"

#include <algorithm>
#include <cmath>
#include <mutex>

#include "tessera/samplers/hash.h"

namespace tessera::samplers {

namespace {

// SplitMix64 stream: the generator's random choices, seeded per (seed, stage, attempt).
class Stream {
  public:
    explicit Stream(uint64_t state) : state_(state) {}
    uint64_t Next() { return MixBits(state_ += 0x9e3779b97f4a7c15ull); }
    uint32_t Below(uint32_t n) { return static_cast<uint32_t>(((Next() >> 32) * n) >> 32); }

  private:
    uint64_t state_;
};

// The top `bits` bits of v (0 for bits == 0).
inline uint32_t Top(uint32_t v, int bits) { return bits == 0 ? 0 : v >> (32 - bits); }

// Toroidal squared distance of two fixed-point points (as doubles in [0,1)).
inline double Distance2(FixedPoint2 a, FixedPoint2 b) {
    auto axis = [](uint32_t u, uint32_t v) {
        const uint32_t d = u - v;  // wraps: the torus
        const uint32_t m = std::min(d, 0u - d);
        return static_cast<double>(m) * 0x1p-32;
    };
    const double dx = axis(a.x, b.x), dy = axis(a.y, b.y);
    return dx * dx + dy * dy;
}

// Nearest-neighbour queries on the points placed so far: a g x g grid (g a power of two).
class Grid {
  public:
    Grid(int log2g, const std::vector<FixedPoint2>& points) : log2g_(log2g), g_(1 << log2g) {
        cells_.assign(size_t(g_) * g_, {});
        for (uint32_t i = 0; i < points.size(); ++i) Insert(points, i);
    }
    void Insert(const std::vector<FixedPoint2>& points, uint32_t i) {
        cells_[Cell(points[i])].push_back(i);
    }
    // Squared toroidal distance from p to its nearest point (points non-empty).
    double Nearest2(const std::vector<FixedPoint2>& points, FixedPoint2 p) const {
        const int cx = static_cast<int>(Top(p.x, log2g_)), cy = static_cast<int>(Top(p.y, log2g_));
        const double cell = 1.0 / g_;
        double best = 1e300;
        for (int r = 0; r <= g_ / 2 + 1; ++r) {
            // Every point in ring r is at least (r - 1) cells away.
            const double reach = std::max(0, r - 1) * cell;
            if (reach * reach > best) break;
            for (int dy = -r; dy <= r; ++dy)
                for (int dx = -r; dx <= r; ++dx) {
                    if (std::max(std::abs(dx), std::abs(dy)) != r) continue;
                    const int x = (cx + dx) & (g_ - 1), y = (cy + dy) & (g_ - 1);
                    for (uint32_t j : cells_[size_t(y) * g_ + x])
                        best = std::min(best, Distance2(points[j], p));
                }
            if (2 * r + 1 >= g_) break;  // the whole torus was visited
        }
        return best;
    }

  private:
    size_t Cell(FixedPoint2 p) const {
        return size_t(Top(p.y, log2g_)) * g_ + Top(p.x, log2g_);
    }
    int log2g_, g_;
    std::vector<std::vector<uint32_t>> cells_;
};

// One stage: extends points[0, n) (a (0,m,2)-net, n = 2^m) to 2n points. False if stuck.
bool ExtendStage(std::vector<FixedPoint2>& points, int m, Stream& rng, int candidates) {
    const uint32_t n = 1u << m;
    const int M = m + 1;  // the shapes of the 2n-point net: 2^a x 2^(M-a), a = 0..M
    const uint32_t cells = 2 * n;
    std::vector<std::vector<uint8_t>> occupied(size_t(M) + 1, std::vector<uint8_t>(cells, 0));
    auto cellOf = [&](FixedPoint2 p, int a) {
        return (Top(p.y, M - a) << a) | Top(p.x, a);
    };
    for (const FixedPoint2& p : points)
        for (int a = 0; a <= M; ++a) occupied[a][cellOf(p, a)] = 1;
    // Free fine columns (shape a = M: 2n columns of one row).
    std::vector<uint32_t> freeColumns;
    for (uint32_t c = 0; c < cells; ++c)
        if (!occupied[M][c]) freeColumns.push_back(c);
    Grid grid(std::max(0, (M - 1) / 2), points);

    std::vector<uint32_t> columnSlot(cells, 0);  // position of a free column in freeColumns
    for (uint32_t i = 0; i < freeColumns.size(); ++i) columnSlot[freeColumns[i]] = i;

    std::vector<std::pair<uint32_t, uint32_t>> valid;  // (column, row) of the 2n x 2n grid
    std::vector<uint32_t> stack;
    // Appends the valid cells of free column cx.
    auto search = [&](uint32_t cx) {
        // Depth-first over the row's bits, top first: with t bits known the row prefix fixes
        // the interval of shape a = M - t (its column is cx's top M - t bits).
        stack.assign(1, 1u);  // the prefix with a leading 1 marking its length
        while (!stack.empty()) {
            const uint32_t node = stack.back();
            stack.pop_back();
            int t = 0;
            while ((node >> t) > 1) ++t;
            const uint32_t prefix = node ^ (1u << t);
            const int a = M - t;
            if (occupied[a][(prefix << a) | (cx >> t)]) continue;
            if (t == M) {
                valid.push_back({cx, prefix});
                continue;
            }
            stack.push_back(node << 1 | 1u);
            stack.push_back(node << 1);
        }
    };
    for (uint32_t k = n; k < 2 * n; ++k) {
        // Candidates: random valid cells, uniform inside the cell; the farthest one is taken.
        FixedPoint2 best{};
        double bestDistance = -1;
        auto consider = [&](std::pair<uint32_t, uint32_t> cell) {
            const uint64_t r = rng.Next();
            FixedPoint2 p;
            p.x = (cell.first << (32 - M)) | (static_cast<uint32_t>(r >> 32) >> M);
            p.y = (cell.second << (32 - M)) | (static_cast<uint32_t>(r) >> M);
            const double d = grid.Nearest2(points, p);
            if (d > bestDistance) {
                bestDistance = d;
                best = p;
            }
        };
        // Christensen et al.'s subquadrant rule, which keeps room for the later points: with
        // N = 4^j, points N + i go into the subquadrant diagonally opposite point i (inside
        // its cell of the 2^j x 2^j grid), points 2N + i and 3N + i into the two subquadrants
        // of that cell still empty. The search is restricted to those subquadrants (cells of
        // the 2^(j+1) grid), and falls back to every free column if none has a valid cell.
        const int j = m / 2, sub = j + 1;
        const uint32_t bigN = 1u << (2 * j);
        const FixedPoint2 anchor = points[(k - n) % bigN];
        const uint32_t ax = Top(anchor.x, sub), ay = Top(anchor.y, sub);
        uint32_t allowed[4][2];
        int allowedCount = 0;
        if (m % 2 == 0) {
            allowed[allowedCount][0] = ax ^ 1u;
            allowed[allowedCount++][1] = ay ^ 1u;
        } else {
            // m odd: the 2^(j+1) x 2^(j+1) grid is the net's square shape a = j + 1.
            for (uint32_t q = 0; q < 4; ++q) {
                const uint32_t sx = (ax & ~1u) | (q & 1u), sy = (ay & ~1u) | (q >> 1);
                if (occupied[sub][(sy << sub) | sx]) continue;
                allowed[allowedCount][0] = sx;
                allowed[allowedCount++][1] = sy;
            }
        }
        valid.clear();
        const int shift = M - sub;  // fine column or row -> subquadrant index
        for (int q = 0; q < allowedCount; ++q) {
            const size_t before = valid.size();
            for (uint32_t cx = allowed[q][0] << shift; cx < (allowed[q][0] + 1) << shift; ++cx)
                if (!occupied[M][cx]) search(cx);
            // Keep the cells in the subquadrant's rows.
            size_t w = before;
            for (size_t r = before; r < valid.size(); ++r)
                if ((valid[r].second >> shift) == allowed[q][1]) valid[w++] = valid[r];
            valid.resize(w);
        }
        if (valid.empty())
            for (uint32_t cx : freeColumns) search(cx);
        if (valid.empty()) return false;
        for (int c = 0; c < candidates; ++c) consider(valid[rng.Below(uint32_t(valid.size()))]);
        points.push_back(best);
        grid.Insert(points, static_cast<uint32_t>(points.size() - 1));
        for (int a = 0; a <= M; ++a) occupied[a][cellOf(best, a)] = 1;
        const uint32_t column = Top(best.x, M), slot = columnSlot[column];
        freeColumns[slot] = freeColumns.back();
        columnSlot[freeColumns[slot]] = slot;
        freeColumns.pop_back();
    }
    return true;
}

}  // namespace

bool GeneratePmj02bn(size_t count, uint64_t seed, int candidates,
                     std::vector<FixedPoint2>* points, std::string* error) {
    points->clear();
    if (count == 0) return true;
    Stream first(Hash(seed, 0x706d6a30u));
    const uint64_t r = first.Next();
    points->push_back({static_cast<uint32_t>(r >> 32), static_cast<uint32_t>(r)});
    for (int m = 0; points->size() < count; ++m) {
        if (m >= 31) {
            *error = "pmj02bn: more than 2^31 points";
            return false;
        }
        const size_t keep = points->size();
        bool done = false;
        for (int attempt = 0; attempt < 64 && !done; ++attempt) {
            points->resize(keep);
            Stream rng(Hash(seed, m, attempt, 0x706d6a32u));
            done = ExtendStage(*points, m, rng, std::max(candidates, 1));
        }
        if (!done) {
            *error = "pmj02bn: no valid position at " + std::to_string(keep) + " points";
            return false;
        }
    }
    points->resize(count);
    return true;
}

std::shared_ptr<const std::vector<FixedPoint2>> Pmj02bnSequence(int set, size_t minCount) {
    static std::mutex mutex;
    static std::shared_ptr<const std::vector<FixedPoint2>> sequences[kPmj02bnSets];
    set = ((set % kPmj02bnSets) + kPmj02bnSets) % kPmj02bnSets;
    size_t size = 1;
    while (size < minCount) size *= 2;
    std::lock_guard<std::mutex> lock(mutex);
    auto& s = sequences[set];
    if (!s || s->size() < size) {
        auto points = std::make_shared<std::vector<FixedPoint2>>();
        std::string error;
        // Fixed seeds (the sampler's seed enters through its hashes), as pbrt's tables.
        if (!GeneratePmj02bn(std::max<size_t>(size, 256), 0x9b1d5e3 + uint64_t(set), kPmj02bnCandidates,
                             points.get(), &error))
            points->clear();
        s = std::move(points);
    }
    return s;
}

}  // namespace tessera::samplers
