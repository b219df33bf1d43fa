#pragma once
// One point set over the whole film, bucketed by pixel: the image plane of the untiled
// reference samplers `fpo` and `ccvt` (a precomputed optimised set read from a point file) and
// of `dart` (dart throwing at run time). Random access by pixel; built once, shared by clones.

#include <cstdint>
#include <string>
#include <vector>

#include "tessera/samplers/point.h"

namespace tessera::samplers {

class FilmPointSet {
  public:
    // Points in film coordinates (pixels), each in [0, W) x [0, H) of `resolution`.
    void Build(const std::vector<Point2d>& filmPoints, Point2i resolution);
    // A periodic set on the unit square laid over a square of `side` pixels, shifted by
    // `shift` pixels (toroidally) and repeated over the film where the film is larger.
    void BuildFromUnitSquare(const std::vector<Point2d>& unit, double side, Point2d shift,
                             Point2i resolution);
    size_t Size() const { return offsets_.size(); }
    // The number of points in `pixel` (wrapped into the film); appends their offsets inside
    // it (in [0,1)^2, in the order of the input) to *out (may be null).
    int PixelPoints(Point2i pixel, std::vector<Point2f>* out) const;

  private:
    Point2i resolution_{0, 0};
    std::vector<uint32_t> start_;   // per pixel (row-major), CSR into offsets_
    std::vector<Point2f> offsets_;  // offset inside the pixel
};

// A point file as `tessera points` writes it: '#' comment lines, then one "x y" per line with
// coordinates in [0, 1) (a first line holding only the point count is accepted too). On a
// fault: false and *error = "path:line: what".
bool ReadPointFile(const std::string& path, std::vector<Point2d>* points, std::string* error);
bool ParsePointFile(const std::string& text, const std::string& name, std::vector<Point2d>* points,
                    std::string* error);

}  // namespace tessera::samplers
