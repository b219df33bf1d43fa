#pragma once
// Low-discrepancy primitives: radical inverse (Halton), the (0,2)-sequence formed by the first
// two Sobol dimensions, and Owen scrambling. Pure functions of their arguments.

#include <cstdint>
#include <vector>

#include "tessera/samplers/point.h"

namespace tessera::samplers {

// Radical inverse of a in the given prime base, in [0, 1).
double RadicalInverse(int base, uint64_t a);

// Radical inverse with a random permutation of the digits 0..base-1 at every digit position,
// chosen from `seed` (Halton with random digit permutations). In [0, 1).
double ScrambledRadicalInverse(int base, uint64_t a, uint64_t seed);

// Dimension 0 or 1 of the Sobol sequence as 32-bit fixed point (value / 2^32 in [0, 1)).
// The two together form a (0,2)-sequence in base 2.
inline uint32_t Sobol32(uint32_t index, int dimension);

// Nested uniform (Owen) scrambling of a 32-bit fixed-point value, hash-based: preserves the
// (0,m,2)-net property of every power-of-two prefix when applied per dimension.
uint32_t OwenScramble32(uint32_t value, uint32_t seed);

// Point `index` of the (0,2)-sequence, optionally Owen-scrambled per dimension (seed 0 =
// unscrambled). In [0, 1)^2.
Point2d Sobol02(uint32_t index, uint64_t seed = 0);

// 32-bit fixed point to [0, 1) without rounding up to 1.
inline double FixedToUnit(uint32_t v) { return v * 0x1p-32; }

// ---- Additions (not part of the original contract; everything above is unchanged) ----

// 32-bit fixed point to a float in [0, 1), truncating to the float's 24 significant bits:
// never 1, and never moved across the boundary of a dyadic interval of width >= 2^-24, so
// stratification (elementary intervals) survives the conversion.
inline float FixedToUnitFloat(uint32_t v);

// Dimension 0 or 1 of the Sobol sequence for a 64-bit index, 32-bit output (dimension 0 only
// sees the low 32 bits of the index: its generator columns beyond 32 vanish at 32 bits).
inline uint32_t Sobol32Index64(uint64_t index, int dimension);

inline uint32_t ReverseBits32(uint32_t v);
inline uint64_t ReverseBits64(uint64_t v);

// Owen scrambling by hashing (Burley 2020, "Practical Hash-based Owen Scrambling": a
// Laine-Karras style permutation applied to the bit-reversed value). Every output bit depends
// only on the seed and the bits above it, so it is a nested scramble and keeps the (0,m,2)-net
// property like OwenScramble32, at a fraction of the cost. The samplers use this one.
inline uint32_t FastOwenScramble32(uint32_t value, uint32_t seed);

// FastOwenScramble32(Sobol32(index, dimension), seed), with the bit reversals of dimension 0
// folded away.
inline uint32_t FastOwenSobol32(uint32_t index, int dimension, uint32_t seed);

// Sixteen points of a shuffled, scrambled 2D Sobol sequence at once (the sobol sampler's inner
// loop): for k = 0..15 with first + k <= w, where w + 1 is a power of two <= 256, and
// i = PermutationElement(first + k, w + 1, permutationSeed),
//   x[k] = FixedToUnitFloat(FastOwenSobol32(i, 0, scrambleX)),
//   y[k] = FixedToUnitFloat(FastOwenSobol32(i, 1, scrambleY))   (unless y is nullptr).
// Entries with first + k > w are unspecified. Vectorised, 8 lanes wide on CPUs with AVX2.
constexpr int kShuffledSobolBlock = 16;
void ShuffledFastOwenSobolBlock(float* x, float* y, uint32_t first, uint32_t w,
                                uint32_t permutationSeed, uint32_t scrambleX, uint32_t scrambleY);

// Sobol02 scrambled with FastOwenScramble32 instead (seed 0 = unscrambled).
Point2d FastOwenSobol02(uint32_t index, uint64_t seed);

// The i-th prime (i = 0 gives 2), for i < kPrimeTableSize.
constexpr int kPrimeTableSize = 1000;
int Prime(int i);

// Inverse of the digit reversal of RadicalInverse: given the nDigits base-`base` digits of a
// radical inverse as an integer (digits reversed), returns the index they came from.
uint64_t InverseRadicalInverse(uint64_t reversedDigits, int base, int nDigits);

// Precomputed digit permutations for one base and seed: RadicalInverse(a) gives exactly
// ScrambledRadicalInverse(base, a, seed), with table lookups instead of hashing per digit.
class DigitPermutation {
  public:
    DigitPermutation() = default;
    DigitPermutation(int base, uint64_t seed);
    double RadicalInverse(uint64_t a) const;
    int Base() const { return base_; }

