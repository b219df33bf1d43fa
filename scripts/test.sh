#!/usr/bin/env bash
# The README's test command and CI (.ci/run): installs what is missing, then three stages:
#   release  release build and every test (ctest -j), then the embeddable-only configuration;
#   asan     a second build with ASan + UBSan (build-asan/, -O1, no benchmarks) and every test
#            under it, LeakSanitizer with tests/fuzz/lsan.supp for every test process;
#   fuzz     the four fuzz targets (build-fuzz/, clang): each seed corpus once, then a bounded
#            run of TESSERA_FUZZ_SECONDS (default 60) wall time in total, on both cores.
# TESSERA_CI_STAGES selects stages (default all three, "release asan fuzz"; any list selects
# some, e.g. "release" for a quick local check). Each stage prints its wall time and its CPU
# time (user + sys of everything it ran); docs/errors.md has the figures.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc 2>/dev/null || echo 2)
stages=${TESSERA_CI_STAGES:-release asan fuzz}
fuzz_seconds=${TESSERA_FUZZ_SECONDS:-60}
has_stage() { [[ " $stages " == *" $1 "* ]]; }

# CPU seconds of the finished children of this shell: bash's `times` (second line), run in
# this shell, not in $(...) or a pipe, whose subshell would report its own children.
timing=$(mktemp)
trap 'rm -f "$timing"' EXIT
cpu=0
read_cpu() {
  times >"$timing"
  cpu=$(awk 'NR == 2 { split($1, u, "m"); split($2, s, "m");
                       printf "%d", u[1] * 60 + u[2] + s[1] * 60 + s[2] }' "$timing")
}
stage_wall=0
stage_cpu=0
begin() { read_cpu; stage_wall=$SECONDS; stage_cpu=$cpu; echo "== test.sh: $1"; }
end() {
  read_cpu
  echo "== test.sh: $1 done in $((SECONDS - stage_wall)) s wall, $((cpu - stage_cpu)) s CPU"
}

bash scripts/setup-debian.sh

if has_stage release; then
  begin "release build and tests"
  bash scripts/build.sh
  ctest --test-dir build --output-on-failure -j "$jobs"
  # The embeddable-only configuration (tiling + samplers, no tools) builds and passes too.
  bash scripts/ci-embeddable.sh
  end "release"
fi

if has_stage asan; then
  begin "ASan/UBSan build and tests"
  # -O1: the sanitizers' recommended level, and a faster compile than the release -O3.
  cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
        -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" -DTESSERA_SANITIZE=ON \
        -DTESSERA_BUILD_BENCHMARKS=OFF >/dev/null
  cmake --build build-asan -j "$jobs"
  # Every test process (and the tessera command the CLI tests start) inherits these.
  # samplers_embed_install is left out: it builds and installs its own release configuration,
  # the same as in the release stage, without sanitizers.
  # Three passes, one ASAN_OPTIONS each (docs/errors.md):
  # 1. everything else, with ASan's default frame-pointer unwinder for allocation stacks;
  # 2. the tests that build tile sets (and the CGAL comparison): CGAL's triangulations allocate
  #    so often that recording the allocation stacks was half their time (10-100x the release
  #    build), so malloc_context_size=0 there -- every bad access and leak still fails the
  #    test, its report only lacks the allocation's stack (rerun the test without it to see);
  #    and the sanitizer build's tile-set tests build smaller sets (TESSERA_SANITIZED_TESTS);
  # 3. the tests that make OpenImageIO's PNG reader leak: lsan.supp's entry must see the
  #    reader's frame past libstdc++ (no frame pointers), so the slow unwinder, which would
  #    cost 5-8x more everywhere else.
  export LSAN_OPTIONS="suppressions=$PWD/tests/fuzz/lsan.supp:print_suppressions=0"
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
  # intercept_tls_get_addr=0: GCC 12's sanitizer runtime (up to GCC 13) takes a dynamic TLS
  # block at offset 16 of a page for a pre-2.25 glibc block with a header, records a garbage
  # range, and LeakSanitizer's tracer then dies at exit ("Tracer caught signal 11"), now and
  # then in a process that dlopens the image module (google/sanitizers#1322). The cost:
  # dynamic TLS is not scanned for pointers (a leak could only be reported falsely, not missed).
  asan="detect_leaks=1:abort_on_error=1:strict_string_checks=1:intercept_tls_get_addr=0"
  cgal='(Methods/)?TileSetBuild\..*|TilesetCli\..*|Fpo\.FlatTriangulationMatchesCgalBitForBit'
  png_leak='GltfValidation\.UndecodableImage|BadInput\.MessagesFromFilesStayOneLine|BadInput\.TilingAndSamplers'
  ASAN_OPTIONS="$asan" ctest --test-dir build-asan --output-on-failure -j "$jobs" --timeout 1800 \
      -E "^(samplers_embed_install|$cgal|$png_leak)\$"
  ASAN_OPTIONS="$asan:malloc_context_size=0" ctest --test-dir build-asan --output-on-failure \
      -j "$jobs" --timeout 1800 -R "^($cgal)\$"
  ASAN_OPTIONS="$asan:fast_unwind_on_malloc=0" ctest --test-dir build-asan --output-on-failure \
      -j "$jobs" --timeout 600 -R "^($png_leak)\$"
  end "asan"
