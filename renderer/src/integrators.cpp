#include "tessera/renderer/integrator.h"

#include <algorithm>
#include <cmath>

#include "tessera/renderer/sampling.h"

namespace tessera::renderer {

Integrator::~Integrator() = default;

namespace {

inline glm::vec2 Get2(samplers::Sampler& s) {
    samplers::Point2f p = s.Get2D();
    return {p.x, p.y};
}

// The lobe choice of a BSDF sample: one dimension, drawn only if the BSDF reads it (skipped
// otherwise, which leaves every later dimension, and so the image, as it was).
inline float LobeSample(const Bsdf& bsdf, samplers::Sampler& s) {
    if (bsdf.ChoosesLobe()) return s.Get1D();
    s.SkipDimensions(1);
    return 0.0f;
}

inline Ray SpawnRay(const SurfaceHit& hit, const glm::vec3& dir) {
    Ray r;
    r.o = OffsetRayOrigin(hit.p, hit.pError, hit.ng, dir);
    r.d = dir;
    return r;
}

// Shadow ray from a hit to a sampled light point (both ends offset off their surfaces).
bool Unoccluded(const EmbreeScene& accel, const SurfaceHit& hit, const LightSample& ls,
                RayCounts* rays) {
    ++rays->shadow;
    glm::vec3 o = OffsetRayOrigin(hit.p, hit.pError, hit.ng, ls.wi);
    Ray r;
    r.o = o;
    if (ls.infinite) {
        r.d = ls.wi;
        return !accel.Occluded(r, kInfinity);
    }
    glm::vec3 target = OffsetRayOrigin(ls.pLight, ls.pLightError, ls.nLight, o - ls.pLight);
    r.d = target - o;
    return !accel.Occluded(r, 1.0f - kShadowEpsilon);
}

void FillAovs(const Ray& ray, const SurfaceHit& hit, const ShadingPoint& sp, SampleAovs* aovs) {
    if (!aovs) return;
    aovs->albedo = sp.albedo;
    aovs->normal = sp.frame.n;
    aovs->depth = hit.t * glm::length(ray.d);
}

// One light sample at a hit, MIS-weighted against nB BSDF samples (nL light samples);
// the caller divides by nL.
// The receiver normal light selection may cull with (lights.h): none for a transmitting BSDF,
// which takes light from both sides.
inline glm::vec3 LightNormal(const SurfaceHit& hit, const ShadingPoint& sp) {
    return sp.bsdf.HasTransmission() ? glm::vec3(0.0f) : hit.ng;
}

// Whether a sampled direction (world wi, local wiL) may be followed from a hit with
// geometric normal ng (on the arrival side): a transmitting BSDF's geometric and shading sides
// must agree (reflection stays, transmission goes through); any other BSDF reflects only.
inline bool OnConsistentSide(const Bsdf& bsdf, const glm::vec3& wi, const glm::vec3& ng,
                             const glm::vec3& wiL) {
    if (!bsdf.HasTransmission()) return glm::dot(wi, ng) > 0.0f;
    return (glm::dot(wi, ng) > 0.0f) == (wiL.z > 0.0f);
}

// The absorption along a direction leaving a hit in a medium of absorption sigma: the same
// medium if the direction stays on the side the ray arrived from; through a refracting
// surface (a volume's boundary, normals out) the material's volume when entering at a front
// face and none when leaving at a back face; through a thin-walled one, unchanged.
glm::vec3 MediumAlong(const SceneContext& c, const SurfaceHit& hit, const ShadingPoint& sp,
                      const glm::vec3& sigma, bool crosses) {
    if (!crosses || sp.bsdf.ThinWalled()) return sigma;
    return hit.frontFace ? c.materials->Attenuation(c.accel->GetTriangle(hit.triangle).material)
                         : glm::vec3(0.0f);
}

// *lightDistance (if given) receives the distance to the light point (infinity for infinite
// lights) and *crosses whether the light is on the far side of the surface, for absorption
// along the shadow ray.
glm::vec3 SampleOneLight(const SceneContext& c, const SurfaceHit& hit, const ShadingPoint& sp,
                         const glm::vec3& woL, float uLight, glm::vec2 u, float nL, float nB,
                         RayCounts* rays, float* lightDistance = nullptr,
                         bool* crosses = nullptr) {
    LightSample ls;
    if (!c.lights->Sample(hit.p, LightNormal(hit, sp), uLight, u, &ls)) return glm::vec3(0.0f);
    glm::vec3 wiL = sp.frame.ToLocal(ls.wi);
    // The geometric and the shading side must agree (no light through the surface unless the
    // BSDF transmits it, and then only to the other side).
    if ((glm::dot(ls.wi, hit.ng) > 0.0f) != (wiL.z > 0.0f)) return glm::vec3(0.0f);
    if (wiL.z < 0.0f && !sp.bsdf.HasTransmission()) return glm::vec3(0.0f);
    if (lightDistance)
        *lightDistance = ls.infinite ? kInfinity : glm::length(ls.pLight - hit.p);
    if (crosses) *crosses = wiL.z < 0.0f;
    glm::vec3 f = sp.bsdf.Eval(woL, wiL);
    if (IsBlack(f)) return glm::vec3(0.0f);
    if (!Unoccluded(*c.accel, hit, ls, rays)) return glm::vec3(0.0f);
    glm::vec3 contribution = f * ls.L * (std::abs(wiL.z) / ls.pdf);
    if (ls.delta) return contribution;
    return contribution * PowerHeuristic(nL, ls.pdf, nB, sp.bsdf.Pdf(woL, wiL));
}

// Emission found by a BSDF-sampled ray (from `from` with geometric normal fromN, pdf
// bsdfPdf), MIS-weighted against nL light samples. Returns 0 if the ray hits nothing
// emissive. *next receives the hit.
glm::vec3 EmissionAlong(const SceneContext& c, const Ray& ray, const glm::vec3& from,
                        const glm::vec3& fromN, float bsdfPdf, float nB, float nL,
                        RayCounts* rays, bool* hitSomething, SurfaceHit* next) {
    ++rays->closest;
    if (!c.accel->Intersect(ray, kInfinity, next)) {
        *hitSomething = false;
        if (!c.lights->HasEnvironment()) return glm::vec3(0.0f);
        glm::vec3 le = c.lights->EnvironmentLe(ray.d);
        if (nL <= 0.0f) return le;
        return le * PowerHeuristic(nB, bsdfPdf, nL, c.lights->PdfEnvironment(ray.d));
    }
    *hitSomething = true;
    const Triangle& tri = c.accel->GetTriangle(next->triangle);
    if (tri.light < 0) return glm::vec3(0.0f);
    glm::vec3 le = c.materials->Emitted(*next, tri);
    if (IsBlack(le) || nL <= 0.0f) return le;
    return le * PowerHeuristic(nB, bsdfPdf, nL, c.lights->PdfTriangle(from, fromN, *next, tri));
}

// Direct lighting at a hit: nL light samples and nB BSDF samples, multi-sample MIS. sigma:
// the absorption of the volume the hit is in (Beer-Lambert along the light paths).
glm::vec3 DirectLighting(const SceneContext& c, const SurfaceHit& hit, const ShadingPoint& sp,
                         const glm::vec3& woL, int nL, int nB, samplers::Sampler& s,
                         RayCounts* rays, const glm::vec3& sigma = glm::vec3(0.0f)) {
    glm::vec3 L(0.0f);
    for (int i = 0; i < nL; ++i) {
        float uLight = s.Get1D();
        glm::vec2 u = Get2(s);
        float distance = 0.0f;
        bool crosses = false;
        glm::vec3 ld = SampleOneLight(c, hit, sp, woL, uLight, u, float(nL), float(nB), rays,
                                      &distance, &crosses);
        if (!IsBlack(ld)) {
            glm::vec3 m = MediumAlong(c, hit, sp, sigma, crosses);
            if (!IsBlack(m)) ld *= glm::exp(-m * distance);
        }
        L += ld / float(nL);
    }
    for (int i = 0; i < nB; ++i) {
        const float uLobe = LobeSample(sp.bsdf, s);
        glm::vec2 u = Get2(s);
        BsdfSample bs;
        if (!sp.bsdf.Sample(woL, uLobe, u, &bs)) continue;
        glm::vec3 wi = sp.frame.FromLocal(bs.wi);
        if (!OnConsistentSide(sp.bsdf, wi, hit.ng, bs.wi)) continue;
        bool hitSomething;
        SurfaceHit next;
        glm::vec3 le = EmissionAlong(c, SpawnRay(hit, wi), hit.p, LightNormal(hit, sp), bs.pdf,
                                     float(nB), float(nL), rays, &hitSomething, &next);
        if (!IsBlack(le)) {
            glm::vec3 m = MediumAlong(c, hit, sp, sigma, bs.wi.z < 0.0f);
            if (!IsBlack(m)) le *= hitSomething ? glm::exp(-m * next.t) : glm::vec3(0.0f);
        }
        if (!IsBlack(le)) L += bs.f * le * (std::abs(bs.wi.z) / (bs.pdf * float(nB)));
    }
    return L;
}

// The camera side of direct and igi at transmitting surfaces. pbrt-v3's direct-lighting
// integrator follows perfect specular reflection and transmission up to its maximum depth, so
// that glass shows what is behind it and in it; tessera's glass is a GGX interface of any
// roughness, so this follows the dielectric interface (KHR_materials_transmission, refracting
// or thin-walled) whatever its roughness: at each vertex, vertexLight(hit, sp, woL, sigma,
// followed, &acc) adds to acc the light the vertex reflects by the integrator's own estimate
// (at the first vertex acc is L, which holds what the caller found there: the sums are those
// of the integrators before they followed glass, bit for bit), and where
// the BSDF transmits (and fewer than maxScatterings were followed) one sample of the
// interface's share (Bsdf::SampleInterface; 1D + 2D sampler dimensions) continues the path
// to the surface seen through or in it. `followed` tells vertexLight that the interface's
// share of indirect light is this path's, not its own (igi gathers its virtual lights with
// the opaque part only there). Light from emitters hit by the continuation is not added: the
// vertex's direct lighting counted it, with MIS. Volumes absorb as in the path integrator.
// Surfaces without transmission draw no extra dimension: their images are unchanged.
template <class VertexLight>
glm::vec3 FollowInterfaces(const SceneContext& c, SurfaceHit hit, ShadingPoint sp,
                           glm::vec3 woL, int maxScatterings, samplers::Sampler& s,
                           RayCounts* rays, glm::vec3 L, VertexLight&& vertexLight) {
    glm::vec3 beta(1.0f), sigma(0.0f);
    for (int k = 0;; ++k) {
        const bool follow = k < maxScatterings && sp.bsdf.HasTransmission();
        if (k == 0) {
            vertexLight(hit, sp, woL, sigma, follow, &L);
        } else {
            glm::vec3 Lv(0.0f);
            vertexLight(hit, sp, woL, sigma, follow, &Lv);
            L += beta * Lv;
        }
        if (!follow) break;
        float uLobe = s.Get1D();
        glm::vec2 u = Get2(s);
        BsdfSample bs;
        if (!sp.bsdf.SampleInterface(woL, uLobe, u, &bs)) break;
        glm::vec3 wi = sp.frame.FromLocal(bs.wi);
        if (!OnConsistentSide(sp.bsdf, wi, hit.ng, bs.wi)) break;
        if (bs.wi.z < 0.0f && !sp.bsdf.ThinWalled()) {
            const Triangle& from = c.accel->GetTriangle(hit.triangle);
            sigma = hit.frontFace ? c.materials->Attenuation(from.material) : glm::vec3(0.0f);
        }
        beta *= bs.f * (std::abs(bs.wi.z) / bs.pdf);
        Ray ray = SpawnRay(hit, wi);
        ++rays->closest;
        if (!c.accel->Intersect(ray, kInfinity, &hit)) break;
        if (!IsBlack(sigma)) beta *= glm::exp(-sigma * (hit.t * glm::length(ray.d)));
        if (IsBlack(beta)) break;
        const Triangle& tri = c.accel->GetTriangle(hit.triangle);
        if (c.materials->IsUnlit(tri.material)) {  // not a light: no vertex counted it
            L += beta * c.materials->UnlitColor(hit, tri);
            break;
        }
        c.materials->Shade(hit, tri, &sp);
        woL = sp.frame.ToLocal(-ray.d);
    }
    return L;
}

// ---------------------------------------------------------------------------------------------

class PathIntegrator final : public Integrator {
  public:
    explicit PathIntegrator(const IntegratorOptions& o) : options_(o) {}
    std::string Name() const override { return "path"; }

