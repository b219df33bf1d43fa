#include "tessera/textures/synthesis.h"

#include <algorithm>
#include <cmath>

#include "tessera/tiling/color_function.h"
#include "tessera/tiling/deterministic_coloring.h"
#include "tessera/tiling/lattice_hash.h"
#include "tessera/tiling/local_repetition.h"
#include "tessera/tiling/scanline_tiling.h"
#include "tessera/tiling/stochastic_coloring.h"

namespace tessera::textures {

bool ParseTilingMethod(const std::string& name, TilingMethod* out, std::string* error) {
    if (name == "deterministic") *out = TilingMethod::Deterministic;
    else if (name == "stochastic") *out = TilingMethod::Stochastic;
    else if (name == "semistochastic" || name == "semi-stochastic") *out = TilingMethod::SemiStochastic;
    else if (name == "unmatched") *out = TilingMethod::Unmatched;
    else {
        if (error) *error = "unknown method '" + name.substr(0, 40) +
                            "' (deterministic, stochastic, semistochastic, unmatched)";
        return false;
    }
    return true;
}

const char* TilingMethodName(TilingMethod m) {
    switch (m) {
    case TilingMethod::Deterministic: return "deterministic";
    case TilingMethod::Stochastic: return "stochastic";
    case TilingMethod::SemiStochastic: return "semistochastic";
    case TilingMethod::Unmatched: return "unmatched";
    }
    return "?";
}

tiling::ColorProbabilityGrid RhoFromImage(const Image& image, int colors) {
    const std::vector<float> gray = Grayscale(image);
    return tiling::ColorRampGrid(gray.data(), image.width, image.height, colors);
}

namespace {
template <typename H>
bool FromColorFunction(const tiling::TileSet& set, const H& h, int tx, int ty,
                       std::vector<int32_t>* grid, std::string* error) {
    grid->resize(size_t(tx) * size_t(ty));
    for (int y = 0; y < ty; ++y)
        for (int x = 0; x < tx; ++x) {
            const int32_t t = int32_t(tiling::TileIndexAt(h, uint32_t(x), uint32_t(y), set.colors));
            if (!set.Contains(t)) {
                const tiling::CornerColors c = tiling::TileCorners(t, set.colors);
                if (error)
                    *error = "tile (" + std::to_string(x) + ", " + std::to_string(y) +
                             ") needs corners nw,sw,se,ne = " + std::to_string(c.nw()) + "," +
                             std::to_string(c.sw()) + "," + std::to_string(c.se()) + "," +
                             std::to_string(c.ne()) + ", which the tile set does not hold";
                return false;
            }
            (*grid)[size_t(y) * size_t(tx) + size_t(x)] = t;
        }
    return true;
}
}  // namespace

bool MakeTileGrid(const tiling::TileSet& set, TilingMethod method, int tx, int ty, uint64_t seed,
                  const tiling::ColorProbabilityGrid* rho, std::vector<int32_t>* grid,
                  std::string* error) {
    if (set.tiles.empty() || tx < 1 || ty < 1) {
        if (error) *error = "empty tile set or tiling";
        return false;
    }
    const bool complete = set.size() == tiling::CompleteTileCount(set.colors);
    switch (method) {
    case TilingMethod::Deterministic: {
        if (!complete) {
            if (error) *error = "the deterministic colour function needs a complete tile set";
            return false;
        }
        tiling::DeterministicColoring h;
        if (!tiling::DeterministicColoring::Create(set.colors, tx, ty, &h, error)) return false;
        return FromColorFunction(set, h, tx, ty, grid, error);
    }
    case TilingMethod::Stochastic: {
        if (complete) {
            tiling::StochasticColoring h(set.colors, seed);
            return FromColorFunction(set, h, tx, ty, grid, error);
        }
        tiling::ScanlineTiling s;
        if (!tiling::ScanlineTiling::Generate(set, tx, ty, seed, &s, error)) return false;
        *grid = s.tiles();
        return true;
    }
    case TilingMethod::SemiStochastic: {
        if (!rho) {
            if (error) *error = "a semi-stochastic tiling needs a rho image";
            return false;
        }
        tiling::SemiStochasticColoring h;
        if (!tiling::SemiStochasticColoring::FromGrid(*rho, tx, ty, seed, &h, error)) return false;
        return FromColorFunction(set, h, tx, ty, grid, error);
    }
    case TilingMethod::Unmatched: {
        grid->resize(size_t(tx) * size_t(ty));
        for (int y = 0; y < ty; ++y)
            for (int x = 0; x < tx; ++x) {
                const uint64_t r = tiling::LatticeHash(uint64_t(x), uint64_t(y), seed ^ 0x5eedULL);
                (*grid)[size_t(y) * size_t(tx) + size_t(x)] =
                    set.tiles[size_t(((r >> 32) * set.tiles.size()) >> 32)];
            }
        return true;
    }
    }
    return false;
}

bool MakeTileWindow(const tiling::TileSet& set, TilingMethod method, int64_t tilingX,
                    int64_t tilingY, int64_t x0, int64_t y0, int wx, int wy, uint64_t seed,
                    const tiling::ColorProbabilityGrid* rho, std::vector<int32_t>* grid,
                    std::string* error) {
    auto fail = [&](const std::string& what) {
        if (error) *error = what;
        return false;
    };
    if (wx < 1 || wy < 1 || x0 < 0 || y0 < 0 || x0 + wx > tilingX || y0 + wy > tilingY)
        return fail("the window does not lie inside the tiling");
    if (x0 == 0 && y0 == 0 && tilingX == wx && tilingY == wy)
        return MakeTileGrid(set, method, wx, wy, seed, rho, grid, error);
    if (set.size() != tiling::CompleteTileCount(set.colors) ||
        (method != TilingMethod::Deterministic && method != TilingMethod::Stochastic))
        return fail("a window of a larger tiling needs a direct colour function (deterministic or "
                    "stochastic, complete set)");
    if (x0 + wx >= (int64_t(1) << 32) || y0 + wy >= (int64_t(1) << 32))
        return fail("the window lies beyond 2^32 - 1 lattice points");
    grid->resize(size_t(wx) * size_t(wy));
    auto fill = [&](const auto& h) {
        for (int y = 0; y < wy; ++y)
            for (int x = 0; x < wx; ++x)
                (*grid)[size_t(y) * size_t(wx) + size_t(x)] = int32_t(tiling::TileIndexAt(
                    h, uint32_t(x0 + x), uint32_t(y0 + y), set.colors));
    };
    if (method == TilingMethod::Deterministic) {
        tiling::DeterministicColoring h;
        if (!tiling::DeterministicColoring::Create(set.colors, tilingX, tilingY, &h, error))
            return false;
        fill(h);
    } else {
        fill(tiling::StochasticColoring(set.colors, seed));
    }
    return true;
}

double LatticeIdenticalNeighbors(const std::vector<int32_t>& grid, int tx, int ty, int colors) {
    // Lattice point (x, y), y up: the sw corner of tile (x, y), the top row and right column
    // from the last tiles' north and east corners.
    const int64_t w = tx + 1, h = ty + 1;
    std::vector<uint8_t> lattice(size_t(w * h));
    for (int y = 0; y < ty; ++y)
        for (int x = 0; x < tx; ++x) {
            const tiling::CornerColors c =
                tiling::TileCorners(grid[size_t(y) * size_t(tx) + size_t(x)], colors);
            lattice[size_t(y * w + x)] = uint8_t(c.sw());
            lattice[size_t(y * w + x + 1)] = uint8_t(c.se());
            lattice[size_t((y + 1) * w + x)] = uint8_t(c.nw());
            lattice[size_t((y + 1) * w + x + 1)] = uint8_t(c.ne());
        }
    return tiling::MeanIdenticalNeighbors(lattice.data(), w, h);
}

Image SynthesizeImage(const std::vector<Image>& tiles, int t, int tx, int ty,
                      const std::vector<int32_t>& grid) {
    Image img(tx * t, ty * t);
    for (int y = 0; y < ty; ++y)
        for (int x = 0; x < tx; ++x) {
            const Image& tile = tiles[size_t(grid[size_t(y) * size_t(tx) + size_t(x)])];
            Paste(tile, x * t, (ty - 1 - y) * t, &img);
        }
    return img;
}

std::vector<uint8_t> SynthesizeSources(const std::vector<std::vector<uint8_t>>& sources, int t,
                                       int tx, int ty, const std::vector<int32_t>& grid) {
    const size_t w = size_t(tx) * size_t(t);
    std::vector<uint8_t> out(w * size_t(ty) * size_t(t), 0);
    for (int y = 0; y < ty; ++y)
        for (int x = 0; x < tx; ++x) {
            const std::vector<uint8_t>& s = sources[size_t(grid[size_t(y) * size_t(tx) + size_t(x)])];
            if (s.empty()) continue;
            for (int r = 0; r < t; ++r)
                std::copy_n(&s[size_t(r) * size_t(t)], size_t(t),
                            &out[(size_t(ty - 1 - y) * size_t(t) + size_t(r)) * w + size_t(x) * size_t(t)]);
        }
    return out;
}

}  // namespace tessera::textures
