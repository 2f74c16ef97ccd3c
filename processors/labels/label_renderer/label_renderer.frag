// labels/label_renderer/label_renderer.frag: one ray per pixel through a
// label map, voxel by voxel (label_renderer.h). Drawn by a FullscreenPass.
// Defines: SHADING_PHONG or SHADING_NONE (shadeSurface, from the
// RayCaster's shading.glsl, so both renderers light alike).
#include "volume/raycaster/shading.glsl"

in vec2 texCoord;  // [0,1]^2, (0,0) bottom-left; pixel centres
layout(location = 0) out vec4 outColor;
layout(location = 1) out float outDepth;

uniform sampler3D labels;    // the label map's own texture (nearest)
uniform float rawToLabel;    // texture value -> label value (255, 65535, 32767)
uniform sampler2D styles;    // value v at (v % 256, v / 256): rgb colour, a opacity (0: not drawn)
uniform int maxValue;        // the largest value styles holds
uniform ivec3 dims;
uniform mat3 normalToWorld;  // a model-space normal -> world (inverse transpose)

uniform vec3 eye;
uniform vec3 camForward;
uniform vec3 camRight;
uniform vec3 camUp;
uniform vec2 tanHalfFov;    // (tan(fov/2) * aspect, tan(fov/2))
uniform vec2 nearFarPlane;
uniform mat4 worldToModel;
uniform vec2 depthRange;    // world distances of depth 0 and depth 1
uniform float earlyTermination;

int labelAt(ivec3 v) { return int(texelFetch(labels, v, 0).r * rawToLabel + 0.5); }

vec4 styleOf(int value) {
  return value < 0 || value > maxValue ? vec4(0.0) : texelFetch(styles, ivec2(value & 255, value >> 8), 0);
}

#if defined(SHADING_PHONG)
// 1 where voxel p (index space) holds `value`, 0 elsewhere and outside.
float inside(ivec3 p, int value) {
  bool within = all(greaterThanEqual(p, ivec3(0))) && all(lessThan(p, dims));
  return within && labelAt(p) == value ? 1.0 : 0.0;
}

// The outward normal (world) of the label `value` at voxel v: minus the
// Sobel gradient of its indicator over the 3x3x3 voxels around v, so that
// a gently curved organ is lit smoothly rather than terrace by terrace (a
// face normal would light a terrace's thin side faces only by the ambient
// term, dark lines across the surface). Where the indicator has no
// gradient that faces the viewer (a one-voxel-thin label, a corner), the
// face the ray entered by: faceNormal.
vec3 labelNormal(ivec3 v, int value, vec3 faceNormal, vec3 dir) {
  vec3 g = vec3(0.0);
  for (int c = -1; c <= 1; ++c) {
    for (int b = -1; b <= 1; ++b) {
      float w = (c == 0 ? 2.0 : 1.0) * (b == 0 ? 2.0 : 1.0);
      g.x += w * (inside(v + ivec3(1, b, c), value) - inside(v + ivec3(-1, b, c), value));
      g.y += w * (inside(v + ivec3(b, 1, c), value) - inside(v + ivec3(b, -1, c), value));
      g.z += w * (inside(v + ivec3(b, c, 1), value) - inside(v + ivec3(b, c, -1), value));
    }
  }
  // Index gradient -> model gradient (x dims) -> world (inverse transpose).
  vec3 n = normalToWorld * (-g * vec3(dims));
  float len = length(n);
  if (len < 1e-6) return faceNormal;
  n /= len;
  return dot(n, -dir) > 0.05 ? n : faceNormal;
}
#endif

float normalizedDepth(float t) {
  return clamp((t - depthRange.x) / (depthRange.y - depthRange.x), 0.0, 0.99999994);
}

