// The error contract of docs/errors.md, end to end: a table of bad inputs (issue 14 and the
// `points` gaps of issue 9) through every subcommand. Each must exit with status 1, print
// exactly one line on stderr, starting with "tessera:", of bounded length, and leave no file
// in the output folder. Every leaf command found in `--help` also gets an unknown flag, so
// commands added later are covered without editing this table.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <spawn.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace fs = std::filesystem;

namespace {

struct Result {
    int status = -1;  // exit status, or 128 + signal
    std::string out, err;
};

std::string ShellQuote(const std::string& s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

std::string ReadAll(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

void WriteAll(const fs::path& p, const std::string& content) {
    std::ofstream(p, std::ios::binary) << content;
}

// The test's folder: in/ holds the inputs, out/ must stay empty.
const fs::path& Dir() {
    static const fs::path dir = [] {
        fs::path d = fs::temp_directory_path() / ("tessera-bad-input-" + std::to_string(getpid()));
        fs::remove_all(d);
        fs::create_directories(d / "in");
        fs::create_directories(d / "out");
        return d;
    }();
    return dir;
}

// TESSERA_BAD_INPUT_TOOL=/path/to/tessera runs the table against another build (e.g. an older
// one, to see which rows it fails).
std::string Tool() {
    const char* other = std::getenv("TESSERA_BAD_INPUT_TOOL");
    return other && *other ? other : TESSERA_TOOL;
}

Result RunTool(const std::vector<std::string>& args) {
    // A command that hangs (unbounded work) fails its row instead of the whole test.
    std::string cmd = "cd " + ShellQuote(Dir().string()) + " && timeout -s KILL 60 " +
                      ShellQuote(Tool());
    for (const std::string& a : args) cmd += " " + ShellQuote(a);
    cmd += " >run.out 2>run.err";
    int raw = std::system(cmd.c_str());
    Result r;
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
    r.out = ReadAll(Dir() / "run.out");
    r.err = ReadAll(Dir() / "run.err");
    return r;
}

std::string Join(const std::vector<std::string>& args) {
    std::string s;
    for (const std::string& a : args) s += (s.empty() ? "" : " ") + (a.size() > 80 ? a.substr(0, 80) + "..." : a);
    return s;
}

// The contract, for one invocation.
void ExpectOneLineError(const std::vector<std::string>& args, const std::string& mention = "") {
    SCOPED_TRACE("tessera " + Join(args));
    Result r = RunTool(args);
    EXPECT_EQ(r.status, 1) << r.err;
    ASSERT_FALSE(r.err.empty());
    EXPECT_EQ(r.err.rfind("tessera: ", 0), 0u) << r.err;
    EXPECT_EQ(r.err.back(), '\n');
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "more than one line: " << r.err;
    EXPECT_LE(r.err.size(), 420u) << r.err.substr(0, 200);
    for (unsigned char c : r.err.substr(0, r.err.size() - 1))
        EXPECT_FALSE(c < 0x20 || c == 0x7F) << "raw control character " << int(c) << ": " << r.err;
    if (!mention.empty()) {
        EXPECT_NE(r.err.find(mention), std::string::npos) << r.err;
    }
    std::vector<std::string> left;
    for (const auto& e : fs::directory_iterator(Dir() / "out")) left.push_back(e.path().filename());
    EXPECT_TRUE(left.empty()) << "left behind: " << left.front();
    for (const auto& e : fs::directory_iterator(Dir() / "out")) fs::remove_all(e.path());
}

// ---- inputs ------------------------------------------------------------------------------

std::string PointFile(int n, uint32_t seed) {
    std::string s = "# test points\n";
    uint64_t x = seed * 2654435761u + 1;
    for (int i = 0; i < n; ++i) {
        auto next = [&] {
            x = x * 6364136223846793005ull + 1442695040888963407ull;
            return double(x >> 11) / double(uint64_t(1) << 53);
        };
        double a = next(), b = next();
        s += std::to_string(a) + " " + std::to_string(b) + "\n";
    }
    return s;
}

std::string Base64(const std::string& bytes) {
    static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    size_t i = 0;
    for (; i + 2 < bytes.size(); i += 3) {
        uint32_t v = uint8_t(bytes[i]) << 16 | uint8_t(bytes[i + 1]) << 8 | uint8_t(bytes[i + 2]);
        for (int k = 3; k >= 0; --k) out += t[(v >> (6 * k)) & 63];
    }
    if (i < bytes.size()) {
        uint32_t v = uint8_t(bytes[i]) << 16 | (i + 1 < bytes.size() ? uint8_t(bytes[i + 1]) << 8 : 0);
        out += t[(v >> 18) & 63];
        out += t[(v >> 12) & 63];
        out += i + 1 < bytes.size() ? t[(v >> 6) & 63] : '=';
        out += '=';
    }
    return out;
}

// One triangle (positions in a data: URI), with optional extra JSON for the mesh, material,
// nodes, images.
std::string TriangleGltf(const std::string& meshName, const std::string& primitiveExtra,
                         const std::string& nodes, const std::string& extra) {
    float p[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    std::string bytes(reinterpret_cast<const char*>(p), sizeof p);
    return R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],)"
           R"("nodes":)" + nodes + R"(,)"
           R"("meshes":[{"name":)" + meshName + R"(,"primitives":[{"attributes":{"POSITION":0})" +
           primitiveExtra + R"(}]}],)"
           R"("buffers":[{"byteLength":36,"uri":"data:application/octet-stream;base64,)" +
           Base64(bytes) + R"("}],)"
           R"("bufferViews":[{"buffer":0,"byteLength":36}],)"
           R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3",)"
           R"("min":[0,0,0],"max":[1,1,0]}])" + extra + "}";
}

