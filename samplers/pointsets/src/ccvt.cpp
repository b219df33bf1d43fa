// Capacity-constrained Voronoi iterations (Balzer-Heck with Li et al.'s median swaps), and
// Lloyd's method for comparison.
#include "tessera/pointsets/ccvt.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <limits>
#include <numeric>
#include <random>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#endif


#include "periodic_delaunay.h"
#include "tessera/pointsets/generators.h"
#include "tessera/pointsets/metrics.h"
#include "torus.h"

namespace tessera::pointsets {

namespace {

struct Sample {
    float x, y;
};

// Initial capacity-respecting assignment: recursive bisection of sites and samples together
// (alternating axes). Each cut puts k sites and k*c samples on one side, with k chosen near
// the half so that the site cut and the sample cut nearly coincide: every site starts with a
// compact block of c samples around (or next to) itself.
void AssignBlocks(const std::vector<Point2d>& sites, std::vector<int>& siteIdx, size_t s0,
                  size_t s1, std::vector<Sample>& samples, size_t p0, size_t c, int axis,
                  Point2d lo, Point2d hi, std::vector<Sample>& out) {
    size_t count = s1 - s0;
    if (count == 1) {
        std::copy(samples.begin() + p0, samples.begin() + p0 + c,
                  out.begin() + size_t(siteIdx[s0]) * c);
        return;
    }
    auto key = [&](int i) { return axis ? sites[i].y : sites[i].x; };
    std::sort(siteIdx.begin() + s0, siteIdx.begin() + s1,
              [&](int a, int b) { return key(a) < key(b) || (key(a) == key(b) && a < b); });
    // The samples are uniform in the box [lo, hi]: the k*c-th along the axis sits near
    // lo + (hi - lo) k / count, so the cut is chosen without sorting them.
    double l = axis ? lo.y : lo.x, h = axis ? hi.y : hi.x;
    size_t best = count / 2;
    double bestErr = 1e300;
    for (size_t k = std::max<size_t>(1, count / 4); k <= std::min(count - 1, (3 * count + 3) / 4); ++k) {
        double siteCut = 0.5 * (key(siteIdx[s0 + k - 1]) + key(siteIdx[s0 + k]));
        double err = std::fabs(siteCut - (l + (h - l) * double(k) / double(count)));
        if (err < bestErr) bestErr = err, best = k;
    }
    auto sampleLess = [axis](const Sample& a, const Sample& b) {
        return axis ? (a.y < b.y || (a.y == b.y && a.x < b.x)) : (a.x < b.x || (a.x == b.x && a.y < b.y));
    };
    std::nth_element(samples.begin() + p0, samples.begin() + p0 + best * c,
                     samples.begin() + p0 + count * c, sampleLess);
    const Sample& cut = samples[p0 + best * c];
    Point2d midHi = hi, midLo = lo;
    if (axis) midHi.y = midLo.y = cut.y;
    else midHi.x = midLo.x = cut.x;
    // The halves touch disjoint ranges (and sites): large ones in parallel, same result.
    auto left = [&] { AssignBlocks(sites, siteIdx, s0, s0 + best, samples, p0, c, 1 - axis, lo, midHi, out); };
    auto right = [&] {
        AssignBlocks(sites, siteIdx, s0 + best, s1, samples, p0 + best * c, c, 1 - axis, midLo, hi, out);
    };
    if (count * c >= (size_t(1) << 16)) {
        tbb::parallel_invoke(left, right);
    } else {
        left();
        right();
    }
}

// nearbyint(d) for |d| < 2.5 under the default rounding (ties to even: +-0.5 -> 0, +-1.5 ->
// +-2), without the libm call that -frounding-math makes of nearbyint.
inline double RoundSmall(double d) {
    return d > 0.5 ? (d < 1.5 ? 1.0 : 2.0) : (d < -0.5 ? (d > -1.5 ? -1.0 : -2.0) : 0.0);
}

// A float's bits as an unsigned integer in the same order (no NaNs here); -0 becomes +0 first,
// since the two compare equal.
inline uint32_t OrderedBits(float f) {
    f += 0.0f;
    uint32_t u;
    std::memcpy(&u, &f, sizeof u);
    return u & 0x80000000u ? ~u : u | 0x80000000u;
}

// key[k] = b[k].x ux + b[k].y uy - off for a block (the same float operations in the same
// order as the plain loop, so the same bits), returning the largest (Max) or smallest key.
// The reduction runs in the same pass; SSE2 is the x86-64 baseline.
template <bool Max>
float ProjectBlock(const Sample* __restrict b, size_t c, float ux, float uy, float off,
                   float* __restrict key) {
    size_t k = 0;
    float m = Max ? -1e30f : 1e30f;
#if defined(__SSE2__)
    __m128 vux = _mm_set1_ps(ux), vuy = _mm_set1_ps(uy), voff = _mm_set1_ps(off);
    __m128 m0 = _mm_set1_ps(m), m1 = m0;
    const float* f = &b[0].x;
    for (; k + 8 <= c; k += 8) {
        __m128 a0 = _mm_loadu_ps(f + 2 * k), a1 = _mm_loadu_ps(f + 2 * k + 4);
        __m128 a2 = _mm_loadu_ps(f + 2 * k + 8), a3 = _mm_loadu_ps(f + 2 * k + 12);
        __m128 x0 = _mm_shuffle_ps(a0, a1, 0x88), y0 = _mm_shuffle_ps(a0, a1, 0xdd);
        __m128 x1 = _mm_shuffle_ps(a2, a3, 0x88), y1 = _mm_shuffle_ps(a2, a3, 0xdd);
        __m128 k0 = _mm_sub_ps(_mm_add_ps(_mm_mul_ps(x0, vux), _mm_mul_ps(y0, vuy)), voff);
        __m128 k1 = _mm_sub_ps(_mm_add_ps(_mm_mul_ps(x1, vux), _mm_mul_ps(y1, vuy)), voff);
        _mm_storeu_ps(key + k, k0);
        _mm_storeu_ps(key + k + 4, k1);
        m0 = Max ? _mm_max_ps(m0, k0) : _mm_min_ps(m0, k0);
        m1 = Max ? _mm_max_ps(m1, k1) : _mm_min_ps(m1, k1);
    }
    float lanes[8];
    _mm_storeu_ps(lanes, m0);
    _mm_storeu_ps(lanes + 4, m1);
    for (float l : lanes) m = Max ? std::max(m, l) : std::min(m, l);
#endif
    for (; k < c; ++k) {
        key[k] = b[k].x * ux + b[k].y * uy - off;
        m = Max ? std::max(m, key[k]) : std::min(m, key[k]);
    }
    return m;
}

// One sample's key, the same operations as ProjectBlock's.
inline float KeyOf(Sample p, float ux, float uy, float off) {
#if defined(__SSE2__)
    __m128 k = _mm_sub_ss(_mm_add_ss(_mm_mul_ss(_mm_set_ss(p.x), _mm_set_ss(ux)),
                                     _mm_mul_ss(_mm_set_ss(p.y), _mm_set_ss(uy))),
                          _mm_set_ss(off));
    return _mm_cvtss_f32(k);
#else
    return p.x * ux + p.y * uy - off;
#endif
}

// The largest (Max) or smallest value of v[0, n), n >= 1.
template <bool Max>
float Extreme(const float* v, size_t n) {
    size_t k = 0;
    float m = v[0];
#if defined(__SSE2__)
    if (n >= 8) {
        __m128 a = _mm_loadu_ps(v), b = _mm_loadu_ps(v + 4);
        for (k = 8; k + 8 <= n; k += 8) {
            a = Max ? _mm_max_ps(a, _mm_loadu_ps(v + k)) : _mm_min_ps(a, _mm_loadu_ps(v + k));
            b = Max ? _mm_max_ps(b, _mm_loadu_ps(v + k + 4)) : _mm_min_ps(b, _mm_loadu_ps(v + k + 4));
        }
        float lanes[8];
        _mm_storeu_ps(lanes, a);
        _mm_storeu_ps(lanes + 4, b);
        for (float l : lanes) m = Max ? std::max(m, l) : std::min(m, l);
    }
#endif
    for (; k < n; ++k) m = Max ? std::max(m, v[k]) : std::min(m, v[k]);
    return m;
}

// Position of the first largest (Max) or smallest value of v[0, n), n >= 1.
template <bool Max>
size_t FirstExtreme(const float* v, size_t n) {
    const float m = Extreme<Max>(v, n);
    size_t p = 0;
    while (!(v[p] == m)) ++p;
    return p;
}

// Exchanges between two blocks are first found by scans (cheap for the usual few), then by
// heaps: scans only for up to this many candidates and this many exchanges.
constexpr size_t kScanCandidates = 512;
constexpr size_t kScanExchanges = 24;

// The indices k (ascending) with key[k] > t (Above) or key[k] < t, written to idx; returns
// their count. Few keys qualify: SSE2 compares skip eight keys at a time.
template <bool Above>
size_t CollectBeyond(const float* key, size_t c, float t, uint32_t* idx) {
    size_t n = 0, k = 0;
#if defined(__SSE2__)
    __m128 vt = _mm_set1_ps(t);
    for (; k + 8 <= c; k += 8) {
        __m128 a = _mm_loadu_ps(key + k), b = _mm_loadu_ps(key + k + 4);
        __m128 ma = Above ? _mm_cmpgt_ps(a, vt) : _mm_cmplt_ps(a, vt);
        __m128 mb = Above ? _mm_cmpgt_ps(b, vt) : _mm_cmplt_ps(b, vt);
        unsigned mask = unsigned(_mm_movemask_ps(ma) | _mm_movemask_ps(mb) << 4);
        for (; mask; mask &= mask - 1) idx[n++] = uint32_t(k + size_t(__builtin_ctz(mask)));
    }
#endif
    for (; k < c; ++k) {
        idx[n] = uint32_t(k);
        n += Above ? key[k] > t : key[k] < t;
    }
    return n;
}

// The Regions schedule (CcvtSchedule): a G x G grid of regions, G = 3K. Region (cx, cy) has
// colour (cy mod 3, cx mod 3); the K^2 regions of one colour are slots [colour K^2,
// (colour + 1) K^2), and slot 9 K^2 holds the edges between non-adjacent regions. An edge
// (i < j) belongs to the region of i when j's region is one of its 8 neighbours or itself.
// `order` lists the edges slot by slot, each slot's in edge order; slot s is
// order[start[s], start[s + 1]).
constexpr double kSitesPerRegion = 24;
int RegionsPerColourSide(size_t n) { return int(std::sqrt(double(n) / kSitesPerRegion) / 3); }

struct RegionSchedule {
    int k = 2;  // regions per colour along each axis (G = 3k)
    std::vector<uint32_t> order;
    std::vector<size_t> start;
    std::vector<uint32_t> slotOf;  // per site: the slot of its region