    glm::vec3 Li(const Ray& cameraRay, samplers::Sampler& s, RayCounts* rays,
                 SampleAovs* aovs) const override {
        const SceneContext& c = ctx_;
        glm::vec3 L(0.0f), beta(1.0f);
        Ray ray = cameraRay;
        float prevPdf = 0.0f;
        glm::vec3 prevP(0.0f), prevN(0.0f);  // the previous vertex (for the light pmf)
        float etaScale = 1.0f;  // product of relative IORs crossed (radiance scales by 1/eta^2)
        glm::vec3 sigma(0.0f);  // absorption of the volume the ray travels in (0: none)
        for (int depth = 0;; ++depth) {
            SurfaceHit hit;
            ++rays->closest;
            if (!c.accel->Intersect(ray, kInfinity, &hit)) {
                if (c.lights->HasEnvironment()) {
                    glm::vec3 le = c.lights->EnvironmentLe(ray.d);
                    float w = depth == 0 ? 1.0f
                                         : PowerHeuristic(1.0f, prevPdf, 1.0f,
                                                          c.lights->PdfEnvironment(ray.d));
                    L += beta * le * w;
                }
                break;
            }
            // Beer-Lambert absorption inside a KHR_materials_volume mesh.
            if (!IsBlack(sigma)) beta *= glm::exp(-sigma * (hit.t * glm::length(ray.d)));
            const Triangle& tri = c.accel->GetTriangle(hit.triangle);
            if (c.materials->IsUnlit(tri.material)) {  // shows its colour, scatters nothing
                if (depth == 0 && aovs) aovs->albedo = c.materials->UnlitColor(hit, tri);
                L += beta * c.materials->UnlitColor(hit, tri);
                break;
            }
            if (tri.light >= 0) {
                glm::vec3 le = c.materials->Emitted(hit, tri);
                if (!IsBlack(le)) {
                    float w = depth == 0 ? 1.0f
                                         : PowerHeuristic(1.0f, prevPdf, 1.0f,
                                                          c.lights->PdfTriangle(prevP, prevN, hit, tri));
                    L += beta * le * w;
                }
            }
            if (depth >= options_.maxDepth) break;
            ShadingPoint sp;
            c.materials->Shade(hit, tri, &sp);
            if (depth == 0) FillAovs(ray, hit, sp, aovs);
            glm::vec3 woL = sp.frame.ToLocal(-ray.d);

            float uLight = s.Get1D();
            glm::vec2 uL = Get2(s);
            const float uLobe = LobeSample(sp.bsdf, s);
            glm::vec2 uB = Get2(s);
            // The BSDF sample does not depend on the light sample: taken first, its arithmetic
            // runs alongside the light sample's instead of after the shadow ray (the same
            // values from the same dimensions).
            BsdfSample bs;
            const bool scattered = sp.bsdf.Sample(woL, uLobe, uB, &bs);

            float lightDistance = 0.0f;
            bool crosses = false;
            glm::vec3 Ld = SampleOneLight(c, hit, sp, woL, uLight, uL, 1.0f, 1.0f, rays,
                                          &lightDistance, &crosses);
            if (!IsBlack(Ld)) {  // absorbed in the medium the shadow ray runs through
                glm::vec3 m = MediumAlong(c, hit, sp, sigma, crosses);
                if (!IsBlack(m)) Ld *= glm::exp(-m * lightDistance);
            }
            L += beta * Ld;

            if (!scattered) break;
            glm::vec3 wi = sp.frame.FromLocal(bs.wi);
            // The geometric side must agree with the shading side (reflection stays, a
            // transmitted direction goes through).
            if ((glm::dot(wi, hit.ng) > 0.0f) != (bs.wi.z > 0.0f)) break;
            if (bs.wi.z < 0.0f && !sp.bsdf.ThinWalled()) {
                // Refraction into or out of a volume: a closed mesh whose normals face out.
                sigma = hit.frontFace ? c.materials->Attenuation(tri.material) : glm::vec3(0.0f);
                etaScale *= bs.eta;
            }
            beta *= bs.f * (std::abs(bs.wi.z) / bs.pdf);
            prevPdf = bs.pdf;
            prevP = hit.p;
            prevN = LightNormal(hit, sp);
            ray = SpawnRay(hit, wi);
            // Russian roulette, Mitsuba 3's rule and depth convention: after the BSDF sample
            // of path vertex depth + 1 (1 = the camera ray's hit), from vertex rrDepth on,
            // survive with min(max(beta) * etaScale^2, 0.95). Its sample is drawn only when
            // it applies.
            if (depth + 1 >= options_.rrDepth) {
                float q = std::min(MaxComponent(beta) * etaScale * etaScale, 0.95f);
                if (!(s.Get1D() < q)) break;
                beta /= q;
            }
            if (IsBlack(beta)) break;
        }
        return L;
    }

