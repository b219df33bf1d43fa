#!/usr/bin/env bash
# Two tessera builds side by side on the same render, interleaved (A, B, A, B, ...) so that the
# drift of a shared machine hits both alike: medians of the sample-loop CPU (the render's last
# output line) and of the process CPU (user + system), and their ratios B / A. A benchmark,
# not a test. Two copies of the same build read about 1.00 +- 0.02 this way.
#
#   bash scripts/bench-ab.sh A_TESSERA B_TESSERA [--runs 5] [--scene FILE] [-- RENDER ARGS...]
#
# Default render settings: --res 256x256 --spp 32 --max-depth 5 --rr-depth 5 --threads 1 on the
# Cornell box; arguments after -- replace them (e.g. -- --spp 64 --threads 2 --sampler sobol;
# give -o nowhere, the script writes into a temporary folder). Each binary needs its image
# module beside it only for formats other than EXR.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
usage() { sed -n '2,11p' "$0" | sed 's/^# \{0,1\}//'; exit "${1:-0}"; }
[[ $# -ge 1 && ( "$1" == -h || "$1" == --help ) ]] && usage 0
[[ $# -ge 2 ]] || usage 2 >&2
A="$1" B="$2"
shift 2
RUNS=5
SCENE="$ROOT/scenes/cornell-box/cornell_box.gltf"
SETTINGS=(--res 256x256 --spp 32 --max-depth 5 --rr-depth 5 --threads 1)
while [[ $# -gt 0 ]]; do
  case "$1" in
    --runs|--scene)
      [[ $# -ge 2 ]] || { echo "bench-ab.sh: $1 needs a value" >&2; exit 2; }
      if [[ $1 == --runs ]]; then RUNS="$2"; else SCENE="$2"; fi
      shift 2 ;;
    --) shift; SETTINGS=("$@"); break ;;
    *) echo "bench-ab.sh: unknown option '$1'" >&2; usage 2 >&2 ;;
  esac
done
for bin in "$A" "$B"; do
  [[ -x "$bin" ]] || { echo "bench-ab.sh: $bin: not an executable" >&2; exit 1; }
done
[[ -f "$SCENE" ]] || { echo "bench-ab.sh: --scene $SCENE: no such file" >&2; exit 1; }
[[ "$RUNS" =~ ^[1-9][0-9]*$ ]] || { echo "bench-ab.sh: --runs $RUNS: must be >= 1" >&2; exit 1; }
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
args=(render "$SCENE" "${SETTINGS[@]}")

loopA=() loopB=() procA=() procB=()
for i in $(seq "$RUNS"); do
  for side in A B; do
    bin="$A"; [[ $side == B ]] && bin="$B"
    out="$( { /usr/bin/time -f "PROCESS-CPU %U %S" "$bin" "${args[@]}" -o "$work/$side.exr"; } 2>&1 )" ||
      { echo "bench-ab.sh: $bin failed: $(grep -v -e '^PROCESS-CPU' -e '^Command exited' <<<"$out" | tail -1)" >&2; exit 1; }
    loop="$(grep -o 'sample-loop CPU [0-9.]*' <<<"$out" | awk '{print $3}' || true)"
    proc="$(awk '/^PROCESS-CPU/ {print $2 + $3}' <<<"$out")"
    [[ -n "$loop" ]] || { echo "bench-ab.sh: $bin printed no 'sample-loop CPU' (a build before it was added?)" >&2; exit 1; }
    if [[ $side == A ]]; then loopA+=("$loop"); procA+=("$proc"); else loopB+=("$loop"); procB+=("$proc"); fi
  done
  echo "run $i/$RUNS: sample loop A ${loopA[-1]} s, B ${loopB[-1]} s" >&2
done
median() { printf '%s\n' "$@" | sort -g | awk '{v[NR] = $1} END {print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }
la="$(median "${loopA[@]}")" lb="$(median "${loopB[@]}")" pa="$(median "${procA[@]}")" pb="$(median "${procB[@]}")"
echo "render: tessera ${args[*]}"
awk -v la="$la" -v lb="$lb" -v pa="$pa" -v pb="$pb" -v n="$RUNS" 'BEGIN {
  printf "sample-loop CPU, median of %d: A %.3f s, B %.3f s, B/A %.3f\n", n, la, lb, lb / la
  printf "process CPU, median of %d:     A %.3f s, B %.3f s, B/A %.3f\n", n, pa, pb, pb / pa
}'
