// labels/label_renderer/label_renderer.frag: one ray per pixel through a
// label map, voxel by voxel (label_renderer.h). Drawn by a FullscreenPass.
// Defines: SHADING_PHONG or SHADING_NONE (shadeSurface, from the
// RayCaster's shading.glsl, so both renderers light alike); SMOOTH for the
// sub-voxel surfaces (label_renderer.h, "surface"); LAYERS=1..4, the label
// map's layers (channels of the label texture).
#include "volume/raycaster/shading.glsl"

#ifndef LAYERS
#define LAYERS 1
#endif

in vec2 texCoord;  // [0,1]^2, (0,0) bottom-left; pixel centres
layout(location = 0) out vec4 outColor;
layout(location = 1) out float outDepth;

uniform sampler3D labels;    // the label map's own texture (nearest), layer l in component l
uniform float rawToLabel;    // texture value -> label value (VolumeTextures::sampleDivisor)
// Value v of layer l at (v % 256, l * rowsPerLayer + v / 256): rgb colour,
// a opacity (0: not drawn).
uniform sampler2D styles;
uniform int rowsPerLayer;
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
uniform float stepLength;  // SMOOTH: world distance between samples
#if defined(SMOOTH)
// Per voxel, how much of its 3x3x3 Gaussian neighbourhood holds its own
// label (1 deep inside a label, about 0.73 beside a flat boundary, less at
// edges and corners): the smoothed indicator of the voxel's own label;
// component l for layer l.
uniform sampler3D confidence;
#endif
#if defined(SKIP)
// Crisp: per brick of kBrick^3 voxels, 1 where a voxel of it has a label
// drawn (label_renderer.cpp's drawnBricks), 0 where the walk may leap.
uniform sampler3D occupancy;
const int kBrick = 8;
#endif

int labelAt(ivec3 v, int layer) { return int(texelFetch(labels, v, 0)[layer] * rawToLabel + 0.5); }
ivec4 labelsAt(ivec3 v) { return ivec4(texelFetch(labels, v, 0) * rawToLabel + 0.5); }

vec4 styleOf(int value, int layer) {
  return value < 0 || value > maxValue ? vec4(0.0)
                                       : texelFetch(styles, ivec2(value & 255, layer * rowsPerLayer + (value >> 8)), 0);
}

#if defined(SHADING_PHONG)
// 1 where voxel p (index space) holds `value` in `layer`, 0 elsewhere and outside.
float inside(ivec3 p, int value, int layer) {
  bool within = all(greaterThanEqual(p, ivec3(0))) && all(lessThan(p, dims));
  return within && labelAt(p, layer) == value ? 1.0 : 0.0;
}