void main() {
  vec2 ndc = texCoord * 2.0 - 1.0;
  vec3 dir = normalize(camForward + ndc.x * tanHalfFov.x * camRight + ndc.y * tanHalfFov.y * camUp);
  float cosAngle = dot(dir, camForward);
  float tMin = nearFarPlane.x / cosAngle;
  float tMax = nearFarPlane.y / cosAngle;

  // The RayCaster's slab test (t is the world distance along dir).
  vec3 o = (worldToModel * vec4(eye, 1.0)).xyz;
  vec3 d = mat3(worldToModel) * dir;
  vec3 dSafe = mix(d, vec3(1e-20), lessThan(abs(d), vec3(1e-20)));
  vec3 inv = 1.0 / dSafe;
  vec3 ta = -o * inv;
  vec3 tb = (1.0 - o) * inv;
  vec3 tLow = min(ta, tb);
  vec3 tHigh = max(ta, tb);
  float tCube = max(max(tLow.x, tLow.y), tLow.z);
  float tEnter = max(tCube, tMin);
  float tExit = min(min(tHigh.x, tHigh.y), min(tHigh.z, tMax));
  outColor = vec4(0.0);
  outDepth = 1.0;
  if (!(tExit > tEnter)) return;

  // Voxel coordinates u = model * dims along the ray: u(t) = uo + t * du.
  vec3 fdims = vec3(dims);
  vec3 uo = o * fdims;
  vec3 du = dSafe * fdims;
  vec3 start = uo + tEnter * du;
  ivec3 v = clamp(ivec3(floor(start)), ivec3(0), dims - 1);
  ivec3 stepDir = ivec3(greaterThan(du, vec3(0.0))) * 2 - 1;
  vec3 tDelta = abs(1.0 / du);
  vec3 nextFace = vec3(v) + vec3(greaterThan(du, vec3(0.0)));
  vec3 tNext = tEnter + (nextFace - start) / du;
  // The face the ray enters the first voxel by: the slab entered last, or
  // none (the ray starts at the near plane, inside the volume).
  int axis = tCube >= tMin ? (tLow.x >= tLow.y && tLow.x >= tLow.z ? 0 : tLow.y >= tLow.z ? 1 : 2) : -1;

  vec3 L = normalize(-camForward + 0.35 * camUp - 0.25 * camRight);
  vec3 H = normalize(L - dir);
  vec4 acc = vec4(0.0);
  float tHit = -1.0;
  int current = -1;
  float t = tEnter;
  int maxSteps = dims.x + dims.y + dims.z + 3;
  for (int i = 0; i < maxSteps; ++i) {
    int value = labelAt(v);
    if (value != current) {
      current = value;
      vec4 s = styleOf(value);
      if (s.a > 0.0) {
        vec3 n = -dir;
        if (axis >= 0) {
          vec3 m = vec3(0.0);
          m[axis] = -float(stepDir[axis]);
          n = normalize(normalToWorld * m);
        }
#if defined(SHADING_PHONG)
        n = labelNormal(v, value, n, dir);
#endif
        vec3 c = shadeSurface(s.rgb, n, L, H);
        acc += (1.0 - acc.a) * vec4(c * s.a, s.a);
        if (tHit < 0.0) tHit = t;
        if (acc.a >= earlyTermination) break;
      }
    }
    // To the next voxel, across the nearest face.
    if (tNext.x <= tNext.y && tNext.x <= tNext.z) {
      axis = 0;
      t = tNext.x;
      v.x += stepDir.x;
      tNext.x += tDelta.x;
    } else if (tNext.y <= tNext.z) {
      axis = 1;
      t = tNext.y;
      v.y += stepDir.y;
      tNext.y += tDelta.y;
    } else {
      axis = 2;
      t = tNext.z;
      v.z += stepDir.z;
      tNext.z += tDelta.z;
    }
    if (t >= tExit || any(lessThan(v, ivec3(0))) || any(greaterThanEqual(v, dims))) break;
  }
  outColor = acc;
  outDepth = tHit >= 0.0 ? normalizedDepth(tHit) : 1.0;
}
