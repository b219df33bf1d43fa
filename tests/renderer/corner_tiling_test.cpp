// TESSERA_corner_tiling (docs/textures.md): the shipped demo scene loads (the extension is
// accepted when required), material lookups go through the tiling into the packing texture
// (with KHR_texture_transform before it, and the footprint scaled by X / W), bad values are one
// line naming the material, and a corner-tiled render is the same for any thread count.
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <set>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "test_scenes.h"
#include "tessera/renderer/gltf_loader.h"
#include "tessera/renderer/material.h"
#include "tessera/tiling/deterministic_coloring.h"
#include "tessera/tiling/packing.h"
#include "tessera/tiling/tile_texture.h"

namespace tessera::renderer {
namespace {

using testing::AddMaterial;
using testing::AddQuad;
using testing::Matte;

const std::string kDemo = std::string(TESSERA_SCENES_DIR) + "/corner-tiled-ground/";

TEST(CornerTiling, TheShippedDemoLoadsWithTheRequiredExtension) {
    Scene scene;
    std::vector<std::string> warnings;
    std::string error;
    ASSERT_TRUE(LoadGltf(kDemo + "corner_tiled_ground.gltf", &scene, &warnings, &error)) << error;
    for (const std::string& w : warnings) EXPECT_EQ(w.find("TESSERA"), std::string::npos) << w;
    const Material& ground = scene.materials[0];
    ASSERT_TRUE(ground.baseColorTexture.cornerTiling);
    EXPECT_EQ(ground.baseColorTexture.cornerTiling->tilesX(), 400);
    EXPECT_EQ(scene.textures[size_t(ground.baseColorTexture.texture)].wrapS,
              TextureImage::Wrap::Repeat);
}

// A unit quad whose base colour is a 2 x 2-texel-per-tile "packing texture" of the complete
// C = 2 packing in which every tile is a constant colour: its tile index / 16.
struct TiledQuad {
    Scene scene;
    tiling::Packing packing;
    std::shared_ptr<tiling::TileTextureMap> map = std::make_shared<tiling::TileTextureMap>();
    explicit TiledQuad(const TextureTransform& transform) {
        std::string error;
        EXPECT_TRUE(tiling::ReadPacking(std::string(TESSERA_DATA_DIR) + "/packings/complete_c2.txt",
                                        &packing, &error)) << error;
        TextureImage tex;
        tex.width = packing.width * 2;
        tex.height = packing.height * 2;
        for (int y = 0; y < tex.height; ++y)
            for (int x = 0; x < tex.width; ++x)
                tex.texels.push_back(glm::vec4(
                    float(packing.rows[size_t(y / 2) * size_t(packing.width) + size_t(x / 2)]) / 16.0f));
        scene.textures.push_back(tex);
        tiling::DeterministicColoring h;
        EXPECT_TRUE(tiling::DeterministicColoring::Create(2, 8, 8, &h, &error));
        EXPECT_TRUE(tiling::TileTextureMap::ForColorFunction(packing, h, 8, 8, map.get(), &error));
        Material m = Matte(glm::vec3(1.0f));
        m.baseColorTexture.texture = 0;
        m.baseColorTexture.transform = transform;
        m.baseColorTexture.cornerTiling = map;
        AddQuad(&scene, {0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, AddMaterial(&scene, m));
        scene.meshes[0].texCoords0 = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};
    }
    float Albedo(glm::vec2 uv, const SurfaceDifferentials* dp = nullptr) const {
        MaterialSet materials(scene);
        Triangle tri;
        tri.p0 = scene.meshes[0].positions[0];
        tri.p1 = scene.meshes[0].positions[2];
        tri.p2 = scene.meshes[0].positions[3];
        tri.n = glm::vec3(0, 0, 1);
        tri.index = 1;
        tri.material = 0;
        SurfaceHit hit;
        hit.b = glm::vec3(uv.y, uv.x, 1.0f - uv.x - uv.y);
        hit.ng = tri.n;
        hit.p = hit.b.x * tri.p0 + hit.b.y * tri.p1 + hit.b.z * tri.p2;
        ShadingPoint sp;
        materials.Shade(hit, tri, dp, &sp);
        return sp.albedo.g;
    }
};

TEST(CornerTiling, LookupsShowTheTileTheTilingPutsThere) {
    TiledQuad q{TextureTransform{}};
    for (int ty = 0; ty < 8; ++ty)
        for (int tx = 0; tx < 8; ++tx) {
            // glTF v runs downwards: tile row ty (y up) is at v in [1 - (ty + 1) / 8, 1 - ty / 8).
            const glm::vec2 uv((tx + 0.3f) / 8.0f, 1.0f - (ty + 0.6f) / 8.0f);
            EXPECT_FLOAT_EQ(q.Albedo(uv), float(q.map->TileAt(tx, ty)) / 16.0f) << tx << ", " << ty;
        }
    // KHR_texture_transform comes first: offset (0.25, 0) moves the tiling two tiles left.
    TextureTransform shift;
    shift.offset = glm::vec2(0.25f, 0.0f);
    TiledQuad s{shift};
    EXPECT_FLOAT_EQ(s.Albedo({0.3f / 8.0f, 1.0f - 0.6f / 8.0f}), float(s.map->TileAt(2, 0)) / 16.0f);
    // The footprint is scaled by X / W = 8 / 4: a step of 1/16 of the quad is half a tile,
    // one texel of the 2 x 2-texel tiles, times 2 = LOD 1, where each tile is one texel.
    SurfaceDifferentials dp{glm::vec3(1.0f / 32.0f, 0.0f, 0.0f), glm::vec3(0.0f)};
    const glm::vec2 centre(2.5f / 8.0f, 1.0f - 3.5f / 8.0f);
    EXPECT_FLOAT_EQ(q.Albedo(centre, &dp), float(q.map->TileAt(2, 3)) / 16.0f);
}

std::string Slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

TEST(CornerTiling, BadValuesAreOneLineNamingTheMaterial) {
    const nlohmann::json demo = nlohmann::json::parse(Slurp(kDemo + "corner_tiled_ground.gltf"));
    struct Case {
        const char* key;
        nlohmann::json value;
        const char* expect;
    };
    const Case cases[] = {
        {"tiles", {0, 5}, "tiles must be [X, Y]"},
        {"tiles", "many", "tiles must be [X, Y]"},
        {"method", "sideways", "method 'sideways'"},
        {"packing", "no-such-packing.txt", "no such file"},
        {"packing", "ground.bin", "packing:"},
        {"colors", 5, "colors 5 but the packing has 3"},
        {"set", "compact", "set 'compact' but the packing is complete"},
        {"seed", -1, "seed must be an integer"},
        {"bogus", 1, "unknown member 'bogus'"},
        {"method", "semistochastic", "needs rho"},
    };
    for (const Case& c : cases) {
        nlohmann::json doc = demo;
        doc["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["extensions"]
           ["TESSERA_corner_tiling"][c.key] = c.value;
        const std::string path = kDemo + ".test-bad-" + std::to_string(::getpid()) + ".gltf";
        std::ofstream(path) << doc.dump();
        Scene scene;
        std::string error;
        const bool ok = LoadGltf(path, &scene, nullptr, &error);
        std::filesystem::remove(path);
        EXPECT_FALSE(ok) << c.key;
        EXPECT_EQ(error.find('\n'), std::string::npos) << error;
        EXPECT_NE(error.find("material 0 'ground' baseColorTexture TESSERA_corner_tiling: "),
                  std::string::npos) << error;
        EXPECT_NE(error.find(c.expect), std::string::npos) << error;
    }
}

TEST(CornerTiling, SemiStochasticReadsItsRhoImage) {
    nlohmann::json doc = nlohmann::json::parse(Slurp(kDemo + "corner_tiled_ground.gltf"));
    auto& ext = doc["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["extensions"]
                   ["TESSERA_corner_tiling"];
    ext["method"] = "semistochastic";
    ext["rho"] = "../../data/exemplars/ground1.png";  // any grey image: a colour ramp
    ext["tiles"] = {40, 30};
    const std::string path = kDemo + ".test-rho-" + std::to_string(::getpid()) + ".gltf";
    std::ofstream(path) << doc.dump();
    Scene scene;
    std::string error;
    const bool ok = LoadGltf(path, &scene, nullptr, &error);
    std::filesystem::remove(path);
    ASSERT_TRUE(ok) << error;
    const auto& map = scene.materials[0].baseColorTexture.cornerTiling;
    ASSERT_TRUE(map);
    EXPECT_EQ(map->tilesX(), 40);
    // Every tile is one of the complete set's, and the tiling is not a single tile repeated.
    std::set<int32_t> seen;
    for (int y = 0; y < 30; ++y)
        for (int x = 0; x < 40; ++x) seen.insert(map->TileAt(x, y));
    EXPECT_GT(seen.size(), 3u);
}

// A grey image of w x 1 pixels, 8 bit, written with OpenImageIO.
void WriteGrey(const std::string& path, const std::vector<float>& values) {
    auto out = OIIO::ImageOutput::create(path);
    ASSERT_TRUE(out);
    OIIO::ImageSpec spec(int(values.size()), 1, 1, OIIO::TypeDesc::UINT8);
    ASSERT_TRUE(out->open(path, spec));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, values.data()));
    out->close();
}

TEST(CornerTiling, PrunedPackingsTakeSemiStochasticTilingsTheyHold) {
    // The shipped pruned packing of C = 4 without the pair 0-3 (what a left-to-right colour
    // ramp needs), a semi-stochastic tiling over a ramp rho, and a rho with a hard step from
    // colour 0 to colour 3, which lets the excluded pair meet.
    nlohmann::json doc = nlohmann::json::parse(Slurp(kDemo + "corner_tiled_ground.gltf"));
    auto& ext = doc["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["extensions"]
                   ["TESSERA_corner_tiling"];
    const std::string tag = std::to_string(::getpid());
    const std::string ramp = ".test-ramp-" + tag + ".png", step = ".test-step-" + tag + ".png";
    std::vector<float> values(64);
    for (size_t i = 0; i < values.size(); ++i) values[i] = float(i) / 63.0f;
    WriteGrey(kDemo + ramp, values);
    for (size_t i = 0; i < values.size(); ++i) values[i] = i < 32 ? 0.0f : 1.0f;
    WriteGrey(kDemo + step, values);
    ext = {{"packing", "../../data/pruned-packings/pruned_c4_0-3.txt"}, {"tiles", {24, 8}},
           {"method", "semistochastic"}, {"rho", ramp}, {"seed", 2}, {"colors", 4},
           {"set", "pruned"}};
    auto load = [&](const nlohmann::json& d, Scene* scene, std::string* error) {
        const std::string path = kDemo + ".test-pruned-" + tag + ".gltf";
        std::ofstream(path) << d.dump();
        const bool ok = LoadGltf(path, scene, nullptr, error);
        std::filesystem::remove(path);
        return ok;
    };
    Scene scene;
    std::string error;
    const bool ok = load(doc, &scene, &error);
    tiling::Packing packing;
    ASSERT_TRUE(tiling::ReadPacking(std::string(TESSERA_DATA_DIR) +
                                        "/pruned-packings/pruned_c4_0-3.txt",
                                    &packing, &error)) << error;
    const tiling::TileSet set = tiling::TileSetOfPacking(packing);
    EXPECT_EQ(set.size(), 146);  // M_1 for C = 4
    if (ok) {
        const auto& map = scene.materials[0].baseColorTexture.cornerTiling;
        ASSERT_TRUE(map);
        std::set<int32_t> seen;
        for (int y = 0; y < 8; ++y)
            for (int x = 0; x < 24; ++x) {
                const tiling::TileTextureCoord c =
                    map->Lookup((x + 0.5) / 24, (y + 0.5) / 8, tiling::TexCoordAxis::YUp);
                EXPECT_TRUE(set.Contains(c.tile));
                EXPECT_EQ(packing.At(c.packingX, c.packingY), c.tile);
                seen.insert(c.tile);
            }
        EXPECT_GT(seen.size(), 20u);
    }
    EXPECT_TRUE(ok) << error;
    // The same packing with a direct colour function, and with a rho that lets 0 meet 3.
    nlohmann::json det = doc;
    det["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["extensions"]
       ["TESSERA_corner_tiling"]["method"] = "deterministic";
    EXPECT_FALSE(load(det, &scene, &error));
    EXPECT_NE(error.find("a pruned one takes semistochastic"), std::string::npos) << error;
    nlohmann::json bad = doc;
    bad["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["extensions"]
       ["TESSERA_corner_tiling"]["rho"] = step;
    EXPECT_FALSE(load(bad, &scene, &error));
    EXPECT_EQ(error.find('\n'), std::string::npos) << error;
    EXPECT_NE(error.find("material 0 'ground' baseColorTexture TESSERA_corner_tiling: rho: "),
              std::string::npos) << error;
    EXPECT_NE(error.find("which the packing does not hold"), std::string::npos) << error;
    std::filesystem::remove(kDemo + ramp);
    std::filesystem::remove(kDemo + step);
}

TEST(CornerTiling, RenderIsTheSameForAnyThreadCount) {
    Scene scene;
    std::string error;
    ASSERT_TRUE(LoadGltf(kDemo + "corner_tiled_ground.gltf", &scene, nullptr, &error)) << error;
    RenderOptions o;
    o.integratorOptions.maxDepth = 2;
    o.lights.background = glm::vec3(0.5f);
    o.threads = 1;
    const testing::Image a = testing::RenderImage(scene, o, "sobol", 2, 48, 27, 3);
    o.threads = 3;
    const testing::Image b = testing::RenderImage(scene, o, "sobol", 2, 48, 27, 3);
    ASSERT_EQ(a.pixels.size(), size_t(48 * 27));
    EXPECT_TRUE(a.pixels == b.pixels);
}

}  // namespace
}  // namespace tessera::renderer
