// FilmPointSet and the point-file reader (film_point_set.h).

#include "tessera/samplers/film_point_set.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "tessera/samplers/hash.h"

namespace tessera::samplers {

void FilmPointSet::Build(const std::vector<Point2d>& filmPoints, Point2i resolution) {
    resolution_ = resolution;
    const size_t pixels = size_t(resolution.x) * size_t(resolution.y);
    start_.assign(pixels + 1, 0);
    std::vector<uint32_t> pixelOf(filmPoints.size());
    for (size_t i = 0; i < filmPoints.size(); ++i) {
        const int x = std::clamp(static_cast<int>(std::floor(filmPoints[i].x)), 0, resolution.x - 1);
        const int y = std::clamp(static_cast<int>(std::floor(filmPoints[i].y)), 0, resolution.y - 1);
        pixelOf[i] = static_cast<uint32_t>(size_t(y) * resolution.x + x);
        ++start_[pixelOf[i] + 1];
    }
    for (size_t p = 0; p < pixels; ++p) start_[p + 1] += start_[p];
    std::vector<uint32_t> fill(start_.begin(), start_.end() - 1);
    offsets_.assign(filmPoints.size(), Point2f{});
    for (size_t i = 0; i < filmPoints.size(); ++i) {
        const uint32_t p = pixelOf[i];
        const double fx = filmPoints[i].x - double(p % resolution.x);
        const double fy = filmPoints[i].y - double(p / resolution.x);
        offsets_[fill[p]++] = {std::clamp(static_cast<float>(fx), 0.0f, kOneMinusEpsilonF),
                               std::clamp(static_cast<float>(fy), 0.0f, kOneMinusEpsilonF)};
    }
}

void FilmPointSet::BuildFromUnitSquare(const std::vector<Point2d>& unit, double side,
                                       Point2d shift, Point2i resolution) {
    std::vector<Point2d> film;
    const int copiesX = static_cast<int>(std::ceil(resolution.x / side)) + 1;
    const int copiesY = static_cast<int>(std::ceil(resolution.y / side)) + 1;
    film.reserve(static_cast<size_t>(std::min<double>(
        double(unit.size()) * copiesX * copiesY, 1e9)));
    for (const Point2d& u : unit) {
        // The shifted point in [0, side)^2, then every copy that lands on the film.
        double x = std::fmod(u.x * side + shift.x, side), y = std::fmod(u.y * side + shift.y, side);
        if (x < 0) x += side;
        if (y < 0) y += side;
        for (int cy = 0; cy < copiesY; ++cy)
            for (int cx = 0; cx < copiesX; ++cx) {
                const double fx = x + cx * side, fy = y + cy * side;
                if (fx < resolution.x && fy < resolution.y) film.push_back({fx, fy});
            }
    }
    Build(film, resolution);
}

int FilmPointSet::PixelPoints(Point2i pixel, std::vector<Point2f>* out) const {
    if (resolution_.x <= 0 || resolution_.y <= 0) return 0;
    const int x = ((pixel.x % resolution_.x) + resolution_.x) % resolution_.x;
    const int y = ((pixel.y % resolution_.y) + resolution_.y) % resolution_.y;
    const size_t p = size_t(y) * resolution_.x + x;
    if (out) out->insert(out->end(), offsets_.begin() + start_[p], offsets_.begin() + start_[p + 1]);
    return static_cast<int>(start_[p + 1] - start_[p]);
}

bool ParsePointFile(const std::string& text, const std::string& name, std::vector<Point2d>* points,
                    std::string* error) {
    points->clear();
    size_t pos = 0, line = 0, declared = 0;
    bool haveCount = false, first = true;
    auto fail = [&](const std::string& what) {
        *error = name + ":" + std::to_string(line) + ": " + what;
        points->clear();
        return false;
    };
    while (pos < text.size()) {
        size_t end = text.find('\n', pos);
        if (end == std::string::npos) end = text.size();
        std::string s = text.substr(pos, end - pos);
        pos = end + 1;
        ++line;
        if (!s.empty() && s.back() == '\r') s.pop_back();
        if (s.empty() || s[0] == '#') continue;
        std::vector<std::string> fields;
        std::istringstream in(s);
        for (std::string f; in >> f;) fields.push_back(f);
        if (fields.empty()) continue;
        if (first && fields.size() == 1) {
            unsigned long long c = 0;
            auto r = std::from_chars(fields[0].data(), fields[0].data() + fields[0].size(), c);
            if (r.ec != std::errc() || r.ptr != fields[0].data() + fields[0].size())
                return fail("expected a point count or \"x y\"");
            declared = static_cast<size_t>(c);
            haveCount = true;
            first = false;
            continue;
        }
        first = false;
        if (fields.size() != 2) return fail("expected \"x y\"");
        double v[2];
        for (int k = 0; k < 2; ++k) {
            auto r = std::from_chars(fields[k].data(), fields[k].data() + fields[k].size(), v[k]);
            if (r.ec != std::errc() || r.ptr != fields[k].data() + fields[k].size())
                return fail("'" + fields[k] + "' is not a number");
            if (!(v[k] >= 0 && v[k] < 1)) return fail("coordinate " + fields[k] + " outside [0, 1)");
        }
        points->push_back({v[0], v[1]});
    }
    if (haveCount && declared != points->size())
        return fail("declares " + std::to_string(declared) + " points, holds " +
                    std::to_string(points->size()));
    if (points->empty()) return fail("no points");
    return true;
}

bool ReadPointFile(const std::string& path, std::vector<Point2d>* points, std::string* error) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        *error = path + ": cannot open";
        return false;
    }
    std::ostringstream ss;
    ss << in.rdbuf();
    return ParsePointFile(ss.str(), path, points, error);
}

}  // namespace tessera::samplers
