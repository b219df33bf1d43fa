// Linked into every test binary that creates samplers by name (tests/CMakeLists.txt): the
// untiled references `fpo` and `ccvt` get the checked-in film-wide sets
// tests/samplers/data/film-{fpo,ccvt}-4096.txt (made by `tessera points gen --method fpo|ccvt
// -n 4096 --seed 1`, the same construction the tool's cache uses) instead of building one per
// test. The sampler lays a set over a square of sqrt(4096 / spp) pixels and repeats it where the
// film is larger: still one valid, unbiased image plane (every point shifted by the seed).
#include <string>

#include "tessera/samplers/registry.h"

namespace {

struct InstallProvider {
    InstallProvider() {
        tessera::samplers::SetFilmPointSetProvider(
            [](const std::string& method, uint64_t, uint64_t, std::string*) {
                return std::string(TESSERA_FILM_POINTS_DIR) + "/film-" + method + "-4096.txt";
            });
    }
} installProvider;

}  // namespace
