# Class B of the third round: a few kB that multiply. Limits per step let
# them through; one budget per load stops them: composite instances made by
# one instance (composite_file.cpp), node instances and triangles of one
# glTF scene (gltf_reader.cpp), the voxels of all time steps of one .dat.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

# 40 composite types, each holding two of the one before: 2^40 instances.
python3 - "$TMP" <<'PY'
import json, sys
tmp = sys.argv[1]
for level in range(1, 41):
    inner = "Background" if level == 1 else f"Level{level - 1}"
    doc = {"format": "voxflow-composite", "version": 1, "type": f"Level{level}",
           "composite": {"network": {"processors": [{"id": "a", "type": inner}, {"id": "b", "type": inner}]},
                         "inports": [], "outports": []}}
    json.dump(doc, open(f"{tmp}/level{level:02d}.composite.json", "w"))
PY
args=()
for f in "$TMP"/level*.composite.json; do args+=(--plugin "$f"); done
refused 1 300 30 "40 composite types that each hold two of the one before" -- "$VOXFLOW" processors "${args[@]}"
contains "$TMP/err" "more than 1000 composite instances" "says what multiplied"

# A glTF scene whose 40 nodes each hold the next two: Fibonacci(40) paths to
# the one triangle.
python3 - "$TMP" <<'PY'
import base64, json, struct, sys
tmp = sys.argv[1]
triangle = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)
nodes = [{"children": [k + 1, k + 2]} for k in range(38)] + [{"children": [39]}, {"mesh": 0}]
doc = {"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": nodes,
       "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
       "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                      "min": [0, 0, 0], "max": [1, 1, 0]}],
       "bufferViews": [{"buffer": 0, "byteLength": 36}],
       "buffers": [{"byteLength": 36, "uri": "data:application/octet-stream;base64," +
                    base64.b64encode(triangle).decode()}]}
json.dump(doc, open(f"{tmp}/dag.gltf", "w"))
PY
cat >"$TMP/dag.json" <<JSON
{"format": "voxflow-workspace", "version": 1,
 "processors": [
   {"id": "mesh", "type": "MeshSource", "properties": {"file": "$TMP/dag.gltf"}},
   {"id": "renderer", "type": "GeometryRenderer"},
   {"id": "canvas", "type": "Canvas", "properties": {"size": [16, 16]}}],
 "connections": [["mesh.mesh", "renderer.mesh"], ["renderer.image", "canvas.image"]]}
JSON
refused 1 300 30 "a glTF node graph of 1e8 paths" -- "$VOXFLOW" render "$TMP/dag.json" --out "$TMP/o"
contains "$TMP/err" "more than 1048576 node instances" "says what multiplied"

# One 256 kB raw file listed 400 times: each step passes a 1 MB limit, the
# 100 MB of all of them do not.
head -c 262144 /dev/zero >"$TMP/step.raw"
{ for i in $(seq 400); do printf 'ObjectFileName: step.raw\n'; done
  printf 'Resolution: 64 64 64\nFormat: UCHAR\n'; } >"$TMP/many.dat"
VOXFLOW_MAX_ALLOCATION=1M refused 1 100 30 "a .dat naming one raw file 400 times" -- "$VOXFLOW" info "$TMP/many.dat"
contains "$TMP/err" "many.dat: 400 time steps needs 104.9 MB" "one budget for all steps, named"
# 8,000 processors joined by a chain of both-way links: one change crosses
# all of them. Followed by recursion with a copy of the links at every
# level, that was 8,000 copies of 8,000 links (gigabytes, and a stack 8,000
# calls deep); one wave with a queue (Network::propagateLinks) is linear.
python3 - "$TMP" <<'PY'
import json, sys
n = 8000
procs = [{"id": f"m{i}", "type": "ImageMosaic"} for i in range(n)]
procs += [{"id": "bg", "type": "Background"}, {"id": "canvas", "type": "Canvas", "properties": {"size": [8, 8]}}]
links = [{"from": f"m{i}.columns", "to": f"m{i + 1}.columns", "both": True} for i in range(n - 1)]
json.dump({"format": "voxflow-workspace", "version": 1, "processors": procs,
           "connections": [["bg.image", "canvas.image"]], "links": links}, open(f"{sys.argv[1]}/chain.json", "w"))
PY
refused 0 300 60 "a chain of 8,000 both-way links, changed at one end" -- \
  "$VOXFLOW" render "$TMP/chain.json" --out "$TMP/chain" --set m0.columns=3
refused 0 300 60 "the same chain changed at the other end" -- \
  "$VOXFLOW" render "$TMP/chain.json" --out "$TMP/chain" --set m7999.columns=5
finish
