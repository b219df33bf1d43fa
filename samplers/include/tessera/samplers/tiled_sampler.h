#pragma once
// The pieces of the tiled samplers `fpo-tiled` and `ccvt-tiled` (thesis 5.3, 5.4; DESIGN.md's
// sampling model), public so that they can be used and measured without a renderer:
//
//  - TileTable: the points of a complete corner-tile set (point_tile_set.h), flattened for
//    O(1) lookups by tile index.
//  - FilmTiling: the image plane. One corner tiling over the whole film, a tile covering
//    s = sqrt(nt / spp) pixels per side (spp points per pixel on average; a tile may be larger
//    or smaller than a pixel), shifted as a whole by a seeded offset in [0, s)^2 and coloured by
//    the stochastic (seeded) or deterministic colour function. A pixel's points are those of
//    the tiles overlapping it that fall inside it, enumerated by tile row (y), tile column (x),
//    then rank within the tile. Only those tiles are touched: no film-sized precomputation.
//  - ToroidalTiledSet: every further dimension pair. n points on the unit torus from an a x a
//    square tiling, a = ceil(sqrt(n / nt)), its corner colours on the periodic a x a lattice
//    hashed from a key (seed, pixel, dimension), so it wraps without seams. Point j lies in tile
//    slot j mod a^2 and has rank floor(j / a^2) there: every tile contributes a ranked prefix
//    (thesis 5.4, A.3) and the tiles' counts differ by at most one. Slots visit the tiles in
//    the order of an Owen-scrambled (0,2)-sequence on the a x a grid when a is a power of two
//    (each block of 4^k consecutive slots is spread over the whole lattice), in a hashed
//    random order otherwise. Then a Cranley-Patterson rotation hashed from the same key: every
//    point is uniform on the torus (unbiased estimates) and the toroidal mindist is kept.

#include <algorithm>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "tessera/samplers/point.h"
#include "tessera/samplers/point_tile_set.h"
#include "tessera/tiling/deterministic_coloring.h"
#include "tessera/tiling/stochastic_coloring.h"

namespace tessera::samplers {

class TileTable {
  public:
    // Needs a complete set (every one of the C^4 tiles); false with *error otherwise.
    bool Build(const PointTileSet& set, const std::string& name, std::string* error);
    int Colors() const { return colors_; }
    int PointsPerTile() const { return nt_; }
    TileSetMethod Method() const { return method_; }
    const std::string& Name() const { return name_; }
    // The nt ranked points of tile `index` (0 <= index < C^4), tile-local in [0,1)^2.
    const Point2d* Points(int64_t index) const { return points_.data() + index * nt_; }
    // The stored partitions (thesis A.2; the file's `partitions` line): subset sizes K.
    const std::vector<int>& PartitionSizes() const { return partitionSizes_; }
    // Partition j (subset size K = PartitionSizes()[j]) of tile `index`: the point indices of
    // subset s (0 <= s < nt / K), K of them, in rank order.
    const uint16_t* Subset(int64_t index, int j, int s) const {
        return subsets_[size_t(j)].data() + index * nt_ + int64_t(s) * partitionSizes_[size_t(j)];
    }
    // Mean mindist (relative to the hexagonal dmax of k points) of the first k ranked points of
    // the C one-colour tiles (c, c, c, c), each a torus by itself, averaged over c (1 <= k <=
    // nt; 1 for k = 1). Exact for a 1 x 1 toroidal tiling; the per-tile estimate of a larger
    // lattice's ranked prefixes. Computed once in Build (O(C nt^2)).
    double PrefixQuality(int k) const { return prefixQuality_[size_t(std::clamp(k, 1, nt_))]; }
    // Mean mindist of whole tilings of this set: the file's measured mean delta_x over its
    // packing (seams included), or PrefixQuality(nt) when the file does not carry it.
    double TilingQuality() const { return tilingQuality_; }

  private:
    int colors_ = 0, nt_ = 0;
    TileSetMethod method_ = TileSetMethod::Fpo;
    std::string name_;
    std::vector<Point2d> points_;  // C^4 * nt
    std::vector<int> partitionSizes_;
    std::vector<std::vector<uint16_t>> subsets_;  // per partition: C^4 * nt indices by subset
    std::vector<double> prefixQuality_;            // index k = 0 .. nt
    double tilingQuality_ = 0;
};

// Reads a tile-set file once per process (later calls with the same path share the table).
std::shared_ptr<const TileTable> LoadTileTable(const std::string& path, std::string* error);

// Periodic: the one tile (0, 0, 0, 0) repeated (a toroidal set, the thesis's Fig. 5.14 first
// column), for comparison.
enum class TilingMethod { Stochastic, Deterministic, Periodic };

class FilmTiling {
  public:
    // False with *error when the film is too large for the deterministic colour function.
    bool Setup(std::shared_ptr<const TileTable> table, int spp, uint64_t seed,
               TilingMethod method, Point2i resolution, std::string* error);
    // Tile side in pixels.
    double TileSize() const { return size_; }
    // The number of tiling points falling into `pixel`; appends their offsets inside it (in
    // [0,1)^2) to *out (may be null), in the documented order.
    int PixelPoints(Point2i pixel, std::vector<Point2f>* out) const;

  private:
    int64_t TileIndex(int64_t tx, int64_t ty) const;

    std::shared_ptr<const TileTable> table_;
    double size_ = 1, offsetX_ = 0, offsetY_ = 0;
    TilingMethod method_ = TilingMethod::Stochastic;
    tiling::StochasticColoring stochastic_;
    tiling::DeterministicColoring deterministic_;
};

class ToroidalTiledSet {
  public:
    ToroidalTiledSet(const TileTable& table, int n, uint64_t key);
    int Size() const { return n_; }
    int Lattice() const { return a_; }
    // Point j < Size() in [0,1)^2.
    Point2d Point(int j) const;
    // The tile index at lattice cell (u, v) (0 <= u, v < Lattice()), and a tile-local point of
    // that cell placed on the torus (scaled, rotated): for walking the tiles directly.
    int64_t TileAt(uint32_t u, uint32_t v) const;
    Point2d Place(uint32_t u, uint32_t v, Point2d local) const;

  private:
    const TileTable* table_;
    int n_, a_;
    uint64_t key_;
    bool powerOfTwo_;
    int log2A_ = 0;
    double inverseA_ = 1, shiftX_, shiftY_;
};

}  // namespace tessera::samplers
