#!/usr/bin/env bash
# The test command: installs the dependencies, builds, fetches the real
# volumes the tests use (tests that need them skip with a message when the
# fetch is impossible), and runs every test (unit, gl, cli, editor).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
bash scripts/fetch-data.sh || echo "run-tests: could not fetch the real data; tests that need it will be skipped"
(cd build && ctest --output-on-failure -j"$(nproc)" "$@")
# The reader fuzz targets: a clang build of the readers alone, a few seconds
# each on the seed corpora (fuzz/corpus); VOXFLOW_SKIP_FUZZ=1 skips them.
if [ -z "${VOXFLOW_SKIP_FUZZ:-}" ] && [ $# -eq 0 ]; then bash scripts/run-fuzz.sh; fi
