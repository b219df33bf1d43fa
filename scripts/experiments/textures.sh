#!/usr/bin/env bash
# Issue 11's evidence for tiled textures (docs/textures.md): texture tile sets from the shipped
# exemplars, syntheses like thesis Figures 3.4-3.6, seam visibility and repetition measures,
# texture memory of a pruned set, the build time of a C = 4 complete set of 64 x 64 tiles,
# and the grazing-view filtering comparison. Outputs into docs/images/textures/ and
# out/textures/ (the measure lines: out/textures/measures.txt). A few minutes on two cores.
set -euo pipefail
cd "$(dirname "$0")/../.."
T=${TESSERA:-build/tools/tessera}
E=data/exemplars
O=out/textures
I=docs/images/textures
mkdir -p "$O" "$I"
M="$O/measures.txt"
: > "$M"
log() { echo "$@" | tee -a "$M"; }

# 1. Stationary tile sets C = 2, 3, 4 from one exemplar (64 x 64 tiles), deterministic against
#    stochastic tilings of the same tiles (Figures 3.4, 3.5): 10 x 10-tile cut-outs.
for C in 2 3 4; do
  log "== stone33, C = $C, complete"
  "$T" texture build --exemplar $E/stone33.png --colors $C --set complete --tile-size 64 \
      --seed 1 -o "$O/stone_c$C" | tee -a "$M"
  for method in deterministic stochastic; do
    "$T" texture synth "$O/stone_c$C" --method $method --size 10x10 --seed 1 \
        -o "$O/stone-c$C-$method.png" > /dev/null
    log "-- $method, 20 x 20 tiles"
    "$T" texture synth "$O/stone_c$C" --method $method --size 20x20 --seed 1 --measure \
        -o "$O/stone-c$C-$method-20.png" | tail -3 | tee -a "$M"
    log "-- $method, 20 x 20 window at (123456, 654321) of a 10^6 x 10^6 tiling"
    "$T" texture synth "$O/stone_c$C" --method $method --size 20x20 --seed 1 --measure \
        --tiling 1000000x1000000 --origin 123456,654321 \
        -o "$O/stone-c$C-$method-window.png" | tail -3 | tee -a "$M"
  done
done
oiiotool "$O/stone-c2-stochastic.png" "$O/stone-c2-deterministic.png" --mosaic 2x1 \
    --quality 88 -o "$I/figure-3.4-stone-c2.jpg"
oiiotool "$O/stone-c3-stochastic.png" "$O/stone-c3-deterministic.png" \
    "$O/stone-c4-stochastic.png" "$O/stone-c4-deterministic.png" --mosaic 2x2 \
    --quality 88 -o "$I/figure-3.5-stone-c3-c4.jpg"
# The packing texture and its cuts (sources.png: corner patches grey, cover patch white).
oiiotool "$O/stone_c2/tiles.png" "$O/stone_c2/sources.png" --mosaic 2x1 -o "$I/stone-c2-packing.png"

# 2. Two exemplars (round robin: colour 0 stone, colour 1 walnut; cover patches drawn from the
#    corners), C = 2.
log "== stone33 + walnut, C = 2, complete"
"$T" texture build --exemplar $E/stone33.png --exemplar $E/walnut.png --colors 2 \
    --set complete --tile-size 64 --seed 1 -o "$O/two_c2" | tee -a "$M"
for method in deterministic stochastic; do
  "$T" texture synth "$O/two_c2" --method $method --size 10x10 -o "$O/two-c2-$method.png" > /dev/null
done
oiiotool "$O/two-c2-stochastic.png" "$O/two-c2-deterministic.png" --mosaic 2x1 --quality 88 \
    -o "$I/two-exemplars-c2.jpg"

# 3. Seam visibility: the minimum-error cut against a plain alpha blend of the same cover
#    patches, and the tile borders of unmatched (random) arrangements.
log "== seams, stone33 C = 3: cut / alpha blend / unmatched tiles"
"$T" texture build --exemplar $E/stone33.png --colors 3 --set complete --tile-size 64 \
    --seed 1 --merge blend -o "$O/stone_c3_blend" > /dev/null
