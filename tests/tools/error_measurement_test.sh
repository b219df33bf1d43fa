#!/usr/bin/env bash
# CLI tests of `tessera mse` and `tessera msecurve` (run by ctest; TESSERA=the tool, DATA=scenes).
#   1. tessera mse agrees with `oiiotool --diff` on the same images (MSE = RMS^2, PSNR);
#   2. mismatched sizes, channels and data windows are one-line errors, exit 1;
#   3. a sweep split into 3 shards run by GNU parallel and merged equals a single run bit for
#      bit in every column but the times, and merge refuses mixed or incomplete sweeps.
set -euo pipefail
TESSERA="$1"
SCENE="$2"
WORK="$(mktemp -d)"
trap 'rm -rf "$WORK"' EXIT
fail() { echo "FAILED: $*" >&2; exit 1; }
cd "$WORK"

# --- images: a noisy render against a better one (with AOVs: extra channels, variance)
nice "$TESSERA" render "$SCENE" --integrator ao --res 16x12 --spp 64 --sampler independent \
  --aovs -o ref.exr >/dev/null 2>&1
nice "$TESSERA" render "$SCENE" --integrator ao --res 16x12 --spp 2 --seed 5 -o test.exr \
  >/dev/null 2>&1
nice "$TESSERA" render "$SCENE" --integrator ao --res 20x12 --spp 2 -o wide.exr >/dev/null 2>&1
nice "$TESSERA" render "$SCENE" --integrator ao --res 16x12 --crop 2,2,10,10 --spp 2 -o crop.exr \
  >/dev/null 2>&1

# 1. against oiiotool --diff (which prints 6 significant digits)
read -r mse psnr < <("$TESSERA" mse test.exr ref.exr --json |
  python3 -c 'import json,sys; d=json.load(sys.stdin); print(d["mse"], d["psnr"])')
diff_out="$(oiiotool test.exr --ch R,G,B ref.exr --ch R,G,B --diff 2>&1 || true)"
rms="$(sed -n 's/.*RMS error = \([0-9.e+-]*\).*/\1/p' <<<"$diff_out")"
opsnr="$(sed -n 's/.*Peak SNR = \([0-9.e+-]*\).*/\1/p' <<<"$diff_out")"
[[ -n "$rms" && -n "$opsnr" ]] || fail "could not read oiiotool --diff: $diff_out"
python3 - "$mse" "$rms" "$psnr" "$opsnr" <<'PY' || fail "tessera mse disagrees with oiiotool --diff"
import sys
mse, rms, psnr, opsnr = map(float, sys.argv[1:])
assert mse > 0
assert abs(mse - rms * rms) <= 2e-5 * mse, (mse, rms * rms)
assert abs(psnr - opsnr) <= 1e-3, (psnr, opsnr)
print(f"tessera mse {mse:.7g} = oiiotool RMS^2 {rms*rms:.7g}; PSNR {psnr:.5f} = {opsnr}")
PY
# the same through --crop on both sides (oiiotool --cut takes the same window)
cmse="$("$TESSERA" mse test.exr ref.exr --crop 4,2,12,9)"
crms="$(oiiotool test.exr --ch R,G,B --cut 8x7+4+2 ref.exr --ch R,G,B --cut 8x7+4+2 --diff 2>&1 |
  sed -n 's/.*RMS error = \([0-9.e+-]*\).*/\1/p' || true)"
python3 -c "import sys; m,r=$cmse,$crms; assert abs(m-r*r) <= 2e-5*m, (m, r*r)" ||
  fail "--crop disagrees with oiiotool --cut --diff"
# the chosen metric alone, and relMSE by its definition on constant images
oiiotool --pattern constant:color=0.5 4x4 3 -o a.exr
oiiotool --pattern constant:color=0.6 4x4 3 -o b.exr
rel="$("$TESSERA" mse b.exr a.exr --metric relmse)"
python3 -c "assert abs($rel - 0.01/(0.25+0.01)) < 1e-6, $rel" || fail "relmse of constants: $rel"
rel="$("$TESSERA" mse b.exr a.exr --metric relmse --epsilon 0.75)"
python3 -c "assert abs($rel - 0.01/(0.25+0.75)) < 1e-6, $rel" || fail "relmse --epsilon: $rel"

