// Film-wide FPO / CCVT point sets for the untiled reference samplers (film_point_cache.h).

#include "film_point_cache.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <system_error>

#include "commands.h"
#include "file_output.h"
#include "progress.h"
#include "tessera/samplers/registry.h"
#ifdef TESSERA_HAVE_POINTSETS
#include "tessera/pointsets/ccvt.h"
#include "tessera/pointsets/fpo.h"
#include "tessera/pointsets/generators.h"
#include "tessera/pointsets/point_set_io.h"
#endif

namespace tessera::tools {

namespace {

// Bumped whenever the way a set is built changes (start points, optimiser options), so a
// cached file is never taken for a set built differently.
// 2 since issue 16: FPO's flat triangulation and parallel strips, and CCVT's parallel Regions
// exchange order for sets of about 1000 points and more (other, equally good points from the
// same start). 3 since FPO's over-relaxed local moves (FpoOptions::overRelaxation; other
// points of the same quality, in about a third of the iterations).
constexpr int kFilmPointSetVersion = 3;

// CCVT's discrete resolution: samples per site, fewer for large sets (memory ~ n * s).
int CcvtSamplesPerSite(size_t n) {
    return static_cast<int>(std::clamp<size_t>((size_t(1) << 24) / std::max<size_t>(n, 1), 32, 1024));
}

}  // namespace

std::string FilmPointCacheDirectory(const std::string& cacheDir) {
    if (!cacheDir.empty()) return cacheDir;
    if (const char* d = std::getenv("TESSERA_CACHE_DIR"); d && *d) return d;
    if (const char* d = std::getenv("XDG_CACHE_HOME"); d && *d) return std::string(d) + "/tessera";
    if (const char* d = std::getenv("HOME"); d && *d) return std::string(d) + "/.cache/tessera";
    return ".tessera-cache";
}

namespace {

// The set's path, built first if it is not cached. "" and *error on failure.
std::string CachedFilmPointSet(const std::string& cacheDir, const std::string& method, uint64_t n,
                               uint64_t seed, std::string* error) {
    const std::string dir = FilmPointCacheDirectory(cacheDir);
    std::string key = "film-" + method + "-n" + std::to_string(n) + "-s" + std::to_string(seed) +
                      "-v" + std::to_string(kFilmPointSetVersion);
    if (method == "ccvt") key += "-m" + std::to_string(CcvtSamplesPerSite(n));
    const std::string path = dir + "/" + key + ".txt";
    static std::mutex mutex;  // one build at a time (samplers made in parallel share it)
    std::lock_guard<std::mutex> lock(mutex);
    std::error_code ec;
    if (std::filesystem::exists(path, ec)) return path;
#ifdef TESSERA_HAVE_POINTSETS
    if (n < 3 || n > (uint64_t(1) << 26)) {
        *error = "a film-wide set of " + std::to_string(n) + " points is out of range (3 .. 2^26)";
        return "";
    }
    std::filesystem::create_directories(dir, ec);
    if (ec) {
        *error = dir + ": cannot create the point-set cache: " + ec.message();
        return "";
    }
    using namespace pointsets;
    std::vector<samplers::Point2d> points = RandomPoints(size_t(n), seed);
    ProgressLine line(method + ": film-wide set of " + std::to_string(n) + " points");
    auto progress = [&line](double f, const std::string& d) { line.Update(f, d); };
    bool ok;
    if (method == "fpo") {
        FpoOptions fo;
        FpoResult r;
        ok = FarthestPointOptimize(points, fo, &r, error, progress);
    } else {
        CcvtOptions co;
        co.samplesPerSite = CcvtSamplesPerSite(size_t(n));
        co.seed = seed;
        CcvtResult r;
        ok = CapacityConstrainedOptimize(points, co, &r, error, progress);
    }
    if (!ok) return "";
    line.Finish("cached in " + path);
    try {
        WriteFileAtomically(path, FormatPointSet(points, {"tessera film-wide point set", key}));
    } catch (const CommandError& e) {
        *error = e.what();
        return "";
    }
    return path;
#else
    *error = "no cached film-wide set " + path + " and this build has no tessera::pointsets to make one";
    return "";
#endif
}

}  // namespace

void InstallFilmPointSetProvider(const std::string& cacheDir) {
    samplers::SetFilmPointSetProvider(
        [cacheDir](const std::string& method, uint64_t count, uint64_t seed, std::string* error) {
            return CachedFilmPointSet(cacheDir, method, count, seed, error);
        });
}

}  // namespace tessera::tools
