#!/usr/bin/env python3
"""Per-pixel variance and bias of tessera and Mitsuba 3 at equal settings (issue 13).

    .venv-mitsuba/bin/python scripts/mitsuba_variance.py
        [--scene scenes/cornell-box/cornell_box.gltf] [--res 64x64] [--spp 16] [--seeds 16] [--max-depth 5] [--rr-depth 5]
        [--filter gaussian|gaussian:radius=2,sigma=0.5|box] [--sampler independent] [--back bsdf|null]
        [--tessera-arg=--light-sampler=bvh ...] [--mitsuba-xml-sub OLD=NEW ...]
        [-o out/mitsuba-variance/NAME]

Renders the scene SEEDS times with each renderer (tessera: `tessera render --seed k`, Mitsuba:
`mi.render(scene, seed=k)` on the export of scripts/mitsuba_export.py, llvm_ad_rgb) and reports,
per pixel and channel, the variance over the seeds of one SPP-spp render (the unbiased sample
variance; its mean over the image is what the MSE against an exact reference would be), and the
ratio of the two renderers' variances: its mean over the image (which large outliers dominate)
and its median over pixels (which they do not), so that a uniform difference of the per-sample
estimator and a few fireflies can be told apart. Bias: the mean over seeds of each side, their
difference per channel (with its standard error) and the fraction of pixels whose difference is
beyond 4 standard errors. Writes OUT/report.txt and OUT/maps.png (mean images, the two variance
maps on one log scale, and log2 of their ratio: red where tessera is noisier, blue where Mitsuba
is).
"""
import argparse
import os
import re
import subprocess
import sys
import time

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
import mitsuba_export  # noqa: E402 (standard library and numpy only; its FILTERS name --filter's choices)


def load(mi, path):
    return np.array(mi.Bitmap(path), dtype=np.float64)[..., :3]


def to_png(mi, img, path):
    x = (np.clip(img, 0.0, 1.0) * 255.0 + 0.5).astype(np.uint8)
    mi.Bitmap(x, mi.Bitmap.PixelFormat.RGB).write(path)


def srgb(x):
    x = np.clip(x, 0.0, None)
    return np.where(x <= 0.0031308, 12.92 * x, 1.055 * np.power(x, 1 / 2.4) - 0.055)


