#include "@SNAKE@.h"

#include <stdexcept>

#include "voxflow/graph/evaluation_context.h"
#include "voxflow/gl/shader_sources.h"
#include "voxflow/gl/volume_textures.h"

// Written by voxflow_add_plugin(... SHADERS ...): the plugin's embedded shaders.
namespace voxflow::generated {
std::span<const voxflow::gl::ShaderFile> @SNAKE@_shaders();
}

namespace plugin {

const voxflow::ProcessorInfo @NAME@::processorInfo{
    "@NAME@", "@TITLE@", "Rendering", "A GL renderer (scaffold example, to replace: a maximum intensity projection along z)."};

@NAME@::@NAME@() : Processor(processorInfo) {
  addPort(in_);
  addPort(out_);
  addProperty(color_);
  addProperty(samples_);
}

@NAME@::~@NAME@() = default;

void @NAME@::initializeResources(voxflow::EvaluationContext& ctx) {
  if (!ctx.gl) throw std::runtime_error("@NAME@ needs an OpenGL context");
  if (!pass_) pass_ = std::make_unique<voxflow::gl::FullscreenPass>();
  const voxflow::gl::ShaderSources sources(voxflow::generated::@SNAKE@_shaders());
  program_ = voxflow::gl::buildProgram(sources, voxflow::gl::kFullscreenVertexShader, "@SNAKE@.frag");
}

void @NAME@::process(voxflow::EvaluationContext& ctx) {
  if (!ctx.gl || !ctx.volumeTextures) throw std::runtime_error("@NAME@ needs an OpenGL context");
  if (!pass_) initializeResources(ctx);
  const auto volume = in_.data();
  glm::ivec2 size = out_.requestedSize();
  if (size.x <= 0 || size.y <= 0) size = {256, 256};
  if (!target_ || target_->size() != size) target_ = std::make_unique<voxflow::gl::RenderTarget>(size.x, size.y);

  const voxflow::gl::Texture& texture = ctx.volumeTextures->get(volume);
  const voxflow::gl::ValueMapping mapping = voxflow::gl::VolumeTextures::valueMapping(*volume);
  program_.use();
  texture.bind(0);
  program_.setSampler("volumeTexture", 0);
  program_.setUniform("valueScale", mapping.scale);
  program_.setUniform("valueOffset", mapping.offset);
  program_.setUniform("color", color_.get());
  program_.setUniform("samples", samples_.get());
  target_->clear(glm::vec4(0.0f), 1.0f);
  target_->bind();
  pass_->draw(program_);
  out_.setData(std::make_shared<voxflow::Image>(target_->readImage()));
}

}  // namespace plugin
