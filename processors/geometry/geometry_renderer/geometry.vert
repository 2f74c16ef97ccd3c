// geometry_renderer/geometry.vert: world-space meshes through the camera.
layout(location = 0) in vec3 position;  // world, mm
layout(location = 1) in vec3 normal;    // world, unit

uniform mat4 viewProjection;

out vec3 worldPosition;
out vec3 worldNormal;

void main() {
  worldPosition = position;
  worldNormal = normal;
  gl_Position = viewProjection * vec4(position, 1.0);
}
