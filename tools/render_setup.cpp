#include "render_setup.h"

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "cli_parse.h"
#include "commands.h"
#include "film_point_cache.h"
#include "limits.h"
#include "messages.h"
#include "tessera/renderer/camera_setup.h"
#include "tessera/renderer/filter.h"
#include "tessera/renderer/gltf_loader.h"
#include "tessera/renderer/integrator.h"
#include "tessera/renderer/lights.h"
#include "tessera/samplers/registry.h"

namespace tessera::tools {
namespace {

std::vector<double> ParseNumbers(const std::string& text, size_t count, const std::string& flag,
                                 const std::string& example) {
    std::vector<double> values;
    size_t start = 0;
    while (start <= text.size()) {
        size_t comma = text.find(',', start);
        std::string item = text.substr(start, comma == std::string::npos ? std::string::npos
                                                                          : comma - start);
        char* end = nullptr;
        double v = std::strtod(item.c_str(), &end);
        if (item.empty() || end == item.c_str() || *end != '\0' || !std::isfinite(v))
            throw CommandError(flag + " " + text + ": expected " + example);
        values.push_back(v);
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    if (values.size() != count) throw CommandError(flag + " " + text + ": expected " + example);
    return values;
}

std::string Join(const std::vector<std::string>& items) {
    std::string out;
    for (const std::string& i : items) out += (out.empty() ? "" : ",") + i;
    return out;
}

std::string Number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", v);
    return buf;
}

}  // namespace

renderer::Bounds2i ParseCropWindow(const std::string& text, const std::string& flag, int width,
                                   int height) {
    std::vector<double> c = ParseNumbers(text, 4, flag, "x0,y0,x1,y1 in pixels");
    for (int i = 0; i < 4; ++i)
        if (c[i] != std::floor(c[i]))
            throw CommandError(flag + " " + text + ": expected integer pixel coordinates");
    renderer::Bounds2i b{int(c[0]), int(c[1]), int(c[2]), int(c[3])};
    if (b.x0 < 0 || b.y0 < 0 || b.x1 > width || b.y1 > height || b.Empty())
        throw CommandError(flag + " " + text + ": must be a non-empty window inside 0,0," +
                           std::to_string(width) + "," + std::to_string(height));
    return b;
}

void AddRenderFlags(CLI::App* cmd, RenderFlags* o) {
    std::string integratorNames;
    for (const renderer::IntegratorInfo& i : renderer::ListIntegrators())
        integratorNames += (integratorNames.empty() ? "" : ", ") + i.name;
    cmd->add_option("--res", o->resolution, "Resolution WIDTHxHEIGHT");
    cmd->add_option("--integrator", o->integrator, "Integrator: " + integratorNames);
    cmd->add_option("--max-depth", o->maxDepth,
                    "Maximum bounces (path, igi); 1 = direct lighting only");
    cmd->add_option("--rr-depth", o->rrDepth,
                    "path: Russian roulette from this path vertex on (Mitsuba's rr_depth: 1 = "
                    "the camera ray's hit); above --max-depth: off");
    std::string samplerNames;
    for (const samplers::SamplerInfo& s : samplers::ListSamplers())
        samplerNames += (samplerNames.empty() ? "" : ", ") + s.name;
    cmd->add_option("--sampler-option", o->samplerOptions,
                    "Option KEY=VALUE of --sampler (repeatable; also --sampler NAME:K=V,K=V); "
                    "`tessera samplers list` shows each sampler's options");
    cmd->add_option("--pixel-sampler", o->pixelSampler,
                    "Sampler of the image plane only (positions and samples per pixel; " +
                        samplerNames + "); --sampler then supplies every other dimension");
    cmd->add_option("--point-cache", o->pointCache,
                    "Directory of the cached film-wide point sets of --sampler fpo/ccvt (default "
                    "$TESSERA_CACHE_DIR, $XDG_CACHE_HOME/tessera or ~/.cache/tessera)");
    cmd->add_option("--splits", o->splits,
                    "direct, ao: integrator samples per camera sample (trajectory splitting)");
    cmd->add_option("--split-mode", o->splitMode,
                    "partition (each camera sample's splits and their union well distributed) "
                    "or independent (each camera sample its own set)");
    cmd->add_option("--look-at", o->lookAt,
                    "Camera frame ex,ey,ez,tx,ty,tz[,ux,uy,uz] (eye, target, up; up defaults "
                    "to 0,1,0), overriding the file's or the default camera");
    cmd->add_option("--fov", o->fov, "Vertical field of view in degrees (as glTF's yfov)");
    cmd->add_option("--threads", o->threads, "Render threads; 0 = all cores");
    cmd->add_option("--camera", o->camera, "Index of the glTF camera (0 = first or default)");
    cmd->add_option("--crop", o->crop, "Render only the pixel window x0,y0,x1,y1 (half-open)");
    cmd->add_option("--filter", o->filter,
                    "Reconstruction filter: box, tent, gaussian, lanczos [:RADIUS]; "
                    "gaussian:radius=R,sigma=S");
    cmd->add_option("--envmap", o->envmap,
                    "Environment map (lat-long .exr/.hdr, +Y up, centre looks down -Z)");
    cmd->add_option("--background", o->background,
                    "Constant background radiance r,g,b (when there is no --envmap)");
    cmd->add_option("--aperture", o->aperture,
                    "Thin lens radius in scene units; < 0: the camera's own (0 = pinhole)");
    cmd->add_option("--focus-distance", o->focusDistance,
                    "Distance of the plane of focus; <= 0: the camera's own or the scene centre");
    cmd->add_option("--light-samples", o->lightSamples, "direct, igi: light samples per sample");
    cmd->add_option("--bsdf-samples", o->bsdfSamples, "direct, igi: BSDF samples per sample");
    cmd->add_option("--ao-radius", o->aoRadius,
                    "ao: occlusion distance; <= 0: a quarter of the scene's bounding radius");
    cmd->add_option("--light-sampler", o->lightSampler,
                    "Light selection: power (by power alone), bvh (by importance at the "
                    "shading point, pbrt-v4's light BVH; for many lights at different distances) "
                    "or auto (bvh when the scene mixes kinds of light, else power)");
    cmd->add_option("--igi-paths", o->igiPaths, "igi: light paths per VPL set");
    cmd->add_option("--igi-sets", o->igiSets, "igi: number of VPL sets");
    cmd->add_option("--igi-clamp", o->igiClamp,
                    "igi: minimum distance in the VPL geometry term; <= 0: 5% of the scene radius");
}

std::vector<std::pair<std::string, std::string>> DescribeRenderFlags(const RenderFlags& o) {
    // --threads is left out: it does not change the image.
    return {{"--res", o.resolution},
            {"--integrator", o.integrator},
            {"--max-depth", std::to_string(o.maxDepth)},
            {"--rr-depth", std::to_string(o.rrDepth)},
            {"--camera", std::to_string(o.camera)},
            {"--crop", o.crop},
            {"--filter", o.filter},
            {"--envmap", o.envmap},
            {"--background", o.background},
            {"--aperture", Number(o.aperture)},
            {"--focus-distance", Number(o.focusDistance)},
            {"--light-samples", std::to_string(o.lightSamples)},
            {"--bsdf-samples", std::to_string(o.bsdfSamples)},
            {"--ao-radius", Number(o.aoRadius)},
            {"--light-sampler", o.lightSampler},
            {"--igi-paths", std::to_string(o.igiPaths)},
            {"--igi-sets", std::to_string(o.igiSets)},
            {"--igi-clamp", Number(o.igiClamp)},
            {"--look-at", o.lookAt},
            {"--fov", Number(o.fov)},
            {"--pixel-sampler", o.pixelSampler},
            {"--sampler-option", Join(o.samplerOptions)},
            {"--splits", std::to_string(o.splits)},
            {"--split-mode", o.splitMode}};
}

RenderSetup PrepareRender(const RenderFlags& o, bool aovs) {
    namespace fs = std::filesystem;
    if (o.threads < 0)
        throw CommandError("--threads " + std::to_string(o.threads) + ": must be >= 0");
    std::string error;
    RenderSetup setup;
    const auto [resX, resY] = ParseIntPair(o.resolution, 'x', "--res", 1, 32768);
    setup.resolution = {resX, resY};
    renderer::FilmOptions& film = setup.film;
    film.resolution = setup.resolution;
    film.aovs = aovs;
    if (!renderer::ParseFilter(o.filter, &film.filter, &error))
        throw CommandError("--filter " + error);
    if (!o.crop.empty()) film.crop = ParseCropWindow(o.crop, "--crop", resX, resY);
    std::vector<double> bg = ParseNumbers(o.background, 3, "--background", "r,g,b radiance");
    for (double v : bg)
        if (!(v >= 0 && v <= 1e20))
            throw CommandError("--background " + Quote(o.background) +
                               ": values must be in [0, 1e20]");
    // Camera values beyond this give rays Embree cannot trace (camera.cpp checks the scene's).
    for (const auto& [value, flag] : {std::pair{o.aperture, "--aperture"},
                                      {o.focusDistance, "--focus-distance"}})
        if (!(std::abs(value) <= 1e15f))
            throw CommandError(std::string(flag) + " " + FormatNumber(value) +
                               ": must be at most 1e15 scene units");
    // The film (and its AOVs) before the scene is read.
    {
        renderer::Bounds2i window = film.crop;
        if (window.Empty()) window = renderer::Bounds2i{0, 0, resX, resY};
        double pixels = double(window.x1 - window.x0) * double(window.y1 - window.y0);
        CheckMemory(pixels * (aovs ? 176.0 : 48.0), "--res " + o.resolution);
    }
    if (!renderer::IsLightSamplerName(o.lightSampler)) {
        std::string names;
        for (const std::string& n : renderer::ListLightSamplers())
            names += (names.empty() ? "" : ", ") + n;
        throw CommandError("--light-sampler " + o.lightSampler + ": unknown light sampler (" +
                           names + ")");
    }
    if (!o.envmap.empty()) {
        std::error_code ec;
        if (!fs::is_regular_file(o.envmap, ec))
            throw CommandError("--envmap " + o.envmap + ": file not found");
    }

    renderer::CameraOptions& camera = setup.render.camera;
    if (!o.lookAt.empty()) {
        std::vector<double> v;
        try {
            v = ParseNumbers(o.lookAt, 9, "--look-at", "");
        } catch (const CommandError&) {
            v = ParseNumbers(o.lookAt, 6, "--look-at",
                             "ex,ey,ez,tx,ty,tz or ex,ey,ez,tx,ty,tz,ux,uy,uz");
            v.insert(v.end(), {0.0, 1.0, 0.0});
        }
        camera.lookAt = true;
        camera.eye = glm::vec3(float(v[0]), float(v[1]), float(v[2]));
        camera.target = glm::vec3(float(v[3]), float(v[4]), float(v[5]));
        camera.up = glm::vec3(float(v[6]), float(v[7]), float(v[8]));
        renderer::Camera probe;
        if (!renderer::LookAtCamera(camera.eye, camera.target, camera.up, &probe))
            throw CommandError("--look-at " + o.lookAt +
                               ": the eye equals the target, or up is parallel to the view");
    }
    if (o.fov != 0.0f && !(o.fov > 0.0f && o.fov < 180.0f))
        throw CommandError("--fov " + std::to_string(o.fov) + ": must be in (0, 180) degrees");
    camera.fovDegrees = o.fov;

    renderer::RenderOptions& options = setup.render;
    options.integrator = o.integrator;
    options.integratorOptions.maxDepth = o.maxDepth;
    options.integratorOptions.rrDepth = o.rrDepth;
    options.integratorOptions.lightSamples = o.lightSamples;
    options.integratorOptions.bsdfSamples = o.bsdfSamples;
    options.integratorOptions.aoRadius = o.aoRadius;
    options.integratorOptions.igiPaths = o.igiPaths;
    options.integratorOptions.igiSets = o.igiSets;
    options.integratorOptions.igiClamp = o.igiClamp;
    options.camera.index = o.camera;
    options.camera.aperture = o.aperture;
    options.camera.focusDistance = o.focusDistance;
    options.lights.envmap = o.envmap;
    options.lights.background = glm::vec3(float(bg[0]), float(bg[1]), float(bg[2]));
    options.lights.sampler = o.lightSampler;
    options.threads = o.threads;
    options.integratorOptions.splits = o.splits;
    if (o.splitMode == "partition")
        options.integratorOptions.splitMode = samplers::SplitMode::Partitioned;
    else if (o.splitMode == "independent")
        options.integratorOptions.splitMode = samplers::SplitMode::Independent;
    else
        throw CommandError("--split-mode " + o.splitMode + ": expected partition or independent");
    if (!renderer::CreateIntegrator(o.integrator, options.integratorOptions, &error))
        throw CommandError(error);
    return setup;
}

std::unique_ptr<samplers::Sampler> MakeSampler(const RenderFlags& flags, const std::string& name,
                                               int spp, uint64_t seed, samplers::Point2i res) {
    samplers::SamplerOptions samplerOptions;
    samplerOptions.samplesPerPixel = spp;
    samplerOptions.seed = seed;
    samplerOptions.resolution = res;
    samplerOptions.parameters = flags.samplerOptions;
    if (!flags.pointCache.empty()) InstallFilmPointSetProvider(flags.pointCache);
    std::string error;
    std::unique_ptr<samplers::Sampler> sampler =
        samplers::CreateSampler(name, samplerOptions, &error);
    if (!sampler) throw CommandError("--sampler " + name + ": " + error);
    if (!flags.pixelSampler.empty()) {
        samplers::SamplerOptions pixelOptions = samplerOptions;
        pixelOptions.parameters.clear();
        std::unique_ptr<samplers::Sampler> pixel =
            samplers::CreateSampler(flags.pixelSampler, pixelOptions, &error);
        if (!pixel) throw CommandError("--pixel-sampler " + flags.pixelSampler + ": " + error);
        sampler = samplers::CombineSamplers(std::move(pixel), std::move(sampler));
    }
    return sampler;
}

renderer::Scene LoadScene(const std::string& path) {
    renderer::Scene scene;
    std::vector<std::string> warnings;
    std::string error;
    renderer::GltfLoadOptions loadOptions;
    loadOptions.maxBytes = MemoryLimit();
    if (!renderer::LoadGltf(path, loadOptions, &scene, &warnings, &error)) throw CommandError(error);
    for (const std::string& w : warnings) PrintWarning(w);
    return scene;
}

}  // namespace tessera::tools
