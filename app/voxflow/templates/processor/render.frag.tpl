// @NAME@: the maximum of each pixel's ray through the volume along -z
// (model space), in a colour. Outputs follow voxflow/gl/render_target.h.
in vec2 texCoord;
layout(location = 0) out vec4 outColor;
layout(location = 1) out float outDepth;

uniform sampler3D volumeTexture;
uniform float valueScale;   // sampled value -> normalised data value
uniform float valueOffset;
uniform vec4 color;         // straight RGBA
uniform int samples;

void main() {
  float best = 0.0;
  float bestDepth = 1.0;
  for (int i = 0; i < samples; ++i) {
    float depth = (float(i) + 0.5) / float(samples);  // 0 at the front (z = 1)
    float v = texture(volumeTexture, vec3(texCoord, 1.0 - depth)).r * valueScale + valueOffset;
    if (v > best) {
      best = v;
      bestDepth = depth;
    }
  }
  float a = clamp(best, 0.0, 1.0) * color.a;
  outColor = vec4(color.rgb * a, a);  // premultiplied
  outDepth = a > 0.0 ? bestDepth : 1.0;
}
