// geometry_renderer/geometry.frag: shades a mesh fragment and writes its
// colour (premultiplied) and its linear depth (see gl/render_target.h).
//
// Defines: one of SHADING_TONE, SHADING_PHONG, SHADING_NONE (the formulas of
// raycaster/shading.glsl, shared with the RayCaster's isosurfaces);
// optionally CLIP (discard the negative side of clipPlane; back faces seen
// through the cut are the cut face).
#include "volume/raycaster/shading.glsl"

in vec3 worldPosition;
in vec3 worldNormal;
layout(location = 0) out vec4 outColor;
layout(location = 1) out float outDepth;

uniform vec3 eye;
uniform vec3 lightWorld;    // unit, towards the light
uniform vec2 depthRange;    // eye distances of depth 0 and depth 1
uniform vec4 baseColor;     // straight RGBA of the part (alpha: opacity)
uniform vec4 clipPlane;     // keep dot(xyz, p) >= w (CLIP)
uniform vec4 cutColor;     // a = 0: the part's own colour, darkened; 1: rgb

void main() {
  vec3 toPoint = worldPosition - eye;
  float distance = length(toPoint);
  vec3 dir = toPoint / distance;
  vec3 n = normalize(worldNormal);
  vec3 color = baseColor.rgb;
#if defined(CLIP)
  if (dot(clipPlane.xyz, worldPosition) < clipPlane.w) discard;
  if (!gl_FrontFacing) {
    // The inside of a closed mesh, seen through the cut: the cut face. Its
    // image depth is where this fragment's ray meets the plane. The depth
    // test keeps the back face's own depth, so that an uncut front face
    // (nearer than the back face, but maybe behind the plane) still wins.
    n = clipPlane.xyz;
    float rate = dot(clipPlane.xyz, dir);
    if (abs(rate) > 1e-12) distance = (clipPlane.w - dot(clipPlane.xyz, eye)) / rate;
  }
#endif
  n = faceforward(n, dir, n);  // two-sided: open meshes light from both sides
  vec3 H = normalize(lightWorld - dir);
  vec3 rgb = shadeSurface(color, n, lightWorld, H);
#if defined(CLIP)
  // The cut face is drawn flat, as cut surfaces in medical illustrations:
  // it reads as a section, not as one more lit surface.
  if (!gl_FrontFacing) rgb = mix(0.8 * baseColor.rgb, cutColor.rgb, cutColor.a);
#endif
  outColor = vec4(rgb * baseColor.a, baseColor.a);
  outDepth = clamp((distance - depthRange.x) / (depthRange.y - depthRange.x), 0.0, 0.99999994);
}
