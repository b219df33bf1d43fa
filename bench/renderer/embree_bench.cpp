// Embree's per-ray cost on the shipped Cornell box under the configurations that matter when
// comparing tessera with Mitsuba 3: tessera builds with RTC_SCENE_FLAG_ROBUST +
// RTC_BUILD_QUALITY_MEDIUM and traces single rays; Mitsuba 3 (llvm variant) builds with
// RTC_SCENE_FLAG_NONE + RTC_BUILD_QUALITY_HIGH and traces 16-wide packets. Raw Embree 3 API
// (not EmbreeScene), so that flags and quality can vary; everything else (one device, one
// triangle geometry per mesh, FTZ/DAZ) is as in embree_scene.cpp.
//
// Ray sets (fixed seed, built once):
// - camera:  coherent primary rays from a point in front of the box's opening through a
//   1024^2 grid spanning the box, in 4 x 4 pixel blocks (16 consecutive rays are neighbours).
//   In the shipped file the box spans z in [-11.04, -9.01] with its back wall at the low end,
//   so the opening faces +z and the eye sits at z > bounds.hi.z looking towards -z.
// - diffuse: incoherent secondary rays: origins uniform by area on all triangles, offset
//   1e-4 x scene diagonal along the normal side facing the bounds centre, cosine directions.
// - shadow:  the diffuse origins to uniform points on the emissive triangles, tfar = 0.999 x
//   the distance (occlusion queries).
#include <benchmark/benchmark.h>
#include <embree3/rtcore.h>

#include <cmath>
#include <cstdlib>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "tessera/renderer/embree_scene.h"
#include "tessera/renderer/gltf_loader.h"
#include "tessera/renderer/scene.h"
#include "tessera/tiling/lattice_hash.h"

namespace tr = tessera::renderer;