uint32_t Crc32(const std::string& data) {
    uint32_t c = 0xFFFFFFFFu;
    for (unsigned char b : data) {
        c ^= b;
        for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
    }
    return c ^ 0xFFFFFFFFu;
}
std::string BigEndian(uint32_t v) {
    return {char(v >> 24), char(v >> 16), char(v >> 8), char(v)};
}
// A PNG whose header declares w x h RGBA texels and whose data is one tiny (wrong) IDAT.
std::string PngHeaderOnly(uint32_t w, uint32_t h) {
    std::string ihdr = "IHDR" + BigEndian(w) + BigEndian(h) + std::string("\x08\x06\x00\x00\x00", 5);
    std::string idat = "IDAT" + std::string("\x78\x9c\x03\x00\x00\x00\x00\x01", 8);
    std::string png = "\x89PNG\r\n\x1a\n";
    for (const std::string& chunk : {ihdr, idat, std::string("IEND")})
        png += BigEndian(uint32_t(chunk.size() - 4)) + chunk + BigEndian(Crc32(chunk));
    return png;
}

class BadInput : public ::testing::Test {
  protected:
    static void TearDownTestSuite() { fs::remove_all(Dir()); }
    static void SetUpTestSuite() {
        const fs::path in = Dir() / "in";
        WriteAll(in / "p.txt", PointFile(64, 1));
        WriteAll(in / "q.txt", PointFile(32, 2));
        fs::create_directories(in / "folder");
        WriteAll(in / "garbage.bin", std::string("\x01\x02\xff\xfe\x1b[31m\ntessera: forged\n\x7f", 21));
        WriteAll(in / "longline.txt", std::string(12 << 20, '7'));
        WriteAll(in / "overflow.pack", "colors 3\nsize 999999999999999999 999999999999999999\n0\n");
        const std::string cornell = std::string(TESSERA_SCENES_DIR) + "/cornell-box/cornell_box.gltf";
        fs::copy_file(cornell, in / "cornell_box.gltf");
        fs::copy_file(fs::path(cornell).replace_filename("cornell_box.bin"), in / "cornell_box.bin");
        // Camera far out.
        WriteAll(in / "far_camera.gltf",
                 TriangleGltf("\"t\"", "", R"([{"mesh":0,"children":[1]},{"camera":0,"translation":[1e19,0,0]}])",
                              R"(,"cameras":[{"type":"perspective","perspective":{"yfov":0.8,"znear":0.1}}])"));
        // A mesh name with a newline and a forged message, in an error (material out of range).
        WriteAll(in / "newline_name.gltf",
                 TriangleGltf("\"evil\\ntessera: forged\"", ",\"material\":7", R"([{"mesh":0}])", ""));
        // Textures: a corrupt PNG, and a small PNG that declares 16000 x 16000 texels.
        std::string corrupt = "\x89PNG\r\n\x1a\n" + std::string(64, '\x42');
        WriteAll(in / "corrupt.png", corrupt);
        WriteAll(in / "huge.png", PngHeaderOnly(16000, 16000));
        const std::string textured = R"(,"materials":[{"pbrMetallicRoughness":{"baseColorTexture":{"index":0}}}],)"
                                     R"("textures":[{"source":0}],"images":[{"uri":"IMAGE"}])";
        for (const std::string image : {"corrupt", "huge"}) {
            std::string extra = textured;
            extra.replace(extra.find("IMAGE"), 5, image + ".png");
            WriteAll(in / (image + "_texture.gltf"),
                     TriangleGltf("\"t\"", ",\"material\":0", R"([{"mesh":0}])", extra));
        }
        // 2^24 vertices without a buffer view, instanced by 64 nodes.
        std::string nodes = "[{\"children\":[";
        for (int i = 1; i <= 64; ++i) nodes += std::to_string(i) + (i < 64 ? "," : "]}");
        for (int i = 1; i <= 64; ++i) nodes += ",{\"mesh\":0}";
        nodes += "]";
        std::string dataless = TriangleGltf("\"t\"", "", nodes, "");
        const std::string counted = "\"bufferView\":0,\"componentType\":5126,\"count\":3";
        dataless.replace(dataless.find(counted), counted.size(),
                         "\"componentType\":5126,\"count\":16777216");
        WriteAll(in / "dataless.gltf", dataless);
        // Values tinygltf replaces by defaults without a word.
        std::string negativeView = TriangleGltf("\"t\"", "", R"([{"mesh":0}])", "");
        const std::string view = "\"buffer\":0,\"byteLength\":36";
        negativeView.replace(negativeView.find(view), view.size(),
                             "\"buffer\":0,\"byteOffset\":-8,\"byteLength\":36");
        WriteAll(in / "negative_view_offset.gltf", negativeView);
        std::string negativeAccessor = TriangleGltf("\"t\"", "", R"([{"mesh":0}])", "");
        const std::string accessor = "\"bufferView\":0,";
        negativeAccessor.replace(negativeAccessor.find(accessor), accessor.size(),
                                 "\"bufferView\":0,\"byteOffset\":-4,");
        WriteAll(in / "negative_accessor_offset.gltf", negativeAccessor);
        WriteAll(in / "nan_metallic.gltf",
                 TriangleGltf("\"t\"", ",\"material\":0", R"([{"mesh":0}])",
                              R"(,"materials":[{"pbrMetallicRoughness":{"metallicFactor":"NaN"}}])"));
    }
};

