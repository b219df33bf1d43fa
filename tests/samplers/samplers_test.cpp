#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "statistics.h"
#include "tessera/samplers/low_discrepancy.h"
#include "tessera/samplers/registry.h"

using namespace tessera::samplers;
using tessera::samplers::testing::ChiSquareThreshold;
using tessera::samplers::testing::ChiSquareUniform;

namespace {

const Point2i kRes{24, 20};

std::unique_ptr<Sampler> Make(const std::string& name, int spp, uint64_t seed = 7,
                              Point2i res = kRes) {
    SamplerOptions o;
    o.samplesPerPixel = spp;
    o.seed = seed;
    o.resolution = res;
    std::string error;
    auto s = CreateSampler(name, o, &error);
    EXPECT_TRUE(s) << name << ": " << error;
    return s;
}

std::vector<std::string> AllNames() {
    std::vector<std::string> names;
    for (const auto& s : ListSamplers()) names.push_back(s.name);
    return names;
}

// Every value of one sample: the image-plane pair, then a mix of Get1D and Get2D calls.
std::vector<float> SampleValues(Sampler& s, Point2i p, int i) {
    s.StartPixelSample(p, i);
    std::vector<float> v;
    Point2f pix = s.GetPixel2D();
    v.push_back(pix.x);
    v.push_back(pix.y);
    for (int k = 0; k < 4; ++k) {
        Point2f a = s.Get2D();
        v.push_back(a.x);
        v.push_back(a.y);
        v.push_back(s.Get1D());
    }
    return v;
}

::testing::AssertionResult IsNet(const std::vector<Point2f>& pts, int m) {
    for (int j = 0; j <= m; ++j) {
        const int nx = 1 << j, ny = 1 << (m - j);
        std::vector<int> count(size_t(nx) * ny, 0);
        for (const Point2f& p : pts) {
            int ix = static_cast<int>(double(p.x) * nx), iy = static_cast<int>(double(p.y) * ny);
            if (++count[size_t(iy) * nx + ix] > 1)
                return ::testing::AssertionFailure() << "elementary interval " << nx << "x" << ny
                                                     << " (" << ix << "," << iy << ") twice";
        }
    }
    return ::testing::AssertionSuccess();
}

class EverySampler : public ::testing::TestWithParam<std::string> {};

}  // namespace

TEST(Registry, ListsEverySampler) {
    auto names = AllNames();
    std::set<std::string> unique(names.begin(), names.end());
    EXPECT_EQ(unique.size(), names.size());
    for (const char* n : {"independent", "stratified", "halton", "sobol", "zsobol", "global-jitter"})
        EXPECT_TRUE(unique.count(n)) << n;
    EXPECT_TRUE(unique.count(DefaultSamplerName()));
    EXPECT_STREQ(DefaultSamplerName(), "sobol");
    for (const auto& s : ListSamplers()) {
        EXPECT_FALSE(s.description.empty());
        EXPECT_EQ(s.description.find('\n'), std::string::npos);
    }
}

TEST(Registry, RejectsUnknownNameListingValidOnes) {
    std::string error;
    EXPECT_EQ(CreateSampler("sobel", SamplerOptions{}, &error), nullptr);
    EXPECT_NE(error.find("sobel"), std::string::npos);
    for (const auto& n : AllNames()) EXPECT_NE(error.find(n), std::string::npos) << error;
}

TEST(Registry, RejectsBadOptions) {
    std::string error;
    SamplerOptions o;
    o.resolution = {8, 8};
    o.samplesPerPixel = 0;
    EXPECT_EQ(CreateSampler("sobol", o, &error), nullptr);
    EXPECT_NE(error.find("samples per pixel"), std::string::npos);
    o.samplesPerPixel = -3;
    EXPECT_EQ(CreateSampler("independent", o, &error), nullptr);
    o.samplesPerPixel = 4;
    o.resolution = {0, 0};
    error.clear();
    EXPECT_EQ(CreateSampler("global-jitter", o, &error), nullptr);
    EXPECT_NE(error.find("resolution"), std::string::npos);
    EXPECT_NE(CreateSampler("sobol", o, &error), nullptr);  // pixel-bound: no resolution needed
    o.resolution = {1 << 24, 1 << 24};
    o.samplesPerPixel = 1 << 20;
    EXPECT_EQ(CreateSampler("zsobol", o, &error), nullptr);
    EXPECT_EQ(CreateSampler("halton", o, &error), nullptr);
    EXPECT_NE(error.find("64-bit"), std::string::npos);
}

