#!/usr/bin/env bash
# Regenerates the regression references and baselines after an intended change:
#     bash tests/regression/regenerate.sh [build/tools/tessera] [CASE...]
# With ONLY_SAMPLERS=a,b (samplers newly added to REGRESSION_SAMPLERS): the stored reference is
# kept and only those samplers' rows of CASE.csv are (re)made, the other rows stay as they are.
# For each case: the reference (independent sampler, REFERENCE_SPP spp, with its variance) as
# tests/regression/CASE-reference.exr, and the baseline curves (seeds 0..BASELINE_SEEDS-1)
# as tests/regression/CASE.csv. Review the plots in out/regression/CASE/ before committing.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
source "$ROOT/tests/regression/cases.sh"
TESSERA="${1:-$ROOT/build/tools/tessera}"
shift || true
cases=("$@")
[[ ${#cases[@]} -gt 0 ]] || cases=("${REGRESSION_CASES[@]}")
for name in "${cases[@]}"; do
  args="$(case_args "$name")"
  scene="$(awk '{print $2}' <<<"$args")"
  flags="$(cut -d' ' -f3- <<<"$args")"
  samplers="$REGRESSION_SAMPLERS"
  if [[ -n "${ONLY_SAMPLERS:-}" ]]; then
    samplers="$ONLY_SAMPLERS"
  else
    # shellcheck disable=SC2086
    nice -n 10 "$TESSERA" render "$scene" $flags --res "$REGRESSION_RES" --sampler independent \
      --spp "$REFERENCE_SPP" --seed 999999 --aovs -o "$ROOT/tests/regression/$name-reference.exr"
  fi
  out="$ROOT/out/regression/$name"
  # shellcheck disable=SC2086
  nice -n 10 "$TESSERA" msecurve $args --res "$REGRESSION_RES" \
    --reference "$ROOT/tests/regression/$name-reference.exr" --samplers "$samplers" \
    --spp "$REGRESSION_SPP" --seeds "$BASELINE_SEEDS" --seed-base 0 -o "$out"
  if [[ -n "${ONLY_SAMPLERS:-}" ]]; then
    # Keep the other samplers' rows, replace (or add) these samplers' rows.
    csv="$ROOT/tests/regression/$name.csv"
    awk -F, -v only=",$ONLY_SAMPLERS," 'NR == 1 || index(only, "," $1 ",") == 0' "$csv" > "$csv.tmp"
    tail -n +2 "$out/curves.csv" >> "$csv.tmp"
    mv "$csv.tmp" "$csv"
  else
    cp "$out/curves.csv" "$ROOT/tests/regression/$name.csv"
  fi
  echo "regenerated tests/regression/$name.csv and $name-reference.exr (plots in $out)"
done
