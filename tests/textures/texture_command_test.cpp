// The `tessera texture` commands: build, synth, viewer; one clear line for bad input; and the
// WebGL2 viewer rendered in headless Chromium against `tessera texture synth` for the same,
// texel-aligned view (skipped when no chromium is installed).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "tessera/textures/image.h"
#include "tessera/textures/tile_directory.h"
#include "tessera/tiling/deterministic_coloring.h"
#include "tessera/tiling/pruned_packing.h"

namespace {

namespace fs = std::filesystem;

#ifdef TESSERA_TOOL
const std::string kTool = TESSERA_TOOL;
#else
const std::string kTool;
#endif
const std::string kData = TESSERA_DATA_DIR;

std::string Shell(const std::string& cmd, int* status) {
    std::string out;
    FILE* f = popen((cmd + " 2>&1").c_str(), "r");
    char buf[4096];
    while (f && fgets(buf, sizeof buf, f)) out += buf;
    *status = f ? pclose(f) : -1;
    return out;
}

std::string Slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

class TextureCommand : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        dir_ = fs::temp_directory_path() / ("tessera-texcmd-" + std::to_string(getpid()));
        fs::create_directories(dir_);
        if (kTool.empty() || !fs::exists(kTool)) return;
        // A small complete C = 2 set of 32 x 32 tiles from a shipped exemplar (~0.2 s).
        buildOutput_ = Shell(kTool + " texture build --exemplar " + kData +
                               "/exemplars/stone33.png --exemplar " + kData +
                               "/exemplars/walnut.png --colors 2 --set complete --tile-size 32 "
                               "--seed 3 -o " + (dir_ / "set").string(),
                           &buildStatus_);
    }
    // A pruned C = 4 set of 16 x 16 tiles for a left-to-right colour ramp on 7 x 5 tiles (the
    // ramp never lets colours 0 and 3 meet: 146 tiles), in the shipped pruned packing.
    static void BuildPrunedSet() {
        if (prunedStatus_ >= 0) return;
        tessera::textures::Image ramp(64, 1);
        for (int x = 0; x < 64; ++x)
            for (int c = 0; c < 3; ++c) ramp.rgb[size_t(3 * x + c)] = float(x) / 63.0f;
        std::string error;
        if (!tessera::textures::WriteImageFile(P("ramp.png"), ramp, &error)) {
            prunedOutput_ = error;
            prunedStatus_ = 1;
            return;
        }
        prunedOutput_ = Shell(kTool + " texture build --exemplar " + kData +
                                  "/exemplars/stone33.png --exemplar " + kData +
                                  "/exemplars/walnut.png --colors 4 --set pruned --rho " +
                                  P("ramp.png") + " --size 7x5 --tile-size 16 --seed 3 -o " +
                                  P("pruned"),
                              &prunedStatus_);
    }
    static void TearDownTestSuite() { fs::remove_all(dir_); }
    void SetUp() override {
        if (kTool.empty() || !fs::exists(kTool)) GTEST_SKIP() << "tessera command not built";
        ASSERT_EQ(buildStatus_, 0) << buildOutput_;
    }
    static std::string P(const std::string& name) { return (dir_ / name).string(); }
    static fs::path dir_;
    static std::string buildOutput_, prunedOutput_;
    static int buildStatus_, prunedStatus_;
};
fs::path TextureCommand::dir_;
std::string TextureCommand::buildOutput_, TextureCommand::prunedOutput_;
int TextureCommand::buildStatus_ = -1, TextureCommand::prunedStatus_ = -1;

