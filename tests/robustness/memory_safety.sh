# Class E of the third round: inputs that crashed. A glTF offset near 2^64
# wrapped the bounds check and read before the buffer; a plugin factory that
# returns null was dereferenced by `voxflow processors` and the loader.
# (Grouping and removing inside a composite: tests/unit/test_composite.cpp
# and tests/editor/composites.sh; numpy shapes beyond int:
# tests/python/test_volume.py.)
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

python3 - "$TMP" <<'PY'
import base64, json, struct, sys
tmp = sys.argv[1]
triangle = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)
for name, offset, length in [("wrap", 2**64 - 16, 36), ("wrap-small", 2**64 - 36, 72)]:
    doc = {"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
           "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
           "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                          "min": [0, 0, 0], "max": [1, 1, 0]}],
           "bufferViews": [{"buffer": 0, "byteOffset": offset, "byteLength": length}],
           "buffers": [{"byteLength": 36, "uri": "data:application/octet-stream;base64," +
                        base64.b64encode(triangle).decode()}]}
    json.dump(doc, open(f"{tmp}/{name}.gltf", "w"))
PY
for name in wrap wrap-small; do
  cat >"$TMP/mesh.json" <<JSON
{"format": "voxflow-workspace", "version": 1,
 "processors": [
   {"id": "mesh", "type": "MeshSource", "properties": {"file": "$TMP/$name.gltf"}},
   {"id": "renderer", "type": "GeometryRenderer"},
   {"id": "canvas", "type": "Canvas", "properties": {"size": [16, 16]}}],
 "connections": [["mesh.mesh", "renderer.mesh"], ["renderer.image", "canvas.image"]]}
JSON
  refused 1 200 30 "a glTF buffer view whose offset is $name" -- "$VOXFLOW" render "$TMP/mesh.json" --out "$TMP/o"
  contains "$TMP/err" "$name.gltf" "names the file"
  contains "$TMP/err" "buffer view 0" "names the buffer view"
done

NULL_PLUGIN="$BIN/../lib/libvoxflow-null-factory-plugin.so"
refused 0 100 10 "processors with a plugin whose factory returns null" -- "$VOXFLOW" processors --plugin "$NULL_PLUGIN"
contains "$TMP/err" "the factory of processor type 'MakesNothing' from module 'null-factory'" "names the type and the plugin"
contains "$TMP/err" "made no processor (it returned null)" "says what it did"
contains "$TMP/out" '"type": "Background"' "the other types are still listed"
cat >"$TMP/nothing.json" <<JSON
{"format": "voxflow-workspace", "version": 1, "processors": [{"id": "n", "type": "MakesNothing"}]}
JSON
refused 1 100 10 "a workspace naming that type" -- "$VOXFLOW" validate "$TMP/nothing.json" --plugin "$NULL_PLUGIN"
contains "$TMP/err" "nothing.json:/processors/0/type" "a located problem"
contains "$TMP/err" "made no processor" "says why"
finish
