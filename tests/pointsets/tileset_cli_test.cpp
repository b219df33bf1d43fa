// `tessera tileset` end to end: rebuilding the shipped small sets from their recorded options,
// a sharded build on GNU parallel merged to the single build's bytes, merge refusing shards of
// different builds, and the inspection commands.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>

namespace {

int Shell(const std::string& cmd, std::string* out) {
    FILE* f = popen((cmd + " 2>&1").c_str(), "r");
    char buf[4096];
    out->clear();
    while (size_t k = fread(buf, 1, sizeof buf, f)) out->append(buf, k);
    return WEXITSTATUS(pclose(f));
}
int Tool(const std::string& args, std::string* out) { return Shell(std::string(TESSERA_TOOL) + " " + args, out); }
std::string Tmp(const std::string& name) { return ::testing::TempDir() + "tessera_tileset_" + name; }
std::string Slurp(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
}
std::string Shipped(const std::string& name) { return std::string(TESSERA_DATA_DIR) + "/tilesets/" + name; }

// The options recorded in the file's `build` line (after "tessera-<version>: ").
std::string RecordedOptions(const std::string& bytes) {
    const size_t at = bytes.find("\nbuild ");
    const size_t colon = bytes.find(": ", at);
    const size_t end = bytes.find('\n', at + 1);
    return bytes.substr(colon + 2, end - colon - 2);
}

// The FPO set the rebuild and shard tests build. Under the sanitizers the nt = 8 one: an FPO
// build there takes minutes (CGAL's allocations under ASan), nt = 8 half of nt = 16's, through
// the same code.
#ifdef TESSERA_SANITIZED_TESTS
const char* const kSmallFpoSet = "fpo-c2-complete-nt8.tset";
const char* const kSmallFpoNt = "8";
#else
const char* const kSmallFpoSet = "fpo-c2-complete-nt16.tset";
const char* const kSmallFpoNt = "16";
#endif

TEST(TilesetCli, ShippedSmallSetsRebuildBitForBit) {
    // ccvt nt = 32: its restricted CCVT leaves a site on the frame's boundary, which the
    // builder once took for a point inside the frame ("an interior point left the interior").
    // The sanitizer build leaves out the nt = 64 sets and FPO nt = 16 (see kSmallFpoSet).
#ifdef TESSERA_SANITIZED_TESTS
    for (const char* name : {kSmallFpoSet, "ccvt-c2-complete-nt16.tset",
                             "ccvt-c2-complete-nt32.tset"}) {
#else
    for (const char* name : {"fpo-c2-complete-nt16.tset", "fpo-c2-complete-nt64.tset",
                             "ccvt-c2-complete-nt16.tset", "ccvt-c2-complete-nt64.tset",
                             "ccvt-c2-complete-nt32.tset"}) {
#endif
        const std::string shipped = Slurp(Shipped(name));
        ASSERT_FALSE(shipped.empty()) << name;
        const std::string out = Tmp(name), options = RecordedOptions(shipped);
        std::string log;
        ASSERT_EQ(Tool(options + " --jobs 2 -q -o " + out, &log), 0) << options << "\n" << log;
        EXPECT_EQ(Slurp(out), shipped) << name << " rebuilt with: " << options;
    }
    // One thread gives the same bytes.
    const std::string shipped = Slurp(Shipped(kSmallFpoSet));
    std::string log;
    ASSERT_EQ(Tool(RecordedOptions(shipped) + " --jobs 1 -q -o " + Tmp("j1.tset"), &log), 0) << log;
    EXPECT_EQ(Slurp(Tmp("j1.tset")), shipped);
}

TEST(TilesetCli, GnuParallelShardsMergeToTheSingleBuild) {
    std::string log;
    if (Shell("parallel --version", &log) != 0) GTEST_SKIP() << "GNU parallel is not installed";
    const std::string shipped = Slurp(Shipped(kSmallFpoSet));
    const std::string options = RecordedOptions(shipped);
    const std::string parts = Tmp("part");
    // The command of docs/tilesets.md.
    ASSERT_EQ(Shell("parallel --halt now,fail=1 -j 2 " + std::string(TESSERA_TOOL) + " " + options +
                      " --jobs 1 -q --shard {}/4 -o " + parts + "{}.tset ::: 0 1 2 3",
                  &log), 0) << log;
    ASSERT_EQ(Tool("tileset merge " + parts + "0.tset " + parts + "1.tset " + parts + "2.tset " +
                       parts + "3.tset -q -o " + Tmp("merged.tset"), &log), 0) << log;
    EXPECT_EQ(Slurp(Tmp("merged.tset")), shipped);

    // Merge refuses: a missing shard, a repeated one, one of another build (another seed).
    EXPECT_EQ(Tool("tileset merge " + parts + "0.tset " + parts + "1.tset " + parts + "2.tset -o " + Tmp("bad.tset"), &log), 1);
    EXPECT_NE(log.find("shard 3/4 is missing"), std::string::npos) << log;
    EXPECT_EQ(Tool("tileset merge " + parts + "0.tset " + parts + "0.tset " + parts + "2.tset " + parts + "3.tset -o " + Tmp("bad.tset"), &log), 1);
    EXPECT_NE(log.find("also given"), std::string::npos) << log;
    ASSERT_EQ(Tool("tileset build --method fpo --colors 2 --nt " + std::string(kSmallFpoNt) +
                   " --seed 9 --shard 1/4 -q -o " + Tmp("other1.tset"), &log), 0) << log;
    EXPECT_EQ(Tool("tileset merge " + parts + "0.tset " + Tmp("other1.tset") + " " + parts + "2.tset " + parts + "3.tset -o " + Tmp("bad.tset"), &log), 1);
    EXPECT_NE(log.find("different builds"), std::string::npos) << log;
    EXPECT_EQ(log.rfind("tessera: ", 0), 0u) << log;
    EXPECT_FALSE(std::ifstream(Tmp("bad.tset")).good());
}

TEST(TilesetCli, InspectionCommands) {
    const std::string set = Shipped("fpo-c2-complete-nt64.tset");
    std::string log;
    ASSERT_EQ(Tool("tileset info " + set, &log), 0) << log;
    EXPECT_NE(log.find("method      fpo"), std::string::npos) << log;
    ASSERT_EQ(Tool("tileset check " + set, &log), 0) << log;
    EXPECT_NE(log.find("valid; 16 tiles x 64 points"), std::string::npos) << log;
    ASSERT_EQ(Tool("tileset stats " + set + " --rdf " + Tmp("rdf.png") + " --spectrum " + Tmp("s.png") + " --window 3", &log), 0) << log;
    EXPECT_NE(log.find("tile-grid power"), std::string::npos) << log;
    EXPECT_TRUE(std::ifstream(Tmp("rdf.png")).good() && std::ifstream(Tmp("s.png")).good());
    ASSERT_EQ(Tool("tileset stats " + set + " --tiling stochastic --size 8x8", &log), 0) << log;
    ASSERT_EQ(Tool("tileset export " + set + " --tiling deterministic --size 4x4 -o " + Tmp("pts.txt"), &log), 0) << log;
    EXPECT_NE(log.find("1024 points"), std::string::npos) << log;
    ASSERT_EQ(Tool("tileset image " + set + " --tiling stochastic --size 4x3 --borders --tile-pixels 32 -o " + Tmp("img.png"), &log), 0) << log;
    EXPECT_TRUE(std::ifstream(Tmp("img.png")).good());
}

TEST(TilesetCli, BadInputIsOneLine) {
    std::string log;
    const std::string garbage = Tmp("garbage.tset");
    std::ofstream(garbage) << "tessera-tileset 1\nmethod fpo\ncolors x\n";
    EXPECT_EQ(Tool("tileset check " + garbage, &log), 1);
    EXPECT_EQ(log, "tessera: " + garbage + ":3: colors 'x' is not an integer in [2, 16]\n");
    EXPECT_EQ(Tool("tileset build --method lloyd -o " + Tmp("x.tset"), &log), 1);
    EXPECT_NE(log.find("--method lloyd"), std::string::npos) << log;
    EXPECT_EQ(Tool("tileset build --nt 2 -o " + Tmp("x.tset"), &log), 1);
    EXPECT_EQ(Tool("tileset build --shard 3/2 -o " + Tmp("x.tset"), &log), 1);
    EXPECT_NE(log.find("--shard"), std::string::npos) << log;
    EXPECT_EQ(Tool("tileset build --restarts 999 -o " + Tmp("x.tset"), &log), 1);
    EXPECT_EQ(log, "tessera: --restarts: expected 0..256\n");
    EXPECT_EQ(Tool("tileset build --fpo-variant nope -o " + Tmp("x.tset"), &log), 1);
    EXPECT_EQ(log, "tessera: --fpo-variant nope: expected local, global or hybrid\n");
    EXPECT_FALSE(std::ifstream(Tmp("x.tset")).good());
}

}  // namespace