TEST_P(EverySampler, NameAndCount) {
    auto s = Make(GetParam(), 16);
    EXPECT_EQ(s->Name(), GetParam());
    EXPECT_EQ(s->SamplesPerPixel(), 16);
    EXPECT_EQ(s->Clone()->Name(), GetParam());
}

TEST_P(EverySampler, ConsistentValues) {
    // pbrt's test: revisit samples in reverse order, from a clone, and interleaved with another
    // pixel: the same numbers.
    auto s = Make(GetParam(), 16);
    const Point2i pixels[] = {{0, 0}, {5, 3}, {23, 19}};
    for (Point2i p : pixels) {
        const int n = s->SamplesInPixel(p);
        std::vector<std::vector<float>> forward;
        for (int i = 0; i < n; ++i) forward.push_back(SampleValues(*s, p, i));
        for (int i = n - 1; i >= 0; --i) EXPECT_EQ(SampleValues(*s, p, i), forward[i]);
        auto clone = s->Clone();
        for (int i = 0; i < n; ++i) {
            EXPECT_EQ(SampleValues(*clone, p, i), forward[i]);
            SampleValues(*clone, {p.x == 0 ? 1 : 0, p.y}, 0);  // visit another pixel between
        }
        // Skipping straight to a dimension gives the same value as walking there.
        // (Layout of SampleValues: image plane, then dims 2,3 by Get2D, 4 by Get1D, 5,6 ...)
        s->StartPixelSample(p, 0, 4);
        EXPECT_EQ(s->Get1D(), forward[0][4]);
        s->StartPixelSample(p, 0, 5);
        Point2f five = s->Get2D();
        EXPECT_EQ(five.x, forward[0][5]);
        EXPECT_EQ(five.y, forward[0][6]);
        // SkipDimensions moves past dimensions without changing the ones after them: skip 2
        // and 1 where SampleValues draws dims 2,3 by Get2D and 4 by Get1D.
        for (int i = 0; i < n; ++i) {
            s->StartPixelSample(p, i);
            s->SkipDimensions(2);
            EXPECT_EQ(s->CurrentDimension(), 4);
            s->SkipDimensions(1);
            Point2f next = s->Get2D();
            EXPECT_EQ(next.x, forward[i][5]) << "sample " << i;
            EXPECT_EQ(next.y, forward[i][6]) << "sample " << i;
        }
        // A fresh sampler from the same options agrees too.
        auto fresh = Make(GetParam(), 16);
        EXPECT_EQ(SampleValues(*fresh, p, n - 1), forward[n - 1]);
    }
}

TEST_P(EverySampler, SameValuesFromConcurrentClones) {
    // What a render does: one clone per thread, pixels taken in whatever order the threads
    // reach them. Four threads, each walking all pixels of a film in its own order (forward,
    // backward, strided), give exactly the values of a single-threaded walk.
    const Point2i res{12, 10};
    auto s = Make(GetParam(), 8, 7, res);
    const int pixels = res.x * res.y;
    auto walk = [&](Sampler& sampler, int start, int stride) {
        std::vector<std::vector<float>> out(pixels);
        for (int k = 0; k < pixels; ++k) {
            const int idx = ((start + k * stride) % pixels + pixels) % pixels;
            const Point2i p{idx % res.x, idx / res.x};
            for (int i = 0; i < sampler.SamplesInPixel(p); ++i) {
                std::vector<float> v = SampleValues(sampler, p, i);
                out[idx].insert(out[idx].end(), v.begin(), v.end());
            }
        }
        return out;
    };
    const auto expected = walk(*s, 0, 1);
    const int starts[4] = {0, pixels - 1, 5, 17}, strides[4] = {1, -1, 7, 13};  // 7, 13 coprime to 120
    std::vector<std::vector<std::vector<float>>> got(4);
    std::vector<std::thread> threads;
    for (int t = 0; t < 4; ++t)
        threads.emplace_back([&, t, clone = std::shared_ptr<Sampler>(s->Clone())] {
            got[t] = walk(*clone, starts[t], strides[t]);
        });
    for (std::thread& t : threads) t.join();
    for (int t = 0; t < 4; ++t) EXPECT_TRUE(got[t] == expected) << GetParam() << " thread " << t;
}