namespace {

constexpr int kGrid = 1024;            // camera rays: kGrid^2
constexpr size_t kRays = size_t(1) << 20;  // diffuse and shadow rays
constexpr float kPi = 3.14159265358979f;

struct BenchRay {
    glm::vec3 o, d;
    float tfar;
};

struct Tri {
    glm::vec3 p0, p1, p2;
    float area;
    bool emissive;
};

// Cornell box, flattened to triangles, and the three ray sets.
struct Data {
    std::string error;
    tr::Scene scene;
    std::vector<BenchRay> camera, diffuse, shadow;
};

// splitmix64 (tiling::MixBits of a Weyl sequence) -> [0, 1) floats: deterministic.
struct Rng {
    uint64_t s;
    float Next() {
        return float(tessera::tiling::MixBits(s += 0x9E3779B97F4A7C15ull) >> 40) *
               (1.0f / 16777216.0f);
    }
};

// Index of the triangle whose cumulative area interval contains u * total.
size_t PickByArea(const std::vector<double>& cdf, float u) {
    double x = double(u) * cdf.back();
    size_t lo = 0, hi = cdf.size() - 1;
    while (lo < hi) {
        size_t mid = (lo + hi) / 2;
        if (cdf[mid] <= x) lo = mid + 1;
        else hi = mid;
    }
    return lo;
}

glm::vec3 SampleTriangle(const Tri& t, float u1, float u2) {
    float s = std::sqrt(u1);
    return (1.0f - s) * t.p0 + s * (1.0f - u2) * t.p1 + s * u2 * t.p2;
}

std::vector<double> AreaCdf(const std::vector<Tri>& tris, bool emissiveOnly) {
    std::vector<double> cdf;
    double sum = 0.0;
    for (const Tri& t : tris) {
        if (!emissiveOnly || t.emissive) sum += t.area;
        cdf.push_back(sum);
    }
    return cdf;
}

const Data& GetData() {
    static const Data data = [] {
        Data d;
        std::vector<std::string> warnings;
        if (!tr::LoadGltf(TESSERA_SCENES_DIR "/cornell-box/cornell_box.gltf", &d.scene,
                          &warnings, &d.error))
            return d;
        std::vector<Tri> tris;
        tr::Bounds3f b;
        for (const tr::Mesh& m : d.scene.meshes) {
            bool emissive = m.material >= 0 &&
                            glm::any(glm::greaterThan(d.scene.materials[m.material].emissiveFactor,
                                                      glm::vec3(0.0f)));
            for (const glm::vec3& p : m.positions) b.Extend(p);
            for (size_t t = 0; t < m.TriangleCount(); ++t) {
                Tri tri{m.positions[m.indices[3 * t]], m.positions[m.indices[3 * t + 1]],
                        m.positions[m.indices[3 * t + 2]], 0.0f, emissive};
                tri.area = 0.5f * glm::length(glm::cross(tri.p1 - tri.p0, tri.p2 - tri.p0));
                tris.push_back(tri);
            }
        }
        if (tris.empty()) {
            d.error = "no triangles in the Cornell box";
            return d;
        }
        const glm::vec3 centre = 0.5f * (b.lo + b.hi), ext = b.hi - b.lo;
        const float diag = glm::length(ext);

        // Camera: pinhole 1.5 box widths in front of the opening (z = hi.z), grid on the
        // opening's plane spanning the bounds in x and y inset by 2% (the left wall is
        // slanted: rays at the very edge would pass outside it), so every ray enters the box.
        glm::vec3 eye(centre.x, centre.y, b.hi.z + 1.5f * std::max(ext.x, ext.y));
        const glm::vec3 lo = b.lo + 0.02f * ext, span = 0.96f * ext;
        d.camera.reserve(size_t(kGrid) * kGrid);
        for (int by = 0; by < kGrid; by += 4)
            for (int bx = 0; bx < kGrid; bx += 4)
                for (int y = by; y < by + 4; ++y)
                    for (int x = bx; x < bx + 4; ++x) {
                        glm::vec3 target(lo.x + (x + 0.5f) / kGrid * span.x,
                                         lo.y + span.y - (y + 0.5f) / kGrid * span.y, b.hi.z);
                        d.camera.push_back({eye, glm::normalize(target - eye),
                                            std::numeric_limits<float>::infinity()});
                    }

        // Diffuse and shadow rays share the origins (as in a path tracer's next-event step).
        std::vector<double> all = AreaCdf(tris, false), lights = AreaCdf(tris, true);
        if (lights.back() <= 0.0) {
            d.error = "no emissive triangles in the Cornell box";
            return d;
        }
        Rng rng{20240607};
        d.diffuse.reserve(kRays);
        d.shadow.reserve(kRays);
        for (size_t i = 0; i < kRays; ++i) {
            const Tri& t = tris[PickByArea(all, rng.Next())];
            float u1 = rng.Next(), u2 = rng.Next();
            glm::vec3 p = SampleTriangle(t, u1, u2);
            glm::vec3 n = glm::normalize(glm::cross(t.p1 - t.p0, t.p2 - t.p0));
            if (glm::dot(n, centre - p) < 0.0f) n = -n;
            glm::vec3 o = p + 1e-4f * diag * n;
            // Cosine-weighted hemisphere about n (Malley: disk point lifted to the sphere).
            glm::vec3 a = std::abs(n.x) > 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
            glm::vec3 s = glm::normalize(glm::cross(n, a)), tt = glm::cross(n, s);
            float r = std::sqrt(rng.Next()), phi = 2.0f * kPi * rng.Next();
            glm::vec3 dir = r * std::cos(phi) * s + r * std::sin(phi) * tt +
                            std::sqrt(std::max(0.0f, 1.0f - r * r)) * n;
            d.diffuse.push_back({o, glm::normalize(dir), std::numeric_limits<float>::infinity()});
            const Tri& l = tris[PickByArea(lights, rng.Next())];
            float v1 = rng.Next(), v2 = rng.Next();
            glm::vec3 to = SampleTriangle(l, v1, v2) - o;
            float dist = glm::length(to);
            d.shadow.push_back({o, dist > 0.0f ? to / dist : n, 0.999f * dist});
        }
        return d;
    }();
    return data;
}

RTCDevice Device() {
    // One per process, as in tessera; EMBREE_BENCH_CONFIG (e.g. "isa=avx2") is passed to
    // rtcNewDevice to compare Embree's ISA choices.
    static RTCDevice device = rtcNewDevice(std::getenv("EMBREE_BENCH_CONFIG"));
    return device;
}

// A raw Embree scene of the Cornell box with the given flags and build quality.
class RawScene {
  public:
    RawScene(const tr::Scene& scene, RTCSceneFlags flags, RTCBuildQuality quality) {
        scene_ = rtcNewScene(Device());
        rtcSetSceneFlags(scene_, flags);
        rtcSetSceneBuildQuality(scene_, quality);
        for (const tr::Mesh& m : scene.meshes) {
            if (m.TriangleCount() == 0) continue;
            RTCGeometry g = rtcNewGeometry(Device(), RTC_GEOMETRY_TYPE_TRIANGLE);
            rtcSetGeometryBuildQuality(g, quality);
            auto* vb = static_cast<float*>(rtcSetNewGeometryBuffer(
                g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                m.positions.size()));
            auto* ib = static_cast<uint32_t*>(rtcSetNewGeometryBuffer(
                g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(uint32_t),
                m.TriangleCount()));
            for (size_t i = 0; i < m.positions.size(); ++i)
                for (int k = 0; k < 3; ++k) vb[3 * i + k] = m.positions[i][k];
            for (size_t i = 0; i < m.indices.size(); ++i) ib[i] = m.indices[i];
            rtcCommitGeometry(g);
            rtcAttachGeometry(scene_, g);
            rtcReleaseGeometry(g);
        }
        rtcCommitScene(scene_);
        ok_ = rtcGetDeviceError(Device()) == RTC_ERROR_NONE;
    }
    ~RawScene() { rtcReleaseScene(scene_); }
    RawScene(const RawScene&) = delete;
    RawScene& operator=(const RawScene&) = delete;
    RTCScene Get() const { return scene_; }
    bool Ok() const { return ok_; }

