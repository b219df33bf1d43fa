// Film and filter tests: constant radiance stays constant under every filter and any number of
// samples per pixel, tile merging is independent of how work is split among threads, and the
// EXR / PNG output is what was accumulated.
#include <gtest/gtest.h>

#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <OpenImageIO/imageio.h>

#include "tessera/imageio/image_io.h"
#include "tessera/renderer/film.h"
#include "tessera/renderer/filter.h"
#include "tessera/renderer/image_io.h"

namespace tr = tessera::renderer;
namespace fs = std::filesystem;
using tessera::samplers::Point2f;

namespace {

const tr::Filter::Kind kKinds[] = {tr::Filter::Kind::Box, tr::Filter::Kind::Tent,
                                   tr::Filter::Kind::Gaussian, tr::Filter::Kind::Lanczos};

uint64_t Mix(uint64_t x) {  // splitmix64 finaliser
    x += 0x9e3779b97f4a7c15ull;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
    return x ^ (x >> 31);
}
float U01(uint64_t h) { return float(h >> 40) * (1.0f / 16777216.0f); }

// A deterministic sample pattern with a varying count per pixel (0 .. 2 * mean, so some pixels
// get none), positions anywhere in the pixel, including exactly on its lower edges.
int CountInPixel(int x, int y, int mean) {
    return int(Mix(uint64_t(x) * 7919u + uint64_t(y) * 104729u) % uint64_t(2 * mean + 1));
}
Point2f Position(int x, int y, int i) {
    uint64_t h = Mix((uint64_t(x) << 40) ^ (uint64_t(y) << 20) ^ uint64_t(i));
    if (i == 0) return {float(x), float(y)};
    return {x + U01(h), y + U01(Mix(h))};
}

// A non-constant radiance so that merge order would show in the bits.
glm::vec3 Radiance(Point2f p) {
    return {0.5f + 0.5f * std::sin(0.37f * p.x), 1.0f + p.y * 0.01f, std::cos(p.x * p.y)};
}

void SplatTile(tr::FilmTile& tile, int mean, bool constant, const glm::vec3& L) {
    const tr::Bounds2i& b = tile.PixelBounds();
    for (int y = b.y0; y < b.y1; ++y)
        for (int x = b.x0; x < b.x1; ++x)
            for (int i = 0, n = CountInPixel(x, y, mean); i < n; ++i) {
                Point2f p = Position(x, y, i);
                tr::SampleAovs aovs;
                aovs.albedo = glm::vec3(0.25f, 0.5f, 0.75f);
                aovs.normal = glm::vec3(0.0f, 0.0f, 2.0f);
                aovs.depth = 3.0f + float(i);
                tile.AddSample(p, constant ? L : Radiance(p), &aovs);
            }
}

// Renders the pattern with `threads` workers taking tiles in whatever order they come,
// merged through OrderedTileMerger.
tr::Film RenderThreaded(const tr::FilmOptions& options, int threads, int tileSize) {
    tr::Film film(options);
    std::vector<tr::Bounds2i> tiles = film.TileBounds(tileSize);
    tr::OrderedTileMerger merger(&film);
    std::atomic<size_t> next{0};
    auto work = [&] {
        for (size_t t; (t = next.fetch_add(1)) < tiles.size();) {
            tr::FilmTile tile = film.MakeTile(tiles[t]);
            SplatTile(tile, 3, false, {});
            merger.Submit(t, std::move(tile));
        }
    };
    std::vector<std::thread> pool;
    for (int i = 0; i < threads; ++i) pool.emplace_back(work);
    for (auto& th : pool) th.join();
    EXPECT_EQ(merger.MergedCount(), tiles.size());
    return film;
}

std::string TempPath(const std::string& name) {
    return (fs::temp_directory_path() /
            ("tessera-film-" + std::to_string(getpid()) + "-" + name))
        .string();
}

bool NoTempLeft(const fs::path& dir, const std::string& stem) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) return true;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.path().filename().string().rfind(stem, 0) == 0) return false;
    return true;
}

}  // namespace

// ---- filters -----------------------------------------------------------------------------

