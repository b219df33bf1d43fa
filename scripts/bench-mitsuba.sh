#!/usr/bin/env bash
# Side-by-side render benchmark: tessera vs Mitsuba 3 on the same glTF scene, same resolution,
# spp, path depth and threads. A benchmark, not a test (and not part of the main job).
#
#   bash scripts/bench-mitsuba.sh [--scene scenes/cornell-box/cornell_box.gltf] [--res 256x256]
#        [--spp 64] [--max-depth 5] [--rr-depth 5] [--threads 2] [--runs 5] [--variant llvm_ad_rgb]
#        [--sampler independent|sobol|stratified] [--isa native|avx2] [--mse] [--ref-spp 4096]
#
# Set-up (first run only): a virtual environment .venv-mitsuba/ in the repository (git-ignored)
# with the Mitsuba 3 wheel (MITSUBA_SPEC, default mitsuba==3.9.1), and Debian's libllvm19 for
# Dr.Jit's LLVM back end (installed with apt-get when missing; LLVM 15 crashes). The scene is
# exported by scripts/mitsuba_export.py (see there for what is matched and how). Both renderers
# use the same Russian roulette (--rr-depth: Mitsuba's rr_depth, same survival rule; above
# --max-depth: off on both sides) and the same kind of sampler: independent (the default) on
# both sides, or tessera's sobol against Mitsuba's ldsampler, stratified against stratified.
# The table starts with the CPU model and its widest vector extension (AVX-512 lets Mitsuba
# run 16-wide packets, AVX2 8-wide): figures measured on different CPUs are not comparable.
# --isa avx2 emulates an AVX2 machine on an AVX-512 one, for both renderers alike: Embree's
# isa=avx2 (tessera's and Mitsuba's bundled copy, through scripts/bench/embree_config_shim.c,
# an LD_PRELOAD wrapper of rtcNewDevice) and Dr.Jit's LLVM back end set to 8-wide x86-64-v3
# code without AVX-512 (jit_llvm_set_target). Same cores, caches and clock: an estimate of the
# instruction-set effect, not a measurement on another CPU.
#
# --mse: the error too, so that the two can be compared at equal error. Each renderer's image of
# every timed run (run i: seed i on both sides) is measured by `tessera mse` against that
# renderer's own reference (independent sampler, --ref-spp, made once and kept in the output
# folder; Mitsuba's in passes of 256 spp), and the table gains the mean MSE +- its standard
# error and the CPU ratio at equal error, (MSE_M CPU_M) / (MSE_T CPU_T): with error falling as
# 1/spp, the CPU time each renderer needs for the same MSE. Own references, because the two
# exported scenes need not agree to the last bit.
#
# Both renderers use the same pixel filter: Mitsuba's default Gaussian (stddev 0.5, cut at 2
# pixels), which tessera spells --filter gaussian:radius=2,sigma=0.5 (its own default is cut at
# 1.5 pixels, which averages 5% fewer samples per pixel).
#
# Timing: tessera prints the time of its sample loop (scene loading and BVH build excluded)
# and the process CPU during it; Mitsuba is timed around mi.render() + evaluation on a loaded
# scene. Two CPU ratios: against tessera's whole process (start-up, scene, BVH, image writing
# included: the conservative one) and render only on both sides (tessera's sample loop). The runs are interleaved
# (tessera's i-th, then Mitsuba's i-th), so both see the same drift of a shared machine.
# Mitsuba's first render in a process includes JIT compilation of the kernels: it is reported
# apart (cold) and the median is taken over the warm runs that follow. Medians of --runs runs
# each; the machine is shared, so compare ratios measured side by side, not absolute numbers
# across days.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"

SCENE=scenes/cornell-box/cornell_box.gltf
RES=256x256
SPP=64
DEPTH=5
RR_DEPTH=5
THREADS=2
RUNS=5
VARIANT=llvm_ad_rgb
SAMPLER=independent
ISA=native
MSE=0
REF_SPP=4096
TOOL="${TESSERA_TOOL:-build/tools/tessera}"
VENV="${MITSUBA_VENV:-$ROOT/.venv-mitsuba}"
MITSUBA_SPEC="${MITSUBA_SPEC:-mitsuba==3.9.1}"
OUT="${BENCH_OUT:-out/bench}"