TEST_F(TextureCommand, PrunedSetsGoIntoOnePrunedPacking) {
    BuildPrunedSet();
    ASSERT_EQ(prunedStatus_, 0) << prunedOutput_;
    tessera::textures::TileDirectory d;
    std::string error;
    ASSERT_TRUE(tessera::textures::ReadTileDirectory(P("pruned"), &d, &error)) << error;
    EXPECT_EQ(d.info.layout, "packing");
    ASSERT_EQ(d.info.excludedPairs.size(), 1u);
    EXPECT_TRUE((d.info.excludedPairs[0] == tessera::tiling::ColorPair{0, 3}));
    EXPECT_EQ(d.tileSet.size(), 146);
    tessera::tiling::PrunedPackingInfo info;
    ASSERT_TRUE(tessera::tiling::ValidatePrunedPacking(d.info.grid, &info, &error)) << error;
    EXPECT_EQ(info.set.tiles, d.tileSet.tiles);
    // Every cell of the packing texture shows its tile; a duplicate is an identical copy.
    const int t = d.info.tileSize;
    const auto& g = d.info.grid;
    ASSERT_EQ(d.texture.width, g.width * t);
    for (int r = 0; r < g.height; ++r)
        for (int x = 0; x < g.width; ++x) {
            const tessera::textures::Image cell = tessera::textures::Crop(d.texture, x * t, r * t, t, t);
            EXPECT_EQ(cell.rgb, d.tiles[size_t(g.rows[size_t(r) * size_t(g.width) + size_t(x)])].rgb);
        }
    // The semi-stochastic synthesis over the same ramp uses only tiles of the set.
    int status = 0;
    const std::string out = Shell(kTool + " texture synth " + P("pruned") +
                                      " --method semistochastic --rho " + P("ramp.png") +
                                      " --size 7x5 --seed 4 -o " + P("pruned-synth.png"),
                                  &status);
    EXPECT_EQ(status, 0) << out;
}

TEST_F(TextureCommand, BuildWritesTheDirectoryAndSynthIsReproducible) {
    for (const char* f : {"tiles.json", "tiles.png", "tiles.exr", "sources.png", "packing.txt"})
        EXPECT_TRUE(fs::exists(P("set/") + f)) << f;
    int status = 0;
    const std::string out = Shell(kTool + " texture synth " + P("set") +
                                    " --method stochastic --size 5x4 --seed 2 --measure -o " +
                                    P("a.png"), &status);
    ASSERT_EQ(status, 0) << out;
    EXPECT_NE(out.find("seams: cut"), std::string::npos) << out;
    Shell(kTool + " texture synth " + P("set") + " --method stochastic --size 5x4 --seed 2 -o " +
            P("b.png"), &status);
    ASSERT_EQ(status, 0);
    EXPECT_EQ(Slurp(P("a.png")), Slurp(P("b.png")));
    tessera::textures::Image img;
    std::string error;
    ASSERT_TRUE(tessera::textures::ReadImageFile(P("a.png"), &img, &error)) << error;
    EXPECT_EQ(img.width, 5 * 32);
    EXPECT_EQ(img.height, 4 * 32);
}

TEST_F(TextureCommand, BadInputGivesOneLineAndNoOutput) {
    struct Case {
        std::string args, expect;
    };
    const Case cases[] = {
        {"texture build --exemplar " + P("none.png") + " --colors 2 -o " + P("x"), "none.png"},
        {"texture build --exemplar " + kData + "/exemplars/ground1.png --colors 2 --tile-size 101 -o " + P("x"),
         "smaller than the tile size"},
        {"texture build --exemplar " + kData + "/exemplars/ground1.png --colors 2 --set odd -o " + P("x"),
         "--set odd"},
        {"texture build --exemplar " + kData + "/exemplars/ground1.png --colors 3 --set pruned -o " + P("x"),
         "--pairs"},
        {"texture synth " + P("set") + " --method sideways -o " + P("y.png"), "--method"},
        {"texture synth " + P("nothing") + " -o " + P("y.png"), "tiles.json"},
        {"texture synth " + P("set") + " --method semistochastic -o " + P("y.png"), "rho"},
        {"texture viewer " + P("set") + " --size 0x3 -o " + P("v.html"), "--size"},
    };
    for (const Case& c : cases) {
        int status = 0;
        const std::string out = Shell(kTool + " " + c.args, &status);
        EXPECT_NE(status, 0) << c.args;
        EXPECT_EQ(out.rfind("tessera: ", 0), 0u) << out;
        EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << out;
        EXPECT_NE(out.find(c.expect), std::string::npos) << out;
    }
    EXPECT_FALSE(fs::exists(P("x")));
    EXPECT_FALSE(fs::exists(P("y.png")));
    EXPECT_FALSE(fs::exists(P("v.html")));
}

