#include "tessera/tiling/tile_texture.h"

#include <algorithm>
#include <cmath>

namespace tessera::tiling {

TileSet TileSetOfPacking(const Packing& packing) {
    TileSet set;
    set.colors = packing.colors;
    set.tiles = packing.rows;
    std::sort(set.tiles.begin(), set.tiles.end());
    set.tiles.erase(std::unique(set.tiles.begin(), set.tiles.end()), set.tiles.end());
    return set;
}

bool TileTextureMap::SetPacking(const Packing& p, bool allowDuplicates, std::string* error) {
    if (!CheckColorCount(p.colors, error)) return false;
    if (p.width < 1 || p.height < 1 || p.rows.size() != size_t(p.width) * p.height) {
        if (error) *error = "packing has an inconsistent size";
        return false;
    }
    colors_ = p.colors;
    packingW_ = p.width;
    packingH_ = p.height;
    position_.assign(size_t(CompleteTileCount(p.colors)), -1);
    for (int y = 0; y < p.height; ++y)
        for (int x = 0; x < p.width; ++x) {
            const int32_t t = p.At(x, y);
            if (t < 0 || t >= CompleteTileCount(p.colors)) {
                if (error) *error = "packing holds tile index " + std::to_string(t) + " out of range";
                return false;
            }
            if (position_[size_t(t)] >= 0) {
                if (allowDuplicates) continue;  // the first copy (bottom row first) is used
                if (error) *error = "packing holds tile " + std::to_string(t) + " twice";
                return false;
            }
            position_[size_t(t)] = y * p.width + x;
        }
    return true;
}

bool TileTextureMap::ForColorFunction(const Packing& completePacking, ColorFunction h,
                                      int tilesX, int tilesY, TileTextureMap* out,
                                      std::string* error) {
    TileTextureMap m;
    if (!m.SetPacking(completePacking, false, error)) return false;
    if (completePacking.TileCount() != CompleteTileCount(completePacking.colors)) {
        if (error)
            *error = "a direct colour function needs a complete packing (" +
                     std::to_string(CompleteTileCount(completePacking.colors)) +
                     " tiles); this one holds " + std::to_string(completePacking.TileCount());
        return false;
    }
    if (!h || tilesX < 1 || tilesY < 1) {
        if (error) *error = "no colour function or an empty tiling";
        return false;
    }
    m.h_ = std::move(h);
    m.tilesX_ = tilesX;
    m.tilesY_ = tilesY;
    *out = std::move(m);
    return true;
}

bool TileTextureMap::ForStoredTiling(const Packing& packing, const ScanlineTiling& tiling,
                                     TileTextureMap* out, std::string* error) {
    TileTextureMap m;
    if (!m.SetPacking(packing, true, error)) return false;
    if (tiling.colors() != packing.colors) {
        if (error) *error = "tiling and packing have different colour counts";
        return false;
    }
    for (int y = 0; y < tiling.tilesY(); ++y)
        for (int x = 0; x < tiling.tilesX(); ++x)
            if (m.position_[size_t(tiling.TileAt(x, y))] < 0) {
                if (error)
                    *error = "tile " + std::to_string(tiling.TileAt(x, y)) + " at (" +
                             std::to_string(x) + ", " + std::to_string(y) +
                             ") of the tiling is not in the packing";
                return false;
            }
    m.tilesX_ = tiling.tilesX();
    m.tilesY_ = tiling.tilesY();
    m.storedTiles_ = tiling.tiles();
    *out = std::move(m);
    return true;
}

bool TileTextureMap::ForBoundedColorFunction(const Packing& packing, ColorFunction h,
                                             int tilesX, int tilesY, TileTextureMap* out,
                                             std::string* error) {
    TileTextureMap m;
    if (!m.SetPacking(packing, true, error)) return false;
    if (!h || tilesX < 1 || tilesY < 1) {
        if (error) *error = "no colour function or an empty tiling";
        return false;
    }
    if (int64_t(tilesX) * tilesY > kMaxCheckedTiles) {
        if (error)
            *error = "a tiling over a packing that is not complete is checked tile by tile and "
                     "limited to 2^26 tiles; this one has " +
                     std::to_string(int64_t(tilesX) * tilesY);
        return false;
    }
    for (int y = 0; y < tilesY; ++y)
        for (int x = 0; x < tilesX; ++x) {
            const int64_t t = TileIndexAt(h, uint32_t(x), uint32_t(y), packing.colors);
            if (m.position_[size_t(t)] < 0) {
                const CornerColors c = TileCorners(t, packing.colors);
                if (error)
                    *error = "tile (" + std::to_string(x) + ", " + std::to_string(y) +
                             ") of the tiling needs corners nw,sw,se,ne = " +
                             std::to_string(c.nw()) + "," + std::to_string(c.sw()) + "," +
                             std::to_string(c.se()) + "," + std::to_string(c.ne()) +
                             ", which the packing does not hold";
                return false;
            }
        }
    m.h_ = std::move(h);
    m.tilesX_ = tilesX;
    m.tilesY_ = tilesY;
    *out = std::move(m);
    return true;
}

int32_t TileTextureMap::TileAt(int x, int y) const {
    if (!storedTiles_.empty()) return storedTiles_[size_t(y) * size_t(tilesX_) + size_t(x)];
    return int32_t(TileIndexAt(h_, uint32_t(x), uint32_t(y), colors_));
}

TileTextureCoord TileTextureMap::Lookup(double t, double s, TexCoordAxis axis) const {
    if (axis == TexCoordAxis::YDown) s = 1.0 - s;
    const double tx = t * tilesX_, sy = s * tilesY_;
    const double fx = std::floor(tx), fy = std::floor(sy);
    TileTextureCoord r;
    // Wrap to the tiling (repeat); the fractional part is taken before wrapping. Non-finite
    // coordinates map to tile 0.
    auto wrap = [](double f, int n) {
        if (!std::isfinite(f)) return 0;
        const double w = f - double(n) * std::floor(f / double(n));
        const int i = int(w);
        return i < 0 ? 0 : (i >= n ? n - 1 : i);
    };
    const int x = wrap(fx, tilesX_), y = wrap(fy, tilesY_);
    const double du = std::isfinite(tx) ? tx - fx : 0, dv = std::isfinite(sy) ? sy - fy : 0;
    r.tileX = x;
    r.tileY = y;
    r.tile = TileAt(r.tileX, r.tileY);
    const int32_t pos = position_[size_t(r.tile)];
    r.packingX = pos % packingW_;
    r.packingY = pos / packingW_;
    r.u = (r.packingX + du) / packingW_;
    r.v = (r.packingY + dv) / packingH_;
    if (axis == TexCoordAxis::YDown) r.v = 1.0 - r.v;
    r.scaleU = double(tilesX_) / packingW_;
    r.scaleV = double(tilesY_) / packingH_;
    return r;
}

}  // namespace tessera::tiling