  private:
    IntegratorOptions options_;
};

class DirectIntegrator final : public Integrator {
  public:
    explicit DirectIntegrator(const IntegratorOptions& o) : options_(o) {}
    std::string Name() const override { return "direct"; }

    glm::vec3 Li(const Ray& ray, samplers::Sampler& s, RayCounts* rays,
                 SampleAovs* aovs) const override {
        const SceneContext& c = ctx_;
        SurfaceHit hit;
        ++rays->closest;
        if (!c.accel->Intersect(ray, kInfinity, &hit)) return c.lights->EnvironmentLe(ray.d);
        const Triangle& tri = c.accel->GetTriangle(hit.triangle);
        if (c.materials->IsUnlit(tri.material)) return c.materials->UnlitColor(hit, tri);
        glm::vec3 L = c.materials->Emitted(hit, tri);
        ShadingPoint sp;
        c.materials->Shade(hit, tri, &sp);
        FillAovs(ray, hit, sp, aovs);
        glm::vec3 woL = sp.frame.ToLocal(-ray.d);
        // Each integrator sample (split) follows transmitting surfaces on its own.
        auto sample = [&](const glm::vec3& L0) {
            return FollowInterfaces(
                c, hit, sp, woL, options_.maxDepth, s, rays, L0,
                [&](const SurfaceHit& h, const ShadingPoint& p, const glm::vec3& wo,
                    const glm::vec3& sigma, bool, glm::vec3* acc) {
                    *acc += DirectLighting(c, h, p, wo, options_.lightSamples,
                                           options_.bsdfSamples, s, rays, sigma);
                });
        };
        const int splits = options_.splits;
        if (splits == 1) return sample(L);
        const int d0 = s.CurrentDimension();
        glm::vec3 direct(0.0f);
        for (int j = 0; j < splits; ++j) {
            s.StartSplit(j, splits, d0, options_.splitMode);
            direct += sample(glm::vec3(0.0f));
        }
        return L + direct / float(splits);
    }

