#!/usr/bin/env bash
# Configures and builds the AddressSanitizer + UndefinedBehaviorSanitizer
# build into build-asan/ (binaries in build-asan/bin): what the unit, CLI,
# robustness and fuzz-seed tests need, without the editor, the benchmarks and
# the GL tests. Any finding stops the program (-fno-sanitize-recover; the
# test run sets halt_on_error), so a finding fails its test. Arguments name
# ninja targets (default: everything configured).
set -euo pipefail
cd "$(dirname "$0")/.."
flags="-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"
# -O1 -g1: what ASan needs for useful reports (line tables), at a fraction of
# the compile time of -O2 -g; no editor, benchmarks, GL tests or Python.
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=None \
  -DVOXFLOW_BUILD_EDITOR=OFF -DVOXFLOW_BUILD_BENCH=OFF -DVOXFLOW_BUILD_GL_TESTS=OFF -DVOXFLOW_BUILD_PYTHON=OFF \
  -DCMAKE_CXX_FLAGS="-O1 -g1 $flags" -DCMAKE_EXE_LINKER_FLAGS="$flags" \
  -DCMAKE_SHARED_LINKER_FLAGS="$flags" -DCMAKE_MODULE_LINKER_FLAGS="$flags" >/dev/null
ninja -C build-asan "$@"