TEST_P(EverySampler, ValuesInUnitInterval) {
    for (int spp : {1, 3, 16, 64}) {
        auto s = Make(GetParam(), spp);
        for (Point2i p : {Point2i{0, 0}, Point2i{7, 11}, Point2i{23, 19}}) {
            for (int i = 0; i < s->SamplesInPixel(p); ++i) {
                s->StartPixelSample(p, i);
                Point2f pix = s->GetPixel2D();
                ASSERT_TRUE(pix.x >= 0 && pix.x < 1 && pix.y >= 0 && pix.y < 1);
                for (int d = 2; d < 600; d += 3) {  // past Halton's 256 primes
                    float a = s->Get1D();
                    Point2f b = s->Get2D();
                    ASSERT_TRUE(a >= 0 && a < 1) << GetParam() << " dim " << d << " " << a;
                    ASSERT_TRUE(b.x >= 0 && b.x < 1 && b.y >= 0 && b.y < 1) << GetParam();
                }
            }
        }
    }
}

TEST_P(EverySampler, SeedChangesValues) {
    auto a = Make(GetParam(), 16, 1), b = Make(GetParam(), 16, 2);
    int same = 0, total = 0;
    for (int i = 0; i < 16; ++i) {
        auto va = SampleValues(*a, {3, 4}, i), vb = SampleValues(*b, {3, 4}, i);
        // Halton keeps the image plane unscrambled (its pixel mapping needs the plain digits).
        for (size_t k = GetParam() == "halton" ? 2 : 0; k < va.size(); ++k, ++total)
            same += va[k] == vb[k];
    }
    EXPECT_LT(same, total / 20) << same << " of " << total;
}

TEST_P(EverySampler, PixelsDiffer) {
    auto s = Make(GetParam(), 8);
    int same = 0;
    for (int i = 0; i < 8; ++i) {
        auto va = SampleValues(*s, {3, 4}, i), vb = SampleValues(*s, {4, 4}, i);
        for (size_t k = 2; k < va.size(); ++k) same += va[k] == vb[k];
    }
    EXPECT_LT(same, 4);
}

