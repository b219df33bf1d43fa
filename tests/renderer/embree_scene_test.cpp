// The Embree scene: hits, occlusion, watertightness (no ray slips through a closed mesh's
// shared edges or vertices), and the robust ray-origin offset (rays spawned from a hit never
// re-hit their own surface, even far from the origin where a fixed epsilon fails).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "tessera/renderer/embree_scene.h"
#include "tessera/renderer/sampling.h"

namespace tessera::renderer {
namespace {

Mesh Quad(const glm::vec3& centre, float size, int material = -1) {
    Mesh m;
    float h = 0.5f * size;
    m.positions = {centre + glm::vec3(-h, -h, 0), centre + glm::vec3(h, -h, 0),
                   centre + glm::vec3(h, h, 0), centre + glm::vec3(-h, h, 0)};
    m.indices = {0, 1, 2, 0, 2, 3};
    m.material = material;
    return m;
}

TEST(EmbreeScene, HitAndMiss) {
    Scene scene;
    scene.meshes.push_back(Quad({0, 0, 0}, 2.0f));
    EmbreeScene accel;
    std::string error;
    ASSERT_TRUE(accel.Build(scene, &error)) << error;
    EXPECT_EQ(accel.Triangles().size(), 2u);
    Ray r;
    r.o = {0.2f, 0.3f, 5.0f};
    r.d = {0, 0, -1};
    SurfaceHit hit;
    ASSERT_TRUE(accel.Intersect(r, kInfinity, &hit));
    EXPECT_NEAR(hit.t, 5.0f, 1e-5f);
    EXPECT_NEAR(hit.p.x, 0.2f, 1e-5f);
    EXPECT_TRUE(hit.frontFace);
    EXPECT_NEAR(hit.ng.z, 1.0f, 1e-6f);
    EXPECT_TRUE(accel.Occluded(r, kInfinity));
    EXPECT_FALSE(accel.Occluded(r, 4.0f));
    r.o = {5.0f, 0.0f, 5.0f};
    EXPECT_FALSE(accel.Intersect(r, kInfinity, &hit));
    // From behind: back face, normal flipped to the ray's side.
    r.o = {0.1f, 0.1f, -3.0f};
    r.d = {0, 0, 1};
    ASSERT_TRUE(accel.Intersect(r, kInfinity, &hit));
    EXPECT_FALSE(hit.frontFace);
    EXPECT_NEAR(hit.ng.z, -1.0f, 1e-6f);
}

TEST(EmbreeScene, RejectsOutOfRangeIndices) {
    Scene scene;
    Mesh m = Quad({0, 0, 0}, 1.0f);
    m.indices[4] = 17;
    scene.meshes.push_back(m);
    EmbreeScene accel;
    std::string error;
    EXPECT_FALSE(accel.Build(scene, &error));
    EXPECT_NE(error.find("out of range"), std::string::npos) << error;
}

// A closed, indexed triangle mesh (an octahedron subdivided `levels` times and pushed onto a
// sphere; every edge shared by two triangles), away from the origin so that coordinates are
// not round numbers.
Mesh ClosedSphere(const glm::vec3& centre, float radius, int levels) {
    std::vector<glm::vec3> v = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    std::vector<uint32_t> t = {0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5};
    for (int l = 0; l < levels; ++l) {
        std::map<std::pair<uint32_t, uint32_t>, uint32_t> mid;
        auto midpoint = [&](uint32_t a, uint32_t b) {
            auto key = std::minmax(a, b);
            auto it = mid.find(key);
            if (it != mid.end()) return it->second;
            v.push_back(glm::normalize(v[a] + v[b]));
            return mid[key] = uint32_t(v.size() - 1);
        };
        std::vector<uint32_t> next;
        for (size_t i = 0; i < t.size(); i += 3) {
            uint32_t a = t[i], b = t[i + 1], c = t[i + 2];
            uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
            next.insert(next.end(), {a, ab, ca, ab, b, bc, ca, bc, c, ab, bc, ca});
        }
        t = std::move(next);
    }
    Mesh m;
    for (const glm::vec3& p : v) m.positions.push_back(centre + radius * p);
    m.indices = t;
    return m;
}

TEST(EmbreeScene, ClosedMeshIsWatertight) {
    // Rays from inside a closed mesh aimed exactly at its vertices and edge midpoints -- where
    // a non-watertight traversal slips between two triangles -- and at random points must all
    // hit it (closest hit and occlusion alike), as must rays from outside aimed at the same
    // points. Embree's RTC_SCENE_FLAG_ROBUST is what keeps this at zero (without it, a Cornell
    // box leaked 33 of 1M camera rays, docs/renderer-gltf.md).
    const glm::vec3 centre(3.7f, -1.3f, 5.1f);
    const float radius = 2.3f;
    Scene scene;
    scene.meshes.push_back(ClosedSphere(centre, radius, 4));
    EmbreeScene accel;
    std::string error;
    ASSERT_TRUE(accel.Build(scene, &error)) << error;
    const Mesh& m = scene.meshes[0];
    std::vector<glm::vec3> targets(m.positions.begin(), m.positions.end());
    for (size_t i = 0; i < m.indices.size(); i += 3)
        for (int k = 0; k < 3; ++k)
            targets.push_back(0.5f * (m.positions[m.indices[i + k]] + m.positions[m.indices[i + (k + 1) % 3]]));
    Pcg32 rng(11);
    for (int i = 0; i < 20000; ++i) {
        glm::vec2 u = rng.Next2D();
        targets.push_back(centre + radius * SampleUniformSphere(u));
    }
    int rays = 0, misses = 0, unoccluded = 0;
    for (const glm::vec3& target : targets) {
        for (int k = 0; k < 4; ++k) {
            // Origins inside (jittered about the centre) and outside (beyond the target).
            glm::vec3 jitter = 0.3f * radius * (glm::vec3(rng.NextFloat(), rng.NextFloat(), rng.NextFloat()) - 0.5f);
            Ray r;
            r.o = k < 2 ? centre + jitter : target + 2.0f * (target - centre) + jitter;
            r.d = glm::normalize(target - r.o);
            SurfaceHit hit;
            ++rays;
            if (!accel.Intersect(r, kInfinity, &hit)) ++misses;
            if (!accel.Occluded(r, kInfinity)) ++unoccluded;
        }
    }
    std::printf("%d rays at %zu vertices, edge midpoints and random points: %d misses, %d not "
                "occluded\n", rays, targets.size(), misses, unoccluded);
    EXPECT_EQ(misses, 0);
    EXPECT_EQ(unoccluded, 0);
}

TEST(EmbreeScene, SpawnedRaysDoNotSelfIntersect) {
    // A tilted quad far from the origin: with a fixed small epsilon, many reflected rays
    // re-hit the surface; the error-bound offset must make that never happen.
    for (float distance : {1.0f, 1e3f, 1e5f}) {
        Scene scene;
        Mesh m;
        glm::vec3 c(distance, -0.7f * distance, 0.3f * distance);
        glm::vec3 a = glm::normalize(glm::vec3(1.0f, 0.3f, 0.2f));
        glm::vec3 b = glm::normalize(glm::cross(a, glm::vec3(0.1f, 0.2f, 1.0f)));
        float s = 0.01f * distance + 1.0f;
        m.positions = {c - s * a - s * b, c + s * a - s * b, c + s * a + s * b, c - s * a + s * b};
        m.indices = {0, 1, 2, 0, 2, 3};
        scene.meshes.push_back(m);
        EmbreeScene accel;
        std::string error;
        ASSERT_TRUE(accel.Build(scene, &error)) << error;
        glm::vec3 n = accel.GetTriangle(0).n;
        Pcg32 rng(5);
        int selfHits = 0;
        for (int i = 0; i < 20000; ++i) {
            glm::vec2 u = rng.Next2D();
            glm::vec3 target = c + (u.x - 0.5f) * 1.6f * s * a + (u.y - 0.5f) * 1.6f * s * b;
            Ray r;
            r.o = target + n * (2.0f * s);
            r.d = glm::normalize(target - r.o + 0.3f * s * glm::vec3(rng.NextFloat() - 0.5f,
                                                                      rng.NextFloat() - 0.5f,
                                                                      rng.NextFloat() - 0.5f));
            SurfaceHit hit;
            if (!accel.Intersect(r, kInfinity, &hit)) continue;
            // Leave the surface on the incoming side, nearly tangentially.
            Frame f = Frame::FromZ(hit.ng);
            glm::vec3 local = SampleCosineHemisphere(rng.Next2D());
            local.z = std::max(local.z * 0.01f, 1e-6f);
            glm::vec3 dir = glm::normalize(f.FromLocal(local));
            Ray out;
            out.o = OffsetRayOrigin(hit.p, hit.pError, hit.ng, dir);
            out.d = dir;
            SurfaceHit again;
            if (accel.Intersect(out, kInfinity, &again)) ++selfHits;
        }
        EXPECT_EQ(selfHits, 0) << "distance " << distance;
    }
}

TEST(EmbreeScene, SpawnedRaysLeaveAxisAlignedPlaneThroughOrigin) {
    // On the plane z = 0 the interpolated z is exact (error 0); the offset must still lift
    // the origin off the plane far enough for Embree's test (a pure interpolation bound
    // leaves the origin on the plane and every grazing ray re-hits at t = 0).
    Scene scene;
    scene.meshes.push_back(Quad({0.3f, -0.2f, 0.0f}, 1.4f));
    EmbreeScene accel;
    std::string error;
    ASSERT_TRUE(accel.Build(scene, &error)) << error;
    Pcg32 rng(8);
    int selfHits = 0, hits = 0;
    for (int i = 0; i < 20000; ++i) {
        glm::vec2 u = rng.Next2D();
        Ray r;
        r.o = {0.3f + (u.x - 0.5f) * 1.2f, -0.2f + (u.y - 0.5f) * 1.2f, 1.0f};
        r.d = glm::normalize(glm::vec3(rng.NextFloat() - 0.5f, rng.NextFloat() - 0.5f, -2.0f));
        SurfaceHit hit;
        if (!accel.Intersect(r, kInfinity, &hit)) continue;
        ++hits;
        glm::vec3 local = SampleCosineHemisphere(rng.Next2D());
        local.z = std::max(local.z * 0.01f, 1e-6f);
        glm::vec3 dir = glm::normalize(Frame::FromZ(hit.ng).FromLocal(local));
        Ray out;
        out.o = OffsetRayOrigin(hit.p, hit.pError, hit.ng, dir);
        out.d = dir;
        SurfaceHit again;
        if (accel.Intersect(out, kInfinity, &again)) ++selfHits;
        EXPECT_FALSE(accel.Occluded(out, kInfinity));
    }
    EXPECT_GT(hits, 10000);
    EXPECT_EQ(selfHits, 0);
}

}  // namespace
}  // namespace tessera::renderer
