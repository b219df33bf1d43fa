// Texture footprints: the camera's approximate pixel footprint (pbrt-v4's Approximate_dp_dxy)
// against the pixel spacing of pinhole and orthographic cameras, UV derivatives on a triangle,
// and a grazing textured plane rendered with mip-mapping: filtered far away, sharp nearby,
// identical pixels for any thread count.

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "test_scenes.h"
#include "tessera/renderer/camera.h"
#include "tessera/renderer/embree_scene.h"
#include "tessera/renderer/material.h"
#include "tessera/renderer/render.h"
#include "tessera/samplers/registry.h"

namespace tessera::renderer {
namespace {

using testing::AddMaterial;
using testing::AddQuad;
using testing::LookDownZ;
using testing::Matte;

struct CameraRig {
    Scene scene;
    EmbreeScene accel;
    RenderCamera camera;
};

// A camera at the origin looking down -Z at a large quad at z = -10.
std::unique_ptr<CameraRig> Rig(const Camera& c, int width, int height) {
    auto rig = std::make_unique<CameraRig>();
    AddQuad(&rig->scene, {-100, -100, -10}, {100, -100, -10}, {100, 100, -10}, {-100, 100, -10},
            AddMaterial(&rig->scene, Matte(glm::vec3(0.5f))));
    rig->scene.cameras.push_back(c);
    std::string error;
    EXPECT_TRUE(rig->accel.Build(rig->scene, &error)) << error;
    EXPECT_TRUE(rig->camera.Setup(rig->scene, rig->accel, {width, height}, CameraOptions{},
                                  &error))
        << error;
    return rig;
}

TEST(CameraFootprint, SampleDensityScale) {
    EXPECT_FLOAT_EQ(RenderCamera::FootprintScale(1), 1.0f);
    EXPECT_FLOAT_EQ(RenderCamera::FootprintScale(4), 0.5f);
    EXPECT_FLOAT_EQ(RenderCamera::FootprintScale(16), 0.25f);
    EXPECT_FLOAT_EQ(RenderCamera::FootprintScale(64), 0.125f);
    EXPECT_FLOAT_EQ(RenderCamera::FootprintScale(1024), 0.125f);  // pbrt's floor of 1/8
    EXPECT_FLOAT_EQ(RenderCamera::FootprintScale(0), 1.0f);
}

TEST(CameraFootprint, PinholeMatchesThePixelSpacingAtTheDistance) {
    // A narrow pinhole (yfov 0.05, 100 x 100): one pixel at distance D spans D * 2 tan(fov/2)
    // / 100. The footprint uses the smallest differential over the film (at its corners,
    // cos^2 of the half-diagonal angle ~ 0.9991 of the centre's) scaled by 1/sqrt(spp).
    const float yfov = 0.05f;
    auto rig = Rig(LookDownZ(0.0f, yfov), 100, 100);
    const float spacing = 2.0f * std::tan(0.5f * yfov) / 100.0f;
    for (float distance : {1.0f, 10.0f, 250.0f}) {
        glm::vec3 p(0.0f, 0.0f, -distance), n(0.0f, 0.0f, 1.0f), dpdx, dpdy;
        rig->camera.ApproximateDpDxy(p, n, 1, &dpdx, &dpdy);
        EXPECT_NEAR(glm::length(dpdx), distance * spacing, 0.002f * distance * spacing);
        EXPECT_NEAR(glm::length(dpdy), distance * spacing, 0.002f * distance * spacing);
        EXPECT_GT(glm::normalize(dpdx).x, 0.9999f);   // along the image's x
        EXPECT_LT(glm::normalize(dpdy).y, -0.9999f);  // down the image
        glm::vec3 dpdx16, dpdy16;
        rig->camera.ApproximateDpDxy(p, n, 16, &dpdx16, &dpdy16);
        EXPECT_NEAR(glm::length(dpdx16), 0.25f * glm::length(dpdx), 1e-6f * distance);
    }
    // A plane turned by 60 degrees about the y axis stretches the x footprint by 1 / cos 60.
    glm::vec3 p(0.0f, 0.0f, -10.0f), n(std::sin(1.0471976f), 0.0f, std::cos(1.0471976f));
    glm::vec3 dpdx, dpdy;
    rig->camera.ApproximateDpDxy(p, n, 1, &dpdx, &dpdy);
    EXPECT_NEAR(glm::length(dpdx), 2.0f * 10.0f * spacing, 0.01f * 20.0f * spacing);
    EXPECT_NEAR(glm::length(dpdy), 10.0f * spacing, 0.01f * 10.0f * spacing);
    EXPECT_NEAR(glm::dot(dpdx, n), 0.0f, 1e-6f);  // within the tangent plane

    // A wide camera (yfov 1, 200 x 100): the smallest differential is the film corner's,
    // |d(d/|d|)| = s sqrt(1 - a^2 / |d|^2) / |d| for the corner direction d = (a, b, -1).
    auto wide = Rig(LookDownZ(0.0f, 1.0f), 200, 100);
    const float tanY = std::tan(0.5f), tanX = 2.0f * tanY;
    const float len2 = 1.0f + tanX * tanX + tanY * tanY;
    const float cornerX =
        2.0f * tanX / 200.0f * std::sqrt(1.0f - tanX * tanX / len2) / std::sqrt(len2);
    wide->camera.ApproximateDpDxy({0.0f, 0.0f, -4.0f}, {0.0f, 0.0f, 1.0f}, 1, &dpdx, &dpdy);
    EXPECT_NEAR(glm::length(dpdx), 4.0f * cornerX, 0.005f * 4.0f * cornerX);
    EXPECT_LT(glm::length(dpdx), 4.0f * 2.0f * tanX / 200.0f);  // below the centre's spacing
}

TEST(CameraFootprint, OrthographicIsThePixelSpacingAtAnyDistance) {
    Camera c = LookDownZ(0.0f, 0.5f);
    c.type = Camera::Type::Orthographic;
    c.xmag = c.ymag = 2.0f;
    auto rig = Rig(c, 100, 50);  // half extents: ymag * aspect = 4 by ymag = 2
    for (float distance : {0.5f, 10.0f, 1000.0f}) {
        glm::vec3 dpdx, dpdy;
        rig->camera.ApproximateDpDxy({1.0f, -0.5f, -distance}, {0.0f, 0.0f, 1.0f}, 1, &dpdx,
                                     &dpdy);
        EXPECT_NEAR(glm::length(dpdx), 2.0f * 4.0f / 100.0f, 1e-5f);
        EXPECT_NEAR(glm::length(dpdy), 2.0f * 2.0f / 50.0f, 1e-5f);
    }
}

TEST(TextureFootprint, UvDerivativesOnATriangle) {
    // dp/du = (2, 0, 0), dp/dv = (0, 4, 0).
    const glm::vec3 p0(0, 0, 0), p1(2, 0, 0), p2(0, 4, 0);
    const glm::vec2 uv0(0, 0), uv1(1, 0), uv2(0, 1);
    SurfaceDifferentials d{glm::vec3(0.1f, 0.0f, 0.0f), glm::vec3(0.1f, 0.2f, 0.0f)};
    TextureFootprint f = TextureFootprintOnTriangle(p0, p1, p2, uv0, uv1, uv2, d);
    EXPECT_NEAR(f.duvdx.x, 0.05f, 1e-7f);
    EXPECT_NEAR(f.duvdx.y, 0.0f, 1e-7f);
    EXPECT_NEAR(f.duvdy.x, 0.05f, 1e-7f);
    EXPECT_NEAR(f.duvdy.y, 0.05f, 1e-7f);
    // Out-of-plane parts are ignored (least squares).
    d.dpdx += glm::vec3(0.0f, 0.0f, 7.0f);
    f = TextureFootprintOnTriangle(p0, p1, p2, uv0, uv1, uv2, d);
    EXPECT_NEAR(f.duvdx.x, 0.05f, 1e-6f);
    // Degenerate UVs: no footprint (lookups on level 0).
    f = TextureFootprintOnTriangle(p0, p1, p2, uv0, uv0, uv0, d);
    EXPECT_EQ(f.duvdx, glm::vec2(0.0f));
    EXPECT_EQ(f.duvdy, glm::vec2(0.0f));
}

// A unit quad (z = 0, uv = (x, 1 - y)) with a 64 x 64 one-texel checkerboard of 0 and 1 as
// base colour, shaded on its second triangle (vertices 0, 2, 3) at the point of TEXCOORD_0 uv.
glm::vec3 CheckerAlbedo(const TextureTransform& transform, glm::vec2 uv,
                        const SurfaceDifferentials* dp) {
    Scene s;
    TextureImage checks;
    checks.width = checks.height = 64;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) checks.texels.push_back(glm::vec4(float((x + y) % 2)));
    s.textures.push_back(checks);
    Material m = Matte(glm::vec3(1.0f));
    m.baseColorTexture.texture = 0;
    m.baseColorTexture.transform = transform;
    AddQuad(&s, {0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, AddMaterial(&s, m));
    s.meshes[0].texCoords0 = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};
    MaterialSet materials(s);
    Triangle tri;
    tri.p0 = s.meshes[0].positions[0];
    tri.p1 = s.meshes[0].positions[2];
    tri.p2 = s.meshes[0].positions[3];
    tri.n = glm::vec3(0, 0, 1);
    tri.index = 1;
    tri.material = 0;
    SurfaceHit hit;
    hit.b = glm::vec3(uv.y, uv.x, 1.0f - uv.x - uv.y);  // uv = b1 (1, 0) + b0 (0, 1)
    hit.ng = tri.n;
    hit.p = hit.b.x * tri.p0 + hit.b.y * tri.p1 + hit.b.z * tri.p2;
    ShadingPoint sp;
    materials.Shade(hit, tri, dp, &sp);
    return sp.albedo;
}

TEST(TextureFootprint, MaterialLookupsUseTheFootprintThroughTheTransform) {
    // dp/du = (1, 0, 0) on this quad: a step of 4/64 in x is 4 texels, LOD 2, where the
    // one-texel checks have averaged to exactly 0.5; without differentials the lookup is the
    // bilinear one on level 0 (at a texel centre: the texel).
    const glm::vec2 centre(2.5f / 64.0f, 3.5f / 64.0f);  // texel (2, 3): 1
    SurfaceDifferentials wide{glm::vec3(4.0f / 64.0f, 0.0f, 0.0f), glm::vec3(0.0f)};
    EXPECT_EQ(CheckerAlbedo(TextureTransform{}, centre, nullptr).g, 1.0f);
    EXPECT_EQ(CheckerAlbedo(TextureTransform{}, centre, &wide).g, 0.5f);
    // KHR_texture_transform scale 1/4 shrinks the footprint with the coordinates: 1 texel,
    // LOD 0, the texel at uv' = uv / 4 again.
    TextureTransform quarter;
    quarter.scale = glm::vec2(0.25f);
    EXPECT_EQ(CheckerAlbedo(quarter, 4.0f * centre, &wide).g, 1.0f);
    // ... and scale 4 widens it to 16 texels.
    TextureTransform four;
    four.scale = glm::vec2(4.0f);
    SurfaceDifferentials narrow{glm::vec3(0.25f / 64.0f, 0.0f, 0.0f), glm::vec3(0.0f)};
    EXPECT_EQ(CheckerAlbedo(TextureTransform{}, centre, &narrow).g, 1.0f);
    EXPECT_EQ(CheckerAlbedo(four, centre / 4.0f, &narrow).g, 1.0f);  // 1 texel: LOD 0
    SurfaceDifferentials mid{glm::vec3(1.0f / 64.0f, 0.0f, 0.0f), glm::vec3(0.0f)};
    EXPECT_EQ(CheckerAlbedo(four, centre / 4.0f, &mid).g, 0.5f);     // 4 texels: LOD 2
}

// ---------------------------------------------------------------------------------------------
// A 200 x 200 floor (y = 0) under a camera 0.5 above it looking along -Z at the horizon,
// textured with 8-texel checks of 0.1 and 0.9 (a 64 x 64 image) repeating every 4 units.
Scene GrazingCheckerScene() {
    Scene s;
    TextureImage checks;
    checks.name = "checks";
    checks.width = checks.height = 64;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x)
            checks.texels.push_back(glm::vec4(((x / 8 + y / 8) % 2) ? 0.9f : 0.1f));
    s.textures.push_back(checks);
    Material m = Matte(glm::vec3(1.0f));
    m.baseColorTexture.texture = 0;
    int floor = AddMaterial(&s, m);
    AddQuad(&s, {-100, 0, 2}, {100, 0, 2}, {100, 0, -198}, {-100, 0, -198}, floor);
    Mesh& mesh = s.meshes.back();
    for (const glm::vec3& p : mesh.positions) mesh.texCoords0.push_back({p.x / 4.0f, p.z / 4.0f});
    Camera c = LookDownZ(0.0f, 0.6f);
    c.cameraToWorld[3] = glm::vec4(0.0f, 0.5f, 0.0f, 1.0f);
    s.cameras.push_back(c);
    return s;
}

