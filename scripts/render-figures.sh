#!/usr/bin/env bash
# The main job: installs the dependencies, builds, fetches the real volumes
# and renders every workspace in workspaces/ headlessly to PNG in renders/
# (or the folder given as the first argument). The workspaces on real data
# (ct-head-*, dicom-mr-*, mri-dvr, fmri-motion, cine-heart-edges,
# cine-heart-difference) need scripts/fetch-data.sh to have succeeded.
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-renders}"
bash scripts/install-deps.sh
bash scripts/build.sh voxflow
bash scripts/fetch-data.sh || echo "render-figures: could not fetch the real data; workspaces that need it will fail"
mkdir -p "$out"
status=0
for ws in workspaces/*.json; do
  name=$(basename "$ws" .json)
  echo "== $ws"
  if ! build/bin/voxflow render "$ws" --out "$out/$name"; then
    echo "render-figures: $ws failed" >&2
    status=1
  fi
done
echo "render-figures: images are in $(cd "$out" && pwd)"
exit $status
