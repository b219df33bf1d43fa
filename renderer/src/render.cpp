#include "tessera/renderer/render.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <sys/resource.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "tessera/renderer/bsdf.h"
#include "tessera/renderer/camera_setup.h"
#include "tessera/renderer/embree_scene.h"
#include "tessera/renderer/material.h"

namespace tessera::renderer {
namespace {
// User + system CPU time of the process so far.
double ProcessCpuSeconds() {
    rusage u{};
    if (getrusage(RUSAGE_SELF, &u) != 0) return 0.0;
    return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
           1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}
}  // namespace

bool Render(const Scene& scene, const RenderOptions& options, const samplers::Sampler& sampler,
            Film* film, RenderStats* stats, const ProgressCallback& progress,
            std::string* error) {
    using Clock = std::chrono::steady_clock;
    auto t0 = Clock::now();
    *stats = RenderStats();
    EnableFlushDenormals();

    std::unique_ptr<Integrator> integrator =
        CreateIntegrator(options.integrator, options.integratorOptions, error);
    if (!integrator) return false;
    if (options.threads < 0) {
        *error = "--threads " + std::to_string(options.threads) + ": must be >= 0";
        return false;
    }
    EmbreeScene accel;
    if (!accel.Build(scene, error)) return false;
    MaterialSet materials(scene);
    accel.SetHitFilter(&materials);  // alpha MASK / BLEND
    LightSet lights;
    if (!lights.Build(scene, &accel, materials, options.lights, error)) return false;
    const FilmOptions& filmOptions = film->Options();
    RenderCamera camera;
    CameraOptions cameraOptions = options.camera;
    Camera litDefault;
    if (scene.cameras.empty() && !cameraOptions.camera && !cameraOptions.lookAt) {
        float aspect = float(filmOptions.resolution.x) / float(std::max(1, filmOptions.resolution.y));
        litDefault = LitDefaultCamera(scene, accel, lights, aspect, &stats->cameraChoice);
        cameraOptions.camera = &litDefault;
    }
    if (!camera.Setup(scene, accel, filmOptions.resolution, cameraOptions, error)) return false;
    stats->camera = camera.Parameters();
    materials.SetFootprintCamera(&camera, sampler.SamplesPerPixel());  // texture filtering
    SceneContext context{&scene, &accel, &materials, &lights, &sampler};
    if (!integrator->Preprocess(context, error)) return false;

    ggx::AlbedoTerms(0.5f, 0.5f);  // builds the BSDF's energy table now, not in the first tile
    std::vector<Bounds2i> tiles = film->TileBounds(options.tileSize);
    auto t1 = Clock::now();
    const double cpu1 = ProcessCpuSeconds();
    stats->setupSeconds = std::chrono::duration<double>(t1 - t0).count();

    // Tiles finish in any order; they are merged strictly in TileBounds order.
    std::vector<std::optional<FilmTile>> finished(tiles.size());
    size_t nextToMerge = 0;
    std::mutex mergeMutex;
    std::atomic<uint64_t> totalSamples{0}, totalRays{0}, totalShadowRays{0}, totalDiscarded{0};
    std::atomic<size_t> tilesDone{0};
    const bool aovs = filmOptions.aovs;
    const bool usesLens = camera.UsesLensSample();

    auto renderTile = [&](size_t index) {
        EnableFlushDenormals();
        const Bounds2i& bounds = tiles[index];
        std::unique_ptr<samplers::Sampler> s = sampler.Clone();
        FilmTile tile = film->MakeTile(bounds);
        RayCounts rays;
        uint64_t samples = 0, discarded = 0;
        SampleAovs aov;
        for (int y = bounds.y0; y < bounds.y1; ++y) {
            for (int x = bounds.x0; x < bounds.x1; ++x) {
                samplers::Point2i pixel{x, y};
                int n = s->SamplesInPixel(pixel);
                for (int i = 0; i < n; ++i) {
                    s->StartPixelSample(pixel, i);
                    samplers::Point2f offset = s->GetPixel2D();
                    samplers::Point2f pFilm = samplers::PixelToFilm(pixel, offset);
                    // The lens pair is drawn (or skipped) either way: dimensions stay put.
                    samplers::Point2f lens{0.5f, 0.5f};
                    if (usesLens)
                        lens = s->Get2D();
                    else
                        s->SkipDimensions(2);
                    Ray ray = camera.Generate(pFilm, glm::vec2(lens.x, lens.y));
                    aov = SampleAovs();
                    glm::vec3 L = integrator->Li(ray, *s, &rays, aovs ? &aov : nullptr);
                    if (!IsFinite(L)) {
                        L = glm::vec3(0.0f);
                        ++discarded;
                    }
                    tile.AddSample(pFilm, L, aovs ? &aov : nullptr);
                }
                samples += static_cast<uint64_t>(n);
            }
        }
        totalSamples += samples;
        totalRays += rays.closest + rays.shadow;
        totalShadowRays += rays.shadow;
        totalDiscarded += discarded;
        {
            std::lock_guard<std::mutex> lock(mergeMutex);
            finished[index].emplace(std::move(tile));
            while (nextToMerge < finished.size() && finished[nextToMerge]) {
                film->MergeTile(*finished[nextToMerge]);
                finished[nextToMerge].reset();
                ++nextToMerge;
            }
        }
        size_t done = ++tilesDone;
        if (progress) {
            double seconds = std::chrono::duration<double>(Clock::now() - t1).count();
            char detail[64];
            std::snprintf(detail, sizeof detail, "%.2f M samples/s",
                          seconds > 0.0 ? double(totalSamples.load()) / seconds * 1e-6 : 0.0);
            progress(double(done) / double(tiles.size()), detail);
        }
    };

    int threads = options.threads > 0 ? options.threads : tbb::info::default_concurrency();
    tbb::task_arena arena(threads);
    arena.execute([&] {
        tbb::parallel_for(
            tbb::blocked_range<size_t>(0, tiles.size(), 1),
            [&](const tbb::blocked_range<size_t>& r) {
                for (size_t i = r.begin(); i != r.end(); ++i) renderTile(i);
            },
            tbb::simple_partitioner());
    });

    stats->renderSeconds = std::chrono::duration<double>(Clock::now() - t1).count();
    stats->renderCpuSeconds = ProcessCpuSeconds() - cpu1;
    stats->samples = totalSamples;
    stats->rays = totalRays;
    stats->shadowRays = totalShadowRays;
    stats->discarded = totalDiscarded;
    return true;
}

}  // namespace tessera::renderer
