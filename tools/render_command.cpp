// tessera render: renders a glTF scene with a sampler and an integrator into an EXR or PNG.
//
//   tessera render scene.gltf --sampler sobol --spp 64 -o out.exr [--res 512x512]
//       [--integrator path|direct|ao|igi] [--max-depth 5] [--rr-depth 5] [--seed 0] [--threads 0]
//       [--camera 0] [--crop x0,y0,x1,y1] [--filter gaussian] [--aovs] [--exposure 0]
//       [--envmap sky.exr | --background r,g,b] [--aperture R --focus-distance D]
//       [--light-samples 1 --bsdf-samples 1] [--ao-radius R] [--igi-paths 64 --igi-sets 16]
//       [--light-sampler auto|power|bvh] [--pixel-sampler NAME] [--sampler-option K=V]
//       [--splits K --split-mode partition|independent]
//       [--look-at ex,ey,ez,tx,ty,tz[,ux,uy,uz]] [--fov DEG]
//
// Every input is checked before rendering (scene loads, names, counts, output path); errors
// are one line naming the flag or file. Progress on stderr; the last line on stdout gives time,
// samples/s and rays/s of the sample loop, and the rays per sample by kind.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "commands.h"
#include "file_output.h"
#include "limits.h"
#include "messages.h"
#include "progress.h"
#include "render_setup.h"
#include "tessera/imageio/image_io.h"
#include "tessera/renderer/film.h"
#include "tessera/renderer/integrator.h"
#include "tessera/renderer/render.h"
#include "tessera/samplers/registry.h"