TEST(Filter, ShapesAndSupport) {
    for (tr::Filter::Kind kind : kKinds) {
        tr::Filter f = tr::DefaultFilter(kind);
        SCOPED_TRACE(tr::FilterName(kind));
        EXPECT_GT(f.Evaluate(0, 0), 0.0f);
        EXPECT_EQ(f.Evaluate(f.radius, 0), 0.0f);
        EXPECT_EQ(f.Evaluate(0, -f.radius - 0.01f), 0.0f);
        EXPECT_FLOAT_EQ(f.Evaluate(0.3f, -0.2f), f.Evaluate1D(0.3f) * f.Evaluate1D(-0.2f));
        EXPECT_FLOAT_EQ(f.Evaluate1D(0.3f), f.Evaluate1D(-0.3f)) << "symmetric";
    }
    tr::Filter box = tr::DefaultFilter(tr::Filter::Kind::Box);
    EXPECT_EQ(box.radius, 0.5f);
    EXPECT_EQ(box.Evaluate1D(-0.5f), 1.0f) << "half-open: the lower edge belongs to the pixel";
    EXPECT_EQ(box.Evaluate1D(0.5f), 0.0f);
    tr::Filter tent = tr::DefaultFilter(tr::Filter::Kind::Tent);
    EXPECT_FLOAT_EQ(tent.Evaluate1D(0.25f), 0.75f);
    // Gaussian: pbrt-v4 style, the value at the radius subtracted: continuous at the edge.
    tr::Filter g = tr::DefaultFilter(tr::Filter::Kind::Gaussian);
    EXPECT_NEAR(g.Evaluate1D(g.radius - 1e-4f), 0.0f, 1e-4f);
    double s = g.sigma, pi = 3.14159265358979323846;
    double expect = std::exp(-0.5 / (s * s)) - std::exp(-1.5 * 1.5 / (2 * s * s));
    EXPECT_NEAR(g.Evaluate1D(1.0f), expect / std::sqrt(2 * pi * s * s), 1e-6);
    // Lanczos a = 2: zero at the integers, negative lobe between 1 and 2, sinc(x) sinc(x/2).
    tr::Filter l = tr::DefaultFilter(tr::Filter::Kind::Lanczos);
    EXPECT_EQ(l.radius, 2.0f);
    EXPECT_NEAR(l.Evaluate1D(1.0f), 0.0f, 1e-6f);
    EXPECT_LT(l.Evaluate1D(1.5f), 0.0f);
    double x = 0.7;
    double sinc = std::sin(pi * x) / (pi * x), sinc2 = std::sin(pi * x / 2) / (pi * x / 2);
    EXPECT_NEAR(l.Evaluate1D(float(x)), sinc * sinc2, 1e-6);
    EXPECT_FLOAT_EQ(l.Evaluate1D(0.0f), 1.0f);
}

