#!/usr/bin/env bash
# Configures and builds Voxflow into build/ (binaries in build/bin). Arguments
# name ninja targets (default: everything).
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE="${BUILD_TYPE:-RelWithDebInfo}" >/dev/null
ninja -C build "$@"  # targets: all by default
