#!/usr/bin/env bash
# Builds the fuzz targets (readers, glTF, workspaces, composite files) with clang (libFuzzer + ASan + UBSan) in
# build-fuzz/ and runs each for a few seconds on its seed corpus (fuzz/corpus/).
#   scripts/run-fuzz.sh            VOXFLOW_FUZZ_SECONDS=4 per target
#   VOXFLOW_FUZZ_SECONDS=600 scripts/run-fuzz.sh    a longer hunt
# A crash leaves its input in build-fuzz/fuzz/ (crash-*): make it a
# regression test.
set -euo pipefail
cd "$(dirname "$0")/.."
command -v clang++ >/dev/null || { echo "run-fuzz: clang++ is not installed; skipped"; exit 0; }
CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DVOXFLOW_BUILD_FUZZ=ON \
  -DVOXFLOW_BUILD_TESTS=OFF -DVOXFLOW_BUILD_EDITOR=OFF -DVOXFLOW_BUILD_BENCH=OFF \
  -DVOXFLOW_FUZZ_SECONDS="${VOXFLOW_FUZZ_SECONDS:-4}" >/dev/null
ninja -C build-fuzz fuzz_targets
# fuzz.dicom runs with the others: its findings are fixed, and the minutes of
# fuzzing after the last fix found nothing new (fuzz/findings/README.md).
cd build-fuzz/fuzz
if ! ctest -L fuzz --output-on-failure; then
  # Every finding again, last, so that a CI log (which keeps only its start
  # and end) shows it.
  bash ../../fuzz/report_findings.sh
  exit 1
fi
