#include "tessera/samplers/low_discrepancy.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <set>
#include <vector>

#include "statistics.h"
#include "tessera/samplers/hash.h"

using namespace tessera::samplers;
using tessera::samplers::testing::ChiSquareThreshold;
using tessera::samplers::testing::ChiSquareUniform;

namespace {

// True if the n = 2^m points form a (0,m,2)-net in base 2: every elementary interval
// [a 2^-j, (a+1) 2^-j) x [b 2^-(m-j), (b+1) 2^-(m-j)) holds exactly one point.
::testing::AssertionResult IsZeroMTwoNet(const std::vector<Point2d>& pts, int m) {
    if (pts.size() != (size_t(1) << m))
        return ::testing::AssertionFailure() << "size " << pts.size() << " != 2^" << m;
    for (int j = 0; j <= m; ++j) {
        const int nx = 1 << j, ny = 1 << (m - j);
        std::vector<int> count(size_t(nx) * ny, 0);
        for (const Point2d& p : pts) {
            if (!(p.x >= 0 && p.x < 1 && p.y >= 0 && p.y < 1))
                return ::testing::AssertionFailure() << "point outside [0,1)^2";
            int ix = static_cast<int>(p.x * nx), iy = static_cast<int>(p.y * ny);
            if (++count[size_t(iy) * nx + ix] > 1)
                return ::testing::AssertionFailure()
                       << "interval " << nx << "x" << ny << " (" << ix << "," << iy
                       << ") holds two points, m = " << m;
        }
    }
    return ::testing::AssertionSuccess();
}

std::vector<Point2d> Prefix(const std::function<Point2d(uint32_t)>& f, uint32_t start,
                            uint32_t n) {
    std::vector<Point2d> pts;
    for (uint32_t i = 0; i < n; ++i) pts.push_back(f(start + i));
    return pts;
}

}  // namespace

TEST(RadicalInverse, KnownValues) {
    EXPECT_EQ(RadicalInverse(2, 0), 0.0);
    EXPECT_EQ(RadicalInverse(2, 1), 0.5);
    EXPECT_EQ(RadicalInverse(2, 2), 0.25);
    EXPECT_EQ(RadicalInverse(2, 3), 0.75);
    EXPECT_DOUBLE_EQ(RadicalInverse(3, 1), 1.0 / 3);
    EXPECT_DOUBLE_EQ(RadicalInverse(3, 5), 2.0 / 3 + 1.0 / 9);  // 5 = 12_3 -> 0.21_3
    EXPECT_DOUBLE_EQ(RadicalInverse(5, 7), 2.0 / 5 + 1.0 / 25);  // 7 = 12_5
    EXPECT_LT(RadicalInverse(2, ~uint64_t(0)), 1.0);
    EXPECT_LT(RadicalInverse(3, 3486784400ull), 1.0);  // 3^20 - 1: all digits 2
}

TEST(RadicalInverse, InverseRoundTrip) {
    for (int base : {2, 3, 5, 7}) {
        const int nDigits = 6;
        uint64_t count = 1;
        for (int i = 0; i < nDigits; ++i) count *= base;
        for (uint64_t a = 0; a < count; a += 7) {
            // Reversed digits as an integer: RadicalInverse * base^nDigits.
            uint64_t reversed = static_cast<uint64_t>(std::llround(RadicalInverse(base, a) * count));
            EXPECT_EQ(InverseRadicalInverse(reversed, base, nDigits), a);
        }
    }
}

TEST(Primes, Table) {
    EXPECT_EQ(Prime(0), 2);
    EXPECT_EQ(Prime(1), 3);
    EXPECT_EQ(Prime(9), 29);
    EXPECT_EQ(Prime(999), 7919);
}

TEST(PermutationElement, IsAPermutation) {
    for (uint32_t n : {1u, 2u, 3u, 5u, 16u, 17u, 100u, 1000u, 4099u}) {
        for (uint32_t seed : {0u, 1u, 0xdeadbeefu, 123456789u}) {
            std::vector<char> seen(n, 0);
            for (uint32_t i = 0; i < n; ++i) {
                uint32_t p = PermutationElement(i, n, seed);
                ASSERT_LT(p, n);
                ASSERT_FALSE(seen[p]) << "n " << n << " seed " << seed;
                seen[p] = 1;
            }
        }
    }
}

TEST(PermutationElement, SeedsDiffer) {
    const uint32_t n = 64;
    int same = 0;
    for (uint32_t i = 0; i < n; ++i) same += PermutationElement(i, n, 1) == PermutationElement(i, n, 2);
    EXPECT_LT(same, 10);
}

