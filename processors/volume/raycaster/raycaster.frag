// raycaster/raycaster.frag: one ray per pixel through the volume (see
// raycaster.h for what each mode computes). Drawn by a FullscreenPass.
//
// Defines: exactly one of MODE_DVR, MODE_MIP, MODE_MINIP, MODE_ISO; one of SHADING_PHONG,
// SHADING_TONE, SHADING_NONE; optionally PACKED (DVR with shading: samples
// come from the packed value + gradient texture, else from the volume's own
// texture), SKIP (empty-space skipping), CLIP, HIGHLIGHT, GEOMETRY and
// REGION (sort-last rendering: only the samples inside a box of the cube)
// and BRICK (with REGION: the textures hold only a box of the volume).
//
// BRICK: the rays, samples and every model-space uniform are the whole
// volume's, as if it were drawn, and each texture fetch maps its point into
// the box the textures hold (brickTexCoord). So that a rank samples what
// the single-process render samples, to the bit on llvmpipe, the point is
// first rounded, in the whole's voxel units, to the 1/256 of a voxel that
// llvmpipe's 8-bit filter weights resolve, the rounding it does itself:
// the box's coordinate, computed another way, then falls on the same
// weights instead of one 1/256 off now and then (which moved one pixel of
// a DVR by 4/255 at a steep transfer function). Elsewhere the filter's own
// precision decides how close the two come.
// Variants are defines rather than uniforms because llvmpipe executes both
// sides of every branch, uniform or not: a feature that is off must cost
// nothing.
//
// Outputs follow gl/render_target.h: premultiplied colour, and depth that is
// linear in the distance from the eye, 0 at depthRange.x, 1 at depthRange.y,
// exactly 1 where the ray hits nothing.
#include "shading.glsl"
#include "../ray_setup.glsl"

in vec2 texCoord;  // [0,1]^2, (0,0) bottom-left; pixel centres
layout(location = 0) out vec4 outColor;
layout(location = 1) out float outDepth;
#if defined(MODE_MINIP)
// The minimum intensity projection is the maximum one of the negated
// values: one loop for both, and sort-last composites both by the maximum.
#define MODE_MIP
const float kExtremumSign = -1.0;
#else
const float kExtremumSign = 1.0;
#endif
#if defined(REGION) && defined(MODE_MIP)
// Sort-last MIP: the ray's maximum (raw; MinIP: of the negated raw values),
// the key the ranks composite by; minus infinity where this region took no
// sample.
layout(location = 2) out float outKey;
#endif

#if defined(PACKED)
// The packed volume (pack_volume.glsl): rgb normal * confidence, a value.
uniform sampler3D packedVolume;
#endif
// The volume's own texture and its mapping to normalised values.
uniform sampler3D volume;
uniform vec2 volumeToValue;
// A raw sample (packed a, or the volume texture's r) -> transfer function
// texture coordinate (value mapping and table layout in one), and -> the
// normalised value.
uniform vec2 rawToTf;
uniform vec2 rawToValue;
uniform vec3 voxelModel;       // one voxel in model units (1 / dims)
uniform vec3 voxelDims;        // the grid of the model space (dims): model -> voxel coordinates

#if defined(BRICK)
uniform vec3 brickOrigin;  // the textures' first voxel in the grid
uniform vec3 brickDims;    // and how many voxels they hold
vec3 brickTexCoord(vec3 p) {
  vec3 weights = round(p * voxelDims * 256.0);
  return (weights / 256.0 - brickOrigin) / brickDims;
}
// Voxel coordinates in the textures' box (the empty-space map is the box's).
vec3 textureVoxel(vec3 p) { return p * voxelDims - brickOrigin; }
#else
vec3 brickTexCoord(vec3 p) { return p; }
vec3 textureVoxel(vec3 p) { return p * voxelDims; }
#endif
uniform mat3 gradientToWorld;  // central difference (voxel steps) -> world gradient
// rgb: colour; a: sqrt(opacity), for DVR already corrected for the step.
uniform sampler2D transferFunction;

