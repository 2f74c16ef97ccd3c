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
// Defines: PACK_RGBA8 or PACK_RGBA16 (the image format); with PACK_RGBA8,
// optionally CHANNELS = 2..4 (the MultiChannelRayCaster's lit gradient,
// gradient_pack.h): the texels are the channels, each channel's gradient is
// taken as the one value's is, and the packed direction is their sum, each
// weighted by its channel's opacity at the voxel (channelWeight below); the
// alpha written is 0 (not read).
// Work: each invocation walks up one (x, y) column for a chunk of kChunk
// slices, keeping the 3x3 neighbourhoods of the slices below, at and above
// the current voxel in registers, so that each step fetches 9 texels rather
// than the 27 of the gradient's 3x3x3 neighbourhood. (Shared memory tiles
// would fetch fewer, but barriers are slow on llvmpipe.)
layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;
const int kChunk = 16;  // slices per invocation; the dispatch's z is ceil(dims.z / kChunk)

uniform sampler3D volume;   // the volume's own texture (VolumeTextures)
uniform float valueScale;   // texel -> normalised value
uniform float valueOffset;
uniform ivec3 dims;
// Central difference in voxel steps (normalised value) -> world gradient
// (normalised value per mm): inverse transpose of model-to-world times the
// grid's dimensions, divided by 2.
uniform mat3 gradientToWorld;
uniform float gradientReference;  // world gradient magnitude of full confidence

#if defined(CHANNELS)
#define Texel vec4
uniform vec4 channelScale;  // texel component -> that channel's normalised value
// Channel c's weight: its opacity a (its function's key alpha, row c of
// exactFunctions at its table x = texel * channelToTfScale + channelToTfOffset)
// plus 1e-3 if its function shows anything at all (channelShown), so that
// where every channel is transparent the shown channels count alike, and a
// hidden channel never counts.
uniform vec4 channelToTfScale;
uniform vec4 channelToTfOffset;
uniform vec4 channelShown;  // 1: the function has an opacity above 0 somewhere
uniform sampler2D exactFunctions;
Texel fetchTexel(ivec3 p) { return texelFetch(volume, p, 0); }
#else
#define Texel float
Texel fetchTexel(ivec3 p) { return texelFetch(volume, p, 0).r; }
#endif

#if defined(PACK_RGBA8)
layout(rgba8) uniform writeonly image3D packedImage;
#else
layout(rgba16) uniform writeonly image3D packedImage;
#endif

// The raw texels of the 3x3 neighbourhood of (xy) in slice z, clamped to the
// volume; index (dy + 1) * 3 + (dx + 1).
void loadSlice(ivec2 xy, int z, out Texel s[9]) {
  int zc = clamp(z, 0, dims.z - 1);
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx)
      s[(dy + 1) * 3 + dx + 1] = fetchTexel(ivec3(clamp(xy + ivec2(dx, dy), ivec2(0), dims.xy - 1), zc));
}

void main() {
  ivec2 xy = ivec2(gl_GlobalInvocationID.xy);
  if (xy.x >= dims.x || xy.y >= dims.y) return;
  int z0 = int(gl_GlobalInvocationID.z) * kChunk;
  int z1 = min(z0 + kChunk, dims.z);
  Texel below[9], here[9], above[9];
  loadSlice(xy, z0 - 1, below);
  loadSlice(xy, z0, here);
  for (int z = z0; z < z1; ++z) {
    loadSlice(xy, z + 1, above);
    // Sobel-style gradient: the central difference along each axis,
    // smoothed with weights (1,2,1)/4 over the two others. Equal to the
    // plain central difference for a linear field, but much smoother on the
    // staircase of voxelised surfaces (no terraces in the shading).
    const float w[3] = float[3](0.25, 0.5, 0.25);
    Texel gx = Texel(0.0), gy = Texel(0.0), gz = Texel(0.0);
    for (int b = 0; b < 3; ++b) {
      // x: rows b of the three slices; y: columns b; z: all nine of above - below.
      gx += w[b] * (0.25 * (below[b * 3 + 2] - below[b * 3]) + 0.5 * (here[b * 3 + 2] - here[b * 3]) +
                     0.25 * (above[b * 3 + 2] - above[b * 3]));
      gy += w[b] * (0.25 * (below[6 + b] - below[b]) + 0.5 * (here[6 + b] - here[b]) +
                     0.25 * (above[6 + b] - above[b]));
      for (int c = 0; c < 3; ++c) gz += w[b] * w[c] * (above[b * 3 + c] - below[b * 3 + c]);
    }
#if defined(CHANNELS)
    vec3 world = vec3(0.0);
    float weights = 0.0;
    for (int c = 0; c < CHANNELS; ++c) {
      float x = here[4][c] * channelToTfScale[c] + channelToTfOffset[c];
      float weight = texture(exactFunctions, vec2(x, (float(c) + 0.5) * 0.25)).a + 1e-3 * channelShown[c];
      world += weight * (gradientToWorld * (vec3(gx[c], gy[c], gz[c]) * channelScale[c]));
      weights += weight;
    }
    world = weights > 0.0 ? world / weights : vec3(0.0);
#else
    vec3 world = gradientToWorld * (vec3(gx, gy, gz) * valueScale);
#endif
    float len = length(world);
    vec3 n = len > 0.0 ? world / len : vec3(0.0);
    float confidence = clamp(len / gradientReference, 0.0, 1.0);
#if defined(CHANNELS)
    float value = 0.0;
#elif defined(PACK_RGBA8)
    float value = here[4];
#else
    float value = clamp(here[4] * valueScale + valueOffset, 0.0, 1.0);
#endif
    imageStore(packedImage, ivec3(xy, z), vec4(n * confidence * 0.5 + 0.5, value));
    below = here;
    here = above;
  }
}