TEST(PermutationElement, UniformPositions) {
    // Where element 0 lands over many seeds: uniform over n.
    const uint32_t n = 13;
    std::vector<int> counts(n, 0);
    for (uint32_t s = 0; s < 13000; ++s) ++counts[PermutationElement(0, n, uint32_t(Hash(s)))];
    EXPECT_LT(ChiSquareUniform(counts), ChiSquareThreshold(n - 1));
}

TEST(ScrambledRadicalInverse, TableMatchesDirect) {
    for (int base : {2, 3, 5, 13, 97}) {
        DigitPermutation perm(base, 42);
        for (uint64_t a : {0ull, 1ull, 2ull, 4ull, 17ull, 1000ull, 123456789ull, ~0ull}) {
            double v = ScrambledRadicalInverse(base, a, 42);
            EXPECT_EQ(perm.RadicalInverse(a), v);
            EXPECT_GE(v, 0.0);
            EXPECT_LT(v, 1.0);
        }
    }
}

TEST(ScrambledRadicalInverse, KeepsStratification) {
    // The first base^k values fall one into each interval of width base^-k.
    for (int base : {2, 3, 5, 7}) {
        for (uint64_t seed : {1ull, 99ull}) {
            int count = 1;
            for (int k = 0; k < 4; ++k) count *= base;
            std::vector<int> hits(count, 0);
            for (int a = 0; a < count; ++a) {
                double v = ScrambledRadicalInverse(base, a, seed);
                ++hits[static_cast<int>(v * count)];
            }
            for (int h : hits) EXPECT_EQ(h, 1) << "base " << base;
        }
    }
}

TEST(ScrambledRadicalInverse, SeedsDiffer) {
    int same = 0;
    for (uint64_t a = 0; a < 100; ++a)
        same += ScrambledRadicalInverse(3, a, 1) == ScrambledRadicalInverse(3, a, 2);
    EXPECT_LT(same, 5);
    // Not the plain radical inverse either.
    EXPECT_NE(ScrambledRadicalInverse(5, 12, 7), RadicalInverse(5, 12));
}

TEST(Sobol, FirstValues) {
    // Dimension 0: van der Corput; dimension 1 (natural order, not Gray code): 0, 1/2, 3/4,
    // 1/4, 5/8, 1/8, 3/8, 7/8.
    const double y[] = {0, 0.5, 0.75, 0.25, 0.625, 0.125, 0.375, 0.875};
    for (uint32_t i = 0; i < 8; ++i) {
        EXPECT_EQ(FixedToUnit(Sobol32(i, 0)), RadicalInverse(2, i));
        EXPECT_EQ(FixedToUnit(Sobol32(i, 1)), y[i]) << i;
    }
}

TEST(Sobol, UnscrambledIsZeroTwoSequence) {
    auto f = [](uint32_t i) { return Sobol02(i, 0); };
    for (int m = 0; m <= 14; ++m) EXPECT_TRUE(IsZeroMTwoNet(Prefix(f, 0, 1u << m), m));
}

TEST(OwenScramble, NetPropertyOfEveryPowerOfTwoPrefix) {
    for (uint64_t seed : {1ull, 2ull, 12345ull, 0xfeedfaceull}) {
        auto full = [seed](uint32_t i) { return Sobol02(i, seed); };
        auto fast = [seed](uint32_t i) { return FastOwenSobol02(i, seed); };
        for (int m = 0; m <= 14; ++m) {
            EXPECT_TRUE(IsZeroMTwoNet(Prefix(full, 0, 1u << m), m)) << "seed " << seed;
            EXPECT_TRUE(IsZeroMTwoNet(Prefix(fast, 0, 1u << m), m)) << "fast, seed " << seed;
        }
        // Every aligned block of 2^m consecutive points is a net as well (the samplers use
        // such blocks, one per pixel).
        for (int m : {2, 5, 8})
            for (uint32_t block : {1u, 3u, 77u})
                EXPECT_TRUE(IsZeroMTwoNet(Prefix(full, block << m, 1u << m), m));
    }
}

TEST(OwenScramble, SeedsGiveDifferentPoints) {
    for (auto scrambled : {Sobol02, FastOwenSobol02}) {
        int same = 0;
        for (uint32_t i = 0; i < 256; ++i) {
            Point2d a = scrambled(i, 1), b = scrambled(i, 2), u = Sobol02(i, 0);
            same += a == b;
            EXPECT_FALSE(a == u && i > 0);
        }
        EXPECT_EQ(same, 0);
    }
}