TEST(Filter, Parse) {
    tr::Filter f;
    std::string error;
    for (tr::Filter::Kind kind : kKinds) {
        ASSERT_TRUE(tr::ParseFilter(tr::FilterName(kind), &f, &error)) << error;
        EXPECT_EQ(f.kind, kind);
        EXPECT_EQ(f.radius, tr::DefaultFilter(kind).radius);
    }
    ASSERT_TRUE(tr::ParseFilter("lanczos:3", &f, &error)) << error;
    EXPECT_EQ(f.kind, tr::Filter::Kind::Lanczos);
    EXPECT_EQ(f.radius, 3.0f);
    EXPECT_FALSE(tr::ParseFilter("mitchell", &f, &error));
    EXPECT_NE(error.find("lanczos"), std::string::npos) << "lists the valid names: " << error;
    EXPECT_FALSE(tr::ParseFilter("box:-1", &f, &error));
    EXPECT_FALSE(tr::ParseFilter("box:x", &f, &error));
    // The Gaussian's two parameters (pbrt-v4's radius and sigma).
    ASSERT_TRUE(tr::ParseFilter("gaussian:2", &f, &error)) << error;
    EXPECT_EQ(f.radius, 2.0f);
    EXPECT_EQ(f.sigma, 2.0f / 3.0f);  // the default's shape, stretched
    ASSERT_TRUE(tr::ParseFilter("gaussian:radius=2,sigma=0.5", &f, &error)) << error;
    EXPECT_EQ(f.radius, 2.0f);
    EXPECT_EQ(f.sigma, 0.5f);
    ASSERT_TRUE(tr::ParseFilter("gaussian:sigma=0.4", &f, &error)) << error;
    EXPECT_FLOAT_EQ(f.radius, 1.2f);
    ASSERT_TRUE(tr::ParseFilter("tent:radius=1.5", &f, &error)) << error;
    EXPECT_EQ(f.radius, 1.5f);
    for (const char* bad : {"gaussian:radius=2,radius=3", "box:sigma=1", "gaussian:sigma=0",
                            "gaussian:foo=1", "gaussian:radius=", "gaussian:radius=2,",
                            "gaussian:sigma=6"}) {
        error.clear();
        EXPECT_FALSE(tr::ParseFilter(bad, &f, &error)) << bad;
        EXPECT_NE(error.find(bad), std::string::npos) << bad << ": " << error;
        EXPECT_EQ(error.find('\n'), std::string::npos) << error;
    }
    ASSERT_FALSE(tr::ParseFilter("gaussian:radius=2,radius=2", &f, &error));
    EXPECT_NE(error.find("radius given twice"), std::string::npos) << error;
    // FilterSpec reads back to the same filter (the EXR's tessera:filter attribute).
    for (const char* spec : {"gaussian", "gaussian:2", "gaussian:radius=2,sigma=0.5", "box",
                             "lanczos:3", "tent:1.25"}) {
        tr::Filter a, b;
        ASSERT_TRUE(tr::ParseFilter(spec, &a, &error)) << error;
        ASSERT_TRUE(tr::ParseFilter(tr::FilterSpec(a), &b, &error)) << spec << ": " << error;
        EXPECT_EQ(a.kind, b.kind) << spec;
        EXPECT_EQ(a.radius, b.radius) << spec;
        EXPECT_EQ(a.sigma, b.sigma) << spec << " -> " << tr::FilterSpec(a);
    }
    EXPECT_EQ(tr::FilterSpec(tr::DefaultFilter(tr::Filter::Kind::Gaussian)), "gaussian:1.5");
}

// ---- constant radiance -------------------------------------------------------------------

TEST(Film, ConstantRadianceIsExactWithEveryFilterAndVaryingCounts) {
    const glm::vec3 L(0.3f, 0.5f, 7.0f);
    for (tr::Filter::Kind kind : kKinds) {
        SCOPED_TRACE(tr::FilterName(kind));
        tr::FilmOptions options;
        options.resolution = {37, 29};
        options.filter = tr::DefaultFilter(kind);
        tr::Film film(options);
        for (const tr::Bounds2i& b : film.TileBounds(8)) {
            tr::FilmTile tile = film.MakeTile(b);
            SplatTile(tile, 2, true, L);
            film.MergeTile(tile);
        }
        int empty = 0, checked = 0;
        for (int y = 0; y < 29; ++y)
            for (int x = 0; x < 37; ++x) {
                ASSERT_EQ(film.SampleCount(x, y), uint32_t(CountInPixel(x, y, 2)));
                if (film.WeightSum(x, y) == 0.0) {
                    // Only a box filter leaves a pixel without samples unweighted.
                    EXPECT_EQ(kind, tr::Filter::Kind::Box);
                    EXPECT_EQ(film.SampleCount(x, y), 0u);
                    EXPECT_EQ(film.Pixel(x, y), glm::vec3(0.0f));
                    ++empty;
                    continue;
                }
                glm::vec3 p = film.Pixel(x, y);
                for (int c = 0; c < 3; ++c) ASSERT_NEAR(p[c], L[c], 1e-6 * L[c]) << x << "," << y;
                ++checked;
            }
        EXPECT_GT(checked, 37 * 29 * 3 / 4);
        if (kind == tr::Filter::Kind::Box) {
            EXPECT_GT(empty, 0) << "the pattern has empty pixels";
        }
    }
}

