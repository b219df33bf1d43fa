#!/usr/bin/env bash
# Start-up time of the tessera command, before and after, side by side in one run
# (docs/startup.md). Builds the `tessera` target of a base revision (default: main) from
# `git archive` into build-startup-base/ (ccache makes rebuilds cheap), then runs every command
# of bench/startup_timing.py alternately with the base and the current build (build/tools/
# tessera, built by scripts/build.sh) and prints medians of CPU and wall time.
#
# Usage: bench/startup.sh [--base REV] [--base-bin PATH] [--runs N]
#   --base REV       revision to compare against (default main)
#   --base-bin PATH  use this tessera binary as the base instead of building one
#   --runs N         runs per command and binary (default 50)
set -euo pipefail
cd "$(dirname "$0")/.."
base=main
base_bin=
runs=50
while [ $# -gt 0 ]; do
    case $1 in
        --base) base=$2; shift 2 ;;
        --base-bin) base_bin=$2; shift 2 ;;
        --runs) runs=$2; shift 2 ;;
        *) echo "startup.sh: unknown argument $1" >&2; exit 2 ;;
    esac
done
new_bin=build/tools/tessera
[ -x "$new_bin" ] || { echo "startup.sh: $new_bin missing: run scripts/build.sh" >&2; exit 1; }

if [ -z "$base_bin" ]; then
    dir=build-startup-base
    rev=$(git rev-parse "$base")
    if [ "$(cat "$dir/rev" 2>/dev/null)" != "$rev" ]; then
        echo "building tessera at $base ($rev) in $dir ..." >&2
        rm -rf "$dir/src"
        mkdir -p "$dir/src"
        git archive "$rev" | tar -x -C "$dir/src"
        cmake -S "$dir/src" -B "$dir/build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
              -DTESSERA_BUILD_TESTS=OFF -DTESSERA_BUILD_BENCHMARKS=OFF >"$dir/build.log" 2>&1 ||
            { cat "$dir/build.log" >&2; exit 1; }
        # The module target exists from this change on; older revisions have none.
        targets=tessera
        if grep -q tessera_imageio_module "$dir/build/build.ninja"; then
            targets="tessera tessera_imageio_module"
        fi
        nice -n 10 cmake --build "$dir/build" -j 2 --target $targets >>"$dir/build.log" 2>&1 ||
            { tail -30 "$dir/build.log" >&2; exit 1; }
        echo "$rev" >"$dir/rev"
    fi
    base_bin=$dir/build/tools/tessera
fi
exec python3 bench/startup_timing.py --base "$base_bin" --new "$new_bin" --runs "$runs"
