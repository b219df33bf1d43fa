// Point tile sets (thesis 4.5): the construction's promises, checked on a fresh small build
// and on the shipped sets.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <iterator>
#include <set>

#include "tessera/pointsets/metrics.h"
#include "tessera/pointsets/tile_set_builder.h"
#include "tessera/pointsets/tile_set_metrics.h"
#include "tessera/tiling/corner_tile.h"
#include "tessera/tiling/packing.h"

using namespace tessera;
using namespace tessera::pointsets;
using samplers::PointTileSet;

namespace {

std::string Shipped(const std::string& name) {
    return std::string(TESSERA_DATA_DIR) + "/tilesets/" + name;
}

PointTileSet ReadShipped(const std::string& name) {
    PointTileSet set;
    std::string error;
    EXPECT_TRUE(samplers::ReadPointTileSet(Shipped(name), &set, &error)) << error;
    return set;
}

struct Built {
    PointTileSet set;
    TileSetFrame frame;
};

// The small build the construction's tests look at (C = 2, nt = 16).
TileSetBuildOptions SmallOptions(samplers::TileSetMethod method, int jobs) {
    TileSetBuildOptions o;
    o.method = method;
    o.colors = 2;
    o.pointsPerTile = 16;
    o.seed = 5;
    o.jobs = jobs;
#ifdef TESSERA_SANITIZED_TESTS
    // Two restarts instead of FPO's 16: the same code paths, a quarter of the time, which
    // under ASan is minutes per build (CGAL's allocations).
    if (method == samplers::TileSetMethod::Fpo) o.restarts = 2;
#endif
    return o;
}

const Built& SmallBuild(samplers::TileSetMethod method) {
    static std::map<int, Built> cache;
    auto it = cache.find(int(method));
    if (it != cache.end()) return it->second;
    const TileSetBuildOptions o = SmallOptions(method, 2);
    Built b;
    std::string error;
    EXPECT_TRUE(BuildPointTileSet(o, &b.set, &b.frame, &error)) << error;
    return cache[int(method)] = std::move(b);
}

// The frame points a tile must hold, derived here from the offsets (not by the builder's code):
// a point belongs to the tile whose half-open square contains it.
std::vector<samplers::Point2d> ExpectedFramePoints(const TileSetFrame& f, int32_t index, int C) {
    const tiling::CornerColors cc = tiling::TileCorners(index, C);
    std::vector<samplers::Point2d> out;
    // (lattice point of the region relative to the tile's SW corner, region points)
    auto add = [&](const std::vector<samplers::Point2d>& pts, int ox, int oy) {
        for (const auto& o : pts) {
            // Region anchored at lattice point (ox, oy); tile-local position.
            const bool inX = ox == 0 ? o.x >= 0 : o.x < 0;
            const bool inY = oy == 0 ? o.y >= 0 : o.y < 0;
            if (inX && inY) out.push_back({ox == 0 ? o.x : 1 + o.x, oy == 0 ? o.y : 1 + o.y});
        }
    };
    add(f.corners[size_t(cc.sw())], 0, 0);
    add(f.corners[size_t(cc.se())], 1, 0);
    add(f.corners[size_t(cc.nw())], 0, 1);
    add(f.corners[size_t(cc.ne())], 1, 1);
    add(f.horizontal[size_t(cc.sw() * C + cc.se())], 0, 0);
    add(f.horizontal[size_t(cc.nw() * C + cc.ne())], 0, 1);
    add(f.vertical[size_t(cc.sw() * C + cc.nw())], 0, 0);
    add(f.vertical[size_t(cc.se() * C + cc.ne())], 1, 0);
    return out;
}

bool Contains(const std::vector<samplers::Point2d>& pts, samplers::Point2d p) {
    for (const auto& q : pts)
        if (q == p) return true;
    return false;
}

class TileSetBuild : public ::testing::TestWithParam<samplers::TileSetMethod> {};

TEST_P(TileSetBuild, ExactlyNtPointsPerTileAllInTheUnitSquare) {
    const Built& b = SmallBuild(GetParam());
    ASSERT_EQ(b.set.TileIndices().size(), 16u);
    for (int32_t i : b.set.TileIndices()) {
        const auto& pts = b.set.Tile(i)->points;
        EXPECT_EQ(pts.size(), 16u);
        for (const auto& p : pts) EXPECT_TRUE(p.x >= 0 && p.x < 1 && p.y >= 0 && p.y < 1);
    }
}

TEST_P(TileSetBuild, SharedOctagonAndEdgePointsAreIdenticalAndInteriorsAvoidThem) {
    const Built& b = SmallBuild(GetParam());
    const double d = b.frame.edge;
    size_t shared = 0;
    for (int32_t i : b.set.TileIndices()) {
        const auto& pts = b.set.Tile(i)->points;
        const auto expected = ExpectedFramePoints(b.frame, i, 2);
        for (const auto& p : expected) EXPECT_TRUE(Contains(pts, p)) << "tile " << i;
        shared += expected.size();
        // Every other point is interior: outside all octagon and edge regions.
        for (const auto& p : pts)
            if (!Contains(expected, p)) {
                EXPECT_FALSE(InTileFrame(p, d)) << "tile " << i;
            }
        EXPECT_LT(expected.size(), pts.size());
    }
    EXPECT_GT(shared, 0u);
    // The frame regions hold only their own points.
    for (const auto& c : b.frame.corners)
        for (const auto& o : c) EXPECT_TRUE(InOctagon(o, d));
    for (const auto& e : b.frame.horizontal)
        for (const auto& o : e) EXPECT_TRUE(InHorizontalEdge(o, d));
    for (const auto& e : b.frame.vertical)
        for (const auto& o : e) EXPECT_TRUE(InVerticalEdge(o, d));
}

TEST_P(TileSetBuild, RankOrderIsTheFarthestPointOrder) {
    // A.3: after the two random starts, every point is the one farthest (toroidally, the tile
    // as a unit torus) from the points before it.
    const Built& b = SmallBuild(GetParam());
    auto dist2 = [](samplers::Point2d a, samplers::Point2d c) {
        double dx = std::fabs(a.x - c.x), dy = std::fabs(a.y - c.y);
        dx = std::min(dx, 1 - dx), dy = std::min(dy, 1 - dy);
        return dx * dx + dy * dy;
    };
    for (int32_t i : b.set.TileIndices()) {
        const auto& p = b.set.Tile(i)->points;
        for (size_t k = 2; k < p.size(); ++k) {
            auto toPrefix = [&](size_t j) {
                double m = 1e300;
                for (size_t q = 0; q < k; ++q) m = std::min(m, dist2(p[j], p[q]));
                return m;
            };
            const double mine = toPrefix(k);
            for (size_t j = k + 1; j < p.size(); ++j) ASSERT_GE(mine, toPrefix(j)) << "tile " << i << " k " << k;
        }
    }
}

TEST_P(TileSetBuild, PartitionsArePartitionsWithWellSpreadSubsets) {
    const Built& b = SmallBuild(GetParam());
    const auto& ks = b.set.Header().partitionSizes;
    ASSERT_EQ(ks, (std::vector<int>{2, 4, 8}));  // K = 16 = nt is no partition
    for (int32_t i : b.set.TileIndices()) {
        const auto* t = b.set.Tile(i);
        ASSERT_EQ(t->partitions.size(), ks.size());
        for (size_t j = 0; j < ks.size(); ++j) {
            std::vector<int> count(size_t(16 / ks[j]), 0);
            for (uint16_t s : t->partitions[j]) ++count.at(s);
            for (int c : count) EXPECT_EQ(c, ks[j]);
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Methods, TileSetBuild,
                         ::testing::Values(samplers::TileSetMethod::Fpo, samplers::TileSetMethod::Ccvt),
                         [](const auto& param) { return std::string(samplers::TileSetMethodName(param.param)); });

TEST(TileSetBuild, DifferentJobCountsGiveTheSameSet) {
    const TileSetBuildOptions o = SmallOptions(samplers::TileSetMethod::Fpo, 1);
    PointTileSet one;
    std::string error;
    ASSERT_TRUE(BuildPointTileSet(o, &one, nullptr, &error)) << error;
    EXPECT_EQ(samplers::SerializePointTileSet(one),
              samplers::SerializePointTileSet(SmallBuild(samplers::TileSetMethod::Fpo).set));
}

TEST(ShippedTileSets, FpoC2Nt64SeamsHoldAbove085) {
    const PointTileSet set = ReadShipped("fpo-c2-complete-nt64.tset");
    SeamReport r;
    std::string error;
    ASSERT_TRUE(SeamCheck(set, &r, &error)) << error;
    EXPECT_EQ(r.blocks, 512);  // 2^9 colourings, all allowed for a complete set
    EXPECT_GE(r.seamMindist, 0.85);
    EXPECT_GE(r.withinMindist, 0.85);
    EXPECT_NEAR(set.Header().seamMindist, r.seamMindist, 1e-12);
}

TEST(ShippedTileSets, SeamCheckSeesAMisfit) {
    // The check can fail: move a point of one tile onto its right neighbour's border region.
    PointTileSet set = ReadShipped("fpo-c2-complete-nt64.tset");
    SeamReport before, after;
    std::string error;
    ASSERT_TRUE(SeamCheck(set, &before, &error)) << error;
    samplers::PointTile t = *set.Tile(5);
    samplers::Point2d& p = t.points.back();
    p = {0.999999, 0.5};
    set.AddTile(t);
    ASSERT_TRUE(SeamCheck(set, &after, &error)) << error;
    EXPECT_LT(after.seamMindist, before.seamMindist);
}

TEST(ShippedTileSets, PackingMetricsAndPartitionQuality) {
    for (const char* name : {"fpo-c2-complete-nt64.tset", "ccvt-c2-complete-nt64.tset"}) {
        const PointTileSet set = ReadShipped(name);
        // Each subset's average mindist (within the tile as a unit torus, relative to dmax of
        // K points): the partition spreads every subset, far above a plain split by rank.
        for (size_t j = 0; j < set.Header().partitionSizes.size(); ++j) {
            const int K = set.Header().partitionSizes[j];
            if (K < 4) continue;  // two points: their distance is all there is
            double sum = 0, naive = 0;
            int count = 0;
            for (int32_t i : set.TileIndices()) {
                const auto* t = set.Tile(i);
                const int m = set.PointsPerTile() / K;
                for (int s = 0; s < m; ++s) {
                    std::vector<samplers::Point2d> sub, split;
                    for (size_t q = 0; q < t->points.size(); ++q) {
                        if (t->partitions[j][q] == s) sub.push_back(t->points[q]);
                        if (int(q) % m == s) split.push_back(t->points[q]);
                    }
                    double mn, avg;
                    Mindists(sub, &mn, &avg);
                    sum += avg;
                    Mindists(split, &mn, &avg);
                    naive += avg;
                    ++count;
                }
            }
            EXPECT_GT(sum / count, 0.70) << name << " K=" << K;
            EXPECT_GT(sum / count, naive / count) << name << " K=" << K;
        }
    }
}

TEST(ShippedTileSets, CcvtC2PackingsMeetTable42) {
    // Table 4.2's targets on the shipped CCVT sets (seed 1, improved step): E' at most the
    // thesis's, mean mindist at least the thesis's, deltaX at least 0.60 (the aim).
    // Before the interiors' samples were drawn at the tile density and polished, nt = 16 had
    // E' 18.1e-3 and mean mindist 0.798 (docs/tilesets.md).
    struct Row {
        int nt;
        double energy, avgMindist;  // the thesis's
    };
    tiling::Packing packing;
    std::string error;
    ASSERT_TRUE(tiling::ReadPacking(std::string(TESSERA_DATA_DIR) + "/packings/complete_c2.txt", &packing, &error))
        << error;
    for (const Row& r : {Row{16, 7.34e-3, 0.849}, Row{64, 6.00e-3, 0.863}, Row{256, 4.02e-3, 0.876}}) {
        const PointTileSet set = ReadShipped("ccvt-c2-complete-nt" + std::to_string(r.nt) + ".tset");
        std::vector<samplers::Point2d> pts;
        int side = 0;
        ASSERT_TRUE(PackingPoints(set, packing, &pts, &side, &error)) << error;
        PointSetStats stats;
        ASSERT_TRUE(ComputeStats(pts, &stats, &error)) << error;
        EXPECT_LE(stats.energy, r.energy) << "nt " << r.nt;
        EXPECT_GE(stats.avgMindist, r.avgMindist) << "nt " << r.nt;
        EXPECT_GE(stats.mindist, 0.60) << "nt " << r.nt;
    }
}

TEST(ShippedTileSets, FileRoundTripIsByteExact) {
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(std::string(TESSERA_DATA_DIR) + "/tilesets"))
        if (entry.path().extension() == ".tset") names.push_back(entry.path().filename().string());
    EXPECT_GE(names.size(), 30u);
    for (const std::string& name : names) {
        const PointTileSet set = ReadShipped(name);
        std::ifstream f(Shipped(name), std::ios::binary);
        const std::string bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
        EXPECT_EQ(samplers::SerializePointTileSet(set), bytes) << name;
    }
}

}  // namespace