# 2. one-line errors
expect_error() {  # expect_error "message part" command...
  local want="$1"; shift
  local out rc=0
  out="$("$@" 2>&1 >/dev/null)" || rc=$?
  [[ $rc -eq 1 ]] || fail "exit $rc (want 1) from: $* ($out)"
  [[ "$(wc -l <<<"$out")" -eq 1 && "$out" == tessera:* && "$out" == *"$want"* ]] ||
    fail "want one line with '$want' from: $*, got: $out"
}
expect_error "wide.exr: image size 20x12 differs" "$TESSERA" mse wide.exr ref.exr
expect_error "crop.exr: data window 2,2,10,10 differs" "$TESSERA" mse crop.exr ref.exr
expect_error "test.exr: no channel 'albedo.R'" "$TESSERA" mse test.exr ref.exr --channels albedo.R
expect_error "--crop 0,0,99,3" "$TESSERA" mse test.exr ref.exr --crop 0,0,99,3
expect_error "--metric l1" "$TESSERA" mse test.exr ref.exr --metric l1
expect_error "missing.exr: cannot read image" "$TESSERA" mse missing.exr ref.exr

# 3. a sweep in three shards on GNU parallel against a single run
SWEEP=(--scene "$SCENE" --reference ref.exr --integrator ao --res 16x12 --samplers
       sobol,stratified,independent --spp 1,2,4 --seeds 2)
nice "$TESSERA" msecurve "${SWEEP[@]}" -o single >/dev/null 2>&1
parallel --will-cite -j 2 nice "$TESSERA" msecurve "${SWEEP[@]}" --shard {}/3 -o shard{} \
  ">/dev/null 2>&1" ::: 1 2 3
"$TESSERA" msecurve merge shard1 shard2 shard3 -o merged >/dev/null
for f in curves.csv summary.csv; do
  [[ "$(cut -d, -f1-6 single/$f)" == "$(cut -d, -f1-6 merged/$f)" ]] ||
    fail "merged $f differs from the single run"
done
[[ "$(wc -l < merged/curves.csv)" -eq 19 ]] || fail "merged curves.csv: not 18 rows"
cmp single/sweep.txt merged/sweep.txt || fail "merged sweep.txt differs"
for f in report.html mse.png mse_time.png crops/reference.png crops/sobol-4.png; do
  [[ -s merged/$f ]] || fail "merge wrote no $f"
done
grep -q 'data:image/png;base64,' merged/report.html || fail "report.html embeds no pictures"
echo "3 shards on GNU parallel, merged: curves equal a single run in every column but time_s"
# mixed and incomplete sweeps
nice "$TESSERA" msecurve "${SWEEP[@]/1,2,4/1,2,8}" --shard 2/3 -o other >/dev/null 2>&1
expect_error "other/sweep.txt: a different sweep (spp:" "$TESSERA" msecurve merge shard1 other shard3 -o x
expect_error "merge: 2 of 3 shards given" "$TESSERA" msecurve merge shard1 shard3 -o x
expect_error "shard 1 given twice" "$TESSERA" msecurve merge shard1 shard1 shard3 -o x
[[ ! -e x/curves.csv ]] || fail "a refused merge left x/curves.csv"
expect_error "--shard 4/3" "$TESSERA" msecurve "${SWEEP[@]}" --shard 4/3 -o y
expect_error "--samplers sobol,nope: " "$TESSERA" msecurve "${SWEEP[@]/sobol,stratified,independent/sobol,nope}" -o y
# a sampler with options naming a file (slashes): the crops are still written into crops/
SET="$(cd "$(dirname "$SCENE")/../../.." && pwd)/data/tilesets/fpo-c2-complete-nt16.tset"
nice "$TESSERA" msecurve --scene "$SCENE" --reference ref.exr --integrator ao --res 16x12 \
  --samplers "sobol,fpo-tiled:image=$SET" --spp 1,4 --seeds 1 -o options >/dev/null 2>&1 ||
  fail "msecurve with a sampler option naming a file failed"
ls options/crops/fpo-tiled_image_*fpo-c2-complete-nt16.tset-4.png >/dev/null 2>&1 ||
  fail "no crop for a sampler option naming a file"
echo "error-measurement CLI tests: passed"
