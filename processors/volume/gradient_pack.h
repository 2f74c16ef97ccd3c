#pragma once
// The packed gradient texture the lit ray casters of this module read with
// one fetch per sample (raycaster/pack_volume.glsl: rgb = the world-space
// gradient direction times a confidence, a = the value), made from any
// one-component 3D texture by one compute dispatch:
//   - the RayCaster packs a volume's values, once per volume;
//   - the MultiChannelRayCaster packs its channels' gradients, weighted by
//     their opacities, once per volume and set of transfer functions
//     (multichannel_raycaster.h).
// Kept here so that both light a sample from a gradient computed the same
// way (Sobel-smoothed central differences, the same confidence).
#include <glm/glm.hpp>

#include "voxflow/gl/program.h"
#include "voxflow/gl/shader_sources.h"
#include "voxflow/gl/texture.h"

namespace voxflow::gradient_pack {

enum class Format { Rgba8, Rgba16 };

// The packing program for `format` (its image format; Rgba8 stores the
// source texel as it is in alpha, Rgba16 the normalised value). With
// `channels` 2..4 (Rgba8 only), the program of a multi-channel source whose
// channel uniforms (pack_volume.glsl: channelScale, channelToTfScale,
// channelToTfOffset, channelShown, exactFunctions on texture unit 1) the
// caller sets before pack().
gl::Program buildProgram(const gl::ShaderSources& sources, Format format, int channels = 1);

// The packed texture of `source` (bound to unit 0; sampled component r,
// `valueScale` and `valueOffset` map it to the normalised value the
// gradient is taken of; unused for a multi-channel program)
// over a grid of `dims` placed by `modelToWorld`. `program` is
// buildProgram()'s for `format`. Throws naming `who` on a GL error.
gl::Texture pack(const gl::Program& program, Format format, const gl::Texture& source, glm::ivec3 dims,
                 const glm::mat4& modelToWorld, float valueScale, float valueOffset, const char* who);

}  // namespace voxflow::gradient_pack
