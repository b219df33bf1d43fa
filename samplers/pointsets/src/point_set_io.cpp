// Reading and writing point-set files.
#include "tessera/pointsets/point_set_io.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace tessera::pointsets {

namespace {
bool ParseNumber(const char*& s, double* v) {
    while (*s == ' ' || *s == '\t') ++s;
    if (!*s) return false;
    char* end;
    errno = 0;
    *v = std::strtod(s, &end);
    if (end == s || errno == ERANGE) return false;
    s = end;
    return true;
}
// A line of the file as an error message quotes it: at most 40 characters, control characters
// and other bytes outside printable ASCII as \xHH (so binary input cannot reach the terminal).
std::string Excerpt(const std::string& line) {
    std::string out;
    for (size_t i = 0; i < line.size() && i < 40; ++i) {
        unsigned char c = static_cast<unsigned char>(line[i]);
        if (c >= 0x20 && c < 0x7F) {
            out += char(c);
        } else {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\x%02X", c);
            out += buf;
        }
    }
    if (line.size() > 40) out += "...";
    return "'" + out + "'";
}
bool OnlySpace(const char* s) {
    while (*s == ' ' || *s == '\t' || *s == '\r') ++s;
    return *s == 0;
}
}  // namespace

bool ParsePointSet(const std::string& text, const std::string& name, PointSetFile* file,
                   std::string* error) {
    PointSetFile out;
    std::istringstream in(text);
    std::string line;
    int lineNo = 0;
    long long declared = -1;
    bool first = true;
    auto fail = [&](const std::string& what) {
        if (error) *error = name + ":" + std::to_string(lineNo) + ": " + what;
        return false;
    };
    while (std::getline(in, line)) {
        ++lineNo;
        const char* s = line.c_str();
        while (*s == ' ' || *s == '\t') ++s;
        if (*s == '#') {
            std::string c(s + 1);
            if (!c.empty() && c[0] == ' ') c.erase(0, 1);
            while (!c.empty() && (c.back() == '\r' || c.back() == ' ')) c.pop_back();
            out.comments.push_back(c);
            continue;
        }
        if (OnlySpace(s)) continue;
        double x, y;
        const char* p = s;
        if (!ParseNumber(p, &x)) return fail("expected a number, got " + Excerpt(line));
        if (first && OnlySpace(p)) {  // a count line
            first = false;
            // Range first: converting NaN or a value beyond 2^63 to an integer is undefined.
            if (!(x >= 0 && x <= 1e15) || x != std::floor(x))
                return fail("bad point count " + Excerpt(line));
            declared = (long long)x;
            continue;
        }
        first = false;
        if (!ParseNumber(p, &y)) return fail("expected two numbers 'x y', got " + Excerpt(line));
        if (!OnlySpace(p)) return fail("extra text after 'x y': " + Excerpt(line));
        if (!(x >= 0 && x < 1 && y >= 0 && y < 1)) {
            // %g, not std::to_string's %f: a coordinate like 8e302 would print 300 digits.
            char point[64];
            std::snprintf(point, sizeof point, "(%.9g, %.9g)", x, y);
            return fail(std::string("point ") + point + " is outside [0,1)^2");
        }
        out.points.push_back({x, y});
    }
    if (declared >= 0 && (long long)out.points.size() != declared) {
        if (error)
            *error = name + ": the first line declares " + std::to_string(declared) +
                     " points but the file has " + std::to_string(out.points.size());
        return false;
    }
    if (out.points.empty()) {
        if (error) *error = name + ": no points";
        return false;
    }
    *file = std::move(out);
    return true;
}

bool ReadPointSet(const std::string& path, PointSetFile* file, std::string* error) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) {
        if (error) *error = path + ": is a directory, not a point file";
        return false;
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        if (error) *error = path + ": cannot open: " + std::strerror(errno);
        return false;
    }
    std::ostringstream ss;
    ss << in.rdbuf();
    return ParsePointSet(ss.str(), path, file, error);
}

std::string FormatPointSet(const std::vector<Point2d>& points,
                           const std::vector<std::string>& header) {
    std::string out;
    out.reserve(points.size() * 40 + 256);
    for (const std::string& h : header) out += "# " + h + "\n";
    char buf[80];
    for (const Point2d& p : points) {
        std::snprintf(buf, sizeof buf, "%.17g %.17g\n", p.x, p.y);
        out += buf;
    }
    return out;
}

}  // namespace tessera::pointsets