const std::string kScene = "in/cornell_box.gltf";
const std::vector<std::string> kRender = {"render", kScene, "--res", "8x8", "--spp", "1"};

std::vector<std::string> Render(std::vector<std::string> extra, const std::string& output = "out/x.exr") {
    std::vector<std::string> args = kRender;
    args.insert(args.end(), extra.begin(), extra.end());
    if (!output.empty()) {
        args.push_back("-o");
        args.push_back(output);
    }
    return args;
}

TEST_F(BadInput, RenderCameraValues) {
    ExpectOneLineError(Render({"--aperture", "1e30"}), "--aperture");
    ExpectOneLineError(Render({"--aperture", "inf"}), "--aperture");
    ExpectOneLineError(Render({"--aperture", "0.1", "--focus-distance", "inf"}), "--focus-distance");
    ExpectOneLineError({"render", "in/far_camera.gltf", "--res", "8x8", "--spp", "1", "-o", "out/x.exr"},
                       "camera");
}

TEST_F(BadInput, RenderParseErrors) {
    ExpectOneLineError(Render({"--spp", "abc"}), "--spp");
    ExpectOneLineError(Render({"--spp", "1e12"}), "--spp");
    ExpectOneLineError(Render({"--threads", "abc"}), "--threads");
    ExpectOneLineError(Render({}, ""), "--output");
    ExpectOneLineError(Render({"--no-such-flag"}), "--no-such-flag");
    ExpectOneLineError(Render({"--seed", "-1"}), "--seed");
    ExpectOneLineError(Render({"--seed", "18446744073709551616"}), "--seed");
    ExpectOneLineError(Render({"--exposure", "nan"}), "--exposure");
    ExpectOneLineError({"render"}, "scene");
    ExpectOneLineError({"no-such-command"}, "no-such-command");
    ExpectOneLineError({"points"}, "subcommand");
    // A misspelt flag is named, not the value after it.
    ExpectOneLineError({"points", "gen", "--metod", "fpo", "-o", "out/g.txt"}, "--metod: unknown option");
}

