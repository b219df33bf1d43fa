#include "tessera/tiling/pruned_packing.h"

#include <algorithm>
#include <cmath>

#include "tessera/tiling/tile_texture.h"

namespace tessera::tiling {

std::vector<ColorPair> PairsAbsentFrom(const TileSet& set) {
    std::vector<ColorPair> pairs;
    for (int a = 0; a < set.colors; ++a)
        for (int b = a + 1; b < set.colors; ++b) {
            bool found = false;
            for (int32_t t : set.tiles)
                if (TileHasPair(t, set.colors, {a, b})) {
                    found = true;
                    break;
                }
            if (!found) pairs.push_back({a, b});
        }
    return pairs;
}

bool ValidatePrunedPacking(const Packing& p, PrunedPackingInfo* info, std::string* error) {
    auto fail = [&](const std::string& what) {
        if (error) *error = (p.source.empty() ? "" : p.source + ": ") + what;
        return false;
    };
    std::string why;
    if (!CheckColorCount(p.colors, &why)) return fail(why);
    if (p.width < 1 || p.height < 1 || p.TileCount() != int64_t(p.rows.size()))
        return fail("size does not match the tile indices");
    const int64_t all = CompleteTileCount(p.colors);
    for (int32_t t : p.rows)
        if (t < 0 || t >= all)
            return fail("index " + std::to_string(t) + " is out of range 0.." +
                        std::to_string(all - 1));
    VertexColoring v;
    if (!ColoringFromPacking(p, &v, &why)) {
        if (error) *error = why;
        return false;
    }
    PrunedPackingInfo r;
    r.set = TileSetOfPacking(p);
    r.excludedPairs = PairsAbsentFrom(r.set);
    TileSet expected;
    if (!PrunedTileSet(p.colors, r.excludedPairs, &expected, &why)) return fail(why);
    if (expected.tiles != r.set.tiles) {
        int32_t missing = -1;
        for (int32_t t : expected.tiles)
            if (!r.set.Contains(t)) {
                missing = t;
                break;
            }
        const CornerColors c = TileCorners(missing, p.colors);
        return fail("not a pruned set: tile " + std::to_string(missing) + " (nw,sw,se,ne = " +
                    std::to_string(c.nw()) + "," + std::to_string(c.sw()) + "," +
                    std::to_string(c.se()) + "," + std::to_string(c.ne()) +
                    ") carries no excluded pair but is missing");
    }
    r.duplicates = p.TileCount() - r.set.size();
    if (info) *info = std::move(r);
    return true;
}

std::vector<std::pair<int, int>> PrunedPackingShapes(int64_t tileCount, double maxAspect,
                                                     int count) {
    std::vector<std::pair<int, int>> shapes;
    if (tileCount < 1 || count < 1 || !(maxAspect >= 1)) return shapes;
    for (int64_t area = std::max<int64_t>(tileCount, 4); int(shapes.size()) < count; ++area) {
        std::vector<std::pair<int, int>> here;
        for (int64_t h = int64_t(std::sqrt(double(area))) + 1; h >= 2; --h) {
            if (area % h != 0 || area / h < h) continue;
            const int64_t w = area / h;
            if (double(w) > maxAspect * double(h)) break;  // smaller h only gets longer
            here.emplace_back(int(w), int(h));
        }
        std::sort(here.begin(), here.end(), [](const auto& a, const auto& b) {
            return a.first - a.second < b.first - b.second;
        });
        for (const auto& s : here)
            if (int(shapes.size()) < count) shapes.push_back(s);
        if (area > 64 * tileCount + 64) break;  // no shape within the aspect bound
    }
    return shapes;
}

}  // namespace tessera::tiling
