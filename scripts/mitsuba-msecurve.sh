#!/usr/bin/env bash
# Peers side by side: MSE curves of Mitsuba 3's samplers (independent, stratified, multijitter,
# orthogonal, ldsampler) and tessera's on the Cornell box, each renderer against its own
# high-spp reference of the same exported scene (so scene differences do not enter), at the
# same Russian-roulette setting (--rr-depth, default 5: Mitsuba's rr_depth on both sides).
#
#   bash scripts/mitsuba-msecurve.sh [--res 32x32] [--spp 1,4,16,64] [--seeds 3] [--ref-spp 4096]
#        [--rr-depth 5] [--filter gaussian|gaussian:radius=2,sigma=0.5|box]
#
# --filter is tessera's (mitsuba_export.py maps it): the default, tessera's own Gaussian, is cut
# at 1.5 pixels against Mitsuba's 2, which gives Mitsuba 5% more samples per pixel's worth;
# gaussian:radius=2,sigma=0.5 is Mitsuba's filter exactly.
#
# Mitsuba rounds the sample count per sampler (stratified and multijitter to a square,
# ldsampler to a power of two, orthogonal to a prime squared): the spp actually used (read
# back from the loaded sampler) is the row's `samples` column, the x axis of the plot. Every
# image is measured with `tessera mse` (the metric of the curves). Output: out/mitsuba-curves/
# (curves.csv, summary.csv, mse.png, report.html via `tessera msecurve merge`).
# Set-up as scripts/bench-mitsuba.sh: .venv-mitsuba/ with the Mitsuba wheel, libLLVM 19.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
SCENE=scenes/cornell-box/cornell_box.gltf
RES=32x32 SPP=1,4,16,64 SEEDS=3 REF_SPP=4096 DEPTH=5 RR_DEPTH=5 FILTER=gaussian
TOOL="${TESSERA_TOOL:-build/tools/tessera}"
VENV="${MITSUBA_VENV:-$ROOT/.venv-mitsuba}"
OUT="${OUT:-out/mitsuba-curves}"
TESSERA_SAMPLERS="${TESSERA_SAMPLERS:-sobol,zsobol,halton,stratified,independent}"
# The value of option $1 (exits with one line when it has none; set -e carries the exit out).
arg() { [[ $# -ge 2 ]] || { echo "mitsuba-msecurve.sh: $1 needs a value" >&2; exit 2; }; printf '%s' "$2"; }
while [[ $# -gt 0 ]]; do
  case "$1" in
    --res) RES="$(arg "$@")"; shift 2 ;;
    --spp) SPP="$(arg "$@")"; shift 2 ;;
    --seeds) SEEDS="$(arg "$@")"; shift 2 ;;
    --ref-spp) REF_SPP="$(arg "$@")"; shift 2 ;;
    --rr-depth) RR_DEPTH="$(arg "$@")"; shift 2 ;;
    --filter) FILTER="$(arg "$@")"; shift 2 ;;
    -h|--help) sed -n '2,19p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "mitsuba-msecurve.sh: unknown option '$1'" >&2; exit 2 ;;
  esac
done
[[ -x "$TOOL" ]] || { echo "mitsuba-msecurve.sh: $TOOL not built" >&2; exit 1; }
LLVM="$(ls /usr/lib/*-linux-gnu/libLLVM-19.so* /usr/lib/*-linux-gnu/libLLVM.so.19* 2>/dev/null | head -1 || true)"
[[ -n "$LLVM" ]] || { apt-get install -y -q libllvm19 >&2; LLVM="$(ls /usr/lib/*-linux-gnu/libLLVM-19.so* | head -1)"; }
export DRJIT_LIBLLVM_PATH="$LLVM"
[[ -x "$VENV/bin/python" ]] || { python3 -m venv "$VENV"; "$VENV/bin/pip" install -q mitsuba==3.9.1 numpy; }
PY="$VENV/bin/python"
mkdir -p "$OUT/mitsuba" "$OUT/tessera" "$OUT/all/crops"

# --- tessera: its reference and curves
[[ -f "$OUT/tessera/reference.exr" ]] ||
  nice -n 10 "$TOOL" render "$SCENE" --res "$RES" --max-depth "$DEPTH" --rr-depth "$RR_DEPTH" --sampler independent \
    --filter "$FILTER" --spp "$REF_SPP" --seed 424242 --aovs -o "$OUT/tessera/reference.exr"
[[ -f "$OUT/tessera/curves.csv" ]] ||
  nice -n 10 "$TOOL" msecurve --scene "$SCENE" --res "$RES" --max-depth "$DEPTH" --rr-depth "$RR_DEPTH" \
    --filter "$FILTER" --reference "$OUT/tessera/reference.exr" --samplers "$TESSERA_SAMPLERS" --spp "$SPP" \
    --seeds "$SEEDS" -o "$OUT/tessera"

