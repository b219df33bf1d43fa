// Statistical regression test against stored reference images, after Mitsuba's render tests
// (src/render/tests/test_renders.py): each pixel and channel of a fresh render is compared with
// the reference by Welch's t-test, and the render fails if any p-value is below the
// Sidak-corrected level 1 - (1 - alpha)^(1/N) for N comparisons. As there, the variances come
// from the reference (a few test seeds cannot estimate the variance of rare events): the
// per-sample variance sigma^2 of the `independent` reference scales to sigma^2 / (spp * seeds)
// for each side (conservative for the stratified samplers), with a floor of 0.2% of the pixel
// value as standard error. The comparison is made on the means of 2 x 2 pixel blocks: four
// times the samples per comparison bring the heavy-tailed pixel estimates of path tracing
// (glossy paths, light close to walls) nearer the normal distribution the t-test assumes, and
// the reference's variance estimate of a block rests on four pixels. A second, aggregate z-test
// over all blocks catches small global shifts, and a render with 5% more light must fail: the
// test can fail.
//
// References (tests/renderer/references/*.exr: R, G, B = mean, varR, varG, varB = variance of
// that mean; metadata tessera:seeds) are made by
//     build/tests/renderer/renderer_test --gtest_also_run_disabled_tests
//         --gtest_filter='RenderRegression.DISABLED_GenerateReferences'
// (32 seeds x 256 spp of the `independent` sampler; about a minute).
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "test_scenes.h"
#include "tessera/renderer/gltf_loader.h"

namespace tessera::renderer {
namespace {

constexpr int kWidth = 24, kHeight = 24;
constexpr int kBlock = 2;  // comparisons are made on kBlock x kBlock pixel means

struct Case {
    std::string name, integrator;
};
const std::vector<Case>& Cases() {
    static const std::vector<Case> cases = {
        {"room-path", "path"}, {"room-direct", "direct"}, {"room-ao", "ao"}, {"room-igi", "igi"}};
    return cases;
}

RenderOptions OptionsFor(const Case& c) {
    RenderOptions o;
    o.integrator = c.integrator;
    // Five bounces: Russian roulette (from the third) and every path vertex type are tested.
    o.integratorOptions.maxDepth = 5;
    o.integratorOptions.igiPaths = 16;
    o.integratorOptions.igiSets = 8;
    return o;
}

Scene LoadRoom(float lightScale = 1.0f) {
    Scene scene;
    std::vector<std::string> warnings;
    std::string error;
    EXPECT_TRUE(LoadGltf(std::string(TESSERA_RENDERER_TEST_DATA) + "/room.gltf", &scene,
                         &warnings, &error))
        << error;
    for (Material& m : scene.materials) m.emissiveStrength *= lightScale;
    for (PunctualLight& l : scene.lights) l.intensity *= lightScale;
    return scene;
}

// Per-pixel mean and variance of the mean over `seeds` renders.
struct Moments {
    std::vector<double> mean, varOfMean;  // kWidth * kHeight * 3
    int seeds = 0, spp = 0;
};

Moments Measure(const Scene& scene, const Case& c, const std::string& sampler, int spp,
                int seeds, uint64_t firstSeed) {
    const size_t n = size_t(kWidth) * kHeight * 3;
    std::vector<double> sum(n, 0.0), sum2(n, 0.0);
    for (int s = 0; s < seeds; ++s) {
        RenderOptions o = OptionsFor(c);
        o.integratorOptions.seed = firstSeed + s;
        testing::Image image = testing::RenderImage(scene, o, sampler, spp, kWidth, kHeight,
                                                    firstSeed + s, Filter::Kind::Box);
        EXPECT_EQ(image.pixels.size(), size_t(kWidth) * kHeight);
        if (image.pixels.size() != size_t(kWidth) * kHeight) break;
        for (size_t i = 0; i < image.pixels.size(); ++i)
            for (int k = 0; k < 3; ++k) {
                double v = image.pixels[i][k];
                sum[3 * i + k] += v;
                sum2[3 * i + k] += v * v;
            }
    }
    Moments m;
    m.seeds = seeds;
    m.spp = spp;
    m.mean.resize(n);
    m.varOfMean.resize(n);
    for (size_t i = 0; i < n; ++i) {
        m.mean[i] = sum[i] / seeds;
        double var = std::max(0.0, (sum2[i] - seeds * m.mean[i] * m.mean[i]) / (seeds - 1));
        m.varOfMean[i] = var / seeds;
    }
    return m;
}

// Means of kBlock x kBlock pixel blocks, and their variances (pixels are independent: each
// sample of the box filter lands in one pixel, and pixels draw unrelated sampler values).
Moments Blocks(const Moments& m) {
    const int bw = kWidth / kBlock, bh = kHeight / kBlock;
    const double k2 = double(kBlock) * kBlock;
    Moments b;
    b.seeds = m.seeds;
    b.spp = m.spp * kBlock * kBlock;  // samples behind one block mean, per seed
    b.mean.assign(size_t(bw) * bh * 3, 0.0);
    b.varOfMean.assign(b.mean.size(), 0.0);
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x)
            for (int k = 0; k < 3; ++k) {
                size_t src = 3 * (size_t(y) * kWidth + x) + k;
                size_t dst = 3 * (size_t(y / kBlock) * bw + x / kBlock) + k;
                b.mean[dst] += m.mean[src] / k2;
                b.varOfMean[dst] += m.varOfMean[src] / (k2 * k2);
            }
    return b;
}

std::string ReferencePath(const std::string& name) {
    return std::string(TESSERA_RENDERER_REFERENCES) + "/" + name + ".exr";
}

bool ReadReference(const std::string& path, Moments* m, std::string* error) {
    auto in = OIIO::ImageInput::open(path);
    if (!in) {
        *error = path + ": " + OIIO::geterror();
        return false;
    }
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.width != kWidth || spec.height != kHeight || spec.nchannels != 6) {
        *error = path + ": expected " + std::to_string(kWidth) + "x" + std::to_string(kHeight) +
                 " with 6 channels";
        return false;
    }
    // EXR keeps channels sorted by name: look them up rather than trusting their order.
    int index[6];
    const char* names[6] = {"R", "G", "B", "varR", "varG", "varB"};
    for (int k = 0; k < 6; ++k) {
        index[k] = spec.channelindex(names[k]);
        if (index[k] < 0) {
            *error = path + ": no channel " + names[k];
            return false;
        }
    }
    std::vector<float> px(size_t(kWidth) * kHeight * 6);
    if (!in->read_image(0, 0, 0, 6, OIIO::TypeDesc::FLOAT, px.data())) {
        *error = path + ": " + in->geterror();
        return false;
    }
    m->seeds = spec.get_int_attribute("tessera:seeds", 0);
    m->spp = spec.get_int_attribute("tessera:spp", 0);
    m->mean.resize(size_t(kWidth) * kHeight * 3);
    m->varOfMean.resize(m->mean.size());
    for (size_t i = 0; i < size_t(kWidth) * kHeight; ++i)
        for (int k = 0; k < 3; ++k) {
            m->mean[3 * i + k] = px[6 * i + index[k]];
            m->varOfMean[3 * i + k] = px[6 * i + index[3 + k]];
        }
    if (m->seeds < 2 || m->spp < 1) {
        *error = path + ": missing tessera:seeds / tessera:spp";
        return false;
    }
    return true;
}