std::string FindChromium() {
    for (const char* c : {"/usr/bin/chromium", "/usr/bin/chromium-browser", "/usr/bin/google-chrome"})
        if (fs::exists(c)) return c;
    return "";
}

// Largest and mean absolute difference in 8-bit levels.
void Compare(const tessera::textures::Image& a, const tessera::textures::Image& b, double* maxDiff,
             double* meanDiff) {
    *maxDiff = 0;
    double sum = 0;
    for (size_t i = 0; i < a.rgb.size(); ++i) {
        const double d = std::abs(double(a.rgb[i]) - double(b.rgb[i])) * 255.0;
        *maxDiff = std::max(*maxDiff, d);
        sum += d;
    }
    *meanDiff = sum / double(a.rgb.size());
}

TEST_F(TextureCommand, ViewerInChromiumMatchesSynthAtMipLevelZero) {
    const std::string chromium = FindChromium();
    if (chromium.empty()) GTEST_SKIP() << "no chromium (Debian package chromium) installed";
    // A 7 x 5 deterministic tiling as the viewer's whole canvas, one texel per pixel, texel
    // centres on pixel centres: the viewer's textureGrad lookups land on level 0 exactly.
    int status = 0;
    std::string out = Shell(kTool + " texture synth " + P("set") +
                              " --method deterministic --size 7x5 -o " + P("synth.png"), &status);
    ASSERT_EQ(status, 0) << out;
    out = Shell(kTool + " texture viewer " + P("set") + " --size 7x5 -o " + P("viewer.html"), &status);
    ASSERT_EQ(status, 0) << out;
    const int w = 7 * 32, h = 5 * 32;
    const std::string url = "file://" + P("viewer.html") + "?x=0&y=0&scale=1&hud=0&w=" +
                            std::to_string(w) + "&h=" + std::to_string(h);
    // A hung browser fails the test after 3 minutes instead of stalling CI.
    const std::string common = "timeout 180 " + chromium + " --headless=new --no-sandbox --disable-gpu-sandbox "
                               "--use-angle=swiftshader --enable-unsafe-swiftshader "
                               "--force-color-profile=srgb --hide-scrollbars "
                               "--user-data-dir=" + P("chromium-profile") + " ";
    out = Shell(common + "--window-size=" + std::to_string(w) + "," + std::to_string(h) +
                  " --screenshot=" + P("shot.png") + " --virtual-time-budget=20000 '" + url + "'",
              &status);
    ASSERT_EQ(status, 0) << out;
    tessera::textures::Image shot, synth;
    std::string error;
    ASSERT_TRUE(tessera::textures::ReadImageFile(P("shot.png"), &shot, &error)) << error << "\n" << out;
    ASSERT_TRUE(tessera::textures::ReadImageFile(P("synth.png"), &synth, &error)) << error;
    ASSERT_EQ(shot.width, synth.width);
    ASSERT_EQ(shot.height, synth.height);
    double maxDiff = 0, meanDiff = 0;
    Compare(shot, synth, &maxDiff, &meanDiff);
    // 8-bit round trips through the browser's texture upload and canvas: at most a level or two.
    EXPECT_LE(maxDiff, 2.01) << "max |difference| in 8-bit levels";
    EXPECT_LT(meanDiff, 0.1) << "mean |difference| in 8-bit levels";

    // Far out in a 999999999^2 tiling (n1 = 30, n2 = 19: every 64-bit path and all three
    // y-term tables of the shader), a
    // 7 x 5-tile window against the library's DeterministicColoring pasting the same tiles.
    const int64_t size = 999999999, x0 = 987654321, r0 = 123456789;
    out = Shell(kTool + " texture viewer " + P("set") + " --size 999999999x999999999 -o " +
                    P("far.html"), &status);
    ASSERT_EQ(status, 0) << out;
    const std::string farUrl = "file://" + P("far.html") + "?x=" + std::to_string(x0 * 32) +
                               "&y=" + std::to_string(r0 * 32) + "&scale=1&hud=0&w=" +
                               std::to_string(w) + "&h=" + std::to_string(h);
    out = Shell(common + "--window-size=" + std::to_string(w) + "," + std::to_string(h) +
                    " --screenshot=" + P("far.png") + " --virtual-time-budget=20000 '" + farUrl + "'",
                &status);
    ASSERT_EQ(status, 0) << out;
    tessera::textures::TileDirectory dir;
    ASSERT_TRUE(tessera::textures::ReadTileDirectory(P("set"), &dir, &error)) << error;
    tessera::tiling::DeterministicColoring hc;
    ASSERT_TRUE(tessera::tiling::DeterministicColoring::Create(2, size, size, &hc, &error)) << error;
    tessera::textures::Image expect(w, h);
    for (int j = 0; j < 5; ++j)
        for (int i = 0; i < 7; ++i) {
            const uint32_t tx = uint32_t(x0 + i), ty = uint32_t(size - 1 - (r0 + j));
            const int64_t tile = tessera::tiling::TileIndex(hc.TileCorners(tx, ty), 2);
            tessera::textures::Paste(dir.tiles[size_t(tile)], i * 32, j * 32, &expect);
        }
    tessera::textures::Image far;
    ASSERT_TRUE(tessera::textures::ReadImageFile(P("far.png"), &far, &error)) << error;
    Compare(far, expect, &maxDiff, &meanDiff);
    EXPECT_LE(maxDiff, 2.01) << "far view: max |difference| in 8-bit levels";
    EXPECT_LT(meanDiff, 0.1) << "far view: mean |difference| in 8-bit levels";

    // A semi-stochastic tiling of the pruned set in its pruned packing (a stored tiling in the
    // page) against `texture synth` of the same tiling.
    BuildPrunedSet();
    ASSERT_EQ(prunedStatus_, 0) << prunedOutput_;
    const std::string rhoArgs = " --method semistochastic --rho " + P("ramp.png") + " --size 7x5 --seed 4 ";
    out = Shell(kTool + " texture synth " + P("pruned") + rhoArgs + "-o " + P("psynth.png"), &status);
    ASSERT_EQ(status, 0) << out;
    out = Shell(kTool + " texture viewer " + P("pruned") + rhoArgs + "-o " + P("pruned.html"), &status);
    ASSERT_EQ(status, 0) << out;
    const int pw = 7 * 16, ph = 5 * 16;
    // A fresh profile (a third run in one profile hung once on the loaded build machine).
    out = Shell(common + "--user-data-dir=" + P("chromium-profile-2") + " --window-size=" +
                    std::to_string(pw) + "," + std::to_string(ph) +
                    " --screenshot=" + P("pshot.png") + " --virtual-time-budget=20000 'file://" +
                    P("pruned.html") + "?x=0&y=0&scale=1&hud=0&w=" + std::to_string(pw) +
                    "&h=" + std::to_string(ph) + "'",
                &status);
    ASSERT_EQ(status, 0) << out;
    tessera::textures::Image pshot, psynth;
    ASSERT_TRUE(tessera::textures::ReadImageFile(P("pshot.png"), &pshot, &error)) << error;
    ASSERT_TRUE(tessera::textures::ReadImageFile(P("psynth.png"), &psynth, &error)) << error;
    ASSERT_EQ(pshot.width, psynth.width);
    ASSERT_EQ(pshot.height, psynth.height);
    Compare(pshot, psynth, &maxDiff, &meanDiff);
    EXPECT_LE(maxDiff, 2.01) << "pruned view: max |difference| in 8-bit levels";
    EXPECT_LT(meanDiff, 0.1) << "pruned view: mean |difference| in 8-bit levels";
}

}  // namespace
