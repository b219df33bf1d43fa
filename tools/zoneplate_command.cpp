// tessera zoneplate: samples the generalised zone plate z' of the thesis (5.3) through a
// sampler and the film, without ray tracing: the standard test of image-plane sampling.
// The formula, and the derivation of omega_px, are in zoneplate.h.
#include <CLI/CLI.hpp>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

#include "cli_parse.h"
#include "commands.h"
#include "file_output.h"
#include "limits.h"
#include "progress.h"
#include "tessera/renderer/film.h"
#include "tessera/samplers/registry.h"
#include "zoneplate.h"

namespace tessera::tools {

namespace {

struct ZonePlateOptions {
    std::string sampler = samplers::DefaultSamplerName();
    int spp = 1;
    std::string resolution = "512x512";
    std::string omegaMax = "4√2";
    std::string lambdaMax = "√2";
    std::string filter = "lanczos";
    uint64_t seed = 0;
    int threads = 0;  // 0: all cores
    float exposure = 0.0f;
    bool aovs = false;
    std::string output;
};

double ParsePositive(const std::string& text, const std::string& flag) {
    double v = 0;
    if (!ParseScalar(text, &v) || !(v > 0))
        throw CommandError(flag + " " + text +
                           ": expected a positive number such as 4√2, 4*sqrt(2) or 5.657");
    return v;
}

void RunZonePlate(const ZonePlateOptions& o) {
    ZonePlate plate;
    const auto [resX, resY] = ParseIntPair(o.resolution, 'x', "--res", 1, 32768);
    const samplers::Point2i res{resX, resY};
    plate.width = res.x;
    plate.height = res.y;
    plate.omegaMax = ParsePositive(o.omegaMax, "--omega-max");
    plate.lambdaMax = ParsePositive(o.lambdaMax, "--lambda-max");
    if (o.spp <= 0 || o.spp > (1 << 20))
        throw CommandError("--spp " + std::to_string(o.spp) + ": must be in 1..1048576");
    CheckMemory(double(res.x) * double(res.y) * (o.aovs ? 176.0 : 48.0), "--res " + o.resolution);
    if (o.threads < 0)
        throw CommandError("--threads " + std::to_string(o.threads) + ": must be >= 0");
    const int threads =
        o.threads > 0 ? o.threads : int(std::max(1u, std::thread::hardware_concurrency()));
    renderer::FilmOptions filmOptions;
    filmOptions.resolution = res;
    filmOptions.aovs = o.aovs;
    std::string error;
    if (!renderer::ParseFilter(o.filter, &filmOptions.filter, &error))
        throw CommandError("--filter " + error);
    if (!renderer::CheckImageExtension(o.output, &error)) throw CommandError("-o: " + error);
    CheckWritable(o.output, "-o");

    samplers::SamplerOptions samplerOptions;
    samplerOptions.samplesPerPixel = o.spp;
    samplerOptions.seed = o.seed;
    samplerOptions.resolution = res;
    std::unique_ptr<samplers::Sampler> prototype =
        samplers::CreateSampler(o.sampler, samplerOptions, &error);
    if (!prototype) throw CommandError("--sampler " + o.sampler + ": " + error);

    renderer::Film film(filmOptions);
    const std::vector<renderer::Bounds2i> tiles = film.TileBounds();
    renderer::OrderedTileMerger merger(&film);
    ProgressLine progress("zoneplate");
    std::atomic<size_t> nextTile{0}, doneTiles{0};
    std::atomic<uint64_t> totalSamples{0};
    auto worker = [&] {
        std::unique_ptr<samplers::Sampler> sampler = prototype->Clone();
        for (size_t t; (t = nextTile.fetch_add(1)) < tiles.size();) {
            renderer::FilmTile tile = film.MakeTile(tiles[t]);
            const renderer::Bounds2i& b = tiles[t];
            uint64_t n = 0;
            for (int y = b.y0; y < b.y1; ++y)
                for (int x = b.x0; x < b.x1; ++x) {
                    samplers::Point2i pixel{x, y};
                    for (int i = 0, count = sampler->SamplesInPixel(pixel); i < count; ++i) {
                        sampler->StartPixelSample(pixel, i);
                        samplers::Point2f u = sampler->GetPixel2D();
                        samplers::Point2f pFilm = samplers::PixelToFilm(pixel, u);
                        tile.AddSample(pFilm, glm::vec3(float(plate.AtFilm(pFilm.x, pFilm.y))));
                        ++n;
                    }
                }
            totalSamples += n;
            merger.Submit(t, std::move(tile));
            progress.Update(double(++doneTiles) / double(tiles.size()));
        }
    };
    std::vector<std::thread> pool;
    for (int i = 0; i < threads; ++i) pool.emplace_back(worker);
    for (auto& th : pool) th.join();
    double seconds = progress.ElapsedSeconds();
    progress.Finish();

    renderer::ImageMetadata meta;
    meta.spp = o.spp;
    meta.sampler = o.sampler;
    meta.integrator = "zoneplate";
    meta.scene = "zone plate omega-max=" + std::to_string(plate.omegaMax) +
                 " lambda-max=" + std::to_string(plate.lambdaMax);
    meta.seed = o.seed;
    meta.renderSeconds = seconds;
    OutputFiles files;
    if (!film.Write(files.Stage(o.output), meta, o.exposure, &error)) {
        size_t why = error.rfind("cannot write: ");
        throw CommandError(o.output + ": " + (why == std::string::npos ? error : error.substr(why)));
    }
    files.Commit();
    std::printf("%s: %dx%d zone plate, sampler %s, %d spp (%llu samples), filter %s, %.3f s\n",
                o.output.c_str(), res.x, res.y, o.sampler.c_str(), o.spp,
                static_cast<unsigned long long>(totalSamples.load()), o.filter.c_str(), seconds);
}

}  // namespace

void AddZonePlateCommand(CLI::App& app) {
    auto options = std::make_shared<ZonePlateOptions>();
    CLI::App* cmd = app.add_subcommand(
        "zoneplate", "Sample the generalised zone plate z' (thesis 5.3) through a sampler and "
                     "the film, without ray tracing");
    cmd->add_option("--sampler", options->sampler, "Sampler name (tessera samplers list)");
    cmd->add_option("--spp", options->spp, "Samples per pixel (nominal density)");
    cmd->add_option("--res", options->resolution, "Resolution WIDTHxHEIGHT");
    cmd->add_option("--omega-max", options->omegaMax,
                    "Frequency at lambda-max relative to the pixel grid's Nyquist frequency "
                    "(4√2, 4*sqrt(2) or a number)");
    cmd->add_option("--lambda-max", options->lambdaMax,
                    "Distance from the origin (lower-left corner; image width or height = 1) "
                    "where the frequency reaches omega-max");
    cmd->add_option("--filter", options->filter,
                    "Reconstruction filter: box, tent, gaussian, lanczos[:RADIUS]");
    cmd->add_option("--seed", options->seed, "Sampler seed");
    cmd->add_option("--threads", options->threads,
                    "Worker threads, 0 = all cores (the image does not depend on it)");
    cmd->add_option("--exposure", options->exposure, "PNG exposure in stops (2^exposure)");
    cmd->add_flag("--aovs", options->aovs, "EXR only: add sampleCount and variance channels");
    cmd->add_option("-o,--output", options->output, "Output image (.png sRGB 8 bit, .exr float)")
        ->required();
    cmd->callback([options] { RunZonePlate(*options); });
}

}  // namespace tessera::tools
