# Class 6: numbers that used to wrap, truncate or turn infinite. Integers out
# of an int's range, int vectors given fractions, floats beyond a float,
# infinite camera positions, a spacing whose extent is infinite and
# transfer-function colours of 1e30 are refused with the value and the
# place, never rendered as something else (or as a blank image, exit 0).
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

workspace() {  # workspace NAME PROPERTIES-OF-SOURCE PROPERTIES-OF-RAYCASTER PROPERTIES-OF-CANVAS [VERSION]
  cat >"$TMP/$1.json" <<JSON
{"format": "voxflow-workspace", "version": ${5:-1},
 "processors": [
  {"id": "source", "type": "VolumeSource", "properties": {"phantom_size": 32 $2}},
  {"id": "raycaster", "type": "RayCaster", "properties": {"mode": "mip" $3}},
  {"id": "canvas", "type": "Canvas", "properties": {"size": [48, 48] $4}}],
 "connections": [["source.volume", "raycaster.volume"], ["raycaster.image", "canvas.image"]]}
JSON
}
workspace good "" "" ""
refused 0 500 60 "the workspace these cases change renders" -- "$VOXFLOW" render "$TMP/good.json" --out "$TMP/good"

workspace phantom-size ', "phantom_size": 4294967312' "" ""
refused 1 200 20 "phantom_size 4294967312 (2^32 + 16)" -- "$VOXFLOW" validate "$TMP/phantom-size.json"
contains "$TMP/err" "phantom-size.json:/processors/0/properties/phantom_size (processor 'source', property 'phantom_size'): 4294967312 is outside the range 16 to 512" "names the value and the range"

refused 2 200 20 "--set canvas.size=4294967360,64" -- "$VOXFLOW" render "$TMP/good.json" --out "$TMP/x" --set canvas.size=4294967360,64
contains "$TMP/err" "--set canvas.size=4294967360,64: element 0 of [4294967360,64]: 4294967360 is outside the range 1 to 32768" "names the element"

workspace version "" "" "" 4294967297
refused 1 200 20 "workspace version 4294967297 (2^32 + 1)" -- "$VOXFLOW" validate "$TMP/version.json"
contains "$TMP/err" "version.json:/version: version 4294967297 was written by a newer Voxflow" "is a version from the future"

workspace fraction "" "" ', "size": [48.5, 48]'
refused 1 200 20 "canvas size [48.5, 48]" -- "$VOXFLOW" validate "$TMP/fraction.json"
contains "$TMP/err" "element 0 of [48.5,48]: expected an integer, got 48.5" "refuses the fraction"

workspace eye "" ', "camera": {"eye": [0, 0, 1e39]}' ""
refused 1 200 20 "camera eye 1e39 (beyond a float)" -- "$VOXFLOW" validate "$TMP/eye.json"
contains "$TMP/err" "malformed camera: \"eye\": element 2: 1e+39 does not fit in a number here" "names the component"

workspace colour "" ', "transfer_function": [{"pos": 0, "color": [0, 0, 0, 0]}, {"pos": 1, "color": [1e30, 1, 1, 1]}]' ""
refused 1 200 20 "transfer-function colour 1e30" -- "$VOXFLOW" validate "$TMP/colour.json"
contains "$TMP/err" "key 1: colour component 0: 1e+30 is outside the range 0 to 1" "names the key and the component"

workspace raw-spacing ', "raw_spacing": [1, 1, 3e38]' "" ""
refused 1 200 20 "raw_spacing 3e38" -- "$VOXFLOW" validate "$TMP/raw-spacing.json"
contains "$TMP/err" "is outside the range 0.0001 to 10000" "refuses the spacing"

# A NIfTI file whose spacing is finite (3e38 mm) but whose extent is not.
python3 - "$TMP/huge-spacing.nii" <<'PY'
import struct, sys
h = bytearray(348)
struct.pack_into("<i", h, 0, 348)
struct.pack_into("<8h", h, 40, 3, 2, 2, 2, 1, 1, 1, 1)
struct.pack_into("<hh", h, 70, 2, 8)
struct.pack_into("<8f", h, 76, 1, 3e38, 1, 1, 0, 0, 0, 0)
struct.pack_into("<f", h, 108, 352.0)
struct.pack_into("<f", h, 112, 1.0)
h[344:348] = b"n+1\0"
open(sys.argv[1], "wb").write(bytes(h) + b"\0\0\0\0" + bytes(range(8)))
PY
sed "s|\"phantom_size\": 32|\"source\": \"file\", \"file\": \"huge-spacing.nii\"|" "$TMP/good.json" >"$TMP/huge-spacing.json"
refused 1 500 60 "render a volume of spacing 3e38 (infinite extent)" -- "$VOXFLOW" render "$TMP/huge-spacing.json" --out "$TMP/hs"
contains "$TMP/err" "too large to show" "says the volume is too large"
if ls "$TMP/hs"/*.png >/dev/null 2>&1; then
  echo "FAIL: wrote an image of an infinite volume"
  failures=$((failures + 1))
fi
finish
