# Meshes through the CLI: a mesh written by MeshWriter renders through
# MeshSource; a missing, truncated or unsupported glTF makes `voxflow render`
# exit 1 with the MeshSource's reason; fig5-heart-context renders.
source "$(dirname "$0")/lib.sh"
# Under AddressSanitizer, LeakSanitizer's check at exit crashes itself in
# about one render of four here ("Tracer caught signal 11" while reading the
# main thread's dynamic TLS, entry 14 pointing at 0x2aa2: a stale slot, not
# Voxflow's memory), so these renders are checked for memory errors only.
# Leaks on the same code paths stay checked by the other CLI tests.
export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0"
cat >"$TMP/write.json" <<JSON
{"format": "voxflow-workspace", "version": 1,
 "processors": [
   {"id": "source", "type": "VolumeSource", "properties": {"phantom": "golfball", "phantom_size": 32}},
   {"id": "iso", "type": "IsoSurfaceExtractor", "properties": {"iso_value": 0.5}},
   {"id": "writer", "type": "MeshWriter", "properties": {"file": "ball.glb"}},
   {"id": "renderer", "type": "GeometryRenderer", "properties": {"camera": {"eye": [0, 0, 300], "center": [0, 0, 0]}}},
   {"id": "canvas", "type": "Canvas", "properties": {"size": [64, 64]}}],
 "connections": [["source.volume", "iso.volume"], ["iso.mesh", "writer.mesh"], ["iso.mesh", "renderer.mesh"],
                 ["renderer.image", "canvas.image"]]}
JSON
# (A relative file is taken next to the workspace, here the output folder.)
expect 0 "a workspace writes a .glb" -- "$VOXFLOW" render "$TMP/write.json" --out "$TMP"
[ -s "$TMP/ball.glb" ] && echo "ok: the .glb is there" || { echo "FAIL: no .glb written"; failures=$((failures + 1)); }
sed "s|\"ball.glb\"|\"$TMP/elsewhere.glb\"|" "$TMP/write.json" >"$TMP/outside.json"
expect 1 "a MeshWriter naming a file outside --out fails the render" -- "$VOXFLOW" render "$TMP/outside.json" --out "$TMP/w2"
contains "$TMP/err" "elsewhere.glb" "names the refused file"
[ ! -e "$TMP/elsewhere.glb" ] && echo "ok: nothing was written there" || { echo "FAIL: elsewhere.glb was written"; failures=$((failures + 1)); }

show() {  # show FILE -> a workspace rendering the glTF FILE
  cat >"$TMP/show.json" <<JSON
{"format": "voxflow-workspace", "version": 1,
 "processors": [
   {"id": "mesh", "type": "MeshSource", "properties": {"file": "$1"}},
   {"id": "renderer", "type": "GeometryRenderer", "properties": {"camera": {"eye": [0, 0, 300], "center": [0, 0, 0]}}},
   {"id": "canvas", "type": "Canvas", "properties": {"size": [64, 64]}}],
 "connections": [["mesh.mesh", "renderer.mesh"], ["renderer.image", "canvas.image"]]}
JSON
}
show "$TMP/ball.glb"
expect 0 "the written .glb renders" -- "$VOXFLOW" render "$TMP/show.json" --out "$TMP/s"

show "$TMP/absent.gltf"
expect 1 "a missing glTF fails the render" -- "$VOXFLOW" render "$TMP/show.json" --out "$TMP/x1"
contains "$TMP/err" "no such file" "says the file is missing"
head -c 300 "$TMP/ball.glb" >"$TMP/cut.glb"
show "$TMP/cut.glb"
expect 1 "a truncated .glb fails the render" -- "$VOXFLOW" render "$TMP/show.json" --out "$TMP/x2"
contains "$TMP/err" "cut.glb" "names the truncated file"
cat >"$TMP/draco.gltf" <<'JSON'
{"asset": {"version": "2.0"}, "extensionsUsed": ["KHR_draco_mesh_compression"],
 "extensionsRequired": ["KHR_draco_mesh_compression"], "meshes": [], "nodes": [], "scenes": [{"nodes": []}]}
JSON
show "$TMP/draco.gltf"
expect 1 "an unsupported extension fails the render" -- "$VOXFLOW" render "$TMP/show.json" --out "$TMP/x3"
contains "$TMP/err" "KHR_draco_mesh_compression" "names the extension"

expect 0 "fig5-heart-context renders" -- "$VOXFLOW" render "$SRC/workspaces/fig5-heart-context.json" --out "$TMP/fig5" --size 160x160
finish