  private:
    IntegratorOptions options_;
};

class AoIntegrator final : public Integrator {
  public:
    explicit AoIntegrator(const IntegratorOptions& o) : options_(o) {}
    std::string Name() const override { return "ao"; }
    bool Preprocess(const SceneContext& context, std::string* error) override {
        ctx_ = context;
        radius_ = options_.aoRadius > 0.0f ? options_.aoRadius : 0.25f * context.accel->Radius();
        return true;
    }

    glm::vec3 Li(const Ray& ray, samplers::Sampler& s, RayCounts* rays,
                 SampleAovs* aovs) const override {
        const SceneContext& c = ctx_;
        SurfaceHit hit;
        ++rays->closest;
        if (!c.accel->Intersect(ray, kInfinity, &hit)) return glm::vec3(0.0f);
        const Triangle& tri = c.accel->GetTriangle(hit.triangle);
        ShadingPoint sp;
        c.materials->Shade(hit, tri, &sp);
        FillAovs(ray, hit, sp, aovs);
        const int splits = options_.splits, d0 = s.CurrentDimension();
        float unoccluded = 0.0f;
        for (int j = 0; j < splits; ++j) {
            if (splits > 1) s.StartSplit(j, splits, d0, options_.splitMode);
            glm::vec3 wi = sp.frame.FromLocal(SampleCosineHemisphere(Get2(s)));
            if (glm::dot(wi, hit.ng) <= 0.0f) continue;
            ++rays->shadow;
            if (!c.accel->Occluded(SpawnRay(hit, wi), radius_)) unoccluded += 1.0f;
        }
        return glm::vec3(unoccluded / float(splits));
    }

