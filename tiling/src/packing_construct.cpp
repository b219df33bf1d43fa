// Direct packing constructions (see packing_construct.h).
#include "tessera/tiling/packing_construct.h"

#include <functional>
#include <numeric>

#include "tessera/tiling/lattice_hash.h"
#include "tessera/tiling/packing_search.h"

namespace tessera::tiling {
namespace {

bool Fail(std::string* error, const std::string& message) {
    if (error) *error = message;
    return false;
}

// Small deterministic generator for the randomised searches.
struct SplitMix {
    uint64_t state;
    uint64_t Next() { return MixBits(state += 0x9e3779b97f4a7c15ull); }
};

// Column-Latin de Bruijn backtracking: a[0] = a[1] = 0 (rotate the window (0, 0) to the
// front; column classes only get permuted) and colours appear first in increasing order
// (colour permutations keep both properties).
class ColumnLatinSearch {
  public:
    // seed 0: values in increasing order with canonical colour order (exhaustive when the
    // budget suffices); seed > 0: a random value order, for restarts.
    ColumnLatinSearch(int colors, int64_t budget, uint64_t seed)
        : C_(colors), n_(colors * colors), budget_(budget), rng_{seed}, random_(seed != 0) {
        a_.assign(size_t(n_), -1);
        windowUsed_.assign(size_t(n_), 0);
        columnUsed_.assign(size_t(n_), 0);  // [class * C + colour]
    }
    bool Run(std::vector<int>* out) {
        a_[0] = a_[1] = 0;
        windowUsed_[0] = 1;
        columnUsed_[0 * size_t(C_) + 0] = 1;
        columnUsed_[size_t(1 % C_) * C_ + 0] = 1;
        if (C_ == 1) return false;
        bool found = Recurse(2, 0);
        if (found) *out = a_;
        return found;
    }
    bool BudgetExhausted() const { return nodes_ >= budget_; }

  private:
    bool Recurse(int i, int maxColor) {
        if (++nodes_ >= budget_) return false;
        if (i == n_) return !windowUsed_[size_t(a_[size_t(n_ - 1)] * C_ + a_[0])];
        int prev = a_[size_t(i - 1)];
        int cls = i % C_;
        int order[64];
        int count = random_ ? C_ : std::min(maxColor + 1, C_ - 1) + 1;
        for (int j = 0; j < count; ++j) order[j] = j;
        if (random_)
            for (int j = count; j > 1; --j) std::swap(order[j - 1], order[rng_.Next() % uint64_t(j)]);
        for (int j = 0; j < count; ++j) {
            int c = order[j];
            size_t w = size_t(prev * C_ + c), col = size_t(cls * C_ + c);
            if (windowUsed_[w] || columnUsed_[col]) continue;
            windowUsed_[w] = columnUsed_[col] = 1;
            a_[size_t(i)] = c;
            if (Recurse(i + 1, std::max(maxColor, c))) return true;
            windowUsed_[w] = columnUsed_[col] = 0;
            if (nodes_ >= budget_) return false;
        }
        a_[size_t(i)] = -1;
        return false;
    }

