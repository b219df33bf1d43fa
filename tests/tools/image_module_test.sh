#!/usr/bin/env bash
# The image module (imageio/, docs/startup.md): commands that write no image do not load
# OpenImageIO; the module is found beside the command and in the installed layout
# (cmake --install); without it, or with a broken one, an image command fails with one
# `tessera: ...` line and leaves no output, and render fails before rendering.
# Usage: image_module_test.sh TESSERA BUILD_DIR WORK_DIR
set -euo pipefail
tool=$1
build=$2
work=$3
rm -rf "$work"
mkdir -p "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }

room="$(dirname "$0")/../renderer/data/room.gltf"
# 1. No OpenImageIO in commands without images; loaded when an image is written, but for EXR
#    (OpenEXR in the command itself).
LD_DEBUG=files "$tool" render "$room" --spp 1 --res 8x8 -o "$work/e.exr" 2>"$work/ld.txt" >/dev/null
! grep -q 'libOpenImageIO\|tessera-imageio' "$work/ld.txt" || fail "render -o .exr loads OpenImageIO"
test -s "$work/e.exr" || fail "no EXR written"
LD_DEBUG=files "$tool" samplers list >/dev/null 2>"$work/ld.txt"
! grep -q 'libOpenImageIO' "$work/ld.txt" || fail "samplers list loads OpenImageIO"
LD_DEBUG=files "$tool" points gen -m jitter -n 16 -o "$work/a.txt" -q 2>"$work/ld.txt"
! grep -q 'libOpenImageIO' "$work/ld.txt" || fail "points gen without --png loads OpenImageIO"
LD_DEBUG=files "$tool" points gen -m jitter -n 16 -o "$work/a.txt" --png "$work/a.png" -q \
    2>"$work/ld.txt"
grep -q 'tessera-imageio.so' "$work/ld.txt" || fail "points gen --png did not load the module"
test -s "$work/a.png" || fail "no picture written"

# 2. The installed layout: bin/tessera finds <libdir>/tessera/tessera-imageio.so.
cmake --install "$build" --prefix "$work/prefix" >"$work/install.log" 2>&1 ||
    { cat "$work/install.log"; fail "cmake --install"; }
module=$(find "$work/prefix" -name tessera-imageio.so)
test -n "$module" || fail "module not installed"
"$work/prefix/bin/tessera" points gen -m jitter -n 16 -o "$work/b.txt" --png "$work/b.png" -q
cmp "$work/a.png" "$work/b.png" || fail "installed command wrote a different picture"

# 3. A command without its module: one line, exit 1, no picture, no temporary left behind.
mkdir -p "$work/alone"
cp "$tool" "$work/alone/tessera"
"$work/alone/tessera" samplers list >/dev/null || fail "samplers list needs the module"
check_error() {  # name of the case, file that must not exist, command...
    local name=$1 absent=$2
    shift 2
    if "$@" >/dev/null 2>"$work/err.txt"; then fail "$name: succeeded"; fi
    test "$(wc -l <"$work/err.txt")" = 1 || { cat "$work/err.txt"; fail "$name: not one line"; }
    grep -q '^tessera: .*image module' "$work/err.txt" || { cat "$work/err.txt"; fail "$name"; }
    test ! -e "$absent" || fail "$name: $absent written"
    ! ls "$(dirname "$absent")" | grep -q tmp || fail "$name: temporary file left"
}
mkdir -p "$work/out"
check_error "missing module, --png" "$work/out/c.png" \
    "$work/alone/tessera" points gen -m jitter -n 16 -o "$work/out/c.txt" --png "$work/out/c.png" -q
check_error "missing module, render" "$work/out/r.png" \
    "$work/alone/tessera" render "$room" --spp 1 --res 8x8 -o "$work/out/r.exr" -o "$work/out/r.png"
test ! -e "$work/out/r.exr" || fail "missing module, render: rendered before failing"
grep -q 'not found (looked in' "$work/err.txt" || fail "the message does not say where it looked"
"$work/alone/tessera" render "$room" --spp 1 --res 8x8 -o "$work/out/s.exr" >/dev/null 2>&1 ||
    fail "render -o .exr needs the module"
test -s "$work/out/s.exr" || fail "render -o .exr without the module wrote nothing"
# A file that is not the module.
echo "not a shared object" >"$work/alone/tessera-imageio.so"
check_error "broken module" "$work/out/d.png" \
    "$work/alone/tessera" points gen -m jitter -n 16 -o "$work/out/d.txt" --png "$work/out/d.png" -q
echo "image module OK"