  private:
    IntegratorOptions options_;
    float radius_ = 1.0f;
};

class IgiIntegrator final : public Integrator {
  public:
    explicit IgiIntegrator(const IntegratorOptions& o) : options_(o) {}
    std::string Name() const override { return "igi"; }

    bool Preprocess(const SceneContext& context, std::string* error) override {
        ctx_ = context;
        const SceneContext& c = ctx_;
        float clampDistance =
            options_.igiClamp > 0.0f ? options_.igiClamp : 0.05f * c.accel->Radius();
        minDistance2_ = clampDistance * clampDistance;
        sets_.assign(options_.igiSets, {});
        if (c.lights->Empty()) return true;
        std::unique_ptr<samplers::Sampler> origins = c.sampler ? c.sampler->Clone() : nullptr;
        for (int set = 0; set < options_.igiSets; ++set) {
            Pcg32 rng(options_.seed * 0x9E3779B97F4A7C15ULL + 0x632BE59BD9B4E019ULL,
                      static_cast<uint64_t>(set));
            for (int path = 0; path < options_.igiPaths; ++path) {
                Ray ray;
                glm::vec3 n, pError, beta;
                float uLight;
                glm::vec2 uPos, uDir;
                if (origins) {
                    origins->StartPixelSample({-1, -1}, set, 2);
                    origins->SetPixelSampleCount(options_.igiSets);
                    origins->StartSplit(path, options_.igiPaths, 2);
                    uLight = origins->Get1D();
                    uPos = Get2(*origins);
                    uDir = Get2(*origins);
                } else {
                    uLight = rng.NextFloat();
                    uPos = rng.Next2D();
                    uDir = rng.Next2D();
                }
                if (!c.lights->SampleEmission(uLight, uPos, uDir, &ray, &n, &pError, &beta))
                    continue;
                beta /= float(options_.igiPaths);
                glm::vec3 throughput(1.0f), sigma(0.0f);
                if (n != glm::vec3(0.0f)) ray.o = OffsetRayOrigin(ray.o, pError, n, ray.d);
                // Vertex k of the light path lights camera points with paths of k + 1 bounces.
                for (int k = 1; k + 1 <= options_.maxDepth; ++k) {
                    SurfaceHit hit;
                    if (!c.accel->Intersect(ray, kInfinity, &hit)) break;
                    if (!IsBlack(sigma)) beta *= glm::exp(-sigma * (hit.t * glm::length(ray.d)));
                    const Triangle& tri = c.accel->GetTriangle(hit.triangle);
                    Vpl v;
                    ShadingPoint sp;
                    c.materials->Shade(hit, tri, &sp);
                    v.p = hit.p;
                    v.pError = hit.pError;
                    v.ng = hit.ng;
                    v.frame = sp.frame;
                    v.bsdf = sp.bsdf;
                    v.wiLocal = sp.frame.ToLocal(-ray.d);
                    v.beta = beta;
                    // No virtual lights on transmitting surfaces: gathered through their
                    // near-specular interface they would be fireflies. Light paths go on
                    // through them (caustics and light through glass reach later vertices).
                    if (!sp.bsdf.IsBlack() && !sp.bsdf.HasTransmission()) sets_[set].push_back(v);
                    if (k + 2 > options_.maxDepth) break;
                    BsdfSample bs;
                    float uLobe = rng.NextFloat();
                    glm::vec2 u = rng.Next2D();
                    if (!sp.bsdf.Sample(v.wiLocal, uLobe, u, &bs)) break;
                    glm::vec3 wo = sp.frame.FromLocal(bs.wi);
                    if (!OnConsistentSide(sp.bsdf, wo, hit.ng, bs.wi)) break;
                    // Flux, not radiance, crosses a refraction unscaled: the adjoint BSDF lacks
                    // the radiance factor 1 / eta'^2 (Veach), which bs.eta^2 undoes.
                    glm::vec3 scatter = bs.f * (std::abs(bs.wi.z) * bs.eta * bs.eta / bs.pdf);
                    if (bs.wi.z < 0.0f && !sp.bsdf.ThinWalled())
                        sigma = hit.frontFace ? c.materials->Attenuation(tri.material)
                                              : glm::vec3(0.0f);
                    beta *= scatter;
                    throughput *= scatter;
                    if (k >= 2) {
                        // On the path throughput, not the flux: the choice of paths must not
                        // depend on the lights' brightness.
                        float q = std::max(0.0f, 1.0f - MaxComponent(throughput));
                        if (rng.NextFloat() < q) break;
                        beta /= 1.0f - q;
                        throughput /= 1.0f - q;
                    }
                    ray = SpawnRay(hit, wo);
                }
            }
        }
        return true;
    }