TEST(Film, CropWindowAndTiles) {
    tr::FilmOptions options;
    options.resolution = {40, 30};
    options.crop = {5, 3, 38, 29};
    tr::Film film(options);
    tr::Bounds2i c = film.CropBounds();
    EXPECT_EQ(c.x0, 5);
    EXPECT_EQ(c.y1, 29);
    // Gaussian radius 1.5: samples reach one pixel beyond their own, plus one for a position
    // rounded onto its pixel's far edge; clipped to the image.
    tr::Bounds2i s = film.SampleBounds();
    EXPECT_EQ(s.x0, 3);
    EXPECT_EQ(s.y0, 1);
    EXPECT_EQ(s.x1, 40);
    EXPECT_EQ(s.y1, 30);
    size_t pixels = 0;
    std::vector<tr::Bounds2i> tiles = film.TileBounds(16);
    for (const auto& t : tiles) {
        EXPECT_GE(t.x0, s.x0);
        EXPECT_LE(t.x1, s.x1);
        // The full image's grid: a tile never straddles a multiple of 16.
        EXPECT_EQ(t.x0 / 16, (t.x1 - 1) / 16);
        EXPECT_EQ(t.y0 / 16, (t.y1 - 1) / 16);
        pixels += size_t(t.Width()) * t.Height();
    }
    EXPECT_EQ(pixels, size_t(s.Width()) * s.Height()) << "tiles cover the sampled pixels once";
    EXPECT_EQ(tiles.size(), 3u * 2u);
    // The padded tile reaches exactly the pixels a Lanczos-2 splat can touch.
    options.filter = tr::DefaultFilter(tr::Filter::Kind::Lanczos);
    tr::FilmTile tile = tr::Film(options).MakeTile({8, 8, 16, 16});
    EXPECT_EQ(tile.PaddedBounds().x0, 6);
    EXPECT_EQ(tile.PaddedBounds().x1, 18);
    options.filter = tr::DefaultFilter(tr::Filter::Kind::Box);
    tile = tr::Film(options).MakeTile({8, 8, 16, 16});
    EXPECT_EQ(tile.PaddedBounds().x0, 8);
    EXPECT_EQ(tile.PaddedBounds().y1, 16);
}

TEST(Film, SplatReachesNeighbourTilesAcrossTheMargin) {
    // One sample at the right edge of tile 0 must weight pixels of tile 1 (tent, radius 1).
    tr::FilmOptions options;
    options.resolution = {8, 1};
    options.filter = tr::DefaultFilter(tr::Filter::Kind::Tent);
    tr::Film film(options);
    std::vector<tr::Bounds2i> tiles = film.TileBounds(4);
    ASSERT_EQ(tiles.size(), 2u);
    tr::FilmTile t0 = film.MakeTile(tiles[0]);
    t0.AddSample({3.75f, 0.5f}, glm::vec3(2.0f));
    film.MergeTile(t0);
    film.MergeTile(film.MakeTile(tiles[1]));
    EXPECT_NEAR(film.WeightSum(4, 0), 0.25, 1e-7);  // centre 4.5, distance 0.75
    EXPECT_NEAR(film.WeightSum(3, 0), 0.75, 1e-7);
    EXPECT_EQ(film.WeightSum(2, 0), 0.0);
    EXPECT_FLOAT_EQ(film.Pixel(4, 0).g, 2.0f);
    EXPECT_EQ(film.SampleCount(3, 0), 1u);
    EXPECT_EQ(film.SampleCount(4, 0), 0u);
}

TEST(Film, SplatWeightsAreTheFilter) {
    // The film evaluates the filter its own (faster) way; it must agree with Filter::Evaluate.
    for (tr::Filter::Kind kind : kKinds)
        for (float radius : {0.5f, 1.0f, 1.5f, 2.0f, 3.0f}) {
            tr::FilmOptions options;
            options.resolution = {12, 12};
            options.filter = tr::DefaultFilter(kind);
            options.filter.radius = radius;
            for (int s = 0; s < 20; ++s) {
                Point2f p = Position(5, 6, s + 1);
                if (s == 0) p = {5.5f, 6.5f};  // exactly on a pixel centre
                tr::Film film(options);
                tr::FilmTile tile = film.MakeTile(film.CropBounds());
                tile.AddSample(p, glm::vec3(1.0f));
                film.MergeTile(tile);
                for (int y = 0; y < 12; ++y)
                    for (int x = 0; x < 12; ++x) {
                        double expect = options.filter.Evaluate(p.x - (x + 0.5f), p.y - (y + 0.5f));
                        ASSERT_NEAR(film.WeightSum(x, y), expect, 2e-6)
                            << tr::FilterName(kind) << " r " << radius << " at " << x << "," << y;
                    }
            }
        }
}

