#pragma once
// Dart throwing (Cook 1986): the Poisson-disk baseline of the thesis (4.2, Table 4.1; 5.3's
// edge and depth-of-field comparisons, at relative radius 0.75). Standard library only, so
// the `dart` sampler can build its sets at run time.
//
// Candidates are uniform on a width x height torus; one is accepted if its toroidal distance
// to every accepted point is at least r = relativeRadius * dmax, dmax = sqrt(2 / (sqrt(3)
// density)) the hexagonal packing's spacing at density n / (width height). Grid accelerated:
// cells of side <= r / sqrt(2) hold at most one point, and a candidate is drawn in a uniformly
// chosen still empty cell (a candidate in an occupied cell is always rejected, so this is
// exactly Cook's process, only without those certain rejections). Stops at n points: the
// result is the first n points of the sequential process, every mutual distance >= r.

#include <cstdint>
#include <string>
#include <vector>

#include "tessera/samplers/point.h"

namespace tessera::samplers {

// False with *error if the process saturates (no room left; at relativeRadius above about
// 0.77) or needs more than maxThrowsPerPoint * n candidates. Deterministic for its arguments.
bool DartThrowing(double width, double height, size_t n, double relativeRadius, uint64_t seed,
                  std::vector<Point2d>* points, std::string* error,
                  double maxThrowsPerPoint = 2000);

}  // namespace tessera::samplers
