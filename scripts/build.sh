#!/usr/bin/env bash
# Configures and builds Voxflow into build/ (binaries in build/bin). Arguments
# name ninja targets (default: everything).
set -euo pipefail
cd "$(dirname "$0")/.."
# The Python module is built for Debian's interpreter (where python3-numpy and
# python3-pytest live), even when another python3 comes first on PATH.
python=()
[ -x /usr/bin/python3 ] && python=(-DPython3_EXECUTABLE=/usr/bin/python3)
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE="${BUILD_TYPE:-RelWithDebInfo}" "${python[@]}" >/dev/null
ninja -C build "$@"  # targets: all by default