// ---- determinism -------------------------------------------------------------------------

TEST(Film, ThreadCountDoesNotChangeABit) {
    for (tr::Filter::Kind kind : {tr::Filter::Kind::Gaussian, tr::Filter::Kind::Lanczos}) {
        tr::FilmOptions options;
        options.resolution = {61, 45};
        options.filter = tr::DefaultFilter(kind);
        options.aovs = true;
        tr::Film reference(options);
        for (const tr::Bounds2i& b : reference.TileBounds(16)) {
            tr::FilmTile tile = reference.MakeTile(b);
            SplatTile(tile, 3, false, {});
            reference.MergeTile(tile);
        }
        for (int threads : {1, 2, 3, 8}) {
            tr::Film film = RenderThreaded(options, threads, 16);
            for (int y = 0; y < 45; ++y)
                for (int x = 0; x < 61; ++x) {
                    glm::vec3 a = reference.Pixel(x, y), b = film.Pixel(x, y);
                    ASSERT_EQ(std::memcmp(&a, &b, sizeof a), 0) << threads << " threads";
                    double wa = reference.WeightSum(x, y), wb = film.WeightSum(x, y);
                    ASSERT_EQ(std::memcmp(&wa, &wb, sizeof wa), 0);
                    float va = reference.Variance(x, y), vb = film.Variance(x, y);
                    ASSERT_EQ(std::memcmp(&va, &vb, sizeof va), 0);
                }
        }
    }
}

TEST(Film, AovsAreBoxFilteredMeans) {
    tr::FilmOptions options;
    options.resolution = {4, 4};
    options.aovs = true;
    tr::Film film(options);
    tr::FilmTile tile = film.MakeTile(film.CropBounds());
    const float lum[] = {1.0f, 2.0f, 4.0f};
    for (int i = 0; i < 3; ++i) {
        tr::SampleAovs a;
        a.albedo = glm::vec3(0.2f * float(i));
        a.normal = glm::vec3(0.0f, 1.0f, 0.0f);
        a.depth = float(i + 1);
        tile.AddSample({1.25f + 0.25f * i, 2.5f}, glm::vec3(lum[i]), &a);
    }
    film.MergeTile(tile);
    EXPECT_EQ(film.SampleCount(1, 2), 3u);
    EXPECT_NEAR(film.Albedo(1, 2).r, 0.2f, 1e-6f);
    EXPECT_EQ(film.Normal(1, 2), glm::vec3(0.0f, 1.0f, 0.0f));
    EXPECT_NEAR(film.Depth(1, 2), 2.0f, 1e-6f);
    // Sample variance of {1, 2, 4} is 7/3; of the mean, 7/9.
    EXPECT_NEAR(film.Variance(1, 2), 7.0f / 9.0f, 1e-6f);
    EXPECT_EQ(film.Variance(0, 0), 0.0f);
}

// ---- output ------------------------------------------------------------------------------

