#!/usr/bin/env bash
# Calibrates RenderRegression.MatchesStoredReferences (not part of CI: hours of CPU): reruns
# the test over many disjoint sets of 16 seeds per sampler and reports the false-alarm rate
# with its 95% confidence interval (Clopper-Pearson), and the detection rates of 2% and 5%
# more light and of a regional sampler bias. Also reruns the sampler decorrelation test over
# as many seeds (it takes milliseconds).
#
#   scripts/calibrate-regression.sh [SETS] [SAMPLER...]      (default: 200, every sampler)
#
# Environment: NICE (default 10), POWER_EVERY=k (power variants on every k-th set, default 4), OUT=dir (default
# tests/renderer/calibration, committed: the record of every run so far). Lines are appended
# to OUT/<sampler>.txt, so an interrupted run -- or the next session -- resumes
# where it stopped; the summary is recomputed from everything collected so far.
set -euo pipefail
cd "$(dirname "$0")/.."
sets=${1:-200}
shift || true
out=${OUT:-tests/renderer/calibration}
mkdir -p "$out"
test_bin=build/tests/renderer/renderer_test
samplers_bin=build/tests/samplers/samplers_test
[ -x "$test_bin" ] || { echo "tessera: $test_bin: not built (bash scripts/build.sh)" >&2; exit 1; }
if [ $# -eq 0 ]; then
    mapfile -t names < <(build/tools/tessera samplers list | awk '/^[^ ]/ {print $1}')  # not the option lines
else
    names=("$@")
fi
for s in "${names[@]}"; do
    file="$out/$s.txt"
    touch "$file"
    done_sets=$(awk '$6 == "case" && $7 == "room-path" && $9 == "null" {print $5}' "$file" | sort -u | wc -l)
    if [ "$done_sets" -lt "$sets" ]; then
        TESSERA_CALIBRATE_SAMPLER="$s" TESSERA_CALIBRATE_START="$done_sets" \
        TESSERA_CALIBRATE_SETS=$((sets - done_sets)) TESSERA_CALIBRATE_POWER_EVERY=${POWER_EVERY:-4} \
            nice -n "${NICE:-10}" "$test_bin" --gtest_also_run_disabled_tests \
            --gtest_filter=RenderRegression.DISABLED_Calibrate | grep --line-buffered '^calibrate ' >>"$file"
    fi
done
# The decorrelation test of the samplers over DECORRELATION_SEEDS seeds (default 200): how
# often does each sampler exceed its threshold? (Resumes too.)
if [ -x "$samplers_bin" ]; then
    touch "$out/decorrelation.txt"
    want=${DECORRELATION_SEEDS:-200}
    have=$(awk '{print $2}' "$out/decorrelation.txt" | sort -u | wc -l)
    for ((k = have + 1; k <= want; k++)); do
        TESSERA_TEST_SEED=$((1000000 + k)) nice -n 10 "$samplers_bin" \
            --gtest_filter='Samplers/Decorrelation.*' 2>&1 |
            grep -o '^[a-z0-9-]*: [0-9]* statistics, max |Z| [0-9.]* (threshold [0-9.]*)' |
            sed "s/^/seed $k /" >>"$out/decorrelation.txt" || true
        printf '\rdecorrelation: seed %d/%d' "$k" "$want" >&2
    done
    echo >&2
fi
python3 scripts/calibration_summary.py "$out"
