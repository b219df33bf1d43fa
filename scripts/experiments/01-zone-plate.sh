#!/usr/bin/env bash
# Experiment 1 (thesis 5.12-5.14): the zone plate z' sampled through each sampler and the
# film (tessera zoneplate, Lanczos a = 2 as in the thesis), measured against the analytic
# image: z' integrated against the same filter with the film's normalisation, by Gauss-Legendre
# quadrature (zoneplate_reference.py). Untiled against tiled FPO with several (C, nt) when
# the tiled samplers are built (ZP_SAMPLERS names them, e.g. with their parameters); the
# untiled fpo and ccvt only at the spp whose film set holds at most FILM_MAX_POINTS points.
# The rows go into the msecurve format, so `tessera msecurve merge` draws the plots and report.
#   bash scripts/experiments/01-zone-plate.sh     (RES=128x128 SEEDS=4 SPP=1,2,4,8,16,32)
source "$(dirname "$0")/common.sh"
RES="${RES:-128x128}"
SPP="${SPP:-1,2,4,8,16,32}"
SEEDS="${SEEDS:-4}"
name=zoneplate
dir="$OUT/$name"
runs="$dir/runs"
mkdir -p "$runs/crops"
# Tiled FPO with several (C, nt) on the image plane (Figure 5.14), by shipped set, relative to
# the repository (the script runs from there so that the names stay short).
cd "$ROOT"
variants=""
for set in fpo-c2-complete-nt16 fpo-c3-complete-nt64 fpo-c4-complete-nt64 fpo-c2-complete-nt256; do
  variants+=",fpo-tiled:image=data/tilesets/$set.tset"
done
samplers="$(available_samplers "${ZP_SAMPLERS:-$ALL_SAMPLERS,global-jitter$variants}")"
w="${RES%x*}" h="${RES#*x}"
ref="$dir/analytic.pfm"
[[ -f "$ref" ]] || "$PYTHON" "$ROOT/scripts/experiments/zoneplate_reference.py" \
  "$w" "$h" lanczos "$ref"
crop="$((w / 4))x$((h / 4))+0+$((h * 3 / 4))"   # the lower-left corner: the rings' centre
oiiotool "$ref" --cut "$crop" -d uint8 -o "$runs/crops/reference.png"
csv="$runs/curves.csv"
echo "sampler,spp,samples,seed,mse,relmse,time_s" > "$csv.tmp"
for s in ${samplers//,/ }; do
  for spp in ${SPP//,/ }; do
    # The untiled film-wide sets (fpo, ccvt: one optimised set of W H spp points per seed,
    # cached) only up to FILM_MAX_POINTS points (default 65536).
    if [[ $s == fpo || $s == ccvt ]] && (( w * h * spp > ${FILM_MAX_POINTS:-65536} )); then
      continue
    fi
    for ((seed = 0; seed < SEEDS; ++seed)); do
      img="$runs/img.exr"
      line="$(nice -n 10 "$TESSERA" zoneplate --sampler "$s" --spp "$spp" --seed "$seed" \
        --res "$RES" --filter lanczos -o "$img" 2>/dev/null)"
      t="$(sed -n 's/.*, \([0-9.]*\) s$/\1/p' <<<"$line")"
      read -r mse rel < <("$TESSERA" mse "$img" "$ref" --json |
        "$PYTHON" -c 'import json,sys; d=json.load(sys.stdin); print(repr(d["mse"]), repr(d["relmse"]))')
      echo "$s,$spp,$spp,$seed,$mse,$rel,$t" >> "$csv.tmp"
      [[ $seed -eq 0 ]] && oiiotool "$img" --cut "$crop" -d uint8 -o "$runs/crops/${s//[^A-Za-z0-9._-]/_}-$spp.png"
    done
    echo "zone plate: $s $spp spp done" >&2
  done
done
# The film-wide samplers ran at fewer spp: they get a sweep of their own (with sobol beside
# them), out/experiments/zoneplate/film-wide/, since a merge needs every (sampler, spp, seed).
film="" tiled="" filmspp=""
for s in ${samplers//,/ }; do
  case "$s" in fpo|ccvt) film+="${film:+,}$s" ;; *) tiled+="${tiled:+,}$s" ;; esac
done
for spp in ${SPP//,/ }; do (( w * h * spp <= ${FILM_MAX_POINTS:-65536} )) && filmspp+="${filmspp:+,}$spp"; done
awk -F, 'NR == 1 || ($1 != "fpo" && $1 != "ccvt")' "$csv.tmp" > "$csv"
write_sweep() {  # DIR SAMPLERS SPP
  local last="${3##*,}" first="${3%%,*}"
  cat > "$1/sweep.txt" <<EOT
# made by scripts/experiments/01-zone-plate.sh (tessera zoneplate + tessera mse)
scene: zone plate z' omega_max 4*sqrt(2) lambda_max sqrt(2)
scene_name: zone plate
reference: $ref (Gauss-Legendre quadrature of z' against the Lanczos filter)
samplers: $2
spp: $3
seeds: $SEEDS
seed_base: 0
render: tessera zoneplate --res $RES --filter lanczos
x_axis: samples per pixel
metric: MSE and relMSE over R,G,B, relMSE epsilon 0.01
noise_floor_mse: 0
noise_floor_relmse: 0
noise_floor_from: none (analytic reference)
report_spp: $([[ $first == "$last" ]] && echo "$last" || echo "$first,$last")
shard: 1/1
EOT
}
write_sweep "$runs" "$tiled" "$SPP"
"$TESSERA" msecurve merge "$runs" -o "$dir"
column -t -s, "$dir/summary.csv" | cut -c1-140
if [[ -n "$film" && -n "$filmspp" ]] && available_samplers sobol >/dev/null; then
  fruns="$dir/film-wide/runs"
  mkdir -p "$fruns/crops"
  awk -F, -v spp=",$filmspp," 'NR == 1 || (($1 == "fpo" || $1 == "ccvt" || $1 == "sobol") && index(spp, "," $2 ","))' \
    "$csv.tmp" > "$fruns/curves.csv"
  cp "$runs/crops/reference.png" "$fruns/crops/"
  for s in ${film//,/ } sobol; do cp "$runs/crops/$s-"*.png "$fruns/crops/" 2>/dev/null || true; done
  write_sweep "$fruns" "$film,sobol" "$filmspp"
  "$TESSERA" msecurve merge "$fruns" -o "$dir/film-wide"
  echo "zone plate (film-wide $film, spp $filmspp): $dir/film-wide/report.html"
  column -t -s, "$dir/film-wide/summary.csv" | cut -c1-140
fi
rm -f "$csv.tmp"