  private:
    RTCScene scene_;
    bool ok_ = false;
};

enum class RaySet { Camera, Diffuse, Shadow };
enum class Query { Intersect1, Intersect8, Intersect16, Occluded1, Occluded8, Occluded16 };
const char* kRaySetNames[] = {"camera", "diffuse", "shadow"};
const char* kQueryNames[] = {"Intersect1", "Intersect8", "Intersect16",
                             "Occluded1",  "Occluded8",  "Occluded16"};

// Packets of W rays (RTCRayHit8 / RTCRayHit16 and their queries): the rays i .. i + W - 1.
template <int W> struct Packet;
template <> struct Packet<8> {
    using RayHit = RTCRayHit8;
    using Ray = RTCRay8;
    static void Intersect(const int* v, RTCScene s, RTCIntersectContext* c, RayHit* r) {
        rtcIntersect8(v, s, c, r);
    }
    static void Occluded(const int* v, RTCScene s, RTCIntersectContext* c, Ray* r) {
        rtcOccluded8(v, s, c, r);
    }
};
template <> struct Packet<16> {
    using RayHit = RTCRayHit16;
    using Ray = RTCRay16;
    static void Intersect(const int* v, RTCScene s, RTCIntersectContext* c, RayHit* r) {
        rtcIntersect16(v, s, c, r);
    }
    static void Occluded(const int* v, RTCScene s, RTCIntersectContext* c, Ray* r) {
        rtcOccluded16(v, s, c, r);
    }
};

template <int W, typename R>
void FillPacketRay(const std::vector<BenchRay>& rays, size_t i, int* valid, R* ray) {
    for (int k = 0; k < W; ++k) {
        const BenchRay& r = rays[i + size_t(k)];
        valid[k] = -1;
        ray->org_x[k] = r.o.x, ray->org_y[k] = r.o.y, ray->org_z[k] = r.o.z;
        ray->dir_x[k] = r.d.x, ray->dir_y[k] = r.d.y, ray->dir_z[k] = r.d.z;
        ray->tnear[k] = 0.0f, ray->tfar[k] = r.tfar, ray->time[k] = 0.0f;
        ray->mask[k] = 0xFFFFFFFFu, ray->id[k] = unsigned(k), ray->flags[k] = 0;
    }
}

template <int W>
void IntersectPackets(const std::vector<BenchRay>& rays, RTCScene scene,
                      RTCIntersectContext* context, double* sumT, size_t* hits) {
    for (size_t i = 0; i < rays.size(); i += W) {
        alignas(64) int valid[W];
        alignas(64) typename Packet<W>::RayHit rh;
        FillPacketRay<W>(rays, i, valid, &rh.ray);
        for (int k = 0; k < W; ++k) {
            rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
            rh.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
        }
        Packet<W>::Intersect(valid, scene, context, &rh);
        for (int k = 0; k < W; ++k)
            if (rh.hit.geomID[k] != RTC_INVALID_GEOMETRY_ID) *sumT += rh.ray.tfar[k], ++*hits;
    }
}

template <int W>
void OccludedPackets(const std::vector<BenchRay>& rays, RTCScene scene,
                     RTCIntersectContext* context, size_t* hits) {
    for (size_t i = 0; i < rays.size(); i += W) {
        alignas(64) int valid[W];
        alignas(64) typename Packet<W>::Ray ray;
        FillPacketRay<W>(rays, i, valid, &ray);
        Packet<W>::Occluded(valid, scene, context, &ray);
        for (int k = 0; k < W; ++k) *hits += ray.tfar[k] < 0.0f;
    }
}

// Args: flags (0 ROBUST, 1 NONE), quality (0 MEDIUM, 1 HIGH), ray set.
void BM_Embree(benchmark::State& state, Query query) {
    tr::EnableFlushDenormals();
    const Data& data = GetData();
    if (!data.error.empty()) {
        state.SkipWithError(data.error.c_str());
        return;
    }
    bool robust = state.range(0) == 0, medium = state.range(1) == 0;
    auto set = static_cast<RaySet>(state.range(2));
    const std::vector<BenchRay>& rays = set == RaySet::Camera    ? data.camera
                                        : set == RaySet::Diffuse ? data.diffuse
                                                                 : data.shadow;
    state.SetLabel(std::string(kRaySetNames[int(set)]) + (robust ? " robust" : " none") +
                   (medium ? "/medium " : "/high ") + kQueryNames[int(query)]);
    RawScene scene(data.scene, robust ? RTC_SCENE_FLAG_ROBUST : RTC_SCENE_FLAG_NONE,
                   medium ? RTC_BUILD_QUALITY_MEDIUM : RTC_BUILD_QUALITY_HIGH);
    if (!scene.Ok()) {
        state.SkipWithError("Embree scene build failed");
        return;
    }
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    const size_t n = rays.size();  // a multiple of 16
    double sumT = 0.0;             // checksum of hit distances
    size_t hits = 0;               // hits or occluded rays, last iteration
    for (auto _ : state) {
        sumT = 0.0;
        hits = 0;
        switch (query) {
        case Query::Intersect1:
            for (size_t i = 0; i < n; ++i) {
                const BenchRay& r = rays[i];
                RTCRayHit rh;
                rh.ray.org_x = r.o.x, rh.ray.org_y = r.o.y, rh.ray.org_z = r.o.z;
                rh.ray.dir_x = r.d.x, rh.ray.dir_y = r.d.y, rh.ray.dir_z = r.d.z;
                rh.ray.tnear = 0.0f, rh.ray.tfar = r.tfar, rh.ray.time = 0.0f;
                rh.ray.mask = 0xFFFFFFFFu, rh.ray.id = 0, rh.ray.flags = 0;
                rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
                rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
                rtcIntersect1(scene.Get(), &context, &rh);
                if (rh.hit.geomID != RTC_INVALID_GEOMETRY_ID) sumT += rh.ray.tfar, ++hits;
            }
            break;
        case Query::Intersect8: IntersectPackets<8>(rays, scene.Get(), &context, &sumT, &hits); break;
        case Query::Intersect16: IntersectPackets<16>(rays, scene.Get(), &context, &sumT, &hits); break;
        case Query::Occluded1:
            for (size_t i = 0; i < n; ++i) {
                const BenchRay& r = rays[i];
                RTCRay ray;
                ray.org_x = r.o.x, ray.org_y = r.o.y, ray.org_z = r.o.z;
                ray.dir_x = r.d.x, ray.dir_y = r.d.y, ray.dir_z = r.d.z;
                ray.tnear = 0.0f, ray.tfar = r.tfar, ray.time = 0.0f;
                ray.mask = 0xFFFFFFFFu, ray.id = 0, ray.flags = 0;
                rtcOccluded1(scene.Get(), &context, &ray);
                hits += ray.tfar < 0.0f;  // Embree sets tfar = -inf on a hit
            }
            break;
        case Query::Occluded8: OccludedPackets<8>(rays, scene.Get(), &context, &hits); break;
        case Query::Occluded16: OccludedPackets<16>(rays, scene.Get(), &context, &hits); break;
        }
        benchmark::DoNotOptimize(sumT);
        benchmark::DoNotOptimize(hits);
    }
    state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(n));
    // Sanity figures: camera rays should all hit, shadow rays should be mostly unoccluded.
    state.counters["hit_fraction"] = double(hits) / double(n);
    if (query == Query::Intersect1 || query == Query::Intersect8 || query == Query::Intersect16)
        state.counters["mean_t"] = hits ? sumT / double(hits) : 0.0;
}