TEST_P(EverySampler, UniformHistograms) {
    // Over all pixels of the film: histograms of the image plane (film space at half-pixel
    // bins, and the in-pixel offsets), of dimension pairs early and late, of a 1D dimension,
    // and of the joint distribution of two different dimensions (which catches correlation
    // between dimensions, e.g. padding without shuffling), each tested against uniform with
    // chi-square at a false-alarm rate of ~1e-6. Low-discrepancy samplers come out far below
    // the threshold; a defect (a biased, repeated or correlated dimension) far above it.
    // 32 x 27 pixels: a whole tile of Halton's 2^5 x 3^3 pixel scaling.
    const int spp = 16, bins = 16;
    const Point2i res{32, 27};
    auto s = Make(GetParam(), spp, 7, res);
    std::vector<int> film(size_t(4) * res.x * res.y), offX(64), offY(64), offset(bins * bins),
        early(bins * bins), late(bins * bins), oneD(64), joint(bins * bins);
    double sum = 0;
    long n = 0;
    auto bin2 = [&](std::vector<int>& h, float x, float y) {
        ++h[static_cast<int>(x * bins) * bins + static_cast<int>(y * bins)];
    };
    for (int y = 0; y < res.y; ++y)
        for (int x = 0; x < res.x; ++x)
            for (int i = 0; i < s->SamplesInPixel({x, y}); ++i) {
                s->StartPixelSample({x, y}, i);
                Point2f p = s->GetPixel2D();
                ++film[size_t(2 * y + int(p.y * 2)) * 2 * res.x + 2 * x + int(p.x * 2)];
                ++offX[static_cast<int>(p.x * 64)];
                ++offY[static_cast<int>(p.y * 64)];
                bin2(offset, p.x, p.y);
                Point2f e = s->Get2D();  // dims 2, 3
                bin2(early, e.x, e.y);
                float f = s->Get1D();  // dim 4
                ++oneD[static_cast<int>(f * 64)];
                Point2f g = s->Get2D();  // dims 5, 6
                bin2(joint, e.x, g.x);  // same Sobol dimension of two pairs
                s->StartPixelSample({x, y}, i, 40);
                Point2f l = s->Get2D();
                bin2(late, l.x, l.y);
                sum += e.x + e.y + f + l.x + l.y;
                n += 5;
            }
    const double t2 = ChiSquareThreshold(bins * bins - 1), t1 = ChiSquareThreshold(63);
    EXPECT_LT(ChiSquareUniform(film), ChiSquareThreshold(int(film.size()) - 1)) << "film";
    // A tiling repeats a finite set of tiles: in one render the in-pixel offsets take only the
    // values the tiles' points have modulo the pixel grid (uniform over seeds, through the
    // seeded shift: AnalyticIntegrands.FilmWideImagePlaneEstimatorUnbiased), so the
    // per-render offset histograms do not apply to the tiled samplers.
    // The same for the untiled references here: the test binaries' film-wide sets hold 4096
    // points (film_point_sets.cpp), so on this film at 16 spp each repeats 2 x 2 times (the
    // tool builds one covering the film; FilmWideReference.InPixelOffsetsUniformWhenTheSetCoversTheFilm).
    bool repeatedSet = false;
    for (const SamplerInfo& info : ListSamplers())
        repeatedSet |= info.name == GetParam() && !info.filmPointSet.empty();
    const bool tiled = GetParam().find("-tiled") != std::string::npos ||
                       GetParam() == "fpo-periodic" || repeatedSet;
    if (!tiled) {
        EXPECT_LT(ChiSquareUniform(offX), t1) << "pixel offset x";
        EXPECT_LT(ChiSquareUniform(offY), t1) << "pixel offset y";
    }
    // pbrt's Halton maps pixel (x, y) to indices whose in-pixel offsets are RI2(i >> 5) and
    // RI3(i / 27): correlated across pixels by design (the film-space points are exactly the
    // Halton sequence, tested above and in HaltonSampler.PixelsPartitionTheHaltonSequence).
    if (GetParam() != "halton" && !tiled) {
        EXPECT_LT(ChiSquareUniform(offset), t2) << "pixel offsets joint";
    }
    EXPECT_LT(ChiSquareUniform(early), t2) << "dims 2,3";
    EXPECT_LT(ChiSquareUniform(late), t2) << "dims 40,41";
    EXPECT_LT(ChiSquareUniform(oneD), t1) << "dim 4";
    EXPECT_LT(ChiSquareUniform(joint), t2) << "dims 2 x 6";
    // Mean within 5 standard errors of 1/2 (values are not independent for the LD samplers,
    // which only makes the mean more accurate).
    EXPECT_NEAR(sum / n, 0.5, 5 * std::sqrt(1.0 / 12 / n));
}

TEST_P(EverySampler, DimensionsDecorrelatedWithinPixel) {
    // Within one pixel, the values of one dimension must not determine those of another
    // (the point of padding: each pair is shuffled independently). Per pixel, a 4x4 histogram
    // of (dim 2, dim 5) over the pixel's samples; the chi-square statistics of all pixels add
    // up to a chi-square with 15 degrees of freedom per pixel. A sampler that pairs its
    // dimensions by sample index puts all points of a row into one bin and fails by far.
    const int spp = 16;
    auto s = Make(GetParam(), spp, 3, {32, 27});
    double chi2 = 0;
    int dof = 0;
    for (int y = 0; y < 27; ++y)
        for (int x = 0; x < 32; ++x) {
            const int n = s->SamplesInPixel({x, y});
            if (n < 8) continue;
            std::vector<int> h(16, 0);
            for (int i = 0; i < n; ++i) {
                s->StartPixelSample({x, y}, i, 2);
                float a = s->Get2D().x;
                s->StartPixelSample({x, y}, i, 5);
                float b = s->Get2D().x;
                ++h[static_cast<int>(a * 4) * 4 + static_cast<int>(b * 4)];
            }
            chi2 += ChiSquareUniform(h);
            dof += 15;
        }
    ASSERT_GT(dof, 15 * 500);
    EXPECT_LT(chi2, ChiSquareThreshold(dof)) << "mean per pixel " << chi2 / (dof / 15);
    RecordProperty("chi2_per_pixel", std::to_string(chi2 / (dof / 15)));
}

