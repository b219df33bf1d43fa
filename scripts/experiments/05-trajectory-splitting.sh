#!/usr/bin/env bash
# Experiment 5 (thesis 5.19): trajectory splitting. A circular area light, an environment map,
# diffuse, glossy and microfacet (metal) materials; the product of image samples and integrator
# samples is fixed at 16 (spp x splits = 16) and the split varies: CCVT partitioned, CCVT
# without partition, and Sobol (plus today's samplers).
#   bash scripts/experiments/05-trajectory-splitting.sh      (RES=96x72 SEEDS=4)
source "$(dirname "$0")/common.sh"
RES="${RES:-96x72}"
# (Not `| grep -q`: under pipefail its early exit makes the pipeline fail with SIGPIPE.)
if ! grep -q -- --splits <<<"$("$TESSERA" msecurve --help)"; then
  echo "$0: this build has no --splits (tiled-samplers): nothing run" >&2
  exit 2
fi
mkdir -p "$OUT/splitting"
env="$OUT/splitting/sky.exr"
# A smooth sky: brighter towards the zenith (oiiotool gradient), lat-long 64x32.
[[ -f "$env" ]] || oiiotool --pattern fill:top=0.9,0.95,1.2:bottom=0.15,0.12,0.1 64x32 3 -o "$env"
# Splitting is implemented in the direct and ao integrators (render --help), so the split is at
# the first hit: every camera sample takes `splits` light-and-BSDF samples there (MIS), which
# is what the thesis splits. "Partitioned" is --split-mode partition (the splits of a camera
# sample are one subset of the tile set's partition, A.2); "without partition" is
# --split-mode independent.
samplers="$(available_samplers "ccvt-tiled,fpo-tiled,dart,sobol,zsobol,pmj02bn,cmj")"
flags=(--integrator direct --envmap "$env" --res "$RES")
reference splitting "$SCENES/splitting.gltf" "${flags[@]}"
for split in 1 2 4 8 16; do
  spp=$((16 / split))
  for mode in partition independent; do
    SPP="$spp" REF_NAME=splitting sweep "splitting/split$split-$mode" "$SCENES/splitting.gltf" \
      "$samplers" "${flags[@]}" --splits "$split" --split-mode "$mode"
  done
done