# --- Mitsuba: export once, then every (sampler, spp, seed) in one process
"$PY" scripts/mitsuba_export.py "$SCENE" --res "$RES" --spp 1 --max-depth "$DEPTH" --rr-depth "$RR_DEPTH" \
  --filter "$FILTER" -o "$OUT/mitsuba/scene.xml" >&2
nice -n 10 "$PY" - "$OUT/mitsuba" "$SPP" "$SEEDS" "$REF_SPP" <<'PY' > "$OUT/mitsuba/renders.txt"
import os, re, sys
import mitsuba as mi
import drjit as dr
out, spps, seeds, ref_spp = sys.argv[1], [int(s) for s in sys.argv[2].split(",")], int(sys.argv[3]), int(sys.argv[4])
mi.set_variant("llvm_ad_rgb")
xml = open(os.path.join(out, "scene.xml")).read()
mi.Thread.thread().file_resolver().prepend(out)
def load(kind, spp):
    s = re.sub(r'<sampler type="[a-z]+"><integer name="sample_count" value="\d+"/></sampler>',
               f'<sampler type="{kind}"><integer name="sample_count" value="{spp}"/></sampler>', xml)
    assert s != xml or kind == "independent"
    return mi.load_string(s)
def render(scene, seed, path):
    img = mi.render(scene, seed=seed)
    mi.util.write_bitmap(path, img[..., :3] if img.shape[-1] > 3 else img)
ref = os.path.join(out, "reference.exr")
if not os.path.exists(ref):
    render(load("independent", ref_spp), 424242, ref)
for kind in ["independent", "stratified", "multijitter", "orthogonal", "ldsampler"]:
    for spp in spps:
        scene = load(kind, spp)
        used = scene.sensors()[0].sampler().sample_count()
        for seed in range(seeds):
            path = os.path.join(out, f"{kind}-{spp}-{seed}.exr")
            if not os.path.exists(path):
                render(scene, seed, path)
            # Mitsuba writes its warnings to stdout too (without a final newline): the records
            # are what follows RENDER.
            print("RENDER", kind, spp, used, seed, path, flush=True)
        print(f"mitsuba {kind} {spp} spp (used {used})", file=sys.stderr)
PY
rows="$OUT/mitsuba/curves.csv"
echo "sampler,spp,samples,seed,mse,relmse,time_s" > "$rows"
grep -o 'RENDER .*' "$OUT/mitsuba/renders.txt" | while read -r _ kind spp used seed path; do
  read -r mse rel < <("$TOOL" mse "$path" "$OUT/mitsuba/reference.exr" --json |
    python3 -c 'import json,sys; d=json.load(sys.stdin); print(repr(d["mse"]), repr(d["relmse"]))')
  echo "mitsuba-$kind,$spp,$used,$seed,$mse,$rel,0" >> "$rows"
done

# --- both in one plot and report (each against its own reference: no common noise floor)
{ cat "$OUT/tessera/curves.csv"; tail -n +2 "$rows"; } > "$OUT/all/curves.csv"
cp "$OUT/tessera/crops/"*.png "$OUT/all/crops/"
msamplers="mitsuba-independent,mitsuba-stratified,mitsuba-multijitter,mitsuba-orthogonal,mitsuba-ldsampler"
cat > "$OUT/all/sweep.txt" <<EOT
# made by scripts/mitsuba-msecurve.sh: tessera msecurve rows + Mitsuba 3 renders measured by tessera mse
scene: $SCENE (Mitsuba: its export by scripts/mitsuba_export.py)
scene_name: Cornell box, tessera and Mitsuba 3
reference: each renderer's own, independent sampler, $REF_SPP spp
samplers: $TESSERA_SAMPLERS,$msamplers
spp: $SPP
seeds: $SEEDS
seed_base: 0
render: --res $RES --max-depth $DEPTH --rr-depth $RR_DEPTH --filter $FILTER (Mitsuba: max_depth $((DEPTH + 1)), rr_depth $RR_DEPTH)
x_axis: samples per pixel (as used)
metric: MSE and relMSE over R,G,B, relMSE epsilon 0.01
noise_floor_mse: 0
noise_floor_relmse: 0
noise_floor_from: none (two references; tessera's floor: $(sed -n 's/^noise_floor_mse: //p' "$OUT/tessera/sweep.txt"))
report_spp: ${SPP##*,}
shard: 1/1
EOT
"$TOOL" msecurve merge "$OUT/all" -o "$OUT/combined"
column -t -s, "$OUT/combined/summary.csv" | cut -c1-130