usage() { sed -n '2,/^set -euo/p' "$0" | grep '^#' | sed 's/^# \{0,1\}//'; exit "${1:-0}"; }
# The value of option $1 (exits with one line when it has none; set -e carries the exit out).
arg() { [[ $# -ge 2 ]] || { echo "bench-mitsuba.sh: $1 needs a value" >&2; exit 2; }; printf '%s' "$2"; }
while [[ $# -gt 0 ]]; do
  case "$1" in
    --scene) SCENE="$(arg "$@")"; shift 2 ;;
    --res) RES="$(arg "$@")"; shift 2 ;;
    --spp) SPP="$(arg "$@")"; shift 2 ;;
    --max-depth) DEPTH="$(arg "$@")"; shift 2 ;;
    --rr-depth) RR_DEPTH="$(arg "$@")"; shift 2 ;;
    --threads) THREADS="$(arg "$@")"; shift 2 ;;
    --runs) RUNS="$(arg "$@")"; shift 2 ;;
    --variant) VARIANT="$(arg "$@")"; shift 2 ;;
    --sampler) SAMPLER="$(arg "$@")"; shift 2 ;;
    --isa) ISA="$(arg "$@")"; shift 2 ;;
    --mse) MSE=1; shift ;;
    --ref-spp) REF_SPP="$(arg "$@")"; shift 2 ;;
    -h|--help) usage 0 ;;
    *) echo "bench-mitsuba.sh: unknown option '$1'" >&2; usage 2 >&2 ;;
  esac
done
[[ -f "$SCENE" ]] || { echo "bench-mitsuba.sh: --scene $SCENE: no such file" >&2; exit 1; }
[[ -x "$TOOL" ]] || { echo "bench-mitsuba.sh: $TOOL not built (bash scripts/build.sh)" >&2; exit 1; }
[[ "$SAMPLER" =~ ^(independent|sobol|stratified)$ ]] ||
  { echo "bench-mitsuba.sh: --sampler $SAMPLER: one of independent, sobol, stratified" >&2; exit 1; }
[[ "$ISA" =~ ^(native|avx2)$ ]] || { echo "bench-mitsuba.sh: --isa $ISA: one of native, avx2" >&2; exit 1; }
[[ "$REF_SPP" =~ ^[1-9][0-9]*$ ]] && (( REF_SPP <= 256 || REF_SPP % 256 == 0 )) ||
  { echo "bench-mitsuba.sh: --ref-spp $REF_SPP: must be 1-256 or a multiple of 256" >&2; exit 1; }
PASS_SPP=$(( REF_SPP < 256 ? REF_SPP : 256 ))  # Mitsuba's reference: passes of PASS_SPP
[[ "$RUNS" =~ ^[1-9][0-9]*$ ]] || { echo "bench-mitsuba.sh: --runs $RUNS: must be >= 1" >&2; exit 1; }

