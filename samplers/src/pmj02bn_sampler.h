#pragma once
// Internal to tessera::samplers: how the registry creates `pmj02bn` (pmj02bn_sampler.cpp).

#include <memory>
#include <string>

#include "tessera/samplers/sampler.h"

namespace tessera::samplers::detail {

// nullptr and *error (one line) if the sequences cannot be generated.
std::unique_ptr<Sampler> CreatePmj02bnSampler(const SamplerOptions& options, std::string* error);

}  // namespace tessera::samplers::detail
