#!/usr/bin/env python3
"""Does tessera differ from Mitsuba 3 by more than the two renderers' noise? (scripts/mitsuba-glass.sh)

    .venv-mitsuba/bin/python scripts/mitsuba_compare.py --dir out/mitsuba-glass --spp 512 \
        --low-spp 64 [--title TEXT]

Reads DIR/{tessera,mitsuba}-SPP-{1,2}.exr (two seeds each) and DIR/{tessera,mitsuba}-LOW-3.exr.
With T1, T2 and M1, M2 the two seeds of each side (independent estimates) and T, M their means:

  noise     V_T = MSE(T1, T2) / 2 and V_M = MSE(M1, M2) / 2: the variance of one render
            (per pixel and channel, averaged), which is what MSE against an exact image would be.
  bias^2    mean over pixels of (T - M)^2 - (T1 - T2)^2 / 4 - (M1 - M2)^2 / 4, an unbiased
            estimate of the squared difference of the two renderers' expected images; its
            standard error from the spread over pixels. "Within the noise" means bias^2 is
            within 3 standard errors of 0 (no measurable difference) or, when it is measurable,
            small against the noise of the renders compared.
  cross     MSE of each renderer's LOW-spp render against the other renderer's 2 x SPP-spp
            reference (T or M) and against its own; without bias the two differ only by the
            references' noise (V_T / 2 against V_M / 2), which the table gives as "expected".

Also channel means (with standard errors) and DIR/side-by-side.png: T | M | (T - M) / (T + M)
in red (tessera brighter) and blue (Mitsuba brighter), full scale at 25%.
"""
import argparse
import os
import sys

import numpy as np


def load(path):
    import mitsuba as mi
    return np.array(mi.Bitmap(path), dtype=np.float64)[..., :3]


def mse(a, b):
    return float(np.mean((a - b) ** 2))