TEST_F(BadInput, RenderAcceptedNonsense) {
    for (const char* f : {"box:1e-50", "gaussian:1e-50", "lanczos:0.001", "lanczos:", "box:nan",
                          "box:sigma=1", "gaussian:sigma=0", "gaussian:radius=2,radius=2"})
        ExpectOneLineError(Render({"--filter", f}), "filter");
    ExpectOneLineError(Render({"--background", "1e39,0,0"}), "--background");
    ExpectOneLineError(Render({"--light-samples", "2000000000", "--integrator", "direct"}),
                       "--light-samples");
    ExpectOneLineError(Render({"--max-depth", "2000000000"}), "--max-depth");
    ExpectOneLineError(Render({"--spp", "2000000000"}), "--spp");
}

TEST_F(BadInput, GltfValuesTinygltfWouldDefault) {
    for (const auto& [scene, what] :
         {std::pair{"in/negative_view_offset.gltf", "bufferView 0: byteOffset -8"},
          {"in/negative_accessor_offset.gltf", "accessor 0: byteOffset -4"},
          {"in/nan_metallic.gltf", "metallicFactor \"NaN\" is not a number"}})
        ExpectOneLineError({"render", scene, "--res", "8x8", "--spp", "1", "-o", "out/x.exr"}, what);
}

TEST_F(BadInput, RenderResourceLimits) {
    ExpectOneLineError({"render", kScene, "--res", "32768x32768", "-o", "out/x.exr"}, "--max-memory");
    ExpectOneLineError({"render", "in/huge_texture.gltf", "--res", "8x8", "--spp", "1", "-o", "out/x.exr"},
                       "--max-memory");
    // 2^24 dataless vertices in 64 instances: refused at the first instance under 256 MiB
    // (under the default 4 GiB a few instances would be built before the limit is reached).
    ExpectOneLineError({"render", "in/dataless.gltf", "--res", "8x8", "--spp", "1", "-o",
                        "out/x.exr", "--max-memory", "256M"},
                       "--max-memory");
    ExpectOneLineError(Render({"--max-memory", "lots"}), "--max-memory");
}

TEST_F(BadInput, MessagesFromFilesStayOneLine) {
    ExpectOneLineError({"render", "in/newline_name.gltf", "--res", "8x8", "--spp", "1", "-o", "out/x.exr"},
                       "\\n");
    ExpectOneLineError({"render", "in/corrupt_texture.gltf", "--res", "8x8", "--spp", "1", "-o",
                        "out/x.exr"});
    // Reading an image to measure error: libpng's own "libpng error" line must not get out.
    ExpectOneLineError({"mse", "in/corrupt.png", "in/corrupt.png"}, "corrupt.png");
    ExpectOneLineError({"points", "stats", "in/garbage.bin"}, "garbage.bin");
    ExpectOneLineError({"points", "stats", "in/longline.txt"}, "longline.txt");
}

TEST_F(BadInput, PointsStatsFlags) {
    for (const char* bin : {"0", "-0.1", "nan", "1e-9"})
        ExpectOneLineError({"points", "stats", "in/p.txt", "--rdf", "out/r.png", "--rdf-bin", bin},
                           "--rdf-bin");
    for (const char* w : {"0", "-3", "nan", "100000"})
        ExpectOneLineError({"points", "stats", "in/p.txt", "--spectrum", "out/s.png", "--window", w},
                           "--window");
    ExpectOneLineError({"points", "stats", "in/p.txt", "--rdf", "out/r.png", "--rdf-max", "-1"},
                       "--rdf-max");
}

