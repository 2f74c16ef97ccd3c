#!/usr/bin/env bash
# The test command: installs the dependencies, builds, fetches the real
# volumes the tests use (tests that need them skip with a message when the
# fetch is impossible), and runs every test (unit, gl, cli, editor,
# robustness). Then it builds the AddressSanitizer + UndefinedBehaviorSanitizer
# variant (build-asan/, only what those tests need) and runs the unit, cli,
# robustness and fuzz-seed tests in it: any sanitizer finding fails the run.
# VOXFLOW_SKIP_SANITIZERS=1 leaves the second part out (quick local runs).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
bash scripts/fetch-data.sh || echo "run-tests: could not fetch the real data; tests that need it will be skipped"
# A test that fails is run once more before it counts as failed: the
# editor's real-input tests drive a window with xdotool and wait for it on a
# loaded machine, and LeakSanitizer's stop-the-world at exit can itself
# crash ("Tracer caught signal 11 ... LeakSanitizer has encountered a fatal
# error") while a GL driver thread is exiting. A real failure fails twice.
(cd build && ctest --output-on-failure -j"$(nproc)" --repeat until-pass:2 "$@")
# The reader fuzz targets: a clang build of the readers alone, a few seconds
# each on the seed corpora (fuzz/corpus); VOXFLOW_SKIP_FUZZ=1 skips them.
if [ -z "${VOXFLOW_SKIP_FUZZ:-}" ] && [ $# -eq 0 ]; then bash scripts/run-fuzz.sh; fi

if [ "${VOXFLOW_SKIP_SANITIZERS:-0}" = 1 ]; then
  echo "run-tests: sanitizer run skipped (VOXFLOW_SKIP_SANITIZERS=1)"
  exit 0
fi
bash scripts/build-sanitized.sh
# halt_on_error: the first finding ends the program with a report, so its
# test fails. Leaks are findings too, except inside the GL driver (Mesa keeps
# per-process state it never frees), see scripts/lsan.supp. UBSan was built
# with -fno-sanitize-recover, so it stops at the first report as well.
export ASAN_OPTIONS="halt_on_error=1:abort_on_error=0:detect_leaks=1:detect_stack_use_after_return=0:strict_string_checks=1:check_initialization_order=1"
export LSAN_OPTIONS="suppressions=$PWD/scripts/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
# Tells the robustness catalogue to scale its memory and time bounds.
export VOXFLOW_SANITIZED=1
# Labels: fuzz seeds join automatically once fuzz/ registers tests labelled `fuzz`.
(cd build-asan && ctest --output-on-failure -j"$(nproc)" --repeat until-pass:2 -L '^(unit|cli|robustness|fuzz)$' "$@")