    glm::vec3 Li(const Ray& ray, samplers::Sampler& s, RayCounts* rays,
                 SampleAovs* aovs) const override {
        const SceneContext& c = ctx_;
        SurfaceHit hit;
        ++rays->closest;
        if (!c.accel->Intersect(ray, kInfinity, &hit)) return c.lights->EnvironmentLe(ray.d);
        const Triangle& tri = c.accel->GetTriangle(hit.triangle);
        if (c.materials->IsUnlit(tri.material)) return c.materials->UnlitColor(hit, tri);
        glm::vec3 L = c.materials->Emitted(hit, tri);
        ShadingPoint sp;
        c.materials->Shade(hit, tri, &sp);
        FillAovs(ray, hit, sp, aovs);
        glm::vec3 woL = sp.frame.ToLocal(-ray.d);
        int set = -1;  // the VPL set of this camera sample, drawn after the first direct light
        return FollowInterfaces(
            c, hit, sp, woL, options_.maxDepth, s, rays, L,
            [&](const SurfaceHit& h, const ShadingPoint& p, const glm::vec3& wo,
                const glm::vec3& sigma, bool followed, glm::vec3* acc) {
                if (options_.maxDepth >= 1)
                    *acc += DirectLighting(c, h, p, wo, options_.lightSamples,
                                           options_.bsdfSamples, s, rays, sigma);
                if (set < 0) {
                    float uSet = s.Get1D();
                    set = sets_.empty() ? 0
                                        : std::min(static_cast<int>(uSet * sets_.size()),
                                                   static_cast<int>(sets_.size()) - 1);
                }
                if (!sets_.empty()) Gather(h, p, wo, sigma, followed, set, rays, acc);
            });
    }

