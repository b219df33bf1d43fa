#!/usr/bin/env bash
# Experiment 4 (thesis 5.18): direct light from one circular area light on diffuse objects.
# The thesis takes one image sample per pixel and 1..256 integrator (light) samples and reports
# MSE 1.5e-3 (Sobol) against 0.8e-3 (capacity-constrained) at 16 integrator samples on its own
# scene: a ratio of about 0.53. With --pixel-sampler (one image sample per pixel, the light
# samples from the sampler under test) the x axis is integrator samples; without it (this
# build if it lacks the flag) spp sweeps image and light samples together.
#   bash scripts/experiments/04-direct-light.sh      (RES=96x72 SEEDS=4 SPP=1,...,256)
source "$(dirname "$0")/common.sh"
RES="${RES:-96x72}"
samplers="$(available_samplers "$ALL_SAMPLERS")"
flags=(--integrator direct --res "$RES")
if grep -q -- --pixel-sampler <<<"$("$TESSERA" msecurve --help)"; then
  flags+=(--pixel-sampler independent)
fi
reference direct "$SCENES/direct.gltf" "${flags[@]}"
SPP="${SPP:-1,2,4,8,16,32,64,128,256}" sweep direct "$SCENES/direct.gltf" "$samplers" "${flags[@]}"
