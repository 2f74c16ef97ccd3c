#!/usr/bin/env bash
# Renders every workspace at 128x128 into workspace_pictures/<workspace>/ with
# the voxflow given (the build of the commit whose pictures are the
# reference): make_workspace_pictures.sh path/to/voxflow. Run it from a
# checkout with data-cache/ fetched, and look at the pictures.
set -euo pipefail
VOXFLOW="$(realpath "$1")"
here="$(cd "$(dirname "$0")/.." && pwd)"
src="$(cd "$here/../.." && pwd)"
for ws in "$src"/workspaces/*.json; do
  name=$(basename "$ws" .json)
  rm -rf "$here/workspace_pictures/$name"
  "$VOXFLOW" render "$ws" --size 128x128 --out "$here/workspace_pictures/$name" >/dev/null
done