    int C_, n_;
    int64_t budget_, nodes_ = 0;
    SplitMix rng_;
    bool random_;
    std::vector<int> a_;
    std::vector<char> windowUsed_, columnUsed_;
};

bool SearchCompleteTwo(VertexColoring* out, std::string* error) {
    PackingSearchOptions o;
    o.colors = 2;
    o.kind = PackingKind::Complete;
    Packing found;
    o.onSolution = [&](const Packing& p) {
        found = p;
        return false;
    };
    PackingSearchResult r;
    if (!SearchPackings(o, &r, error)) return false;
    if (r.solutions == 0) return Fail(error, "no complete packing for C = 2 (search)");
    return ColoringFromPacking(found, out, error);
}

}  // namespace

std::vector<int> DeBruijnSequence(int k) {
    // FKM: concatenate the Lyndon words of length dividing 2, in lexicographic order.
    std::vector<int> a(3, 0), seq;
    std::function<void(int, int)> db = [&](int t, int p) {
        if (t > 2) {
            if (2 % p == 0)
                for (int j = 1; j <= p; ++j) seq.push_back(a[size_t(j)]);
        } else {
            a[size_t(t)] = a[size_t(t - p)];
            db(t + 1, p);
            for (int j = a[size_t(t - p)] + 1; j < k; ++j) {
                a[size_t(t)] = j;
                db(t + 1, t);
            }
        }
    };
    db(1, 1);
    return seq;
}

bool IsDeBruijnSequence(const std::vector<int>& s, int colors) {
    size_t n = size_t(colors) * colors;
    if (s.size() != n) return false;
    std::vector<char> seen(n, 0);
    for (size_t i = 0; i < n; ++i) {
        if (s[i] < 0 || s[i] >= colors) return false;
        size_t w = size_t(s[i]) * colors + size_t(s[(i + 1) % n]);
        if (seen[w]) return false;
        seen[w] = 1;
    }
    return true;
}

bool ColumnLatinDeBruijnSequence(int colors, std::vector<int>* out, std::string* error,
                                 int64_t nodeBudget) {
    if (colors < 2 || colors > 64) return Fail(error, "need 2..64 colours");
    if (colors % 4 == 2 && colors / 2 >= 5) {
        // C = 2q, q odd: the product a[i] = (0011)[i mod 4] + 2 b[i mod q^2] of B(2, 2) and a
        // column-Latin B(q, 2) is a de Bruijn sequence (4 and q^2 coprime), and column-Latin:
        // positions r + 2qm hit r and r+2 mod 4 (colours 0 and 1) and every class r + qj
        // mod q^2 of b once with each parity of m.
        const int q = colors / 2;
        std::vector<int> b;
        if (!ColumnLatinDeBruijnSequence(q, &b, error, nodeBudget)) return false;
        const int two[4] = {0, 0, 1, 1};
        out->resize(size_t(colors) * colors);
        for (size_t i = 0; i < out->size(); ++i)
            (*out)[i] = two[i % 4] + 2 * b[i % (size_t(q) * q)];
        return true;
    }
    // First the exhaustive ordered search with a tenth of the budget (it settles C = 3, 4:
    // none exists), then restarts with random value orders (the search is heavy-tailed).
    ColumnLatinSearch search(colors, nodeBudget / 10, 0);
    if (search.Run(out)) return true;
    if (!search.BudgetExhausted())
        return Fail(error, "no column-Latin de Bruijn sequence B(" + std::to_string(colors) +
                               ", 2) exists (exhaustive search)");
    const int64_t perRestart = 100'000;
    for (uint64_t seed = 1; int64_t(seed) * perRestart < nodeBudget - nodeBudget / 10; ++seed) {
        ColumnLatinSearch restart(colors, perRestart, seed);
        if (restart.Run(out)) return true;
    }
    return Fail(error, search.BudgetExhausted()
                           ? "no column-Latin de Bruijn sequence B(" + std::to_string(colors) +
                                 ", 2) within " + std::to_string(nodeBudget) + " search nodes"
                           : "no column-Latin de Bruijn sequence B(" + std::to_string(colors) +
                                 ", 2) exists (exhaustive search)");
}

bool ConstructOddComplete(int colors, VertexColoring* out, std::string* error) {
    if (colors < 3 || colors % 2 == 0)
        return Fail(error, "the de Bruijn torus construction needs an odd colour count >= 3");
    std::vector<int> a = DeBruijnSequence(colors);
    const int64_t n = int64_t(colors) * colors;
    out->colors = colors;
    out->width = out->height = int(n);
    out->vertex.resize(size_t(n * n));
    for (int64_t y = 0; y < n; ++y)
        for (int64_t x = 0; x < n; ++x)
            out->vertex[size_t(y * n + x)] = a[size_t((x + y * (y - 1) / 2) % n)];
    return true;
}

bool ProductColoring(const VertexColoring& a, const VertexColoring& b, VertexColoring* out,
                     std::string* error) {
    if (std::gcd(a.width, b.width) != 1 || std::gcd(a.height, b.height) != 1)
        return Fail(error, "product of tori needs coprime widths and heights (" +
                               std::to_string(a.width) + " x " + std::to_string(a.height) +
                               " and " + std::to_string(b.width) + " x " +
                               std::to_string(b.height) + ")");
    VertexColoring p;
    p.colors = a.colors * b.colors;
    p.width = a.width * b.width;
    p.height = a.height * b.height;
    p.vertex.resize(size_t(p.width) * p.height);
    for (int y = 0; y < p.height; ++y)
        for (int x = 0; x < p.width; ++x)
            p.vertex[size_t(y) * p.width + x] = a.At(x, y) + a.colors * b.At(x, y);
    *out = std::move(p);
    return true;
}

bool ConstructCompactFromSequence(const std::vector<int>& a, int colors, VertexColoring* out,
                                  std::string* error) {
    if (colors < 3) return Fail(error, "the row-shift compact construction needs C >= 3");
    if (!IsDeBruijnSequence(a, colors)) return Fail(error, "not a de Bruijn sequence B(C, 2)");
    const int C = colors, n = C * C;
    // Shifts +1, -1, C+1, C-1, 2C+1, ...: the 2C residues congruent to +-1 mod C (sum 0 mod n).
    std::vector<int> shift;
    for (int m = 0; m < C; ++m) {
        shift.push_back(m * C + 1);
        shift.push_back(m * C + C - 1);
    }
    VertexColoring v;
    v.colors = C;
    v.width = n;
    v.height = 2 * C;
    v.vertex.resize(size_t(v.width) * v.height);
    int s = 0;
    for (int y = 0; y < v.height; ++y) {
        for (int x = 0; x < n; ++x) v.vertex[size_t(y) * n + x] = a[size_t((x + s) % n)];
        s = (s + shift[size_t(y)]) % n;
    }
    if (s != 0) return Fail(error, "internal: row shifts do not close the torus");
    *out = std::move(v);
    return true;
}

std::string ConstructionName(int colors, PackingKind kind) {
    if (colors == 2) return "backtracking search (C = 2: the compact set is the complete one)";
    if (kind == PackingKind::Complete) {
        if (colors % 2 == 1) return "odd-C de Bruijn torus A[(x + y(y-1)/2) mod C^2]";
        if (colors % 4 == 2 && colors / 2 >= 3)
            return "product of the C = 2 torus (4 x 4) and the odd C = " +
                   std::to_string(colors / 2) + " torus";
        return "";
    }
    if (colors >= 5) return "column-Latin de Bruijn rows shifted by +-1 mod C (C^2 x 2C)";
    return "";
}

bool ConstructPacking(int colors, PackingKind kind, Packing* out, std::string* error) {
    if (!CheckColorCount(colors, error)) return false;
    VertexColoring v;
    if (colors == 2) {
        if (!SearchCompleteTwo(&v, error)) return false;
    } else if (kind == PackingKind::Complete) {
        if (colors % 2 == 1) {
            if (!ConstructOddComplete(colors, &v, error)) return false;
        } else if (colors % 4 == 2) {
            VertexColoring two, odd;
            if (!SearchCompleteTwo(&two, error) || !ConstructOddComplete(colors / 2, &odd, error) ||
                !ProductColoring(two, odd, &v, error))
                return false;
        } else {
            return Fail(error, "no direct construction of a complete packing for C = " +
                                   std::to_string(colors) +
                                   " (C divisible by 4); use --method sat");
        }
    } else {
        std::vector<int> a;
        if (!ColumnLatinDeBruijnSequence(colors, &a, error) ||
            !ConstructCompactFromSequence(a, colors, &v, error))
            return Fail(error, "no compact construction for C = " + std::to_string(colors) + ": " +
                                   (error ? *error : std::string()));
    }
    *out = PackingFromColoring(v);
    return true;
}

}  // namespace tessera::tiling
