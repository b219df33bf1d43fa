#pragma once
// Pixel reconstruction filters (box, tent, Gaussian, Lanczos with a = 2 as the thesis uses).
//
// Every filter is separable, r(dx, dy) = r1(dx) r1(dy), with support dx, dy in [-radius, radius)
// (half-open so that a box of radius 0.5 gives each sample to exactly one pixel). Defaults
// (ParseFilter and the member initialisers):
//   box       radius 0.5  weight 1: each sample counts for its own pixel only
//   tent      radius 1    1 - |d|/radius: bilinear reconstruction
//   gaussian  radius 1.5  sigma 0.5, minus its value at the radius so it reaches 0 there
//                         (as pbrt-v4's GaussianFilter); the default filter for rendering,
//                         because its weights are never negative
//   lanczos   radius 2    sinc(d) sinc(d/a) with a = radius = 2, the thesis's filter (5.3);
//                         negative lobes sharpen, but a pixel's weight sum can come close to 0
//                         with very few samples, so it is not the rendering default

#include <string>

namespace tessera::renderer {

struct Filter {
    enum class Kind { Box, Tent, Gaussian, Lanczos };
    Kind kind = Kind::Gaussian;
    float radius = 1.5f;  // support half-width in pixels
    float sigma = 0.5f;   // Gaussian standard deviation in pixels (Gaussian only)
    // Separable weight at offset (dx, dy) pixels from the pixel centre; 0 outside the radius.
    // Lanczos may be negative.
    float Evaluate(float dx, float dy) const;
    // The 1D factor: Evaluate(dx, dy) == Evaluate1D(dx) * Evaluate1D(dy).
    float Evaluate1D(float d) const;
};

// "box" | "tent" | "gaussian" | "lanczos", each with its default radius; an optional
// ":RADIUS" suffix overrides it ("lanczos:3" is Lanczos with a = 3; "gaussian:2" keeps the
// shape, sigma = radius / 3), or ":radius=R" and for the Gaussian ":radius=R,sigma=S"
// (pbrt-v4's two parameters; "gaussian:radius=2,sigma=0.5" is Mitsuba 3's default Gaussian).
// On an unknown name or parameter or a bad value returns false with one line saying which.
bool ParseFilter(const std::string& name, Filter* out, std::string* error);
// The spec ParseFilter reads back into f ("gaussian:1.5", "gaussian:radius=2,sigma=0.5").
std::string FilterSpec(const Filter& f);
const char* FilterName(Filter::Kind kind);
// The filter of that kind with its default radius (and sigma).
Filter DefaultFilter(Filter::Kind kind);

}  // namespace tessera::renderer