// The outward normal (world) of the label `value` at voxel v: minus the
// Sobel gradient of its indicator over the 3x3x3 voxels around v, so that
// a gently curved organ is lit smoothly rather than terrace by terrace (a
// face normal would light a terrace's thin side faces only by the ambient
// term, dark lines across the surface). Where the indicator has no
// gradient that faces the viewer (a one-voxel-thin label, a corner), the
// face the ray entered by: faceNormal.
vec3 labelNormal(ivec3 v, int value, int layer, vec3 faceNormal, vec3 dir) {
  vec3 g = vec3(0.0);
  for (int c = -1; c <= 1; ++c) {
    for (int b = -1; b <= 1; ++b) {
      float w = (c == 0 ? 2.0 : 1.0) * (b == 0 ? 2.0 : 1.0);
      g.x += w * (inside(v + ivec3(1, b, c), value, layer) - inside(v + ivec3(-1, b, c), value, layer));
      g.y += w * (inside(v + ivec3(b, 1, c), value, layer) - inside(v + ivec3(b, -1, c), value, layer));
      g.z += w * (inside(v + ivec3(b, c, 1), value, layer) - inside(v + ivec3(b, c, -1), value, layer));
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

#if defined(SMOOTH)
// The smoothed occupancy of label `value` of `layer` at voxel q: its own
// label's confidence c where q holds `value`, else 1 - c (the part of q's
// neighbourhood that is not q's label); 0 beyond the volume. Between two
// labels the occupancies sum to 1, so their boundary is where each is 0.5.
float occupancyOfVoxel(ivec3 q, int value, int layer) {
  bool within = all(greaterThanEqual(q, ivec3(0))) && all(lessThan(q, dims));
  if (!within) return 0.0;
  float c = texelFetch(confidence, q, 0)[layer];
  return labelAt(q, layer) == value ? c : 1.0 - c;
}

float trilinearWeight(int c, vec3 f) {
  return ((c & 1) != 0 ? f.x : 1.0 - f.x) * ((c & 2) != 0 ? f.y : 1.0 - f.y) * ((c & 4) != 0 ? f.z : 1.0 - f.z);
}

// The label that wins at u in each layer (voxel index coordinates, voxel
// centre i at i): among the labels of the 8 voxels around u, the one whose
// occupancy, interpolated trilinearly, is the largest. Beyond the volume is
// a label of its own (-1, drawn as nothing, confidence 1), so a label at
// the border is closed. Labels are never blended: only where the winner
// changes is interpolated, and that is a smooth surface through the
// smoothed occupancies rather than a cube face. Each layer on its own: an
// overlapping segment has its own surface.
ivec4 winnersAt(vec3 u) {
  vec3 b = floor(u);
  vec3 f = u - b;
  ivec3 i0 = ivec3(b);
  ivec4 l[8];
  vec4 c[8];
  float w[8];
  for (int k = 0; k < 8; ++k) {
    ivec3 q = i0 + ivec3(k & 1, (k >> 1) & 1, (k >> 2) & 1);
    bool within = all(greaterThanEqual(q, ivec3(0))) && all(lessThan(q, dims));
    l[k] = within ? labelsAt(q) : ivec4(-1);
    c[k] = within ? texelFetch(confidence, q, 0) : vec4(1.0);
    w[k] = trilinearWeight(k, f);
  }
  ivec4 best = ivec4(-1);
  for (int layer = 0; layer < LAYERS; ++layer) {
    float bestOccupancy = -1.0;
    for (int i = 0; i < 8; ++i) {
      float occupancy = 0.0;
      for (int j = 0; j < 8; ++j)
        occupancy += w[j] * (l[j][layer] == l[i][layer] ? c[j][layer] : 1.0 - c[j][layer]);
      if (occupancy > bestOccupancy) {
        bestOccupancy = occupancy;
        best[layer] = l[i][layer];
      }
    }
  }
  return best;
}

// The trilinear occupancy of `value` of `layer` at u.
float occupancyAt(vec3 u, int value, int layer) {
  vec3 b = floor(u);
  vec3 f = u - b;
  ivec3 i0 = ivec3(b);
  float sum = 0.0;
  for (int k = 0; k < 8; ++k)
    sum += trilinearWeight(k, f) * occupancyOfVoxel(i0 + ivec3(k & 1, (k >> 1) & 1, (k >> 2) & 1), value, layer);
  return sum;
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

  vec3 L = normalize(-camForward + 0.35 * camUp - 0.25 * camRight);
  vec3 H = normalize(L - dir);
  vec4 acc = vec4(0.0);
  float tHit = -1.0;
#if defined(SMOOTH)
  // Samples every stepLength from half a step in; where a layer's winning
  // label changes to one that is drawn, the change is found by bisection
  // between the two samples (8 halvings: 1/256 of a step) and the label
  // composited there, lit by the gradient of its occupancy. The surfaces of
  // several layers crossed in one step are composited nearest first.
  vec3 fdims = vec3(dims);
  ivec4 current = ivec4(-1);
  float span = tExit - tEnter;
  int steps = int(ceil(span / stepLength));
  float tPrev = tEnter;
  bool done = false;
  for (int i = 0; i < steps && !done; ++i) {
    float t = min(tEnter + (float(i) + 0.5) * stepLength, tExit);
    vec3 u = (o + t * d) * fdims - 0.5;
    ivec4 values = winnersAt(u);
    vec4 tSurface = vec4(-1.0);  // per layer, where this step enters its drawn label; -1 none
    for (int layer = 0; layer < LAYERS; ++layer) {
      int value = values[layer];
      if (value == current[layer]) continue;
      current[layer] = value;
      if (styleOf(value, layer).a <= 0.0) continue;
      float lo = tPrev, hi = t;
      for (int k = 0; k < 8; ++k) {
        float mid = 0.5 * (lo + hi);
        bool reached = winnersAt((o + mid * d) * fdims - 0.5)[layer] == value;
        lo = reached ? lo : mid;
        hi = reached ? mid : hi;
      }
      tSurface[layer] = hi;  // tEnter where the ray enters the cube inside the label
    }
    for (int n = 0; n < LAYERS; ++n) {
      int layer = -1;
      for (int m = 0; m < LAYERS; ++m)
        if (tSurface[m] >= 0.0 && (layer < 0 || tSurface[m] < tSurface[layer])) layer = m;
      if (layer < 0) break;
      float tHere = tSurface[layer];
      tSurface[layer] = -1.0;
      int value = values[layer];
      vec4 s = styleOf(value, layer);
      vec3 normal = -dir;
#if defined(SHADING_PHONG)
      vec3 us = (o + tHere * d) * fdims - 0.5;
      vec3 g = vec3(occupancyAt(us + vec3(0.5, 0, 0), value, layer) - occupancyAt(us - vec3(0.5, 0, 0), value, layer),
                    occupancyAt(us + vec3(0, 0.5, 0), value, layer) - occupancyAt(us - vec3(0, 0.5, 0), value, layer),
                    occupancyAt(us + vec3(0, 0, 0.5), value, layer) - occupancyAt(us - vec3(0, 0, 0.5), value, layer));
      vec3 m = normalToWorld * (-g * fdims);
      if (length(m) > 1e-6) {
        m = normalize(m);
        normal = dot(m, -dir) >= 0.0 ? m : -m;  // the side the ray comes from
      }
#endif
      vec3 c = shadeSurface(s.rgb, normal, L, H);
      acc += (1.0 - acc.a) * vec4(c * s.a, s.a);
      if (tHit < 0.0) tHit = tHere;
      if (acc.a >= earlyTermination) {
        done = true;
        break;
      }
    }
    tPrev = t;
  }
#else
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

  // Per layer, the label the ray is in (each layer's runs are composited on
  // their own: in a voxel of two overlapping segments both are drawn,
  // layer 0 first).
  ivec4 current = ivec4(-1);
  float t = tEnter;
  int maxSteps = dims.x + dims.y + dims.z + 3;
  for (int i = 0; i < maxSteps; ++i) {
#if defined(SKIP)
    ivec3 b = v / kBrick;
    if (texelFetch(occupancy, b, 0).r == 0.0) {
      // Nothing drawn in this brick: on to the voxel just past its exit face,
      // entered by that face, as the walk would have got there.
      vec3 lo = vec3(b * kBrick), hi = min(vec3((b + 1) * kBrick), fdims);
      vec3 tFar = max((lo - uo) / du, (hi - uo) / du);
      float tOut = min(tFar.x, min(tFar.y, tFar.z));
      if (tOut >= tExit) break;
      axis = tFar.x <= tFar.y && tFar.x <= tFar.z ? 0 : (tFar.y <= tFar.z ? 1 : 2);
      ivec3 w = clamp(ivec3(floor(uo + tOut * du)), ivec3(lo), ivec3(hi) - 1);
      w[axis] = stepDir[axis] > 0 ? int(hi[axis]) : int(lo[axis]) - 1;
      v = w;
      t = tOut;
      tNext = (vec3(v) + vec3(greaterThan(du, vec3(0.0))) - uo) / du;
      current = ivec4(-1);  // what lay behind was not drawn
      if (any(lessThan(v, ivec3(0))) || any(greaterThanEqual(v, dims))) break;
      continue;
    }
#endif
    ivec4 values = labelsAt(v);
    for (int layer = 0; layer < LAYERS; ++layer) {
      int value = values[layer];
      if (value == current[layer]) continue;
      current[layer] = value;
      vec4 s = styleOf(value, layer);
      if (s.a > 0.0) {
        vec3 n = -dir;
        if (axis >= 0) {
          vec3 m = vec3(0.0);
          m[axis] = -float(stepDir[axis]);
          n = normalize(normalToWorld * m);
        }
#if defined(SHADING_PHONG)
        n = labelNormal(v, value, layer, n, dir);
#endif
        vec3 c = shadeSurface(s.rgb, n, L, H);
        acc += (1.0 - acc.a) * vec4(c * s.a, s.a);
        if (tHit < 0.0) tHit = t;
      }
    }
    if (acc.a >= earlyTermination) break;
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
#endif
  outColor = acc;
  outDepth = tHit >= 0.0 ? normalizedDepth(tHit) : 1.0;
}