// The camera and the pixel's ray through the cube: volume/ray_setup.glsl.
uniform float stepLength;   // world units between samples

uniform float depthThreshold;    // DVR
uniform float earlyTermination;  // DVR
uniform float isoRaw;            // ISO: iso value in raw sample units
uniform float isoValue;          // ISO: normalised
uniform vec3 isoColor;           // ISO: surface colour

// In model space: dot(xyz, p) - w is the signed world distance from the plane.
uniform vec4 clipPlaneModel;
uniform vec3 clipNormalWorld;
uniform float highlightHalfThickness;
uniform vec3 highlightColor;

#if defined(REGION)
// The part of the unit cube (model space) whose samples this render takes;
// the samples stay on the whole cube's lattice (tEnter + (i + phase) step),
// so the parts of neighbouring renders meet without a gap or an overlap.
uniform vec3 regionLo;
uniform vec3 regionHi;
#endif

#if defined(GEOMETRY)
// Opaque geometry in the same camera (an Image: rows top to bottom).
uniform sampler2D geometryColor;  // premultiplied
uniform sampler2D geometryDepth;  // linear normalised, 1 = nothing
uniform vec2 geometryDepthRange;  // its eye distances of depth 0 and 1
#endif

// Samples per trip of the ray-march loops. Their loop condition (end of the
// ray, early termination, first hit) is tested once per kUnroll samples and
// the samples past the end are masked off: on llvmpipe a per-sample `break`
// makes every later assignment in the loop a masked one and costs about a
// third of the DVR loop.
const int kUnroll = 8;

#if defined(SKIP)
// Empty-space skipping (data/empty_space.h): per brick of brickSize^3
// voxels, the Chebyshev distance in bricks to the nearest brick that must be
// sampled (x 255). DVR and ISO read r; MIP reads the channel of the highest
// of mipLevels its maximum has reached.
uniform sampler3D emptySpace;
uniform ivec3 brickCount;
uniform float brickSize;
uniform vec4 mipLevels;  // normalised, ascending

// Whole trips of kUnroll steps the ray may leap from model point p
// (direction du voxels per step, invDu its reciprocal) given the brick
// distance d, as steps: up to where it leaves the cube of bricks within d - 1
// of p's brick, all of which are empty. Whole trips keep the loop's trips
// where they are without skipping, so DVR's early termination (tested once
// a trip) stops at the same sample and the picture does not change.
int leapSteps(vec3 p, vec3 du, vec3 invDu, float d) {
  vec3 u = textureVoxel(p);
  vec3 b = floor(u / brickSize);
  vec3 lo = (b - (d - 1.0)) * brickSize;
  vec3 hi = (b + d) * brickSize;
  vec3 edge = (mix(lo, hi, greaterThan(du, vec3(0.0))) - u) * invDu;
  float exitSteps = min(min(edge.x, edge.y), edge.z);
  return d > 0.5 ? (int(max(exitSteps, 0.0)) / kUnroll) * kUnroll : 0;
}
vec4 brickDistances(vec3 p) {
  ivec3 b = clamp(ivec3(floor(textureVoxel(p) / brickSize)), ivec3(0), brickCount - 1);
  return texelFetch(emptySpace, b, 0) * 255.0;
}
#endif


#if defined(MODE_ISO)
float valueAt(vec3 p) {
  return texture(volume, brickTexCoord(p)).r * volumeToValue.x + volumeToValue.y;
}
// Sobel-style gradient at p (as pack_volume.glsl computes it per voxel):
// central differences smoothed with (1,2,1)/4 across, in voxel steps.
vec3 worldGradient(vec3 p) {
  vec3 g = vec3(0.0);
  for (int c = -1; c <= 1; ++c) {
    for (int b = -1; b <= 1; ++b) {
      float w = (c == 0 ? 0.5 : 0.25) * (b == 0 ? 0.5 : 0.25);
      vec3 ox = voxelModel * vec3(1.0, b, c);
      vec3 oy = voxelModel * vec3(b, 1.0, c);
      vec3 oz = voxelModel * vec3(b, c, 1.0);
      vec3 mx = voxelModel * vec3(-1.0, b, c);
      vec3 my = voxelModel * vec3(b, -1.0, c);
      vec3 mz = voxelModel * vec3(b, c, -1.0);
      g += w * vec3(valueAt(p + ox) - valueAt(p + mx), valueAt(p + oy) - valueAt(p + my),
                    valueAt(p + oz) - valueAt(p + mz));
    }
  }
  return gradientToWorld * g;
}
#endif