struct Rendered {
    std::vector<glm::vec3> pixels, albedo;
};

Rendered RenderWithAovs(const Scene& scene, int threads, int width, int height, int spp) {
    FilmOptions fo;
    fo.resolution = {width, height};
    fo.aovs = true;
    Film film(fo);
    samplers::SamplerOptions so;
    so.samplesPerPixel = spp;
    so.seed = 5;
    so.resolution = {width, height};
    std::string error;
    std::unique_ptr<samplers::Sampler> sampler = samplers::CreateSampler("sobol", so, &error);
    EXPECT_TRUE(sampler) << error;
    RenderOptions o;
    o.threads = threads;
    o.lights.background = glm::vec3(1.0f);
    RenderStats stats;
    Rendered r;
    if (!sampler || !Render(scene, o, *sampler, &film, &stats, nullptr, &error)) {
        ADD_FAILURE() << error;
        return r;
    }
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            r.pixels.push_back(film.Pixel(x, y));
            r.albedo.push_back(film.Albedo(x, y));
        }
    return r;
}

TEST(TexturedRender, GrazingPlaneIsFilteredFarAwaySharpNearbyAndDeterministic) {
    const int w = 64, h = 48, spp = 4;
    Scene scene = GrazingCheckerScene();
    Rendered one = RenderWithAovs(scene, 1, w, h, spp);
    ASSERT_EQ(one.pixels.size(), size_t(w * h));
    for (int threads : {2, 3}) {
        Rendered other = RenderWithAovs(scene, threads, w, h, spp);
        ASSERT_EQ(other.pixels.size(), one.pixels.size());
        for (size_t i = 0; i < one.pixels.size(); ++i) {
            ASSERT_EQ(one.pixels[i], other.pixels[i]) << "pixel " << i << ", threads " << threads;
            ASSERT_EQ(one.albedo[i], other.albedo[i]) << "pixel " << i << ", threads " << threads;
        }
    }
    // Rows 25-26 see the floor 20 to 60 units away at a grazing angle: a pixel's footprint
    // spans over a hundred texels along the view, so every sample reads the coarse levels, the
    // checks' mean 0.5 (measured within 1e-4). With level-0 lookups each sample reads 0.1 or
    // 0.9 and the filtered albedo of these pixels scatters by up to 0.1 (checked by hand:
    // 102 of these 128 pixels then missed even a 0.03 bound).
    for (int y = 25; y <= 26; ++y)
        for (int x = 0; x < w; ++x)
            EXPECT_NEAR(one.albedo[size_t(y * w + x)].g, 0.5f, 0.01f) << x << ", " << y;
    // The bottom row sees the floor 1.7 units away, where a pixel covers less than a texel:
    // the checks (0.5 units, about 25 pixels wide there) stay sharp.
    float lo = 1.0f, hi = 0.0f;
    for (int x = 0; x < w; ++x) {
        lo = std::min(lo, one.albedo[size_t((h - 1) * w + x)].g);
        hi = std::max(hi, one.albedo[size_t((h - 1) * w + x)].g);
    }
    EXPECT_LT(lo, 0.15f);
    EXPECT_GT(hi, 0.85f);
}

}  // namespace
}  // namespace tessera::renderer