fi

if has_stage fuzz; then
  begin "fuzz targets"
  cmake -S . -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ \
        -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" \
        -DTESSERA_BUILD_FUZZERS=ON \
        -DTESSERA_BUILD_POINTSETS=OFF -DTESSERA_BUILD_BENCHMARKS=OFF >/dev/null
  fuzzers="gltf packing pointset tileset"
  cmake --build build-fuzz -j "$jobs" --target fuzz_gltf_seeds $(printf 'fuzz_%s ' $fuzzers)
  # Regression: every seed once (one ctest per target).
  ctest --test-dir build-fuzz --output-on-failure -R '^fuzz_'
  # Bounded runs on fresh corpora (the seeds are read, new inputs go to a scratch folder):
  # fuzz_gltf on one core for the whole time, the three small readers in turn on the other.
  export LSAN_OPTIONS="suppressions=$PWD/tests/fuzz/lsan.supp"
  export ASAN_OPTIONS="fast_unwind_on_malloc=0"
  scratch=$(mktemp -d)
  trap 'rm -rf "$scratch" "$timing"' EXIT
  f=build-fuzz/tests/fuzz
  artifacts=$PWD/build-fuzz/artifacts  # crashing, leaking or slow inputs, kept for a look
  fuzz() {  # fuzz NAME SECONDS DICTIONARY|"" SEED-FOLDERS...
    local name=$1 seconds=$2 dict=${3:+-dict=$3}
    shift 3
    mkdir -p "$scratch/$name" "$artifacts"
    "$f/fuzz_$name" -max_total_time="$seconds" -rss_limit_mb=2048 -print_final_stats=1 $dict \
        -artifact_prefix="$artifacts/$name-" "$scratch/$name" "$@" 2>"$scratch/$name.log" ||
      { tail -50 "$scratch/$name.log"; echo "fuzz_$name: FAILED (the input is in $artifacts)"; return 1; }
  }
  fuzz gltf "$fuzz_seconds" tests/fuzz/gltf.dict "$f/seeds" &
  gltf_pid=$!
  third=$(( (fuzz_seconds + 2) / 3 ))
  small_ok=1
  fuzz packing "$third" "" data/packings tests/fuzz/packing_seeds &&
  fuzz pointset "$third" "" tests/fuzz/pointset_seeds &&
  fuzz tileset "$third" tests/fuzz/tileset.dict data/tilesets || small_ok=0
  gltf_ok=1
  wait "$gltf_pid" || gltf_ok=0
  [ "$small_ok" = 1 ] && [ "$gltf_ok" = 1 ] || exit 1
  for t in $fuzzers; do
    echo "fuzz_$t: $(grep -h 'stat::number_of_executed_units' "$scratch/$t.log" | awk '{print $2}') runs, no failure"
  done
  end "fuzz"
fi
