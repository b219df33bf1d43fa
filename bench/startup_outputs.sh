#!/usr/bin/env bash
# The image module must not change a single output: runs image-writing and image-reading
# commands with two tessera binaries (before / after, e.g. the base bench/startup.sh built)
# and compares what they write. PNG and text: byte for byte (cmp). EXR: the pixels exactly
# (idiff -fail 0 -failpercent 0) and the header, all but the two fields that record when and
# how long (DateTime, tessera:renderSeconds).
# Usage: bench/startup_outputs.sh BASE_TESSERA NEW_TESSERA
set -euo pipefail
cd "$(dirname "$0")/.."
base=$(realpath "$1")
new=$(realpath "$2")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
room=tests/renderer/data/room.gltf
# label | arguments ({o} is the output directory) | files it writes
cases=(
  "render exr+png+aovs|render $room --spp 4 --res 64x48 --aovs -o {o}/r.exr -o {o}/r.png|r.exr r.png"
  "render textured glTF|render scenes/BoxTextured/BoxTextured.gltf --spp 2 --res 48x48 -o {o}/t.exr -o {o}/t.png|t.exr t.png"
  "render corner-tiled texture|render scenes/corner-tiled-ground/corner_tiled_ground.gltf --spp 1 --res 48x32 -o {o}/c.png|c.png"
  "render --envmap (EXR read)|render $room --spp 2 --res 32x24 --envmap tests/renderer/references/room-ao.exr -o {o}/e.exr|e.exr"
  "zoneplate|zoneplate --spp 2 --res 64x64 -o {o}/z.png|z.png"
  "points gen --png|points gen -m jitter -n 512 -o {o}/p.txt --png {o}/p.png -q|p.txt p.png"
  "tiling image|tiling image --colors 3 --method deterministic --size 6x6 -o {o}/ti.png|ti.png"
  "tileset image|tileset image data/tilesets/fpo-c2-complete-nt64.tset --tile-pixels 32 -o {o}/ts.png|ts.png"
  "texture synth|texture synth scenes/corner-tiled-ground/tiles --method deterministic --size 3x2 -o {o}/sy.png|sy.png"
  "samplers sets --plot|samplers sets --sampler fpo-tiled --max-n 8 --plot {o}/sp.png|sp.png"
  "mse (EXR read)|mse tests/renderer/references/room-ao.exr tests/renderer/references/room-ao.exr|"
)
status=0
run_case() {  # label args files
    local label=$1 args=$2 files=$3 k bin
    for k in base new; do
        bin=$base
        [ $k = new ] && bin=$new
        mkdir -p "$work/$k"
        # shellcheck disable=SC2086
        "$bin" ${args//\{o\}/$work/$k} >"$work/$k/stdout" 2>"$work/$k/stderr" ||
            { echo "FAIL $label ($k): $(tail -1 "$work/$k/stderr")"; status=1; return; }
    done
    local ok=1 f
    for f in $files; do
        case $f in
            *.exr)
                idiff -fail 0 -failpercent 0 "$work/base/$f" "$work/new/$f" >/dev/null || ok=0
                diff <(oiiotool --info -v "$work/base/$f" | grep -v -e DateTime -e renderSeconds -e "^Reading" -e "$work") \
                     <(oiiotool --info -v "$work/new/$f" | grep -v -e DateTime -e renderSeconds -e "^Reading" -e "$work") \
                     >/dev/null || ok=0 ;;
            *) cmp -s "$work/base/$f" "$work/new/$f" || ok=0 ;;
        esac
    done
    # Standard output too, where it carries no time.
    if ! grep -q -e ' s[,)]' -e ' s$' -e 'M samples/s' "$work/base/stdout"; then
        cmp -s <(sed "s|$work/base|O|g" "$work/base/stdout") <(sed "s|$work/new|O|g" "$work/new/stdout") || ok=0
    fi
    if [ $ok = 1 ]; then echo "same  $label ($files)"; else echo "DIFFERENT $label"; status=1; fi
}
for c in "${cases[@]}"; do
    IFS='|' read -r label args files <<<"$c"
    run_case "$label" "$args" "$files"
done
# Plots (text through FreeType) and the spectrum picture of the same point file.
run_case "points stats plots" \
    "points stats $work/base/p.txt --spectrum {o}/s.png --rdf {o}/rdf.png --radial {o}/rad.png --anisotropy {o}/an.png" \
    "s.png rdf.png rad.png an.png"
exit $status