// Issue 9's `points` gaps.
TEST_F(BadInput, PointsInputGaps) {
    for (const char* r : {"nan,0", "inf,0", "1e300,0", "0,-inf"})
        ExpectOneLineError({"points", "post", "in/p.txt", "--rotate", r, "-o", "out/r.txt"},
                           "--rotate");
    for (const char* region : {"oct:nan,0.5,0.1", "oct:0.5,0.5,-0.1", "rect:0.6,0.4,0.4,0.6",
                               "oct:0.5x,0.5,0.1"})
        ExpectOneLineError({"points", "gen", "--method", "fpo", "-n", "64", "--region", region,
                            "-q", "-o", "out/g.txt"},
                           "--region");
    ExpectOneLineError({"points", "gen", "--method", "fpo", "-n", "2048", "--from", "in/p.txt", "-q",
                        "-o", "out/g.txt"},
                       "-n");
    ExpectOneLineError({"points", "gen", "-n", "-5", "-o", "out/g.txt"}, "-n");
    ExpectOneLineError({"points", "stats", "in/folder"}, "directory");
    ExpectOneLineError({"points", "draw", "in/folder", "-o", "out/d.png"}, "directory");
    // Sets of different sizes: the spectrum fails, and the RDF picture must not be left.
    ExpectOneLineError({"points", "stats", "in/p.txt", "in/q.txt", "--rdf", "out/r.png",
                        "--spectrum", "out/s.png"},
                       "q.txt");
}

TEST_F(BadInput, TilingAndSamplers) {
    ExpectOneLineError({"tiling", "check", "in/overflow.pack"}, "overflow.pack");
    ExpectOneLineError({"tiling", "image", "--method", "semistochastic", "--rho", "in/corrupt.png",
                        "-o", "out/t.png"},
                       "--rho");
    ExpectOneLineError({"tiling", "image", "--colors", "abc", "-o", "out/t.png"}, "--colors");
    ExpectOneLineError({"samplers", "dump", "--dims", "2000000000"}, "--dims");
    ExpectOneLineError({"samplers", "dump", "--dims", "2e9"}, "--dims");
    ExpectOneLineError({"samplers", "dump", "--spp", "1000000", "--dims", "4000"}, "--dims");
    ExpectOneLineError({"points", "gallery", "--panel", "100000", "-n", "16", "-o", "out/g.png"},
                       "--panel");
    ExpectOneLineError({"points", "table", "--sets", "100000000", "--methods", "random"}, "--sets");
    ExpectOneLineError({"points", "gen", "-n", "100000000", "-o", "out/g.txt"}, "--max-memory");
}

// Item 11 of issue 14, end to end: `-o d1/a.exr d2/b.png` and d2 removed during the render
// (after the outputs were checked, before any is written). The command must fail naming
// d2/b.png, and d1/a.exr must not appear. The moment is made exact, not timed: stderr is a
// pipe filled to capacity beforehand, so the command blocks in its first stderr write, the
// progress line's "done in" (printed when rendering ends, before the outputs are written),
// and d2 is removed while it waits there.
bool BlockedInStderrWrite(pid_t pid) {
    const std::string prefix = std::to_string(SYS_write) + " 0x2 ";
    std::error_code ec;
    for (const auto& task : fs::directory_iterator("/proc/" + std::to_string(pid) + "/task", ec)) {
        std::string line = ReadAll(task.path() / "syscall");
        if (line.rfind(prefix, 0) == 0) return true;
    }
    return false;
}

