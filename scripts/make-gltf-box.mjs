// Writes a glTF box with glTF Transform (npm @gltf-transform/core), a glTF
// writer that is not Voxflow's, for the test that files of other tools load
// (tests/unit/test_gltf.cpp). Run by scripts/fetch-data.sh:
//   node make-gltf-box.mjs OUT_DIR      (with @gltf-transform/core installed)
// Makes OUT_DIR/box-gltf-transform.glb and OUT_DIR/box-gltf-transform.gltf
// (+ its external .bin): a 2 mm cube, 24 vertices, 12 triangles, no
// normals, red, placed at (10, 0, 0) by its node.
import { Document, NodeIO } from '@gltf-transform/core';

const out = process.argv[2];
const doc = new Document();
const buffer = doc.createBuffer();
const faces = [ // each: normal axis, sign
  [0, 1], [0, -1], [1, 1], [1, -1], [2, 1], [2, -1]];
const positions = [];
const indices = [];
for (const [axis, sign] of faces) {
  const u = (axis + 1) % 3, v = (axis + 2) % 3;
  const base = positions.length / 3;
  for (const [a, b] of [[-1, -1], [1, -1], [1, 1], [-1, 1]]) {
    const p = [0, 0, 0];
    p[axis] = sign; p[u] = a; p[v] = b;
    positions.push(...p);
  }
  // Counter-clockwise seen from outside.
  if (sign > 0) indices.push(base, base + 1, base + 2, base, base + 2, base + 3);
  else indices.push(base, base + 2, base + 1, base, base + 3, base + 2);
}
const position = doc.createAccessor().setType('VEC3').setArray(new Float32Array(positions)).setBuffer(buffer);
const index = doc.createAccessor().setType('SCALAR').setArray(new Uint16Array(indices)).setBuffer(buffer);
const material = doc.createMaterial('red').setBaseColorFactor([1, 0, 0, 1]);
const prim = doc.createPrimitive().setAttribute('POSITION', position).setIndices(index).setMaterial(material);
const mesh = doc.createMesh('box').addPrimitive(prim);
const node = doc.createNode('box').setMesh(mesh).setTranslation([10, 0, 0]);
doc.createScene('scene').addChild(node);
const io = new NodeIO();
await io.write(`${out}/box-gltf-transform.glb`, doc);
await io.write(`${out}/box-gltf-transform.gltf`, doc);
