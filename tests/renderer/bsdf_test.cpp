// The BSDF: energy never exceeds the input (white-furnace-style albedo check), sampling agrees
// with evaluation, reciprocity, and the matte case the Cornell box asks for.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "tessera/renderer/bsdf.h"
#include "tessera/renderer/sampling.h"

namespace tessera::renderer {
namespace {

glm::vec3 Direction(float cosTheta, float phi) {
    float s = std::sqrt(std::max(0.0f, 1.0f - cosTheta * cosTheta));
    return {s * std::cos(phi), s * std::sin(phi), cosTheta};
}

struct Estimate {
    glm::dvec3 mean{0.0}, stdError{0.0};
};

// Directional albedo of wo: E[f cos / pdf] with the BSDF's own sampling.
Estimate AlbedoBySampling(const Bsdf& bsdf, const glm::vec3& wo, int n, uint64_t seed) {
    Pcg32 rng(seed);
    glm::dvec3 sum(0.0), sum2(0.0);
    for (int i = 0; i < n; ++i) {
        float uLobe = rng.NextFloat();
        glm::vec2 u = rng.Next2D();
        BsdfSample s;
        glm::dvec3 w(0.0);
        if (bsdf.Sample(wo, uLobe, u, &s)) {
            EXPECT_GT(s.pdf, 0.0f);
            w = glm::dvec3(s.f) * double(std::abs(s.wi.z)) / double(s.pdf);
        }
        sum += w;
        sum2 += w * w;
    }
    Estimate e;
    e.mean = sum / double(n);
    glm::dvec3 var = sum2 / double(n) - e.mean * e.mean;
    e.stdError = glm::sqrt(glm::max(var, glm::dvec3(0.0)) / double(n));
    return e;
}

// The same integral with cosine-weighted directions (independent of the BSDF's sampling).
Estimate AlbedoByCosineSampling(const Bsdf& bsdf, const glm::vec3& wo, int n, uint64_t seed) {
    Pcg32 rng(seed);
    glm::dvec3 sum(0.0), sum2(0.0);
    for (int i = 0; i < n; ++i) {
        glm::vec3 wi = SampleCosineHemisphere(rng.Next2D());
        glm::dvec3 w(0.0);
        if (wi.z > 0.0f) w = glm::dvec3(bsdf.Eval(wo, wi)) * double(kPi);
        sum += w;
        sum2 += w * w;
    }
    Estimate e;
    e.mean = sum / double(n);
    glm::dvec3 var = sum2 / double(n) - e.mean * e.mean;
    e.stdError = glm::sqrt(glm::max(var, glm::dvec3(0.0)) / double(n));
    return e;
}

struct MaterialCase {
    glm::vec3 base;
    float metallic, roughness, specular, ior;
};

std::vector<MaterialCase> Cases() {
    std::vector<MaterialCase> cases;
    for (float metallic : {0.0f, 0.5f, 1.0f})
        for (float roughness : {0.0f, 0.1f, 0.3f, 0.6f, 1.0f})
            for (float specular : {0.0f, 1.0f})
                for (float ior : {1.0f, 1.5f, 4.0f})
                    cases.push_back({glm::vec3(1.0f), metallic, roughness, specular, ior});
    return cases;
}

TEST(Bsdf, WhiteFurnaceAlbedoNeverExceedsOne) {
    // Albedo-1 materials of every kind, viewed from grazing to normal incidence: the reflected
    // energy is at most the incident energy.
    for (const MaterialCase& m : Cases()) {
        Bsdf bsdf(m.base, m.metallic, m.roughness, m.specular, glm::vec3(1.0f), m.ior);
        for (float cosO : {0.02f, 0.2f, 0.5f, 0.8f, 1.0f}) {
            glm::vec3 wo = Direction(cosO, 0.3f);
            Estimate e = AlbedoBySampling(bsdf, wo, 16000, 7);
            for (int c = 0; c < 3; ++c) {
                EXPECT_LE(e.mean[c], 1.0 + 4.0 * e.stdError[c] + 3e-3)
                    << "metallic " << m.metallic << " roughness " << m.roughness
                    << " specular " << m.specular << " ior " << m.ior << " cos " << cosO;
            }
        }
    }
}

TEST(Bsdf, WhiteLambertAlbedoIsExactlyOne) {
    // The upper bound above passes a BSDF that returns 0; where the albedo is known it must
    // be met. A white Lambertian (no specular: specular 0) reflects everything at every angle,
    // and each sample's weight f cos / pdf is 1 by itself.
    for (float roughness : {0.0f, 0.5f, 1.0f}) {
        Bsdf bsdf(glm::vec3(1.0f), 0.0f, roughness, 0.0f);
        ASSERT_FALSE(bsdf.HasSpecular());
        for (float cosO : {0.02f, 0.3f, 1.0f}) {
            Estimate e = AlbedoBySampling(bsdf, Direction(cosO, 0.7f), 4000, 3);
            Estimate c = AlbedoByCosineSampling(bsdf, Direction(cosO, 0.7f), 4000, 4);
            for (int k = 0; k < 3; ++k) {
                EXPECT_NEAR(e.mean[k], 1.0, 1e-4) << "cos " << cosO;
                EXPECT_NEAR(c.mean[k], 1.0, 1e-4) << "cos " << cosO;
            }
        }
    }
}

TEST(Bsdf, PerfectMirrorReflectsEverythingIntoTheMirrorDirection) {
    // A white metal at roughness 0 (GGX alpha 1e-3): Fresnel 1, masking ~1, so the albedo is
    // 1 - O(alpha^2 tan^2), and sampled directions are the mirror image of wo (all but GGX's
    // long tail: P(tan theta_h > t) = alpha^2 / (alpha^2 + t^2), 0.4% beyond 0.015).
    Bsdf bsdf(glm::vec3(1.0f), 1.0f, 0.0f);
    for (float cosO : {0.1f, 0.5f, 0.9f, 1.0f}) {
        glm::vec3 wo = Direction(cosO, 1.3f);
        Estimate e = AlbedoBySampling(bsdf, wo, 4000, 5);
        EXPECT_NEAR(e.mean.r, 1.0, 2e-3) << "cos " << cosO;
        Pcg32 rng(6);
        int mirrored = 0;
        for (int i = 0; i < 200; ++i) {
            BsdfSample s;
            ASSERT_TRUE(bsdf.Sample(wo, rng.NextFloat(), rng.Next2D(), &s));
            mirrored += glm::length(s.wi - glm::vec3(-wo.x, -wo.y, wo.z)) < 0.01f;
        }
        EXPECT_GE(mirrored, 190) << "cos " << cosO;
    }
}

// Directional albedo of a metal (f0 = base colour, f90 = 1) by deterministic quadrature over
// the microfacet normal h in spherical coordinates, from D and Lambda only (no sampling code):
// E = integral of F(wo.h) D(h) G2(wo, wi) (wo.h) / wo.z dh over wo.h > 0, wi.z > 0. The polar
// angle is substituted t = tan(theta) / (alpha + tan(theta)) so that the peak of D is
// resolved at any roughness.
glm::dvec3 MetalAlbedoByQuadrature(const glm::vec3& base, float roughness, const glm::vec3& wo) {
    const double alpha = std::max(double(roughness) * roughness, 1e-3);
    const int nt = 600, np = 240;
    glm::dvec3 sum(0.0);
    for (int i = 0; i < nt; ++i) {
        const double t = (i + 0.5) / nt;
        const double tanT = alpha * t / (1.0 - t), dTanDt = alpha / ((1.0 - t) * (1.0 - t));
        const double theta = std::atan(tanT), dTheta = dTanDt / (1.0 + tanT * tanT) / nt;
        for (int j = 0; j < np; ++j) {
            const double phi = 2.0 * M_PI * (j + 0.5) / np;
            glm::vec3 h(float(std::sin(theta) * std::cos(phi)), float(std::sin(theta) * std::sin(phi)),
                        float(std::cos(theta)));
            const double c = glm::dot(wo, h);
            if (c <= 0.0) continue;
            glm::vec3 wi = 2.0f * float(c) * h - wo;
            if (wi.z <= 0.0f) continue;
            const double g2 = 1.0 / (1.0 + ggx::Lambda(wo, float(alpha)) + ggx::Lambda(wi, float(alpha)));
            const double f5 = std::pow(1.0 - c, 5.0);
            const double w = ggx::D(h, float(alpha)) * g2 * c / wo.z * std::sin(theta) * dTheta *
                             (2.0 * M_PI / np);
            sum += w * (glm::dvec3(base) * (1.0 - f5) + f5);
        }
    }
    return sum;
}

TEST(Bsdf, MetalAlbedoMatchesQuadratureAndTheTabulatedGgxAlbedo) {
    // Exact where known: a metal reflects E(mu) = f0 A(mu) + B(mu). The BSDF's own sampling
    // (visible normals) and cosine sampling of Eval must both meet the quadrature within their
    // noise; the start-up table (a 32 x 32 midpoint rule in visible-normal space) must meet it
    // within its quadrature error, which is largest near normal incidence at low roughness
    // (0.009 at mu = 1, roughness 10/31: the rule samples sqrt(1 - r^2) at 32 radii): 0.012.
    const glm::vec3 base(0.9f, 0.6f, 0.3f);
    for (int k : {10, 20, 31}) {
        const float roughness = k / 31.0f;
        Bsdf bsdf(base, 1.0f, roughness);
        for (int j : {8, 18, 31}) {  // table nodes: mu = (j/31)^2
            const float mu = (j / 31.0f) * (j / 31.0f);
            const glm::vec3 wo = Direction(mu, 0.4f);
            const glm::dvec3 exact = MetalAlbedoByQuadrature(base, roughness, wo);
            const glm::vec2 t = ggx::AlbedoTerms(mu, roughness);
            Estimate a = AlbedoBySampling(bsdf, wo, 20000, 7);
            Estimate b = AlbedoByCosineSampling(bsdf, wo, 40000, 8);
            for (int c = 0; c < 3; ++c) {
                EXPECT_NEAR(a.mean[c], exact[c], 4.0 * a.stdError[c] + 1e-3)
                    << "roughness " << roughness << " mu " << mu << " channel " << c;
                if (roughness >= 0.6f) {  // cosine sampling resolves only broad lobes
                    EXPECT_NEAR(b.mean[c], exact[c], 4.0 * b.stdError[c] + 1e-3)
                        << "cosine-sampled, roughness " << roughness << " mu " << mu;
                }
                EXPECT_NEAR(base[c] * t.x + t.y, exact[c], 0.012)
                    << "table, roughness " << roughness << " mu " << mu << " channel " << c;
            }
        }
    }
    // A white metal's albedo falls with roughness (single scattering loses energy), from ~1.
    EXPECT_GT(ggx::AlbedoTerms(0.5f, 0.0f).x + ggx::AlbedoTerms(0.5f, 0.0f).y, 0.99f);
    EXPECT_LT(ggx::AlbedoTerms(0.5f, 1.0f).x + ggx::AlbedoTerms(0.5f, 1.0f).y, 0.95f);
}

TEST(Bsdf, DielectricOnWhiteDiffuseConservesEnergyExactly) {
    // A white base under a dielectric coat loses nothing (single scattering in the coat plus
    // the diffuse energy left over): albedo 1 within noise and table error, at every angle.
    for (float roughness : {0.3f, 0.6f, 1.0f}) {
        Bsdf bsdf(glm::vec3(1.0f), 0.0f, roughness, 1.0f, glm::vec3(1.0f), 1.5f);
        for (float cosO : {0.1f, 0.5f, 1.0f}) {
            Estimate e = AlbedoBySampling(bsdf, Direction(cosO, 1.0f), 40000, 11);
            EXPECT_NEAR(e.mean.g, 1.0, 4.0 * e.stdError.g + 5e-3)
                << "roughness " << roughness << " cos " << cosO;
        }
    }
}

TEST(Bsdf, SamplingAgreesWithEvaluation) {
    // Two independent estimators of the same integral agree: the sampled pdf and the value
    // returned by Sample() match Eval() and Pdf().
    for (const MaterialCase& m : Cases()) {
        if (m.roughness < 0.3f) continue;  // cosine sampling cannot resolve sharp lobes
        Bsdf bsdf(glm::vec3(0.9f, 0.6f, 0.3f), m.metallic, m.roughness, m.specular,
                  glm::vec3(1.0f), m.ior);
        for (float cosO : {0.3f, 0.9f}) {
            glm::vec3 wo = Direction(cosO, 2.0f);
            Estimate a = AlbedoBySampling(bsdf, wo, 30000, 3);
            Estimate b = AlbedoByCosineSampling(bsdf, wo, 30000, 5);
            for (int c = 0; c < 3; ++c) {
                double tol = 5.0 * std::sqrt(a.stdError[c] * a.stdError[c] +
                                             b.stdError[c] * b.stdError[c]) + 1e-3;
                EXPECT_NEAR(a.mean[c], b.mean[c], tol)
                    << "metallic " << m.metallic << " roughness " << m.roughness
                    << " specular " << m.specular << " ior " << m.ior;
            }
        }
    }
}

TEST(Bsdf, PdfIntegratesToAtMostOne) {
    for (float roughness : {0.3f, 0.7f, 1.0f}) {
        Bsdf bsdf(glm::vec3(0.5f), 0.3f, roughness, 1.0f, glm::vec3(1.0f), 1.5f);
        glm::vec3 wo = Direction(0.6f, 0.0f);
        Pcg32 rng(1);
        double sum = 0.0;
        const int n = 200000;
        for (int i = 0; i < n; ++i) {
            glm::vec3 wi = SampleUniformSphere(rng.Next2D());
            sum += bsdf.Pdf(wo, wi) / UniformSpherePdf();
        }
        double integral = sum / n;
        EXPECT_LE(integral, 1.02) << roughness;
        EXPECT_GE(integral, 0.9) << roughness;  // a little spec mass may fall below horizon
    }
}

TEST(Bsdf, Reciprocal) {
    Pcg32 rng(9);
    for (const MaterialCase& m : Cases()) {
        if (m.roughness < 0.1f) continue;
        Bsdf bsdf(glm::vec3(0.8f, 0.5f, 0.2f), m.metallic, m.roughness, m.specular,
                  glm::vec3(1.0f), m.ior);
        for (int i = 0; i < 50; ++i) {
            glm::vec3 a = SampleCosineHemisphere(rng.Next2D());
            glm::vec3 b = SampleCosineHemisphere(rng.Next2D());
            if (a.z < 1e-3f || b.z < 1e-3f) continue;
            glm::vec3 fab = bsdf.Eval(a, b), fba = bsdf.Eval(b, a);
            for (int c = 0; c < 3; ++c)
                EXPECT_NEAR(fab[c], fba[c], 1e-4f * std::max(1.0f, fab[c]));
        }
    }
}

TEST(Bsdf, SpecularZeroOrIorOneIsLambertian) {
    // What the Cornell box asks for: KHR_materials_specular 0 or KHR_materials_ior 1 on a
    // dielectric leaves exactly base/pi.
    glm::vec3 base(0.725f, 0.71f, 0.68f);
    for (auto [specular, ior] : {std::pair{0.0f, 1.5f}, std::pair{1.0f, 1.0f}, std::pair{0.0f, 1.0f}}) {
        Bsdf bsdf(base, 0.0f, 0.9f, specular, glm::vec3(1.0f), ior);
        EXPECT_FALSE(bsdf.HasSpecular());
        Pcg32 rng(4);
        for (int i = 0; i < 100; ++i) {
            glm::vec3 wo = SampleCosineHemisphere(rng.Next2D());
            glm::vec3 wi = SampleCosineHemisphere(rng.Next2D());
            if (wo.z <= 0.0f || wi.z <= 0.0f) continue;
            glm::vec3 f = bsdf.Eval(wo, wi);
            for (int c = 0; c < 3; ++c) EXPECT_FLOAT_EQ(f[c], base[c] * kInvPi);
            EXPECT_FLOAT_EQ(bsdf.Pdf(wo, wi), wi.z * kInvPi);
        }
    }
    // Default glTF dielectric (specular 1, ior 1.5) does have a specular lobe.
    EXPECT_TRUE(Bsdf(base, 0.0f, 0.9f, 1.0f, glm::vec3(1.0f), 1.5f).HasSpecular());
}

// ChoosesLobe() false promises that Sample ignores uLobe (the integrators then skip that
// sampler dimension): the same sample, bit for bit, whatever uLobe is. Where it is true,
// some uLobe must change the sample, or the promise is too weak to be useful.
TEST(Bsdf, SamplesIgnoreTheLobeValueExactlyWhenNoLobeIsChosen) {
    for (const MaterialCase& m : Cases()) {
        for (float transmission : {0.0f, 0.5f}) {
            Bsdf bsdf(glm::vec3(0.6f), m.metallic, m.roughness, m.specular, glm::vec3(1.0f),
                      m.ior, transmission, true);
            Pcg32 rng(11);
            bool differs = false;
            for (int i = 0; i < 200; ++i) {
                const float cosTheta = 0.05f + 0.9f * rng.NextFloat();
                const glm::vec3 wo = Direction(cosTheta, 6.28f * rng.NextFloat());
                const glm::vec2 u = rng.Next2D();
                BsdfSample a, b;
                const bool okA = bsdf.Sample(wo, 0.02f, u, &a);
                const bool okB = bsdf.Sample(wo, 0.97f, u, &b);
                const bool same = okA == okB && (!okA || (a.wi == b.wi && a.f == b.f &&
                                                          a.pdf == b.pdf && a.eta == b.eta));
                if (!bsdf.ChoosesLobe()) ASSERT_TRUE(same) << "metallic " << m.metallic
                                                           << " roughness " << m.roughness;
                differs = differs || !same;
            }
            if (bsdf.ChoosesLobe()) EXPECT_TRUE(differs) << "metallic " << m.metallic;
        }
    }
}

TEST(Bsdf, SmoothWhiteMetalReflectsAlmostEverything) {
    Bsdf bsdf(glm::vec3(1.0f), 1.0f, 0.05f);
    Estimate e = AlbedoBySampling(bsdf, Direction(0.7f, 0.0f), 20000, 2);
    EXPECT_GT(e.mean.r, 0.97);
    EXPECT_LE(e.mean.r, 1.0 + 4.0 * e.stdError.r + 1e-3);
}

TEST(Bsdf, TwoSidedFromBelow) {
    Bsdf bsdf(glm::vec3(0.5f), 0.0f, 0.5f);
    glm::vec3 wo(0.3f, 0.1f, 0.9f), wi(-0.2f, 0.4f, 0.8f);
    wo = glm::normalize(wo);
    wi = glm::normalize(wi);
    glm::vec3 above = bsdf.Eval(wo, wi);
    glm::vec3 below = bsdf.Eval({wo.x, wo.y, -wo.z}, {wi.x, wi.y, -wi.z});
    EXPECT_EQ(above, below);
    EXPECT_EQ(bsdf.Eval(wo, {wi.x, wi.y, -wi.z}), glm::vec3(0.0f));  // no transmission
}

}  // namespace
}  // namespace tessera::renderer
