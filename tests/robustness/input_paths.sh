# Class A of the third round: every file from outside is read the one
# bounded way (regular_file.h, json_parse.h, header_lines.h): composite
# files, plugins, glTF text, MetaImage and Voreen .dat headers. A FIFO is
# refused at once, a device or a huge file before it is read, deep nesting
# before any parser sees it, one endless header line at its bound. And the
# input policy (io/referenced_file.h): a header names data files only in its
# own folder unless VOXFLOW_READ_OUTSIDE=1 says otherwise.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

# --- composite files -------------------------------------------------------
mkfifo "$TMP/pipe.composite.json"
refused 1 100 10 "a FIFO named *.composite.json" -- "$VOXFLOW" processors --plugin "$TMP/pipe.composite.json"
contains "$TMP/err" "pipe.composite.json: cannot open the composite file: not a regular file (a FIFO)" "says it is a FIFO"
ln -s /dev/zero "$TMP/zero.composite.json"
refused 1 100 10 "/dev/zero named *.composite.json" -- "$VOXFLOW" processors --plugin "$TMP/zero.composite.json"
contains "$TMP/err" "not a regular file (a character device)" "says it is a device"
python3 - "$TMP" <<'PY'
import sys
tmp = sys.argv[1]
# Nested in "description"'s place: the parser is iterative, but what it
# returns is destroyed recursively.
open(f"{tmp}/deep.composite.json", "w").write(
    '{"format": "voxflow-composite", "version": 1, "type": "Deep", "x": ' + '[' * 200000 + ']' * 200000 + '}')
open(f"{tmp}/typed.composite.json", "w").write(
    '{"format": "voxflow-composite", "version": 1, "type": "Typed", "display_name": 7, "composite": {}}')
PY
refused 1 200 20 "a composite file nested 200,000 levels" -- "$VOXFLOW" processors --plugin "$TMP/deep.composite.json"
contains "$TMP/err" "deep.composite.json: not valid JSON (or nested deeper than 512 levels)" "says why"
refused 1 100 10 "a composite file whose display_name is a number" -- "$VOXFLOW" processors --plugin "$TMP/typed.composite.json"
contains "$TMP/err" "typed.composite.json: \"display_name\" must be a string, not number" "names the file and the key"
if grep -q "json.exception" "$TMP/err"; then
  echo "FAIL: a bare json.exception reached the user"
  failures=$((failures + 1))
fi

# --- plugins ---------------------------------------------------------------
mkdir -p "$TMP/plugins"
mkfifo "$TMP/plugins/x.so"
VOXFLOW_PLUGIN_PATH="$TMP/plugins" refused 0 100 10 "a FIFO named x.so in the plugin path" -- "$VOXFLOW" plugins
contains "$TMP/out" "not a regular file (a FIFO)" "lists it as refused, saying why"
rm "$TMP/plugins/x.so"
# The example plugin with another machine in its ELF header (AArch64, 183).
cp "$PLUGIN" "$TMP/plugins/other.so"
printf '\xb7\x00' | dd of="$TMP/plugins/other.so" bs=1 seek=18 conv=notrunc status=none
VOXFLOW_PLUGIN_PATH="$TMP/plugins" refused 0 100 10 "a plugin built for another processor" -- "$VOXFLOW" plugins
contains "$TMP/out" "built for another processor (ELF machine 183)" "says so, not No such file or directory"
rm "$TMP/plugins/other.so"

# --- glTF ------------------------------------------------------------------
python3 - "$TMP" <<'PY'
import sys
tmp = sys.argv[1]
open(f"{tmp}/deep.gltf", "w").write('{"asset": {"version": "2.0"}, "extras": ' + '[' * 100000 + ']' * 100000 + '}')
PY
mesh_workspace() {  # mesh_workspace FILE -> $TMP/mesh.json rendering the glTF FILE
  cat >"$TMP/mesh.json" <<JSON
{"format": "voxflow-workspace", "version": 1,
 "processors": [
   {"id": "mesh", "type": "MeshSource", "properties": {"file": "$1"}},
   {"id": "renderer", "type": "GeometryRenderer"},
   {"id": "canvas", "type": "Canvas", "properties": {"size": [16, 16]}}],
 "connections": [["mesh.mesh", "renderer.mesh"], ["renderer.image", "canvas.image"]]}
JSON
}
mesh_workspace "$TMP/deep.gltf"
refused 1 200 20 "glTF text nested 100,000 levels" -- "$VOXFLOW" render "$TMP/mesh.json" --out "$TMP/o1"
contains "$TMP/err" "its JSON nests deeper than 512 levels" "refused before tinygltf parses it"
mkfifo "$TMP/pipe.gltf"
mesh_workspace "$TMP/pipe.gltf"
refused 1 100 10 "a FIFO as glTF file" -- "$VOXFLOW" render "$TMP/mesh.json" --out "$TMP/o2"
contains "$TMP/err" "pipe.gltf: cannot open the glTF file: not a regular file (a FIFO)" "says it is a FIFO"

# --- header lines ----------------------------------------------------------
# One header "line" of 3 GB (a sparse file: no disk, no newline).
printf 'ObjectType = Image\nNDims = 3\nDimSize = ' >"$TMP/long.mhd"
truncate -s 3G "$TMP/long.mhd"
refused 1 100 20 "a MetaImage header line of 3 GB" -- "$VOXFLOW" info "$TMP/long.mhd"
contains "$TMP/err" "long.mhd: line 3 of the header is longer than 65536 bytes" "names the file and the line"
printf 'ObjectFileName: x.raw\nResolution: ' >"$TMP/long.dat"
truncate -s 3G "$TMP/long.dat"
refused 1 100 20 "a Voreen .dat of 3 GB" -- "$VOXFLOW" info "$TMP/long.dat"
contains "$TMP/err" "long.dat: cannot open the Voreen .dat header: too large" "refused before it is read"
{ printf 'ObjectFileName: x.raw\nResolution: '; head -c 200000 /dev/zero | tr '\0' '1'; printf '\n'; } >"$TMP/line.dat"
refused 1 100 20 "a Voreen .dat with a 200 kB line" -- "$VOXFLOW" info "$TMP/line.dat"
contains "$TMP/err" "line.dat: line 2 of the header is longer than 65536 bytes" "names the line"

