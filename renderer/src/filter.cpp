#include "tessera/renderer/filter.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace tessera::renderer {

namespace {

constexpr double kPi = 3.14159265358979323846;

double Sinc(double x) {
    if (std::abs(x) < 1e-6) return 1.0 - (kPi * kPi / 6.0) * x * x;
    return std::sin(kPi * x) / (kPi * x);
}

double Gaussian1D(double x, double sigma) {
    return std::exp(-x * x / (2.0 * sigma * sigma)) / std::sqrt(2.0 * kPi * sigma * sigma);
}

}  // namespace

float Filter::Evaluate1D(float d) const {
    if (!(d >= -radius && d < radius)) return 0.0f;
    double x = d;
    switch (kind) {
    case Kind::Box:
        return 1.0f;
    case Kind::Tent:
        return static_cast<float>(std::max(0.0, 1.0 - std::abs(x) / radius));
    case Kind::Gaussian:
        return static_cast<float>(
            std::max(0.0, Gaussian1D(x, sigma) - Gaussian1D(radius, sigma)));
    case Kind::Lanczos:
        return static_cast<float>(Sinc(x) * Sinc(x / radius));
    }
    return 0.0f;
}

float Filter::Evaluate(float dx, float dy) const { return Evaluate1D(dx) * Evaluate1D(dy); }

const char* FilterName(Filter::Kind kind) {
    switch (kind) {
    case Filter::Kind::Box: return "box";
    case Filter::Kind::Tent: return "tent";
    case Filter::Kind::Gaussian: return "gaussian";
    case Filter::Kind::Lanczos: return "lanczos";
    }
    return "?";
}

Filter DefaultFilter(Filter::Kind kind) {
    Filter f;
    f.kind = kind;
    switch (kind) {
    case Filter::Kind::Box: f.radius = 0.5f; break;
    case Filter::Kind::Tent: f.radius = 1.0f; break;
    case Filter::Kind::Gaussian: f.radius = 1.5f; break;
    case Filter::Kind::Lanczos: f.radius = 2.0f; break;
    }
    return f;
}

namespace {

// A number in [lo, hi] (the whole text), else false.
bool ParseNumber(const std::string& text, double lo, double hi, double* value) {
    char* end = nullptr;
    errno = 0;
    double v = std::strtod(text.c_str(), &end);
    if (errno != 0 || end == text.c_str() || *end != '\0' || !(v >= lo) || v > hi) return false;
    *value = v;
    return true;
}

// The part after "NAME:": a bare radius, or key=value pairs (radius, and sigma for the
// Gaussian) separated by commas. Without sigma the Gaussian keeps its shape relative to its
// support (sigma = radius / 3); with sigma alone the radius is 3 sigma.
bool ParseFilterParameters(const std::string& spec, const std::string& text, Filter* f,
                           std::string* error) {
    auto fail = [&](const std::string& what) {
        if (error) *error = "'" + spec + "': " + what;
        return false;
    };
    // Below half a pixel, pixels between samples get no weight at all (black).
    const char* kRadiusRule = "radius must be a number in [0.5, 16] pixels";
    double radius = 0.0, sigma = 0.0;
    bool hasRadius = false, hasSigma = false;
    if (text.find('=') == std::string::npos) {
        if (!ParseNumber(text, 0.5, 16.0, &radius)) return fail(kRadiusRule);
        hasRadius = true;
    } else {
        size_t start = 0;
        while (start <= text.size()) {
            size_t comma = text.find(',', start);
            if (comma == std::string::npos) comma = text.size();
            const std::string item = text.substr(start, comma - start);
            const size_t eq = item.find('=');
            const std::string key = item.substr(0, eq);
            const std::string value = eq == std::string::npos ? "" : item.substr(eq + 1);
            if (key == "radius") {
                if (hasRadius) return fail("radius given twice");
                if (!ParseNumber(value, 0.5, 16.0, &radius)) return fail(kRadiusRule);
                hasRadius = true;
            } else if (key == "sigma" && f->kind == Filter::Kind::Gaussian) {
                if (hasSigma) return fail("sigma given twice");
                if (!ParseNumber(value, 0.1, 16.0, &sigma))
                    return fail("sigma must be a number in [0.1, 16] pixels");
                hasSigma = true;
            } else {
                return fail("unknown parameter '" + key + "' (valid: radius" +
                            (f->kind == Filter::Kind::Gaussian ? ", sigma)" : ")"));
            }
            start = comma + 1;
        }
    }
    if (hasSigma && !hasRadius) {
        radius = 3.0 * sigma;
        if (radius > 16.0)
            return fail("sigma without a radius gives radius 3 sigma, at most 16 pixels");
    }
    f->radius = static_cast<float>(radius);
    if (f->kind == Filter::Kind::Gaussian)
        f->sigma = hasSigma ? static_cast<float>(sigma) : f->radius / 3.0f;
    return true;
}

}  // namespace

bool ParseFilter(const std::string& spec, Filter* out, std::string* error) {
    std::string name = spec, parameters;
    bool hasColon = false;
    if (auto colon = spec.find(':'); colon != std::string::npos) {
        name = spec.substr(0, colon);
        parameters = spec.substr(colon + 1);
        hasColon = true;
    }
    const Filter::Kind kinds[] = {Filter::Kind::Box, Filter::Kind::Tent, Filter::Kind::Gaussian,
                                  Filter::Kind::Lanczos};
    for (Filter::Kind kind : kinds) {
        if (name != FilterName(kind)) continue;
        Filter f = DefaultFilter(kind);
        if (hasColon && !ParseFilterParameters(spec, parameters, &f, error)) return false;
        *out = f;
        return true;
    }
    if (error)
        *error = "'" + spec +
                 "': unknown filter (valid: box, tent, gaussian, lanczos, optionally NAME:RADIUS "
                 "or gaussian:radius=R,sigma=S)";
    return false;
}

std::string FilterSpec(const Filter& f) {
    char text[96];
    if (f.kind == Filter::Kind::Gaussian && f.sigma != f.radius / 3.0f)
        std::snprintf(text, sizeof text, "gaussian:radius=%g,sigma=%g", double(f.radius),
                      double(f.sigma));
    else
        std::snprintf(text, sizeof text, "%s:%g", FilterName(f.kind), double(f.radius));
    return text;
}

}  // namespace tessera::renderer
