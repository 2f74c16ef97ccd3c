// volume/ray_setup.glsl: a pixel's eye ray and where it runs through the
// volume's unit cube, shared by the ray casters of this module (their C++
// side sets these uniforms with ray_setup::setCameraUniforms), so that every
// renderer puts its samples at the same places.

// Camera: pixel ray = normalize(forward + x * tanHalfFov.x * right + y * tanHalfFov.y * up)
// for the pixel's x, y in [-1,1] (Camera::rayDirection).
uniform vec3 eye;
uniform vec3 camForward;
uniform vec3 camRight;
uniform vec3 camUp;
uniform vec2 tanHalfFov;    // (tan(fov/2) * aspect, tan(fov/2))
uniform vec2 nearFarPlane;  // the camera's near and far plane distances
uniform mat4 worldToModel;
uniform vec2 depthRange;    // world distances of depth 0 and depth 1

// A pixel's ray: world direction `dir` from the eye; in model space it is
// o + t * d for the world distance t (d is not renormalised, so t stays the
// world distance), inv = 1 / d kept away from zero; the ray is inside the
// cube and between the camera's near and far planes for t in [tEnter, tExit]
// (empty when tExit <= tEnter).
struct CubeRay {
  vec3 dir;
  vec3 o;
  vec3 d;
  vec3 inv;
  float tEnter;
  float tExit;
};

// The ray through texCoord ([0,1]^2, (0,0) bottom-left), by the slab test
// against the unit cube in model space.
CubeRay cubeRay(vec2 texCoord) {
  CubeRay r;
  vec2 ndc = texCoord * 2.0 - 1.0;
  r.dir = normalize(camForward + ndc.x * tanHalfFov.x * camRight + ndc.y * tanHalfFov.y * camUp);
  float cosAngle = dot(r.dir, camForward);
  float tMin = nearFarPlane.x / cosAngle;
  float tMax = nearFarPlane.y / cosAngle;
  r.o = (worldToModel * vec4(eye, 1.0)).xyz;
  r.d = mat3(worldToModel) * r.dir;
  vec3 dSafe = mix(r.d, vec3(1e-20), lessThan(abs(r.d), vec3(1e-20)));
  r.inv = 1.0 / dSafe;
  vec3 ta = -r.o * r.inv;
  vec3 tb = (1.0 - r.o) * r.inv;
  vec3 tLow = min(ta, tb);
  vec3 tHigh = max(ta, tb);
  r.tEnter = max(max(tLow.x, tLow.y), max(tLow.z, tMin));
  r.tExit = min(min(tHigh.x, tHigh.y), min(tHigh.z, tMax));
  return r;
}

// A fixed pseudo-random number in [0,1) per pixel (PCG hash): the offset of
// a DVR ray's samples, which turns the "wood grain" rings of equally spaced
// samples into fine, fixed noise.
float pixelJitter(uvec2 pixel) {
  uint v = pixel.x * 1973u + pixel.y * 9277u + 26699u;
  v = v * 747796405u + 2891336453u;
  v = ((v >> ((v >> 28u) + 4u)) ^ v) * 277803737u;
  v = (v >> 22u) ^ v;
  return float(v >> 8u) * (1.0 / 16777216.0);
}

// The output depth of world distance t: 0 at depthRange.x, below 1 for
// every hit (1 means "nothing").
float normalizedDepth(float t) {
  return clamp((t - depthRange.x) / (depthRange.y - depthRange.x), 0.0, 0.99999994);
}

// The headlight, from above-left of the eye: L towards the light, H the
// Blinn half vector of L and the direction to the eye (shading.glsl).
vec3 headlightDirection() { return normalize(-camForward + 0.35 * camUp - 0.25 * camRight); }