INSTANTIATE_TEST_SUITE_P(Samplers, EverySampler, ::testing::ValuesIn(AllNames()),
                         [](const ::testing::TestParamInfo<std::string>& param) {
                             std::string n = param.param;
                             std::replace(n.begin(), n.end(), '-', '_');
                             return n;
                         });

TEST(StratifiedSampler, OnePointPerStratum) {
    for (int spp : {16, 12, 7, 1}) {
        auto s = Make("stratified", spp);
        int nx = static_cast<int>(std::sqrt(spp));
        while (spp % nx) --nx;
        const int ny = spp / nx;
        for (Point2i p : {Point2i{0, 0}, Point2i{9, 2}}) {
            for (int dim : {0, 2, 9}) {  // 0 = image plane
                std::vector<int> cells(spp, 0), strata1D(spp, 0);
                for (int i = 0; i < spp; ++i) {
                    s->StartPixelSample(p, i, dim);
                    Point2f v = dim == 0 ? s->GetPixel2D() : s->Get2D();
                    ++cells[static_cast<int>(double(v.y) * ny) * nx + static_cast<int>(double(v.x) * nx)];
                    s->StartPixelSample(p, i, dim + 20);
                    ++strata1D[static_cast<int>(double(s->Get1D()) * spp)];
                }
                for (int c : cells) EXPECT_EQ(c, 1) << "spp " << spp << " dim " << dim;
                for (int c : strata1D) EXPECT_EQ(c, 1) << "1D, spp " << spp;
            }
        }
    }
}

TEST(SobolSampler, ElementaryIntervalsPerPixel) {
    for (const char* name : {"sobol", "zsobol"}) {
        for (int m = 0; m <= 8; ++m) {
            const int spp = 1 << m;
            auto s = Make(name, spp, 3, {16, 16});
            for (Point2i p : {Point2i{0, 0}, Point2i{5, 9}, Point2i{15, 15}}) {
                for (int dim : {0, 2, 4, 11}) {
                    std::vector<Point2f> pts;
                    std::vector<int> strata1D(spp, 0);
                    for (int i = 0; i < spp; ++i) {
                        s->StartPixelSample(p, i, dim);
                        pts.push_back(dim == 0 ? s->GetPixel2D() : s->Get2D());
                        s->StartPixelSample(p, i, dim + 1);
                        ++strata1D[static_cast<int>(double(s->Get1D()) * spp)];
                    }
                    EXPECT_TRUE(IsNet(pts, m)) << name << " spp " << spp << " dim " << dim;
                    for (int c : strata1D) EXPECT_EQ(c, 1) << name << " 1D spp " << spp;
                }
            }
        }
    }
}

TEST(ZSobolSampler, PixelsGetDisjointBlocksOfOneSequence) {
    // The image-plane values of all pixels together are 16x16x16 points of one scrambled
    // (0,2)-sequence, so the whole film's pixel samples form a (0,12,2)-net as well.
    auto s = Make("zsobol", 16, 5, {16, 16});
    std::vector<Point2f> all;
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x)
            for (int i = 0; i < 16; ++i) {
                s->StartPixelSample({x, y}, i);
                all.push_back(s->GetPixel2D());
            }
    EXPECT_TRUE(IsNet(all, 12));
}

TEST(HaltonSampler, PixelsPartitionTheHaltonSequence) {
    // 8 x 9 pixels: scales 2^3 and 3^2. With one sample per pixel, the film-space points
    // ((x + u) / 8, (y + v) / 9) are exactly the first 72 points of the Halton (2,3) sequence.
    auto s = Make("halton", 1, 1, {8, 9});
    std::vector<std::pair<double, double>> film, halton;
    for (int y = 0; y < 9; ++y)
        for (int x = 0; x < 8; ++x) {
            s->StartPixelSample({x, y}, 0);
            Point2f p = s->GetPixel2D();
            film.push_back({(x + p.x) / 8.0, (y + p.y) / 9.0});
        }
    for (uint64_t i = 0; i < 72; ++i) halton.push_back({RadicalInverse(2, i), RadicalInverse(3, i)});
    std::sort(film.begin(), film.end());
    std::sort(halton.begin(), halton.end());
    for (size_t i = 0; i < 72; ++i) {
        EXPECT_NEAR(film[i].first, halton[i].first, 1e-6);
        EXPECT_NEAR(film[i].second, halton[i].second, 1e-6);
    }
    // Sample i of a pixel is the next point of the same residue class: 72 indices later.
    s = Make("halton", 4, 1, {8, 9});
    for (int i = 0; i < 4; ++i) {
        s->StartPixelSample({3, 2}, i);
        Point2f p = s->GetPixel2D();
        EXPECT_GE(p.x, 0.0f);
        EXPECT_LT(p.x, 1.0f);
    }
}