void Configurations(benchmark::internal::Benchmark* b, std::vector<int64_t> sets) {
    b->ArgNames({"none", "high", "set"})->ArgsProduct({{0, 1}, {0, 1}, sets});
    b->Unit(benchmark::kMillisecond);
}

BENCHMARK_CAPTURE(BM_Embree, Intersect1, Query::Intersect1)
    ->Apply([](benchmark::internal::Benchmark* b) { Configurations(b, {0, 1}); });
BENCHMARK_CAPTURE(BM_Embree, Intersect8, Query::Intersect8)
    ->Apply([](benchmark::internal::Benchmark* b) { Configurations(b, {0, 1}); });
BENCHMARK_CAPTURE(BM_Embree, Intersect16, Query::Intersect16)
    ->Apply([](benchmark::internal::Benchmark* b) { Configurations(b, {0, 1}); });
BENCHMARK_CAPTURE(BM_Embree, Occluded1, Query::Occluded1)
    ->Apply([](benchmark::internal::Benchmark* b) { Configurations(b, {2}); });
BENCHMARK_CAPTURE(BM_Embree, Occluded8, Query::Occluded8)
    ->Apply([](benchmark::internal::Benchmark* b) { Configurations(b, {2}); });
BENCHMARK_CAPTURE(BM_Embree, Occluded16, Query::Occluded16)
    ->Apply([](benchmark::internal::Benchmark* b) { Configurations(b, {2}); });

}  // namespace

BENCHMARK_MAIN();