def to_png(img, path, gamma=True):
    import mitsuba as mi
    x = np.clip(img, 0.0, None)
    if gamma:
        x = np.where(x <= 0.0031308, 12.92 * x, 1.055 * np.power(x, 1 / 2.4) - 0.055)
    x = (np.clip(x, 0.0, 1.0) * 255.0 + 0.5).astype(np.uint8)
    tmp = path + ".tmp.png"
    mi.Bitmap(x, mi.Bitmap.PixelFormat.RGB).write(tmp)
    os.replace(tmp, path)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--dir", required=True)
    ap.add_argument("--spp", type=int, required=True)
    ap.add_argument("--low-spp", type=int, required=True)
    ap.add_argument("--title", default="")
    ap.add_argument("--variant", action="append", default=[], metavar="NAME=EXR",
                    help="a Mitsuba render of a variant export at SPP spp (one seed): its bias^2 "
                         "against tessera, taking its noise as Mitsuba's V_M")
    a = ap.parse_args()
    import mitsuba as mi
    mi.set_variant("scalar_rgb")
    f = lambda kind, spp, seed: os.path.join(a.dir, f"{kind}-{spp}-{seed}.exr")  # noqa: E731
    try:
        t1, t2 = load(f("tessera", a.spp, 1)), load(f("tessera", a.spp, 2))
        m1, m2 = load(f("mitsuba", a.spp, 1)), load(f("mitsuba", a.spp, 2))
        tl, ml = load(f("tessera", a.low_spp, 3)), load(f("mitsuba", a.low_spp, 3))
    except RuntimeError as e:
        sys.exit(f"mitsuba_compare.py: {e}")
    t, m = 0.5 * (t1 + t2), 0.5 * (m1 + m2)
    vt, vm = mse(t1, t2) / 2, mse(m1, m2) / 2
    per_pixel = ((t - m) ** 2 - (t1 - t2) ** 2 / 4 - (m1 - m2) ** 2 / 4).mean(axis=2)
    n = per_pixel.size
    b2, b2se = float(per_pixel.mean()), float(per_pixel.std(ddof=1) / np.sqrt(n))
    print(f"{a.title}")
    print(f"{t1.shape[1]}x{t1.shape[0]}, {a.spp} spp x 2 seeds per renderer, {a.low_spp} spp once")
    print(f"noise of one {a.spp}-spp render: tessera V_T = {vt:.3g}, Mitsuba V_M = {vm:.3g}")
    print(f"MSE(T1, M1) = {mse(t1, m1):.3g}, MSE(T2, M2) = {mse(t2, m2):.3g}; "
          f"from noise alone: V_T + V_M = {vt + vm:.3g}")
    z = b2 / b2se if b2se > 0 else 0.0
    print(f"bias^2 (tessera vs Mitsuba expected images) = {b2:.3g} +- {b2se:.2g} (z = {z:.1f}); "
          f"against the noise of the {2 * a.spp}-spp means (V_T + V_M) / 2 = {(vt + vm) / 2:.3g}: "
          f"{b2 / max((vt + vm) / 2, 1e-30):.3f}")
    verdict = ("no measurable difference (within 3 standard errors)" if abs(z) < 3 else
               f"measurable, {b2 / max((vt + vm) / 2, 1e-30):.2f} of the {2 * a.spp}-spp references' noise")
    print(f"verdict: {verdict}")
    for name, low, own, other, v_own, v_other in (
            ("tessera", tl, t, m, vt, vm), ("mitsuba", ml, m, t, vm, vt)):
        e_own, e_other = mse(low, own), mse(low, other)
        expected = e_own - v_own / 2 + v_other / 2
        print(f"{name} {a.low_spp} spp: MSE against its own {2 * a.spp}-spp reference {e_own:.4g}, "
              f"against the other's {e_other:.4g} (expected from noise alone {expected:.4g}, "
              f"ratio {e_other / max(expected, 1e-30):.3f})")
    for name, x1, x2 in (("tessera", t1, t2), ("mitsuba", m1, m2)):
        mean = 0.5 * (x1.mean(axis=(0, 1)) + x2.mean(axis=(0, 1)))
        se = np.abs(x1.mean(axis=(0, 1)) - x2.mean(axis=(0, 1))) / 2
        print(f"channel means {name}: " + ", ".join(f"{v:.5f}" for v in mean) +
              "  (half the seed difference: " + ", ".join(f"{v:.1g}" for v in se) + ")")
    rel = (t.mean(axis=(0, 1)) / m.mean(axis=(0, 1)) - 1) * 100
    print("tessera / Mitsuba - 1: " + ", ".join(f"{v:+.2f}%" for v in rel))
    for item in a.variant:
        name, path = item.split("=", 1)
        x = load(path)
        b2x = mse(t, x) - vt / 2 - vm
        per = ((t - x) ** 2).mean(axis=2) - vt / 2 - vm
        se = float(per.std(ddof=1) / np.sqrt(per.size))
        worst = np.sort(per.reshape(-1))[::-1]
        share = float(worst[: per.size // 10].sum() / max(per.sum(), 1e-30))
        print(f"variant {name}: bias^2 against tessera = {b2x:.3g} +- {se:.2g} "
              f"({b2x / max((vt + vm) / 2, 1e-30):.2f} of the {2 * a.spp}-spp references' noise; "
              f"the worst 10% of the pixels hold {100 * share:.0f}% of it); channel means "
              + ", ".join(f"{v:.5f}" for v in x.mean(axis=(0, 1))))
    # The picture: T | M | signed relative difference.
    d = ((t - m).mean(axis=2) / np.maximum((t + m).mean(axis=2), 1e-6)) / 0.25
    diff = np.stack([np.clip(d, 0, 1), np.zeros_like(d), np.clip(-d, 0, 1)], axis=2)
    up = lambda x: np.repeat(np.repeat(x, 2, axis=0), 2, axis=1)  # noqa: E731
    gap = np.ones((2 * t.shape[0], 4, 3))
    to_png(np.hstack([up(t), gap, up(m)]), os.path.join(a.dir, "side-by-side.png"))
    to_png(up(diff), os.path.join(a.dir, "difference.png"), gamma=False)


if __name__ == "__main__":
    main()
