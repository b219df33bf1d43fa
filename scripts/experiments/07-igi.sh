#!/usr/bin/env bash
# Experiment 7 (thesis 5.21): instant global illumination with 128 light paths per VPL set and
# a varying number of light sets, against (a) an IGI reference with very many light sets (IGI's
# bias -- clamping, missing short paths -- is in both, so the curves show the sampling error
# alone) and (b) a path-traced reference (the curves then level off at IGI's bias).
#   bash scripts/experiments/07-igi.sh      (RES=64x64 SEEDS=8 SPP=1,4,16 SETS_LIST="4 16 64")
# The means over the seeds are dominated by single fireflies: read the medians
# (scripts/experiments/table.py --median OUT/igi-vs-igi/sets16).
source "$(dirname "$0")/common.sh"
RES="${RES:-64x64}"
scene="$ROOT/scenes/cornell-box/cornell_box.gltf"
# The thesis "used the same image sampling pattern for both experiments" (5.4, Figure 5.21) and
# varied only the VPL distribution: --pixel-sampler independent fixes the image plane (the same
# positions for every sampler at a seed); the sampler under test supplies the VPL origins (light,
# position and direction of each of the 128 paths of each set)
# and the camera sample's light and VPL-set choices. The sweeps use it; the references do not
# (they are sampler-independent).
# Without the untiled fpo and ccvt: with the image plane fixed they differ from fpo-periodic in
# nothing (their further dimensions are the tiled samplers'), and a film set costs minutes.
samplers="$(available_samplers "${ALL_SAMPLERS/,fpo,ccvt/}")"
igi=(--integrator igi --igi-paths 128 --max-depth 5 --res "$RES")
pixel=(--pixel-sampler "${PIXEL_SAMPLER:-independent}")
mkdir -p "$OUT/igi-vs-igi" "$OUT/igi-vs-path"
[[ -f "$OUT/igi-vs-igi/reference.exr" ]] ||
  nice -n 10 "$TESSERA" render "$scene" "${igi[@]}" --igi-sets 1024 --sampler independent \
    --spp "${REF_SPP:-1024}" --aovs -o "$OUT/igi-vs-igi/reference.exr"
reference igi-vs-path "$scene" --integrator path --max-depth 5 --res "$RES"
for sets in ${SETS_LIST:-4 16 64}; do
  for against in igi path; do
    name="igi-vs-$against"
    nice -n 10 "$TESSERA" msecurve --scene "$scene" --reference "$OUT/$name/reference.exr" \
      --samplers "$samplers" --seeds "${SEEDS:-8}" --spp "${SPP:-1,4,16}" "${igi[@]}" "${pixel[@]}" \
      --igi-sets "$sets" -o "$OUT/$name/sets$sets"
  done
done
for against in igi path; do
  for sets in ${SETS_LIST:-4 16 64}; do
    echo "== IGI, $sets light sets, against the $against reference"
    column -t -s, "$OUT/igi-vs-$against/sets$sets/summary.csv" | cut -c1-120
  done
done
