# The regression cases: small versions of three chapter-5 experiments and the Cornell box.
# Sourced by run_case.sh, regenerate.sh and calibrate.sh. ROOT is the repository.
#   case_args NAME  -> the msecurve arguments of the case (scene and render flags)
REGRESSION_CASES=(cornell checkerboard direct ao)
# Every sampler of `tessera samplers list` (add new ones here, then regenerate).
# fpo and ccvt (the untiled references) are left out: every seed and spp would need its own
# film-wide optimised set (minutes of CPU in a clean CI).
REGRESSION_SAMPLERS=sobol,zsobol,halton,stratified,cmj,independent,global-jitter,fpo-tiled,ccvt-tiled,pmj02bn,dart
REGRESSION_SPP=1,4,16,64
REGRESSION_RES=32x32
BASELINE_SEEDS=8       # seeds 0..7 in the baselines
TEST_SEEDS=4           # seeds 1000.. in the test (fresh seeds)
TEST_SEED_BASE=${TEST_SEED_BASE:-1000}
REFERENCE_SPP=4096     # independent sampler, with its variance (the noise floor)
# Family-wise false-alarm rate per case; over the 4 cases together at most 1%.
REGRESSION_ALPHA=0.0025

case_args() {
  local exp="$ROOT/scripts/experiments/scenes"
  case "$1" in
    cornell) echo "--scene $ROOT/scenes/cornell-box/cornell_box.gltf --integrator path --max-depth 5" ;;
    checkerboard) echo "--scene $exp/checkerboard.gltf --integrator direct" ;;
    direct) echo "--scene $exp/direct.gltf --integrator direct" ;;
    ao) echo "--scene $exp/ao.gltf --integrator ao" ;;
    *) echo "unknown regression case '$1' (one of ${REGRESSION_CASES[*]})" >&2; return 1 ;;
  esac
}
