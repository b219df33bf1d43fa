#!/usr/bin/env python3
"""Summarises scripts/calibrate-regression.sh's output directory: per sampler, the regression
test's false-alarm rate (a seed set fails if any case fails) with its 95% Clopper-Pearson
interval, the same per case, and the detection rates of the power variants."""
import math
import pathlib
import sys


def beta_quantile(p, a, b):
    """Quantile of the Beta(a, b) distribution by bisection on the regularised incomplete
    beta function (continued fraction); enough for confidence intervals."""
    def incbeta(x):
        if x <= 0:
            return 0.0
        if x >= 1:
            return 1.0
        if x > (a + 1) / (a + b + 2):
            return 1.0 - incbeta_swapped(1 - x)
        return cf(a, b, x)

    def incbeta_swapped(x):
        return cf(b, a, x)

    def cf(a, b, x):
        front = math.exp(math.lgamma(a + b) - math.lgamma(a) - math.lgamma(b) +
                         a * math.log(x) + b * math.log(1 - x)) / a
        f, c, d = 1.0, 1.0, 0.0
        for i in range(0, 400):
            m = i // 2
            if i == 0:
                num = 1.0
            elif i % 2 == 0:
                num = (m * (b - m) * x) / ((a + 2 * m - 1) * (a + 2 * m))
            else:
                num = -((a + m) * (a + b + m) * x) / ((a + 2 * m) * (a + 2 * m + 1))
            d = 1 + num * d
            d = 1 / (d if abs(d) > 1e-300 else 1e-300)
            c = 1 + num / c
            c = c if abs(c) > 1e-300 else 1e-300
            f *= c * d
            if abs(1 - c * d) < 1e-12:
                break
        return front * (f - 1)

    lo, hi = 0.0, 1.0
    for _ in range(100):
        mid = 0.5 * (lo + hi)
        if incbeta(mid) < p:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def clopper_pearson(k, n, level=0.95):
    a = (1 - level) / 2
    lo = 0.0 if k == 0 else beta_quantile(a, k, n - k + 1)
    hi = 1.0 if k == n else beta_quantile(1 - a, k + 1, n - k)
    return lo, hi


def rate(k, n):
    if n == 0:
        return "-"
    lo, hi = clopper_pearson(k, n)
    return f"{k}/{n} = {100 * k / n:.1f}% [{100 * lo:.1f}, {100 * hi:.1f}]"


def main(folder):
    folder = pathlib.Path(folder)
    print("regression test (RenderRegression.MatchesStoredReferences), 95% Clopper-Pearson intervals")
    print(f"{'sampler':14} {'false alarms (any case)':28} {'+2% light':24} {'+5% light':24} {'regional bias':24}")
    cases_table = []
    pooled = [[0, 0] for _ in range(4)]
    for f in sorted(folder.glob("*.txt")):
        if f.name == "decorrelation.txt":
            continue
        sets = {}
        for line in f.read_text().splitlines():
            w = line.split()
            # A run killed mid-write leaves a cut last line: skip what does not parse.
            if len(w) != 17 or w[0] != "calibrate" or not (w[4].isdigit() and w[10] in "01"):
                continue
            sampler, k, case, variant, fail = w[2], int(w[4]), w[6], w[8], int(w[10])
            sets.setdefault((variant, k), {})[case] = fail
        null = [v for (var, _), v in sets.items() if var == "null"]
        any_fail = sum(1 for v in null if any(v.values()))
        row = [rate(any_fail, len(null))]
        pooled[0][0] += any_fail
        pooled[0][1] += len(null)
        for i, variant in enumerate(("light+2%", "light+5%", "regional-bias")):
            vs = [v for (var, _), v in sets.items() if var == variant]
            # Detected if any case fails (ao is not run for the light variants).
            hits = sum(1 for v in vs if any(v.values()))
            row.append(rate(hits, len(vs)))
            pooled[i + 1][0] += hits
            pooled[i + 1][1] += len(vs)
        print(f"{f.stem:14} {row[0]:28} {row[1]:24} {row[2]:24} {row[3]:24}")
        per_case = {}
        for v in null:
            for case, fail in v.items():
                k, n = per_case.get(case, (0, 0))
                per_case[case] = (k + fail, n + 1)
        cases_table.append((f.stem, per_case))
    p = [rate(*x) for x in pooled]
    print(f"{'all samplers':14} {p[0]:28} {p[1]:24} {p[2]:24} {p[3]:24}")
    print("\nfalse alarms per case")
    for name, per_case in cases_table:
        print(f"{name:14} " + "  ".join(f"{c} {rate(*kn)}" for c, kn in sorted(per_case.items())))
    d = folder / "decorrelation.txt"
    if d.exists():
        print("\nsampler decorrelation test (Samplers/Decorrelation.*): runs whose largest |Z| "
              "reached the threshold printed with it, and 6.14 (the 1e-6 level); halton: its "
              "within-pixel statistics, reported but not asserted")
        per = {}
        for line in d.read_text().splitlines():
            w = line.replace("(", " ").replace(")", " ").split()
            # seed K NAME: S statistics, max |Z| V threshold T
            name, z, t = w[2].rstrip(":"), float(w[7]), float(w[9])
            k, k6, n, zmax = per.get(name, (0, 0, 0, 0.0))
            per[name] = (k + (z >= t), k6 + (z >= 6.14), n + 1, max(zmax, z))
        for name, (k, k6, n, zmax) in sorted(per.items()):
            print(f"{name:14} {rate(k, n):28} at 6.14: {rate(k6, n):28} max |Z| {zmax:.2f}")
        ok = [v for name, v in per.items() if name != "halton"]
        if ok:
            print(f"{'all but halton':14} {rate(sum(v[0] for v in ok), sum(v[2] for v in ok)):28} "
                  f"at 6.14: {rate(sum(v[1] for v in ok), sum(v[2] for v in ok)):28}")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "tests/renderer/calibration")
