#!/usr/bin/env python3
"""Local against long-range repetition of deterministic and stochastic corner tilings
(docs/textures.md, "Measures"): an independent transcription of the thesis's Eq. 2.5 (the
deterministic colour function), so that its numbers can be compared with `tessera texture synth
--measure` (which uses tiling::DeterministicColoring), and measures on the colour lattice:

  NI        identically coloured 8-neighbours per lattice point (thesis 2.4, its definition
            of local repetition; 8/C for random colours);
  same      fraction of 8-neighbour tile pairs that are the same tile;
  peak      the largest excess colour agreement (P(equal) - 1/C) / (1 - 1/C) over shifts of at
            least one tile and at most half the window, and its shift in tiles;
  by dir.   identical neighbour tiles by direction (1,0), (0,1), (1,1), (-1,1).

Stochastic colours here are Python's random (not tiling::StochasticColoring): a stand-in for
"random colours", not the library's hash. Pure Python, about a minute.
usage: deterministic_repetition.py
"""
import random


def deterministic(colors, tiles_x, tiles_y):
    """h(x, y) of Eq. 2.5 for a tiling of tiles_x x tiles_y tiles."""
    n1 = 1
    while 2 ** n1 < tiles_x + 1:
        n1 += 1
    n2 = 1
    while 3 ** n2 < tiles_y + 1:
        n2 += 1
    p1, p2 = 2 ** n1, 3 ** n2
    m1, m2 = pow(p2, -1, p1), pow(p1, -1, p2)  # i' = l1 mod p1 and l2 mod p2

    def reverse(v, digits, base):
        r = 0
        for _ in range(digits):
            r, v = r * base + v % base, v // base
        return r

    def color(x, y):
        i = (p2 * (reverse(x, n1, 2) * m1 % p1) + p1 * (reverse(y, n2, 3) * m2 % p2)) % (p1 * p2)
        return i * colors // (p1 * p2)
    return color, (n1, n2)


def stochastic(colors, seed):
    rng, cache = random.Random(seed), {}

    def color(x, y):
        if (x, y) not in cache:
            cache[(x, y)] = rng.randrange(colors)
        return cache[(x, y)]
    return color


def measures(color, x0, y0, w, h, colors):
    lat = [[color(x0 + x, y0 + y) for x in range(w + 1)] for y in range(h + 1)]
    ni = sum(lat[y + dy][x + dx] == lat[y][x]
             for y in range(h + 1) for x in range(w + 1)
             for dx in (-1, 0, 1) for dy in (-1, 0, 1)
             if (dx or dy) and 0 <= x + dx <= w and 0 <= y + dy <= h) / ((w + 1) * (h + 1))
    tile = lambda x, y: (lat[y + 1][x], lat[y][x], lat[y][x + 1], lat[y + 1][x + 1])
    dirs = ((1, 0), (0, 1), (1, 1), (-1, 1))
    by_dir = []
    for dx, dy in dirs:
        pairs = [(x, y) for y in range(h) for x in range(w) if 0 <= x + dx < w and y + dy < h]
        by_dir.append(sum(tile(x, y) == tile(x + dx, y + dy) for x, y in pairs) / len(pairs))
    n_pairs = sum(1 for dx, dy in dirs for y in range(h) for x in range(w)
                  if 0 <= x + dx < w and y + dy < h)
    same = sum(by_dir[k] * sum(1 for y in range(h) for x in range(w)
                               if 0 <= x + dirs[k][0] < w and y + dirs[k][1] < h)
               for k in range(4)) / n_pairs
    best = (-1.0, None)
    for dy in range(-(h // 2), h // 2 + 1):
        for dx in range(-(w // 2), w // 2 + 1):
            if max(abs(dx), abs(dy)) < 1:
                continue
            eq = [lat[y][x] == lat[y + dy][x + dx] for y in range(h + 1) for x in range(w + 1)
                  if 0 <= y + dy <= h and 0 <= x + dx <= w]
            r = (sum(eq) / len(eq) - 1 / colors) / (1 - 1 / colors)
            if r > best[0]:
                best = (r, (dx, dy))
    return ni, same, best, by_dir


def main():
    far = (123456, 654321)
    print("C  tiling                                NI      same    peak (shift)      by direction")
    for c in (2, 3, 4):
        rows = []
        d, _ = deterministic(c, 20, 20)
        rows.append(("deterministic 20 x 20", d, (0, 0)))
        big, _ = deterministic(c, 10 ** 6, 10 ** 6)
        rows.append(("deterministic window of 10^6 x 10^6", big, far))
        for seed in (1, 2):
            rows.append(("random colours, seed %d" % seed, stochastic(c, seed), (0, 0)))
        for name, h, (x0, y0) in rows:
            ni, same, (peak, shift), by_dir = measures(h, x0, y0, 20, 20, c)
            print("%d  %-36s %6.3f  %6.4f  %6.3f %-9s  %s" % (
                c, name, ni, same, peak, shift, " ".join("%.4f" % v for v in by_dir)))
    print("identical neighbour tiles by direction, 200 x 200 window of a 10^6 x 10^6 "
          "deterministic tiling at", far)
    for c in (2, 3, 4):
        big, _ = deterministic(c, 10 ** 6, 10 ** 6)
        _, _, _, by_dir = measures_fast(big, far, 200, c)
        print("C = %d:" % c, " ".join("%.4f" % v for v in by_dir), " random: %.4f" % c ** -4)


def measures_fast(color, origin, n, colors):
    x0, y0 = origin
    lat = [[color(x0 + x, y0 + y) for x in range(n + 1)] for y in range(n + 1)]
    tile = lambda x, y: (lat[y + 1][x], lat[y][x], lat[y][x + 1], lat[y + 1][x + 1])
    by_dir = []
    for dx, dy in ((1, 0), (0, 1), (1, 1), (-1, 1)):
        pairs = [(x, y) for y in range(n - 1) for x in range(1, n - 1)]
        by_dir.append(sum(tile(x, y) == tile(x + dx, y + dy) for x, y in pairs) / len(pairs))
    return None, None, None, by_dir


if __name__ == "__main__":
    main()