namespace tessera::tools {
namespace {

struct RenderCommandOptions {
    std::string scene;
    std::string sampler = samplers::DefaultSamplerName();
    int spp = 16;
    uint64_t seed = 0;
    std::vector<std::string> outputs;
    bool aovs = false;
    float exposure = 0.0f;
    RenderFlags flags;  // shared with msecurve
};

void RunRender(const RenderCommandOptions& o) {
    namespace fs = std::filesystem;
    using renderer::Film;
    // --- everything that can be checked without loading the scene
    // Caps: a short command line must not ask for unbounded work or memory.
    if (o.spp <= 0 || o.spp > (1 << 20))
        throw CommandError("--spp " + std::to_string(o.spp) + ": must be in 1..1048576");
    if (!(o.exposure >= -64 && o.exposure <= 64))
        throw CommandError("--exposure " + FormatNumber(o.exposure) + ": must be in [-64, 64]");
    std::string error;
    for (const std::string& output : o.outputs) {
        if (!renderer::CheckImageExtension(output, &error)) throw CommandError("-o " + error);
        CheckWritable(output, "-o");
    }
    // Image I/O is loaded when the image is written; a missing module must not wait for that.
    // (EXR is written without it.)
    if (std::any_of(o.outputs.begin(), o.outputs.end(), imageio::NeedsModuleToWrite) &&
        !imageio::Find(&error))
        throw CommandError("-o: " + error);
    RenderSetup setup = PrepareRender(o.flags, o.aovs);
    const samplers::Point2i res = setup.resolution;
    renderer::RenderOptions& options = setup.render;
    options.integratorOptions.seed = o.seed;
    std::unique_ptr<samplers::Sampler> sampler = MakeSampler(o.flags, o.sampler, o.spp, o.seed, res);

    // --- the scene
    renderer::Scene scene = LoadScene(o.scene);

    Film film(setup.film);
    renderer::RenderStats stats;
    ProgressLine progress("render " + fs::path(o.scene).filename().string());
    bool ok = renderer::Render(
        scene, options, *sampler, &film, &stats,
        [&](double fraction, const std::string& detail) { progress.Update(fraction, detail); },
        &error);
    if (!ok) throw CommandError(o.scene + ": " + error);
    char detail[96];
    std::snprintf(detail, sizeof detail, "(setup %.2f s)", stats.setupSeconds);
    progress.Finish(detail);
    if (scene.cameras.empty() || options.camera.lookAt || o.flags.fov > 0.0f) {
        // Say which camera was used, so that it can be reproduced or adjusted with --look-at.
        const renderer::Camera& c = stats.camera;
        glm::vec3 eye(c.cameraToWorld[3]), view = -glm::vec3(c.cameraToWorld[2]);
        glm::vec3 up(c.cameraToWorld[1]);
        glm::vec3 target = eye + view * glm::length(eye - glm::vec3(0.5f) * (scene.bounds.lo + scene.bounds.hi));
        std::fprintf(stderr,
                     "tessera: camera %s%s%s: --look-at %g,%g,%g,%g,%g,%g,%g,%g,%g --fov %g\n",
                     c.name.empty() ? "(unnamed)" : c.name.c_str(),
                     stats.cameraChoice.empty() ? "" : ", ", stats.cameraChoice.c_str(),
                     eye.x, eye.y, eye.z, target.x, target.y, target.z, up.x, up.y, up.z,
                     double(c.yfov) * 180.0 / 3.14159265358979323846);
    }
    if (stats.discarded > 0)
        std::fprintf(stderr, "tessera: warning: %llu samples with non-finite radiance set to 0\n",
                     static_cast<unsigned long long>(stats.discarded));

    renderer::ImageMetadata meta;
    meta.spp = o.spp;
    meta.sampler = sampler->Name();
    meta.integrator = o.flags.integrator;
    meta.scene = o.scene;
    meta.seed = o.seed;
    meta.renderSeconds = stats.renderSeconds;
    // Every output is written before any appears (file_output.h).
    OutputFiles files;
    for (const std::string& output : o.outputs)
        if (!film.Write(files.Stage(output), meta, o.exposure, &error)) {
            // The library names the temporary; the user wants the output's name.
            size_t why = error.rfind("cannot write: ");
            throw CommandError(output + ": " + (why == std::string::npos ? error : error.substr(why)));
        }
    files.Commit();

    double seconds = std::max(stats.renderSeconds, 1e-9);
    std::string names;
    for (const std::string& output : o.outputs) names += (names.empty() ? "" : ", ") + output;
    double perSample = 1.0 / double(std::max<uint64_t>(stats.samples, 1));
    std::printf("%s: %dx%d, %d spp, %s, %s: %.3f s, %.3f M samples/s, %.2f M rays/s "
                "(per sample %.2f closest-hit + %.2f shadow), sample-loop CPU %.3f s\n",
                names.c_str(), res.x, res.y, o.spp, sampler->Name().c_str(),
                o.flags.integrator.c_str(), stats.renderSeconds, double(stats.samples) / seconds * 1e-6,
                double(stats.rays) / seconds * 1e-6,
                double(stats.rays - stats.shadowRays) * perSample,
                double(stats.shadowRays) * perSample, stats.renderCpuSeconds);
}

}  // namespace

void AddRenderCommand(CLI::App& app) {
    auto o = std::make_shared<RenderCommandOptions>();
    CLI::App* cmd = app.add_subcommand("render", "Render a glTF 2.0 scene (.gltf/.glb) to EXR or PNG");
    cmd->add_option("scene", o->scene, "glTF scene file (.gltf or .glb)")->required();
    std::string samplerNames;
    for (const samplers::SamplerInfo& s : samplers::ListSamplers())
        samplerNames += (samplerNames.empty() ? "" : ", ") + s.name;
    cmd->add_option("--sampler", o->sampler, "Sampler: " + samplerNames);
    cmd->add_option("--spp", o->spp, "Samples per pixel (> 0)");
    cmd->add_option("-o,--output", o->outputs,
                    "Output image(s) by extension: .exr (float32) or .png (sRGB); repeatable")
        ->required()
        ->take_all();
    cmd->add_option("--seed", o->seed, "Seed of the sampler (and of igi's light paths)");
    cmd->add_flag("--aovs", o->aovs,
                  "EXR: also write albedo, normal, depth, sample count and variance");
    cmd->add_option("--exposure", o->exposure, "PNG: scale by 2^exposure before sRGB encoding");
    AddRenderFlags(cmd, &o->flags);
    cmd->callback([o] { RunRender(*o); });
}

}  // namespace tessera::tools
