# Class 5: errors that escaped or named the wrong thing. A link's "both":
# "yes" is a located problem, not a bare json.exception; `info` prints valid
# JSON whatever bytes a NIfTI description or a file name holds; a camera eye
# of 1e30 is called out of reach, not "up vector parallel to the view".
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

python3 - "$TMP" <<'PY'
import struct, sys
tmp = sys.argv[1]
open(f"{tmp}/both-yes.json", "w").write('''{"format": "voxflow-workspace", "version": 1,
 "processors": [{"id": "a", "type": "RayCaster"}, {"id": "b", "type": "RayCaster"}],
 "links": [{"from": "a.camera", "to": "b.camera", "both": "yes"}]}''')
open(f"{tmp}/far-eye.json", "w").write('''{"format": "voxflow-workspace", "version": 1,
 "processors": [{"id": "raycaster", "type": "RayCaster",
                 "properties": {"camera": {"eye": [0, 0, 1e30], "center": [0, 0, 0], "up": [0, 1, 0]}}}]}''')

def nifti(path, description):
    # A valid 2x2x2 uint8 NIfTI-1 file (.nii): 348-byte header, 4 bytes of
    # extension flags, 8 voxels.
    h = bytearray(348)
    struct.pack_into("<i", h, 0, 348)
    struct.pack_into("<8h", h, 40, 3, 2, 2, 2, 1, 1, 1, 1)
    struct.pack_into("<hh", h, 70, 2, 8)                 # datatype uint8, bitpix
    struct.pack_into("<8f", h, 76, 1, 1, 1, 1, 0, 0, 0, 0)  # pixdim (mm)
    struct.pack_into("<f", h, 108, 352.0)                # vox_offset
    struct.pack_into("<f", h, 112, 1.0)                  # scl_slope
    h[148:148 + len(description)] = description
    h[344:348] = b"n+1\0"
    open(path, "wb").write(bytes(h) + b"\0\0\0\0" + bytes(range(8)))
nifti(f"{tmp}/latin1-description.nii", b"scanned at the H\xf4pital Saint-Louis")
nifti(f"{tmp}/plain.nii", b"plain")
PY
# A file name with a Latin-1 byte (0xE9, not UTF-8).
cp "$TMP/plain.nii" "$TMP/caf"$'\xe9'".nii"

refused 1 100 10 "validate a link whose \"both\" is \"yes\"" -- "$VOXFLOW" validate "$TMP/both-yes.json"
contains "$TMP/err" "both-yes.json:/links/0/both: \"both\" must be true or false, not a string" "a located problem"
if grep -q "json.exception" "$TMP/err"; then
  echo "FAIL: a bare json.exception reached the user"
  failures=$((failures + 1))
fi

valid_json() {  # valid_json FILE DESCRIPTION: the output parses as JSON
  if python3 -c 'import json, sys; json.load(open(sys.argv[1], encoding="utf-8"))' "$1" 2>"$TMP/json-err"; then
    echo "ok: $2"
  else
    echo "FAIL: $2: $(tail -n 1 "$TMP/json-err")"
    failures=$((failures + 1))
  fi
}
refused 0 100 10 "info on a NIfTI whose description holds a Latin-1 byte" -- "$VOXFLOW" info "$TMP/latin1-description.nii"
valid_json "$TMP/out" "the output is valid JSON"
contains "$TMP/out" "scanned at the H" "with the readable part of the description"
refused 0 100 10 "info on a file whose name holds a Latin-1 byte" -- "$VOXFLOW" info "$TMP/caf"$'\xe9'".nii"
valid_json "$TMP/out" "the output is valid JSON"

refused 1 100 10 "validate a camera eye at 1e30" -- "$VOXFLOW" validate "$TMP/far-eye.json"
contains "$TMP/err" "far-eye.json:/processors/0/properties/camera (processor 'raycaster', property 'camera'): camera eye [0, 0, 1e+30] is out of reach" "names the eye and why"
if grep -q "parallel" "$TMP/err"; then
  echo "FAIL: still blames the up vector"
  failures=$((failures + 1))
fi
finish
