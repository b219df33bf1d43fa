#pragma once
// Hashing for counter-based randomness: every random decision of a sampler is a pure function
// of (seed, pixel, sample index, dimension, ...), recomputed on demand (pbrt style), so that the
// order in which values are asked for never changes them.

#include <cstdint>

#include "tessera/tiling/lattice_hash.h"

namespace tessera::samplers {

// 64-bit finaliser (SplitMix64): a bijection with good avalanche; one definition, in tiling.
using tiling::MixBits;

namespace detail {
inline uint64_t HashCombine(uint64_t h) { return h; }
template <typename T, typename... Rest>
inline uint64_t HashCombine(uint64_t h, T value, Rest... rest) {
    // Each argument is whitened on its own before being folded in, so that (a, b) and (b, a)
    // and small neighbouring integers give unrelated hashes.
    h = MixBits(h ^ MixBits(static_cast<uint64_t>(value) + 0x9e3779b97f4a7c15ull));
    return HashCombine(h, rest...);
}
}  // namespace detail

// Hash of any number of integer arguments (order matters).
template <typename... Args>
inline uint64_t Hash(Args... args) {
    return detail::HashCombine(0x243f6a8885a308d3ull, args...);
}

// Packs a pixel into one integer for hashing.
inline uint64_t PackPixel(int x, int y) {
    return static_cast<uint32_t>(x) | (static_cast<uint64_t>(static_cast<uint32_t>(y)) << 32);
}

// The top 24 bits of a hash as a float in [0, 1) (exact: no rounding up to 1).
inline float HashToFloat(uint64_t h) { return static_cast<float>(h >> 40) * 0x1p-24f; }
// The top 53 bits of a hash as a double in [0, 1).
inline double HashToDouble(uint64_t h) { return static_cast<double>(h >> 11) * 0x1p-53; }

// Element i of a pseudo-random permutation of 0..n-1 chosen by `seed` (Kensler 2013,
// "Correlated Multi-Jittered Sampling": a hash-based bijection on the next power of two,
// with cycle-walking to stay below n). O(1) expected time, no tables. Requires i < n.
// Inline: it sits on the samplers' hot path.
inline uint32_t PermutationElement(uint32_t i, uint32_t n, uint32_t seed);

// The mask PermutationElement walks under: the next power of two >= n, minus one.
inline uint32_t PermutationMask(uint32_t n) {
    uint32_t w = n - 1;
    w |= w >> 1;
    w |= w >> 2;
    w |= w >> 4;
    w |= w >> 8;
    w |= w >> 16;
    return w;
}

// One step of PermutationElement's cycle walk: a bijection on the bits under mask w (the
// result is <= w), chosen by the seed p.
inline uint32_t PermutationStep(uint32_t i, uint32_t w, uint32_t p) {
    i ^= p;
    i *= 0xe170893du;
    i ^= p >> 16;
    i ^= (i & w) >> 4;
    i ^= p >> 8;
    i *= 0x0929eb3fu;
    i ^= p >> 23;
    i ^= (i & w) >> 1;
    i *= 1u | p >> 27;
    i *= 0x6935fa69u;
    i ^= (i & w) >> 11;
    i *= 0x74dcb303u;
    i ^= (i & w) >> 2;
    i *= 0x9e501cc3u;
    i ^= (i & w) >> 2;
    i *= 0xc860a3dfu;
    i &= w;
    i ^= i >> 5;
    return i;
}

// PermutationElement(i, n, seed) for n a power of two (w = n - 1): a single step, no walk and
// no branch, so that loops over i vectorise.
inline uint32_t PermutationElementPow2(uint32_t i, uint32_t w, uint32_t seed) {
    return (PermutationStep(i, w, seed) + seed) & w;
}

// PermutationElement(i, n, seed) with w = PermutationMask(n) computed once by the caller (a
// sampler asks for many elements of permutations of the same length).
inline uint32_t PermutationElementMasked(uint32_t i, uint32_t n, uint32_t w, uint32_t seed) {
    // Each step is a bijection on the low bits under mask w, so walking the cycle until the
    // value is < n gives a permutation of 0..n-1.
    if (w + 1 == n) return PermutationElementPow2(i, w, seed);
    do i = PermutationStep(i, w, seed);
    while (i >= n);
    // Final rotation by the seed (for powers of two a mask, above).
    uint32_t r = i + seed % n;  // < 2n
    return r >= n ? r - n : r;
}

inline uint32_t PermutationElement(uint32_t i, uint32_t n, uint32_t seed) {
    return PermutationElementMasked(i, n, PermutationMask(n), seed);
}

// Largest float below 1 and largest double below 1: clamps that keep values in [0, 1).
constexpr float kOneMinusEpsilonF = 0x1.fffffep-1f;
constexpr double kOneMinusEpsilon = 0x1.fffffffffffffp-1;

}  // namespace tessera::samplers
