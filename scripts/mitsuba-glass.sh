#!/usr/bin/env bash
# tessera against Mitsuba 3 on the glass scene (issue 13: "check against a measured Mitsuba 3
# render of the same glass scene within its noise"). A measurement, not a test.
#
#   bash scripts/mitsuba-glass.sh [--scene scenes/features/glass.gltf] [--res 160x120]
#        [--spp 512] [--low-spp 64] [--max-depth 8] [--rr-depth 5]
#
# Both renderers render the scene at --spp with two seeds (independent sampler on both sides)
# and once at --low-spp. The export (scripts/mitsuba_export.py) maps the glass sphere
# (transmission + ior + volume) to `roughdielectric` with a purely absorbing homogeneous
# interior medium under `volpath`, and the thin-walled panel to the `gltf_thin_dielectric`
# plugin (scripts/mitsuba_gltf.py). scripts/mitsuba_compare.py then measures, with the two
# seeds of each side as the estimate of each renderer's noise, whether the renderers differ
# by more than their noise (the bias), and writes the side-by-side picture. Everything runs
# under nice -n 10. Output: out/mitsuba-glass/ (report.txt, renders, glass-side-by-side.png).
# Set-up as scripts/bench-mitsuba.sh: .venv-mitsuba/ with the Mitsuba wheel, libLLVM 19.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
SCENE=scenes/features/glass.gltf RES=160x120 SPP=512 LOW_SPP=64 DEPTH=8 RR_DEPTH=5
TOOL="${TESSERA_TOOL:-build/tools/tessera}"
VENV="${MITSUBA_VENV:-$ROOT/.venv-mitsuba}"
OUT="${OUT:-out/mitsuba-glass}"
while [[ $# -gt 0 ]]; do
  case "$1" in
    --scene) SCENE="$2"; shift 2 ;;
    --res) RES="$2"; shift 2 ;;
    --spp) SPP="$2"; shift 2 ;;
    --low-spp) LOW_SPP="$2"; shift 2 ;;
    --max-depth) DEPTH="$2"; shift 2 ;;
    --rr-depth) RR_DEPTH="$2"; shift 2 ;;
    -h|--help) sed -n '2,16p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "mitsuba-glass.sh: unknown option '$1'" >&2; exit 2 ;;
  esac
done
[[ -x "$TOOL" ]] || { echo "mitsuba-glass.sh: $TOOL not built (bash scripts/build.sh)" >&2; exit 1; }
LLVM="$(ls /usr/lib/*-linux-gnu/libLLVM-19.so* /usr/lib/*-linux-gnu/libLLVM.so.19* 2>/dev/null | head -1 || true)"
[[ -n "$LLVM" ]] || { echo "mitsuba-glass.sh: needs libllvm19 (apt-get install libllvm19)" >&2; exit 1; }
export DRJIT_LIBLLVM_PATH="$LLVM"
[[ -x "$VENV/bin/python" ]] || { python3 -m venv "$VENV"; "$VENV/bin/pip" install -q mitsuba==3.9.1 numpy; }
PY="$VENV/bin/python"
mkdir -p "$OUT"
"$PY" scripts/mitsuba_export.py "$SCENE" --res "$RES" --spp "$SPP" --max-depth "$DEPTH" \
  --rr-depth "$RR_DEPTH" -o "$OUT/scene.xml" >&2

render_t() {  # spp seed output
  [[ -f "$3" ]] || nice -n 10 "$TOOL" render "$SCENE" --res "$RES" --spp "$1" --seed "$2" \
    --max-depth "$DEPTH" --rr-depth "$RR_DEPTH" --sampler independent -o "$3" >&2
}
render_m() {  # spp seed output
  local passes=$(( $1 >= 256 ? $1 / 128 : 1 ))
  [[ -f "$3" ]] || nice -n 10 "$PY" scripts/mitsuba_render.py "$OUT/scene.xml" --spp "$1" \
    --seed "$2" --passes "$passes" -o "$3"
}
for seed in 1 2; do
  render_t "$SPP" "$seed" "$OUT/tessera-$SPP-$seed.exr"
  render_m "$SPP" "$seed" "$OUT/mitsuba-$SPP-$seed.exr"
done
render_t "$LOW_SPP" 3 "$OUT/tessera-$LOW_SPP-3.exr"
render_m "$LOW_SPP" 3 "$OUT/mitsuba-$LOW_SPP-3.exr"
"$PY" scripts/mitsuba_compare.py --dir "$OUT" --spp "$SPP" --low-spp "$LOW_SPP" \
  --title "$(basename "$SCENE"), $RES, max depth $DEPTH, rr depth $RR_DEPTH" | tee "$OUT/report.txt"