TEST(OwenScramble, IsABijection) {
    // On the top 16 bits (the low bits below them then follow the same coins).
    for (uint32_t seed : {7u, 8u}) {
        std::set<uint32_t> outFull, outFast;
        for (uint32_t v = 0; v < (1u << 16); ++v) {
            outFull.insert(OwenScramble32(v << 16, seed) >> 16);
            outFast.insert(FastOwenScramble32(v << 16, seed) >> 16);
        }
        EXPECT_EQ(outFull.size(), size_t(1) << 16);
        EXPECT_EQ(outFast.size(), size_t(1) << 16);
    }
}

TEST(OwenScramble, ScrambledValueIsUniformOverSeeds) {
    // Nested uniform scrambling maps any fixed input to a uniform random value.
    for (uint32_t input : {0u, 0x80000000u, 0x12345678u}) {
        std::vector<int> full(64, 0), fast(64, 0);
        for (uint32_t s = 0; s < 64 * 200; ++s) {
            uint32_t seed = static_cast<uint32_t>(Hash(s, 17));
            ++full[OwenScramble32(input, seed) >> 26];
            ++fast[FastOwenScramble32(input, seed) >> 26];
        }
        EXPECT_LT(ChiSquareUniform(full), ChiSquareThreshold(63)) << input;
        EXPECT_LT(ChiSquareUniform(fast), ChiSquareThreshold(63)) << input;
    }
}

TEST(FixedToUnitFloat, NeverOne) {
    EXPECT_LT(FixedToUnitFloat(0xffffffffu), 1.0f);
    EXPECT_EQ(FixedToUnitFloat(0), 0.0f);
    EXPECT_EQ(FixedToUnitFloat(0x80000000u), 0.5f);
    EXPECT_EQ(FixedToUnitFloat(0x7fffffffu), 0.5f - 0x1p-25f);  // truncated, not rounded up
    EXPECT_EQ(FixedToUnitFloat(1), 0x1p-32f);                   // full precision near 0
}

TEST(Sobol, FastOwenSobol32MatchesComposition) {
    for (uint32_t i : {0u, 1u, 77u, 123456u, 0xffffffffu})
        for (int d = 0; d < 2; ++d)
            EXPECT_EQ(FastOwenSobol32(i, d, 99), FastOwenScramble32(Sobol32(i, d), 99));
}

// The vectorised block (whichever clone this CPU runs) against the scalar primitives it
// stands for, value by value, for every power-of-two count it accepts and every block start.
TEST(Sobol, ShuffledBlockMatchesScalarComposition) {
    uint64_t state = 12345;
    int compared = 0;
    for (uint32_t n = 1; n <= 256; n *= 2) {
        for (int trial = 0; trial < 8; ++trial) {
            state = MixBits(state + 0x9e3779b97f4a7c15ull);
            const uint32_t permutationSeed = uint32_t(state), scrambleSeed = uint32_t(state >> 32);
            for (bool both : {false, true}) {
                for (uint32_t first = 0; first < n; first += kShuffledSobolBlock) {
                    float x[kShuffledSobolBlock], y[kShuffledSobolBlock];
                    ShuffledFastOwenSobolBlock(x, both ? y : nullptr, first, n - 1,
                                               permutationSeed, scrambleSeed, ~scrambleSeed);
                    for (uint32_t k = 0; k < uint32_t(kShuffledSobolBlock) && first + k < n; ++k) {
                        const uint32_t index = PermutationElement(first + k, n, permutationSeed);
                        ASSERT_EQ(x[k], FixedToUnitFloat(FastOwenSobol32(index, 0, scrambleSeed)))
                            << "n " << n << " i " << first + k;
                        if (both)
                            ASSERT_EQ(y[k],
                                      FixedToUnitFloat(FastOwenSobol32(index, 1, ~scrambleSeed)))
                                << "n " << n << " i " << first + k;
                        ++compared;
                    }
                }
            }
        }
    }
    EXPECT_EQ(compared, 2 * 8 * 511);
}

TEST(Sobol, Index64AgreesBelow2To32) {
    for (uint32_t i : {0u, 1u, 77u, 123456u, 0xffffffffu})
        for (int d = 0; d < 2; ++d) EXPECT_EQ(Sobol32Index64(i, d), Sobol32(i, d));
}
