// tessera tiling pack|check: corner-tile packings (thesis 3.3, issue 5).
//
//   tessera tiling pack --colors C --set complete|compact --method search|sat|construct
//                       [--all] [--size WxH] [--timeout SEC] [--force] -o packing.txt
//   tessera tiling pack --colors C --set pruned --pairs 0-3 --method sat [--size WxH]
//                       -o packing.txt      (pruned_packing_sat.h: least area first)
//       search:    the thesis's backtracking TILE-PACKING (scanline, balance condition);
//                  --all enumerates every solution and prints the count.
//       sat:       CaDiCaL on a vertex-colour encoding (packing_sat.h).
//       construct: direct constructions (odd-C de Bruijn torus, products of tori, the
//                  C^2 x 2C compact rows; packing_construct.h).
//       The result is validated before it is written (atomically).
//   tessera tiling check packing.txt [more.txt ...]
//       Validates packing files: one line per file, or one clear error line and exit 1.
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "cli_parse.h"
#include "commands.h"
#include "file_output.h"
#include "packing_sat.h"
#include "pruned_packing_sat.h"
#include "progress.h"
#include "tessera/tiling/packing.h"
#include "tessera/tiling/packing_construct.h"
#include "tessera/tiling/packing_search.h"
#include "tessera/tiling/pruned_packing.h"
#include "tessera/tiling/tile_set.h"