# --- set-up: libLLVM 19 and the virtual environment -------------------------------------------
find_llvm() { ls /usr/lib/*-linux-gnu/libLLVM-19.so* /usr/lib/*-linux-gnu/libLLVM.so.19* 2>/dev/null | head -1; }
if [[ "$VARIANT" == llvm_* ]]; then
  LLVM="$(find_llvm || true)"
  if [[ -z "$LLVM" ]]; then
    echo "bench-mitsuba.sh: installing libllvm19 (Dr.Jit's LLVM back end)" >&2
    if [[ $(id -u) -eq 0 ]]; then apt-get install -y -q libllvm19 >&2
    else sudo apt-get install -y -q libllvm19 >&2; fi
    LLVM="$(find_llvm)"
  fi
  export DRJIT_LIBLLVM_PATH="$LLVM"
fi
if [[ ! -x "$VENV/bin/python" ]]; then
  echo "bench-mitsuba.sh: creating $VENV with $MITSUBA_SPEC" >&2
  python3 -m venv "$VENV"
  "$VENV/bin/pip" install -q "$MITSUBA_SPEC" numpy >&2
fi
PY="$VENV/bin/python"

name="$(basename "${SCENE%.*}")"
FILTER="gaussian:radius=2,sigma=0.5"  # = Mitsuba's gaussian rfilter (mitsuba_export.py)
mkdir -p "$OUT/mitsuba"
"$PY" scripts/mitsuba_export.py "$SCENE" --res "$RES" --spp "$SPP" --max-depth "$DEPTH" \
  --rr-depth "$RR_DEPTH" --sampler "$SAMPLER" --filter "$FILTER" -o "$OUT/mitsuba/$name.xml" >&2

# --- references for --mse (made once per scene and settings, with the native instruction set;
# the scene file's checksum and the filter in the name: an edited scene gets new references)
REF_TAG="$name-$(cksum <"$SCENE" | cut -d' ' -f1)-$RES-d$DEPTH-rr$RR_DEPTH-$REF_SPP-${FILTER//[:=,]/-}"
T_REF="$OUT/ref/tessera-$REF_TAG.exr"
M_REF="$OUT/ref/mitsuba-$REF_TAG.exr"
if [[ "$MSE" == 1 ]]; then
  mkdir -p "$OUT/ref"
  if [[ ! -f "$T_REF" ]]; then
    echo "bench-mitsuba.sh: tessera reference, $REF_SPP spp -> $T_REF" >&2
    "$TOOL" render "$SCENE" --res "$RES" --spp "$REF_SPP" --max-depth "$DEPTH" --rr-depth "$RR_DEPTH" \
      --threads "$THREADS" --sampler independent --filter "$FILTER" --seed 424242 -o "$T_REF" >&2
  fi
  if [[ ! -f "$M_REF" ]]; then
    echo "bench-mitsuba.sh: Mitsuba reference, $REF_SPP spp -> $M_REF" >&2
    "$PY" scripts/mitsuba_export.py "$SCENE" --res "$RES" --spp "$PASS_SPP" --max-depth "$DEPTH" \
      --rr-depth "$RR_DEPTH" --sampler independent --filter "$FILTER" -o "$OUT/ref/mitsuba-ref.xml" >&2
    "$PY" - "$OUT/ref/mitsuba-ref.xml" "$((REF_SPP / PASS_SPP))" "$THREADS" "$M_REF" <<'EOF' >&2
import sys, time
import mitsuba as mi
import drjit as dr
xml, passes, threads, out = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), sys.argv[4]
mi.set_variant("llvm_ad_rgb")
dr.set_thread_count(threads)
sys.path.insert(0, "scripts")
import mitsuba_gltf
mitsuba_gltf.register()
scene = mi.load_file(xml)
t0, acc = time.perf_counter(), None
for k in range(passes):  # all of a pass's paths are in memory at once
    img = mi.render(scene, seed=424242 + k)
    acc = img if acc is None else acc + img
    dr.eval(acc)
    done = time.perf_counter() - t0
    print(f"\r  Mitsuba reference: pass {k + 1}/{passes}, ETA {done / (k + 1) * (passes - k - 1):.0f} s",
          end="", file=sys.stderr, flush=True)
print(file=sys.stderr)
mi.util.write_bitmap(out, acc / passes, write_async=False)
EOF
  fi
fi

if [[ "$ISA" == avx2 ]]; then
  grep -qw avx2 /proc/cpuinfo || { echo "bench-mitsuba.sh: --isa avx2: this CPU has no AVX2" >&2; exit 1; }
  SHIM="$(cd "$OUT" && pwd)/embree_config_shim.so"
  cc -shared -fPIC -O2 -o "$SHIM" scripts/bench/embree_config_shim.c -ldl
  export LD_PRELOAD="$SHIM" EMBREE_SHIM_CONFIG="isa=avx2"
fi

# --- both, interleaved ---------------------------------------------------------------------------
# One Python process loads the Mitsuba scene once; then run i is tessera's i-th render (a child
# process) followed by Mitsuba's i-th warm render, so that the load of the shared machine drifts
# over both alike. Mitsuba's cold render (JIT compilation) comes first and is reported apart.
# Run i: seed i on both sides, images $OUT/tessera-NAME-i.exr and $OUT/mitsuba-NAME-i.exr.
T_ARGS=("$TOOL" render "$SCENE" --res "$RES" --spp "$SPP" --max-depth "$DEPTH" --rr-depth "$RR_DEPTH"
        --threads "$THREADS" --sampler "$SAMPLER" --filter "$FILTER")
echo "tessera: ${T_ARGS[*]}" >&2
echo "mitsuba: $VARIANT, $OUT/mitsuba/$name.xml, $THREADS threads (1 cold + $RUNS warm runs, interleaved with tessera's)" >&2
R_OUT="$("$PY" - "$OUT/mitsuba/$name.xml" "$VARIANT" "$THREADS" "$RUNS" "$OUT/%s-$name-%d.exr" "$ISA" "${T_ARGS[@]}" <<'EOF'
import ctypes, re, resource, subprocess, sys, time
import mitsuba as mi
import drjit as dr
xml, variant, threads, runs, out = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4]), sys.argv[5]
isa, tessera = sys.argv[6], sys.argv[7:]
mi.set_variant(variant)
dr.set_thread_count(threads)
if isa == "avx2" and variant.startswith("llvm_"):
    # Dr.Jit's C++ API (not exposed to Python): 8-wide kernels without AVX-512, before any
    # kernel is compiled (the kernel cache is keyed by the target).
    core = ctypes.CDLL(dr.__path__[0] + "/libdrjit-core.so")
    features = core["_Z24jit_llvm_target_featuresv"]
    features.restype = ctypes.c_char_p
    host = features().decode().split(",")
    wide = ("avx512", "amx", "avx10", "evex512")
    kept = ",".join("-" + f[1:] if f[1:].startswith(wide) else f for f in host)
    core["_Z19jit_llvm_set_targetPKcS0_j"](b"x86-64-v3", kept.encode(), ctypes.c_uint32(8))
    width = core["_Z21jit_llvm_vector_widthv"]
    width.restype = ctypes.c_uint32
    print(f"  mitsuba: LLVM target x86-64-v3, {width()}-wide, no AVX-512", file=sys.stderr)
sys.path.insert(0, "scripts")
import mitsuba_gltf  # the glTF plugins the export may use (thin-walled glass)
mitsuba_gltf.register()
scene = mi.load_file(xml)
def mitsuba_run(i):
    t0, c0 = time.perf_counter(), time.process_time()
    img = mi.render(scene, seed=i)
    dr.eval(img)
    dr.sync_thread()
    return img, time.perf_counter() - t0, time.process_time() - c0  # CPU: all threads
def tessera_run(i):
    r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    p = subprocess.run(tessera + ["--seed", str(i), "-o", out % ("tessera", i)],
                       capture_output=True, text=True)
    r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    if p.returncode != 0:
        sys.exit(f"bench-mitsuba.sh: tessera failed: {p.stderr.strip()}")
    # "<file>: WxH, N spp, sampler, integrator: T s, S M samples/s, R M rays/s (...),
    #  sample-loop CPU C s"
    m = re.findall(r": ([0-9.]+) s, ([0-9.]+) M samples/s, ([0-9.]+) M rays/s.*"
                   r"sample-loop CPU ([0-9.]+) s", p.stdout + p.stderr)
    if not m:
        sys.exit(f"bench-mitsuba.sh: unexpected tessera output: {p.stdout + p.stderr}")
    cpu = (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)
    t, sps, rps, loop = (float(v) for v in m[-1])
    return [t, sps, rps, cpu, loop]
img, wall, cpu = mitsuba_run(0)
print(f"  mitsuba cold: {wall:.3f} s, CPU {cpu:.3f} s", file=sys.stderr)
mcold, T, M = wall, [], []
for i in range(1, runs + 1):
    T.append(tessera_run(i))
    img, wall, cpu = mitsuba_run(i)
    M.append((wall, cpu))
    mi.util.write_bitmap(out % ("mitsuba", i), img, write_async=False)  # after the timing
    print(f"  run {i}: tessera {T[-1][0]:.3f} s ({T[-1][1]:.3f} M samples/s, {T[-1][2]:.2f} M "
          f"rays/s, process CPU {T[-1][3]:.3f} s, sample loop {T[-1][4]:.3f} s) | mitsuba "
          f"{wall:.3f} s, CPU {cpu:.3f} s", file=sys.stderr)
def med(v):
    v = sorted(v)
    return v[len(v) // 2] if len(v) % 2 else 0.5 * (v[len(v) // 2 - 1] + v[len(v) // 2])
ratios = [m[1] / t[3] for t, m in zip(T, M)]  # CPU, per interleaved pair
loops = [m[1] / t[4] for t, m in zip(T, M)]   # render only on both sides
print(" ".join(f"{med([t[k] for t in T]):.4f}" for k in range(4)), mi.__version__,
      f"{mcold:.4f} {med([m[0] for m in M]):.4f} {med([m[1] for m in M]):.4f}",
      f"{min(ratios):.3f} {max(ratios):.3f}", f"{med([t[4] for t in T]):.4f}",
      f"{min(loops):.3f} {max(loops):.3f}")
EOF
)"
read -r T_MED T_SPS T_RPS T_CPU M_VERSION M_COLD M_MED M_CPU R_MIN R_MAX T_LOOP L_MIN L_MAX <<<"$R_OUT"

# --- report -----------------------------------------------------------------------------------
CPU_MODEL="$(grep -m1 '^model name' /proc/cpuinfo | sed 's/.*: //' || true)"
CPU_FLAGS="$(grep -m1 '^flags' /proc/cpuinfo || true)"
VECTOR=SSE2
for f in sse4_2:SSE4.2 avx:AVX avx2:AVX2 avx512f:AVX-512; do
  if [[ " $CPU_FLAGS " == *" ${f%%:*} "* ]]; then VECTOR="${f#*:}"; fi
done
read -r W H <<<"${RES/x/ }"
SAMPLES=$((W * H * SPP))
"$PY" - "$OUT/tessera-$name-1.exr" "$OUT/mitsuba-$name-1.exr" <<'EOF' >&2 || true
import sys
import mitsuba as mi
mi.set_variant("scalar_rgb")
import numpy as np
for path in sys.argv[1:]:
    img = np.array(mi.Bitmap(path))[..., :3]
    print(f"  image mean {img.mean(axis=(0, 1)).round(4)}  {path}")
EOF
awk -v scene="$SCENE" -v res="$RES" -v spp="$SPP" -v depth="$DEPTH" -v threads="$THREADS" \
    -v runs="$RUNS" -v tmed="$T_MED" -v tsps="$T_SPS" -v trps="$T_RPS" -v mmed="$M_MED" \
    -v mcold="$M_COLD" -v samples="$SAMPLES" -v variant="$VARIANT" -v mver="$M_VERSION" \
    -v tcpu="$T_CPU" -v mcpu="$M_CPU" -v sampler="$SAMPLER" -v rrdepth="$RR_DEPTH" \
    -v rmin="$R_MIN" -v rmax="$R_MAX" -v tloop="$T_LOOP" -v lmin="$L_MIN" -v lmax="$L_MAX" \
    -v cpu="${CPU_MODEL:-unknown}" -v vector="$VECTOR" -v isa="$ISA" -v cores="$(nproc)" 'BEGIN {
  printf "CPU %s (%s cores visible), widest vector extension %s\n", cpu, cores, vector
  if (isa == "avx2") printf "both renderers restricted to AVX2 (--isa avx2: Embree isa=avx2, Dr.Jit 8-wide x86-64-v3)\n"
  printf "scene %s, %s, %d spp, max depth %d, rr depth %d, %d threads, sampler %s, median of %d runs\n", scene, res, spp, depth, rrdepth, threads, sampler, runs
  printf "  tessera            %8.3f s  %6.3f M samples/s  %6.2f M rays/s  CPU %.3f s (whole process; sample loop %.3f s)\n", tmed, tsps, trps, tcpu, tloop
  printf "  mitsuba %-11s%8.3f s  %6.3f M samples/s  CPU %.3f s (render only; cold, with JIT: %.3f s; mitsuba %s)\n", variant, mmed, samples / mmed / 1e6, mcpu, mcold, mver
  printf "  ratio mitsuba/tessera: wall time %.2f, CPU time %.2f (above 1: tessera is faster; CPU ratio of the interleaved pairs %.2f-%.2f)\n", mmed / tmed, mcpu / tcpu, rmin, rmax
  printf "  ratio mitsuba/tessera, render only on both sides (tessera'"'"'s sample-loop CPU): %.2f (pairs %.2f-%.2f)\n", mcpu / tloop, lmin, lmax
}'

# --- error at equal spp, and the CPU ratio at equal error (--mse) ---------------------------------
if [[ "$MSE" == 1 ]]; then
  mses() {  # renderer reference: the MSE of each run's image, one a line
    for i in $(seq 1 "$RUNS"); do "$TOOL" mse "$OUT/$1-$name-$i.exr" "$2"; done |
      grep -o '[0-9.eE+-]*' | head -n "$RUNS"
  }
  T_MSE="$(mses tessera "$T_REF" | tr '\n' ' ')"
  M_MSE="$(mses mitsuba "$M_REF" | tr '\n' ' ')"
  awk -v t="$T_MSE" -v m="$M_MSE" -v tcpu="$T_CPU" -v tloop="$T_LOOP" -v mcpu="$M_CPU" \
      -v refspp="$REF_SPP" -v runs="$RUNS" 'function stats(s, out,   n, v, i, mu, ss) {
    n = split(s, v, " "); mu = 0; for (i = 1; i <= n; ++i) mu += v[i]; mu /= n
    ss = 0; for (i = 1; i <= n; ++i) ss += (v[i] - mu) ^ 2
    out[1] = mu; out[2] = n > 1 ? sqrt(ss / (n - 1) / n) : 0
  }
  BEGIN {
    stats(t, T); stats(m, M)
    printf "  MSE against its own %d-spp reference, mean of %d seeds: tessera %.4g +- %.2g, mitsuba %.4g +- %.2g (tessera/mitsuba %.3f)\n", refspp, runs, T[1], T[2], M[1], M[2], T[1] / M[1]
    printf "  CPU ratio at equal error, (MSE CPU) mitsuba / tessera: %.2f whole process, %.2f render only (above 1: tessera is faster)\n", M[1] * mcpu / (T[1] * tcpu), M[1] * mcpu / (T[1] * tloop)
  }'
fi
