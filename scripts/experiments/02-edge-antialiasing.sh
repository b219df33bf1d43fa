#!/usr/bin/env bash
# Experiment 2 (thesis 5.15, 5.16): edge anti-aliasing. A slightly tilted (7 degrees) emissive
# checkerboard, in geometry so no texture prefiltering hides the sampler, seen directly: the
# image is pure image-plane sampling. The thesis reports 20-33% lower MSE for FPO than for dart
# throwing at equal spp; here every available sampler is compared. Then the circles and lines
# (5.16) at about 6 spp.
#   bash scripts/experiments/02-edge-antialiasing.sh      (RES=128x128 SEEDS=4 by default)
#   PARTS=circles bash scripts/experiments/02-edge-antialiasing.sh     (only 5.16; or checkerboard)
source "$(dirname "$0")/common.sh"
RES="${RES:-128x128}"
samplers="$(available_samplers "$ALL_SAMPLERS")"
parts=" ${PARTS:-checkerboard circles} "
if [[ "$parts" == *" checkerboard "* ]]; then
  reference edge-checkerboard "$SCENES/checkerboard.gltf" --integrator direct --res "$RES"
  sweep edge-checkerboard "$SCENES/checkerboard.gltf" "$samplers" --integrator direct --res "$RES"
fi
if [[ "$parts" == *" circles "* ]]; then
  reference edge-circles "$SCENES/circles.gltf" --integrator direct --res "$RES"
  SPP="${CIRCLES_SPP:-2,6,16}" sweep edge-circles "$SCENES/circles.gltf" "$samplers" \
    --integrator direct --res "$RES" --report-spp 6,16
fi