def student_tail(t, df):
    """P(|T| > t) for Student's t with df degrees of freedom (numerical integration)."""
    from math import exp, lgamma, log, pi
    x = np.linspace(t, t + 400.0, 400001)
    c = exp(lgamma((df + 1) / 2) - lgamma(df / 2) - 0.5 * log(df * pi))
    pdf = c * (1 + x * x / df) ** (-(df + 1) / 2)
    return float(2.0 * np.sum((pdf[1:] + pdf[:-1]) * 0.5 * (x[1] - x[0])))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--scene", default="scenes/cornell-box/cornell_box.gltf")
    ap.add_argument("--res", default="64x64")
    ap.add_argument("--spp", type=int, default=16)
    ap.add_argument("--seeds", type=int, default=16)
    ap.add_argument("--max-depth", type=int, default=5)
    ap.add_argument("--rr-depth", type=int, default=5)
    ap.add_argument("--filter", default="gaussian", choices=sorted(mitsuba_export.FILTERS),
                    help="tessera's --filter (the second: Mitsuba's Gaussian exactly)")
    ap.add_argument("--sampler", default="independent",
                    choices=["independent", "sobol", "stratified"],
                    help="tessera's --sampler (Mitsuba: its counterpart, mitsuba_export.py)")
    ap.add_argument("--back", default="bsdf", choices=["bsdf", "null"],
                    help="mitsuba_export.py --back: the back copy of a two-sided emitter")
    ap.add_argument("--tessera-arg", action="append", default=[],
                    help="extra argument for tessera render (repeatable; use --tessera-arg=--x)")
    ap.add_argument("--mitsuba-xml-sub", action="append", default=[], metavar="REGEX=TEXT",
                    help="a substitution applied to the exported XML before loading")
    ap.add_argument("--skip-mitsuba", action="store_true",
                    help="reuse OUT's Mitsuba renders (when only tessera's side changed)")
    ap.add_argument("--tool", default=os.environ.get("TESSERA_TOOL", "build/tools/tessera"))
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("-o", "--out", default="out/mitsuba-variance/default")
    a = ap.parse_args()
    os.chdir(ROOT)
    try:
        w, h = (int(v) for v in a.res.lower().split("x"))
    except ValueError:
        sys.exit(f"mitsuba_variance.py: --res {a.res}: expected WIDTHxHEIGHT")
    if a.seeds < 2 or a.spp < 1:
        sys.exit("mitsuba_variance.py: --seeds must be >= 2 and --spp >= 1")
    if not os.access(a.tool, os.X_OK):
        sys.exit(f"mitsuba_variance.py: {a.tool}: not built")
    os.makedirs(a.out, exist_ok=True)

    import mitsuba as mi
    import drjit as dr
    mi.set_variant("llvm_ad_rgb")
    dr.set_thread_count(a.threads)

    # --- Mitsuba
    xml_path = os.path.join(a.out, "scene.xml")
    try:
        mitsuba_export.export_scene(a.scene, w, h, a.spp, a.max_depth, xml_path, a.sampler,
                                    a.rr_depth, filter_name=a.filter, back_bsdf_mode=a.back)
    except (OSError, ValueError, mitsuba_export.ExportError) as e:
        sys.exit(f"mitsuba_variance.py: --scene {a.scene}: {e}")
    xml = open(xml_path).read()
    for sub in a.mitsuba_xml_sub:
        pattern, _, text = sub.partition("=")
        new = re.sub(pattern, text, xml)
        if new == xml:
            sys.exit(f"mitsuba_variance.py: --mitsuba-xml-sub {sub}: no match in the export")
        xml = new
    with open(xml_path, "w") as f:
        f.write(xml)
    mpaths = [os.path.join(a.out, f"mitsuba-{k}.exr") for k in range(a.seeds)]
    if not a.skip_mitsuba or not all(os.path.exists(p) for p in mpaths):
        import mitsuba_gltf
        mitsuba_gltf.register()
        scene = mi.load_file(xml_path)
        t0 = time.perf_counter()
        for k, p in enumerate(mpaths):
            img = mi.render(scene, seed=k)
            mi.util.write_bitmap(p, img[..., :3] if img.shape[-1] > 3 else img, write_async=False)
        print(f"mitsuba: {a.seeds} renders in {time.perf_counter() - t0:.1f} s", file=sys.stderr)

    # --- tessera
    tpaths = [os.path.join(a.out, f"tessera-{k}.exr") for k in range(a.seeds)]
    cmd = [a.tool, "render", a.scene, "--res", a.res, "--spp", str(a.spp), "--max-depth",
           str(a.max_depth), "--rr-depth", str(a.rr_depth), "--sampler", a.sampler, "--filter",
           a.filter, "--threads", str(a.threads)] + a.tessera_arg
    t0 = time.perf_counter()
    for k, p in enumerate(tpaths):
        r = subprocess.run(cmd + ["--seed", str(k), "-o", p], capture_output=True, text=True)
        if r.returncode != 0:
            sys.exit(f"mitsuba_variance.py: tessera failed: {r.stderr.strip()}")
    print(f"tessera: {a.seeds} renders in {time.perf_counter() - t0:.1f} s", file=sys.stderr)

    mi.set_variant("scalar_rgb")
    T = np.stack([load(mi, p) for p in tpaths])
    M = np.stack([load(mi, p) for p in mpaths])
    n = a.seeds
    tm, mm = T.mean(axis=0), M.mean(axis=0)
    tv, mv = T.var(axis=0, ddof=1), M.var(axis=0, ddof=1)  # one render's variance per pixel
    lines = []
    say = lines.append
    say(f"scene {a.scene}, {a.res}, {a.spp} spp, {n} seeds per renderer, --max-depth "
        f"{a.max_depth} (Mitsuba max_depth {a.max_depth + 1}), rr depth {a.rr_depth}, filter "
        f"{a.filter}, sampler {a.sampler}, Mitsuba's back copy of two-sided emitters: {a.back}")
    if a.tessera_arg:
        say(f"tessera extra: {' '.join(a.tessera_arg)}")
    if a.mitsuba_xml_sub:
        say(f"mitsuba xml substitutions: {' ; '.join(a.mitsuba_xml_sub)}")
    vt, vm = float(tv.mean()), float(mv.mean())
    # Standard error of the image-mean variance, from the spread of per-seed squared deviations.
    se = lambda X, m: float(((X - m) ** 2).mean(axis=(1, 2, 3)).std(ddof=1) / np.sqrt(n))  # noqa
    say(f"variance of one render, mean over pixels and channels: tessera {vt:.4g} "
        f"(+- {se(T, tm) * n / (n - 1):.2g}), Mitsuba {vm:.4g} (+- {se(M, mm) * n / (n - 1):.2g}); "
        f"ratio tessera/Mitsuba {vt / vm:.3f}")
    lt, lm = tv.mean(axis=2), mv.mean(axis=2)
    ok = (lt > 0) & (lm > 0)
    ratio = np.where(ok, lt / np.where(lm > 0, lm, 1), np.nan)
    say(f"per-pixel ratio tessera/Mitsuba (channel-mean variances, {int(ok.sum())} pixels): "
        f"median {np.nanmedian(ratio):.3f}, quartiles {np.nanpercentile(ratio, 25):.3f} / "
        f"{np.nanpercentile(ratio, 75):.3f}")
    for q in (50, 90, 99):
        ct, cm = np.percentile(lt, q), np.percentile(lm, q)
        say(f"  {q}th percentile of the per-pixel variance: tessera {ct:.4g}, Mitsuba {cm:.4g}, "
            f"ratio {ct / cm:.3f}")
    # Without the 1% of pixels with the largest variance on either side.
    keep = (lt <= np.percentile(lt, 99)) & (lm <= np.percentile(lm, 99))
    say(f"  mean variance without the top 1% pixels of either side: ratio "
        f"{lt[keep].mean() / lm[keep].mean():.3f}")
    d = tm - mm
    dse = np.sqrt(tv / n + mv / n)
    say("channel means (over seeds and pixels): tessera " +
        " / ".join(f"{v:.5f}" for v in tm.mean(axis=(0, 1))) + ", Mitsuba " +
        " / ".join(f"{v:.5f}" for v in mm.mean(axis=(0, 1))))
    cse = np.sqrt((tv / n + mv / n).sum(axis=(0, 1))) / (w * h)
    say("mean difference tessera - Mitsuba per channel: " +
        " / ".join(f"{v:+.5f} +- {s:.5f}" for v, s in zip(d.mean(axis=(0, 1)), cse)) +
        "  (relative: " + " / ".join(f"{100 * v:+.2f}%" for v in
                                      d.mean(axis=(0, 1)) / mm.mean(axis=(0, 1))) + ")")
    z = np.abs(d) / np.where(dse > 0, dse, np.inf)
    say(f"pixels x channels whose difference exceeds 4 standard errors: "
        f"{int((z > 4).sum())} of {z.size} (expected by chance, Student t with {2 * n - 2} "
        f"degrees of freedom: {z.size * student_tail(4.0, 2 * n - 2):.1f})")
    report = "\n".join(lines)
    print(report)
    with open(os.path.join(a.out, "report.txt"), "w") as f:
        f.write(report + "\n")

    # maps: tessera mean | Mitsuba mean | log variance tessera | Mitsuba | log2 ratio
    lo = np.log10(max(min(lt[lt > 0].min(initial=1), lm[lm > 0].min(initial=1)), 1e-12))
    hi = np.log10(max(lt.max(), lm.max(), 1e-12))
    lv = lambda v: np.repeat(((np.log10(np.maximum(v, 1e-12)) - lo) /  # noqa: E731
                              max(hi - lo, 1e-9))[..., None], 3, axis=2)
    r = np.nan_to_num(np.log2(np.where(ok, ratio, 1.0)) / 2.0)  # full scale at 4x
    rmap = np.stack([np.clip(r, 0, 1), np.zeros_like(r), np.clip(-r, 0, 1)], axis=2)
    row = np.concatenate([srgb(tm), srgb(mm), lv(lt), lv(lm), rmap], axis=1)
    to_png(mi, np.kron(row, np.ones((3, 3, 1))), os.path.join(a.out, "maps.png"))


if __name__ == "__main__":
    main()
