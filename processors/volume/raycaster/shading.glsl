// raycaster/shading.glsl: lighting of a sample from its normal, for DVR and
// isosurfaces. One of SHADING_PHONG, SHADING_TONE, SHADING_NONE is defined.
//
// The light is a headlight (from the eye, slightly above and left of it),
// given per ray: L towards the light, H the Blinn half vector of L and the
// direction to the eye.

const float kAmbient = 0.3;
const float kDiffuse = 0.7;
const float kSpecular = 0.35;

// x^32 by five squarings (pow() costs far more per sample on llvmpipe).
float pow32(float x) {
  x *= x; x *= x; x *= x; x *= x;
  return x * x;
}

// The lit colour of a DVR sample, from its packed gradient g = n * c (unit
// direction n, confidence c in [0,1]; see pack_volume.glsl), interpolated
// between voxels. Lighting is two-sided (|n.L|: a semi-transparent volume
// has no outside). Where the interpolated g is short (flat regions, whose
// gradient has no direction, and the voxels just inside a sharp surface) the
// shading fades to the unshaded colour; weight = min(1, 3 |g|) keeps it full
// across most of a surface's one-voxel ramp, so that the colour does not
// change with where in the ramp a sample falls (no rings).
vec3 shadeSample(vec3 color, vec3 g, vec3 L, vec3 H) {
#if defined(SHADING_PHONG) || defined(SHADING_TONE)
  float g2 = max(dot(g, g), 1e-8);
  float inverseLength = inversesqrt(g2);
  vec3 n = g * inverseLength;
  float weight = min(3.0 * g2 * inverseLength, 1.0);
  float facing = abs(dot(n, L));
  float specular = pow32(abs(dot(n, H)));
#endif
#if defined(SHADING_PHONG)
  vec3 lit = color * (kAmbient + kDiffuse * facing) + vec3(kSpecular * specular);
  return mix(color, lit, weight);
#elif defined(SHADING_TONE)
  vec3 cool = vec3(0.0, 0.0, 0.45) + 0.45 * color;
  vec3 warm = vec3(0.45, 0.4, 0.0) + 0.65 * color;
  vec3 lit = mix(cool, warm, facing) + vec3(0.25 * specular);
  return mix(color, lit, weight);
#else
  return color;
#endif
}

// The lit colour of a surface point with unit normal n facing the viewer (ISO).
vec3 shadeSurface(vec3 color, vec3 n, vec3 L, vec3 H) {
#if defined(SHADING_PHONG)
  float diffuse = max(dot(n, L), 0.0);
  float specular = pow32(max(dot(n, H), 0.0));
  return color * (kAmbient + kDiffuse * diffuse) + vec3(kSpecular * specular);
#elif defined(SHADING_TONE)
  // Gooch et al. 1998: from a cool (blue) to a warm (yellow) tone, each
  // mixed with the object's colour, by how much the normal faces the light.
  float t = 0.5 + 0.5 * dot(n, L);
  vec3 cool = vec3(0.0, 0.0, 0.45) + 0.45 * color;
  vec3 warm = vec3(0.45, 0.4, 0.0) + 0.65 * color;
  float specular = pow32(max(dot(n, H), 0.0));
  return mix(cool, warm, t) + vec3(0.25 * specular);
#else
  return color;
#endif
}