  private:
    // Light of the virtual point lights of one set reflected at a hit towards wo. opaqueOnly:
    // the BSDF's opaque part alone (its interface share is followed by a path of its own).
    // Adds to *L, one light at a time.
    void Gather(const SurfaceHit& hit, const ShadingPoint& sp, const glm::vec3& woL,
                const glm::vec3& sigma, bool opaqueOnly, int set, RayCounts* rays,
                glm::vec3* L) const {
        const SceneContext& c = ctx_;
        for (const Vpl& v : sets_[set]) {
            glm::vec3 d = v.p - hit.p;
            float dist2 = glm::dot(d, d);
            if (!(dist2 > 0.0f)) continue;
            glm::vec3 wi = d / std::sqrt(dist2);
            if (glm::dot(wi, hit.ng) <= 0.0f || glm::dot(wi, v.ng) >= 0.0f) continue;
            glm::vec3 wiL = sp.frame.ToLocal(wi);
            glm::vec3 fx = opaqueOnly ? sp.bsdf.EvalOpaquePart(woL, wiL) : sp.bsdf.Eval(woL, wiL);
            if (IsBlack(fx)) continue;
            glm::vec3 wvL = v.frame.ToLocal(-wi);
            glm::vec3 fv = v.bsdf.Eval(v.wiLocal, wvL);
            if (IsBlack(fv)) continue;
            float g = std::abs(wiL.z) * std::abs(wvL.z) / std::max(dist2, minDistance2_);
            ++rays->shadow;
            Ray shadow;
            shadow.o = OffsetRayOrigin(hit.p, hit.pError, hit.ng, wi);
            glm::vec3 target = OffsetRayOrigin(v.p, v.pError, v.ng, -wi);
            shadow.d = target - shadow.o;
            if (c.accel->Occluded(shadow, 1.0f - kShadowEpsilon)) continue;
            glm::vec3 contribution = v.beta * fv * fx * g;
            if (!IsBlack(sigma)) contribution *= glm::exp(-sigma * std::sqrt(dist2));
            *L += contribution;
        }
    }

