// The film fed by the real samplers of the registry: a constant-radiance "scene" comes out
// constant whatever the sampler, filter and number of samples per pixel (global-jitter puts a
// varying number of samples in each pixel), and the image does not depend on how tiles are
// distributed over threads.
#include <gtest/gtest.h>

#include <atomic>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "tessera/renderer/film.h"
#include "tessera/samplers/registry.h"

namespace tr = tessera::renderer;
namespace ts = tessera::samplers;

namespace {

// Splats every sample of the tile's pixels: L(pFilm) = radiance(pFilm).
template <typename Radiance>
void RenderTile(ts::Sampler& sampler, tr::FilmTile& tile, Radiance radiance) {
    const tr::Bounds2i& b = tile.PixelBounds();
    for (int y = b.y0; y < b.y1; ++y)
        for (int x = b.x0; x < b.x1; ++x)
            for (int i = 0, n = sampler.SamplesInPixel({x, y}); i < n; ++i) {
                sampler.StartPixelSample({x, y}, i);
                ts::Point2f u = sampler.GetPixel2D();
                ts::Point2f p = ts::PixelToFilm({x, y}, u);
                tile.AddSample(p, radiance(p, sampler.Get1D()));
            }
}

std::unique_ptr<ts::Sampler> Create(const std::string& name, int spp, ts::Point2i res) {
    ts::SamplerOptions o;
    o.samplesPerPixel = spp;
    o.seed = 7;
    o.resolution = res;
    std::string error;
    auto s = ts::CreateSampler(name, o, &error);
    EXPECT_TRUE(s) << name << ": " << error;
    return s;
}

const tr::Filter::Kind kKinds[] = {tr::Filter::Kind::Box, tr::Filter::Kind::Tent,
                                   tr::Filter::Kind::Gaussian, tr::Filter::Kind::Lanczos};

}  // namespace

TEST(FilmWithSamplers, ConstantRadianceIsConstantForEverySamplerAndFilter) {
    const ts::Point2i res{29, 23};
    const glm::vec3 L(0.25f, 1.0f, 3.5f);
    for (const ts::SamplerInfo& info : ts::ListSamplers())
        for (int spp : {1, 4, 9}) {
            auto sampler = Create(info.name, spp, res);
            ASSERT_TRUE(sampler);
            for (tr::Filter::Kind kind : kKinds) {
                SCOPED_TRACE(info.name + " spp " + std::to_string(spp) + " " +
                             tr::FilterName(kind));
                tr::FilmOptions options;
                options.resolution = res;
                options.filter = tr::DefaultFilter(kind);
                tr::Film film(options);
                for (const tr::Bounds2i& b : film.TileBounds(8)) {
                    tr::FilmTile tile = film.MakeTile(b);
                    RenderTile(*sampler, tile, [&](ts::Point2f, float) { return L; });
                    film.MergeTile(tile);
                }
                uint64_t total = 0;
                int varying = 0, unweighted = 0;
                for (int y = 0; y < res.y; ++y)
                    for (int x = 0; x < res.x; ++x) {
                        uint32_t n = film.SampleCount(x, y);
                        ASSERT_EQ(n, uint32_t(sampler->SamplesInPixel({x, y})));
                        total += n;
                        varying += n != uint32_t(spp);
                        if (film.WeightSum(x, y) == 0.0) {
                            // Only a box filter over a pixel without samples (global-jitter
                            // at 1 spp) leaves it without weight.
                            ASSERT_EQ(kind, tr::Filter::Kind::Box);
                            ASSERT_EQ(n, 0u);
                            ++unweighted;
                            continue;
                        }
                        glm::vec3 p = film.Pixel(x, y);
                        for (int c = 0; c < 3; ++c)
                            ASSERT_NEAR(p[c], L[c], 1e-6 * L[c]) << "pixel " << x << "," << y;
                    }
                // The tiled samplers' film-wide tiling has density spp up to its border
                // tiles (a tile spans sqrt(nt / spp) pixels), so the total is spp per pixel
                // only on average over seeds; global-jitter wraps its strata, exactly.
                // So do the untiled film-wide sets (fpo, ccvt: one optimised set over a square
                // of max(W, H) pixels cut to the film).
                const bool tiled = info.name.find("-tiled") != std::string::npos ||
                                   info.name == "fpo-periodic" || !info.filmPointSet.empty();
                if (tiled) {
                    EXPECT_NEAR(double(total), double(res.x) * res.y * spp,
                                0.15 * res.x * res.y * spp);
                    EXPECT_GT(varying, 0);
                } else {
                    EXPECT_EQ(total, uint64_t(res.x) * res.y * spp) << "density is spp on average";
                }
                if (tiled) {
                } else if (info.name == "global-jitter" || info.name == "dart") {
                    // Both place W*H*spp points over the whole film, not spp per pixel.
                    EXPECT_GT(varying, 0) << info.name << "'s counts vary from pixel to pixel";
                } else {
                    EXPECT_EQ(varying, 0);
                }
                if (spp >= 4) {
                    EXPECT_EQ(unweighted, 0);
                }
            }
        }
}

