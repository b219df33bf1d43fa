#pragma once
// TESSERA_corner_tiling, a glTF vendor extension on any textureInfo (docs/textures.md): the
// referenced image is a packing texture (`tessera texture build`), and the texture
// coordinates (after KHR_texture_transform) address a corner tiling of X x Y tiles over the
// UV square, mapped into the packing by tiling::TileTextureMap.
//
//   "extensions": { "TESSERA_corner_tiling": {
//       "packing": "tiles/packing.txt",  // packing file, relative to the glTF file (required)
//       "tiles": [X, Y],                 // tiling size over [0, 1]^2 (required)
//       "method": "deterministic",       // | "stochastic" | "semistochastic"
//       "seed": 0,                       // stochastic, semistochastic
//       "rho": "rho.png",                // semistochastic: grey colour-ramp image (relative)
//       "colors": C, "set": "complete"   // optional checks against the packing
//   } }
// Complete packings take any method (a direct colour function); compact packings take
// "stochastic" (a stored scanline tiling, tiles X Y <= 2^24); pruned packings
// (tiling/pruned_packing.h) take "semistochastic", every tile of the X x Y tiling checked
// against the packing (X Y <= 2^26), so a rho that lets an excluded pair meet is an error.

#include <memory>
#include <string>

#include <tiny_gltf.h>

#include "tessera/tiling/tile_texture.h"

namespace tessera::renderer {

// Parses and checks the extension object; files are read from baseDir (none when
// allowFiles is false). Returns false with a message (the caller names the material).
bool ParseCornerTilingExtension(const tinygltf::Value& ext, const std::string& baseDir,
                                bool allowFiles,
                                std::shared_ptr<const tiling::TileTextureMap>* out,
                                std::string* error);

}  // namespace tessera::renderer
