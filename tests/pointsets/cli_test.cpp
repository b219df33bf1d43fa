// The `tessera points` commands end to end.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "tessera/pointsets/metrics.h"
#include "tessera/pointsets/point_set_io.h"

using namespace tessera::pointsets;

namespace {
// The command under test; empty when the build has no tools (-DTESSERA_BUILD_TOOLS=OFF), and
// then every test here is skipped.
#ifdef TESSERA_TOOL
const std::string kTool = TESSERA_TOOL;
#else
const std::string kTool;
#endif

class PointsCli : public ::testing::Test {
  protected:
    void SetUp() override {
        if (kTool.empty() || !std::ifstream(kTool)) GTEST_SKIP() << "tessera command not built";
    }
};

int RunTool(const std::string& args, std::string* out) {
    std::string cmd = kTool + " " + args + " 2>&1";
    FILE* f = popen(cmd.c_str(), "r");
    char buf[4096];
    out->clear();
    while (size_t k = fread(buf, 1, sizeof buf, f)) out->append(buf, k);
    int status = pclose(f);
    return WEXITSTATUS(status);
}
std::string Tmp(const std::string& name) {
    return ::testing::TempDir() + "tessera_points_" + name;
}
bool Exists(const std::string& p) { return std::ifstream(p).good(); }
}  // namespace

TEST_F(PointsCli, GenStatsPost) {
    std::string out;
    std::string set = Tmp("fpo.txt"), png = Tmp("fpo.png");
    ASSERT_EQ(RunTool("points gen --method fpo -n 512 --seed 2 --target 0.9 -o " + set + " --png " + png + " -q", &out), 0) << out;
    EXPECT_TRUE(Exists(png));
    PointSetFile f;
    std::string e;
    ASSERT_TRUE(ReadPointSet(set, &f, &e)) << e;
    EXPECT_EQ(f.points.size(), 512u);
    EXPECT_EQ(f.comments.at(1).rfind("method fpo", 0), 0u);
    double mind, avg;
    Mindists(f.points, &mind, &avg);
    EXPECT_GE(mind, 0.9);

    std::string rdf = Tmp("rdf.png"), spec = Tmp("spec.png"), radial = Tmp("radial.png");
    ASSERT_EQ(RunTool("points stats " + set + " " + set + " --rdf " + rdf + " --spectrum " + spec +
                      " --radial " + radial + " --window 3",
                  &out), 0) << out;
    EXPECT_NE(out.find("average"), std::string::npos) << out;
    EXPECT_TRUE(Exists(rdf) && Exists(spec) && Exists(radial));

    std::string lat = Tmp("lat.txt"), part = Tmp("part.txt");
    ASSERT_EQ(RunTool("points post " + set + " --latinize -o " + lat, &out), 0) << out;
    ASSERT_TRUE(ReadPointSet(lat, &f, &e)) << e;
    std::vector<int> cols(512, 0);
    for (auto& q : f.points) ++cols[int(q.x * 512)];
    for (int c : cols) EXPECT_EQ(c, 1);
    ASSERT_EQ(RunTool("points post " + set + " --partition 4 -o " + part, &out), 0) << out;
    EXPECT_NE(out.find("subset 3"), std::string::npos) << out;
}

TEST_F(PointsCli, ErrorsAreOneLineAndLeaveNoFile) {
    std::string out;
    std::string o = Tmp("never.txt");
    std::remove(o.c_str());
    EXPECT_EQ(RunTool("points gen --method nosuch -n 10 -o " + o, &out), 1);
    EXPECT_NE(out.find("unknown method 'nosuch'"), std::string::npos) << out;
    EXPECT_FALSE(Exists(o));
    EXPECT_EQ(RunTool("points gen --method dart --threshold 0.99 -n 500 -q -o " + o, &out), 1);
    EXPECT_FALSE(Exists(o));
    EXPECT_EQ(RunTool("points gen --method fpo --over-relaxation 2 -n 64 -q -o " + o, &out), 1);
    EXPECT_NE(out.find("--over-relaxation 2: must be in [1, 2)"), std::string::npos) << out;
    EXPECT_FALSE(Exists(o));
    EXPECT_EQ(RunTool("points gen --method ccvt --schedule nosuch -n 64 -q -o " + o, &out), 1);
    EXPECT_EQ(out, "tessera: --schedule: expected auto, sorted or regions, got 'nosuch'\n") << out;
    EXPECT_FALSE(Exists(o));
    std::string bad = Tmp("bad.txt");
    std::ofstream(bad) << "0.1 0.2\n0.5 x\n";
    EXPECT_EQ(RunTool("points stats " + bad, &out), 1);
    EXPECT_NE(out.find(bad + ":2:"), std::string::npos) << out;
    EXPECT_EQ(RunTool("points post " + bad + " -o " + o, &out), 1);
    EXPECT_FALSE(Exists(o));
}