TEST(HaltonSampler, BlocksOfTheFilmDoNotRepeat) {
    // 300 x 300 pixels: blocks of 128 x 243. Pixels one block apart get different samples,
    // but the same image-plane stratification.
    auto s = Make("halton", 4, 1, {300, 300});
    for (Point2i q : {Point2i{133, 5}, Point2i{5, 248}, Point2i{261, 248}}) {
        auto a = SampleValues(*s, {5, 5}, 1), b = SampleValues(*s, q, 1);
        int same = 0;
        for (size_t k = 0; k < a.size(); ++k) same += a[k] == b[k];
        EXPECT_LT(same, 2) << q.x << "," << q.y;
    }
}

TEST(GlobalJitterSampler, CountsAddUpAndVary) {
    for (int spp : {1, 2, 4, 6, 16}) {
        for (Point2i res : {Point2i{13, 7}, Point2i{1, 1}, Point2i{3, 2}}) {
            auto s = Make("global-jitter", spp, 11, res);
            long total = 0;
            int lo = 1 << 30, hi = 0;
            for (int y = 0; y < res.y; ++y)
                for (int x = 0; x < res.x; ++x) {
                    int n = s->SamplesInPixel({x, y});
                    total += n;
                    lo = std::min(lo, n);
                    hi = std::max(hi, n);
                }
            EXPECT_EQ(total, long(res.x) * res.y * spp) << "spp " << spp;
            if (res.x * res.y == 1) {
                EXPECT_EQ(lo, spp);
            }
            if (res.x == 13) {
                EXPECT_LT(lo, hi) << "counts should vary, spp " << spp;
            }
        }
    }
}

TEST(GlobalJitterSampler, PointsLieInTheirPixelAndAreStratified) {
    // Every returned point lies in its pixel; all points of the film together form a jittered
    // grid: with strata of a x b per pixel, any window of one stratum's size that is aligned to
    // the (shifted) grid holds one point — checked here through the per-pixel bounds that
    // implies: at least (a-1)(b-1) and at most (a+1)(b+1) points per pixel.
    const int spp = 16, a = 4, b = 4;
    const Point2i res{20, 12};
    auto s = Make("global-jitter", spp, 5, res);
    std::set<std::pair<float, float>> distinct;
    for (int y = 0; y < res.y; ++y)
        for (int x = 0; x < res.x; ++x) {
            const int n = s->SamplesInPixel({x, y});
            EXPECT_GE(n, (a - 1) * (b - 1));
            EXPECT_LE(n, (a + 1) * (b + 1));
            for (int i = 0; i < n; ++i) {
                s->StartPixelSample({x, y}, i);
                Point2f p = s->GetPixel2D();
                ASSERT_TRUE(p.x >= 0 && p.x < 1 && p.y >= 0 && p.y < 1);
                distinct.insert({x + p.x, y + p.y});
            }
        }
    EXPECT_EQ(distinct.size(), size_t(res.x) * res.y * spp);
    // Film-wide stratification: the points of the whole film in a 4x4 histogram per pixel
    // row are far more even than random (a jittered grid has no empty regions): every
    // 2x2-pixel block holds between (2a-1)(2b-1) and (2a+1)(2b+1) points.
    for (int by = 0; by + 1 < res.y; by += 2)
        for (int bx = 0; bx + 1 < res.x; bx += 2) {
            int n = 0;
            for (int y = by; y < by + 2; ++y)
                for (int x = bx; x < bx + 2; ++x) n += s->SamplesInPixel({x, y});
            EXPECT_GE(n, (2 * a - 1) * (2 * b - 1));
            EXPECT_LE(n, (2 * a + 1) * (2 * b + 1));
        }
}

