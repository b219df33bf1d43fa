// KHR_texture_transform and TEXCOORD_1: loaded from small hand-made glTF files and applied by
// MaterialSet, checked against answers computed by hand.

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <OpenImageIO/imageio.h>

#include "scene/gltf_test_files.h"
#include "tessera/renderer/gltf_loader.h"
#include "tessera/renderer/material.h"

namespace tessera::renderer {
namespace {

using testing::GltfBuilder;
using testing::Json;
using testing::QuadBuilder;
using testing::TempDir;

constexpr float kHalfPi = 1.57079632679f;

bool AnyContains(const std::vector<std::string>& lines, const std::string& what) {
    for (const std::string& l : lines)
        if (l.find(what) != std::string::npos) return true;
    return false;
}

std::string Join(const std::vector<std::string>& lines) {
    std::string all;
    for (const std::string& l : lines) all += l + "\n";
    return all;
}

int CountContaining(const std::vector<std::string>& lines, const std::string& what) {
    int n = 0;
    for (const std::string& l : lines) n += l.find(what) != std::string::npos ? 1 : 0;
    return n;
}

void ExpectNear2(glm::vec2 a, glm::vec2 b, float tol = 1e-6f) {
    EXPECT_NEAR(a.x, b.x, tol);
    EXPECT_NEAR(a.y, b.y, tol);
}

// A 4x4 RGB PNG of four one-colour quadrants (v down: top row first): top left red, top right
// green, bottom left blue, bottom right white. Values 0 and 255 decode to exactly 0 and 1 in
// sRGB, and a bilinear lookup at a quadrant's centre touches only that quadrant's texels.
void WriteQuadrants(const std::string& path) {
    const unsigned char colours[4][3] = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}, {255, 255, 255}};
    unsigned char pixels[4 * 4 * 3];
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x)
            for (int c = 0; c < 3; ++c)
                pixels[(y * 4 + x) * 3 + c] = colours[(y / 2) * 2 + x / 2][c];
    auto out = OIIO::ImageOutput::create(path);
    ASSERT_TRUE(out);
    OIIO::ImageSpec spec(4, 4, 3, OIIO::TypeDesc::UINT8);
    ASSERT_TRUE(out->open(path, spec));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, pixels));
    out->close();
}

const glm::vec3 kRed(1, 0, 0), kGreen(0, 1, 0), kBlue(0, 0, 1), kWhite(1, 1, 1);

// The quad of QuadBuilder with the quadrant image as its base colour (REPEAT wrap).
GltfBuilder TexturedQuad(const TempDir& dir) {
    WriteQuadrants(dir.File("quadrants.png"));
    GltfBuilder b = QuadBuilder();
    b.json()["images"] = Json::array({{{"uri", "quadrants.png"}}});
    b.json()["textures"] = Json::array({{{"source", 0}}});
    Json& pbr = b.json()["materials"][0]["pbrMetallicRoughness"];
    pbr["baseColorFactor"] = {1.0, 1.0, 1.0, 1.0};
    pbr["baseColorTexture"] = {{"index", 0}};
    return b;
}

Scene Load(const std::string& path, std::vector<std::string>* warnings = nullptr) {
    Scene scene;
    std::string error;
    EXPECT_TRUE(LoadGltf(path, &scene, warnings, &error)) << error;
    return scene;
}

// The albedo MaterialSet computes on the quad's second triangle (vertices 0, 2, 3 with
// TEXCOORD_0 (0, 1), (1, 0), (0, 0)) at the point whose TEXCOORD_0 is uv.
glm::vec3 AlbedoAt(const Scene& scene, glm::vec2 uv) {
    MaterialSet materials(scene);
    Triangle tri;
    tri.p0 = scene.meshes[0].positions[0];
    tri.p1 = scene.meshes[0].positions[2];
    tri.p2 = scene.meshes[0].positions[3];
    tri.n = glm::vec3(0, 0, 1);
    tri.mesh = 0;
    tri.index = 1;
    tri.material = scene.meshes[0].material;
    SurfaceHit hit;
    hit.b = glm::vec3(uv.y, uv.x, 1.0f - uv.x - uv.y);  // uv = b1 * (1, 0) + b0 * (0, 1)
    hit.ng = tri.n;
    hit.p = hit.b.x * tri.p0 + hit.b.y * tri.p1 + hit.b.z * tri.p2;
    ShadingPoint sp;
    materials.Shade(hit, tri, &sp);
    return sp.albedo;
}

void ExpectColour(const glm::vec3& got, const glm::vec3& want, const char* where) {
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], want[c], 1e-5f) << where;
}

