// SAT encoding of pruned packings (pruned_packing_sat.h), solved with CaDiCaL.
#include "pruned_packing_sat.h"

#include <cadical.hpp>

#include <chrono>
#include <cstdio>

#include "tessera/tiling/corner_tile.h"
#include "tessera/tiling/pruned_packing.h"

namespace tessera::tools {

PrunedSatAttempt SolvePrunedPackingSat(const tiling::TileSet& set,
                                       const std::vector<tiling::ColorPair>& excluded, int W,
                                       int H, int conflictLimit, tiling::Packing* out) {
    using namespace tiling;
    const auto start = std::chrono::steady_clock::now();
    const int C = set.colors, N = W * H;
    CaDiCaL::Solver solver;
    int vars = 0;
    auto clause = [&](std::initializer_list<int> lits) {
        for (int l : lits) solver.add(l);
        solver.add(0);
    };
    // x(v, c): vertex v = y W + x has colour c.
    auto x = [&](int px, int py, int c) {
        px = ((px % W) + W) % W;
        py = ((py % H) + H) % H;
        return 1 + (py * W + px) * C + c;
    };
    vars = N * C;
    for (int v = 0; v < N; ++v) {
        for (int c = 0; c < C; ++c) solver.add(1 + v * C + c);
        solver.add(0);
        for (int a = 0; a < C; ++a)
            for (int b = a + 1; b < C; ++b) clause({-(1 + v * C + a), -(1 + v * C + b)});
    }
    // Corner j (nw, sw, se, ne) of face (fx, fy) is vertex (fx + dx[j], fy + dy[j]).
    const int dx[4] = {0, 0, 1, 1}, dy[4] = {1, 0, 0, 1};
    for (int fy = 0; fy < H; ++fy)
        for (int fx = 0; fx < W; ++fx)
            for (int j = 0; j < 4; ++j)
                for (int k = j + 1; k < 4; ++k)
                    for (const ColorPair& p : excluded) {
                        clause({-x(fx + dx[j], fy + dy[j], p.a), -x(fx + dx[k], fy + dy[k], p.b)});
                        clause({-x(fx + dx[j], fy + dy[j], p.b), -x(fx + dx[k], fy + dy[k], p.a)});
                    }
    // y(f, t) <-> face f carries tile t; each tile of the set on some face.
    for (int32_t t : set.tiles) {
        const CornerColors cc = TileCorners(t, C);
        std::vector<int> some;
        for (int fy = 0; fy < H; ++fy)
            for (int fx = 0; fx < W; ++fx) {
                const int y = ++vars;
                some.push_back(y);
                std::vector<int> back{y};
                for (int j = 0; j < 4; ++j) {
                    const int l = x(fx + dx[j], fy + dy[j], cc.c[size_t(j)]);
                    clause({-y, l});
                    back.push_back(-l);
                }
                for (int l : back) solver.add(l);
                solver.add(0);
            }
        for (int l : some) solver.add(l);
        solver.add(0);
    }
    // Face (0, 0) carries tile (0,0,0,0).
    for (int j = 0; j < 4; ++j) clause({x(dx[j], dy[j], 0)});

    if (conflictLimit >= 0) solver.limit("conflicts", conflictLimit);
    const int status = solver.solve();
    PrunedSatAttempt a;
    a.width = W;
    a.height = H;
    a.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (status == 20) {
        a.status = PrunedSatStatus::Unsatisfiable;
        return a;
    }
    if (status != 10) return a;  // gave up
    VertexColoring v;
    v.colors = C;
    v.width = W;
    v.height = H;
    v.vertex.assign(size_t(N), 0);
    for (int py = 0; py < H; ++py)
        for (int px = 0; px < W; ++px)
            for (int c = 0; c < C; ++c)
                if (solver.val(x(px, py, c)) > 0) v.vertex[size_t(py) * W + px] = c;
    *out = PackingFromColoring(v);
    a.status = PrunedSatStatus::Found;
    return a;
}

bool FindPrunedPacking(int colors, const std::vector<tiling::ColorPair>& excluded,
                       const PrunedPackingSearch& search, tiling::Packing* out,
                       std::vector<PrunedSatAttempt>* attempts, std::string* error) {
    using namespace tiling;
    TileSet set;
    if (!PrunedTileSet(colors, excluded, &set, error)) return false;
    const auto shapes = PrunedPackingShapes(set.size(), search.maxAspect, search.maxShapes);
    std::string tried;
    for (size_t i = 0; i < shapes.size(); ++i) {
        const auto [w, h] = shapes[i];
        if (search.progress) search.progress(int(i), int(shapes.size()), w, h);
        Packing p;
        const PrunedSatAttempt a = SolvePrunedPackingSat(set, excluded, w, h, search.conflictLimit, &p);
        if (attempts) attempts->push_back(a);
        if (a.status == PrunedSatStatus::Found) {
            PrunedPackingInfo info;
            std::string why;
            if (!ValidatePrunedPacking(p, &info, &why) || info.set.tiles != set.tiles) {
                if (error) *error = "internal: the SAT packing does not validate: " + why;
                return false;
            }
            *out = std::move(p);
            return true;
        }
        tried += (tried.empty() ? "" : ", ") + std::to_string(w) + "x" + std::to_string(h) +
                 (a.status == PrunedSatStatus::Unsatisfiable ? " (none)" : " (gave up)");
    }
    if (error)
        *error = "no pruned packing of the " + std::to_string(set.size()) +
                 " tiles found in the shapes tried: " + tried;
    return false;
}

}  // namespace tessera::tools