// Regularised incomplete beta function I_x(a, b) by Lentz's continued fraction.
double IncompleteBeta(double a, double b, double x) {
    if (x <= 0.0) return 0.0;
    if (x >= 1.0) return 1.0;
    if (x > (a + 1.0) / (a + b + 2.0)) return 1.0 - IncompleteBeta(b, a, 1.0 - x);
    double lnFront = std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) +
                     b * std::log(1.0 - x);
    const double tiny = 1e-300;
    double f = 1.0, c = 1.0, d = 0.0;
    for (int i = 0; i <= 400; ++i) {
        int m = i / 2;
        double num;
        if (i == 0)
            num = 1.0;
        else if (i % 2 == 0)
            num = (m * (b - m) * x) / ((a + 2.0 * m - 1.0) * (a + 2.0 * m));
        else
            num = -((a + m) * (a + b + m) * x) / ((a + 2.0 * m) * (a + 2.0 * m + 1.0));
        d = 1.0 + num * d;
        if (std::abs(d) < tiny) d = tiny;
        d = 1.0 / d;
        c = 1.0 + num / c;
        if (std::abs(c) < tiny) c = tiny;
        double cd = c * d;
        f *= cd;
        if (std::abs(1.0 - cd) < 1e-12) break;
    }
    return std::exp(lnFront) * (f - 1.0) / a;
}

// Two-sided p-value of Student's t with `dof` degrees of freedom.
double StudentTwoSidedP(double t, double dof) {
    return IncompleteBeta(0.5 * dof, 0.5, dof / (dof + t * t));
}

struct Verdict {
    double minP = 1.0, threshold = 0.0, z = 0.0;
    int worstBlock = -1;
    bool Pass() const { return minP >= threshold && std::abs(z) < 5.0; }
};

// The reference's variance of each block replaced by the largest in its 3 x 3 neighbourhood of
// blocks. A variance estimated from a few dozen seeds is most often too low exactly where
// pixels are heavy-tailed (rare bright paths that few seeds caught); such regions are
// spatially coherent, so the neighbours' estimates guard against it.
Moments NeighbourhoodMaxVariance(const Moments& m, int width, int height) {
    Moments out = m;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            for (int k = 0; k < 3; ++k) {
                double v = 0.0;
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dx = -1; dx <= 1; ++dx) {
                        int xx = x + dx, yy = y + dy;
                        if (xx < 0 || yy < 0 || xx >= width || yy >= height) continue;
                        v = std::max(v, m.varOfMean[3 * (size_t(yy) * width + xx) + k]);
                    }
                out.varOfMean[3 * (size_t(y) * width + x) + k] = v;
            }
    return out;
}