  private:
    int base_ = 0;
    int nDigits_ = 0;                // digit positions that still change a double
    std::vector<uint16_t> permutations_;  // nDigits_ x base_
    std::vector<double> tails_;  // tails_[k]: Horner value of positions >= k when all are 0
};

// Number of base-`base` digit positions after which further digits no longer change a double
// in [0, 1); ScrambledRadicalInverse permutes that many digits (trailing zeros included).
int ScrambledDigitCount(int base);

// ---- Inline definitions of the hot primitives (the samplers call them per value) ----

inline uint32_t ReverseBits32(uint32_t v) {
    v = __builtin_bswap32(v);  // bytes; then nibbles, pairs and bits within each byte
    v = ((v & 0x0f0f0f0fu) << 4) | ((v & 0xf0f0f0f0u) >> 4);
    v = ((v & 0x33333333u) << 2) | ((v & 0xccccccccu) >> 2);
    v = ((v & 0x55555555u) << 1) | ((v & 0xaaaaaaaau) >> 1);
    return v;
}

inline uint64_t ReverseBits64(uint64_t v) {
    return (static_cast<uint64_t>(ReverseBits32(static_cast<uint32_t>(v))) << 32) |
           ReverseBits32(static_cast<uint32_t>(v >> 32));
}

inline float FixedToUnitFloat(uint32_t v) {
    // Clear the bits a float cannot hold so that the conversion is exact (no rounding up):
    // the bits below the top 24 significant ones (none when v < 2^24). Branch-free.
    const int drop = 8 - __builtin_clz(v | 1u);  // top bit index - 23
    v &= ~0u << (drop > 0 ? drop : 0);
    return static_cast<float>(v) * 0x1p-32f;
}

inline uint32_t Sobol32Index64(uint64_t index, int dimension) {
    if (dimension == 0) return ReverseBits32(static_cast<uint32_t>(index));  // van der Corput
    // Second Sobol dimension: generator matrix = Pascal's triangle mod 2, whose columns obey
    // v_{j+1} = v_j ^ (v_j >> 1) starting from the top bit.
    uint32_t v = 0x80000000u, result = 0;
    for (; index; index >>= 1, v ^= v >> 1)
        if (index & 1) result ^= v;
    return result;
}

namespace detail {
// ReverseBits32(Sobol32(b << 8k, 1)) for every byte b and byte position k. Dimension 1 is
// linear over GF(2) in the index bits, so four lookups XORed give any 32-bit index, without
// the data-dependent branches of the bit loop. Bit-reversed because the Owen scramble works on
// the reversed value.
struct ReversedSobol1Table {
    uint32_t bytes[4][256];
};
extern const ReversedSobol1Table kReversedSobol1;

inline uint32_t ReversedSobol1(uint32_t index) {
    const auto& t = kReversedSobol1.bytes;
    uint32_t r = t[0][index & 0xff];
    if (index >> 8)  // sample counts up to 256 stop here
        r ^= t[1][(index >> 8) & 0xff] ^ t[2][(index >> 16) & 0xff] ^ t[3][index >> 24];
    return r;
}
}  // namespace detail

inline uint32_t Sobol32(uint32_t index, int dimension) {
    if (dimension == 0) return ReverseBits32(index);
    return ReverseBits32(detail::ReversedSobol1(index));
}

namespace detail {
// Burley's Laine-Karras style permutation of a bit-reversed value: bit k of the result depends
// only on bits 0..k of v (adds and multiplications carry upwards only).
inline uint32_t LaineKarrasPermutation(uint32_t v, uint32_t seed) {
    v ^= v * 0x3d20adeau;
    v += seed;
    v *= (seed >> 16) | 1u;
    v ^= v * 0x05526c56u;
    v ^= v * 0x53a22864u;
    return v;
}
}  // namespace detail

inline uint32_t FastOwenScramble32(uint32_t v, uint32_t seed) {
    return ReverseBits32(detail::LaineKarrasPermutation(ReverseBits32(v), seed));
}

inline uint32_t FastOwenSobol32(uint32_t index, int dimension, uint32_t seed) {
    if (dimension == 0) return ReverseBits32(detail::LaineKarrasPermutation(index, seed));
    return ReverseBits32(detail::LaineKarrasPermutation(detail::ReversedSobol1(index), seed));
}

}  // namespace tessera::samplers