# --- the input policy --------------------------------------------------------
mkdir -p "$TMP/data" "$TMP/secret"
head -c 8 /dev/urandom >"$TMP/secret/voxels.raw"
printf 'NDims = 3\nDimSize = 2 2 2\nElementType = MET_UCHAR\nElementDataFile = ../secret/voxels.raw\n' >"$TMP/data/up.mhd"
refused 1 100 10 "a MetaImage naming ../ for its data" -- "$VOXFLOW" info "$TMP/data/up.mhd"
contains "$TMP/err" "up.mhd: ElementDataFile '../secret/voxels.raw' leads outside the header's folder" "names header, key and path"
printf 'NDims = 3\nDimSize = 2 2 2\nElementType = MET_UCHAR\nElementDataFile = /etc/passwd\n' >"$TMP/data/abs.mhd"
refused 1 100 10 "a MetaImage naming /etc/passwd for its data" -- "$VOXFLOW" info "$TMP/data/abs.mhd"
contains "$TMP/err" "ElementDataFile '/etc/passwd' is an absolute path" "says why"
ln -s ../secret "$TMP/data/link"
printf 'NDims = 3\nDimSize = 2 2 2\nElementType = MET_UCHAR\nElementDataFile = link/voxels.raw\n' >"$TMP/data/link.mhd"
refused 1 100 10 "a MetaImage reaching out through a symbolic link" -- "$VOXFLOW" info "$TMP/data/link.mhd"
contains "$TMP/err" "leads outside the header's folder" "links are resolved"
VOXFLOW_READ_OUTSIDE=1 refused 0 100 10 "VOXFLOW_READ_OUTSIDE=1 allows it" -- "$VOXFLOW" info "$TMP/data/up.mhd"
printf 'ObjectFileName: ../secret/voxels.raw\nResolution: 2 2 2\nFormat: UCHAR\n' >"$TMP/data/up.dat"
refused 1 100 10 "a .dat naming ../ for its data" -- "$VOXFLOW" info "$TMP/data/up.dat"
contains "$TMP/err" "up.dat: ObjectFileName '../secret/voxels.raw' leads outside" "names header and key"
printf '{"format": "voxflow-raw", "file": "../secret/voxels.raw", "dimensions": [2, 2, 2], "voxel_type": "uint8"}' >"$TMP/data/up.json"
refused 1 100 10 "a raw description naming ../ for its data" -- "$VOXFLOW" info "$TMP/data/up.json"
contains "$TMP/err" "up.json: \"file\" '../secret/voxels.raw' leads outside" "names description and key"
cp "$TMP/secret/voxels.raw" "$TMP/data/voxels.raw"
printf 'NDims = 3\nDimSize = 2 2 2\nElementType = MET_UCHAR\nElementDataFile = voxels.raw\n' >"$TMP/data/inside.mhd"
refused 0 100 10 "a MetaImage naming a file beside it still reads" -- "$VOXFLOW" info "$TMP/data/inside.mhd"
# --- a workspace's own file properties (workspace/input_policy.h) -----------
# By default a workspace reads the user's data wherever it lies; run
# confined with --inputs-within, a file property naming anything outside is
# the reader's error (exit 1), and what lies inside still renders.
cp "$TMP/data/inside.mhd" "$TMP/secret/outside.mhd"
cp "$TMP/secret/voxels.raw" "$TMP/secret/voxels2.raw"
sed -i 's/voxels.raw/voxels2.raw/' "$TMP/secret/outside.mhd"
for target in "../secret/outside.mhd" "$TMP/secret/outside.mhd" "link/outside.mhd" "inside.mhd"; do
  cat >"$TMP/data/reads.json" <<JSON
{"format": "voxflow-workspace", "version": 1,
 "processors": [
   {"id": "source", "type": "VolumeSource", "properties": {"source": "file", "file": "$target"}},
   {"id": "slice", "type": "SliceRenderer"},
   {"id": "canvas", "type": "Canvas", "properties": {"size": [8, 8]}}],
 "connections": [["source.volume", "slice.volume"], ["slice.image", "canvas.image"]]}
JSON
  if [ "$target" = inside.mhd ]; then
    refused 0 300 30 "confined: a file inside the allowed folder renders" -- \
      "$VOXFLOW" render "$TMP/data/reads.json" --out "$TMP/o" --inputs-within "$TMP/data"
  else
    refused 1 300 30 "confined: a workspace reading $target" -- \
      "$VOXFLOW" render "$TMP/data/reads.json" --out "$TMP/o" --inputs-within "$TMP/data"
    contains "$TMP/err" "refusing to read" "says it refused"
    contains "$TMP/err" "inputs may be read only inside $TMP/data" "says where reading is allowed"
    refused 0 300 30 "not confined: the same workspace reads $target" -- \
      "$VOXFLOW" render "$TMP/data/reads.json" --out "$TMP/o"
  fi
done
refused 2 100 10 "--inputs-within a folder that does not exist" -- \
  "$VOXFLOW" render "$TMP/data/reads.json" --out "$TMP/o" --inputs-within "$TMP/nowhere"
contains "$TMP/err" "no such folder" "says so"
finish
