// Point files: round trip, the count-first format, and rejected files.
#include <gtest/gtest.h>

#include "tessera/pointsets/generators.h"
#include "tessera/pointsets/point_set_io.h"

using namespace tessera::pointsets;

TEST(PointSetIo, RoundTripIsExact) {
    auto p = RandomPoints(100, 4);
    std::string text = FormatPointSet(p, {"method random", "n 100", "seed 4"});
    PointSetFile f;
    std::string e;
    ASSERT_TRUE(ParsePointSet(text, "mem", &f, &e)) << e;
    EXPECT_EQ(f.points, p);
    ASSERT_EQ(f.comments.size(), 3u);
    EXPECT_EQ(f.comments[0], "method random");
}

TEST(PointSetIo, CountFirstFormat) {
    PointSetFile f;
    std::string e;
    ASSERT_TRUE(ParsePointSet("3\n0.1 0.2\n0.3 0.4\n0.5 0.6\n", "a.txt", &f, &e)) << e;
    EXPECT_EQ(f.points.size(), 3u);
    EXPECT_FALSE(ParsePointSet("4\n0.1 0.2\n0.3 0.4\n0.5 0.6\n", "a.txt", &f, &e));
    EXPECT_NE(e.find("declares 4"), std::string::npos) << e;
}

TEST(PointSetIo, BadFilesNameFileAndLine) {
    PointSetFile f;
    std::string e;
    EXPECT_FALSE(ParsePointSet("# h\n0.1 0.2\n0.3 abc\n", "b.txt", &f, &e));
    EXPECT_EQ(e.rfind("b.txt:3:", 0), 0u) << e;
    EXPECT_FALSE(ParsePointSet("0.1 0.2\n1.0 0.5\n", "c.txt", &f, &e));
    EXPECT_EQ(e.rfind("c.txt:2:", 0), 0u) << e;
    EXPECT_NE(e.find("outside"), std::string::npos);
    EXPECT_FALSE(ParsePointSet("0.1 0.2 0.3\n", "d.txt", &f, &e));
    EXPECT_EQ(e.rfind("d.txt:1:", 0), 0u) << e;
    EXPECT_FALSE(ParsePointSet("# only comments\n", "e.txt", &f, &e));
    EXPECT_FALSE(ReadPointSet("/nonexistent/x.txt", &f, &e));
    EXPECT_NE(e.find("/nonexistent/x.txt"), std::string::npos);
}

// Found by fuzz_pointset: a coordinate like 8e302 was printed with %f, 300 digits in a message
// that must stay one short line.
TEST(PointSetIo, HugeCoordinateGivesAShortMessage) {
    PointSetFile f;
    std::string e;
    EXPECT_FALSE(ParsePointSet("0.1 0.2\n8E302 0\n", "h.txt", &f, &e));
    EXPECT_EQ(e.rfind("h.txt:2: point (8e+302, 0) is outside [0,1)^2", 0), 0u) << e;
    EXPECT_LT(e.size(), 80u) << e;
}

// Found by fuzz_pointset: a count line beyond 2^63 (or NaN) was converted to an integer (UB).
TEST(PointSetIo, CountsBeyondIntegersAndNanAreErrors) {
    PointSetFile f;
    std::string e;
    for (const char* text : {"888888888888888888888888888888888888888888885\n0.5 0.5\n",
                             "nan\n0.5 0.5\n", "-1\n0.5 0.5\n", "2.5\n0.5 0.5\n"}) {
        EXPECT_FALSE(ParsePointSet(text, "n.txt", &f, &e)) << text;
        EXPECT_EQ(e.rfind("n.txt:1: bad point count", 0), 0u) << e;
    }
}

// Quoted input is short and escaped: binary bytes never reach the message raw.
TEST(PointSetIo, ErrorsQuoteAShortEscapedExcerpt) {
    PointSetFile f;
    std::string e;
    EXPECT_FALSE(ParsePointSet(std::string("\x1b[31mred\xff") + std::string(10000, 'z') + "\n",
                               "g.txt", &f, &e));
    EXPECT_LT(e.size(), 120u) << e;
    for (unsigned char c : e) EXPECT_TRUE(c >= 0x20 && c < 0x7F) << int(c);
    EXPECT_NE(e.find("\\x1B[31mred\\xFF"), std::string::npos) << e;
    EXPECT_FALSE(ReadPointSet("/", &f, &e));
    EXPECT_NE(e.find("is a directory"), std::string::npos) << e;
}
