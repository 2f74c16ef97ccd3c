// multichannel_raycaster/multichannel_raycaster.frag: one ray per pixel
// through a volume of CHANNELS (2..4) channels, each classified by its own
// transfer function row (see multichannel_raycaster.h for what each combine
// mode computes). Drawn by a FullscreenPass.
//
// Defines: one of COMBINE_OVER, COMBINE_SUM, COMBINE_MAX; one of
// SHADING_PHONG, SHADING_TONE, SHADING_NONE; CHANNELS = 2, 3 or 4.
// Lit (over, sum), a sample's combined colour is shaded once, by the
// channels' opacity-weighted gradient packed per voxel (gradient_pack.h):
// one more fetch a sample, made with the sample's own fetch. The
// per-channel loops run to CHANNELS, a constant, so they unroll and an
// absent channel costs nothing (llvmpipe executes both sides of a branch).
//
// Outputs as raycaster.frag's: premultiplied colour, linear depth (1 where
// nothing is hit).
#include "../raycaster/shading.glsl"
#include "../ray_setup.glsl"

in vec2 texCoord;  // [0,1]^2, (0,0) bottom-left; pixel centres
layout(location = 0) out vec4 outColor;
layout(location = 1) out float outDepth;

// The volume's channels, component c = channel c, as stored (VolumeTextures::getChannels).
uniform sampler3D volume;
// Sampled component -> that channel's transfer table x (its own value
// range to [0,1], then the table's layout).
uniform vec4 channelToTfScale;
uniform vec4 channelToTfOffset;
// Row c (y = (c + 0.5) / 4) is channel c's function: rgb colour, a = sqrt of
// the opacity per step (over, sum) or the opacity as it is (max).
uniform sampler2D transferFunctions;

// rgb = the channels' weighted world gradient direction times its
// confidence, * 0.5 + 0.5 (raycaster/pack_volume.glsl); lit variants only.
uniform sampler3D litGradient;

uniform float stepLength;      // world units between samples
uniform float depthThreshold;
uniform float earlyTermination;

// Samples per trip of the ray march, the loop condition tested once a trip
// (as raycaster.frag's kUnroll, for the same reason).
const int kUnroll = 8;

vec4 classify(int c, float sampled) {
  return texture(transferFunctions, vec2(sampled * channelToTfScale[c] + channelToTfOffset[c], (float(c) + 0.5) * 0.25));
}

void main() {
  CubeRay ray = cubeRay(texCoord);
  float tEnter = ray.tEnter;
  float tExit = ray.tExit;
#if defined(COMBINE_MAX)
  float phase = 0.5;  // as the RayCaster's MIP: samples at entry + (i + 0.5) step
#else
  float phase = pixelJitter(uvec2(gl_FragCoord.xy));
#endif
  float span = tExit - tEnter;
  int last = span > 0.0 ? int(ceil(span / stepLength - phase)) : 0;
  vec3 p0 = ray.o + (tEnter + phase * stepLength) * ray.d;
  vec3 dp = ray.d * stepLength;
  vec3 p = p0;

#if defined(COMBINE_MAX)
  vec4 m = vec4(-3.4e38);
  ivec4 maxIndex = ivec4(-1);
  for (int i = 0; i < last; i += kUnroll) {
    p = p0 + float(i) * dp;
    for (int k = 0; k < kUnroll; ++k) {
      vec4 s = texture(volume, p);
      bvec4 greater = i + k < last ? greaterThan(s, m) : bvec4(false);
      m = mix(m, s, greater);
      maxIndex = mix(maxIndex, ivec4(i + k), greater);
      p += dp;
    }
  }
  vec4 sum = vec4(0.0);
  int nearest = 0x7fffffff;
  for (int c = 0; c < CHANNELS; ++c) {
    vec4 t = maxIndex[c] >= 0 ? classify(c, m[c]) : vec4(0.0);
    sum += vec4(t.rgb * t.a, t.a);
    nearest = t.a > 0.0 ? min(nearest, maxIndex[c]) : nearest;
  }
  outColor = min(sum, vec4(1.0));
  outDepth = nearest != 0x7fffffff ? normalizedDepth(tEnter + (float(nearest) + 0.5) * stepLength) : 1.0;

#else
  vec3 L = headlightDirection();
  vec3 H = normalize(L - ray.dir);
  vec4 acc = vec4(0.0);
  int depthIndex = -1;
  for (int i = 0; i < last && acc.a < earlyTermination; i += kUnroll) {
    p = p0 + float(i) * dp;
    // A trip's fetches first, its compositing after: the eight samples'
    // fetches (and gradients) do not depend on each other, and only so
    // apart does the CPU overlap their cache misses under llvmpipe. Fetched
    // one sample at a time, between the compositing, a lit frame took 1.3x
    // as long (bench_multichannel, docs/performance.md). Same samples, same
    // picture.
    vec4 samples[kUnroll];
#if !defined(SHADING_NONE)
    vec3 gradients[kUnroll];
#endif
    for (int k = 0; k < kUnroll; ++k) {
      samples[k] = texture(volume, p);
#if !defined(SHADING_NONE)
      gradients[k] = texture(litGradient, p).rgb;
#endif
      p += dp;
    }
    for (int k = 0; k < kUnroll; ++k) {
      vec4 s = samples[k];
#if defined(COMBINE_OVER)
      vec3 weighted = vec3(0.0);
      float opacitySum = 0.0;
      float transparency = 1.0;
#else
      vec4 emitted = vec4(0.0);
#endif
      for (int c = 0; c < CHANNELS; ++c) {
        vec4 t = classify(c, s[c]);
        float a = t.a * t.a;
        vec3 rgb = t.rgb;
#if defined(COMBINE_OVER)
        weighted += rgb * a;
        opacitySum += a;
        transparency *= 1.0 - a;
#else
        emitted += vec4(rgb * a, a);
#endif
      }
#if defined(COMBINE_OVER)
      float alpha = 1.0 - transparency;
      vec4 sampleColor = opacitySum > 0.0 ? vec4(weighted * (alpha / opacitySum), alpha) : vec4(0.0);
#else
      vec4 sampleColor = min(emitted, vec4(1.0));
#endif
#if !defined(SHADING_NONE)
      // Lit: the sample's colour (not premultiplied) shaded once. Shading is
      // linear in the colour but for the highlight, so lighting the combined
      // colour equals lighting each channel's by the same normal, the
      // highlight weighted by the opacity.
      vec3 color = sampleColor.a > 0.0 ? sampleColor.rgb / sampleColor.a : vec3(0.0);
      color = shadeSample(color, gradients[k] * 2.0 - 1.0, L, H);
      sampleColor.rgb = color * sampleColor.a;
#endif
      sampleColor = i + k < last ? sampleColor : vec4(0.0);
      acc += (1.0 - acc.a) * sampleColor;
      depthIndex = (depthIndex < 0 && acc.a > 0.0 && acc.a >= depthThreshold) ? i + k : depthIndex;
    }
  }
  outColor = acc;
  outDepth = depthIndex >= 0 ? normalizedDepth(tEnter + (float(depthIndex) + phase) * stepLength) : 1.0;
#endif
}