TEST(ImageIo, ExrRoundTripWithAovsAndMetadata) {
    tr::FilmOptions options;
    options.resolution = {23, 17};
    options.crop = {2, 1, 21, 16};
    options.aovs = true;
    tr::Film film(options);
    for (const tr::Bounds2i& b : film.TileBounds(16)) {
        tr::FilmTile tile = film.MakeTile(b);
        SplatTile(tile, 3, false, {});
        film.MergeTile(tile);
    }
    tr::ImageMetadata meta;
    meta.spp = 3;
    meta.sampler = "global-jitter";
    meta.integrator = "path";
    meta.scene = "test scene";
    meta.seed = 0xfedcba9876543210ull;
    meta.renderSeconds = 1.25;
    std::string path = TempPath("roundtrip.exr"), error;
    ASSERT_TRUE(film.Write(path, meta, 0.0f, &error)) << error;

    auto in = OIIO::ImageInput::open(path);
    ASSERT_TRUE(in) << OIIO::geterror();
    const OIIO::ImageSpec& spec = in->spec();
    EXPECT_EQ(spec.width, 19);
    EXPECT_EQ(spec.height, 15);
    EXPECT_EQ(spec.x, 2);
    EXPECT_EQ(spec.y, 1);
    EXPECT_EQ(spec.full_width, 23);
    EXPECT_EQ(spec.full_height, 17);
    EXPECT_EQ(spec.format, OIIO::TypeDesc::FLOAT);
    EXPECT_EQ(spec.get_int_attribute("tessera:spp"), 3);
    EXPECT_EQ(spec.get_string_attribute("tessera:sampler"), "global-jitter");
    EXPECT_EQ(spec.get_string_attribute("tessera:integrator"), "path");
    EXPECT_EQ(spec.get_string_attribute("tessera:scene"), "test scene");
    EXPECT_EQ(spec.get_string_attribute("tessera:seed"), "18364758544493064720");
    EXPECT_FLOAT_EQ(spec.get_float_attribute("tessera:renderSeconds"), 1.25f);
    EXPECT_EQ(spec.get_string_attribute("tessera:filter"), "gaussian:1.5");
    const std::vector<std::string> names = {"R", "G", "B", "albedo.R", "albedo.G", "albedo.B",
                                            "normal.X", "normal.Y", "normal.Z", "depth.Z",
                                            "sampleCount", "variance"};
    ASSERT_EQ(spec.nchannels, int(names.size()));
    std::vector<int> channelOf(names.size(), -1);
    for (size_t i = 0; i < names.size(); ++i)
        for (int c = 0; c < spec.nchannels; ++c)
            if (spec.channelnames[c] == names[i]) channelOf[i] = c;
    for (size_t i = 0; i < names.size(); ++i) ASSERT_GE(channelOf[i], 0) << names[i];
    std::vector<float> data(size_t(spec.width) * spec.height * spec.nchannels);
    ASSERT_TRUE(in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, data.data()));
    in->close();
    for (int y = 1; y < 16; ++y)
        for (int x = 2; x < 21; ++x) {
            const float* p = &data[(size_t(y - 1) * 19 + (x - 2)) * spec.nchannels];
            glm::vec3 c = film.Pixel(x, y);
            // float32 channels: bit-exact round trip.
            ASSERT_EQ(p[channelOf[0]], c.r);
            ASSERT_EQ(p[channelOf[1]], c.g);
            ASSERT_EQ(p[channelOf[2]], c.b);
            ASSERT_EQ(p[channelOf[3]], film.Albedo(x, y).r);
            ASSERT_EQ(p[channelOf[8]], film.Normal(x, y).z);
            ASSERT_EQ(p[channelOf[9]], film.Depth(x, y));
            ASSERT_EQ(p[channelOf[10]], float(film.SampleCount(x, y)));
            ASSERT_EQ(p[channelOf[11]], film.Variance(x, y));
        }
    fs::remove(path);
    EXPECT_TRUE(NoTempLeft(fs::temp_directory_path(), fs::path(path).filename().string() + "."));
}

