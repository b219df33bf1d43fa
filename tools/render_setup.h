#pragma once
// The render flags that `tessera render` and `tessera msecurve` share (resolution, integrator,
// depth, crop, filter, camera, lights, ...), parsed once into the renderer's option structs.
// Sampler, spp, seed and output are each command's own business.

#include <memory>
#include <string>
#include <vector>

#include "tessera/renderer/film.h"
#include "tessera/renderer/render.h"
#include "tessera/renderer/scene.h"
#include "tessera/samplers/sampler.h"

namespace CLI {
class App;
}

namespace tessera::tools {

struct RenderFlags {
    std::string resolution = "512x512";
    std::string integrator = "path";
    int maxDepth = 5;
    int threads = 0;
    int camera = 0;
    std::string crop;
    std::string filter = "gaussian";
    std::string envmap;
    std::string background = "0,0,0";
    float aperture = -1.0f;
    float focusDistance = -1.0f;
    int lightSamples = 1;
    int bsdfSamples = 1;
    float aoRadius = 0.0f;
    int igiPaths = 64;
    int igiSets = 16;
    float igiClamp = 0.0f;
    std::string lightSampler = "auto";
    int rrDepth = 5;
    std::string lookAt;                        // --look-at ex,ey,ez,tx,ty,tz[,ux,uy,uz]
    float fov = 0.0f;                          // --fov DEG; 0: the camera's own
    std::string pixelSampler;                  // empty: --sampler's own image plane
    std::vector<std::string> samplerOptions;   // --sampler-option K=V
    std::string pointCache;                    // --point-cache DIR (film-wide fpo/ccvt sets)
    int splits = 1;
    std::string splitMode = "partition";
};

// Registers the shared flags on `cmd`, writing into *flags (which must outlive parsing).
void AddRenderFlags(CLI::App* cmd, RenderFlags* flags);

// The flags as "--name value" pairs in a fixed order: what a sweep records so that shards
// rendered with different settings are told apart.
std::vector<std::pair<std::string, std::string>> DescribeRenderFlags(const RenderFlags& flags);

struct RenderSetup {
    samplers::Point2i resolution{0, 0};
    renderer::FilmOptions film;
    renderer::RenderOptions render;
};

// Checks every flag (before any scene is loaded, including the film's memory) and fills the
// renderer's options; the integrator seed is set by the caller. Throws CommandError naming
// the flag.
RenderSetup PrepareRender(const RenderFlags& flags, bool aovs);

// Creates the sampler `name` for `res` with the flags' --sampler-option values, combined with
// --pixel-sampler when one is given; throws CommandError naming the flag.
std::unique_ptr<samplers::Sampler> MakeSampler(const RenderFlags& flags, const std::string& name,
                                               int spp, uint64_t seed, samplers::Point2i res);

// Loads a glTF scene, printing the loader's warnings; throws CommandError naming the file.
renderer::Scene LoadScene(const std::string& path);

// "x0,y0,x1,y1" as an integer window inside a width x height image; throws CommandError.
renderer::Bounds2i ParseCropWindow(const std::string& text, const std::string& flag, int width,
                                   int height);

}  // namespace tessera::tools
