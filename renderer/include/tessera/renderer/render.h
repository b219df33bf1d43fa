#pragma once
// The render loop: prepares the Embree scene, materials, lights, camera and integrator, then
// renders the film's fixed tiles in parallel (oneTBB; one sampler clone and one FilmTile per
// tile) and merges the tiles in their fixed order. Each sample depends only on (seed, pixel,
// sample index), so the image is bit-identical for any thread count.
//
// Per pixel p the loop takes SamplesInPixel(p) samples; sample i asks the sampler for the
// image position (GetPixel2D), then a 2D lens sample, then whatever the integrator needs.

#include <cstdint>
#include <functional>
#include <string>

#include "tessera/renderer/camera.h"
#include "tessera/renderer/film.h"
#include "tessera/renderer/integrator.h"
#include "tessera/renderer/lights.h"
#include "tessera/renderer/scene.h"
#include "tessera/samplers/sampler.h"

namespace tessera::renderer {

struct RenderOptions {
    std::string integrator = "path";
    IntegratorOptions integratorOptions;
    CameraOptions camera;
    LightOptions lights;
    int threads = 0;      // 0: all hardware threads
    int tileSize = 16;    // film tiles, fixed whatever the thread count
};

struct RenderStats {
    double setupSeconds = 0.0;   // BVH build, lights, integrator preprocess
    double renderSeconds = 0.0;  // the sample loop
    // CPU time (user + system) of the whole process during the sample loop: every render
    // thread's, including idle workers' spinning; what a side-by-side benchmark compares with
    // another renderer's render call.
    double renderCpuSeconds = 0.0;
    uint64_t samples = 0;        // camera samples
    uint64_t rays = 0;           // every ray traced (camera, bounce, shadow)
    uint64_t shadowRays = 0;     // of which visibility tests
    uint64_t discarded = 0;      // samples with non-finite radiance, replaced by 0
    Camera camera;               // the camera rendered with (after --look-at / --fov)
    std::string cameraChoice;    // for a scene without cameras: how the default was chosen
};

// fraction in [0, 1], detail: free text (e.g. the current sample rate).
using ProgressCallback = std::function<void(double fraction, const std::string& detail)>;

// Renders `scene` into `film` (whose options give resolution, crop, filter and AOVs) with
// `sampler` (created for the film's resolution). False with *error on bad options or
// scene-building errors; never prints.
bool Render(const Scene& scene, const RenderOptions& options, const samplers::Sampler& sampler,
            Film* film, RenderStats* stats, const ProgressCallback& progress,
            std::string* error);

}  // namespace tessera::renderer
