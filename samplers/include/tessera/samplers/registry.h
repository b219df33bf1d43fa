#pragma once
// Samplers by name: the one table behind `--sampler NAME` and `tessera samplers list`.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "tessera/samplers/sampler.h"

namespace tessera::samplers {

// One option a sampler accepts, given as "name:key=value,key=value" or as
// SamplerOptions::parameters.
struct SamplerOptionInfo {
    std::string key;
    std::string values;       // what it takes and the default, e.g. "on|off (default off)"
    std::string description;  // one line
};

struct SamplerInfo {
    std::string name;         // as given to --sampler
    std::string description;  // one line
    std::vector<SamplerOptionInfo> options;
    // "fpo" or "ccvt" for the untiled references, which need `points=FILE`: a film-wide point
    // set of that method (this library does not optimise point sets; the `tessera` tool builds
    // and caches the file with tessera::pointsets). Empty for every other sampler.
    std::string filmPointSet;
};

// Every registered sampler, in table order.
const std::vector<SamplerInfo>& ListSamplers();

// Creates a sampler from "name" or "name:key=value,key=value" (plus options.parameters); on
// an unknown name, an unknown option key, a bad value or bad options returns nullptr and sets
// *error to one line (for an unknown name or key it lists the valid ones).
std::unique_ptr<Sampler> CreateSampler(const std::string& spec, const SamplerOptions& options,
                                       std::string* error);

// The image plane of `pixel` (SamplesInPixel, GetPixel2D) with every further dimension from
// `rest` (which is told each pixel's sample count): `--pixel-sampler A --sampler B`.
std::unique_ptr<Sampler> CombineSamplers(std::unique_ptr<Sampler> pixel,
                                         std::unique_ptr<Sampler> rest);

// Where the untiled references (SamplerInfo::filmPointSet) find their film-wide point set when
// they are given no points=FILE: provider(method, count, seed, &error) returns the path of a
// point file of `count` points on the unit torus (the sampler lays it over a square of
// sqrt(count / spp) pixels), or "" with *error. This library only reads point files; the
// `tessera` tool installs a provider that builds the set with tessera::pointsets and caches
// it. Without a provider such samplers need points=FILE. Thread-safe; nullptr removes it.
using FilmPointSetProvider = std::function<std::string(const std::string& method, uint64_t count,
                                                       uint64_t seed, std::string* error)>;
void SetFilmPointSetProvider(FilmPointSetProvider provider);

// The sampler the tools use when none is given.
inline const char* DefaultSamplerName() { return "sobol"; }

}  // namespace tessera::samplers