Verdict WelchTest(const Moments& test, const Moments& ref, double alpha = 0.01) {
    Verdict v;
    size_t n = test.mean.size();
    v.threshold = 1.0 - std::pow(1.0 - alpha, 1.0 / double(n));
    double refSamples = double(ref.spp) * ref.seeds, testSamples = double(test.spp) * test.seeds;
    double diffSum = 0.0, varSum = 0.0;
    for (size_t i = 0; i < n; ++i) {
        double sigma2 = ref.varOfMean[i] * refSamples;  // per-sample variance
        double floor = 0.002 * std::abs(ref.mean[i]) + 1e-6;
        double vr = sigma2 / refSamples + floor * floor;
        double vt = sigma2 / testSamples + floor * floor;
        double diff = test.mean[i] - ref.mean[i];
        double t = diff / std::sqrt(vr + vt);
        double p = StudentTwoSidedP(t, ref.seeds - 1);
        diffSum += diff;
        varSum += vr + vt;
        if (p < v.minP) {
            v.minP = p;
            v.worstBlock = static_cast<int>(i / 3);
        }
    }
    v.z = diffSum / std::sqrt(varSum);
    return v;
}

TEST(RenderRegression, StudentTMatchesKnownValues) {
    // t = 2.776 with 4 dof is the two-sided 5% point; t = 0 gives p = 1.
    EXPECT_NEAR(StudentTwoSidedP(2.776445, 4.0), 0.05, 1e-4);
    EXPECT_NEAR(StudentTwoSidedP(1.959964, 1e6), 0.05, 1e-4);
    EXPECT_NEAR(StudentTwoSidedP(0.0, 7.0), 1.0, 1e-12);
}

TEST(RenderRegression, MatchesStoredReferences) {
    Scene scene = LoadRoom();
    Scene brighter = LoadRoom(1.05f);
    for (const Case& c : Cases()) {
        Moments ref;
        std::string error;
        ASSERT_TRUE(ReadReference(ReferencePath(c.name), &ref, &error)) << error;
        // TESSERA_TEST_SAMPLER=NAME runs the comparison with another sampler, and
        // TESSERA_TEST_FIRST_SEED=N with other seeds: a well-calibrated test fails for about
        // 1% of seed choices (checked for every sampler over ten choices: none failed).
        const char* env = std::getenv("TESSERA_TEST_SAMPLER");
        const char* firstSeed = std::getenv("TESSERA_TEST_FIRST_SEED");
        // Path tracing's light paths are the most heavy-tailed: more samples per seed.
        const int spp = c.integrator == "path" ? 64 : 16;
        Moments test = Measure(scene, c, env ? env : samplers::DefaultSamplerName(), spp, 16,
                               firstSeed ? std::strtoull(firstSeed, nullptr, 10) : 5000);
        const Moments refBlocks =
            NeighbourhoodMaxVariance(Blocks(ref), kWidth / kBlock, kHeight / kBlock);
        Verdict v = WelchTest(Blocks(test), refBlocks);
        const int bw = kWidth / kBlock;
        EXPECT_TRUE(v.Pass()) << c.name << ": aggregate z " << v.z << ", min p " << v.minP
                              << " (threshold " << v.threshold << ")" << " at the block of pixel ("
                              << kBlock * (v.worstBlock % bw) << ", "
                              << kBlock * (v.worstBlock / bw) << ")";
        if (c.integrator == "ao") continue;  // ao ignores the lights
        Moments wrong = Measure(brighter, c, samplers::DefaultSamplerName(), spp, 16, 5000);
        EXPECT_FALSE(WelchTest(Blocks(wrong), refBlocks).Pass())
            << c.name << ": 5% more light not detected";
    }
}

TEST(RenderRegression, DISABLED_GenerateReferences) {
    Scene scene = LoadRoom();
    std::filesystem::create_directories(TESSERA_RENDERER_REFERENCES);
    const int seeds = 32;
    for (const Case& c : Cases()) {
        Moments m = Measure(scene, c, "independent", 256, seeds, 1);
        std::vector<float> px(size_t(kWidth) * kHeight * 6);
        for (size_t i = 0; i < size_t(kWidth) * kHeight; ++i)
            for (int k = 0; k < 3; ++k) {
                px[6 * i + k] = float(m.mean[3 * i + k]);
                px[6 * i + 3 + k] = float(m.varOfMean[3 * i + k]);
            }
        std::string path = ReferencePath(c.name);
        auto out = OIIO::ImageOutput::create(path);
        ASSERT_TRUE(out) << OIIO::geterror();
        OIIO::ImageSpec spec(kWidth, kHeight, 6, OIIO::TypeDesc::FLOAT);
        spec.channelnames = {"R", "G", "B", "varR", "varG", "varB"};
        spec.attribute("tessera:seeds", seeds);
        spec.attribute("tessera:spp", 256);
        spec.attribute("tessera:command",
                       "renderer_test --gtest_also_run_disabled_tests "
                       "--gtest_filter=RenderRegression.DISABLED_GenerateReferences");
        spec.attribute("compression", "zip");
        ASSERT_TRUE(out->open(path, spec)) << out->geterror();
        ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, px.data())) << out->geterror();
        out->close();
    }
}

}  // namespace
}  // namespace tessera::renderer
