// Linked into every test binary that creates samplers by name (tests/CMakeLists.txt): the
// untiled references `fpo` and `ccvt` get the checked-in film-wide sets
// tests/samplers/data/film-{fpo,ccvt}-4096.txt instead of building one per test: made by
// `tessera points gen --method fpo|ccvt -n 4096 --seed 1` before issue 16 changed both
// defaults (ccvt's file is `--schedule sorted` today; fpo's came from the CGAL arithmetic of
// FpoTriangulation::CgalLegacy, which the command no longer offers). Kept as they are: the
// regression calibration (tests/renderer/calibration/) was measured with them. The sampler lays a set over a square of sqrt(4096 / spp) pixels and repeats it where the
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
