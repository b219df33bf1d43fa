#pragma once
// Integrators (`--integrator`): radiance along camera rays.
//   path    unidirectional path tracing, next-event estimation with MIS (power heuristic),
//           Russian roulette from path vertex --rr-depth on (Mitsuba 3's meaning and survival
//           rule: vertex 1 is the camera ray's hit; survival min(max(beta) eta^2, 0.95)),
//           --max-depth bounces (1 = direct light; Mitsuba's max_depth is this + 1; the
//           vertices that sample a BSDF are 1..--max-depth, so --rr-depth above --max-depth
//           never plays roulette)
//   direct  direct lighting only: --light-samples light samples and --bsdf-samples BSDF
//           samples per camera sample, combined with multi-sample MIS; at transmitting
//           surfaces (glass, thin sheets) it follows the dielectric interface, up to
//           --max-depth scatterings on it, and adds the direct light of what is seen through
//           and in the glass (as pbrt-v3's direct lighting follows specular reflection and
//           transmission; docs/renderer-gltf.md)
//   ao      ambient occlusion: one cosine-weighted ray of length --ao-radius per sample
// direct and ao split trajectories (--splits K, thesis 5.4): each camera sample takes K
// integrator samples, through Sampler::StartSplit, so that the sampler can hand each image
// sample K points of a partitioned per-pixel set (or, --split-mode independent, K points of a
// set of its own).
//   igi     instant global illumination (Keller 1997): direct light as `direct`, indirect light
//           from virtual point lights traced from the lights in a preprocess (--igi-sets sets
//           of --igi-paths light paths each; each camera sample uses one set), with the
//           geometry term clamped at distance --igi-clamp. The light-path origins (light
//           choice, point, direction) come from the sampler: set s is image sample s of the
//           pixel (-1, -1) holding --igi-sets samples, split --igi-paths ways (partitioned),
//           so each set and the union of all sets are well distributed (thesis Fig. 5.21);
//           later bounces use a seeded random stream. Light paths go through glass; no
//           virtual lights on transmitting surfaces; camera paths follow glass as `direct`.
// Sampler dimensions are consumed in a fixed pattern per bounce (light choice 1D, light point
// 2D, BSDF lobe 1D, BSDF direction 2D), as pbrt-v4 does; Russian roulette draws its 1D value
// only when it applies.

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "tessera/renderer/embree_scene.h"
#include "tessera/renderer/film.h"
#include "tessera/renderer/lights.h"
#include "tessera/renderer/material.h"
#include "tessera/renderer/scene.h"
#include "tessera/samplers/sampler.h"

namespace tessera::renderer {

struct IntegratorOptions {
    int maxDepth = 5;        // path, igi: bounces
    int rrDepth = 5;         // path: Russian roulette from this path vertex on (Mitsuba's
                             // rr_depth, same default)
    int lightSamples = 1;    // direct, igi
    int bsdfSamples = 1;     // direct, igi
    float aoRadius = 0.0f;   // ao; <= 0: a quarter of the scene's bounding radius
    int igiPaths = 64;       // igi: light paths per set
    int igiSets = 16;        // igi: VPL sets
    float igiClamp = 0.0f;   // igi: minimum distance in the geometry term; <= 0: 5% of the
                             // scene's bounding radius
    uint64_t seed = 0;       // igi: VPL tracing
    int splits = 1;          // direct, ao: integrator samples per camera sample
    samplers::SplitMode splitMode = samplers::SplitMode::Partitioned;
};

// Rays an integrator traced, by kind (Embree's closest-hit and any-hit queries).
struct RayCounts {
    uint64_t closest = 0;  // camera and bounce rays (rtcIntersect1)
    uint64_t shadow = 0;   // visibility tests (rtcOccluded1)
};

struct SceneContext {
    const Scene* scene = nullptr;
    const EmbreeScene* accel = nullptr;
    const MaterialSet* materials = nullptr;
    const LightSet* lights = nullptr;
    // The render's sampler (igi draws its light-path origins from a clone in Preprocess).
    const samplers::Sampler* sampler = nullptr;
};

class Integrator {
  public:
    virtual ~Integrator();
    virtual std::string Name() const = 0;
    // Called once before rendering (the context must outlive the integrator's use).
    virtual bool Preprocess(const SceneContext& context, std::string* error) {
        ctx_ = context;
        return true;
    }
    // Radiance along a camera ray (unit direction). The sampler is positioned after the camera
    // dimensions. *rays counts the rays traced; aovs (may be null) gets first-hit data.
    virtual glm::vec3 Li(const Ray& ray, samplers::Sampler& sampler, RayCounts* rays,
                         SampleAovs* aovs) const = 0;

  protected:
    SceneContext ctx_;
};

struct IntegratorInfo {
    std::string name, description;
};
const std::vector<IntegratorInfo>& ListIntegrators();
// nullptr and *error (listing the valid names) for an unknown name or bad options.
std::unique_ptr<Integrator> CreateIntegrator(const std::string& name,
                                             const IntegratorOptions& options,
                                             std::string* error);

}  // namespace tessera::renderer
