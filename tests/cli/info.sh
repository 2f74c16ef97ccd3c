# `voxflow info` describes volume files as JSON.
source "$(dirname "$0")/lib.sh"
DATA="${VOXFLOW_DATA_DIR:-$SRC/data-cache}"
expect 1 "missing file" -- "$VOXFLOW" info "$TMP/none.nii.gz"
expect 2 "no file" -- "$VOXFLOW" info
if [ -f "$DATA/mri/ch2.nii.gz" ]; then
  expect 0 "info ch2.nii.gz" -- "$VOXFLOW" info "$DATA/mri/ch2.nii.gz"
  python3 - "$TMP/out" <<'PY' || failures=$((failures + 1))
import json, sys
j = json.load(open(sys.argv[1]))
assert j["dimensions"] == [181, 217, 181], j
assert j["timesteps"] == 1 and j["voxel_type"] == "uint8", j
assert {"spacing", "min", "max"} <= j.keys(), j
print("ok: info fields of ch2.nii.gz")
PY
else
  echo "SKIP: $DATA/mri/ch2.nii.gz is missing (run scripts/fetch-data.sh)"
fi
if [ -f "$DATA/fmri/example4d.nii.gz" ]; then
  expect 0 "info example4d.nii.gz" -- "$VOXFLOW" info "$DATA/fmri/example4d.nii.gz"
  contains "$TMP/out" '"timesteps": 2' "4D file has 2 time steps"
fi
finish