void main() {
  // The ray through the unit cube in model space; t stays the world
  // distance along `dir` because the model ray is not renormalised.
  CubeRay ray = cubeRay(texCoord);
  vec3 dir = ray.dir;
  vec3 o = ray.o;
  vec3 d = ray.d;
  vec3 inv = ray.inv;
  float tEnter = ray.tEnter;
  float tExit = ray.tExit;
  bool enteredAtPlane = false;

#if defined(CLIP) || defined(HIGHLIGHT)
  // Signed distance from the plane along the ray: planeAt0 + t * planeRate.
  float planeAt0 = dot(clipPlaneModel.xyz, o) - clipPlaneModel.w;
  float planeRate = dot(clipPlaneModel.xyz, d);
#endif
#if defined(CLIP)
  // Keep dot(n, p) >= w.
  if (abs(planeRate) > 1e-12) {
    float tPlane = -planeAt0 / planeRate;
    if (planeRate > 0.0) {
      enteredAtPlane = tPlane > tEnter;
      tEnter = max(tEnter, tPlane);
    } else {
      tExit = min(tExit, tPlane);
    }
  } else if (planeAt0 < 0.0) {
    tExit = tEnter - 1.0;
  }
#endif

#if defined(GEOMETRY)
  // The geometry stops the ray where it is (its depth is the eye distance
  // along this same ray, as t is).
  vec2 geometryCoord = vec2(texCoord.x, 1.0 - texCoord.y);
  vec4 geometryRgba = texture(geometryColor, geometryCoord);
  float geometryNormalized = texture(geometryDepth, geometryCoord).r;
  float tGeometry = geometryNormalized < 1.0
                        ? mix(geometryDepthRange.x, geometryDepthRange.y, geometryNormalized) : 3.4e38;
  tExit = min(tExit, tGeometry);
#endif

#if defined(MODE_DVR)
  // DVR offsets each ray's samples by a per-pixel pseudo-random fraction of
  // a step, which turns the "wood grain" rings that equally spaced samples
  // draw on sharp surfaces into fine, fixed noise. MIP and ISO keep the
  // samples at t = entry + (i + 0.5) * step (ISO refines its hit anyway).
  float phase = pixelJitter(uvec2(gl_FragCoord.xy));
#else
  float phase = 0.5;
#endif
  float span = tExit - tEnter;
  int steps = span > 0.0 ? int(ceil(span / stepLength - phase)) : 0;
  // The samples [first, last) of the ray: all of them, or those in the region.
  int first = 0;
  int last = steps;
#if defined(REGION)
  {
    // The same slab test as the cube's: a plane two regions share gives both
    // the same t, so a sample is in exactly one of them.
    vec3 ra = (regionLo - o) * inv;
    vec3 rb = (regionHi - o) * inv;
    vec3 rLow = min(ra, rb);
    vec3 rHigh = max(ra, rb);
    float rEnter = max(max(rLow.x, rLow.y), rLow.z);
    float rExit = min(min(rHigh.x, rHigh.y), rHigh.z);
    first = clamp(int(ceil((rEnter - tEnter) / stepLength - phase)), 0, steps);
    last = rExit > rEnter ? clamp(int(ceil((rExit - tEnter) / stepLength - phase)), first, steps) : first;
  }
#endif
  vec3 p0 = o + (tEnter + phase * stepLength) * d;
  vec3 p = p0;
  vec3 dp = d * stepLength;
#if defined(HIGHLIGHT)
  float plane0 = planeAt0 + (tEnter + phase * stepLength) * planeRate;
  float planeDistance = plane0;
  float planeStep = planeRate * stepLength;
#endif

  // Each trip starts from the ray's start and its index, not from the
  // positions summed so far: the samples are then the same, to the bit,
  // with or without leaps.
#if defined(HIGHLIGHT)
#define TRIP_START(i) { p = p0 + float(i) * dp; planeDistance = plane0 + float(i) * planeStep; }
#else
#define TRIP_START(i) { p = p0 + float(i) * dp; }
#endif
#if defined(SKIP)
  vec3 du = dp * voxelDims;
  vec3 invDu = 1.0 / mix(du, vec3(1e-20), lessThan(abs(du), vec3(1e-20)));
#define LEAP(n) { i += n; TRIP_START(i) }
#endif

  vec3 L = headlightDirection();
  vec3 H = normalize(L - dir);

#if defined(MODE_DVR)
  vec4 acc = vec4(0.0);
  int depthIndex = -1;
  for (int i = first; i < last && acc.a < earlyTermination; i += kUnroll) {
    TRIP_START(i)
#if defined(SKIP)
    LEAP(leapSteps(p, du, invDu, brickDistances(p).r))
#endif
    // The trip's fetches first, its compositing after: they do not depend
    // on each other, and only so apart does the CPU overlap their cache
    // misses under llvmpipe (DVR frames 5 to 12 % shorter,
    // docs/performance.md). The same positions, summed as before: the same
    // picture.
#if defined(PACKED)
    vec4 fetched[kUnroll];
#define FETCH(q) texture(packedVolume, brickTexCoord(q))
#else
    float fetched[kUnroll];
#define FETCH(q) texture(volume, brickTexCoord(q)).r
#endif
    {
      vec3 q = p;
      for (int k = 0; k < kUnroll; ++k) { fetched[k] = FETCH(q); q += dp; }
    }
#undef FETCH
    for (int k = 0; k < kUnroll; ++k) {
#if defined(PACKED)
      vec4 s = fetched[k];
      vec4 c = texture(transferFunction, vec2(s.a * rawToTf.x + rawToTf.y, 0.5));
      vec3 rgb = shadeSample(c.rgb, s.rgb * 2.0 - 1.0, L, H);
#else
      vec4 c = texture(transferFunction, vec2(fetched[k] * rawToTf.x + rawToTf.y, 0.5));
      vec3 rgb = c.rgb;
#endif
      float alpha = i + k < last ? c.a * c.a : 0.0;
#if defined(HIGHLIGHT)
      bool cut = abs(planeDistance) < highlightHalfThickness && alpha > 0.0;
      rgb = cut ? highlightColor : rgb;
      alpha = cut ? 1.0 : alpha;
      planeDistance += planeStep;
#endif
      float w = (1.0 - acc.a) * alpha;
      acc += vec4(rgb * w, w);
      depthIndex = (depthIndex < 0 && acc.a > 0.0 && acc.a >= depthThreshold) ? i + k : depthIndex;
      p += dp;
    }
  }
  outColor = acc;
  outDepth = depthIndex >= 0 ? normalizedDepth(tEnter + (float(depthIndex) + phase) * stepLength) : 1.0;

#elif defined(MODE_MIP)
  float m = -3.4e38;
  int maxIndex = -1;
#if defined(HIGHLIGHT)
  int cutIndex = -1;
#endif
  for (int i = first; i < last; i += kUnroll) {
    TRIP_START(i)
#if defined(SKIP)
    {
      // Once the ray has a maximum, the bricks that cannot exceed it go.
      int reached = int(dot(vec4(greaterThanEqual(vec4(m * rawToValue.x + rawToValue.y), mipLevels)), vec4(1.0)));
      float d = maxIndex < 0 || reached == 0 ? 0.0 : brickDistances(p)[reached - 1];
      LEAP(leapSteps(p, du, invDu, d))
    }
#endif
    for (int k = 0; k < kUnroll; ++k) {
      float a = kExtremumSign * texture(volume, brickTexCoord(p)).r;
      bool greater = a > m && i + k < last;
      m = greater ? a : m;
      maxIndex = greater ? i + k : maxIndex;
#if defined(HIGHLIGHT)
      float visible = texture(transferFunction, vec2(kExtremumSign * a * rawToTf.x + rawToTf.y, 0.5)).a;
      bool cut = cutIndex < 0 && i + k < last && abs(planeDistance) < highlightHalfThickness && visible > 0.0;
      cutIndex = cut ? i + k : cutIndex;
      planeDistance += planeStep;
#endif
      p += dp;
    }
  }
  vec4 c = maxIndex >= 0 ? texture(transferFunction, vec2(kExtremumSign * m * rawToTf.x + rawToTf.y, 0.5)) : vec4(0.0);
  float alpha = c.a;
  outColor = vec4(c.rgb * alpha, alpha);
  outDepth = alpha > 0.0 ? normalizedDepth(tEnter + (float(maxIndex) + 0.5) * stepLength) : 1.0;
#if defined(REGION)
  outKey = maxIndex >= 0 ? m : uintBitsToFloat(0xff800000u);
#endif
#if defined(HIGHLIGHT)
  if (cutIndex >= 0) {
    outColor = vec4(highlightColor, 1.0);
    outDepth = normalizedDepth(tEnter + (float(cutIndex) + 0.5) * stepLength);
  }
#endif

#elif defined(MODE_ISO)
  int hitIndex = -1;
  for (int i = first; i < last && hitIndex < 0; i += kUnroll) {
    TRIP_START(i)
#if defined(SKIP)
    LEAP(leapSteps(p, du, invDu, brickDistances(p).r))
#endif
    for (int k = 0; k < kUnroll; ++k) {
      float a = texture(volume, brickTexCoord(p)).r;
      bool hit = hitIndex < 0 && i + k < last && a >= isoRaw;
      hitIndex = hit ? i + k : hitIndex;
      p += dp;
    }
  }
  outColor = vec4(0.0);
  outDepth = 1.0;
  if (hitIndex >= 0) {
    // Bisection between the previous sample (or the ray's start) and the hit.
    float hi = tEnter + (float(hitIndex) + 0.5) * stepLength;
    float lo = hitIndex > 0 ? hi - stepLength : tEnter;
    bool cap = hitIndex == 0 && valueAt(o + lo * d) >= isoValue;
    float t = lo;
    if (!cap) {
      for (int k = 0; k < 8; ++k) {
        float mid = 0.5 * (lo + hi);
        bool inside = valueAt(o + mid * d) >= isoValue;
        hi = inside ? mid : hi;
        lo = inside ? lo : mid;
      }
      t = 0.5 * (lo + hi);
    }
    vec3 q = o + t * d;
    vec3 n;
    if (cap) {
      n = enteredAtPlane ? clipNormalWorld : -dir;
    } else {
      vec3 g = worldGradient(q);
      float gLength = length(g);
      n = gLength > 0.0 ? -g / gLength : -dir;  // outwards: towards lower values
    }
    n = faceforward(n, dir, n);
    vec3 rgb = shadeSurface(isoColor, n, L, H);
#if defined(HIGHLIGHT)
    float qDistance = planeAt0 + t * planeRate;
    rgb = abs(qDistance) < highlightHalfThickness ? highlightColor : rgb;
#endif
    outColor = vec4(rgb, 1.0);
    outDepth = normalizedDepth(t);
  }
#endif
#if defined(GEOMETRY)
  // What the ray gathered, over the geometry behind it; the depth is the
  // volume's first hit, else the geometry's.
  outColor += (1.0 - outColor.a) * geometryRgba;
  outDepth = outDepth < 1.0 ? outDepth : (geometryNormalized < 1.0 ? normalizedDepth(tGeometry) : 1.0);
#endif
}