// EXR files are written by OpenEXR in the loader (no image module): what OpenImageIO then reads
// back -- windows, channels in order, pixels, every attribute by name, type and value -- is
// what it reads from the file OpenImageIO itself writes for the same image (but the time).
TEST(ImageIo, ExrFromOpenExrReadsBackAsOpenImageIosOwn) {
    tr::FloatImage image;
    image.width = 5, image.height = 3, image.originX = 2, image.originY = 1;
    image.fullWidth = 9, image.fullHeight = 6;
    image.channels = {"R", "G", "B", "variance", "normal.X", "albedo.R"};
    for (size_t i = 0; i < size_t(5 * 3 * 6); ++i) image.pixels.push_back(0.37f * float(i) - 4.0f);
    tr::ImageAttributes attributes;
    attributes.ints = {{"tessera:spp", 7}};
    attributes.floats = {{"tessera:renderSeconds", 0.125f}};
    attributes.strings = {{"tessera:sampler", "sobol"}, {"tessera:seed", "42"}};
    const std::string ours = TempPath("openexr.exr"), theirs = TempPath("oiio.exr");
    std::string error;
    ASSERT_TRUE(tr::WriteExr(ours, image, attributes, &error)) << error;
    {   // OpenImageIO writing the spec that WriteExr describes.
        OIIO::ImageSpec spec(image.width, image.height, int(image.channels.size()),
                             OIIO::TypeDesc::FLOAT);
        spec.x = image.originX, spec.y = image.originY;
        spec.full_width = image.fullWidth, spec.full_height = image.fullHeight;
        spec.channelnames = image.channels;
        spec.alpha_channel = -1;
        spec.attribute("compression", "zip");
        spec.attribute("Software", "tessera 0.1.0");
        spec.attribute("tessera:spp", 7);
        spec.attribute("tessera:renderSeconds", 0.125f);
        spec.attribute("tessera:sampler", "sobol");
        spec.attribute("tessera:seed", "42");
        auto out = OIIO::ImageOutput::create(theirs);
        ASSERT_TRUE(out && out->open(theirs, spec));
        ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, image.pixels.data()));
        ASSERT_TRUE(out->close());
    }
    auto read = [](const std::string& path, OIIO::ImageSpec* spec, std::vector<float>* px) {
        auto in = OIIO::ImageInput::open(path);
        ASSERT_TRUE(in) << OIIO::geterror();
        *spec = in->spec();
        px->resize(size_t(spec->width) * spec->height * spec->nchannels);
        ASSERT_TRUE(in->read_image(0, 0, 0, spec->nchannels, OIIO::TypeDesc::FLOAT, px->data()));
    };
    OIIO::ImageSpec a, b;
    std::vector<float> pa, pb;
    read(ours, &a, &pa);
    read(theirs, &b, &pb);
    EXPECT_EQ(a.x, b.x);
    EXPECT_EQ(a.y, b.y);
    EXPECT_EQ(a.width, b.width);
    EXPECT_EQ(a.height, b.height);
    EXPECT_EQ(a.full_x, b.full_x);
    EXPECT_EQ(a.full_width, b.full_width);
    EXPECT_EQ(a.full_height, b.full_height);
    EXPECT_EQ(a.format, b.format);
    EXPECT_EQ(a.channelnames, b.channelnames);
    EXPECT_EQ(a.alpha_channel, b.alpha_channel);
    EXPECT_EQ(pa, pb);
    ASSERT_EQ(a.extra_attribs.size(), b.extra_attribs.size());
    for (const OIIO::ParamValue& p : b.extra_attribs) {
        const OIIO::ParamValue* q = a.find_attribute(p.name());
        ASSERT_TRUE(q) << p.name();
        EXPECT_EQ(q->type(), p.type()) << p.name();
        if (p.name() != "DateTime") {
            EXPECT_EQ(q->get_string(), p.get_string()) << p.name();
        }
    }
    fs::remove(ours);
    fs::remove(theirs);
}

// What the OpenEXR writer does not handle (here 8-bit pixels) still goes to OpenImageIO.
TEST(ImageIo, ExrOfAnotherPixelTypeGoesThroughOpenImageIo) {
    namespace io = tessera::imageio;
    const std::string path = TempPath("bytes.exr");
    std::string error;
    auto out = io::CreateOutput(path, &error);
    ASSERT_TRUE(out) << error;
    io::OutputSpec spec;
    spec.width = 2, spec.height = 1, spec.nchannels = 3;
    spec.format = io::PixelType::UInt8;
    const uint8_t px[6] = {0, 51, 102, 153, 204, 255};
    ASSERT_TRUE(out->open(path, spec) && out->WriteImage(io::PixelType::UInt8, px)) << out->geterror();
    ASSERT_TRUE(out->close());
    auto in = OIIO::ImageInput::open(path);
    ASSERT_TRUE(in) << OIIO::geterror();
    EXPECT_EQ(in->spec().format, OIIO::TypeDesc::HALF);  // OpenImageIO's choice for 8-bit EXR
    std::vector<uint8_t> back(6);
    ASSERT_TRUE(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, back.data()));
    for (int i = 0; i < 6; ++i) EXPECT_EQ(back[i], px[i]) << i;
    in->close();
    fs::remove(path);
}

