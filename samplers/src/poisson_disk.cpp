// Grid-accelerated dart throwing on a torus (poisson_disk.h).
//
// Speed: near saturation most of the domain is covered and plain dart throwing rejects almost
// every candidate. Candidates are therefore drawn uniformly from a set of equal "active"
// squares that contains every uncovered point: first the empty cells of the grid; after
// half their number of candidates every active square is split into four and the children that
// lie inside one point's disc are dropped, and so on. An accepted candidate is uniform over the
// uncovered area whatever the active set is, so the process is Cook's (Ebeida et al. 2011 use
// the same refinement for maximal sampling).

#include "tessera/samplers/poisson_disk.h"

#include <algorithm>
#include <cmath>

#include "tessera/samplers/hash.h"

namespace tessera::samplers {

bool DartThrowing(double width, double height, size_t n, double relativeRadius, uint64_t seed,
                  std::vector<Point2d>* points, std::string* error, double maxThrowsPerPoint) {
    points->clear();
    if (n == 0) return true;
    if (!(width > 0) || !(height > 0) || !(relativeRadius >= 0) || !std::isfinite(width * height)) {
        *error = "dart throwing: bad domain or radius";
        return false;
    }
    const double dmax = std::sqrt(2.0 / (std::sqrt(3.0) * (double(n) / (width * height))));
    const double r = relativeRadius * dmax, r2 = r * r;
    // Grid cells of side <= r / sqrt(2), so a cell holds at most one point (a radius of 0
    // takes about one cell per point).
    const double side = r > 0 ? r / std::sqrt(2.0) : std::sqrt(width * height / double(n));
    const double cellsX = std::ceil(width / side), cellsY = std::ceil(height / side);
    if (cellsX * cellsY > 2e9) {
        *error = "dart throwing: too many points for the grid";
        return false;
    }
    const int64_t gx = static_cast<int64_t>(cellsX), gy = static_cast<int64_t>(cellsY);
    const double cw = width / gx, ch = height / gy;
    const int reachX = static_cast<int>(std::ceil(r / cw)), reachY = static_cast<int>(std::ceil(r / ch));
    std::vector<int64_t> cell(size_t(gx * gy), -1);  // point index per grid cell
    points->reserve(n);

    // Active squares at refinement level L: integer coordinates on a (gx 2^L) x (gy 2^L) grid.
    struct Square {
        uint32_t x, y;
    };
    std::vector<Square> active(size_t(gx * gy));
    for (int64_t i = 0; i < gx * gy; ++i)
        active[size_t(i)] = {static_cast<uint32_t>(i % gx), static_cast<uint32_t>(i / gx)};
    int level = 0;
    auto wrapX = [&](int64_t v) { return ((v % gx) + gx) % gx; };
    auto wrapY = [&](int64_t v) { return ((v % gy) + gy) % gy; };
    auto distance2 = [&](const Point2d& p, double x, double y) {
        double dx = std::abs(p.x - x), dy = std::abs(p.y - y);
        dx = std::min(dx, width - dx);
        dy = std::min(dy, height - dy);
        return dx * dx + dy * dy;
    };
    // Calls f(point) for the points in the grid cells around cell (cx, cy); stops when f does.
    std::vector<int64_t> columns(size_t(2 * reachX + 1));
    auto anyNeighbour = [&](int64_t cx, int64_t cy, auto&& f) {
        const bool inside = cx >= reachX && cx + reachX < gx;
        for (int dx = -reachX; dx <= reachX; ++dx)
            columns[size_t(dx + reachX)] = inside ? cx + dx : wrapX(cx + dx);
        for (int dy = -reachY; dy <= reachY; ++dy) {
            const int64_t* row = cell.data() + wrapY(cy + dy) * gx;
            for (int64_t x : columns) {
                const int64_t j = row[x];
                if (j >= 0 && f((*points)[size_t(j)])) return true;
            }
        }
        return false;
    };

    const uint64_t maxThrows = static_cast<uint64_t>(maxThrowsPerPoint * double(n)) + 100000;
    uint64_t state = Hash(seed, 0x64617274u), throws = 0, levelThrows = 0;
    size_t levelStart = active.size();
    while (points->size() < n) {
        if (active.empty() || throws >= maxThrows) {
            *error = "dart throwing: saturated after " + std::to_string(points->size()) + " of " +
                     std::to_string(n) + " points at relative radius " + std::to_string(relativeRadius);
            return false;
        }
        if (levelThrows >= levelStart / 2 && level < 24) {
            // Refine: split every active square, keep the children not inside one disc.
            std::vector<Square> next;
            next.reserve(active.size() * 2);
            const double sw = cw / double(int64_t(1) << (level + 1)), sh = ch / double(int64_t(1) << (level + 1));
            for (const Square& s : active) {
                const int64_t cx = s.x >> level, cy = s.y >> level;
                if (cell[size_t(cy * gx + cx)] >= 0) continue;
                for (uint32_t q = 0; q < 4; ++q) {
                    const Square c{2 * s.x + (q & 1), 2 * s.y + (q >> 1)};
                    const double x0 = c.x * sw, y0 = c.y * sh;
                    const bool covered = anyNeighbour(cx, cy, [&](const Point2d& p) {
                        return distance2(p, x0, y0) < r2 && distance2(p, x0 + sw, y0) < r2 &&
                               distance2(p, x0, y0 + sh) < r2 && distance2(p, x0 + sw, y0 + sh) < r2;
                    });
                    if (!covered) next.push_back(c);
                }
            }
            active.swap(next);
            ++level;
            levelStart = active.size();
            levelThrows = 0;
            continue;
        }
        const uint64_t h = MixBits(state += 0x9e3779b97f4a7c15ull);
        const size_t k = static_cast<size_t>(((h >> 32) * active.size()) >> 32);
        const Square s = active[k];
        const int64_t cx = s.x >> level, cy = s.y >> level;
        if (cell[size_t(cy * gx + cx)] >= 0) {  // its grid cell took a point meanwhile
            active[k] = active.back();
            active.pop_back();
            continue;
        }
        ++throws;
        ++levelThrows;
        const double scale = 1.0 / double(int64_t(1) << level);
        const uint64_t h2 = MixBits(h ^ 0xd1b54a32d192ed03ull);
        const double x = (s.x + HashToDouble(h2)) * scale * cw;
        const double y = (s.y + HashToDouble(MixBits(h2))) * scale * ch;
        if (anyNeighbour(cx, cy, [&](const Point2d& p) { return distance2(p, x, y) < r2; })) continue;
        cell[size_t(cy * gx + cx)] = static_cast<int64_t>(points->size());
        points->push_back({x < width ? x : 0.0, y < height ? y : 0.0});
        active[k] = active.back();
        active.pop_back();
    }
    return true;
}

}  // namespace tessera::samplers
