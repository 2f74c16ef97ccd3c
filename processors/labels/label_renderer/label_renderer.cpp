#include "labels/label_renderer/label_renderer.h"

#include <cmath>
#include <optional>
#include <stdexcept>
#include <vector>

#include <glm/gtc/matrix_inverse.hpp>

#include "labels/label_voxels.h"
#include "volume/ray_setup.h"
#include "volume/raycaster/raycaster.h"
#include "voxflow/gl/shader_file.h"
#include "voxflow/gl/shader_sources.h"
#include "voxflow/gl/volume_textures.h"

namespace voxflow::generated {
std::span<const voxflow::gl::ShaderFile> standardProcessorShaders();
}

namespace voxflow {
namespace {

constexpr glm::ivec2 kDefaultSize{512, 512};
constexpr int kStylesPerRow = 256;
// The side of an empty-space brick in voxels (label_renderer.frag's kBrick).
constexpr int kBrick = 8;
// The layers one picture draws: the components of one texture.
constexpr int kMaxLayers = 4;
// The style texture's rows at most: the texture height every GL 4.5 driver
// has (GL_MAX_TEXTURE_SIZE is at least 16384).
constexpr int kMaxStyleRows = 16384;
// The largest label value drawn as it is: a uint32 value reaches the shader
// as a float, value / (2^32 - 1), exact to the integer below 2^22; and one
// layer's 256 values a row reach 2^22 at kMaxStyleRows. Beyond, the map is
// drawn through its ranks (label_ranks.h).
constexpr std::uint32_t kLargestDirectValue = (1u << 22) - 1;

// Per brick of kBrick^3 voxels: 255 where a voxel of it has a label that is
// drawn (`drawn`, indexed by layer, then value), else 0. The crisp walk
// leaps over the bricks of 0: they add nothing to any ray.
std::vector<std::uint8_t> drawnBricks(const Volume& volume, const std::vector<std::vector<bool>>& drawn,
                                      glm::ivec3 nb) {
  std::vector<std::uint8_t> bricks(static_cast<std::size_t>(nb.x) * nb.y * nb.z, 0);
  for (int layer = 0; layer < volume.channels(); ++layer) {
    const std::vector<bool>& drawnHere = drawn[static_cast<std::size_t>(layer)];
    forEachLabelVoxel(volume, layer, [&](int x, int y, int z, std::uint32_t value) {
      if (value < drawnHere.size() && drawnHere[value])
        bricks[(static_cast<std::size_t>(z / kBrick) * nb.y + y / kBrick) * nb.x + x / kBrick] = 255;
    });
  }
  return bricks;
}

// Per voxel and layer, the share of its 3x3x3 neighbourhood (Gaussian
// weights, sigma one voxel; beyond the volume counts as another label) that
// holds its own label in that layer, as bytes, the layers interleaved
// (`components` a voxel, 1, 2 or 4, unused ones 0): the smooth surfaces'
// occupancies (label_renderer.frag).
std::vector<std::uint8_t> ownLabelConfidence(const Volume& volume, int components) {
  const glm::ivec3 n = volume.dimensions();
  float weights[27];
  float total = 0.0f;
  for (int k = 0; k < 27; ++k) {
    const int dx = k % 3 - 1, dy = (k / 3) % 3 - 1, dz = k / 9 - 1;
    total += weights[k] = std::exp(-0.5f * static_cast<float>(dx * dx + dy * dy + dz * dz));
  }
  std::vector<std::uint8_t> out(volume.voxelCount() * static_cast<std::size_t>(components), 0);
  for (int layer = 0; layer < volume.channels(); ++layer) {
    const std::vector<std::uint32_t> labels = labelValuesOfLayer(volume, layer);
    std::size_t i = 0;
    for (int z = 0; z < n.z; ++z)
      for (int y = 0; y < n.y; ++y)
        for (int x = 0; x < n.x; ++x, ++i) {
          float same = 0.0f;
          for (int k = 0; k < 27; ++k) {
            const int qx = x + k % 3 - 1, qy = y + (k / 3) % 3 - 1, qz = z + k / 9 - 1;
            if (qx < 0 || qy < 0 || qz < 0 || qx >= n.x || qy >= n.y || qz >= n.z) continue;
            if (labels[(static_cast<std::size_t>(qz) * n.y + qy) * n.x + qx] == labels[i]) same += weights[k];
          }
          out[i * static_cast<std::size_t>(components) + static_cast<std::size_t>(layer)] =
              static_cast<std::uint8_t>(std::lround(255.0f * same / total));
        }
  }
  return out;
}

}  // namespace

const ProcessorInfo LabelRenderer::processorInfo{
    "LabelRenderer", "Label Renderer", "Rendering",
    "Renders a label map (segmentation), crisp (voxels) or smooth (a sub-voxel surface per label): each pixel the "
    "table colour of the label its ray enters first, with per-label visibility, opacity and highlight, never a blend "
    "of label values; colour and depth as the RayCaster's."};

LabelRenderer::LabelRenderer() : Processor(processorInfo) {
  addPort(volumeIn_);
  addPort(imageOut_);
  for (Property* p : std::initializer_list<Property*>{&camera_, &labelSettings_, &shading_, &surface_,
                                                      &samplingRate_, &contextOpacity_, &earlyTermination_,
                                                      &skipEmptySpace_})
    addProperty(*p);
  camera_.document(
      "The view: eye, centre and up in world mm, vertical field of view in degrees, near and far planes; the "
      "RayCaster's conventions, so the two can be linked and show the same place. Mouse drags turn, pan and zoom.");
  shading_.document("phong: surfaces lit from the viewer, normals from each label's 3x3x3 neighbourhood; none: flat "
                    "table colours (every pixel is a table colour or the background).");
  surface_.document("crisp: each voxel drawn as its label (blocks, values exactly as stored); smooth: a sub-voxel "
                    "surface between labels from their smoothed occupancy, still in table colours only.");
  samplingRate_.document("smooth surface: samples along a ray per voxel before the surface is refined by bisection; "
                         "more finds thinner structures and costs time.",
                         "samples per voxel");
  contextOpacity_.document("While any label is highlighted, the opacity every other visible label is drawn with "
                           "(focus and context).",
                           "opacity (0..1)");
  earlyTermination_.document("A ray stops once its accumulated opacity reaches this; lower is faster but drops what "
                             "lies behind nearly opaque labels.",
                             "opacity (0..1)");
  skipEmptySpace_.document(
      "crisp: rays leap over bricks of 8x8x8 voxels that hold no label drawn (air, hidden labels) instead of walking "
      "them voxel by voxel; the picture is the same. Off: every voxel is visited (for comparison).");
  skipEmptySpace_.showWhen(surface_.isOneOf({"crisp"}));
}

LabelRenderer::~LabelRenderer() = default;

void LabelRenderer::initializeResources(EvaluationContext& ctx) {
  ctx.requireGl("LabelRenderer");
  if (!pass_) pass_ = std::make_unique<gl::FullscreenPass>();
  std::vector<std::string> defines{shading_.is("none") ? "SHADING_NONE" : "SHADING_PHONG"};
  if (surface_.is("smooth")) defines.push_back("SMOOTH");
  else if (skipEmptySpace_.get()) defines.push_back("SKIP");
  // The layer count is part of the variant, as the MultiChannelRayCaster's
  // channels: the per-layer loop unrolls, so one layer costs what it did.
  // (A count it cannot draw is process()'s error to report.)
  const std::shared_ptr<const Volume> volume = volumeIn_.data();
  const int layers = volume ? volume->channels() : 1;
  programLayers_ = layers >= 1 && layers <= kMaxLayers ? layers : 1;
  defines.push_back("LAYERS=" + std::to_string(programLayers_));
  program_ = gl::Program();
  program_ = gl::buildProgram(gl::ShaderSources(generated::standardProcessorShaders()), gl::kFullscreenVertexShader,
                              "labels/label_renderer/label_renderer.frag", defines);
}

void LabelRenderer::updateStyles(const std::shared_ptr<const Volume>& volume) {
  const std::string where = "LabelRenderer 'label_settings'";
  const bool sameVolume = stylesVolume_.lock() == volume;
  if (sameVolume && styleTexture_ && stylesSettings_ == labelSettings_.get() &&
      stylesContext_ == contextOpacity_.get())
    return;
  if (!sameVolume || !present_) {
    // Forgotten first: a volume that is no label map lists no labels.
    present_.reset();
    labelSettings_.setAvailable(nullptr);
    present_ = std::make_shared<const LabelTable>(LabelStyles::presentLabels(*volume, where));
    labelSettings_.setAvailable(present_);
  }
  styles_ = LabelStyles(*present_, labelSettings_.get(), where);
  // Per layer, one texel per value up to the largest (or per rank, see
  // label_ranks.h): rgb colour, a the opacity drawn.
  const int layers = volume->channels();
  drawsRanks_ = styles_.maxValue() > kLargestDirectValue ||
                (styles_.maxValue() / kStylesPerRow + 1) * static_cast<std::uint32_t>(layers) > kMaxStyleRows;
  if (!drawsRanks_) {
    ranked_ = RankedLabels();
    rankedFrom_.reset();
  } else if (rankedFrom_.lock() != volume) {
    ranked_ = rankLabels(*volume);
    rankedFrom_ = volume;
  }
  styleMax_ = drawsRanks_ ? static_cast<std::uint32_t>(ranked_.values.size()) - 1 : styles_.maxValue();
  rowsPerLayer_ = static_cast<int>(styleMax_ / kStylesPerRow) + 1;
  const int rows = rowsPerLayer_ * layers;
  if (rows > kMaxStyleRows)
    throw std::runtime_error("LabelRenderer: " + std::to_string(layers) + " layers of " +
                             std::to_string(styleMax_ + 1) + " distinct label values need " + std::to_string(rows) +
                             " rows of colours, more than the " + std::to_string(kMaxStyleRows) +
                             " a texture holds; draw fewer layers (VolumeSource 'dicom_series' reads one), or use "
                             "LabelToMesh");
  const std::size_t perLayer = static_cast<std::size_t>(rowsPerLayer_) * kStylesPerRow;
  std::vector<glm::vec4> texels(static_cast<std::size_t>(rows) * kStylesPerRow, glm::vec4(0.0f));
  for (const LabelStyle& s : styles_.styles()) {
    // Drawn through ranks, a label no voxel holds has no texel (and no pixel).
    const std::optional<std::uint32_t> index = drawsRanks_ ? ranked_.rankOf(s.value) : s.value;
    if (index)
      texels[static_cast<std::size_t>(s.layer) * perLayer + *index] =
          glm::vec4(s.color, styles_.effectiveOpacity(s, contextOpacity_.get()));
  }
  if (!styleTexture_ || styleTexture_.size().y != rows) {
    styleTexture_ = gl::Texture::create2D(GL_RGBA32F, {kStylesPerRow, rows});
    styleTexture_.setFilter(GL_NEAREST, GL_NEAREST);
    styleTexture_.setWrap(GL_CLAMP_TO_EDGE);
  }
  styleTexture_.upload(GL_RGBA, GL_FLOAT, std::span<const glm::vec4>(texels));
  drawn_.assign(static_cast<std::size_t>(layers), std::vector<bool>(perLayer, false));
  for (std::size_t t = 0; t < texels.size(); ++t) drawn_[t / perLayer][t % perLayer] = texels[t].a > 0.0f;
  stylesVolume_ = volume;
  stylesSettings_ = labelSettings_.get();
  stylesContext_ = contextOpacity_.get();
}

void LabelRenderer::updateOccupancy(const std::shared_ptr<const Volume>& volume) {
  // Which labels are drawn decides the bricks, not their colours or
  // opacities: an opacity slider dragged re-scans nothing.
  if (occupancy_ && occupancyVolume_.lock() == volume && occupancyDrawn_ == drawn_) return;
  const glm::ivec3 nb = (volume->dimensions() + (kBrick - 1)) / kBrick;
  if (!occupancy_ || occupancy_.size() != nb) {
    occupancy_ = gl::Texture::create3D(GL_R8, nb);
    occupancy_.setFilter(GL_NEAREST, GL_NEAREST);
    occupancy_.setWrap(GL_CLAMP_TO_EDGE);
  }
  occupancy_.upload(GL_RED, GL_UNSIGNED_BYTE, std::span<const std::uint8_t>(drawnBricks(*volume, drawn_, nb)));
  occupancyVolume_ = volume;
  occupancyDrawn_ = drawn_;
}

void LabelRenderer::process(EvaluationContext& ctx) {
  ctx.requireGl("LabelRenderer");
  const std::shared_ptr<const Volume> volume = volumeIn_.data();
  if (!volume) throw std::runtime_error("no volume");
  if (!volume->isLabelMap())
    throw std::runtime_error(
        "LabelRenderer: the volume is not a label map (no label table); use a RayCaster for intensities");
  const int layers = volume->channels();
  if (layers > kMaxLayers)
    throw std::runtime_error("LabelRenderer: the label map has " + std::to_string(layers) +
                             " layers of overlapping segments; it draws at most " + std::to_string(kMaxLayers) +
                             " at once (read one layer: VolumeSource 'dicom_series', or LabelToMesh draws them all)");
  if (layers != programLayers_) initializeResources(ctx);
  updateStyles(volume);
  // What the shader reads: the map, or its ranks where the styles are by rank.
  const std::shared_ptr<const Volume> drawn = drawsRanks_ ? ranked_.volume : volume;
  // Texture value -> label value (or rank): a label map holds integers (Volume::setLabels).
  const auto toLabel = static_cast<float>(gl::VolumeTextures::sampleDivisor(drawn->voxelType()));
  const bool skipping = surface_.is("crisp") && skipEmptySpace_.get();
  if (skipping) updateOccupancy(drawn);  // before any texture is bound for the draw

  glm::ivec2 size = imageOut_.requestedSize();
  if (size.x <= 0 || size.y <= 0) size = kDefaultSize;
  // 32-bit float colour: a table colour reaches the image exactly.
  if (!target_ || target_->size() != size) target_ = std::make_unique<gl::RenderTarget>(size.x, size.y, GL_RGBA32F);

  const Camera camera = camera_.get();
  const glm::mat4 modelToWorld = volume->modelToWorld();
  // The RayCaster's depth range, so that both renderers' depths compare.
  const glm::vec2 range = RayCaster::depthRange(camera, modelToWorld);

  const gl::Program& p = program_;
  if (surface_.is("smooth")) {
    // Made once per volume and kept with its texture (shared by every
    // LabelRenderer that shows it smooth).
    const gl::Texture& confidence =
        ctx.volumeTextures->derived(drawn, "labels/label_renderer/confidence", [&](const gl::Texture&) {
          // A component a layer (three layers take four).
          const int components = layers == 1 ? 1 : layers == 2 ? 2 : 4;
          const GLenum internal = components == 1 ? GL_R8 : components == 2 ? GL_RG8 : GL_RGBA8;
          const GLenum format = components == 1 ? GL_RED : components == 2 ? GL_RG : GL_RGBA;
          gl::Texture t = gl::Texture::create3D(internal, volume->dimensions());
          t.setFilter(GL_NEAREST, GL_NEAREST);
          t.setWrap(GL_CLAMP_TO_EDGE);
          t.upload(format, GL_UNSIGNED_BYTE, std::span<const std::uint8_t>(ownLabelConfidence(*drawn, components)));
          return t;
        });
    confidence.bind(2);
    p.setSampler("confidence", 2);
  }
  // The label texture last: a derived texture made above may evict others (the budget).
  const gl::Texture& texture =
      layers == 1 ? ctx.volumeTextures->get(drawn) : ctx.volumeTextures->getChannels(drawn);
  texture.bind(0);
  styleTexture_.bind(1);
  p.setSampler("labels", 0);
  p.setSampler("styles", 1);
  if (skipping) {
    occupancy_.bind(3);
    p.setSampler("occupancy", 3);
  }
  p.setUniform("rawToLabel", toLabel);
  p.setUniform("maxValue", static_cast<int>(styleMax_));
  p.setUniform("rowsPerLayer", rowsPerLayer_);
  p.setUniform("dims", volume->dimensions());
  p.setUniform("normalToWorld", glm::inverseTranspose(glm::mat3(modelToWorld)));
  // The RayCaster's eye rays (ray_setup.h), so both renderers' pixels see the same rays.
  ray_setup::setCameraUniforms(p, camera, size, modelToWorld, range);
  p.setUniform("earlyTermination", earlyTermination_.get());
  p.setUniform("stepLength", RayCaster::stepLength(modelToWorld, volume->dimensions(), samplingRate_.get()));

  imageOut_.setData(std::make_shared<const Image>(pass_->drawImage(*target_, p, range)));
}

}  // namespace voxflow