TEST_F(BadInput, SeveralOutputsAllOrNothingWhenADirectoryVanishes) {
    const fs::path d1 = Dir() / "out" / "d1", d2 = Dir() / "out" / "d2";
    fs::create_directories(d1);
    fs::create_directories(d2);
    int pipeFds[2];
    ASSERT_EQ(pipe(pipeFds), 0);
    fcntl(pipeFds[1], F_SETPIPE_SZ, 4096);
    ASSERT_EQ(fcntl(pipeFds[1], F_SETFL, O_NONBLOCK), 0);
    const std::string page(4096, 'x');
    size_t filler = 0;
    for (ssize_t n; (n = write(pipeFds[1], page.data(), page.size())) > 0;) filler += size_t(n);
    for (; write(pipeFds[1], "x", 1) == 1;) ++filler;
    ASSERT_GT(filler, 0u);
    ASSERT_EQ(fcntl(pipeFds[1], F_SETFL, 0), 0);  // the command's writes block

    const std::string tool = Tool(), scene = (Dir() / kScene).string();
    const std::string a = (d1 / "a.exr").string(), b = (d2 / "b.png").string();
    std::vector<std::string> args = {tool, "render", scene, "--res", "8x8", "--spp", "1",
                                     "--threads", "1", "-o", a, b};
    std::vector<char*> argv;
    for (std::string& s : args) argv.push_back(s.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_adddup2(&actions, pipeFds[1], 2);
    posix_spawn_file_actions_addclose(&actions, pipeFds[0]);
    pid_t pid = -1;
    int spawned = posix_spawn(&pid, tool.c_str(), &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    close(pipeFds[1]);
    ASSERT_EQ(spawned, 0) << tool;

    // Wait until the command is blocked writing to stderr (it may take long under ASan).
    int raw = 0;
    bool exited = false, blocked = false;
    for (int i = 0; i < 60000 && !blocked; ++i) {
        if (waitpid(pid, &raw, WNOHANG) == pid) {
            exited = true;
            break;
        }
        blocked = BlockedInStderrWrite(pid);
        if (!blocked) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    if (blocked) fs::remove_all(d2);
    // Drain the pipe (the filler, then the command's own lines) until the command ends.
    std::string err;
    char buf[4096];
    for (ssize_t n; (n = read(pipeFds[0], buf, sizeof buf)) > 0;) err.append(buf, size_t(n));
    close(pipeFds[0]);
    if (!exited) {
        ASSERT_EQ(waitpid(pid, &raw, 0), pid);
    }
    ASSERT_TRUE(blocked) << "the command never wrote to stderr: " << err.substr(filler);
    err = err.substr(filler);

    ASSERT_TRUE(WIFEXITED(raw)) << err;
    EXPECT_EQ(WEXITSTATUS(raw), 1) << err;
    // Its last line is the error, naming the output that could not be written.
    ASSERT_FALSE(err.empty());
    size_t last = err.rfind('\n', err.size() - 2);
    std::string line = err.substr(last == std::string::npos ? 0 : last + 1);
    EXPECT_EQ(line.rfind("tessera: ", 0), 0u) << err;
    EXPECT_NE(line.find("b.png: cannot write"), std::string::npos) << err;
    std::vector<std::string> left;
    for (const auto& e : fs::directory_iterator(d1)) left.push_back(e.path().filename());
    EXPECT_TRUE(left.empty()) << "left in d1: " << left.front();
    fs::remove_all(d1);
}

// Every leaf command, found from the help text: an unknown flag and a non-numeric --seed
// where the command has one.
struct Leaf {
    std::vector<std::string> command;
    std::string help;
};
std::vector<Leaf> LeafCommands(const std::vector<std::string>& prefix) {
    std::vector<std::string> args = prefix;
    args.push_back("--help");
    Result r = RunTool(args);
    std::vector<std::string> subs;
    std::istringstream in(r.out);
    bool inList = false;
    for (std::string line; std::getline(in, line);) {
        if (line.rfind("Subcommands:", 0) == 0) {
            inList = true;
            continue;
        }
        if (!inList) continue;
        if (line.empty() || line[0] != ' ') {
            inList = false;
            continue;
        }
        std::istringstream words(line);
        std::string name;
        words >> name;
        if (!name.empty()) subs.push_back(name);
    }
    if (subs.empty()) return {Leaf{prefix, r.out}};
    std::vector<Leaf> leaves;
    for (const std::string& s : subs) {
        std::vector<std::string> p = prefix;
        p.push_back(s);
        for (auto& leaf : LeafCommands(p)) leaves.push_back(leaf);
    }
    return leaves;
}

TEST_F(BadInput, EveryCommandUnknownFlagAndBadNumber) {
    std::vector<Leaf> leaves = LeafCommands({});
    ASSERT_GE(leaves.size(), 10u);
    for (const Leaf& leaf : leaves) {
        std::vector<std::string> args = leaf.command;
        args.push_back("--no-such-flag-xyz");
        ExpectOneLineError(args, "--no-such-flag-xyz");
        if (leaf.help.find("--seed") != std::string::npos) {
            std::vector<std::string> seed = leaf.command;
            seed.insert(seed.end(), {"--seed", "-1"});
            ExpectOneLineError(seed, "--seed");
        }
    }
}

}  // namespace
