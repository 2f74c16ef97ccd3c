# `voxflow info` on a classic multi-frame DICOM file written by Debian's
# gdcmimg (libgdcm-tools) from raw pixels with known values: the frames
# become a 2D+t series (each frame 4x3x1), header-only and with the range.
source "$(dirname "$0")/lib.sh"
if ! command -v gdcmimg >/dev/null; then
  echo "SKIP: gdcmimg is missing (libgdcm-tools)"
  finish
  exit 0
fi
# 5 frames of 4x3 int16: value 100*frame + 10*row + column - 50.
python3 - "$TMP/cine.raw" <<'PY'
import struct, sys
open(sys.argv[1], 'wb').write(b''.join(struct.pack('<h', 100 * t + 10 * j + i - 50)
                                       for t in range(5) for j in range(3) for i in range(4)))
PY
mkdir "$TMP/cine"
# Multi-frame Grayscale Word Secondary Capture: a classic multi-frame object.
expect 0 "gdcmimg writes a 5-frame file" -- gdcmimg -i "$TMP/cine.raw" -o "$TMP/cine/cine.dcm" --size 4,3,5 --depth 16 \
  --sign 1 -C 1.2.840.10008.5.1.4.1.1.7.3
expect 0 "info --header-only on the cine file" -- "$VOXFLOW" info --header-only "$TMP/cine/cine.dcm"
[ -s "$TMP/err" ] && { echo "FAIL: info printed on stderr into a pipe:"; head -3 "$TMP/err"; failures=$((failures + 1)); }
python3 - "$TMP/out" <<'PY' || failures=$((failures + 1))
import json, sys
j = json.load(open(sys.argv[1]))
assert j["format"] == "dicom" and j["multiframe"] == "classic", j
assert j["frames"] == 5 and j["timesteps"] == 5 and j["dimensions"] == [4, 3, 1], j
assert j["times"] == [0, 1, 2, 3, 4] and j["time_source"] == "none: 1 s steps", j
assert j["voxel_type"] == "int16" and "min" not in j, j
assert j["series"][0]["frames"] == 5, j["series"]
print("ok: frames, time steps and step times from the header")
PY
expect 0 "info with the value range (the folder)" -- "$VOXFLOW" info --quiet "$TMP/cine"
python3 -c 'import json,sys; j=json.load(open(sys.argv[1])); assert (j["min"], j["max"], j["timesteps"]) == (-50, 4*100+2*10+3-50, 5), j' \
  "$TMP/out" && echo "ok: the range of all frames" || failures=$((failures + 1))
# A multi-frame file beside another file of its series: which one is meant
# is the user's to say.
cp "$TMP/cine/cine.dcm" "$TMP/cine/copy.dcm"
expect 1 "a folder with two multi-frame files of one series" -- "$VOXFLOW" info --quiet "$TMP/cine"
contains "$TMP/err" "name the multi-frame file to read" "the message says what to do"
expect 0 "one of them named" -- "$VOXFLOW" info --quiet --header-only "$TMP/cine/copy.dcm"
contains "$TMP/out" '"multiframe_file"' "info says which file it read"
expect 0 "formats" -- "$VOXFLOW" formats
contains "$TMP/out" "multi-frame files" "the DICOM reader's line mentions multi-frame files"
finish
