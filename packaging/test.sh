#!/usr/bin/env bash
# Installs what is missing, builds everything and runs the whole test suite.
# This is the README's second command; .ci/run calls it.
set -euo pipefail
cd "$(dirname "$0")/.."
bash packaging/install-deps.sh
# Explicit: the demo command configures the same build without tests.
cmake --preset release -DMOTIONDIFF_BUILD_TESTS=ON -DMOTIONDIFF_BUILD_BENCH=ON
cmake --build --preset release
# GUI tests draw the 3D view: run the suite under a virtual X server.
xvfb-run -a -s "-screen 0 1920x1080x24" ctest --preset release -j "$(nproc)"

# The core and CLI suite again under AddressSanitizer + UBSan (the asan
# preset: GUI and benchmarks off). Any sanitizer report fails the run
# (-fno-sanitize-recover=undefined; ASan aborts on its first error).
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
cmake --preset asan
cmake --build --preset asan
# Left out under ASan (both still run in the release suite above):
# - Ranking.CancellationStopsAllWorkersQuickly asserts a wall-clock stop
#   latency (< 100 ms); ASan's 2-3x slowdown alone breaks it (158 ms measured),
#   so under ASan it tests the sanitizer, not the code.
# - Identification.ReproducesTheIndependentBaselineOnTheChaChaPool runs the
#   whole leave-one-out identification over the 8 shared Cha-cha takes: 174 s
#   under ASan on the 2-core box (it passed, ASan-clean), 3/4 of the asan ctest
#   time, for code the smaller Identification.* tests already cover under ASan.
ASAN_EXCLUDE='^(Ranking\.CancellationStopsAllWorkersQuickly|Identification\.ReproducesTheIndependentBaselineOnTheChaChaPool)$'
ctest --preset asan -j "$(nproc)" -E "$ASAN_EXCLUDE"

# The libFuzzer targets (clang), each for a fixed, seeded number of runs over
# the seed corpus (tests/fuzz/CMakeLists.txt). Long runs: docs/fuzzing.md.
cmake --preset fuzz
cmake --build --preset fuzz --target fuzz_c3d fuzz_trc fuzz_bvh
ctest --preset fuzz -j "$(nproc)"
