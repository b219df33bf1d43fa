// The glTF material features beyond metallic-roughness, through the BSDF and whole renders:
// transmission (rough dielectric and thin-walled: reciprocity, furnace, sampling against
// evaluation), alpha MASK and BLEND in camera and shadow rays (stochastic transparency,
// deterministic), KHR_materials_unlit, and Russian roulette (--rr-depth) off against on.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "test_scenes.h"
#include "tessera/renderer/bsdf.h"
#include "tessera/renderer/sampling.h"

namespace tessera::renderer {
namespace {

using testing::AddMaterial;
using testing::AddQuad;
using testing::Image;
using testing::LookDownZ;
using testing::Matte;
using testing::RenderImage;

glm::vec3 RandomDirection(Pcg32& rng) {
    glm::vec2 u = rng.Next2D();
    float z = 1.0f - 2.0f * u.x, r = std::sqrt(std::max(0.0f, 1.0f - z * z));
    return {r * std::cos(2.0f * kPi * u.y), r * std::sin(2.0f * kPi * u.y), z};
}

Bsdf Glass(float roughness, bool thin, float ior = 1.5f, glm::vec3 tint = glm::vec3(1.0f)) {
    return Bsdf(tint, 0.0f, roughness, 1.0f, glm::vec3(1.0f), ior, 1.0f, thin);
}

// ---- the BSDF ---------------------------------------------------------------------------

TEST(Transmission, FresnelDielectricLimits) {
    EXPECT_NEAR(ggx::FresnelDielectric(1.0f, 1.5f), 0.04f, 1e-6f);  // ((n-1)/(n+1))^2
    EXPECT_NEAR(ggx::FresnelDielectric(-1.0f, 1.5f), 0.04f, 1e-6f);
    EXPECT_EQ(ggx::FresnelDielectric(-0.5f, 1.5f), 1.0f);  // beyond the critical angle inside
    EXPECT_NEAR(ggx::FresnelDielectric(0.7f, 1.0f), 0.0f, 1e-7f);
}

// Veach's reciprocity for refraction: f(wo, wi) / eta_o^2 = f(wi, wo) / eta_i^2, where the
// reverse is evaluated from the other side of the interface (the frame's z faces the ray).
TEST(Transmission, RefractionIsReciprocalWithTheEtaSquaredFactor) {
    const float ior = 1.5f;
    for (float roughness : {0.2f, 0.5f, 0.9f}) {
        Bsdf outside = Glass(roughness, false, ior);
        Bsdf inside = Glass(roughness, false, ior);
        inside.SetInside(true);
        Pcg32 rng(11);
        int compared = 0;
        for (int i = 0; i < 4000; ++i) {
            glm::vec3 wo = RandomDirection(rng), wi = RandomDirection(rng);
            if (wo.z < 0.0f) wo.z = -wo.z;
            if (wi.z > 0.0f) wi.z = -wi.z;
            glm::vec3 f = outside.Eval(wo, wi);
            glm::vec3 g = inside.Eval(-wi, -wo);  // inside's frame: z flipped
            if (f.g == 0.0f && g.g == 0.0f) continue;
            ++compared;
            ASSERT_NEAR(f.g * ior * ior, g.g, 2e-4f * std::max(g.g, 1.0f))
                << "roughness " << roughness << " wo " << wo.z << " wi " << wi.z;
            // The sampling densities exist both ways as well.
            ASSERT_GT(outside.Pdf(wo, wi), 0.0f);
            ASSERT_GT(inside.Pdf(-wi, -wo), 0.0f);
        }
        EXPECT_GT(compared, 500);
    }
}

struct Albedo {
    double mean = 0.0, stdError = 0.0;
};

// E[f |cos| / pdf] by the BSDF's own sampling, with refracted samples multiplied by eta^2:
// the albedo in importance units, which a lossless interface keeps at exactly 1.
Albedo SampledAlbedo(const Bsdf& bsdf, const glm::vec3& wo, int n, uint64_t seed,
                     double* transmitted = nullptr) {
    Pcg32 rng(seed);
    double sum = 0.0, sum2 = 0.0, t = 0.0;
    for (int i = 0; i < n; ++i) {
        float uLobe = rng.NextFloat();
        glm::vec2 u = rng.Next2D();
        BsdfSample s;
        double w = 0.0;
        if (bsdf.Sample(wo, uLobe, u, &s))
            w = double(s.f.g) * std::abs(s.wi.z) / s.pdf * double(s.eta) * double(s.eta);
        if (s.wi.z * wo.z < 0.0f) t += w;
        sum += w;
        sum2 += w * w;
    }
    Albedo a;
    a.mean = sum / n;
    a.stdError = std::sqrt(std::max(0.0, sum2 / n - a.mean * a.mean) / n);
    if (transmitted) *transmitted = t / n;
    return a;
}

// The same integral with uniform directions on the sphere and Eval only (independent of the
// BSDF's sampling and pdf). Refracted directions get eta^2 as above.
Albedo UniformAlbedo(const Bsdf& bsdf, const glm::vec3& wo, float etaAcross, int n,
                     uint64_t seed) {
    Pcg32 rng(seed);
    double sum = 0.0, sum2 = 0.0;
    for (int i = 0; i < n; ++i) {
        glm::vec3 wi = RandomDirection(rng);
        double scale = wi.z * wo.z < 0.0f ? double(etaAcross) * etaAcross : 1.0;
        double w = double(bsdf.Eval(wo, wi).g) * std::abs(wi.z) * 4.0 * kPi * scale;
        sum += w;
        sum2 += w * w;
    }
    Albedo a;
    a.mean = sum / n;
    a.stdError = std::sqrt(std::max(0.0, sum2 / n - a.mean * a.mean) / n);
    return a;
}

// The furnace test of a single-scattering GGX interface: exactly 1 when smooth (Fresnel
// splits the energy between reflection and refraction, total internal reflection included),
// never above 1, and below 1 at high roughness by the energy of multiply scattered light,
// which tessera does not compensate (measured values are printed).
TEST(Transmission, FurnaceIsOneWhenSmoothAndNeverAboveOne) {
    for (bool thin : {false, true})
        for (bool fromInside : {false, true}) {
            if (thin && fromInside) continue;
            for (float roughness : {0.0f, 0.3f, 0.6f, 1.0f}) {
                Bsdf b = Glass(roughness, thin);
                if (fromInside) b.SetInside(true);
                for (float cosO : {0.95f, 0.6f, 0.2f}) {
                    glm::vec3 wo(std::sqrt(1.0f - cosO * cosO), 0.0f, cosO);
                    double t = 0.0;
                    Albedo a = SampledAlbedo(b, wo, 20000, 5, &t);
                    SCOPED_TRACE(::testing::Message() << (thin ? "thin" : "refracting")
                                 << (fromInside ? " from inside" : "") << " roughness "
                                 << roughness << " cos " << cosO);
                    EXPECT_LE(a.mean, 1.0 + 4.0 * a.stdError + 1e-3);
                    if (roughness == 0.0f) {
                        EXPECT_NEAR(a.mean, 1.0, 2e-3);
                    } else if (roughness <= 0.3f) {
                        EXPECT_GT(a.mean, 0.9);  // little loss at moderate roughness
                    } else {
                        EXPECT_GT(a.mean, 0.25);  // roughness 1: 0.3 to 0.8 (printed)
                    }
                    if (!fromInside || cosO > 0.8f) {
                        EXPECT_GT(t, 0.3);  // most light goes through at these angles
                    } else if (roughness == 0.0f) {
                        EXPECT_EQ(t, 0.0);  // cos 0.2 and 0.6 from inside: beyond critical
                    }
                    if (roughness >= 0.6f)
                        std::printf("furnace %s%s roughness %.1f, cos %.2f: albedo %.4f +- "
                                    "%.4f\n", thin ? "thin-walled" : "refracting",
                                    fromInside ? " from inside" : "", roughness, cosO, a.mean,
                                    a.stdError);
                }
            }
        }
}

TEST(Transmission, SamplingAgreesWithEvaluation) {
    // Rough enough that uniform sphere sampling sees the lobes.
    for (bool thin : {false, true})
        for (float roughness : {0.5f, 0.9f}) {
            for (bool fromInside : {false, true}) {
                Bsdf b = Glass(roughness, thin);
                if (fromInside) b.SetInside(true);
                float etaAcross = thin ? 1.0f : (fromInside ? 1.0f / 1.5f : 1.5f);
                glm::vec3 wo(0.6f, 0.0f, 0.8f);
                Albedo s = SampledAlbedo(b, wo, 40000, 21);
                Albedo u = UniformAlbedo(b, wo, etaAcross, 400000, 22);
                double tol = 4.0 * std::sqrt(s.stdError * s.stdError + u.stdError * u.stdError);
                EXPECT_NEAR(s.mean, u.mean, tol) << (thin ? "thin" : "refracting")
                                                 << " roughness " << roughness
                                                 << (fromInside ? " inside" : "");
            }
        }
}

TEST(Transmission, MixesWithTheOpaqueLayerByGltfWeights) {
    // transmission 0 is the opaque BSDF; the base colour tints transmitted light only.
    glm::vec3 base(0.2f, 0.5f, 0.9f);
    Bsdf opaque(base, 0.0f, 0.4f), none(base, 0.0f, 0.4f, 1.0f, glm::vec3(1.0f), 1.5f, 0.0f);
    glm::vec3 wo(0.3f, 0.1f, 0.95f), wi = glm::normalize(glm::vec3(-0.2f, 0.4f, 0.7f));
    EXPECT_EQ(opaque.Eval(wo, wi), none.Eval(wo, wi));
    EXPECT_FALSE(none.HasTransmission());
    Bsdf glass = Glass(0.4f, false, 1.5f, base);
    glm::vec3 below = glm::normalize(glm::vec3(-0.2f, 0.1f, -0.9f));
    glm::vec3 t = glass.Eval(wo, below);
    ASSERT_GT(t.b, 0.0f);
    EXPECT_NEAR(t.r / t.b, base.r / base.b, 1e-5f);
    glm::vec3 r = glass.Eval(wo, glm::vec3(-wo.x, -wo.y, wo.z));
    EXPECT_FLOAT_EQ(r.r, r.b);  // reflection is untinted
    // Fully metallic: no transmission at all (glTF: transmission is of the dielectric part).
    Bsdf metal(base, 1.0f, 0.4f, 1.0f, glm::vec3(1.0f), 1.5f, 1.0f, false);
    EXPECT_FALSE(metal.HasTransmission());
    EXPECT_EQ(metal.Eval(wo, below), glm::vec3(0.0f));
}

// ---- renders: alpha ------------------------------------------------------------------------

Material Unlit(const glm::vec3& color) {
    Material m = Matte(color);
    m.unlit = true;
    return m;
}

// A card at z = 0 in front of a wall at z = -1, both filling the view of a camera at z = 3.
Scene CardScene(const Material& card, const Material& wall) {
    Scene s;
    int w = AddMaterial(&s, wall), c = AddMaterial(&s, card);
    AddQuad(&s, {-4, -4, -1}, {4, -4, -1}, {4, 4, -1}, {-4, 4, -1}, w);
    AddQuad(&s, {-3, -3, 0}, {3, -3, 0}, {3, 3, 0}, {-3, 3, 0}, c);
    s.cameras.push_back(LookDownZ(3.0f, 0.5f));
    return s;
}

RenderOptions Path(int maxDepth = 5) {
    RenderOptions o;
    o.integrator = "path";
    o.integratorOptions.maxDepth = maxDepth;
    return o;
}

bool SameBits(const Image& a, const Image& b) {
    return a.pixels.size() == b.pixels.size() &&
           std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(glm::vec3)) == 0;
}

TEST(Alpha, UnlitShowsItsBaseColour) {
    Scene s = CardScene(Unlit(glm::vec3(0.2f, 0.4f, 0.6f)), Matte(glm::vec3(1.0f)));
    Image img = RenderImage(s, Path(), "independent", 2, 8, 8, 1);
    for (const glm::vec3& p : img.pixels) {
        EXPECT_NEAR(p.r, 0.2f, 1e-5f);
        EXPECT_NEAR(p.b, 0.6f, 1e-5f);
    }
}

TEST(Alpha, MaskCutsCameraRays) {
    Material card = Unlit(glm::vec3(1.0f, 0.0f, 0.0f));
    card.alphaMode = Material::AlphaMode::Mask;
    card.alphaCutoff = 0.5f;
    card.baseColorFactor.a = 0.4f;  // below the cutoff: the card is not there
    Scene masked = CardScene(card, Unlit(glm::vec3(0.0f, 0.5f, 0.0f)));
    Image a = RenderImage(masked, Path(), "sobol", 4, 12, 12, 3);
    for (const glm::vec3& p : a.pixels) EXPECT_EQ(p, glm::vec3(0.0f, 0.5f, 0.0f));
    card.baseColorFactor.a = 0.6f;  // above: solid
    Scene solid = CardScene(card, Unlit(glm::vec3(0.0f, 0.5f, 0.0f)));
    Image b = RenderImage(solid, Path(), "sobol", 4, 12, 12, 3);
    for (const glm::vec3& p : b.pixels) EXPECT_EQ(p, glm::vec3(1.0f, 0.0f, 0.0f));
}

TEST(Alpha, BlendIsStochasticTransparencyForCameraRays) {
    Material card = Unlit(glm::vec3(1.0f, 0.0f, 0.0f));
    card.alphaMode = Material::AlphaMode::Blend;
    card.baseColorFactor.a = 0.3f;
    Scene s = CardScene(card, Unlit(glm::vec3(0.0f, 1.0f, 0.0f)));
    Image img = RenderImage(s, Path(), "independent", 16, 32, 32, 5);
    glm::dvec3 mean = img.Mean();
    // Binomial: 16384 samples, sd of the fraction sqrt(0.21 / 16384) = 0.0036.
    EXPECT_NEAR(mean.r, 0.3, 0.015);
    EXPECT_NEAR(mean.g, 0.7, 0.015);
    // Deterministic whatever the thread count (the decisions hash the ray and the triangle).
    RenderOptions one = Path(), two = Path();
    one.threads = 1;
    two.threads = 2;
    EXPECT_TRUE(SameBits(RenderImage(s, one, "independent", 4, 24, 24, 9),
                         RenderImage(s, two, "independent", 4, 24, 24, 9)));
}

// A floor lit by a point light above it, with a card between them.
Scene ShadowScene(const Material& card) {
    Scene s;
    int floor = AddMaterial(&s, Matte(glm::vec3(0.8f)));
    int c = AddMaterial(&s, card);
    AddQuad(&s, {-2, -2, 0}, {2, -2, 0}, {2, 2, 0}, {-2, 2, 0}, floor);
    AddQuad(&s, {-1.5f, -1.5f, 1}, {1.5f, -1.5f, 1}, {1.5f, 1.5f, 1}, {-1.5f, 1.5f, 1}, c);
    PunctualLight p;
    p.intensity = 2000.0f;  // candela: 2.9 W/sr
    p.position = glm::vec3(0.0f, 0.0f, 2.0f);
    s.lights.push_back(p);
    // From the side, below the card's plane, looking at the floor's centre.
    Camera cam;
    glm::vec3 eye(0.0f, -3.0f, 0.5f), target(0.0f, 0.0f, 0.0f);
    glm::vec3 f = glm::normalize(target - eye), r = glm::normalize(glm::cross(f, {0, 0, 1}));
    glm::vec3 u = glm::cross(r, f);
    cam.cameraToWorld = glm::mat4(glm::vec4(r, 0), glm::vec4(u, 0), glm::vec4(-f, 0),
                                  glm::vec4(eye, 1));
    cam.yfov = 0.3f;
    s.cameras.push_back(cam);
    return s;
}

TEST(Alpha, ShadowRaysSeeMaskAndBlend) {
    RenderOptions direct;
    direct.integrator = "direct";
    Material card = Matte(glm::vec3(0.5f));
    card.alphaMode = Material::AlphaMode::Mask;
    card.baseColorFactor.a = 0.0f;
    Image masked = RenderImage(ShadowScene(card), direct, "sobol", 4, 16, 16, 1);
    card.baseColorFactor.a = 1.0f;
    Image shadowed = RenderImage(ShadowScene(card), direct, "sobol", 4, 16, 16, 1);
    card.alphaMode = Material::AlphaMode::Blend;
    card.baseColorFactor.a = 0.25f;
    Image blended = RenderImage(ShadowScene(card), direct, "independent", 64, 16, 16, 1);
    // The opaque card blocks the point light: the floor under it is black.
    EXPECT_LT(shadowed.Mean().g, 1e-6);
    ASSERT_GT(masked.Mean().g, 0.01);
    // A 25% opaque card lets 75% of the light through, in expectation.
    EXPECT_NEAR(blended.Mean().g / masked.Mean().g, 0.75, 0.03);
}

// ---- the default camera -----------------------------------------------------------------

TEST(DefaultCamera, LooksFromTheLitSide) {
    // A plane lit by a point light on its -Z side only (as OpenMATERIAL's plane_pointlight).
    for (float side : {-1.0f, 1.0f}) {
        Scene s;
        int m = AddMaterial(&s, Matte(glm::vec3(0.8f)));
        AddQuad(&s, {-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}, m);
        AddQuad(&s, {-1, -1, -0.2f}, {1, -1, -0.2f}, {1, -1, 0.2f}, {-1, -1, 0.2f}, m);  // depth
        PunctualLight p;
        p.intensity = 1000.0f;
        p.position = glm::vec3(0.3f, 0.2f, 2.0f * side);
        s.lights.push_back(p);
        Image img = RenderImage(s, Path(), "sobol", 2, 16, 16, 1);
        EXPECT_GT(img.Mean().g, 0.01) << "side " << side << ": the camera sees the lit face";
        EXPECT_EQ(img.stats.camera.cameraToWorld[3].z > 0.0f, side > 0.0f);
        EXPECT_NE(img.stats.cameraChoice.find(side > 0 ? "side +Z" : "side -Z"),
                  std::string::npos)
            << img.stats.cameraChoice;
    }
}

// ---- Russian roulette -------------------------------------------------------------------

TEST(RussianRoulette, OffEqualsOnInExpectation) {
    Scene room = testing::RoomScene(4.0f);
    RenderOptions on = Path(8), off = Path(8);
    on.integratorOptions.rrDepth = 1;   // from the camera ray's hit on
    off.integratorOptions.rrDepth = 9;  // above --max-depth: never
    Image a = RenderImage(room, on, "independent", 16, 32, 32, 1);
    Image b = RenderImage(room, off, "independent", 16, 32, 32, 2);
    // The per-pixel difference holds only noise: its mean is 0 within its standard error.
    double sum = 0.0, sum2 = 0.0;
    for (size_t i = 0; i < a.pixels.size(); ++i) {
        double d = double(Luminance(a.pixels[i])) - double(Luminance(b.pixels[i]));
        sum += d;
        sum2 += d * d;
    }
    double n = double(a.pixels.size()), mean = sum / n;
    double se = std::sqrt((sum2 / n - mean * mean) / n);
    EXPECT_NEAR(mean, 0.0, 4.0 * se) << "mean luminance " << a.Mean().g;
    EXPECT_GT(se, 0.0);
    // Roulette from the first vertex traces fewer rays.
    EXPECT_LT(a.stats.rays, b.stats.rays);
    RenderOptions bad = Path();
    bad.integratorOptions.rrDepth = 0;
    std::string error;
    EXPECT_FALSE(CreateIntegrator("path", bad.integratorOptions, &error));
    EXPECT_NE(error.find("--rr-depth"), std::string::npos);
}

// ---- direct and igi through glass -----------------------------------------------------------

Material GlassMaterial(float thickness, glm::vec3 attenuation = glm::vec3(1.0f),
                       float distance = 0.0f) {
    Material m;
    m.metallicFactor = 0.0f;
    m.roughnessFactor = 0.0f;
    m.transmissionFactor = 1.0f;
    m.ior = 1.5f;
    m.thicknessFactor = thickness;
    m.attenuationColor = attenuation;
    m.attenuationDistance = distance;
    return m;
}

// A wall at z = -1, seen from z = 3 through glass: none, a thin-walled sheet at z = 0, or a
// closed slab between z = -0.3 and 0 (normals out). The wall is lit by a point light between
// it and the glass or, emissive, glows uniformly. The light is behind the glass, so the glass itself
// reflects nothing: what the camera sees of the wall is its radiance times the glass's
// transmittance.
Scene WallBehindGlass(const Material* glass, bool slab, bool emissiveWall = false) {
    Scene s;
    Material wall = Matte(glm::vec3(0.8f));
    if (emissiveWall) wall.emissiveFactor = glm::vec3(1.0f);
    int w = AddMaterial(&s, wall);
    AddQuad(&s, {-4, -4, -1}, {4, -4, -1}, {4, 4, -1}, {-4, 4, -1}, w);
    if (glass) {
        int g = AddMaterial(&s, *glass);
        const float x0 = -3, x1 = 3, y0 = -3, y1 = 3, z0 = -0.3f, z1 = 0;
        AddQuad(&s, {x0, y0, z1}, {x1, y0, z1}, {x1, y1, z1}, {x0, y1, z1}, g);  // +z
        if (slab) {
            AddQuad(&s, {x0, y0, z0}, {x0, y1, z0}, {x1, y1, z0}, {x1, y0, z0}, g);  // -z
            AddQuad(&s, {x1, y0, z0}, {x1, y1, z0}, {x1, y1, z1}, {x1, y0, z1}, g);  // +x
            AddQuad(&s, {x0, y0, z0}, {x0, y0, z1}, {x0, y1, z1}, {x0, y1, z0}, g);  // -x
            AddQuad(&s, {x0, y1, z0}, {x0, y1, z1}, {x1, y1, z1}, {x1, y1, z0}, g);  // +y
            AddQuad(&s, {x0, y0, z0}, {x1, y0, z0}, {x1, y0, z1}, {x0, y0, z1}, g);  // -y
        }
    }
    PunctualLight p;
    p.intensity = 2000.0f;
    // Out of the view (23 degrees off its axis, half the field is 11.5): seen through the
    // near-specular sheet it would be a bright spot in the image.
    p.position = glm::vec3(0.0f, 1.5f, -0.5f);
    if (!emissiveWall) s.lights.push_back(p);
    s.cameras.push_back(LookDownZ(3.0f, 0.4f));
    return s;
}

RenderOptions Integrator(const std::string& name, int maxDepth = 5) {
    RenderOptions o;
    o.integrator = name;
    o.integratorOptions.maxDepth = maxDepth;
    o.integratorOptions.igiPaths = 16;
    o.integratorOptions.igiSets = 4;
    return o;
}

TEST(DirectThroughGlass, DirectAndIgiSeeThroughAThinSheet) {
    Material sheet = GlassMaterial(0.0f);  // thin-walled
    for (const char* name : {"direct", "igi"}) {
        Image open = RenderImage(WallBehindGlass(nullptr, false), Integrator(name),
                                 "independent", 16, 16, 16, 1);
        Image glass = RenderImage(WallBehindGlass(&sheet, false), Integrator(name),
                                  "independent", 16, 16, 16, 2);
        ASSERT_GT(open.Mean().g, 0.1) << name;
        // A smooth sheet passes 1 - F of the light, F = 0.04 at normal incidence (the view is
        // within 12 degrees of it); the reflected share finds nothing. Binomial noise of 4096
        // samples: sd 0.003.
        double t = glass.Mean().g / open.Mean().g;
        EXPECT_GT(t, 0.945) << name;
        EXPECT_LT(t, 0.975) << name;
        // --max-depth 0 follows no interface: the sheet hides the wall (what direct did before).
        Image stopped = RenderImage(WallBehindGlass(&sheet, false), Integrator(name, 0),
                                    "independent", 16, 16, 16, 2);
        EXPECT_LT(stopped.Mean().g / open.Mean().g, 0.01) << name;
    }
}

TEST(DirectThroughGlass, RefractsThroughAnAbsorbingSlab) {
    // Attenuation colour (0.5, 1, 1) at the slab's thickness: red passes half. The wall glows
    // uniformly, so that the slab's shift of the view does not matter, and is found by the
    // BSDF sample at the slab's back face, refracted towards it.
    Material slab = GlassMaterial(1.0f, glm::vec3(0.5f, 1.0f, 1.0f), 0.3f);
    Image open = RenderImage(WallBehindGlass(nullptr, true, true), Integrator("direct"),
                             "independent", 16, 16, 16, 1);
    Image glass = RenderImage(WallBehindGlass(&slab, true, true), Integrator("direct"),
                              "independent", 16, 16, 16, 2);
    ASSERT_GT(open.Mean().g, 0.5);
    glm::dvec3 t = glass.Mean() / open.Mean();
    // Two interfaces, (1 - F)^2 = 0.92 at normal incidence (the view is within 12 degrees of
    // it), plus the light reflected inside (F^2 of it, with one more pass of absorption).
    EXPECT_GT(t.g, 0.90);
    EXPECT_LT(t.g, 0.935) << t.g;
    EXPECT_NEAR(t.r / t.g, 0.5, 0.02) << t.r << " " << t.g;  // Beer-Lambert over the 0.3 of glass
    EXPECT_NEAR(t.b / t.g, 1.0, 1e-3);
}

}  // namespace
}  // namespace tessera::renderer