TEST(ImageIo, PngIsSrgbEncodedWithExposure) {
    // Known sRGB codes: linear 0.5 -> 188, 0.2 -> 124, 0.0031308 -> 10 (the linear segment's
    // end: 12.92 * 0.0031308 * 255 = 10.3), 1 and above -> 255.
    EXPECT_EQ(tr::EncodeSrgb8(0.5f), 188);
    EXPECT_EQ(tr::EncodeSrgb8(0.2f), 124);
    EXPECT_EQ(tr::EncodeSrgb8(0.0031308f), 10);
    EXPECT_EQ(tr::EncodeSrgb8(0.001f), 3);
    EXPECT_EQ(tr::EncodeSrgb8(0.0f), 0);
    EXPECT_EQ(tr::EncodeSrgb8(-1.0f), 0);
    EXPECT_EQ(tr::EncodeSrgb8(3.0f), 255);
    EXPECT_NEAR(tr::LinearToSrgb(0.5f), 0.735357f, 1e-5f);

    tr::FilmOptions options;
    options.resolution = {3, 2};
    options.filter = tr::DefaultFilter(tr::Filter::Kind::Box);
    tr::Film film(options);
    tr::FilmTile tile = film.MakeTile(film.CropBounds());
    const float values[6] = {0.0f, 0.05f, 0.1f, 0.25f, 0.5f, 2.0f};
    for (int i = 0; i < 6; ++i)
        tile.AddSample({i % 3 + 0.5f, i / 3 + 0.5f}, glm::vec3(values[i], 0.0f, 1.0f));
    film.MergeTile(tile);
    std::string path = TempPath("srgb.png"), error;
    ASSERT_TRUE(film.Write(path, {}, 1.0f, &error)) << error;  // exposure 1: doubled
    auto in = OIIO::ImageInput::open(path);
    ASSERT_TRUE(in) << OIIO::geterror();
    ASSERT_EQ(in->spec().nchannels, 3);
    EXPECT_EQ(in->spec().format, OIIO::TypeDesc::UINT8);
    std::vector<uint8_t> px(18);
    ASSERT_TRUE(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, px.data()));
    in->close();
    for (int i = 0; i < 6; ++i) {
        float v = 2.0f * values[i];
        double s = v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(double(v), 1 / 2.4) - 0.055;
        EXPECT_EQ(px[3 * i], uint8_t(std::lround(std::min(s, 1.0) * 255))) << "pixel " << i;
        EXPECT_EQ(px[3 * i + 1], 0);
        EXPECT_EQ(px[3 * i + 2], 255);
    }
    fs::remove(path);
}

TEST(ImageIo, UnwritablePathFailsCleanly) {
    tr::FilmOptions options;
    options.resolution = {4, 4};
    tr::Film film(options);
    std::string error;
    // A directory that does not exist, and a "directory" that is a regular file.
    std::string dir = TempPath("no-such-dir");
    std::string file = TempPath("plain-file");
    { std::FILE* f = std::fopen(file.c_str(), "w"); ASSERT_TRUE(f); std::fclose(f); }
    for (std::string path : {dir + "/out.exr", dir + "/out.png", file + "/out.exr"}) {
        error.clear();
        EXPECT_FALSE(film.Write(path, {}, 0.0f, &error)) << path;
        EXPECT_NE(error.find(path), std::string::npos) << "names the file: " << error;
        EXPECT_FALSE(fs::exists(path));
    }
    EXPECT_FALSE(fs::exists(dir));
    fs::remove(file);
    // A bad extension is refused before anything is written.
    std::string bad = TempPath("out.tiff");
    EXPECT_FALSE(tr::CheckImageExtension(bad, &error));
    EXPECT_FALSE(film.Write(bad, {}, 0.0f, &error));
    EXPECT_NE(error.find(".tiff"), std::string::npos);
    EXPECT_FALSE(fs::exists(bad));
    EXPECT_TRUE(tr::CheckImageExtension("a/b.EXR", &error));
    EXPECT_TRUE(tr::CheckImageExtension("b.png", &error));
    EXPECT_FALSE(tr::CheckImageExtension("png", &error));
}

TEST(ImageIo, ReplacesAnExistingFileOnlyWhenComplete) {
    tr::FilmOptions options;
    options.resolution = {4, 4};
    tr::Film film(options);
    std::string path = TempPath("replace.exr"), error;
    { std::FILE* f = std::fopen(path.c_str(), "w"); ASSERT_TRUE(f); std::fputs("old", f); std::fclose(f); }
    ASSERT_TRUE(film.Write(path, {}, 0.0f, &error)) << error;
    auto in = OIIO::ImageInput::open(path);
    ASSERT_TRUE(in) << "the old file was replaced by a valid EXR";
    in->close();
    EXPECT_TRUE(NoTempLeft(fs::temp_directory_path(), fs::path(path).filename().string() + "."));
    fs::remove(path);
}