TEST(FilmWithSamplers, ImageIsIndependentOfTheThreadCount) {
    const ts::Point2i res{53, 41};
    for (const char* name : {"sobol", "global-jitter"}) {
        auto prototype = Create(name, 4, res);
        ASSERT_TRUE(prototype);
        auto radiance = [](ts::Point2f p, float u) {
            return glm::vec3(p.x * 0.1f, u, std::sin(p.x * p.y));
        };
        tr::FilmOptions options;
        options.resolution = res;
        options.filter = tr::DefaultFilter(tr::Filter::Kind::Lanczos);
        options.aovs = true;
        std::vector<std::vector<float>> images;
        for (int threads : {1, 2, 5}) {
            tr::Film film(options);
            auto tiles = film.TileBounds(16);
            tr::OrderedTileMerger merger(&film);
            std::atomic<size_t> next{0};
            std::vector<std::thread> pool;
            for (int t = 0; t < threads; ++t)
                pool.emplace_back([&] {
                    auto sampler = prototype->Clone();
                    for (size_t i; (i = next.fetch_add(1)) < tiles.size();) {
                        tr::FilmTile tile = film.MakeTile(tiles[i]);
                        RenderTile(*sampler, tile, radiance);
                        merger.Submit(i, std::move(tile));
                    }
                });
            for (auto& th : pool) th.join();
            std::vector<float> image;
            for (int y = 0; y < res.y; ++y)
                for (int x = 0; x < res.x; ++x) {
                    glm::vec3 c = film.Pixel(x, y);
                    image.insert(image.end(), {c.r, c.g, c.b, film.Variance(x, y)});
                }
            images.push_back(image);
        }
        for (size_t i = 1; i < images.size(); ++i)
            EXPECT_EQ(std::memcmp(images[0].data(), images[i].data(),
                                  images[0].size() * sizeof(float)),
                      0)
                << name << ": image differs with another thread count";
    }
}

// A crop is a window of the full image, bit for bit, for every sampler (including the ones
// whose point sets span the film) and every filter: the samples outside the crop whose splats
// reach its border pixels are taken too, from the same tiles in the same order.
TEST(FilmWithSamplers, CropIsAWindowOfTheFullImageBitForBit) {
    const ts::Point2i res{45, 37};
    auto radiance = [](ts::Point2f p, float u) {
        return glm::vec3(0.1f * p.x, u, std::sin(0.3f * p.x * p.y) + 1.0f);
    };
    auto renderInto = [&](ts::Sampler& sampler, tr::Film& film) {
        for (const tr::Bounds2i& b : film.TileBounds(16)) {
            tr::FilmTile tile = film.MakeTile(b);
            RenderTile(sampler, tile, radiance);
            film.MergeTile(tile);
        }
    };
    const tr::Bounds2i crops[] = {{13, 9, 31, 27}, {0, 0, 7, 5}, {17, 16, 45, 37}, {20, 20, 21, 21}};
    for (const ts::SamplerInfo& info : ts::ListSamplers()) {
        auto sampler = Create(info.name, 3, res);
        ASSERT_TRUE(sampler);
        for (tr::Filter::Kind kind : kKinds) {
            SCOPED_TRACE(info.name + " " + tr::FilterName(kind));
            tr::FilmOptions options;
            options.resolution = res;
            options.filter = tr::DefaultFilter(kind);
            tr::Film full(options);
            renderInto(*sampler, full);
            for (const tr::Bounds2i& crop : crops) {
                options.crop = crop;
                tr::Film cropped(options);
                renderInto(*sampler, cropped);
                for (int y = crop.y0; y < crop.y1; ++y)
                    for (int x = crop.x0; x < crop.x1; ++x) {
                        glm::vec3 a = full.Pixel(x, y), b = cropped.Pixel(x, y);
                        ASSERT_EQ(std::memcmp(&a, &b, sizeof a), 0)
                            << "pixel " << x << "," << y << " of crop " << crop.x0 << ","
                            << crop.y0 << "," << crop.x1 << "," << crop.y1;
                        ASSERT_EQ(full.SampleCount(x, y), cropped.SampleCount(x, y));
                    }
            }
        }
    }
}
