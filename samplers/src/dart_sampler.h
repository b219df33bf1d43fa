#pragma once
// Internal to tessera::samplers: how the registry creates `dart` (dart_sampler.cpp).

#include <memory>
#include <string>
#include <vector>

#include "sampler_base.h"
#include "tessera/samplers/registry.h"

namespace tessera::samplers::detail {

std::vector<SamplerOptionInfo> DartSamplerOptions();
// nullptr and *error (one line) for a bad option or a radius dart throwing cannot reach.
std::unique_ptr<Sampler> CreateDartSampler(const SamplerOptions& options,
                                           const Parameters& parameters, std::string* error);

}  // namespace tessera::samplers::detail
