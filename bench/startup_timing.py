#!/usr/bin/env python3
"""Start-up time of two tessera binaries, side by side (bench/startup.sh builds the base).

Every command runs --runs times with each binary, alternating base and new run by run (the
order flips every round), so that both see the same machine load. Per run: CPU time of the
process (user + system, from wait4's rusage) and wall time. Printed: medians in ms, their
ratio, and the shared objects and symbol relocations of the dynamic loader (LD_DEBUG,
two extra runs each).

`render /nonexistent/scene.gltf -o out.exr` is the render command's time to scene load: it
parses its arguments, checks its outputs, sets up film and sampler, and then fails at the
glTF loader (exit 1) -- everything a render does before it touches the scene.
"""
import argparse
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TILESET = os.path.join(REPO, "data", "tilesets", "fpo-c2-complete-nt64.tset")
PACKING = os.path.join(REPO, "data", "packings", "compact_c2.txt")


def commands(tmp):
    """(label, arguments, expected exit status); {out} is a per-binary scratch directory."""
    return [
        ("--help", ["--help"], 0),
        ("samplers list", ["samplers", "list"], 0),
        ("points gen (256 jitter, no image)",
         ["points", "gen", "-m", "jitter", "-n", "256", "-o", "{out}/p.txt", "-q"], 0),
        ("tiling check (packing)", ["tiling", "check", PACKING], 0),
        ("tileset info", ["tileset", "info", TILESET], 0),
        ("render to scene load (sobol)",
         ["render", "/nonexistent/scene.gltf", "-o", "{out}/r.exr"], 1),
        ("render to scene load (fpo-tiled)",
         ["render", "/nonexistent/scene.gltf", "--sampler", "fpo-tiled", "-o", "{out}/r.exr"], 1),
        ("points gen --png (writes an image)",
         ["points", "gen", "-m", "jitter", "-n", "256", "-o", "{out}/p.txt", "--png",
          "{out}/p.png", "-q"], 0),
    ]


def run_once(binary, args, env=None):
    """(cpu seconds, wall seconds, exit status, stderr) of one run."""
    start = time.perf_counter()
    proc = subprocess.Popen(["tessera"] + args, executable=binary, stdout=subprocess.DEVNULL,
                            stderr=subprocess.PIPE, env=env)
    err = proc.stderr.read()
    _, status, usage = os.wait4(proc.pid, 0)
    wall = time.perf_counter() - start
    proc.returncode = os.waitstatus_to_exitcode(status)
    proc.stderr.close()
    return usage.ru_utime + usage.ru_stime, wall, proc.returncode, err.decode(errors="replace")


def loader_figures(binary, args):
    """(shared objects loaded, symbol relocations at start-up) from glibc's LD_DEBUG."""
    _, _, _, err = run_once(binary, args, dict(os.environ, LD_DEBUG="files"))
    objects = sum(1 for line in err.splitlines() if "generating link map" in line) + 1
    _, _, _, err = run_once(binary, args, dict(os.environ, LD_DEBUG="statistics"))
    relocations = next((int(line.split(":")[-1]) for line in err.splitlines()
                        if "number of relocations:" in line), -1)
    return objects, relocations


def cpu_model():
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown CPU"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--base", required=True, help="tessera binary before")
    ap.add_argument("--new", required=True, help="tessera binary after")
    ap.add_argument("--runs", type=int, default=50)
    opt = ap.parse_args()
    binaries = {"base": os.path.abspath(opt.base), "new": os.path.abspath(opt.new)}

    with tempfile.TemporaryDirectory() as tmp:
        outs = {k: os.path.join(tmp, k) for k in binaries}
        for d in outs.values():
            os.makedirs(d)
        cmds = commands(tmp)
        times = {(c[0], k): ([], []) for c in cmds for k in binaries}
        expand = lambda args, k: [a.replace("{out}", outs[k]) for a in args]
        # Check once that both binaries do what is expected (exit status), then time.
        for label, args, want in cmds:
            for k, b in binaries.items():
                _, _, rc, err = run_once(b, expand(args, k))
                if rc != want:
                    sys.exit(f"startup_timing: {k} {label}: exit {rc}, expected {want}: {err.strip()}")
        load_start = os.getloadavg()[0]
        began = time.perf_counter()
        for i in range(opt.runs):
            if i:  # progress line with ETA on stderr
                left = (time.perf_counter() - began) / i * (opt.runs - i)
                print(f"\rstartup timing: round {i + 1}/{opt.runs}, about {left:.0f} s left ",
                      end="", file=sys.stderr, flush=True)
            order = list(binaries) if i % 2 == 0 else list(reversed(list(binaries)))
            for label, args, _ in cmds:
                for k in order:
                    cpu, wall, _, _ = run_once(binaries[k], expand(args, k))
                    times[(label, k)][0].append(cpu)
                    times[(label, k)][1].append(wall)
        print("\r" + " " * 60 + "\r", end="", file=sys.stderr)
        load_end = os.getloadavg()[0]
        loader = {(c[0], k): loader_figures(b, expand(c[1], k))
                  for c in cmds for k, b in binaries.items()}

    print(f"CPU: {cpu_model()}, {os.cpu_count()} logical cores; "
          f"load average {load_start:.1f} at start, {load_end:.1f} at end")
    print(f"base: {opt.base}\nnew:  {opt.new}\n"
          f"medians of {opt.runs} runs each, interleaved; CPU = user + system time\n")
    head = (f"{'command':36} {'CPU base':>9} {'CPU new':>8} {'ratio':>6}  "
            f"{'wall base':>9} {'wall new':>8}  {'objects':>10}  {'relocations':>16}")
    print(head)
    print("-" * len(head))
    for label, _, _ in cmds:
        cb, wb = (statistics.median(v) * 1e3 for v in times[(label, "base")])
        cn, wn = (statistics.median(v) * 1e3 for v in times[(label, "new")])
        (ob, rb), (on, rn) = loader[(label, "base")], loader[(label, "new")]
        print(f"{label:36} {cb:7.1f}ms {cn:6.1f}ms {cb / max(cn, 1e-3):5.1f}x  "
              f"{wb:7.1f}ms {wn:6.1f}ms  {ob:4d} -> {on:3d}  {rb:7d} -> {rn:6d}")
    print("\nobjects: shared objects loaded (LD_DEBUG=files); relocations: symbol relocations "
          "the dynamic loader did at start-up (LD_DEBUG=statistics)")


if __name__ == "__main__":
    main()
