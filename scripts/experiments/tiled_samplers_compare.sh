#!/usr/bin/env bash
# Equal-spp renders of the Cornell box with sobol, pmj02bn, ccvt-tiled and fpo-tiled, each with
# its MSE against a high-spp sobol reference (`tessera mse`, the metric of the curves), mean and
# standard error over SEEDS seeds; the picture shows seed 1. For docs/samplers-tiled.md and the
# README. Usage: scripts/experiments/tiled_samplers_compare.sh [SPP] [RES] [REFSPP] [SEEDS]
set -euo pipefail
cd "$(dirname "$0")/../.."
spp=${1:-16}
res=${2:-128}
refspp=${3:-4096}
seeds=${4:-4}
out=build/experiments/tiled_compare
mkdir -p "$out" docs/images
tessera=${TESSERA:-build/tools/tessera}
scene=scenes/cornell-box/cornell_box.gltf
common=(--res "${res}x${res}" --integrator path --max-depth 5)
[ -f "$out/reference-$res-$refspp.exr" ] || nice -n 10 "$tessera" render "$scene" "${common[@]}" \
    --sampler sobol --spp "$refspp" --seed 12345 -o "$out/reference-$res-$refspp.exr" >/dev/null
images=()
for s in sobol pmj02bn ccvt-tiled fpo-tiled; do
    mses=()
    for ((seed = 1; seed <= seeds; ++seed)); do
        nice -n 10 "$tessera" render "$scene" "${common[@]}" --sampler "$s" --spp "$spp" --seed "$seed" \
            -o "$out/$s-$seed.exr" "$out/$s-$seed.png" >/dev/null
        mses+=("$("$tessera" mse "$out/$s-$seed.exr" "$out/reference-$res-$refspp.exr" --metric mse)")
    done
    printf '%s\n' "${mses[@]}" | awk -v s="$s" -v spp="$spp" '{x[NR] = $1; m += $1} END {
        m /= NR; for (i = 1; i <= NR; ++i) v += (x[i] - m) ^ 2
        printf "%s %d spp: MSE %.3e +- %.1e (%d seeds)\n", s, spp, m, sqrt(v / (NR - 1) / NR), NR }'
    images+=("$out/$s-1.png")
done
oiiotool "${images[@]}" --mosaic:pad=4 4x1 -o docs/images/tiled_compare_cornell.png
