// raycaster/pack_volume.glsl: a COMPUTE shader (see raycaster.h, "GPU
// resources"). One invocation per voxel writes the packed texture the ray
// march reads with one fetch per sample:
//   rgb = n * confidence * 0.5 + 0.5   n: unit world-space gradient direction
//                                        (towards higher values)
//   a   = the value                      PACK_RGBA8: the source texel as is
//                                        (the uint8 byte / 255, exact);
//                                        otherwise the normalised value
// confidence = |gradient| / gradientReference, at most 1: where the volume is
// flat the gradient has no direction and the shading fades out.
// Defines: PACK_RGBA8 or PACK_RGBA16 (the image format).
layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;

uniform sampler3D volume;   // the volume's own texture (VolumeTextures)
uniform float valueScale;   // texel -> normalised value
uniform float valueOffset;
uniform ivec3 dims;
// Central difference in voxel steps (normalised value) -> world gradient
// (normalised value per mm): inverse transpose of model-to-world times the
// grid's dimensions, divided by 2.
uniform mat3 gradientToWorld;
uniform float gradientReference;  // world gradient magnitude of full confidence

#if defined(PACK_RGBA8)
layout(rgba8) uniform writeonly image3D packedImage;
#else
layout(rgba16) uniform writeonly image3D packedImage;
#endif

float valueAt(ivec3 i) {
  return texelFetch(volume, clamp(i, ivec3(0), dims - 1), 0).r * valueScale + valueOffset;
}

void main() {
  ivec3 i = ivec3(gl_GlobalInvocationID);
  if (any(greaterThanEqual(i, dims))) return;
  float texel = texelFetch(volume, i, 0).r;
  // Sobel-style gradient: the central difference along each axis, smoothed
  // with weights (1,2,1)/4 over the two others. Equal to the plain central
  // difference for a linear field, but much smoother on the staircase of
  // voxelised surfaces (no terraces in the shading).
  vec3 g = vec3(0.0);
  for (int c = -1; c <= 1; ++c) {
    for (int b = -1; b <= 1; ++b) {
      float w = (c == 0 ? 0.5 : 0.25) * (b == 0 ? 0.5 : 0.25);
      g.x += w * (valueAt(i + ivec3(1, b, c)) - valueAt(i + ivec3(-1, b, c)));
      g.y += w * (valueAt(i + ivec3(b, 1, c)) - valueAt(i + ivec3(b, -1, c)));
      g.z += w * (valueAt(i + ivec3(b, c, 1)) - valueAt(i + ivec3(b, c, -1)));
    }
  }
  vec3 world = gradientToWorld * g;
  float len = length(world);
  vec3 n = len > 0.0 ? world / len : vec3(0.0);
  float confidence = clamp(len / gradientReference, 0.0, 1.0);
#if defined(PACK_RGBA8)
  float value = texel;
#else
  float value = clamp(texel * valueScale + valueOffset, 0.0, 1.0);
#endif
  imageStore(packedImage, i, vec4(n * confidence * 0.5 + 0.5, value));
}
