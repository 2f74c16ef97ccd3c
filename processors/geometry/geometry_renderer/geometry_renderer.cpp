#include "geometry/geometry_renderer/geometry_renderer.h"

#include <algorithm>
#include <cmath>
#include <span>
#include <stdexcept>

#include "voxflow/gl/errors.h"
#include "voxflow/gl/shader_file.h"
#include "voxflow/gl/shader_sources.h"

namespace voxflow::generated {
std::span<const voxflow::gl::ShaderFile> standardProcessorShaders();
}

namespace voxflow {
namespace {

constexpr glm::ivec2 kDefaultSize{512, 512};

struct Vertex {
  glm::vec3 position;
  glm::vec3 normal;
};

}  // namespace

const ProcessorInfo GeometryRenderer::processorInfo{
    "GeometryRenderer", "Geometry Renderer", "Rendering",
    "Renders meshes with tone (cool-to-warm) or Phong shading, per-part colour and opacity, optionally cut by a "
    "clipping plane, with colour and depth in the RayCaster's camera space for depth-correct composition."};

GeometryRenderer::GeometryRenderer() : Processor(processorInfo) {
  addPort(meshIn_);
  addPort(clipIn_);
  addPort(imageOut_);
  for (Property* p : std::initializer_list<Property*>{&camera_, &shading_, &lightDirection_, &opacity_, &cutColor_})
    addProperty(*p);
  camera_.document(
      "The view: eye, centre and up in world mm, vertical field of view in degrees, near and far planes. Link it to "
      "the RayCaster's camera so that meshes and volume compose by depth; mouse drags turn (left), pan (right, or "
      "shift + left) and zoom (wheel, middle) it.");
  shading_.document(
      "tone: Gooch cool-to-warm (surfaces facing the light warm, facing away cool), as medical illustrations shade "
      "organs; phong: lit by the light; none: flat colours. The formulas are the RayCaster's, so an isosurface and a "
      "mesh look alike.");
  lightDirection_.document(
      "Towards the light, in camera space (x right, y up, z towards the viewer), so the light moves with the "
      "camera; its length does not matter.");
  opacity_.document(
      "Multiplies every part's own opacity: below 1 the meshes are blended over the opaque ones and leave the depth "
      "to them, so they never hide a volume behind them.",
      "opacity (0..1)");
  cutColor_.document(
      "The colour of the faces a clip plane cuts into closed meshes (drawn unlit): its alpha mixes from the part's own "
      "colour darkened (alpha 0, the default) to this colour's rgb (alpha 1).");
}

GeometryRenderer::~GeometryRenderer() = default;

glm::vec2 GeometryRenderer::depthRange(const Camera& camera, const Bounds& bounds) {
  const float radius = std::max(bounds.radius(), 1e-3f);
  const float distance = glm::length(camera.eye - bounds.center());
  const float nearDistance = std::max(distance - radius, camera.nearPlane);
  float farDistance = distance + radius;
  if (!(farDistance > nearDistance)) farDistance = nearDistance + std::max(2.0f * radius, 1.0f);
  return {nearDistance, farDistance};
}

void GeometryRenderer::buildProgram() {
  const std::vector<std::string> defines{
      shading_.is("phong") ? "SHADING_PHONG" : shading_.is("none") ? "SHADING_NONE" : "SHADING_TONE"};
  std::vector<std::string> withClip = defines;
  const bool clip = clipIn_.data() != nullptr;
  if (clip) withClip.push_back("CLIP");
  program_ = gl::Program();
  program_ = gl::buildProgram(gl::ShaderSources(generated::standardProcessorShaders()), "geometry/geometry_renderer/geometry.vert",
                              "geometry/geometry_renderer/geometry.frag", withClip);
  programClips_ = clip;
}

void GeometryRenderer::initializeResources(EvaluationContext& ctx) {
  ctx.requireGl("GeometryRenderer", false);
  buildProgram();
}

void GeometryRenderer::upload(const std::vector<std::shared_ptr<const Mesh>>& meshes) {
  bool same = meshes.size() == uploaded_.size();
  for (std::size_t i = 0; same && i < meshes.size(); ++i) same = uploaded_[i].lock() == meshes[i];
  if (same) return;
  parts_.clear();
  uploaded_.clear();
  bounds_ = Bounds{};
  for (const auto& mesh : meshes) {
    mesh->validate();
    uploaded_.push_back(mesh);
    for (const MeshPart& part : mesh->parts()) {
      if (part.indices.empty()) continue;
      std::vector<Vertex> vertices(part.positions.size());
      Bounds b;
      for (std::size_t i = 0; i < vertices.size(); ++i) {
        vertices[i] = {part.positions[i], part.normals[i]};
        b.add(part.positions[i]);
        bounds_.add(part.positions[i]);
      }
      GpuPart gpu;
      gpu.vertices = gl::Buffer::create(std::span<const Vertex>(vertices), 0);
      gpu.indices = gl::Buffer::create(std::span<const std::uint32_t>(part.indices), 0);
      gpu.vao = gl::VertexArray::create();
      gpu.vao.setVertexBuffer(0, gpu.vertices, 0, sizeof(Vertex));
      gpu.vao.setAttribute(0, 0, 3, GL_FLOAT, offsetof(Vertex, position));
      gpu.vao.setAttribute(1, 0, 3, GL_FLOAT, offsetof(Vertex, normal));
      gpu.vao.setIndexBuffer(gpu.indices);
      gpu.indexCount = static_cast<GLsizei>(part.indices.size());
      gpu.color = part.baseColor;
      gpu.center = b.center();
      parts_.push_back(std::move(gpu));
    }
  }
  ++uploads_;
}

void GeometryRenderer::process(EvaluationContext& ctx) {
  ctx.requireGl("GeometryRenderer", false);
  const std::shared_ptr<const ClipPlane> clip = clipIn_.data();
  if ((clip != nullptr) != programClips_) buildProgram();  // the plane came or went
  upload(meshIn_.allData());

  glm::ivec2 size = imageOut_.requestedSize();
  if (size.x <= 0 || size.y <= 0) size = kDefaultSize;
  if (!target_ || target_->size() != size) target_ = std::make_unique<gl::RenderTarget>(size.x, size.y);

  const Camera camera = camera_.get();
  const float aspect = static_cast<float>(size.x) / static_cast<float>(size.y);
  const glm::vec2 range = depthRange(camera, bounds_);
  const glm::vec3 forward = camera.forward();
  const glm::vec3 right = camera.right();
  const glm::vec3 up = glm::cross(right, forward);
  const glm::vec3 l = lightDirection_.get();
  glm::vec3 light = l.x * right + l.y * up - l.z * forward;
  light = glm::length(light) > 0.0f ? glm::normalize(light) : -forward;

  const gl::Program& p = program_;
  p.setUniform("viewProjection", camera.projection(aspect) * camera.view());
  p.setUniform("eye", camera.eye);
  p.setUniform("lightWorld", light);
  p.setUniform("depthRange", range);
  p.setUniform("cutColor", cutColor_.get());
  if (clip) p.setUniform("clipPlane", clip->asVec4());

  target_->clear(glm::vec4(0.0f), 1.0f);
  target_->bind();
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_CULL_FACE);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  p.use();
  auto draw = [&](const GpuPart& part, float alpha) {
    p.setUniform("baseColor", glm::vec4(glm::vec3(part.color), alpha));
    part.vao.bind();
    glDrawElements(GL_TRIANGLES, part.indexCount, GL_UNSIGNED_INT, nullptr);
  };
  // Opaque parts first, writing both depths.
  glDisable(GL_BLEND);
  glDepthMask(GL_TRUE);
  std::vector<const GpuPart*> translucent;
  for (const GpuPart& part : parts_) {
    const float alpha = part.color.a * opacity_.get();
    if (alpha >= 1.0f) draw(part, 1.0f);
    else if (alpha > 0.0f) translucent.push_back(&part);
  }
  // Then the translucent ones, far to near, blended over the colour only:
  // the depth outputs keep the opaque surfaces'.
  std::sort(translucent.begin(), translucent.end(), [&](const GpuPart* a, const GpuPart* b) {
    return glm::length(a->center - camera.eye) > glm::length(b->center - camera.eye);
  });
  if (!translucent.empty()) {
    glDepthMask(GL_FALSE);
    glColorMaski(1, GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glEnablei(GL_BLEND, 0);
    glBlendFunci(0, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    for (const GpuPart* part : translucent) draw(*part, part->color.a * opacity_.get());
    glDisablei(GL_BLEND, 0);
    glColorMaski(1, GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
  }
  glBindVertexArray(0);
  glDisable(GL_DEPTH_TEST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  gl::throwOnError("GeometryRenderer: drawing");
  auto image = std::make_shared<Image>(target_->readImage());
  image->setDepthRange(range);
  imageOut_.setData(std::move(image));
}

}  // namespace voxflow
