# Shared by the chapter-5 experiment scripts (sourced). Each experiment makes its reference
# once (cached in its output folder), runs `tessera msecurve`, and leaves curves.csv,
# summary.csv, mse.png, mse_time.png and report.html in out/experiments/<name>/.
#
# Environment: TESSERA (default build/tools/tessera), RES (resolution), SEEDS, SPP, REF_SPP,
# OUT (default out/experiments), REFERENCES_ONLY=1 (render the references, skip the sweeps). The defaults are small enough for a shared 2-core machine;
# the thesis's sizes are noted in each script.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
TESSERA="${TESSERA:-$ROOT/build/tools/tessera}"
OUT="${OUT:-$ROOT/out/experiments}"
SCENES="$ROOT/scripts/experiments/scenes"
# Debian's python3 has numpy (python3-numpy in setup-debian.sh); a pyenv shim may not.
PYTHON="${PYTHON:-$( [[ -x /usr/bin/python3 ]] && echo /usr/bin/python3 || echo python3)}"
[[ -x "$TESSERA" ]] || { echo "$0: $TESSERA not built (bash scripts/build.sh)" >&2; exit 1; }
[[ -f "$SCENES/direct.gltf" ]] || "$PYTHON" "$SCENES/make_scenes.py"

# The thesis's samplers and today's best, as far as this build has them: prints the
# comma-separated subset of "$1" that `tessera samplers list` knows, and names the missing ones
# on stderr.
available_samplers() {
  local have list="" missing=""
  have="$("$TESSERA" samplers list | awk '{print $1}')"
  for s in ${1//,/ }; do  # a name with options (fpo-tiled:image=...) is checked by its name
    if grep -qx "${s%%:*}" <<<"$have"; then list+="${list:+,}$s"; else missing+=" $s"; fi
  done
  [[ -z "$missing" ]] || echo "$(basename "$0"): not in this build, left out:$missing" >&2
  echo "$list"
}
# Every comparison: the thesis's samplers, the classic baselines and today's best.
ALL_SAMPLERS="fpo-tiled,ccvt-tiled,fpo-periodic,fpo,ccvt,dart,sobol,zsobol,pmj02bn,cmj,halton,stratified,independent"

# reference NAME SCENE FLAGS...: out/experiments/NAME/reference.exr (independent, REF_SPP spp,
# with its variance for the noise floor), rendered once.
reference() {
  local name="$1" scene="$2"
  shift 2
  mkdir -p "$OUT/$name"
  if [[ ! -f "$OUT/$name/reference.exr" ]]; then
    nice -n 10 "$TESSERA" render "$scene" "$@" --sampler independent --spp "${REF_SPP:-4096}" \
      --seed 987654321 --aovs -o "$OUT/$name/reference.exr"
  fi
}

# sweep NAME SCENE SAMPLERS FLAGS...: the msecurve run of an experiment, into OUT/NAME, against
# OUT/NAME/reference.exr (or OUT/REF_NAME/reference.exr).
sweep() {
  local name="$1" scene="$2" samplers="$3"
  shift 3
  # REFERENCES_ONLY=1: only the (slow, sampler-independent) references, made ahead of the sweeps.
  [[ -z "${REFERENCES_ONLY:-}" ]] || return 0
  # The untiled film-wide references (fpo, ccvt) optimise one set of W H spp points per seed
  # and spp (cached): they run in a sweep of their own, out/experiments/NAME/film-wide/, over
  # the spp whose film set holds at most FILM_MAX_POINTS points (default 65536: ~1 min of FPO).
  local tiled="" film="" s
  for s in ${samplers//,/ }; do
    case "$s" in fpo|ccvt) film+="${film:+,}$s" ;; *) tiled+="${tiled:+,}$s" ;; esac
  done
  local spp="${SPP:-1,2,4,8,16,32,64}"
  nice -n 10 "$TESSERA" msecurve --scene "$scene" --reference "$OUT/${REF_NAME:-$name}/reference.exr" \
    --samplers "$tiled" --seeds "${SEEDS:-4}" --spp "$spp" "$@" -o "$OUT/$name"
  echo "$name: $OUT/$name/report.html"
  column -t -s, "$OUT/$name/summary.csv" | cut -c1-140
  [[ -n "$film" && -n "${RES:-}" ]] || return 0
  local pixels=$(( ${RES%x*} * ${RES#*x} )) filmspp="" k
  for k in ${spp//,/ }; do
    (( pixels * k <= ${FILM_MAX_POINTS:-65536} )) && filmspp+="${filmspp:+,}$k"
  done
  [[ -n "$filmspp" ]] || { echo "$name: film-wide $film skipped (W H spp > FILM_MAX_POINTS)"; return 0; }
  # --report-spp names spp of the full sweep, which the film-wide one may lack: left out here.
  local flags=() skip=""
  for k in "$@"; do
    if [[ -n "$skip" ]]; then skip=""; elif [[ "$k" == --report-spp ]]; then skip=1
    elif [[ "$k" != --report-spp=* ]]; then flags+=("$k"); fi
  done
  nice -n 10 "$TESSERA" msecurve --scene "$scene" --reference "$OUT/${REF_NAME:-$name}/reference.exr" \
    --samplers "$film,sobol" --seeds "${SEEDS:-4}" --spp "$filmspp" "${flags[@]}" -o "$OUT/$name/film-wide"
  echo "$name (film-wide $film, spp $filmspp): $OUT/$name/film-wide/report.html"
  column -t -s, "$OUT/$name/film-wide/summary.csv" | cut -c1-140
}
