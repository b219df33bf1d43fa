#!/usr/bin/env python3
"""Renders a scene exported by scripts/mitsuba_export.py with Mitsuba 3 (in .venv-mitsuba).

    .venv-mitsuba/bin/python scripts/mitsuba_render.py scene.xml --spp 1024 --seed 0 \
        [--passes 4] [--variant llvm_ad_rgb] [--threads 2] -o out.exr

Registers the glTF plugins of scripts/mitsuba_gltf.py first. --passes P renders P images of
spp/P samples (seeds seed*P .. seed*P+P-1) and averages them, which keeps Dr.Jit's wavefront
memory bounded at high spp; the result is still an independent estimate per seed. Writes the
RGB image through a temporary file and a rename. Progress (pass i of P, elapsed, ETA) on
stderr.
"""
import argparse
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("scene")
    ap.add_argument("--spp", type=int, required=True)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--passes", type=int, default=1)
    ap.add_argument("--variant", default="llvm_ad_rgb")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("-o", "--output", required=True)
    a = ap.parse_args()
    if a.spp <= 0 or a.passes <= 0 or a.spp % a.passes:
        sys.exit("mitsuba_render.py: --spp must be a positive multiple of --passes")
    import drjit as dr
    import mitsuba as mi
    mi.set_variant(a.variant)
    dr.set_thread_count(a.threads)
    import mitsuba_gltf
    mitsuba_gltf.register()
    scene = mi.load_file(a.scene)
    total, start = None, time.time()
    for i in range(a.passes):
        img = mi.render(scene, seed=a.seed * a.passes + i, spp=a.spp // a.passes)
        img = mi.TensorXf(img)
        total = img if total is None else total + img
        dr.eval(total)
        el = time.time() - start
        eta = el / (i + 1) * (a.passes - i - 1)
        print(f"\rmitsuba_render.py: pass {i + 1}/{a.passes}, {el:.0f} s, ETA {eta:.0f} s",
              end="", file=sys.stderr, flush=True)
    print(file=sys.stderr)
    img = total / a.passes
    if img.shape[-1] > 3:
        img = img[..., :3]
    tmp = a.output + ".tmp.exr"
    mi.Bitmap(img).write(tmp)
    os.replace(tmp, a.output)


if __name__ == "__main__":
    main()