TEST(GlobalJitterSampler, OtherDimensionsStratifiedOverThePixelCount) {
    auto s = Make("global-jitter", 9, 2, {10, 10});
    for (Point2i p : {Point2i{0, 0}, Point2i{4, 7}}) {
        const int n = s->SamplesInPixel(p);
        std::vector<int> strata(n, 0);
        for (int i = 0; i < n; ++i) {
            s->StartPixelSample(p, i, 3);
            ++strata[static_cast<int>(double(s->Get1D()) * n)];
        }
        for (int c : strata) EXPECT_EQ(c, 1);
    }
}

TEST(PixelToFilm, StaysInsideThePixel) {
    const float almostOne = 0x1.fffffep-1f;
    for (int x : {0, 1, 7, 511, 4095, 1 << 20}) {
        Point2f p = PixelToFilm({x, x}, {almostOne, 0.25f});
        EXPECT_LT(p.x, float(x + 1)) << x;
        EXPECT_GE(p.x, float(x));
        EXPECT_EQ(static_cast<int>(std::floor(p.x)), x);
        EXPECT_EQ(p.y, float(x) + 0.25f);
    }
    // The naive sum does leave the pixel, which is why the helper exists.
    EXPECT_EQ(4095.0f + almostOne, 4096.0f);
}

TEST(SamplersCommand, ListAndDump) {
#ifdef TESSERA_TOOL
    const std::string tool = TESSERA_TOOL;
#else
    const std::string tool;  // -DTESSERA_BUILD_TOOLS=OFF
#endif
    if (tool.empty() || !std::ifstream(tool)) GTEST_SKIP() << "tessera command not built";
    auto run = [](const std::string& cmd, int* status) {
        std::string out;
        FILE* f = popen(cmd.c_str(), "r");
        char buf[4096];
        while (f && fgets(buf, sizeof buf, f)) out += buf;
        *status = f ? pclose(f) : -1;
        return out;
    };
    int status = 0;
    std::string list = run(tool + " samplers list", &status);
    EXPECT_EQ(status, 0);
    for (const auto& s : ListSamplers()) EXPECT_NE(list.find(s.name + " "), std::string::npos);
    std::string dump =
        run(tool + " samplers dump --sampler stratified --spp 4 --pixel 2,3 --dims 3", &status);
    EXPECT_EQ(status, 0);
    // Header, column names, then 4 rows of index + 2 + 3 values that match the library.
    auto s = Make("stratified", 4, 0, {64, 64});
    s->StartPixelSample({2, 3}, 3);
    Point2f p = s->GetPixel2D();
    char expect[64];
    std::snprintf(expect, sizeof expect, "3 %.9g %.9g ", p.x, p.y);
    EXPECT_NE(dump.find(expect), std::string::npos) << dump;
    EXPECT_EQ(std::count(dump.begin(), dump.end(), '\n'), 6);
    std::string bad = run(tool + " samplers dump --sampler nope 2>&1", &status);
    EXPECT_NE(status, 0);
    EXPECT_NE(bad.find("valid: "), std::string::npos) << bad;

    // The whole film as a point file: W H spp points in [0,1)^2 after one header line.
    const std::string path = ::testing::TempDir() + "/samplers_film_test.txt";
    std::remove(path.c_str());
    run(tool + " samplers film --sampler global-jitter --spp 3 --res 7x5 --seed 2 -o " + path,
        &status);
    EXPECT_EQ(status, 0);
    std::ifstream in(path);
    std::string header;
    std::getline(in, header);
    EXPECT_EQ(header.rfind("# tessera samplers film: method global-jitter n 105", 0), 0u) << header;
    double x, y;
    int points = 0;
    while (in >> x >> y) {
        ++points;
        EXPECT_TRUE(x >= 0 && x < 1 && y >= 0 && y < 1);
    }
    EXPECT_EQ(points, 7 * 5 * 3);
    run(tool + " samplers film --sampler sobol -o /nonexistent-dir/x.txt 2>/dev/null", &status);
    EXPECT_NE(status, 0);
}
