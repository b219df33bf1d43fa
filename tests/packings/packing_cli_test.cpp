// tessera tiling pack|check: results, and bad input -> one line, non-zero exit, no file.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <unistd.h>

#include <algorithm>
#include <filesystem>

#include "packing_test_util.h"

namespace tessera::tiling {
namespace {

using testing::DataPath;
using testing::MustRead;

struct RunResult {
    int status = -1;
    std::string out;  // stdout and stderr
};

RunResult Tessera(const std::string& args) {
    RunResult r;
    std::string command = std::string(TESSERA_TOOL) + " " + args + " 2>&1";
    FILE* pipe = popen(command.c_str(), "r");
    if (!pipe) return r;
    char buf[4096];
    size_t n;
    while ((n = fread(buf, 1, sizeof buf, pipe)) > 0) r.out.append(buf, n);
    int status = pclose(pipe);
    r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

class PackingCli : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = std::filesystem::temp_directory_path() /
               ("tessera_packing_cli_" + std::to_string(::getpid()) + "_" +
                ::testing::UnitTest::GetInstance()->current_test_info()->name());
        std::filesystem::create_directories(dir_);
    }
    void TearDown() override { std::filesystem::remove_all(dir_); }
    std::string Path(const std::string& name) const { return (dir_ / name).string(); }
    // Fails with exactly one line starting "tessera: " containing `what`, leaving no file.
    void ExpectError(const std::string& args, const std::string& what) {
        std::string out = Path("out.txt");
        RunResult r = Tessera(args + " -o " + out);
        EXPECT_EQ(r.status, 1) << r.out;
        size_t last = r.out.rfind("tessera: ");
        ASSERT_NE(last, std::string::npos) << r.out;
        std::string line = r.out.substr(last);
        EXPECT_EQ(line.find('\n'), line.size() - 1) << "one line: " << line;
        EXPECT_NE(line.find(what), std::string::npos) << line;
        EXPECT_FALSE(std::filesystem::exists(out)) << args;
        for (const auto& entry : std::filesystem::directory_iterator(dir_))
            ADD_FAILURE() << "left behind: " << entry.path();
    }
    std::filesystem::path dir_;
};

TEST_F(PackingCli, SearchAllCountsTheThirtyTwoSolutions) {
    std::string out = Path("c2.txt");
    RunResult r = Tessera("tiling pack --colors 2 --set compact --method search --all -o " + out);
    ASSERT_EQ(r.status, 0) << r.out;
    EXPECT_NE(r.out.find("32 solutions (2 distinct up to translation)"), std::string::npos)
        << r.out;
    EXPECT_EQ(MustRead(out).rows, MustRead(DataPath("compact_c2.txt")).rows);
    RunResult check = Tessera("tiling check " + out);
    EXPECT_EQ(check.status, 0) << check.out;
}

// CaDiCaL is deterministic for a given encoding: the shipped SAT files come back. With the
// colour-shift symmetry each takes at most a few seconds of CPU.
TEST_F(PackingCli, SatRebuildsTheShippedFiles) {
    struct Case {
        const char* args;
        const char* file;
        int width, height;
    };
    for (const Case& c : {Case{"--colors 3 --set compact", "compact_c3_sat.txt", 9, 6},
                          Case{"--colors 4 --set compact", "compact_c4_sat.txt", 16, 8},
                          Case{"--colors 4 --set complete", "complete_c4.txt", 16, 16}}) {
        SCOPED_TRACE(c.args);
        std::string out = Path("sat.txt");
        RunResult r = Tessera(std::string("tiling pack ") + c.args +
                              " --method sat --timeout 300 -o " + out);
        ASSERT_EQ(r.status, 0) << r.out;
        Packing p = MustRead(out);
        EXPECT_EQ(p.width, c.width);
        EXPECT_EQ(p.height, c.height);
        EXPECT_EQ(p.rows, MustRead(DataPath(c.file)).rows);
        std::filesystem::remove(out);
    }
}

TEST_F(PackingCli, SatSymmetryCanBeTurnedOff) {
    // No 4 x 4 packing over 2 colours has the colour-shift symmetry; without it SAT finds one.
    ExpectError("tiling pack --colors 2 --set complete --method sat",
                "with the colour-shift symmetry exists (SAT: unsatisfiable); try --symmetry none");
    std::string out = Path("c2.txt");
    RunResult r = Tessera(
        "tiling pack --colors 2 --set complete --method sat --symmetry none -o " + out);
    ASSERT_EQ(r.status, 0) << r.out;
    EXPECT_EQ(Tessera("tiling check " + out).status, 0);
    std::filesystem::remove(out);
    ExpectError("tiling pack --colors 3 --set compact --method sat --size 2x27",
                "--symmetry shift: needs a width divisible by C = 3");
}

// Lifting: a complete C/2 packing plus a binary layer by SAT. C = 8 (about 6 s of CPU) is the
// shipped file nothing else produces; C = 4 and 6 come from their shipped bases too.
TEST_F(PackingCli, LiftRebuildsCompleteEightAndLiftsOtherEvenCounts) {
    std::string out = Path("lift.txt");
    RunResult r = Tessera("tiling pack --colors 8 --set complete --method lift --timeout 600 -o " +
                          out);
    ASSERT_EQ(r.status, 0) << r.out;
    EXPECT_EQ(MustRead(out).rows, MustRead(DataPath("complete_c8.txt")).rows);
    for (const char* colors : {"4", "6"}) {
        SCOPED_TRACE(colors);
        r = Tessera(std::string("tiling pack --colors ") + colors +
                    " --set complete --method lift -o " + out);
        ASSERT_EQ(r.status, 0) << r.out;
        EXPECT_EQ(Tessera("tiling check " + out).status, 0);
        Packing p = MustRead(out);
        EXPECT_EQ(p.width, std::stoi(colors) * std::stoi(colors));
    }
    std::filesystem::remove(out);
    ExpectError("tiling pack --colors 5 --set complete --method lift",
                "--method lift: lifts complete packings to an even C");
    ExpectError("tiling pack --colors 8 --set compact --method lift",
                "--method lift: lifts complete packings to an even C");
    ExpectError("tiling pack --colors 8 --set complete --method lift --base " +
                    DataPath("complete_c3.txt"),
                "not a complete 4^2 x 4^2 packing over C/2 = 4 colours");
    ExpectError("tiling pack --colors 4 --set complete --method sat --base " +
                    DataPath("complete_c2.txt"),
                "--base: only with --method lift");
}

TEST_F(PackingCli, ConstructWritesValidatedFiles) {
    std::string out = Path("c6.txt");
    RunResult r = Tessera("tiling pack --colors 6 --set complete --method construct -o " + out);
    ASSERT_EQ(r.status, 0) << r.out;
    EXPECT_NE(r.out.find("complete packing (1296 = C^4 tiles) over C = 6 colours, 36 x 36"),
              std::string::npos)
        << r.out;
    EXPECT_EQ(MustRead(out).rows, MustRead(DataPath("complete_c6.txt")).rows);
    // --force lets C = 11 through (odd construction, 121 x 121).
    r = Tessera("tiling pack --colors 11 --set complete --method construct --force -o " + out);
    ASSERT_EQ(r.status, 0) << r.out;
    EXPECT_EQ(MustRead(out).width, 121);
}

TEST_F(PackingCli, CheckAcceptsEveryShippedFile) {
    std::string files;
    int count = 0;
    for (const auto& entry : std::filesystem::directory_iterator(DataPath(""))) {
        files += " " + entry.path().string();
        ++count;
    }
    RunResult r = Tessera("tiling check" + files);
    EXPECT_EQ(r.status, 0) << r.out;
    EXPECT_EQ(size_t(std::count(r.out.begin(), r.out.end(), '\n')), size_t(count)) << r.out;
}

// Pruned sets (tiling/pruned_packing.h): the SAT search over shapes of least area rebuilds the
// shipped C = 3 file (8 x 4, 7 x 5, 6 x 6 are unsatisfiable), check names what it holds, and
// the shipped pruned packings validate.
TEST_F(PackingCli, SatRebuildsTheShippedPrunedPacking) {
    const std::string out = Path("pruned.txt");
    RunResult r = Tessera("tiling pack --colors 3 --set pruned --pairs 0-2 --method sat -o " + out);
    ASSERT_EQ(r.status, 0) << r.out;
    const std::string shipped = std::string(TESSERA_DATA_DIR) + "/pruned-packings/pruned_c3_0-2.txt";
    EXPECT_EQ(MustRead(out).rows, MustRead(shipped).rows);
    RunResult check = Tessera("tiling check " + out + " " + std::string(TESSERA_DATA_DIR) +
                              "/pruned-packings/pruned_c4_0-3.txt");
    EXPECT_EQ(check.status, 0) << check.out;
    EXPECT_NE(check.out.find("valid pruned packing (31 tiles without the pairs 0-2, 9 twice) over "
                             "C = 3 colours, 8 x 5"), std::string::npos) << check.out;
    EXPECT_NE(check.out.find("valid pruned packing (146 tiles without the pairs 0-3, 34 twice)"),
              std::string::npos) << check.out;
    std::filesystem::remove(out);
    ExpectError("tiling pack --colors 3 --set pruned --method sat", "--pairs: a pruned set needs");
    ExpectError("tiling pack --colors 3 --set pruned --pairs 0-2 --method search",
                "a pruned set is packed by sat");
    ExpectError("tiling pack --colors 3 --set pruned --pairs 0-2 --method sat --size 6x5",
                "does not hold the 31 tiles");
    ExpectError("tiling pack --colors 3 --set pruned --pairs 0-2 --method sat --size 8x4",
                "no pruned packing of size 8x4 exists");
    ExpectError("tiling pack --colors 3 --set complete --pairs 0-2 --method sat",
                "--pairs: only for --set pruned");
}

TEST_F(PackingCli, BadColourCounts) {
    ExpectError("tiling pack --colors 1 --set complete --method construct",
                "--colors: must be at least 2");
    ExpectError("tiling pack --colors 11 --set complete --method construct",
                "--colors: 11 is above 10 (add --force");
}

TEST_F(PackingCli, MethodThatCannotProduceTheSet) {
    ExpectError("tiling pack --colors 4 --set complete --method construct",
                "--method construct: no construction of a complete packing for C = 4");
    ExpectError("tiling pack --colors 3 --set compact --method construct",
                "--method construct: no construction of a compact packing for C = 3");
    ExpectError("tiling pack --colors 3 --set compact --method sat --all", "--all: only with");
    ExpectError("tiling pack --colors 3 --set huge", "--set: unknown set 'huge'");
    ExpectError("tiling pack --colors 3 --method guess", "--method: unknown method 'guess'");
    ExpectError("tiling pack --colors 3 --set compact --size 7x7", "--size 7x7: does not hold");
    // 2 x 8 holds 16 tiles but no C = 2 packing: the exhausted search says so.
    ExpectError("tiling pack --colors 2 --set complete --size 8x2",
                "the search is exhausted: no complete packing of size 8 x 2 exists");
}

TEST_F(PackingCli, TimeoutsLeaveNoFile) {
    ExpectError("tiling pack --colors 4 --set complete --method search --timeout 1",
                "--timeout 1: the search stopped after");
    ExpectError("tiling pack --colors 4 --set complete --method sat --symmetry none --timeout 1",
                "--timeout 1: the SAT solver gave up after");
}

TEST_F(PackingCli, CheckRejectsMalformedFiles) {
    std::string bad = Path("bad.txt");
    std::string text = testing::ReadText(DataPath("compact_c3.txt"));
    text.replace(text.find(" 15  39 "), 8, " 39  15 ");
    {
        std::FILE* f = std::fopen(bad.c_str(), "wb");
        ASSERT_TRUE(f);
        std::fwrite(text.data(), 1, text.size(), f);
        std::fclose(f);
    }
    RunResult r = Tessera("tiling check " + bad);
    EXPECT_EQ(r.status, 1) << r.out;
    EXPECT_EQ(r.out.rfind("tessera: " + bad + ":", 0), 0u) << r.out;
    EXPECT_NE(r.out.find("does not match"), std::string::npos) << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
    r = Tessera("tiling check " + Path("missing.txt"));
    EXPECT_EQ(r.status, 1);
    EXPECT_EQ(r.out, "tessera: " + Path("missing.txt") + ": cannot open\n");
}

}  // namespace
}  // namespace tessera::tiling