    struct Vpl {
        glm::vec3 p, pError, ng;
        Frame frame;
        Bsdf bsdf;
        glm::vec3 wiLocal;  // towards the previous light-path vertex, in frame
        glm::vec3 beta;     // flux arriving
    };
    IntegratorOptions options_;
    std::vector<std::vector<Vpl>> sets_;
    float minDistance2_ = 0.0f;
};

}  // namespace

const std::vector<IntegratorInfo>& ListIntegrators() {
    static const std::vector<IntegratorInfo> list = {
        {"path", "path tracing with next-event estimation, MIS and Russian roulette"},
        {"direct", "direct lighting with MIS (--light-samples, --bsdf-samples), through glass "
                   "up to --max-depth scatterings"},
        {"ao", "ambient occlusion, cosine-weighted, radius --ao-radius"},
        {"igi", "instant global illumination: clamped virtual point lights"},
    };
    return list;
}

std::unique_ptr<Integrator> CreateIntegrator(const std::string& name,
                                             const IntegratorOptions& o, std::string* error) {
    if (o.maxDepth < 0) {
        *error = "--max-depth " + std::to_string(o.maxDepth) + ": must be >= 0";
        return nullptr;
    }
    // Caps keep a small command line from asking for unbounded work per sample.
    if (o.maxDepth > 1024) {
        *error = "--max-depth " + std::to_string(o.maxDepth) + ": must be <= 1024";
        return nullptr;
    }
    if (o.lightSamples < 0 || o.bsdfSamples < 0 || o.lightSamples + o.bsdfSamples == 0 ||
        o.lightSamples > 4096 || o.bsdfSamples > 4096) {
        *error = "--light-samples/--bsdf-samples: must be in 0..4096 and not both 0";
        return nullptr;
    }
    if (o.splits < 1 || o.splits > 4096) {
        *error = "--splits " + std::to_string(o.splits) + ": must be in [1, 4096]";
        return nullptr;
    }
    if (o.splits > 1 && name != "direct" && name != "ao") {
        *error = "--splits: only the direct and ao integrators split trajectories";
        return nullptr;
    }
    if (o.rrDepth < 1) {
        *error = "--rr-depth " + std::to_string(o.rrDepth) +
                 ": must be >= 1 (a value above --max-depth turns roulette off)";
        return nullptr;
    }
    if (name == "path") return std::make_unique<PathIntegrator>(o);
    if (name == "direct") return std::make_unique<DirectIntegrator>(o);
    if (name == "ao") return std::make_unique<AoIntegrator>(o);
    if (name == "igi") {
        if (o.igiPaths <= 0 || o.igiSets <= 0 || o.igiPaths > (1 << 20) || o.igiSets > 4096) {
            *error = "--igi-paths/--igi-sets: must be in 1..1048576 and 1..4096";
            return nullptr;
        }
        return std::make_unique<IgiIntegrator>(o);
    }
    std::string names;
    for (const IntegratorInfo& i : ListIntegrators()) names += (names.empty() ? "" : ", ") + i.name;
    *error = "--integrator " + name + ": unknown integrator (valid: " + names + ")";
    return nullptr;
}

}  // namespace tessera::renderer
