#include "tessera/samplers/low_discrepancy.h"

#include <algorithm>
#include <cmath>

#include "tessera/samplers/hash.h"

namespace tessera::samplers {

namespace detail {
namespace {
constexpr ReversedSobol1Table MakeReversedSobol1Table() {
    // Columns of the generator matrix, bit-reversed: c_0 = 1, c_{j+1} = c_j ^ (c_j << 1)
    // (the reversal of v_{j+1} = v_j ^ (v_j >> 1) from the top bit).
    uint32_t columns[32] = {};
    uint32_t c = 1;
    for (int j = 0; j < 32; ++j, c ^= c << 1) columns[j] = c;
    ReversedSobol1Table t{};
    for (int k = 0; k < 4; ++k)
        for (uint32_t b = 0; b < 256; ++b) {
            uint32_t r = 0;
            for (int j = 0; j < 8; ++j)
                if (b >> j & 1) r ^= columns[8 * k + j];
            t.bytes[k][b] = r;
        }
    return t;
}
}  // namespace
constexpr ReversedSobol1Table kReversedSobol1 = MakeReversedSobol1Table();
}  // namespace detail

namespace {
// FixedToUnitFloat without its count of leading zeros (which does not vectorise): smearing
// the top bit down gives the bits below the top 24 significant ones as smear >> 24.
inline float FixedToUnitFloatSmeared(uint32_t v) {
    uint32_t smear = v | v >> 1;
    smear |= smear >> 2;
    smear |= smear >> 4;
    smear |= smear >> 8;
    smear |= smear >> 16;
    v &= ~(smear >> 24);
    return static_cast<float>(v) * 0x1p-32f;
}

template <bool kBoth>
inline void ShuffledFastOwenSobolBlock(float* x, float* y, uint32_t first, uint32_t w,
                                       uint32_t permutationSeed, uint32_t scrambleX,
                                       uint32_t scrambleY) {
    for (uint32_t k = 0; k < kShuffledSobolBlock; ++k) {
        const uint32_t index = PermutationElementPow2(first + k, w, permutationSeed);
        x[k] = FixedToUnitFloatSmeared(
            ReverseBits32(detail::LaineKarrasPermutation(index, scrambleX)));
        if (kBoth) {
            // index <= w < 256: one byte of the table (detail::ReversedSobol1 without its branch).
            const uint32_t sobol1 = detail::kReversedSobol1.bytes[0][index];
            y[k] = FixedToUnitFloatSmeared(
                ReverseBits32(detail::LaineKarrasPermutation(sobol1, scrambleY)));
        }
    }
}
}  // namespace

// Loops without branches: GCC vectorises them, 8 lanes wide in the AVX2 clone.
__attribute__((target_clones("avx2", "default"))) void ShuffledFastOwenSobolBlock(
    float* x, float* y, uint32_t first, uint32_t w, uint32_t permutationSeed,
    uint32_t scrambleX, uint32_t scrambleY) {
    if (y)
        ShuffledFastOwenSobolBlock<true>(x, y, first, w, permutationSeed, scrambleX, scrambleY);
    else
        ShuffledFastOwenSobolBlock<false>(x, y, first, w, permutationSeed, scrambleX, scrambleY);
}

double RadicalInverse(int base, uint64_t a) {
    if (base == 2) return std::min(ReverseBits64(a) * 0x1p-64, kOneMinusEpsilon);
    const double invBase = 1.0 / base;
    // Digits reversed into an integer while that is exact, then one rounding.
    uint64_t reversed = 0;
    double invBaseM = 1;
    while (a) {
        uint64_t next = a / base;
        uint64_t digit = a - next * base;
        reversed = reversed * base + digit;
        invBaseM *= invBase;
        a = next;
    }
    return std::min(reversed * invBaseM, kOneMinusEpsilon);
}

int ScrambledDigitCount(int base) {
    // Digit positions whose largest contribution (base-1) * base^-k still changes 1 - x.
    const double invBase = 1.0 / base;
    double invBaseM = invBase;
    int n = 0;
    while (1 - (base - 1) * invBaseM < 1) {
        ++n;
        invBaseM *= invBase;
    }
    return n;
}

namespace {
// Horner evaluation of 0.d0 d1 d2 ... in `base`, shared by both scrambled variants so that
// they agree bit for bit.
double DigitsToUnit(const uint32_t* digits, int n, int base) {
    const double invBase = 1.0 / base;
    double r = 0;
    for (int k = n - 1; k >= 0; --k) r = (r + digits[k]) * invBase;
    return std::min(r, kOneMinusEpsilon);
}

uint32_t DigitSeed(uint64_t seed, int base, int position) {
    return static_cast<uint32_t>(Hash(seed, base, position));
}
}  // namespace

double ScrambledRadicalInverse(int base, uint64_t a, uint64_t seed) {
    const int n = ScrambledDigitCount(base);
    uint32_t digits[64];
    for (int k = 0; k < n; ++k) {
        uint64_t next = a / base;
        uint32_t digit = static_cast<uint32_t>(a - next * base);
        digits[k] = PermutationElement(digit, base, DigitSeed(seed, base, k));
        a = next;
    }
    return DigitsToUnit(digits, n, base);
}

DigitPermutation::DigitPermutation(int base, uint64_t seed)
    : base_(base), nDigits_(ScrambledDigitCount(base)) {
    permutations_.resize(static_cast<size_t>(nDigits_) * base_);
    for (int k = 0; k < nDigits_; ++k) {
        uint32_t s = DigitSeed(seed, base, k);
        for (int d = 0; d < base_; ++d)
            permutations_[static_cast<size_t>(k) * base_ + d] =
                static_cast<uint16_t>(PermutationElement(d, base_, s));
    }
    tails_.assign(nDigits_ + 1, 0.0);
    const double invBase = 1.0 / base_;
    for (int k = nDigits_ - 1; k >= 0; --k)
        tails_[k] = (tails_[k + 1] + permutations_[static_cast<size_t>(k) * base_]) * invBase;
}

double DigitPermutation::RadicalInverse(uint64_t a) const {
    // Digits until a runs out; the positions above hold permuted zeros, whose Horner value is
    // precomputed. Same operations in the same order as DigitsToUnit, so the same bits.
    uint32_t digits[64];
    int k = 0;
    for (; a != 0 && k < nDigits_; ++k) {
        uint64_t next = a / base_;
        uint32_t digit = static_cast<uint32_t>(a - next * base_);
        digits[k] = permutations_[static_cast<size_t>(k) * base_ + digit];
        a = next;
    }
    const double invBase = 1.0 / base_;
    double r = tails_[k];
    for (--k; k >= 0; --k) r = (r + digits[k]) * invBase;
    return std::min(r, kOneMinusEpsilon);
}

uint64_t InverseRadicalInverse(uint64_t reversedDigits, int base, int nDigits) {
    uint64_t index = 0;
    for (int i = 0; i < nDigits; ++i) {
        uint64_t digit = reversedDigits % base;
        reversedDigits /= base;
        index = index * base + digit;
    }
    return index;
}

int Prime(int i) {
    static const std::vector<int> primes = [] {
        std::vector<int> p;
        for (int c = 2; static_cast<int>(p.size()) < kPrimeTableSize; ++c) {
            bool isPrime = true;
            for (int q : p) {
                if (q * q > c) break;
                if (c % q == 0) {
                    isPrime = false;
                    break;
                }
            }
            if (isPrime) p.push_back(c);
        }
        return p;
    }();
    return primes[i];
}

uint32_t OwenScramble32(uint32_t value, uint32_t seed) {
    // Bit b (counted from the top) is flipped by a coin that depends on the seed and the b
    // original bits above it: one independent coin per node of the binary tree of intervals,
    // which is exactly nested uniform scrambling (to 32 bits).
    const uint64_t s = MixBits(seed + 0x5851f42d4c957f2dull);
    uint32_t result = value;
    for (int b = 0; b < 32; ++b) {
        uint64_t prefix = b == 0 ? 0 : value >> (32 - b);
        uint64_t node = (uint64_t(1) << b) | prefix;  // unique per (depth, prefix)
        if (MixBits(node ^ s) >> 63) result ^= 1u << (31 - b);
    }
    return result;
}

Point2d Sobol02(uint32_t index, uint64_t seed) {
    uint32_t x = Sobol32(index, 0), y = Sobol32(index, 1);
    if (seed != 0) {
        x = OwenScramble32(x, static_cast<uint32_t>(Hash(seed, 0)));
        y = OwenScramble32(y, static_cast<uint32_t>(Hash(seed, 1)));
    }
    return {FixedToUnit(x), FixedToUnit(y)};
}

Point2d FastOwenSobol02(uint32_t index, uint64_t seed) {
    uint32_t x = Sobol32(index, 0), y = Sobol32(index, 1);
    if (seed != 0) {
        x = FastOwenScramble32(x, static_cast<uint32_t>(Hash(seed, 0)));
        y = FastOwenScramble32(y, static_cast<uint32_t>(Hash(seed, 1)));
    }
    return {FixedToUnit(x), FixedToUnit(y)};
}

}  // namespace tessera::samplers
