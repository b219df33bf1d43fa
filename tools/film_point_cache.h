#pragma once
// The film-wide point sets of the untiled references `fpo` and `ccvt` (thesis Fig. 5.13: one
// optimised set over the whole image). tessera::samplers only reads point files; the tool
// installs the samplers' provider (registry.h SetFilmPointSetProvider), which builds the set
// with tessera::pointsets on first use and keeps it in a cache directory:
//   --point-cache DIR, else $TESSERA_CACHE_DIR, else $XDG_CACHE_HOME/tessera, else
//   ~/.cache/tessera; the file name keys method, point count, seed and the build's version
//   (film-fpo-n262144-s1-v2.txt), written atomically (temporary + rename), with a progress
//   line on stderr while it is built. The samplers ask for max(W, H)^2 spp points (for a
//   square film exactly W H spp).

#include <string>

namespace tessera::tools {

// `cacheDir` empty: the environment's default. Without tessera::pointsets in the build, a set
// that is not cached yet is an error that says so.
void InstallFilmPointSetProvider(const std::string& cacheDir);

// The cache directory as resolved from `cacheDir` (empty: the environment's default).
std::string FilmPointCacheDirectory(const std::string& cacheDir);

}  // namespace tessera::tools
