// Pruned packings (pruned_packing.h): validation, the shape order of the search, and lookups
// of a bounded colour function through a pruned packing (tile_texture.h).
#include <gtest/gtest.h>

#include <set>

#include "tessera/tiling/lattice_hash.h"
#include "tessera/tiling/pruned_packing.h"
#include "tessera/tiling/semi_stochastic_coloring.h"
#include "tessera/tiling/stochastic_coloring.h"
#include "tessera/tiling/tile_texture.h"

using namespace tessera::tiling;

namespace {

// The pruned set over C = 3 without the pair 0-2 (31 tiles) in 8 x 5, as
// `tessera tiling pack --colors 3 --set pruned --pairs 0-2 --method sat` writes it (8 x 4,
// 7 x 5 and 6 x 6 are unsatisfiable). Input data: the tests check it, they do not trust it.
const char* kPrunedC3 = R"(colors 3
size 8 5
 12 39 49 79 80 80 44 13
 31 37 67 77 71 68 41 40
 10 30 37 67 50 43 31 28
 27  1 36 49 70 41 13  3
  0  9 39 76 53 52 43  4
)";

Packing MustParse(const char* text) {
    Packing p;
    std::string error;
    EXPECT_TRUE(ParsePacking(text, "fixture", &p, &error)) << error;
    return p;
}

}  // namespace

TEST(PrunedPacking, ValidatesAndNamesItsPairs) {
    const Packing p = MustParse(kPrunedC3);
    PrunedPackingInfo info;
    std::string error;
    ASSERT_TRUE(ValidatePrunedPacking(p, &info, &error)) << error;
    ASSERT_EQ(info.excludedPairs.size(), 1u);
    EXPECT_TRUE((info.excludedPairs[0] == ColorPair{0, 2}));
    EXPECT_EQ(info.set.size(), 31);  // M_1 for C = 3 (thesis Table 2.1)
    EXPECT_EQ(info.duplicates, 40 - 31);
    TileSet expected;
    ASSERT_TRUE(PrunedTileSet(3, {{0, 2}}, &expected, &error));
    EXPECT_EQ(info.set.tiles, expected.tiles);
    // Not complete or compact: ValidatePacking refuses it (tiles twice).
    PackingKind kind;
    EXPECT_FALSE(ValidatePacking(p, &kind, &error));
}

TEST(PrunedPacking, RejectsMismatchesAndMissingTiles) {
    std::string error;
    // Swapping two tiles breaks the toroidal matching.
    Packing swapped = MustParse(kPrunedC3);
    std::swap(swapped.rows[0], swapped.rows[1]);
    EXPECT_FALSE(ValidatePrunedPacking(swapped, nullptr, &error));
    EXPECT_NE(error.find("do not match"), std::string::npos) << error;
    // A 2 x 2 torus of tile 0 matches, but its set {0} would be the pruned set of every pair,
    // which also holds the one-colour tiles of colours 1 and 2.
    Packing zeros;
    zeros.colors = 3;
    zeros.width = zeros.height = 2;
    zeros.rows.assign(4, 0);
    EXPECT_FALSE(ValidatePrunedPacking(zeros, nullptr, &error));
    EXPECT_NE(error.find("is missing"), std::string::npos) << error;
    // A complete packing is a pruned packing without pairs.
    Packing complete;
    ASSERT_TRUE(ReadPacking(std::string(TESSERA_DATA_DIR) + "/packings/complete_c3.txt", &complete,
                            &error)) << error;
    PrunedPackingInfo info;
    ASSERT_TRUE(ValidatePrunedPacking(complete, &info, &error)) << error;
    EXPECT_TRUE(info.excludedPairs.empty());
    EXPECT_EQ(info.duplicates, 0);
}

TEST(PrunedPacking, ShapesGoByAreaThenSquareness) {
    const auto shapes = PrunedPackingShapes(31, 2.0, 5);
    ASSERT_EQ(shapes.size(), 5u);
    // 31 is prime; 32 = 8 x 4; 33, 34: too long; 35 = 7 x 5; 36 = 6 x 6 (9 x 4 too long);
    // 38, 39: too long; 40 = 8 x 5.
    const std::vector<std::pair<int, int>> expect = {{8, 4}, {7, 5}, {6, 6}, {8, 5}, {7, 6}};
    EXPECT_EQ(shapes, expect);
    for (const auto& [w, h] : PrunedPackingShapes(146, 2.0, 30)) {
        EXPECT_GE(int64_t(w) * h, 146);
        EXPECT_LE(w, 2 * h);
        EXPECT_GE(w, h);
    }
}

TEST(PrunedPacking, BoundedColorFunctionLooksUpTheTilesItPlaces) {
    const Packing p = MustParse(kPrunedC3);
    // A semi-stochastic ramp from colour 0 (left) over 1 to 2 (right) with a band of pure
    // colour 1 in the middle: colours 0 and 2 never share a tile.
    ColorProbabilityGrid rho;
    rho.colors = 3;
    rho.width = 3;
    rho.height = 1;
    rho.weights = {1, 1, 0, 0, 1, 0, 0, 1, 1};
    const int X = 30, Y = 12;
    SemiStochasticColoring h;
    std::string error;
    ASSERT_TRUE(SemiStochasticColoring::FromGrid(rho, X, Y, 5, &h, &error)) << error;
    TileTextureMap map;
    ASSERT_TRUE(TileTextureMap::ForBoundedColorFunction(p, h, X, Y, &map, &error)) << error;
    std::set<int32_t> seen;
    for (int y = 0; y < Y; ++y)
        for (int x = 0; x < X; ++x) {
            const TileTextureCoord c = map.Lookup((x + 0.5) / X, (y + 0.25) / Y);
            EXPECT_EQ(c.tile, TileIndexAt(h, uint32_t(x), uint32_t(y), 3));
            EXPECT_EQ(p.At(c.packingX, c.packingY), c.tile);  // the packing holds it there
            EXPECT_NEAR(c.u * p.width - c.packingX, 0.5, 1e-9);
            EXPECT_NEAR(c.v * p.height - c.packingY, 0.25, 1e-9);
            seen.insert(c.tile);
        }
    EXPECT_GT(seen.size(), 10u);
    // A stochastic colouring lets 0 and 2 meet: the first tile the packing lacks is named.
    EXPECT_FALSE(TileTextureMap::ForBoundedColorFunction(p, StochasticColoring(3, 1), X, Y,
                                                         &map, &error));
    EXPECT_NE(error.find("which the packing does not hold"), std::string::npos) << error;
    // The direct form still insists on a complete packing.
    EXPECT_FALSE(TileTextureMap::ForColorFunction(p, h, X, Y, &map, &error));
    // And the checked form is bounded.
    EXPECT_FALSE(TileTextureMap::ForBoundedColorFunction(p, h, 1 << 14, 1 << 13, &map, &error));
    EXPECT_NE(error.find("2^26"), std::string::npos) << error;
}