TEST(TextureTransform, MatrixFollowsTheSpecExample) {
    // The extension's example: offset (0, 1), rotation pi/2, scale 0.5 "utilizes only the
    // lower left quadrant of the source image, rotated clockwise 90 degrees".
    TextureTransform t;
    t.offset = {0.0f, 1.0f};
    t.rotation = kHalfPi;
    t.scale = {0.5f, 0.5f};
    ExpectNear2(t.Apply({0, 0}), {0.0f, 1.0f});
    ExpectNear2(t.Apply({1, 0}), {0.0f, 0.5f});
    ExpectNear2(t.Apply({0, 1}), {0.5f, 1.0f});
    ExpectNear2(t.Apply({1, 1}), {0.5f, 0.5f});
    for (float u = 0.0f; u <= 1.0f; u += 0.25f)
        for (float v = 0.0f; v <= 1.0f; v += 0.25f) {
            glm::vec2 p = t.Apply({u, v});
            EXPECT_TRUE(p.x >= -1e-6f && p.x <= 0.5f + 1e-6f && p.y >= 0.5f - 1e-6f &&
                        p.y <= 1.0f + 1e-6f);  // the lower left quadrant (v runs down)
        }
    // The order is T * R * S: a non-uniform scale applies before the rotation.
    TextureTransform s;
    s.rotation = kHalfPi;
    s.scale = {2.0f, 1.0f};
    ExpectNear2(s.Apply({1, 0}), {0.0f, -2.0f});
    ExpectNear2(s.Apply({0, 1}), {1.0f, 0.0f});
    EXPECT_TRUE(TextureTransform{}.IsIdentity());
    EXPECT_FALSE(s.IsIdentity());
}

TEST(GltfTextureTransform, LoadedAndAppliedWhenShading) {
    TempDir dir;
    // Without a transform: the quadrant under the TEXCOORD_0 point.
    Scene plain = Load(TexturedQuad(dir).WriteGltf(dir, "plain.gltf"));
    ExpectColour(AlbedoAt(plain, {0.25f, 0.25f}), kRed, "plain top left");
    ExpectColour(AlbedoAt(plain, {0.75f, 0.25f}), kGreen, "plain top right");
    ExpectColour(AlbedoAt(plain, {0.25f, 0.75f}), kBlue, "plain bottom left");

    // Rotation pi/2 with offset (0, 1): uv' = (v, 1 - u). The top-right point (0.75, 0.25)
    // reads (0.25, 0.25), red; rotating the wrong way would read (-0.25, 1.75) -> (0.75, 0.75)
    // under REPEAT, white.
    GltfBuilder b = TexturedQuad(dir);
    b.json()["extensionsUsed"] = {"KHR_texture_transform"};
    b.json()["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["extensions"] = {
        {"KHR_texture_transform", {{"offset", {0.0, 1.0}}, {"rotation", kHalfPi}}}};
    std::vector<std::string> warnings;
    Scene rotated = Load(b.WriteGltf(dir, "rotated.gltf"), &warnings);
    EXPECT_FALSE(AnyContains(warnings, "KHR_texture_transform")) << Join(warnings);
    const TextureRef& ref = rotated.materials[0].baseColorTexture;
    EXPECT_FLOAT_EQ(ref.transform.rotation, kHalfPi);
    ExpectNear2(ref.transform.offset, {0.0f, 1.0f});
    ExpectNear2(ref.transform.scale, {1.0f, 1.0f});
    ExpectColour(AlbedoAt(rotated, {0.75f, 0.25f}), kRed, "rotated top right");
    ExpectColour(AlbedoAt(rotated, {0.25f, 0.25f}), kBlue, "rotated top left");   // (0.25, 0.75)
    ExpectColour(AlbedoAt(rotated, {0.75f, 0.75f}), kGreen, "rotated bottom right");  // (0.75, 0.25)

    // The spec's example: the whole quad shows the lower left quadrant.
    b.json()["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["extensions"] = {
        {"KHR_texture_transform",
         {{"offset", {0.0, 1.0}}, {"rotation", kHalfPi}, {"scale", {0.5, 0.5}}}}};
    Scene example = Load(b.WriteGltf(dir, "example.gltf"));
    // (Points whose lookups stay inside one quadrant's 2x2 texels: bilinear blends across.)
    for (glm::vec2 uv : {glm::vec2(0.3f, 0.3f), glm::vec2(0.7f, 0.4f), glm::vec2(0.5f, 0.7f)})
        ExpectColour(AlbedoAt(example, uv), kBlue, "example");

    // Offset and scale alone: uv' = 0.5 uv + (0.5, 0): always the top right quadrant.
    b.json()["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["extensions"] = {
        {"KHR_texture_transform", {{"offset", {0.5, 0.0}}, {"scale", {0.5, 0.5}}}}};
    Scene shifted = Load(b.WriteGltf(dir, "shifted.gltf"));
    for (glm::vec2 uv : {glm::vec2(0.3f, 0.3f), glm::vec2(0.7f, 0.6f)})
        ExpectColour(AlbedoAt(shifted, uv), kGreen, "offset and scale");
}

