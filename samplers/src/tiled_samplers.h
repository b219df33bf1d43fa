#pragma once
// Internal to tessera::samplers: how the registry creates fpo-tiled and ccvt-tiled
// (tiled_samplers.cpp).

#include <memory>
#include <string>
#include <vector>

#include "sampler_base.h"
#include "tessera/samplers/point_tile_set.h"
#include "tessera/samplers/registry.h"

namespace tessera::samplers::detail {

// The options the tiled samplers accept (for the registry's table).
std::vector<SamplerOptionInfo> TiledSamplerOptions(TileSetMethod method);
// File name (inside ShippedTileSetDirectory()) of the default tile set of the image plane or
// of the further dimensions.
std::string DefaultTileSetFile(TileSetMethod method, bool imagePlane);
// The default tile sets of the further dimensions (the sampler picks one per set size).
std::vector<std::string> DefaultTileSetFiles(TileSetMethod method);
// nullptr and *error (one line) for a bad option value or an unreadable / unsuitable tile set.
std::unique_ptr<Sampler> CreateTiledSampler(TileSetMethod method, const SamplerOptions& options,
                                            const Parameters& parameters, std::string* error);

// The registry's film-wide point-set provider (registry.h): a path, or "" and *error.
std::string ProvideFilmPointSet(const std::string& method, uint64_t count, uint64_t seed,
                                std::string* error);

// The untiled references `fpo` and `ccvt`: the image plane from a film-wide point file
// (option points=FILE), every further dimension as the tiled samplers.
std::vector<SamplerOptionInfo> FilmWideSamplerOptions(TileSetMethod method);
std::unique_ptr<Sampler> CreateFilmWideSampler(TileSetMethod method, const SamplerOptions& options,
                                               const Parameters& parameters, std::string* error);

}  // namespace tessera::samplers::detail