    void Build(const std::vector<Point2d>& sites, const std::vector<std::pair<int, int>>& edges) {
        const int g = 3 * k;
        const size_t perColour = size_t(k) * size_t(k), longSlot = 9 * perColour;
        auto cell = [g](double v) { return std::min(g - 1, int(v * g)); };
        slotOf.resize(sites.size());
        std::vector<int> cx(sites.size()), cy(sites.size());
        for (size_t i = 0; i < sites.size(); ++i) {
            cx[i] = cell(sites[i].x), cy[i] = cell(sites[i].y);
            size_t colour = size_t(cy[i] % 3) * 3 + size_t(cx[i] % 3);
            slotOf[i] = uint32_t(colour * perColour + size_t(cy[i] / 3) * size_t(k) + size_t(cx[i] / 3));
        }
        auto adjacent = [g](int a, int b) {
            int d = ((b - a) % g + g) % g;
            return d <= 1 || d == g - 1;
        };
        std::vector<uint32_t> slot(edges.size());
        start.assign(longSlot + 2, 0);
        for (size_t e = 0; e < edges.size(); ++e) {
            size_t i = size_t(edges[e].first), j = size_t(edges[e].second);
            slot[e] = adjacent(cx[i], cx[j]) && adjacent(cy[i], cy[j]) ? slotOf[i] : uint32_t(longSlot);
            ++start[slot[e] + 1];
        }
        for (size_t t = 1; t < start.size(); ++t) start[t] += start[t - 1];
        order.resize(edges.size());
        std::vector<size_t> fill(start.begin(), start.end() - 1);
        for (size_t e = 0; e < edges.size(); ++e) order[fill[slot[e]]++] = uint32_t(e);
    }
};

// The sums of a block's x and y in double, as the plain loop (sx += b[k].x in sample order)
// gives. That loop is one long chain of dependent additions; when every partial sum is
// exact, which holds if c max|v| <= 2^29 min|v| over the block's coordinates (all partial
// sums are then multiples of the smallest ulp below 2^53 of it), any order gives the same
// (exact) sum, so four independent chains are used. Otherwise (a coordinate within about
// 1e-6 of zero) the plain loop.
void BlockSum(const Sample* b, size_t c, double* sx, double* sy) {
#if defined(__SSE2__)
    if (c >= 4) {
        const __m128 absMask = _mm_castsi128_ps(_mm_set1_epi32(0x7fffffff));
        __m128 lo = _mm_set1_ps(std::numeric_limits<float>::infinity()), hi = _mm_setzero_ps();
        __m128d s0 = _mm_setzero_pd(), s1 = s0, s2 = s0, s3 = s0;  // (x, y) pairs
        const float* f = &b[0].x;
        size_t k = 0;
        for (; k + 4 <= c; k += 4) {
            __m128 a0 = _mm_loadu_ps(f + 2 * k), a1 = _mm_loadu_ps(f + 2 * k + 4);
            __m128 m0 = _mm_and_ps(a0, absMask), m1 = _mm_and_ps(a1, absMask);
            lo = _mm_min_ps(lo, _mm_min_ps(m0, m1));
            hi = _mm_max_ps(hi, _mm_max_ps(m0, m1));
            s0 = _mm_add_pd(s0, _mm_cvtps_pd(a0));
            s1 = _mm_add_pd(s1, _mm_cvtps_pd(_mm_movehl_ps(a0, a0)));
            s2 = _mm_add_pd(s2, _mm_cvtps_pd(a1));
            s3 = _mm_add_pd(s3, _mm_cvtps_pd(_mm_movehl_ps(a1, a1)));
        }
        float l[4], h[4];
        _mm_storeu_ps(l, lo);
        _mm_storeu_ps(h, hi);
        float minAbs = std::min(std::min(l[0], l[1]), std::min(l[2], l[3]));
        float maxAbs = std::max(std::max(h[0], h[1]), std::max(h[2], h[3]));
        for (size_t r = k; r < c; ++r)
            for (float v : {b[r].x, b[r].y})
                minAbs = std::min(minAbs, std::fabs(v)), maxAbs = std::max(maxAbs, std::fabs(v));
        if (double(c) * double(maxAbs) <= 0x1p29 * double(minAbs)) {
            __m128d t = _mm_add_pd(_mm_add_pd(s0, s1), _mm_add_pd(s2, s3));
            for (; k < c; ++k) t = _mm_add_pd(t, _mm_cvtps_pd(_mm_loadl_pi(_mm_setzero_ps(), reinterpret_cast<const __m64*>(&b[k]))));
            double out[2];
            _mm_storeu_pd(out, t);
            *sx = out[0], *sy = out[1];
            return;
        }
    }
#endif
    double x = 0, y = 0;
    for (size_t k = 0; k < c; ++k) x += b[k].x, y += b[k].y;
    *sx = x, *sy = y;
}

// One splitmix64 step.
inline uint64_t SplitMix(uint64_t* state) {
    uint64_t z = (*state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}

// Re-jitters one unrestricted block (site (fx, fy), c samples, stored in the site's frame):
// every sample gets a fresh position in its stratum of the cols x rows jittered grid, one
// splitmix64 step per sample from `state`. The reference is the scalar loop in
// CapacityConstrainedOptimize (used with a region); this is the same arithmetic on (x, y)
// pairs in SSE2 registers -- the same IEEE operations in the same precision, so the same bits.
void RedrawBlock(Sample* __restrict b, size_t c, float fx, float fy, uint64_t state, double cols,
                 double rows) {
#if defined(__SSE2__)
    const __m128d scale = _mm_set_pd(rows, cols), last = _mm_set_pd(rows - 1, cols - 1);
    const __m128d two32 = _mm_set1_pd(0x1p-32), bias = _mm_set1_pd(2147483648.0);
    const __m128d half = _mm_set1_pd(0.5), oneHalf = _mm_set1_pd(1.5);
    const __m128d mHalf = _mm_set1_pd(-0.5), mOneHalf = _mm_set1_pd(-1.5), one = _mm_set1_pd(1.0);
    const __m128i flip = _mm_set1_epi32(int(0x80000000u));
    const __m128 onef = _mm_set1_ps(1.0f), zerof = _mm_setzero_ps();
    const __m128 f = _mm_setr_ps(fx, fy, 0.0f, 0.0f);
    for (size_t k = 0; k < c; ++k) {
        Sample& p = b[k];
        __m128 pf = _mm_loadl_pi(zerof, reinterpret_cast<const __m64*>(&p));
        __m128d w;
        if (p.x >= 0 && p.x < 1 && p.y >= 0 && p.y < 1) {
            w = _mm_cvtps_pd(pf);
        } else {
            double wx = p.x >= 0 && p.x < 1 ? p.x : p.x - std::floor(p.x);
            double wy = p.y >= 0 && p.y < 1 ? p.y : p.y - std::floor(p.y);
            w = _mm_set_pd(wy, wx);
        }
        // Truncation is floor for these non-negative products (below 2^31).
        __m128d cell = _mm_min_pd(_mm_cvtepi32_pd(_mm_cvttpd_epi32(_mm_mul_pd(w, scale))), last);
        uint64_t z = SplitMix(&state);
        // The two 32-bit halves as exact doubles (unsigned via the sign flip).
        __m128d u = _mm_add_pd(
            _mm_cvtepi32_pd(_mm_xor_si128(_mm_cvtsi64_si128(int64_t(z)), flip)), bias);
        __m128d nd = _mm_div_pd(_mm_add_pd(cell, _mm_mul_pd(u, two32)), scale);
        __m128 n = _mm_cvtpd_ps(nd);
        n = _mm_andnot_ps(_mm_cmpge_ps(n, onef), n);  // 1.0f wraps to 0
        __m128d d = _mm_cvtps_pd(_mm_sub_ps(n, f));  // in (-1, 1)
        // RoundSmall: +1 beyond 0.5, +1 more from 1.5, the same below zero.
        __m128d r = _mm_sub_pd(
            _mm_add_pd(_mm_and_pd(_mm_cmpgt_pd(d, half), one), _mm_and_pd(_mm_cmpge_pd(d, oneHalf), one)),
            _mm_add_pd(_mm_and_pd(_mm_cmplt_pd(d, mHalf), one), _mm_and_pd(_mm_cmple_pd(d, mOneHalf), one)));
        __m128 q = _mm_add_ps(f, _mm_cvtpd_ps(_mm_sub_pd(d, r)));
        _mm_storel_pi(reinterpret_cast<__m64*>(&p), q);
    }
#else
    for (size_t k = 0; k < c; ++k) {
        Sample& p = b[k];
        double wx = p.x >= 0 && p.x < 1 ? p.x : p.x - std::floor(p.x);
        double wy = p.y >= 0 && p.y < 1 ? p.y : p.y - std::floor(p.y);
        double cx = std::min(cols - 1, double(int64_t(wx * cols)));
        double cy = std::min(rows - 1, double(int64_t(wy * rows)));
        uint64_t z = SplitMix(&state);
        float nx = float((cx + double(uint32_t(z)) * 0x1p-32) / cols);
        float ny = float((cy + double(z >> 32) * 0x1p-32) / rows);
        if (nx >= 1.0f) nx = 0.0f;
        if (ny >= 1.0f) ny = 0.0f;
        double dx = nx - fx, dy = ny - fy;
        p.x = fx + float(dx - RoundSmall(dx));
        p.y = fy + float(dy - RoundSmall(dy));
    }
#endif
}

#if defined(__x86_64__) && defined(__GNUC__)
// RedrawBlock with AVX2 where the processor has it (chosen at run time): two samples a step
// in 256-bit registers, the same IEEE operations lane by lane (no fused multiply-add), so
// the same bits.
__attribute__((target("avx2"))) void RedrawBlockAvx2(Sample* __restrict b, size_t c, float fx,
                                                     float fy, uint64_t state, double cols,
                                                     double rows) {
    const __m256d scale = _mm256_set_pd(rows, cols, rows, cols);
    const __m256d last = _mm256_set_pd(rows - 1, cols - 1, rows - 1, cols - 1);
    const __m256d two32 = _mm256_set1_pd(0x1p-32), bias = _mm256_set1_pd(2147483648.0);
    const __m256d half = _mm256_set1_pd(0.5), oneHalf = _mm256_set1_pd(1.5);
    const __m256d mHalf = _mm256_set1_pd(-0.5), mOneHalf = _mm256_set1_pd(-1.5), one = _mm256_set1_pd(1.0);
    const __m128i flip = _mm_set1_epi32(int(0x80000000u));
    const __m128 onef = _mm_set1_ps(1.0f), zero = _mm_setzero_ps(), unit = _mm_set1_ps(1.0f);
    const __m128 f = _mm_setr_ps(fx, fy, fx, fy);
    size_t k = 0;
    for (; k + 2 <= c; k += 2) {
        float* p = &b[k].x;
        __m128 pf = _mm_loadu_ps(p);
        __m256d w;
        if (_mm_movemask_ps(_mm_or_ps(_mm_cmplt_ps(pf, zero), _mm_cmpge_ps(pf, unit))) == 0) {
            w = _mm256_cvtps_pd(pf);
        } else {
            double v[4];
            for (int q = 0; q < 4; ++q) v[q] = p[q] >= 0 && p[q] < 1 ? p[q] : p[q] - std::floor(p[q]);
            w = _mm256_loadu_pd(v);
        }
        __m256d cell = _mm256_min_pd(_mm256_cvtepi32_pd(_mm256_cvttpd_epi32(_mm256_mul_pd(w, scale))), last);
        uint64_t z0 = SplitMix(&state), z1 = SplitMix(&state);
        __m256d u = _mm256_add_pd(
            _mm256_cvtepi32_pd(_mm_xor_si128(_mm_set_epi64x(int64_t(z1), int64_t(z0)), flip)), bias);
        __m256d nd = _mm256_div_pd(_mm256_add_pd(cell, _mm256_mul_pd(u, two32)), scale);
        __m128 n = _mm256_cvtpd_ps(nd);
        n = _mm_andnot_ps(_mm_cmpge_ps(n, onef), n);
        __m256d d = _mm256_cvtps_pd(_mm_sub_ps(n, f));
        __m256d r = _mm256_sub_pd(
            _mm256_add_pd(_mm256_and_pd(_mm256_cmp_pd(d, half, _CMP_GT_OQ), one),
                          _mm256_and_pd(_mm256_cmp_pd(d, oneHalf, _CMP_GE_OQ), one)),
            _mm256_add_pd(_mm256_and_pd(_mm256_cmp_pd(d, mHalf, _CMP_LT_OQ), one),
                          _mm256_and_pd(_mm256_cmp_pd(d, mOneHalf, _CMP_LE_OQ), one)));
        _mm_storeu_ps(p, _mm_add_ps(f, _mm256_cvtpd_ps(_mm256_sub_pd(d, r))));
    }
    if (k < c) RedrawBlock(b + k, c - k, fx, fy, state, cols, rows);
}

#endif

void Redraw(Sample* b, size_t c, float fx, float fy, uint64_t state, double cols, double rows) {
#if defined(__x86_64__) && defined(__GNUC__)
    static const bool haveAvx2 = [] {
        __builtin_cpu_init();  // may run before the constructors that would initialise it
        return __builtin_cpu_supports("avx2") != 0;
    }();
    if (haveAvx2) return RedrawBlockAvx2(b, c, fx, fy, state, cols, rows);
#endif
    RedrawBlock(b, c, fx, fy, state, cols, rows);
}

// Restricted runs: the samples of the area the points represent. Jittered samples outside D
// are kept; one inside D is kept only if a fixed point lies within dmax, and goes to the
// nearest such point, at most c per fixed point (the nearest ones): parts of D that hold no
// fixed points hold no samples. More jittered samples than n c are drawn (m of them, so that
// enough are kept), and the surplus is dropped at random (seeded), leaving exactly n c: those
// outside D in *free, those inside D near fixed point i in (*owned)[i].
bool RestrictedSamples(const std::vector<Point2d>& sites, size_t fixedCount,
                       const DisallowedRegion& region, size_t c, uint64_t seed, double density,
                       size_t* m, std::vector<Sample>* free,
                       std::vector<std::vector<Sample>>* owned, std::string* error) {
    size_t n = sites.size(), need = n * c;
    std::vector<Point2d> fixedSites(sites.begin(), sites.begin() + fixedCount);
    detail::TorusGrid grid(fixedSites, std::max(1, int(std::sqrt(double(fixedCount) / 2))));
    double reach2 = MaxMindist(n) * MaxMindist(n);
    struct Candidate {
        uint32_t site;
        double dist2;
        size_t order;
        Sample p;
    };
    std::vector<Candidate> cand;
    std::vector<Sample> outside;
    size_t draw = need;
    // Samples outside D are free; of D's, those within reach of a fixed point are candidates
    // for it.
    auto classify = [&](const std::vector<Point2d>& jitter) {
        cand.clear();
        outside.clear();
        for (size_t k = 0; k < jitter.size(); ++k) {
            float x = float(jitter[k].x), y = float(jitter[k].y);
            Sample p{x < 1.0f ? x : 0.0f, y < 1.0f ? y : 0.0f};
            if (!region.Contains({p.x, p.y})) {
                outside.push_back(p);
                continue;
            }
            double d2;
            int f = fixedCount > 0 ? grid.Nearest({p.x, p.y}, -1, &d2) : -1;
            if (f >= 0 && d2 <= reach2) cand.push_back({uint32_t(f), d2, k, p});
        }
    };
    if (density > 0) {
        // A given density (CcvtOptions::sampleDensity): the jittered samples at density c per
        // point, all of those outside D kept, and of D's samples within reach of a fixed
        // point the nearest to their fixed point (one distance threshold for all), as many
        // as make n c in all. Every capacity cell then covers the area of one point at that
        // density, however many movable points the allowed area holds.
        std::vector<Point2d> jitter = JitteredPoints(size_t(std::llround(density * double(c))), seed);
        classify(jitter);
        if (outside.size() <= need && outside.size() + cand.size() >= need) {
            std::sort(cand.begin(), cand.end(), [](const Candidate& a, const Candidate& b) {
                if (a.dist2 != b.dist2) return a.dist2 < b.dist2;
                return a.order < b.order;
            });
            cand.resize(need - outside.size());
            *m = jitter.size();
            *free = std::move(outside);
            owned->assign(n, {});
            for (const Candidate& q : cand) (*owned)[q.site].push_back(q.p);
            return true;
        }
        // Too few (or too many) samples at that density: spread n c over the represented
        // area as below.
    }
    for (int attempt = 0;; ++attempt) {
        std::vector<Point2d> jitter = JitteredPoints(draw, seed);
        classify(jitter);
        std::sort(cand.begin(), cand.end(), [](const Candidate& a, const Candidate& b) {
            if (a.site != b.site) return a.site < b.site;
            if (a.dist2 != b.dist2) return a.dist2 < b.dist2;
            return a.order < b.order;
        });
        size_t kept = 0, run = 0;
        for (size_t k = 0; k < cand.size(); ++k) {
            run = k > 0 && cand[k].site == cand[k - 1].site ? run + 1 : 0;
            if (run < c) cand[kept++] = cand[k];
        }
        cand.resize(kept);
        size_t total = outside.size() + cand.size();
        if (total >= need) break;
        if (attempt >= 40 || total < 16) {
            if (error)
                *error = "the disallowed region leaves too little area for the samples (" +
                         std::to_string(total) + " of " + std::to_string(draw) + " kept)";
            return false;
        }
        double keptFraction = double(total) / double(draw);
        // Fixed points hold at most c samples each, so the kept count grows more slowly than
        // the draw once they are saturated (small tile domains): after the first six
        // attempts (where the draw used to give up), grow by at least 10% per attempt.
        draw = size_t(std::ceil(double(draw) * double(need) / double(total) * 1.01)) + 64;
        if (attempt >= 6) draw = std::max(draw, size_t(double(draw) * 1.1));
        // Memory: the jittered set is drawn whole (16 bytes a sample).
        if (draw > 32 * need || draw > (size_t(1) << 28)) {
            if (error)
                *error = "the disallowed region leaves too little area for " + std::to_string(need) +
                         " samples (" + std::to_string(100.0 * keptFraction).substr(0, 4) +
                         "% of the torus represented); use fewer samples per site";
            return false;
        }
    }
    *m = draw;
    // Drop the surplus: a seeded random subset of all kept samples, the rest in order.
    size_t total = outside.size() + cand.size();
    std::vector<char> drop(total, 0);
    std::mt19937_64 rng(seed ^ 0x5deece66dull);
    std::vector<size_t> pick(total);
    std::iota(pick.begin(), pick.end(), size_t(0));
    for (size_t k = 0; k < total - need; ++k) {
        std::swap(pick[k], pick[k + detail::UniformInt(rng, total - k)]);
        drop[pick[k]] = 1;
    }
    free->clear();
    owned->assign(n, {});
    for (size_t k = 0; k < outside.size(); ++k)
        if (!drop[k]) free->push_back(outside[k]);
    for (size_t k = 0; k < cand.size(); ++k)
        if (!drop[outside.size() + k]) (*owned)[cand[k].site].push_back(cand[k].p);
    return true;
}

// Restricted measures: local mindists of the movable sites, relative to `dmax`.
void RestrictedMindists(const std::vector<Point2d>& sites, size_t fixedCount, double dmax,
                        double* mindist, double* avg) {
    std::vector<double> local = LocalMindists(sites);
    size_t first = fixedCount < sites.size() ? fixedCount : 0;
    double mn = 1e300, sum = 0;
    for (size_t i = first; i < sites.size(); ++i) mn = std::min(mn, local[i]), sum += local[i];
    *mindist = mn / dmax;
    *avg = sum / double(sites.size() - first) / dmax;
}

// The improved step's last part, with a sampleDensity (CcvtOptions::areaPolishSteps): the area
// polish of the movable sites (gradient steps on their Voronoi areas and spacing), then the
// closest-pair repair. `clearOf(q)`: distance of q to the nearest fixed site, capped at
// `clearance`.
template <class ClearOf>
bool PolishRestrictedAreas(std::vector<Point2d>& sites, size_t fixedCount,
                           const DisallowedRegion& region, const CcvtOptions& options,
                           double restrictedDmax, double clearance, const ClearOf& clearOf,
                           std::string* error) {
    const size_t n = sites.size();
    detail::PeriodicDelaunay dt;
    std::vector<int> idx;
    std::vector<Point2d> pos;
    // Area polish (CcvtOptions::areaPolishSteps): gradient steps on the movable sites'
    // ordinary Voronoi areas, F = sum over movable i of (A_i - 1/density)^2. Moving x_j
    // by dx changes a neighbour k's area by -l_kj (m_kj - x_j) . dx / d_kj (l_kj, m_kj:
    // length and midpoint of their Voronoi edge, d_kj = |x_k - x_j|) and its own by the
    // negative sum. A step is the gradient scaled so that the largest move is `step`
    // dmax, halved until F falls without the closest pair of a movable site falling below
    // min(before, clearance); a moved site that would enter D or a fixed site's disc stays.
    const double a = 1.0 / options.sampleDensity;
    const double minClear = clearance > 0 ? clearance : 0.5 * restrictedDmax;
    const double mu = options.areaPolishSpacing, r0 = options.areaPolishRadius * restrictedDmax;
    std::vector<double> area(n);
    std::vector<Point2d> grad(n);
    std::vector<detail::StarTriangle> tris;
    auto measure = [&](const std::vector<Point2d>& x, bool withGrad, double* F, double* closest) -> bool {
        if (!dt.Build(x, error)) return false;
        std::vector<Point2d> cc;
        for (size_t i = 0; i < n; ++i) {
            dt.IncidentTriangles(int(i), &tris);
            cc.resize(tris.size());
            double a2 = 0;
            for (size_t t = 0; t < tris.size(); ++t) {
                double r2;
                detail::Circumcircle(tris[t].p[0], tris[t].p[1], tris[t].p[2], &cc[t], &r2);
            }
            for (size_t t = 0; t < tris.size(); ++t) {
                const Point2d &p = cc[t], &q = cc[(t + 1) % tris.size()];
                a2 += p.x * q.y - q.x * p.y;
            }
            area[i] = 0.5 * a2;
        }
        double f = 0;
        for (size_t i = fixedCount; i < n; ++i) f += (area[i] - a) * (area[i] - a);
        // Spacing term: mu a^2 ((r0 - d) / r0)^2 for every Delaunay pair closer than r0 that
        // holds a movable site (once per pair).
        for (size_t j = fixedCount; j < n && mu > 0; ++j) {
            dt.Neighbours(int(j), &idx, &pos);
            for (size_t q = 0; q < idx.size(); ++q) {
                if (size_t(idx[q]) >= fixedCount && size_t(idx[q]) < j) continue;
                const double dd = std::hypot(pos[q].x - x[j].x, pos[q].y - x[j].y);
                if (dd < r0) f += mu * a * a * (r0 - dd) * (r0 - dd) / (r0 * r0);
            }
        }
        *F = f;
        std::vector<double> local = LocalMindists(x);
        double mn = 1e300;
        for (size_t i = fixedCount; i < n; ++i) mn = std::min(mn, local[i]);
        *closest = mn;
        if (!withGrad) return true;
        for (size_t j = fixedCount; j < n; ++j) {
            dt.IncidentTriangles(int(j), &tris);
            cc.resize(tris.size());
            for (size_t t = 0; t < tris.size(); ++t) {
                double r2;
                detail::Circumcircle(tris[t].p[0], tris[t].p[1], tris[t].p[2], &cc[t], &r2);
            }
            Point2d g{0, 0};
            const Point2d xj = tris.empty() ? x[j] : tris[0].p[0];
            for (size_t t = 0; t < tris.size(); ++t) {
                // The Voronoi edge between j and corner 2 of triangle t joins the
                // circumcentres of t and the next triangle.
                const Point2d &p = cc[t], &q = cc[(t + 1) % tris.size()];
                const int k = tris[t].index[2];
                const Point2d xk = tris[t].p[2];
                const double l = std::hypot(q.x - p.x, q.y - p.y);
                const double dkj = std::hypot(xk.x - xj.x, xk.y - xj.y);
                if (!(dkj > 0)) continue;
                const Point2d mid{0.5 * (p.x + q.x) - xj.x, 0.5 * (p.y + q.y) - xj.y};
                double w = area[j] - a;
                if (size_t(k) >= fixedCount) w -= area[size_t(k)] - a;
                g.x += 2 * l / dkj * mid.x * w, g.y += 2 * l / dkj * mid.y * w;
            }
            if (mu > 0) {
                dt.Neighbours(int(j), &idx, &pos);
                const Point2d xj2 = x[j];
                for (size_t q = 0; q < idx.size(); ++q) {
                    const double dx = xj2.x - pos[q].x, dy = xj2.y - pos[q].y;
                    const double dd = std::hypot(dx, dy);
                    if (!(dd < r0) || !(dd > 0)) continue;
                    const double k = -mu * a * a * 2 * (r0 - dd) / (r0 * r0) / dd;
                    g.x += k * dx, g.y += k * dy;
                }
            }
            grad[j] = g;
        }
        return true;
    };
    double F, closest;
    if (!measure(sites, true, &F, &closest)) return false;
    std::vector<Point2d> trial;
    for (int step = 0; step < options.areaPolishSteps; ++step) {
        double gmax = 0;
        for (size_t j = fixedCount; j < n; ++j) gmax = std::max(gmax, std::hypot(grad[j].x, grad[j].y));
        if (!(gmax > 0)) break;
        double eta = options.areaPolishMove * restrictedDmax / gmax;
        bool accepted = false;
        for (int halving = 0; halving < 8 && !accepted; ++halving, eta *= 0.5) {
            trial = sites;
            for (size_t j = fixedCount; j < n; ++j) {
                Point2d z{sites[j].x - eta * grad[j].x, sites[j].y - eta * grad[j].y};
                if (region.Contains(z) || clearOf(z) < clearance) continue;
                trial[j] = detail::Wrap(z);
            }
            double F2, closest2;
            if (!measure(trial, false, &F2, &closest2)) return false;
            if (F2 < F && closest2 >= std::min(closest, minClear)) {
                sites = trial;
                accepted = true;
            }
        }
        if (!accepted) break;
        if (!measure(sites, true, &F, &closest)) return false;
    }
    // Closest-pair repair: a movable site nearer than the clearance to another site (two
    // sites pushed out of the same disc can land side by side) moves to the circumcentre
    // of one of its Delaunay triangles outside D and the fixed sites' discs that is
    // farthest from every other site, if that is farther than its nearest neighbour now.
    for (int round = 0; round < 8; ++round) {
        std::vector<double> local = LocalMindists(sites);
        size_t worst = n;
        for (size_t j = fixedCount; j < n; ++j)
            if (local[j] < minClear && (worst == n || local[j] < local[worst])) worst = j;
        if (worst == n) break;
        if (!dt.Build(sites, error)) return false;
        dt.IncidentTriangles(int(worst), &tris);
        auto nearestOther = [&](Point2d q) {
            double best = 1e300;
            for (size_t k = 0; k < n; ++k)
                if (k != worst) best = std::min(best, detail::TorusDistance2(q, sites[k]));
            return std::sqrt(best);
        };
        Point2d bestAt = sites[worst];
        double bestDist = local[worst];
        for (const auto& t : tris) {
            Point2d q;
            double r2;
            if (!detail::Circumcircle(t.p[0], t.p[1], t.p[2], &q, &r2)) continue;
            q = detail::Wrap(q);
            if (region.Contains(q) || clearOf(q) < clearance) continue;
            const double dist = nearestOther(q);
            if (dist > bestDist) bestDist = dist, bestAt = q;
        }
        if (bestAt == sites[worst]) break;
        sites[worst] = bestAt;
    }
    return true;
}

}  // namespace

bool CapacityConstrainedOptimize(std::vector<Point2d>& sites, const CcvtOptions& options,
                                 CcvtResult* result, std::string* error,
                                 const ProgressCallback& progress) {
    size_t n = sites.size();
    if (n < 3) {
        if (error) *error = "capacity-constrained optimisation needs at least 3 points";
        return false;
    }
    if (options.samplesPerSite < 1) {
        if (error) *error = "samples per site must be at least 1";
        return false;
    }
    for (size_t i = options.fixedCount; i < n && options.disallowed; ++i)
        if (options.disallowed->Contains(sites[i])) {
            if (error) *error = "movable point " + std::to_string(i) + " lies in the disallowed region";
            return false;
        }
    auto start = std::chrono::steady_clock::now();
    size_t c = size_t(options.samplesPerSite);
    const DisallowedRegion* region =
        options.disallowed && !options.disallowed->Empty() ? options.disallowed : nullptr;
    size_t fixedCount = std::min(options.fixedCount, n);
    bool restricted = region || fixedCount > 0;
    size_t m = n * c;  // jittered samples drawn (restricted: more; those not kept are dropped)
    std::vector<Sample> samples;
    if (!region) {
        std::vector<Point2d> jitter = JitteredPoints(n * c, options.seed);
        samples.resize(jitter.size());
        for (size_t k = 0; k < jitter.size(); ++k) {
            // Round to float without leaving [0,1).
            float x = float(jitter[k].x), y = float(jitter[k].y);
            samples[k] = {x < 1.0f ? x : 0.0f, y < 1.0f ? y : 0.0f};
        }
    } else {
        std::vector<std::vector<Sample>> owned;
        if (!RestrictedSamples(sites, fixedCount, *region, c, options.seed, options.sampleDensity,
                               &m, &samples, &owned, error))
            return false;
        // The tessellation is built for all sites: any site may own any sample.
        for (size_t i = 0; i < fixedCount; ++i)
            samples.insert(samples.end(), owned[i].begin(), owned[i].end());
    }
    // The strata of JitteredPoints (cols = ceil(sqrt m), rows = ceil(m / cols)).
    size_t jitterCols = size_t(std::ceil(std::sqrt(double(m))));
    size_t jitterRows = (m + jitterCols - 1) / jitterCols;
    std::vector<Sample> blocks(n * c);
    {
        std::vector<int> siteIdx(n);
        std::iota(siteIdx.begin(), siteIdx.end(), 0);
        AssignBlocks(sites, siteIdx, 0, n, samples, 0, c, 0, {0, 0}, {1, 1}, blocks);
    }
    samples.clear();
    samples.shrink_to_fit();
    // Restricted: samples never enter D when they are redrawn (a coarse grid of cells that
    // certainly miss D spares most Contains calls).
    constexpr int kRegionGrid = 256;
    std::vector<char> cellMayHitD;
    if (region) {
        cellMayHitD.resize(size_t(kRegionGrid) * kRegionGrid);
        for (int gy = 0; gy < kRegionGrid; ++gy)
            for (int gx = 0; gx < kRegionGrid; ++gx)
                cellMayHitD[size_t(gy) * kRegionGrid + gx] = !region->BoxOutside(
                    {double(gx) / kRegionGrid, double(gy) / kRegionGrid},
                    {double(gx + 1) / kRegionGrid, double(gy + 1) / kRegionGrid});
    }
    auto inD = [&](double wx, double wy) {  // wrapped coordinates
        int gx = std::min(kRegionGrid - 1, int(wx * kRegionGrid));
        int gy = std::min(kRegionGrid - 1, int(wy * kRegionGrid));
        return cellMayHitD[size_t(gy) * kRegionGrid + gx] && region->Contains({wx, wy});
    };
    // Every block is stored unwrapped in its site's frame (within 1/2 of the site), so the
    // swap keys need no wrapping; moving between frames adds an integer vector (exact).
    tbb::parallel_for(tbb::blocked_range<size_t>(0, n, 64), [&](const tbb::blocked_range<size_t>& range) {
        for (size_t i = range.begin(); i < range.end(); ++i)
            for (size_t k = 0; k < c; ++k) {
                Sample& p = blocks[i * c + k];
                p.x = float(sites[i].x + detail::TorusDelta(p.x - sites[i].x));
                p.y = float(sites[i].y + detail::TorusDelta(p.y - sites[i].y));
            }
    });

    double dmax = MaxMindist(n);
    // With a sampleDensity the points stand for that density (the tile builder: nt per
    // tile), not for the movable count over the allowed area, which follows the interior's
    // point count.
    double restrictedDmax = region && options.sampleDensity > 0
                                ? std::sqrt(2.0 / (std::sqrt(3.0) * options.sampleDensity))
                                : RestrictedMaxMindist(sites, fixedCount, region);
    // Improved step: a moved site keeps `clearance` from every fixed site (pushed radially
    // out of the discs; if that would enter D or another disc, it stays where it was).
    std::vector<Point2d> fixedSites(sites.begin(), sites.begin() + fixedCount);
    double clearance = options.fixedClearance * restrictedDmax;
    detail::TorusGrid fixedGrid(fixedSites, std::max(1, std::min(int(0.5 / std::max(clearance, 1e-9)),
                                                                  int(std::sqrt(double(fixedCount))) + 1)));
    auto violates = [&](Point2d q, int* nearest, Point2d* delta, double* dist) {
        double best = clearance * clearance;
        *nearest = -1;
        fixedGrid.ForEachWithin(detail::Wrap(q), clearance, [&](int f, double d2) {
            if (d2 < best || (d2 == best && *nearest >= 0 && f < *nearest)) best = d2, *nearest = f;
        });
        if (*nearest < 0) return false;
        Point2d fq = fixedSites[size_t(*nearest)];
        *delta = {detail::TorusDelta(q.x - fq.x), detail::TorusDelta(q.y - fq.y)};
        *dist = std::sqrt(best);
        return *dist < clearance;
    };
    // Distance to the nearest fixed site if below the clearance, else the clearance.
    auto clearOf = [&](Point2d q) {
        int f;
        Point2d d;
        double dist;
        return violates(q, &f, &d, &dist) ? dist : clearance;
    };
    auto KeepClear = [&](Point2d z, Point2d si) {
        if (fixedCount == 0 || !(clearance > 0)) return z;
        // Push out of the nearest violated disc, a few rounds (discs can overlap); the first
        // clear position outside D wins. Otherwise the candidate farthest from the fixed
        // sites, if it is farther than where the site is now (so a site that starts inside
        // a disc keeps moving out instead of sticking).
        Point2d best = si;
        double bestClear = clearOf(si);
        Point2d z0 = z;
        for (int round = 0; round < 4; ++round) {
            int f;
            Point2d d;
            double dist;
            bool bad = violates(z, &f, &d, &dist);
            bool inside = region && region->Contains(z);
            if (!bad && !inside) return z;
            if (!inside && bad && dist > bestClear) best = z, bestClear = dist;
            if (!bad || !(dist > 0)) break;
            double s = clearance * (1 + 1e-9) / dist - 1;
            z = {z.x + s * d.x, z.y + s * d.y};
        }
        if (!(region && region->Contains(z))) {
            double cz = clearOf(z);
            if (cz >= clearance) return z;
            if (cz > bestClear) best = z, bestClear = cz;
        }
        // The radial push met D or another disc (a wedge between D and fixed sites): the
        // nearest clear point outside D on the circle around the violated disc, by angle.
        int f;
        Point2d d;
        double dist;
        if (violates(z0, &f, &d, &dist)) {
            Point2d cu{z0.x - d.x, z0.y - d.y};  // the fixed site, unwrapped near z0
            double a0 = std::atan2(d.y, d.x), r = clearance * (1 + 1e-9);
            for (int k = 1; k <= 24; ++k) {
                double a = a0 + (k % 2 ? 1 : -1) * ((k + 1) / 2) * (M_PI / 12);
                Point2d q{cu.x + r * std::cos(a), cu.y + r * std::sin(a)};
                if (!(region && region->Contains(q)) && clearOf(q) >= clearance) return q;
            }
        }
        return best;
    };
    CcvtResult res;
    // Per-thread scratch of the pair exchanges.
    struct Scratch {
        std::vector<float> keyI, keyJ, scanI, scanJ;
        std::vector<uint32_t> idxI, idxJ;
        std::vector<uint64_t> candI, candJ;
        std::vector<uint32_t> movedI, movedJ;  // positions exchanged by the last pair
        explicit Scratch(size_t c)
            : keyI(c), keyJ(c), scanI(c), scanJ(c), idxI(c), idxJ(c), candI(2 * c), candJ(2 * c),
              movedI(c), movedJ(c) {}
    };
    tbb::enumerable_thread_specific<Scratch> scratch([c] { return Scratch(c); });
    const bool regions = options.schedule == CcvtSchedule::Regions ||
                         (options.schedule == CcvtSchedule::Auto && RegionsPerColourSide(n) >= 2);
    RegionSchedule schedule;
    schedule.k = std::max(2, RegionsPerColourSide(n));
    std::vector<char> swapped;
    std::vector<double> moves;
    std::vector<std::pair<int, int>> edges;
    // Per edge (i < j), in i's frame: u = s_j - s_i, key(p) = p.x ux + p.y uy - off (off
    // for samples of i, offJ for samples of j, which are stored in j's frame, k apart).
    struct EdgeFrame {
        float ux, uy, off, offJ, kx, ky;
    };
    std::vector<EdgeFrame> frames;
    // Which pairs need a look (exact, so the same exchanges as visiting every pair whose
    // blocks changed): after a pair is looked at, all keys of i are <= theta <= all keys
    // of j. Exchanges elsewhere only take samples away from i or j (harmless) and bring
    // others in: a sample entering i with a key above gainI, or j below gainJ (theta with a
    // small margin for rounding), marks the pair dirty on that side. Each side is written
    // only by pairs sharing that site, so regions in parallel never write the same flag.
    std::vector<float> gainI, gainJ;
    std::vector<char> dirtyI, dirtyJ;
    std::vector<uint32_t> incidentStart, incident;  // per site: its edges, in edge order
    std::vector<int> idx;
    std::vector<Point2d> pos;
    detail::PeriodicDelaunay dt;
    // Fresh jitter inside every sample's stratum before iteration `iter` (> 0): the
    // assignment stays almost valid (the swaps repair the boundaries), but the sites no
    // longer stall in the gaps of one fixed discrete sample set. One splitmix64 step per
    // sample in site order: site i starts at step i c, so the sites are redrawn in parallel
    // with the same numbers as one after the other.
    auto redraw = [&](size_t i, int iter) {
        uint64_t state0 = options.seed * 0x9e3779b97f4a7c15ull + uint64_t(iter) * 0xbf58476d1ce4e5b9ull;
        uint64_t state = state0 + uint64_t(i) * uint64_t(c) * 0x9e3779b97f4a7c15ull;
        float fx = float(sites[i].x), fy = float(sites[i].y);
        if (!region) {
            Redraw(&blocks[i * c], c, fx, fy, state, double(jitterCols), double(jitterRows));
            return;
        }
        for (size_t k = 0; k < c; ++k) {
            Sample& p = blocks[i * c + k];
            // Most samples lie in [0, 1) (the frames keep them near their site): no
            // floor call for those.
            double wx = p.x >= 0 && p.x < 1 ? p.x : p.x - std::floor(p.x);
            double wy = p.y >= 0 && p.y < 1 ? p.y : p.y - std::floor(p.y);
            // Truncation is floor for these non-negative products.
            double cx = std::min(double(jitterCols - 1), double(int64_t(wx * double(jitterCols))));
            double cy = std::min(double(jitterRows - 1), double(int64_t(wy * double(jitterRows))));
            // splitmix64: one 64-bit value gives both 32-bit offsets.
            uint64_t z = SplitMix(&state);
            float nx = float((cx + double(uint32_t(z)) * 0x1p-32) / jitterCols);
            float ny = float((cy + double(z >> 32) * 0x1p-32) / jitterRows);
            if (nx >= 1.0f) nx = 0.0f;
            if (ny >= 1.0f) ny = 0.0f;
            // Restricted: a sample in D stays where it is, and none is redrawn into D.
            if (inD(wx, wy) || inD(nx, ny)) continue;
            double dx = nx - fx, dy = ny - fy;  // in (-1, 1)
            p.x = fx + float(dx - RoundSmall(dx));
            p.y = fy + float(dy - RoundSmall(dy));
        }
    };
    int it = 0;
    for (; it < options.maxIterations; ++it) {
        // Neighbouring sites: the Delaunay edges.
        if (!dt.Build(sites, error)) return false;
        edges.clear();
        for (size_t i = 0; i < n; ++i) {
            dt.Neighbours(int(i), &idx, &pos);
            for (int j : idx)
                if (int(i) < j) edges.push_back({int(i), j});
        }
        std::sort(edges.begin(), edges.end());
        edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
        if (regions) schedule.Build(sites, edges);
        frames.resize(edges.size());
        incidentStart.assign(n + 1, 0);
        for (size_t e = 0; e < edges.size(); ++e) {
            int i = edges[e].first, j = edges[e].second;
            Point2d si = sites[i], sj = sites[j];
            EdgeFrame& f = frames[e];
            f.kx = float(-RoundSmall(sj.x - si.x)), f.ky = float(-RoundSmall(sj.y - si.y));
            f.ux = float(sj.x + f.kx - si.x), f.uy = float(sj.y + f.ky - si.y);
            float ox = float(si.x), oy = float(si.y);
            f.off = ox * f.ux + oy * f.uy, f.offJ = (ox - f.kx) * f.ux + (oy - f.ky) * f.uy;
            ++incidentStart[size_t(i) + 1], ++incidentStart[size_t(j) + 1];
        }
        for (size_t i = 0; i < n; ++i) incidentStart[i + 1] += incidentStart[i];
        incident.resize(2 * edges.size());
        {
            std::vector<uint32_t> fill(incidentStart.begin(), incidentStart.end() - 1);
            for (size_t e = 0; e < edges.size(); ++e)
                incident[fill[size_t(edges[e].first)]++] = uint32_t(e),
                incident[fill[size_t(edges[e].second)]++] = uint32_t(e);
        }
        // Every pair is looked at in the first sweep (the blocks were re-jittered, the
        // sites moved).
        gainI.assign(edges.size(), 0), gainJ.assign(edges.size(), 0);
        dirtyI.assign(edges.size(), 1), dirtyJ.assign(edges.size(), 1);
        // Samples entered site s's block at positions `at`: mark its other pairs that they may affect.
        auto entered = [&](int s, size_t except, const uint32_t* at, size_t count) {
            const Sample* b = &blocks[size_t(s) * c];
            for (size_t q = incidentStart[size_t(s)]; q < incidentStart[size_t(s) + 1]; ++q) {
                size_t e = incident[q];
                if (e == except) continue;
                const EdgeFrame& f = frames[e];
                if (edges[e].first == s) {
                    if (dirtyI[e]) continue;
                    for (size_t k = 0; k < count; ++k)
                        if (KeyOf(b[at[k]], f.ux, f.uy, f.off) > gainI[e]) {
                            dirtyI[e] = 1;
                            break;
                        }
                } else {
                    if (dirtyJ[e]) continue;
                    for (size_t k = 0; k < count; ++k)
                        if (KeyOf(b[at[k]], f.ux, f.uy, f.offJ) < gainJ[e]) {
                            dirtyJ[e] = 1;
                            break;
                        }
                }
            }
        };
        // Exchanges of one pair touch only its two blocks and the dirty flags of their sides
        // (and its own entries of the edge arrays): pairs without a common site can run in
        // parallel, and their results do not depend on which runs first.
        auto exchangePair = [&](size_t e, Scratch& sc) -> bool {
            if (!dirtyI[e] && !dirtyJ[e]) return false;
            dirtyI[e] = dirtyJ[e] = 0;
            int i = edges[e].first, j = edges[e].second;
            // Project the pooled samples onto the direction i -> j (in i's frame): the
            // c smallest projections go to i (the exact optimum for two sites).
            const EdgeFrame& f = frames[e];
            const float kx = f.kx, ky = f.ky, ux = f.ux, uy = f.uy, offI = f.off, offJ = f.offJ;
            Sample* bi = &blocks[size_t(i) * c];
            Sample* bj = &blocks[size_t(j) * c];
            bool any = false;
            size_t moved = 0;
            float maxI = ProjectBlock<true>(bi, c, ux, uy, offI, sc.keyI.data());
            float minJ = ProjectBlock<false>(bj, c, ux, uy, offJ, sc.keyJ.data());
            if (maxI > minJ) {
                // Only samples beyond the other block's extreme can change owner: exchange
                // the largest keys of i with the smallest of j while that lowers the
                // energy (the same result as partitioning the pool at its c-th key).
                // Candidates are collected without branches, each packed as (key in an
                // order-preserving integer form, index): sorting those integers gives the
                // same order as comparing keys with ties by index, without indirection.
                size_t nI = CollectBeyond<true>(sc.keyI.data(), c, minJ, sc.idxI.data());
                size_t nJ = CollectBeyond<false>(sc.keyJ.data(), c, maxI, sc.idxJ.data());
                auto exchange = [&](uint32_t a, uint32_t b) {
                    Sample& p = bi[a];
                    Sample& q = bj[b];
                    Sample toI{q.x + kx, q.y + ky}, toJ{p.x - kx, p.y - ky};
                    p = toI, q = toJ;
                    sc.movedI[moved] = a, sc.movedJ[moved] = b, ++moved;
                };
                // Few candidates change owner (about one in nine): the first pairs are
                // found by vector scans of the candidates' keys (first position on ties,
                // i.e. the lowest index; taken ones are set to an infinity).
                for (size_t k = 0; k < nI; ++k) sc.scanI[k] = sc.keyI[sc.idxI[k]];
                for (size_t k = 0; k < nJ; ++k) sc.scanJ[k] = sc.keyJ[sc.idxJ[k]];
                const float inf = std::numeric_limits<float>::infinity();
                size_t t = 0, tMax = std::min(nI, nJ);
                bool done = false;
                size_t scanMax = nI + nJ > kScanCandidates ? 0 : kScanExchanges;
                for (; t < tMax && t < scanMax; ++t) {
                    size_t pa = FirstExtreme<true>(sc.scanI.data(), nI);
                    size_t pb = FirstExtreme<false>(sc.scanJ.data(), nJ);
                    if (!(sc.scanI[pa] > sc.scanJ[pb])) {
                        done = true;
                        break;
                    }
                    exchange(sc.idxI[pa], sc.idxJ[pb]);
                    sc.scanI[pa] = -inf, sc.scanJ[pb] = inf;
                }
                if (!done && t < tMax) {
                    // Many exchanges (early iterations): linear-time selection (Li et al.
                    // 2010) instead of one by one. The remaining candidates are packed as
                    // (key in an order-preserving integer form, side, index) with ties
                    // between the sides going to i and, within a side, ordered as the one-by-
                    // one exchange takes them (i: lowest index first from the top, j: from
                    // the bottom); i keeps the nI smallest of the pool. Those that change
                    // owner are paired k-th largest of i with k-th smallest of j, as taking
                    // them one by one would: the same blocks, sample for sample.
                    uint64_t* pool = sc.candI.data();
                    size_t hn = 0;
                    for (size_t k = 0; k < nI; ++k)
                        if (sc.scanI[k] != -inf)
                            pool[hn++] = uint64_t(OrderedBits(sc.scanI[k])) << 32 |
                                         (~sc.idxI[k] & 0x7fffffffu);
                    size_t keepI = hn;
                    for (size_t k = 0; k < nJ; ++k)
                        if (sc.scanJ[k] != inf)
                            pool[hn++] = uint64_t(OrderedBits(sc.scanJ[k])) << 32 | 0x80000000u | sc.idxJ[k];
                    if (keepI > 0 && keepI < hn) {
                        std::nth_element(pool, pool + keepI, pool + hn);
                        uint64_t* outI = sc.candJ.data();  // i's candidates that go to j
                        size_t nOut = 0;
                        for (size_t k = keepI; k < hn; ++k)
                            if (!(pool[k] & 0x80000000u)) outI[nOut++] = pool[k];
                        uint64_t* inI = outI + nOut;  // j's candidates that go to i
                        size_t nIn = 0;
                        for (size_t k = 0; k < keepI; ++k)
                            if (pool[k] & 0x80000000u) inI[nIn++] = pool[k];
                        std::sort(outI, outI + nOut, std::greater<uint64_t>());
                        std::sort(inI, inI + nIn);
                        for (size_t k = 0; k < nOut; ++k)
                            exchange(~uint32_t(outI[k]) & 0x7fffffffu, uint32_t(inI[k]) & 0x7fffffffu);
                    }
                }
                any = true;
                // The keys of the samples that came in, as the next look would compute them.
                for (size_t k = 0; k < moved; ++k) {
                    sc.keyI[sc.movedI[k]] = KeyOf(bi[sc.movedI[k]], ux, uy, offI);
                    sc.keyJ[sc.movedJ[k]] = KeyOf(bj[sc.movedJ[k]], ux, uy, offJ);
                }
                maxI = Extreme<true>(sc.keyI.data(), c);
                minJ = Extreme<false>(sc.keyJ.data(), c);
                entered(i, e, sc.movedI.data(), moved);
                entered(j, e, sc.movedJ.data(), moved);
            }
            if (maxI <= minJ) {
                // Any theta in [maxI, minJ]; the margin covers rounding differences between
                // KeyOf and ProjectBlock (none in a default build).
                float theta = std::min(minJ, std::max(maxI, 0.5f * maxI + 0.5f * minJ));
                float margin = 1e-4f * (ux * ux + uy * uy);
                gainI[e] = theta - margin, gainJ[e] = theta + margin;
            } else {
                // Still a violation (moving between frames rounds): as before, looked at
                // again once either block changes.
                gainI[e] = -std::numeric_limits<float>::infinity();
                gainJ[e] = std::numeric_limits<float>::infinity();
            }
            return any;
        };
        long long swaps = 0;
        for (int sweep = 0; sweep < options.maxSweeps; ++sweep) {
            swapped.assign(edges.size(), 0);
            if (regions) {
                // The regions of one colour in parallel, the colours one after the other;
                // then the edges between non-adjacent regions. The same exchanges in the same
                // order per pair of blocks whatever the thread count.
                const size_t perColour = size_t(schedule.k) * size_t(schedule.k);
                auto runSlots = [&](size_t s0, size_t s1, Scratch& sc) {
                    for (size_t e = schedule.start[s0]; e < schedule.start[s1]; ++e)
                        swapped[schedule.order[e]] = exchangePair(schedule.order[e], sc);
                };
                for (size_t colour = 0; colour < 9; ++colour)
                    tbb::parallel_for(tbb::blocked_range<size_t>(colour * perColour, (colour + 1) * perColour, 1),
                                      [&](const tbb::blocked_range<size_t>& range) {
                                          runSlots(range.begin(), range.end(), scratch.local());
                                      });
                runSlots(9 * perColour, 9 * perColour + 1, scratch.local());
            } else {  // sorted edge order, one after the other (site by site)
                Scratch& sc = scratch.local();
                for (size_t e = 0; e < edges.size(); ++e) swapped[e] = exchangePair(e, sc);
            }
            long long sweepSwaps = 0;
            for (char w : swapped) sweepSwaps += w;
            swaps += sweepSwaps;
            if (sweepSwaps == 0) break;
        }
        // Move the movable sites to their centroids, and re-jitter every block for the next
        // iteration while it is in cache (it depends only on the block and its site).
        // Each site reads only its own block: in parallel, the largest move reduced after.
        moves.assign(n, 0.0);
        const bool redrawNext = options.rejitter && it + 1 < options.maxIterations;
        tbb::parallel_for(tbb::blocked_range<size_t>(0, n, 64), [&](const tbb::blocked_range<size_t>& range) {
        for (size_t i = range.begin(); i < range.end(); ++i) {
            if (i < fixedCount) {
                if (redrawNext) redraw(i, it + 1);
                continue;
            }
            Sample* b = &blocks[i * c];
            double sx, sy;
            Point2d si = sites[i];
            BlockSum(b, c, &sx, &sy);
            Point2d z{sx / double(c), sy / double(c)};
            // Over-relaxation: step past the centroid (1 = plain Lloyd-like step).
            Point2d relaxed{si.x + options.relaxation * (z.x - si.x),
                            si.y + options.relaxation * (z.y - si.y)};
            if (region && options.restrictedStep == CcvtRestrictedStep::Improved) {
                // The relaxed step if it stays outside D, else the plain centroid, else (the
                // centroid itself in D) the thesis's rule towards the centroid.
                if (!region->Contains(relaxed)) z = relaxed;
                else if (region->Contains(z)) z = region->LastExit(si, z);
                z = KeepClear(z, si);
            } else {
                z = region ? region->LastExit(si, relaxed) : relaxed;
            }
            Point2d w = detail::Wrap(z);
            float shiftX = float(w.x - z.x), shiftY = float(w.y - z.y);
            shiftX = std::nearbyint(shiftX), shiftY = std::nearbyint(shiftY);
            if (shiftX != 0 || shiftY != 0)  // the site wrapped: move its frame along
                for (size_t k = 0; k < c; ++k) b[k].x += shiftX, b[k].y += shiftY;
            double move = std::sqrt(detail::TorusDistance2(w, si)) / dmax;
            moves[i] = move;
            sites[i] = w;
            if (redrawNext) redraw(i, it + 1);
        }
        });
        double maxMove = 0;
        for (double mv : moves) maxMove = std::max(maxMove, mv);
        CcvtIterationStats s;
        s.iteration = it + 1;
        if (restricted) RestrictedMindists(sites, fixedCount, restrictedDmax, &s.mindist, &s.avgMindist);
        else Mindists(sites, &s.mindist, &s.avgMindist);
        s.maxMove = maxMove;
        s.swaps = swaps;
        s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        res.history.push_back(s);
        if (progress) {
            char buf[160];
            std::snprintf(buf, sizeof buf, "iteration %d  deltaX %.4f  avg %.4f  swaps %lld", it + 1,
                          s.mindist, s.avgMindist, swaps);
            progress(double(it + 1) / options.maxIterations, buf);
        }
        if (swaps == 0 && maxMove < options.tolerance) {
            ++it;
            break;
        }
    }
    res.iterations = it;
    if (region && options.restrictedStep == CcvtRestrictedStep::Improved &&
        options.sampleDensity > 0 && options.areaPolishSteps > 0 && fixedCount < n) {
        if (!PolishRestrictedAreas(sites, fixedCount, *region, options, restrictedDmax, clearance,
                                   clearOf, error))
            return false;
        if (!res.history.empty())
            RestrictedMindists(sites, fixedCount, restrictedDmax, &res.history.back().mindist,
                               &res.history.back().avgMindist);
    }
    if (!res.history.empty()) {
        res.mindist = res.history.back().mindist;
        res.avgMindist = res.history.back().avgMindist;
    }
    if (result) *result = std::move(res);
    return true;
}

bool LloydRelax(std::vector<Point2d>& sites, int iterations, double tolerance, int* done,
                std::string* error, const ProgressCallback& progress) {
    size_t n = sites.size();
    if (n < 3) {
        if (error) *error = "Lloyd's method needs at least 3 points";
        return false;
    }
    double dmax = MaxMindist(n);
    detail::PeriodicDelaunay dt;
    std::vector<detail::StarTriangle> tris;
    std::vector<Point2d> centres;
    int it = 0;
    for (; it < iterations; ++it) {
        if (!dt.Build(sites, error)) return false;
        double maxMove = 0;
        std::vector<Point2d> next(n);
        for (size_t i = 0; i < n; ++i) {
            dt.IncidentTriangles(int(i), &tris);
            centres.clear();
            for (const auto& t : tris) {
                Point2d cc;
                double r2;
                detail::Circumcircle(t.p[0], t.p[1], t.p[2], &cc, &r2);
                centres.push_back(cc);
            }
            // Centroid of the Voronoi polygon (shoelace).
            double a2 = 0, cx = 0, cy = 0;
            for (size_t k = 0; k < centres.size(); ++k) {
                Point2d p = centres[k], q = centres[(k + 1) % centres.size()];
                double cr = p.x * q.y - q.x * p.y;
                a2 += cr, cx += (p.x + q.x) * cr, cy += (p.y + q.y) * cr;
            }
            Point2d z = a2 != 0 ? Point2d{cx / (3 * a2), cy / (3 * a2)} : sites[i];
            next[i] = detail::Wrap(z);
            maxMove = std::max(maxMove, std::sqrt(detail::TorusDistance2(next[i], sites[i])) / dmax);
        }
        sites = next;
        if (progress && (it % 10 == 9 || it + 1 == iterations)) {
            double m, a;
            Mindists(sites, &m, &a);
            char buf[120];
            std::snprintf(buf, sizeof buf, "iteration %d  deltaX %.4f  avg %.4f", it + 1, m, a);
            progress(double(it + 1) / iterations, buf);
        }
        if (maxMove < tolerance) {
            ++it;
            break;
        }
    }
    if (done) *done = it;
    return true;
}

}  // namespace tessera::pointsets