"$T" texture synth "$O/stone_c3_blend" --method deterministic --size 20x20 --measure \
    -o "$O/stone-c3-blend-20.png" | sed -n 2p | sed 's/^/blend: /' | tee -a "$M"
"$T" texture synth "$O/stone_c3" --method unmatched --size 20x20 --measure \
    -o "$O/stone-c3-unmatched-20.png" | sed -n 2p | sed 's/^/unmatched: /' | tee -a "$M"
oiiotool "$O/stone-c3-deterministic-20.png" --cut 0,0,319,319 "$O/stone-c3-blend-20.png" \
    --cut 0,0,319,319 "$O/stone-c3-unmatched-20.png" --cut 0,0,319,319 --mosaic 3x1 \
    --quality 88 -o "$I/seams-cut-blend-unmatched.jpg"

# 4. A globally varying texture (Figure 3.6): four exemplars on a colour ramp from left to
#    right (rho), C = 4, the pruned set of the colour pairs the ramp never lets meet.
oiiotool --pattern fill:left=0,0,0:right=1,1,1 256x32 3 -o "$O/rho-ramp.png"
log "== globally varying: stone33, ground1, pink_marble, walnut on a ramp, C = 4"
"$T" texture build --exemplar $E/stone33.png --exemplar $E/ground1.png \
    --exemplar $E/pink_marble.png --exemplar $E/walnut.png --colors 4 --set pruned \
    --rho "$O/rho-ramp.png" --size 24x8 --tile-size 48 --seed 1 -o "$O/ramp_pruned" | tee -a "$M"
"$T" texture build --exemplar $E/stone33.png --exemplar $E/ground1.png \
    --exemplar $E/pink_marble.png --exemplar $E/walnut.png --colors 4 --set complete \
    --tile-size 48 --seed 1 -o "$O/ramp_complete" | tee -a "$M"
"$T" texture synth "$O/ramp_pruned" --method semistochastic --rho "$O/rho-ramp.png" \
    --size 24x8 --seed 2 -o "$O/figure-3.6-ramp-pruned.png" | tee -a "$M"
oiiotool "$O/figure-3.6-ramp-pruned.png" --quality 88 -o "$I/figure-3.6-ramp-pruned.jpg"
for d in ramp_pruned ramp_complete; do
  log "memory $d: $(python3 -c "import json,sys; j=json.load(open('$O/$d/tiles.json')); t=j['tileSize']; print(j['tiles'], 'tiles,', j['width'], 'x', j['height'], 'layout =', j['width']*t, 'x', j['height']*t, 'texels =', round(j['width']*t*j['height']*t*3/1024), 'KiB RGB8 (x 4/3 with MIP levels)')")"
done

# 4b. Filtering of pruned packings (semi-stochastic ramp tilings): the ramp's pruned set, the
#     same exemplars' complete set, and a stationary pruned set of stone33 (docs/textures.md,
#     "Layouts and the pruned-set packing"), each against separately stored tiles.
"$T" texture build --exemplar $E/stone33.png --colors 4 --set pruned --pairs 0-3 \
    --tile-size 48 --seed 1 -o "$O/stone_pruned" | tee -a "$M"
for d in ramp_pruned ramp_complete stone_pruned; do
  log "== filtering $d, semi-stochastic ramp, 320 x 180, 256-sample reference"
  "$T" texture filtering "$O/$d" --rho "$O/rho-ramp.png" --res 320x180 --ref-spp 256 \
      -o "$O/filtering-$d" | tee -a "$M"
done
python3 scripts/experiments/deterministic_repetition.py | tee -a "$M"

# 5. The C = 4 complete build time (64 x 64 tiles), as the build prints it.
log "== build time, C = 4 complete, 64 x 64 tiles (see the stone_c4 line above)"

# 6. Filtering: packing texture against separately stored tiles on a grazing view.
log "== filtering, stone33 C = 3, 480 x 270, 1024-sample reference"
"$T" texture filtering "$O/stone_c3" --res 480x270 --ref-spp 1024 -o "$O/filtering" | tee -a "$M"
oiiotool "$O/filtering-reference.png" "$O/filtering-packing.png" "$O/filtering-separate.png" \
    --mosaic 1x3 --quality 90 -o "$I/filtering-comparison.jpg"
echo "measures: $M; pictures: $I/"