TEST(GltfTextureTransform, OnEveryTextureInfo) {
    TempDir dir;
    GltfBuilder b = TexturedQuad(dir);
    Json transform = {{"KHR_texture_transform", {{"offset", {0.25, 0.5}}}}};
    Json& m = b.json()["materials"][0];
    m["pbrMetallicRoughness"]["metallicRoughnessTexture"] = {{"index", 0},
                                                            {"extensions", transform}};
    m["normalTexture"] = {{"index", 0}, {"extensions", transform}};
    m["emissiveTexture"] = {{"index", 0}, {"extensions", transform}};
    m["emissiveFactor"] = {1.0, 1.0, 1.0};
    m["extensions"] = {
        {"KHR_materials_specular",
         {{"specularTexture", {{"index", 0}, {"extensions", transform}}},
          {"specularColorTexture", {{"index", 0}, {"extensions", transform}}}}}};
    Scene s = Load(b.WriteGltf(dir, "all.gltf"));
    const Material& mat = s.materials[0];
    EXPECT_TRUE(mat.baseColorTexture.transform.IsIdentity());
    for (const TextureRef* r : {&mat.metallicRoughnessTexture, &mat.normalTexture,
                                &mat.emissiveTexture, &mat.specularTexture,
                                &mat.specularColorTexture}) {
        EXPECT_TRUE(r->Valid());
        ExpectNear2(r->transform.offset, {0.25f, 0.5f});
    }
}

TEST(GltfTextureTransform, MalformedValuesAreOneLineErrors) {
    TempDir dir;
    const std::vector<Json> bad = {
        {{"offset", {1.0, 2.0, 3.0}}}, {{"scale", "big"}}, {{"rotation", "left"}},
        {{"texCoord", -1}}, {{"texCoord", 0.5}}};
    for (const Json& ext : bad) {
        GltfBuilder b = TexturedQuad(dir);
        b.json()["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["extensions"] = {
            {"KHR_texture_transform", ext}};
        Scene scene;
        std::string error;
        EXPECT_FALSE(LoadGltf(b.WriteGltf(dir, "bad.gltf"), &scene, nullptr, &error))
            << ext.dump();
        EXPECT_TRUE(testing::OneLine(error)) << error;
        EXPECT_NE(error.find("material 0"), std::string::npos) << error;
        EXPECT_NE(error.find("baseColorTexture KHR_texture_transform"), std::string::npos)
            << error;
    }
}