namespace tessera::tools {
namespace {

using namespace tessera::tiling;

constexpr int kMaxPackColors = 10;  // without --force

// The shipped complete packing over C/2 colours that --method lift starts from.
// A SAT run that hit --timeout: one line, nothing written.
void ThrowIfTimedOut(const SatPackingResult& r, double timeout, const char* timing) {
    if (r.status == SatStatus::TimedOut)
        throw CommandError("--timeout " + std::to_string(int(timeout)) +
                           ": the SAT solver gave up after " + timing + "; nothing written");
}

std::string DefaultLiftBase(int colors) {
    return std::string(TESSERA_DATA_DIR) + "/packings/complete_c" + std::to_string(colors / 2) +
           ".txt";
}

struct PackOptions {
    int colors = 3;
    std::string set = "compact";
    std::string method = "search";
    bool all = false;
    std::string size;      // WxH; default: C^2 x C^2 (complete), near-square (compact)
    double timeout = 0;    // seconds, 0 = none
    bool force = false;
    std::string base;                // lift: complete packing over C/2 colours
    std::string symmetry = "shift";  // sat: "shift" (V(x + W/C, y) = V(x, y) + 1) or "none"
    std::string pairs;               // pruned: the excluded colour pairs
    std::string output;
};

struct CheckOptions {
    std::vector<std::string> files;
};

std::string Describe(PackingKind kind, int colors, int width, int height) {
    std::string what = kind == PackingKind::Complete
                           ? "complete packing (" + std::to_string(CompleteTileCount(colors)) +
                                 " = C^4 tiles)"
                           : "balanced compact packing (" +
                                 std::to_string(PackingTileCount(colors, kind)) + " = 2C^3 tiles)";
    return what + " over C = " + std::to_string(colors) + " colours, " + std::to_string(width) +
           " x " + std::to_string(height);
}

// --set pruned: a pruned packing (tiling/pruned_packing.h) of the pruned set of --pairs, by
// SAT over the shapes of least area (pruned_packing_sat.h); --size fixes the shape.
void RunPackPruned(const PackOptions& o) {
    std::string why;
    if (!CheckColorCount(o.colors, &why)) throw CommandError("--colors: " + why);
    if (o.method != "sat") throw CommandError("--method " + o.method + ": a pruned set is packed by sat");
    if (o.pairs.empty()) throw CommandError("--pairs: a pruned set needs its excluded pairs, e.g. 0-3");
    std::vector<ColorPair> pairs;
    if (!ParseColorPairs(o.pairs, o.colors, &pairs, &why))
        throw CommandError("--pairs " + o.pairs + ": " + why);
    TileSet set;
    if (!PrunedTileSet(o.colors, pairs, &set, &why)) throw CommandError("--pairs: " + why);
    CheckWritable(o.output, "-o");
    Packing packing;
    ProgressLine progress("pack sat C=" + std::to_string(o.colors) + " pruned " + o.pairs);
    std::vector<PrunedSatAttempt> attempts;
    if (!o.size.empty()) {
        const auto [w, h] = ParseIntPair(o.size, 'x', "--size");
        if (int64_t(w) * h < set.size() || w < 2 || h < 2)
            throw CommandError("--size " + o.size + ": does not hold the " +
                               std::to_string(set.size()) + " tiles of the pruned set");
        const PrunedSatAttempt a = SolvePrunedPackingSat(set, pairs, w, h, -1, &packing);
        attempts.push_back(a);
        if (a.status != PrunedSatStatus::Found)
            throw CommandError("no pruned packing of size " + o.size + " exists (SAT: unsatisfiable)");
    } else {
        PrunedPackingSearch search;
        search.progress = [&](int i, int n, int w, int h) {
            progress.Update(double(i) / n, std::to_string(w) + "x" + std::to_string(h));
        };
        if (!FindPrunedPacking(o.colors, pairs, search, &packing, &attempts, &why))
            throw CommandError(why);
    }
    progress.Finish();
    PrunedPackingInfo info;
    if (!ValidatePrunedPacking(packing, &info, &why) || info.set.tiles != set.tiles)
        throw CommandError("internal error: the sat result fails validation: " + why);
    std::string tried;
    for (const PrunedSatAttempt& a : attempts)
        tried += (tried.empty() ? "" : ", ") + std::to_string(a.width) + "x" +
                 std::to_string(a.height) +
                 (a.status == PrunedSatStatus::Found
                      ? " found"
                      : (a.status == PrunedSatStatus::Unsatisfiable ? " none" : " gave up"));
    const std::string comment =
        "Pruned corner-tile packing over C=" + std::to_string(o.colors) + " colors without the "
        "pairs " + o.pairs + " (" + std::to_string(packing.width) + " x " +
        std::to_string(packing.height) + " tiles: the " + std::to_string(set.size()) +
        " tiles of the pruned set, " + std::to_string(info.duplicates) + " of them twice).\n"
        "Made by: tessera tiling pack --colors " + std::to_string(o.colors) +
        " --set pruned --pairs " + o.pairs + " --method sat" +
        (o.size.empty() ? "" : " --size " + o.size) + "\n"
        "Method: SAT (CaDiCaL, tools/pruned_packing_sat.cpp); shapes tried: " + tried + "\n"
        "Tile index i = c_nw + c_sw*C + c_se*C^2 + c_ne*C^3  (digit j = (i / C^j) mod C; j=0 nw, "
        "1 sw, 2 se, 3 ne).\n"
        "Rows are listed top (largest y) to bottom (y = 0); columns left (x = 0) to right.\n"
        "The arrangement is toroidal: corner colors match across both wrap-arounds.";
    WriteFileAtomically(o.output, FormatPacking(packing, comment));
    std::printf("%s: pruned packing (%lld tiles, %lld twice) over C = %d colours, %d x %d "
                "(sat, %.2f s)\n",
                o.output.c_str(), static_cast<long long>(set.size()),
                static_cast<long long>(info.duplicates), o.colors, packing.width,
                packing.height, progress.ElapsedSeconds());
}

void RunPack(const PackOptions& o) {
    if (o.set == "pruned") return RunPackPruned(o);
    if (!o.pairs.empty()) throw CommandError("--pairs: only for --set pruned");
    // Reject bad input up front.
    if (o.colors < 2) throw CommandError("--colors: must be at least 2, got " + std::to_string(o.colors));
    if (o.colors > kMaxPackColors && !o.force)
        throw CommandError("--colors: " + std::to_string(o.colors) + " is above " +
                           std::to_string(kMaxPackColors) + " (add --force to try anyway)");
    std::string why;
    if (!CheckColorCount(o.colors, &why)) throw CommandError("--colors: " + why);
    PackingKind kind;
    if (o.set == "complete") {
        kind = PackingKind::Complete;
    } else if (o.set == "compact") {
        kind = PackingKind::Compact;
    } else {
        throw CommandError("--set: unknown set '" + o.set + "' (complete, compact, pruned)");
    }
    if (o.method != "search" && o.method != "sat" && o.method != "construct" && o.method != "lift")
        throw CommandError("--method: unknown method '" + o.method +
                           "' (search, sat, construct, lift)");
    if (!o.base.empty() && o.method != "lift") throw CommandError("--base: only with --method lift");
    if (o.all && o.method != "search") throw CommandError("--all: only with --method search");
    if (o.timeout < 0) throw CommandError("--timeout: must be >= 0 seconds");
    if (o.symmetry != "shift" && o.symmetry != "none")
        throw CommandError("--symmetry: unknown symmetry '" + o.symmetry + "' (shift, none)");
    if (o.output.empty()) throw CommandError("-o: an output file is required");
    const int C = o.colors;
    const int64_t count = PackingTileCount(C, kind);
    int width = 0, height = 0;
    if (!o.size.empty()) {
        std::tie(width, height) = ParseIntPair(o.size, 'x', "--size");
        if (int64_t(width) * height != count || width < 2 || height < 2)
            throw CommandError("--size " + o.size + ": does not hold the " +
                               std::to_string(count) + " tiles of the " + o.set +
                               " set over " + std::to_string(C) + " colours (W x H = " +
                               std::to_string(count) + ", both at least 2)");
    } else if (kind == PackingKind::Complete) {
        width = height = C * C;
    } else {
        NearSquareShape(count, &width, &height);
    }
    std::string construction;
    if (o.method == "construct") {
        construction = ConstructionName(C, kind);
        if (construction.empty())
            throw CommandError("--method construct: no construction of a " + o.set +
                               " packing for C = " + std::to_string(C) +
                               (kind == PackingKind::Complete
                                    ? " (C divisible by 4); use --method lift"
                                    : " (C = 3, 4 have no column-Latin de Bruijn sequence); use "
                                      "--method sat"));
        if (!o.size.empty())
            throw CommandError("--size: not used by --method construct (its shape is fixed)");
    }
    if (o.method == "lift") {
        if (kind != PackingKind::Complete || C % 2 != 0)
            throw CommandError("--method lift: lifts complete packings to an even C (got " +
                               o.set + ", C = " + std::to_string(C) + ")");
        if (!o.size.empty()) throw CommandError("--size: not used by --method lift (C^2 x C^2)");
    }
    CheckWritable(o.output, "-o");

    Packing packing;
    std::string how;
    char timing[64];
    if (o.method == "search") {
        ProgressLine progress("pack search C=" + std::to_string(C) + " " + o.set + " " +
                              std::to_string(width) + "x" + std::to_string(height));
        PackingSearchOptions so;
        so.colors = C;
        so.kind = kind;
        so.width = width;
        so.height = height;
        bool have = false;
        std::set<std::vector<int32_t>> classes;
        so.onSolution = [&](const Packing& p) {
            if (!have) packing = p;
            have = true;
            if (o.all) classes.insert(CanonicalTranslate(p));
            return o.all;
        };
        bool timedOut = false;
        so.progress = [&](double fraction, const std::string& detail) {
            progress.Update(fraction, detail);
            timedOut = o.timeout > 0 && progress.ElapsedSeconds() > o.timeout;
            return !timedOut;
        };
        PackingSearchResult r;
        if (!SearchPackings(so, &r, &why)) throw CommandError("--size: " + why);
        progress.Finish(std::to_string(r.nodes) + " nodes");
        std::snprintf(timing, sizeof timing, "%.2f s", progress.ElapsedSeconds());
        if (timedOut)
            throw CommandError("--timeout " + std::to_string(int(o.timeout)) +
                               ": the search stopped after " + timing + " (" +
                               std::to_string(r.nodes) + " nodes, " +
                               std::to_string(r.solutions) + " solutions); nothing written");
        if (!have)
            throw CommandError("the search is exhausted: no " + o.set + " packing of size " +
                               std::to_string(width) + " x " + std::to_string(height) +
                               " exists");
        how = "backtracking search TILE-PACKING (thesis 3.3), first solution in scanline order";
        if (o.all)
            std::printf("%lld solutions (%zu distinct up to translation), %lld nodes, %s\n",
                        (long long)r.solutions, classes.size(), (long long)r.nodes, timing);
    } else if (o.method == "sat") {
        ProgressLine progress("pack sat C=" + std::to_string(C) + " " + o.set + " " +
                              std::to_string(width) + "x" + std::to_string(height));
        SatPackingOptions so;
        so.colors = C;
        so.kind = kind;
        so.width = width;
        so.height = height;
        so.timeoutSeconds = o.timeout;
        so.colorShiftSymmetry = o.symmetry == "shift";
        if (so.colorShiftSymmetry && width % C != 0)
            throw CommandError("--symmetry shift: needs a width divisible by C = " +
                               std::to_string(C) + " (got " + std::to_string(width) +
                               "); use --symmetry none");
        so.progress = [&](double elapsed) {
            progress.Update(o.timeout > 0 ? elapsed / o.timeout : 0, "CaDiCaL solving");
        };
        SatPackingResult r = SolvePackingSat(so);
        progress.Finish(std::to_string(r.variables) + " variables, " +
                        std::to_string(r.clauses) + " clauses");
        std::snprintf(timing, sizeof timing, "%.2f s", r.seconds);
        ThrowIfTimedOut(r, o.timeout, timing);
        if (r.status == SatStatus::Unsatisfiable)
            throw CommandError(
                "no " + o.set + " packing of size " + std::to_string(width) + " x " +
                std::to_string(height) +
                (so.colorShiftSymmetry ? " with the colour-shift symmetry exists (SAT: "
                                         "unsatisfiable); try --symmetry none"
                                       : " exists (SAT: unsatisfiable)"));
        packing = r.packing;
        how = "SAT (CaDiCaL, tools/packing_sat.cpp), " +
              std::string(so.colorShiftSymmetry
                              ? "colour-shift symmetry V(x + W/C, y) = V(x, y) + 1 mod C"
                              : "no symmetry imposed");
    } else if (o.method == "lift") {
        Packing base;
        std::string basePath = o.base.empty() ? DefaultLiftBase(C) : o.base;
        PackingKind baseKind;
        if (!ReadPacking(basePath, &base, &why) || !ValidatePacking(base, &baseKind, &why))
            throw CommandError("--base " + why);
        if (base.colors * 2 != C || baseKind != PackingKind::Complete ||
            base.width != base.colors * base.colors || base.height != base.width)
            throw CommandError("--base " + basePath + ": not a complete " +
                               std::to_string(C / 2) + "^2 x " + std::to_string(C / 2) +
                               "^2 packing over C/2 = " + std::to_string(C / 2) + " colours");
        ProgressLine progress("pack lift C=" + std::to_string(C / 2) + " -> " + std::to_string(C));
        SatPackingResult r = SolveLiftedCompletePackingSat(base, o.timeout, [&](double elapsed) {
            progress.Update(o.timeout > 0 ? elapsed / o.timeout : 0, "CaDiCaL solving");
        });
        progress.Finish(std::to_string(r.variables) + " variables, " +
                        std::to_string(r.clauses) + " clauses");
        std::snprintf(timing, sizeof timing, "%.2f s", r.seconds);
        ThrowIfTimedOut(r, o.timeout, timing);
        if (r.status == SatStatus::Unsatisfiable)
            throw CommandError("--base " + basePath + ": no binary layer lifts this packing "
                               "(SAT: unsatisfiable)");
        packing = r.packing;
        how = "lift of " + std::filesystem::path(basePath).filename().string() +
              ": V = T(x mod " + std::to_string(C * C / 4) + ", y mod " +
              std::to_string(C * C / 4) + ") + " + std::to_string(C / 2) +
              " B(x, y), binary B by SAT (CaDiCaL, tools/packing_sat.cpp)";
    } else {
        ProgressLine progress("pack construct C=" + std::to_string(C) + " " + o.set);
        if (!ConstructPacking(C, kind, &packing, &why))
            throw CommandError("--method construct: " + why);
        progress.Finish();
        std::snprintf(timing, sizeof timing, "%.2f s", progress.ElapsedSeconds());
        how = "construction: " + construction;
    }

    // Everything written goes through the validator.
    PackingKind got;
    if (!ValidatePacking(packing, &got, &why))
        throw CommandError("internal error: the " + o.method + " result fails validation: " + why);
    const bool setMatches = got == kind || (C == 2 && got == PackingKind::Complete);
    if (!setMatches)
        throw CommandError("internal error: the " + o.method + " result is a " +
                           PackingKindName(got) + " packing, not " + o.set);
    std::string comment =
        (kind == PackingKind::Complete ? "Complete" : "Balanced compact") +
        std::string(" corner-tile packing over C=") + std::to_string(C) + " colors (" +
        std::to_string(packing.width) + " x " + std::to_string(packing.height) + " tiles, " +
        std::to_string(packing.TileCount()) +
        (kind == PackingKind::Complete ? " = C^4" : " = 2*C^3") +
        " tiles, each used once).\n"
        "Made by: tessera tiling pack --colors " + std::to_string(C) + " --set " + o.set +
        " --method " + o.method + (o.size.empty() ? "" : " --size " + o.size) +
        (o.method == "sat" && o.symmetry != "shift" ? " --symmetry " + o.symmetry : "") + "\n"
        "Method: " + how + "\n"
        "Tile index i = c_nw + c_sw*C + c_se*C^2 + c_ne*C^3  (digit j = (i / C^j) mod C; j=0 nw, "
        "1 sw, 2 se, 3 ne).\n"
        "Rows are listed top (largest y) to bottom (y = 0); columns left (x = 0) to right.\n"
        "The arrangement is toroidal: corner colors match across both wrap-arounds.";
    WriteFileAtomically(o.output, FormatPacking(packing, comment));
    std::printf("%s: %s (%s, %s)\n", o.output.c_str(),
                Describe(kind, C, packing.width, packing.height).c_str(), o.method.c_str(),
                timing);
}

void RunCheck(const CheckOptions& o) {
    for (const std::string& file : o.files) {
        Packing p;
        std::string error;
        if (!ReadPacking(file, &p, &error)) throw CommandError(error);
        PackingKind kind;
        if (!ValidatePacking(p, &kind, &error)) {
            // Not complete or compact: a pruned packing (duplicates allowed)?
            PrunedPackingInfo info;
            std::string why;
            if (!ValidatePrunedPacking(p, &info, &why) || info.excludedPairs.empty())
                throw CommandError(error);
            std::string pairs;
            for (const ColorPair& q : info.excludedPairs)
                pairs += (pairs.empty() ? "" : ",") + std::to_string(q.a) + "-" + std::to_string(q.b);
            std::printf("%s: valid pruned packing (%lld tiles without the pairs %s, %lld "
                        "twice) over C = %d colours, %d x %d\n",
                        file.c_str(), static_cast<long long>(info.set.size()), pairs.c_str(),
                        static_cast<long long>(info.duplicates), p.colors, p.width, p.height);
            continue;
        }
        std::string note = p.colors == 2 ? " (for C = 2 the compact set is the complete set)" : "";
        std::printf("%s: valid %s%s\n", file.c_str(),
                    Describe(kind, p.colors, p.width, p.height).c_str(), note.c_str());
    }
}

}  // namespace

void AddPackingCommands(CLI::App& tiling) {
    auto pack = std::make_shared<PackOptions>();
    CLI::App* cmd = tiling.add_subcommand(
        "pack", "Find or construct a packing: every tile of the set once, toroidally matching");
    cmd->add_option("--colors", pack->colors, "Number of corner colours C (2..10; more with --force)");
    cmd->add_option("--set", pack->set,
                    "Tile set: complete (C^4 tiles), compact (2C^3, balanced) or pruned "
                    "(without --pairs; some tiles twice; --method sat)");
    cmd->add_option("--pairs", pack->pairs, "pruned: excluded colour pairs, e.g. 0-3 or 0-2,1-3");
    cmd->add_option("--method", pack->method,
                    "search (backtracking, thesis 3.3), sat (CaDiCaL), construct (direct) or "
                    "lift (complete, even C: a C/2 packing plus a binary layer by SAT)");
    cmd->add_option("--base", pack->base,
                    "lift: complete packing over C/2 colours (default: the shipped "
                    "data/packings/complete_c<C/2>.txt)");
    cmd->add_flag("--all", pack->all, "search: enumerate all solutions and print their count");
    cmd->add_option("--size", pack->size,
                    "Packing shape WxH (default C^2 x C^2 complete, near-square compact)");
    cmd->add_option("--timeout", pack->timeout, "Give up after this many seconds (0 = never)");
    cmd->add_flag("--force", pack->force, "Allow C > 10");
    cmd->add_option("--symmetry", pack->symmetry,
                    "sat: shift = only packings with V(x + W/C, y) = V(x, y) + 1 mod C (a C "
                    "times smaller problem), none = any packing");
    cmd->add_option("-o,--output", pack->output, "Output packing file")->required();
    cmd->callback([pack] { RunPack(*pack); });

    auto check = std::make_shared<CheckOptions>();
    CLI::App* chk = tiling.add_subcommand(
        "check", "Validate packing files (tiles once, toroidal matching, set size, balance)");
    chk->add_option("files", check->files, "Packing files")->required();
    chk->callback([check] { RunCheck(*check); });
}

}  // namespace tessera::tools