TEST(GltfTexCoord1, LoadedOnlyWhenATextureReadsIt) {
    TempDir dir;
    GltfBuilder b = TexturedQuad(dir);
    // TEXCOORD_1 of the four vertices: every corner at the bottom-right quadrant's centre,
    // shifted per vertex so that the interpolation is visible in the loaded values.
    int uv1 = b.AddFloats({0.7f, 0.7f, 0.8f, 0.7f, 0.8f, 0.8f, 0.7f, 0.8f}, "VEC2");
    b.json()["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_1"] = uv1;

    std::vector<std::string> warnings;
    Scene unused = Load(b.WriteGltf(dir, "unused.gltf"), &warnings);
    EXPECT_TRUE(unused.meshes[0].texCoords1.empty());
    EXPECT_TRUE(AnyContains(warnings, "attribute TEXCOORD_1 ignored"));

    // Through textureInfo.texCoord.
    b.json()["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["texCoord"] = 1;
    warnings.clear();
    Scene used = Load(b.WriteGltf(dir, "used.gltf"), &warnings);
    EXPECT_FALSE(AnyContains(warnings, "TEXCOORD_1")) << Join(warnings);
    ASSERT_EQ(used.meshes[0].texCoords1.size(), 4u);
    ExpectNear2(used.meshes[0].texCoords1[2], {0.8f, 0.8f});
    EXPECT_EQ(used.materials[0].baseColorTexture.texCoord, 1);
    // Whatever TEXCOORD_0 says, the lookup reads TEXCOORD_1 (bottom right: white).
    ExpectColour(AlbedoAt(used, {0.25f, 0.25f}), kWhite, "TEXCOORD_1");

    // Through KHR_texture_transform's override (textureInfo.texCoord says 0).
    Json& info = b.json()["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"];
    info["texCoord"] = 0;
    info["extensions"] = {{"KHR_texture_transform", {{"texCoord", 1}, {"offset", {-0.5, 0.0}}}}};
    Scene overridden = Load(b.WriteGltf(dir, "override.gltf"));
    ASSERT_EQ(overridden.meshes[0].texCoords1.size(), 4u);
    EXPECT_EQ(overridden.materials[0].baseColorTexture.texCoord, 1);
    // TEXCOORD_1 near (0.75, 0.75) shifted by (-0.5, 0): bottom left, blue.
    ExpectColour(AlbedoAt(overridden, {0.25f, 0.25f}), kBlue, "override");
}

TEST(GltfTexCoord1, MissingAttributeFallsBackToTexCoord0) {
    TempDir dir;
    GltfBuilder b = TexturedQuad(dir);
    b.json()["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["texCoord"] = 1;
    std::vector<std::string> warnings;
    Scene s = Load(b.WriteGltf(dir, "missing.gltf"), &warnings);
    EXPECT_TRUE(s.meshes[0].texCoords1.empty());
    EXPECT_TRUE(AnyContains(warnings, "does not have; using TEXCOORD_0"));
    ExpectColour(AlbedoAt(s, {0.75f, 0.25f}), kGreen, "fallback");
}

TEST(GltfTexCoord1, HigherSetsWarnOnceAndUseTexCoord0) {
    TempDir dir;
    GltfBuilder b = TexturedQuad(dir);
    b.json()["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["texCoord"] = 2;
    b.json()["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_2"] =
        b.AddFloats({0, 0, 0, 0, 0, 0, 0, 0}, "VEC2");
    std::vector<std::string> warnings;
    Scene s = Load(b.WriteGltf(dir, "two.gltf"), &warnings);
    EXPECT_EQ(CountContaining(warnings, "uses TEXCOORD_2"), 1);
    EXPECT_EQ(s.materials[0].baseColorTexture.texCoord, 0);
    EXPECT_TRUE(s.meshes[0].texCoords1.empty());
    ExpectColour(AlbedoAt(s, {0.75f, 0.25f}), kGreen, "TEXCOORD_2 -> 0");
}

TEST(GltfTexCoord1, BadAccessorIsAOneLineError) {
    TempDir dir;
    GltfBuilder b = TexturedQuad(dir);
    b.json()["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["texCoord"] = 1;
    b.json()["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_1"] =
        b.AddFloats({0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}, "VEC3");
    Scene scene;
    std::string error;
    EXPECT_FALSE(LoadGltf(b.WriteGltf(dir, "vec3.gltf"), &scene, nullptr, &error));
    EXPECT_TRUE(testing::OneLine(error)) << error;
    EXPECT_NE(error.find("TEXCOORD_1"), std::string::npos) << error;
    EXPECT_NE(error.find("expected VEC2"), std::string::npos) << error;

    b.json()["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_1"] = 99;
    EXPECT_FALSE(LoadGltf(b.WriteGltf(dir, "range.gltf"), &scene, nullptr, &error));
    EXPECT_TRUE(testing::OneLine(error)) << error;
    EXPECT_NE(error.find("TEXCOORD_1: accessor 99 out of range"), std::string::npos) << error;
}

TEST(GltfTexCoord1, NormalMapOnTexCoord1GetsTangentsAndKeepsBothSets) {
    TempDir dir;
    GltfBuilder b = TexturedQuad(dir);
    // TEXCOORD_1 whose two triangles have opposite UV orientation: tangent generation splits
    // the shared vertices 0 and 2, and the copies must carry TEXCOORD_0 along.
    int uv1 = b.AddFloats({0, 1, 1, 1, 1, 0, 2, 1}, "VEC2");
    b.json()["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_1"] = uv1;
    b.json()["materials"][0]["normalTexture"] = {{"index", 0}, {"texCoord", 1}};
    Scene s = Load(b.WriteGltf(dir, "normal1.gltf"));
    const Mesh& m = s.meshes[0];
    ASSERT_GT(m.positions.size(), 4u);  // split
    EXPECT_EQ(m.texCoords0.size(), m.positions.size());
    EXPECT_EQ(m.texCoords1.size(), m.positions.size());
    EXPECT_EQ(m.tangents.size(), m.positions.size());
    const std::vector<glm::vec2> uv0 = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};
    const std::vector<glm::vec3> corners = {{0, 0, -2}, {1, 0, -2}, {1, 1, -2}, {0, 1, -2}};
    for (size_t v = 0; v < m.positions.size(); ++v)
        for (size_t k = 0; k < 4; ++k)
            if (glm::length(m.positions[v] - corners[k]) < 1e-6f)
                ExpectNear2(m.texCoords0[v], uv0[k]);
}

}  // namespace
}  // namespace tessera::renderer
