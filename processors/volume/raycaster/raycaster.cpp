#include "volume/raycaster/raycaster.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <vector>

#include "volume/gradient_pack.h"
#include "volume/ray_setup.h"
#include "volume/transfer_table.h"
#include "voxflow/data/empty_space.h"
#include "voxflow/gl/errors.h"
#include "voxflow/gl/shader_file.h"
#include "voxflow/gl/shader_sources.h"
#include "voxflow/gl/volume_textures.h"

namespace voxflow::generated {
std::span<const voxflow::gl::ShaderFile> standardProcessorShaders();
}

namespace voxflow {
namespace {

// The transfer function's table: volume/transfer_table.h.
using transfer_table::kTransferTableSize;
constexpr glm::ivec2 kDefaultSize{512, 512};

gl::ShaderSources shaderSources() { return gl::ShaderSources(generated::standardProcessorShaders()); }

glm::mat3 linearPart(const glm::mat4& m) { return glm::mat3(m); }
using ray_setup::gradientToWorldMatrix;

}  // namespace

// uint8 volumes pack into RGBA8; the 16-bit and float ones keep 16 bits.
static bool isPackedAsRgba8(const Volume& volume) { return volume.voxelType() == VoxelType::UInt8; }

const ProcessorInfo RayCaster::processorInfo{
    "RayCaster", "Ray Caster", "Rendering",
    "Renders a volume by GPU ray casting: direct volume rendering, maximum intensity projection or a shaded "
    "isosurface, with colour and depth (first hit, opacity threshold or depth of the maximum)."};

RayCaster::RayCaster() : Processor(processorInfo) {
  addPort(volumeIn_);
  addPort(geometryIn_);
  addPort(clipIn_);
  addPort(imageOut_);
  for (Property* p : std::initializer_list<Property*>{
           &mode_, &transferFunction_, &samplingRate_, &isoValue_, &shading_, &camera_, &dvrDepthThreshold_,
           &earlyTermination_, &clipEnabled_, &clipPlane_, &planeHighlight_, &planeHighlightThickness_,
           &planeHighlightColor_, &skipEmptySpace_})
    addProperty(*p);
  for (Property* p : autoOpacity_.properties()) addProperty(*p);
  mode_.document(
      "dvr: front-to-back compositing of the transfer function's colours, depth where the opacity reaches "
      "dvr_depth_threshold; mip: the largest value along each ray through the transfer function, depth of that "
      "maximum; minip: the smallest value (airways in lung CT), likewise; iso: an opaque shaded surface at "
      "iso_value, depth of the hit.");
  transferFunction_.document(
      "Maps the normalised value (the volume's data range to [0,1]) to colour and opacity. dvr: a key's alpha is the "
      "opacity of a slab one voxel thick, corrected for the step so that the picture does not change with "
      "sampling_rate; mip: the colour of the maximum, so the function is the window; iso: the surface colour at "
      "iso_value.");
  samplingRate_.document(
      "Samples along each ray per (smallest) voxel side: higher is smoother and slower; dvr's opacity is corrected "
      "for it, so the brightness stays the same.",
      "samples per voxel");
  isoValue_.document(
      "The normalised value of the iso mode's surface: rays stop at the first sample at or above it. An automatic "
      "opacity mode replaces it by its threshold.",
      "fraction of the data range (0..1)");
  shading_.document(
      "Lighting of dvr and iso from the gradient (mip is never shaded): phong: a headlight; tone: Gooch "
      "cool-to-warm, surfaces facing the light warm and facing away cool, plus a highlight; none: unlit colours.");
  camera_.document(
      "The view: eye, centre and up in world mm, vertical field of view in degrees, near and far planes. Mouse drags "
      "over the picture turn (left), pan (right, or shift + left) and zoom (wheel, middle) it; link it to other "
      "renderers' cameras for views that move together.");
  dvrDepthThreshold_.document(
      "dvr: a pixel's depth is where the accumulated opacity along its ray first reaches this; a ray that never does "
      "has depth 1 (background), so depth-based processors downstream ignore faint material.",
      "opacity (0..1)");
  earlyTermination_.document(
      "dvr: a ray stops once its accumulated opacity reaches this; lower is faster but drops what lies behind "
      "nearly opaque material.",
      "opacity (0..1)");
  clipEnabled_.document(
      "Removes the samples on the negative side of clip_plane. A ClippingPlane on the clip inport replaces both "
      "while connected.");
  clipPlane_.document(
      "The clip plane as a world normal (x, y, z) and an offset w along it: samples p with dot(normalize(n), p) < w "
      "are removed (with clip_enabled) and the highlight slab lies around it.",
      "mm (offset w)");
  planeHighlight_.document(
      "Draws visible material within plane_highlight_thickness / 2 of the clip plane opaque in "
      "plane_highlight_color, so that a cut shows its face (a vessel cut by the plane gets a red cut face); works "
      "with or without clipping.");
  planeHighlightThickness_.document("The width of the highlighted slab around the clip plane.", "mm");
  planeHighlightColor_.document("The colour of the highlighted slab; drawn opaque (its alpha is not used).");
  skipEmptySpace_.document(
      "Leap over bricks that cannot change the picture (transparent, below the iso value, below the ray's maximum); "
      "the picture stays the same, only faster");
}

RayCaster::~RayCaster() = default;

glm::vec2 RayCaster::depthRange(const Camera& camera, const glm::mat4& modelToWorld) {
  return ray_setup::depthRange(camera, modelToWorld);
}

float RayCaster::stepLength(const glm::mat4& modelToWorld, glm::ivec3 dims, float samplingRate) {
  return ray_setup::stepLength(modelToWorld, dims, samplingRate);
}

void RayCaster::initializeResources(EvaluationContext& ctx) {
  ctx.requireGl("RayCaster");
  if (!pass_) pass_ = std::make_unique<gl::FullscreenPass>();
  std::vector<std::string> defines;
  defines.push_back(mode_.is("mip")     ? "MODE_MIP"
                    : mode_.is("minip") ? "MODE_MINIP"
                    : mode_.is("iso")   ? "MODE_ISO"
                                        : "MODE_DVR");
  defines.push_back(shading_.is("tone") ? "SHADING_TONE" : shading_.is("none") ? "SHADING_NONE" : "SHADING_PHONG");
  programClips_ = clipEnabled_.get() || clipIn_.data() != nullptr;
  programGeometry_ = geometryIn_.data() != nullptr;
  // Only shaded DVR needs the gradient, so only it reads the packed texture;
  // every other variant samples the volume's own (cheaper) texture.
  programPacked_ = mode_.is("dvr") && !shading_.is("none");
  // A MIP highlight shows the first visible sample in the slab, whatever the
  // maximum: no brick may be skipped for it.
  // MinIP takes every sample (raycaster.h, MINIP).
  programSkips_ = skipEmptySpace_.get() && !(mode_.is("mip") && planeHighlight_.get()) && !mode_.is("minip");
  if (programPacked_) defines.push_back("PACKED");
  if (programSkips_) defines.push_back("SKIP");
  if (programClips_) defines.push_back("CLIP");
  if (planeHighlight_.get()) defines.push_back("HIGHLIGHT");
  if (programGeometry_) defines.push_back("GEOMETRY");
  if (region_) defines.push_back("REGION");
  if (region_ && lattice_) defines.push_back("BRICK");
  program_ = gl::Program();  // a failed build leaves no stale program behind
  program_ = gl::buildProgram(shaderSources(), gl::kFullscreenVertexShader, "volume/raycaster/raycaster.frag", defines);
  ++programBuilds_;
  // The packing programs are rebuilt too, so that an edited shader file in
  // VOXFLOW_SHADER_DIR is picked up by the next volume.
  packProgram8_ = gl::Program();
  packProgram16_ = gl::Program();
  transferTexture_ = gl::Texture();  // the table's encoding depends on the mode
  emptySpace_ = gl::Texture();       // and so does the empty-space map
}

const gl::Texture& RayCaster::packedTexture(EvaluationContext& ctx, const std::shared_ptr<const Volume>& volume) {
  // Shared through the volume texture cache: every RayCaster on this volume
  // (a split view's two, a motion composite's seven) uses one copy.
  return ctx.volumeTextures->derived(volume, "volume/raycaster/packed", [&](const gl::Texture& source) {
    const bool rgba8 = isPackedAsRgba8(*volume);
    const auto format = rgba8 ? gradient_pack::Format::Rgba8 : gradient_pack::Format::Rgba16;
    gl::Program& program = rgba8 ? packProgram8_ : packProgram16_;
    if (!program) program = gradient_pack::buildProgram(shaderSources(), format);
    const gl::ValueMapping mapping = gl::VolumeTextures::valueMapping(*volume);
    gl::Texture packed = gradient_pack::pack(program, format, source, volume->dimensions(), volume->modelToWorld(),
                                             mapping.scale, mapping.offset, "RayCaster");
    ++packs_;
    return packed;
  });
}

void RayCaster::updateTransferTexture(float samplingRate, const TransferFunction& tf) {
  const bool dvr = mode_.is("dvr");
  // The table depends on the function (the property's, or its automatic
  // opacity for this volume), the mode (its encoding) and, for DVR, the
  // sampling rate (the opacity per step).
  if (transferTexture_ && tf == tableFunction_ && !transferFunction_.isModified() &&
      (!dvr || samplingRate == transferSamplingRate_))
    return;
  tableFunction_ = tf;
  const GLenum format = dvr ? GL_RGBA8 : GL_RGBA32F;
  if (!transferTexture_ || transferTexture_.internalFormat() != format) {
    transferTexture_ = gl::Texture::create2D(format, {kTransferTableSize, 1});
    transferTexture_.setFilter(GL_NEAREST, GL_NEAREST);
    transferTexture_.setWrap(GL_CLAMP_TO_EDGE);
  }
  if (dvr) {
    // Read once per sample: 8 bits a channel, opacity per step (transfer_table.h).
    const std::vector<std::uint8_t> texels = transfer_table::compositingTexels(tf, samplingRate);
    transferTexture_.upload(GL_RGBA, GL_UNSIGNED_BYTE, std::span<const std::uint8_t>(texels));
    tableAlpha_.resize(kTransferTableSize);
    for (int i = 0; i < kTransferTableSize; ++i) tableAlpha_[static_cast<std::size_t>(i)] = texels[4 * i + 3];
  } else {
    // MIP and ISO read it once per pixel: full precision, opacity as it is.
    const std::vector<float> texels = transfer_table::exactTexels(tf);
    transferTexture_.upload(GL_RGBA, GL_FLOAT, std::span<const float>(texels));
  }
  transferSamplingRate_ = samplingRate;
  ++tableVersion_;
}

void RayCaster::updateEmptySpace(EvaluationContext& ctx, const std::shared_ptr<const Volume>& volume) {
  const bool mip = mode_.is("mip"), iso = mode_.is("iso");
  // The map depends on the volume and on what is visible: the DVR table,
  // the iso value, or (MIP) the volume alone.
  if (emptySpace_ && emptySpaceVolume_.lock() == volume && (mip || iso || emptySpaceTable_ == tableVersion_) &&
      (!iso || emptySpaceIso_ == iso_))
    return;
  const BrickRanges& ranges = ctx.volumeTextures->brickRanges(volume);
  const glm::vec2 toNormalized = normalizedMapping(*volume);
  const glm::ivec3 bricks = ranges.bricks();
  std::vector<std::uint8_t> texels(ranges.count() * 4);
  if (mip) {
    const std::array<float, 4> levels = mipLevels(ranges, toNormalized);
    mipLevels_ = glm::vec4(levels[0], levels[1], levels[2], levels[3]);
    for (std::size_t k = 0; k < 4; ++k) {
      const auto d = chebyshevDistances(bricks, bricksAbove(ranges, toNormalized, levels[k]));
      for (std::size_t i = 0; i < d.size(); ++i) texels[4 * i + k] = d[i];
    }
  } else {
    const auto d = chebyshevDistances(bricks, iso ? bricksReaching(ranges, toNormalized, iso_)
                                                  : bricksVisibleIn(ranges, toNormalized, tableAlpha_));
    for (std::size_t i = 0; i < d.size(); ++i) texels[4 * i] = texels[4 * i + 1] = texels[4 * i + 2] = texels[4 * i + 3] = d[i];
  }
  if (!emptySpace_ || emptySpace_.size() != bricks) {
    emptySpace_ = gl::Texture::create3D(GL_RGBA8, bricks);
    emptySpace_.setFilter(GL_NEAREST, GL_NEAREST);
    emptySpace_.setWrap(GL_CLAMP_TO_EDGE);
  }
  emptySpace_.upload(GL_RGBA, GL_UNSIGNED_BYTE, std::span<const std::uint8_t>(texels));
  std::size_t skippable = 0;
  for (std::size_t i = 0; i < ranges.count(); ++i) skippable += texels[4 * i] > 0 ? 1 : 0;
  skippable_ = static_cast<float>(skippable) / static_cast<float>(std::max<std::size_t>(ranges.count(), 1));
  emptySpaceVolume_ = volume;
  emptySpaceTable_ = tableVersion_;
  emptySpaceIso_ = iso_;
  ++emptySpaceBuilds_;
}

// --- geometry input ------------------------------------------------------
// The geometry image goes to two textures, rows as they are (row 0 = top;
// the shader turns texCoord over). Returns the output's depth range: the
// volume's and the geometry's together, so both depths fit.
glm::vec2 RayCaster::bindGeometry(const Image& geometry, glm::vec2 volumeRange) {
  const glm::ivec2 size = geometry.size();
  if (!geometryColor_ || glm::ivec2(geometryColor_.size()) != size) {
    geometryColor_ = gl::Texture::create2D(GL_RGBA32F, size);
    geometryColor_.setFilter(GL_NEAREST, GL_NEAREST);
    geometryColor_.setWrap(GL_CLAMP_TO_EDGE);
    geometryDepth_ = gl::Texture::create2D(GL_R32F, size);
    geometryDepth_.setFilter(GL_NEAREST, GL_NEAREST);
    geometryDepth_.setWrap(GL_CLAMP_TO_EDGE);
  }
  geometryColor_.upload(GL_RGBA, GL_FLOAT, std::span<const glm::vec4>(geometry.colors()));
  geometryDepth_.upload(GL_RED, GL_FLOAT, std::span<const float>(geometry.depths()));
  bool any = false;
  float nearest = 1.0f, farthest = 0.0f;
  for (float d : geometry.depths())
    if (d < 1.0f) {
      any = true;
      nearest = std::min(nearest, d);
      farthest = std::max(farthest, d);
    }
  if (!any) return volumeRange;
  return {std::min(volumeRange.x, geometry.worldDepth(nearest)),
          std::max(volumeRange.y, geometry.worldDepth(farthest) * 1.0001f + 1e-3f)};
}

bool RayCaster::renderBands(const EvaluationContext& ctx, glm::ivec2 size) {
  using Clock = std::chrono::steady_clock;
  constexpr int kMinRows = 8;
  if (!continuesUnfinishedWork()) {  // a new picture (or a change): from the bottom row again
    rowsDone_ = 0;
    lastBandRows_ = 0;
    target_->clear(glm::vec4(0.0f), 1.0f);
  }
  target_->bind();
  glEnable(GL_SCISSOR_TEST);
  do {
    // As many rows as the time left allows at the cost per pixel measured
    // last, but at most twice the last band: rows differ in cost (empty
    // rows above the volume are cheap), so the estimate must not run away.
    int rows = std::max(kMinRows, size.y / 8);
    if (nsPerPixel_ > 0.0) {
      const double leftNs = std::chrono::duration<double, std::nano>(*ctx.deadline - Clock::now()).count();
      rows = static_cast<int>(std::clamp(leftNs / (nsPerPixel_ * size.x), double(kMinRows), double(size.y)));
      if (lastBandRows_ > 0) rows = std::min(rows, 2 * lastBandRows_);
    }
    rows = std::min(rows, size.y - rowsDone_);
    const auto start = Clock::now();
    glScissor(0, rowsDone_, size.x, rows);
    pass_->draw(program_);
    glFinish();  // the band's real cost, not the time to queue it
    nsPerPixel_ = std::chrono::duration<double, std::nano>(Clock::now() - start).count() /
                  (static_cast<double>(rows) * size.x);
    rowsDone_ += rows;
    lastBandRows_ = rows;
  } while (rowsDone_ < size.y && !ctx.pastDeadline());
  glDisable(GL_SCISSOR_TEST);
  if (rowsDone_ == size.y) return true;
  continueLater(static_cast<float>(rowsDone_) / static_cast<float>(size.y),
                "rendering, " + std::to_string(rowsDone_) + " of " + std::to_string(size.y) + " rows");
  return false;
}

bool RayCaster::hasRegionKeys() const { return mode_.is("mip") || mode_.is("minip"); }

void RayCaster::setRegion(std::optional<std::pair<glm::vec3, glm::vec3>> modelBox, std::optional<Lattice> whole) {
  if (!modelBox) whole.reset();
  if (modelBox == region_ && whole == lattice_) return;
  region_ = modelBox;
  lattice_ = whole;
  invalidate(InvalidationLevel::InvalidResources);
}

void RayCaster::process(EvaluationContext& ctx) {
  ctx.requireGl("RayCaster");
  const std::shared_ptr<const Volume> volume = volumeIn_.data();
  if (!volume) throw std::runtime_error("no volume");
  // A shared plane or geometry that came or went changes the shader variant.
  const std::shared_ptr<const ClipPlane> sharedPlane = clipIn_.data();
  const std::shared_ptr<const Image> geometry = geometryIn_.data();
  if ((clipEnabled_.get() || sharedPlane) != programClips_ || (geometry != nullptr) != programGeometry_)
    initializeResources(ctx);
  glm::ivec2 size = imageOut_.requestedSize();
  if (size.x <= 0 || size.y <= 0) size = geometry ? geometry->size() : kDefaultSize;
  if (!target_ || target_->size() != size) target_ = std::make_unique<gl::RenderTarget>(size.x, size.y);

  // Textures of this volume only from here on: a call for another volume
  // could evict them (VolumeTextures' budget).
  const gl::Texture* packed = programPacked_ ? &packedTexture(ctx, volume) : nullptr;
  const bool rgba8 = isPackedAsRgba8(*volume);
  const gl::Texture& original = ctx.volumeTextures->get(volume);
  const float rate = samplingRate_.get();
  // Automatic opacity (auto_opacity.h): the step at the series' threshold
  // replaces the function's alpha; in iso mode the threshold is the iso value.
  const TransferFunction tf = autoOpacity_.apply(transferFunction_.get(), volume);
  iso_ = autoOpacity_.isAuto() && mode_.is("iso") ? autoOpacity_.threshold(volume) : isoValue_.get();
  autoOpacity_.mark(transferFunction_);
  updateTransferTexture(rate, tf);
  if (programSkips_) updateEmptySpace(ctx, volume);

  const Camera camera = camera_.get();
  // The model space the rays are cast in: the volume's, or for a cut-out box
  // the whole volume's (its textures hold the box, BRICK in raycaster.frag).
  const glm::mat4 modelToWorld = lattice_ ? lattice_->modelToWorld : volume->modelToWorld();
  const glm::ivec3 dims = lattice_ ? lattice_->dims : volume->dimensions();
  glm::vec2 range = depthRange(camera, modelToWorld);
  if (geometry) range = bindGeometry(*geometry, range);
  const float step = stepLength(modelToWorld, dims, rate);

  // Raw sample (packed alpha or the volume texture's value) -> normalised
  // value -> transfer table coordinate. RGBA16 packing stores the
  // normalised value itself; RGBA8 the voxel's byte, as the volume texture.
  const gl::ValueMapping mapping = gl::VolumeTextures::valueMapping(*volume);
  const glm::vec2 rawToValue =
      packed && !rgba8 ? glm::vec2(1.0f, 0.0f) : glm::vec2(mapping.scale, mapping.offset);
  constexpr float tableScale = transfer_table::kTableScale;
  constexpr float tableOffset = transfer_table::kTableOffset;
  const glm::vec2 rawToTf(rawToValue.x * tableScale, rawToValue.y * tableScale + tableOffset);
  const float iso = iso_;
  float isoRaw = 0.0f;
  if (rawToValue.x > 0.0f) isoRaw = (iso - rawToValue.y) / rawToValue.x;
  else isoRaw = iso <= rawToValue.y ? -3.4e38f : 3.4e38f;  // constant volume: normalised value 0 everywhere

  // The clip plane in model space, as a signed world distance.
  const glm::vec4 plane = sharedPlane ? sharedPlane->asVec4() : clipPlane_.get();
  glm::vec3 normal = glm::vec3(plane);
  float offset = plane.w;
  if (glm::length(normal) < 1e-12f) normal = glm::vec3(1.0f, 0.0f, 0.0f);
  const float normalLength = glm::length(normal);
  normal /= normalLength;
  const glm::vec3 translation = glm::vec3(modelToWorld[3]);
  const glm::vec4 planeModel(glm::transpose(linearPart(modelToWorld)) * normal, offset - glm::dot(normal, translation));
  const glm::mat3 gradientToWorld = gradientToWorldMatrix(modelToWorld, dims);

  const gl::Program& p = program_;
  p.setUniform("voxelDims", glm::vec3(dims));
  if (lattice_) {
    // A cut-out box: its first voxel in the whole's grid, from its
    // placement (whole numbers, so the rounding is exact).
    const glm::vec3 boxToWhole((glm::inverse(modelToWorld) * volume->modelToWorld())[3]);
    p.setUniform("brickOrigin", glm::round(boxToWhole * glm::vec3(dims)));
    p.setUniform("brickDims", glm::vec3(volume->dimensions()));
  }
  if (packed) {
    packed->bind(0);
    p.setSampler("packedVolume", 0);
  }
  original.bind(1);
  transferTexture_.bind(2);
  p.setSampler("volume", 1);
  p.setSampler("transferFunction", 2);
  p.setUniform("rawToTf", rawToTf);
  p.setUniform("rawToValue", rawToValue);
  if (programSkips_) {
    emptySpace_.bind(5);
    p.setSampler("emptySpace", 5);
    p.setUniform("brickCount", emptySpace_.size());
    p.setUniform("brickSize", static_cast<float>(BrickRanges::kSize));
    p.setUniform("mipLevels", mipLevels_);
  }
  p.setUniform("volumeToValue", glm::vec2(mapping.scale, mapping.offset));
  p.setUniform("voxelModel", 1.0f / glm::vec3(dims));
  p.setUniform("gradientToWorld", gradientToWorld);
  ray_setup::setCameraUniforms(p, camera, size, modelToWorld, range);
  p.setUniform("stepLength", step);
  p.setUniform("depthThreshold", dvrDepthThreshold_.get());
  p.setUniform("earlyTermination", earlyTermination_.get());
  p.setUniform("isoRaw", isoRaw);
  p.setUniform("isoValue", iso);
  p.setUniform("isoColor", glm::vec3(tf.evaluate(iso)));
  p.setUniform("clipPlaneModel", planeModel);
  p.setUniform("clipNormalWorld", normal);
  p.setUniform("highlightHalfThickness", 0.5f * planeHighlightThickness_.get());
  p.setUniform("highlightColor", glm::vec3(planeHighlightColor_.get()));
  if (region_) {
    p.setUniform("regionLo", region_->first);
    p.setUniform("regionHi", region_->second);
  }
  if (geometry) {
    geometryColor_.bind(3);
    geometryDepth_.bind(4);
    p.setSampler("geometryColor", 3);
    p.setSampler("geometryDepth", 4);
    p.setUniform("geometryDepthRange", geometry->depthRange());
  }

  glDisable(GL_BLEND);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_CULL_FACE);
  const bool keyed = region_ && hasRegionKeys();
  if (keyed) {
    // One draw into the target's colour and depth and the key (a region's
    // picture is one part of a sort-last frame: never in bands).
    if (keySize_ != size || !keyFramebuffer_) {
      keyTexture_ = gl::Texture::create2D(GL_R32F, size);
      keyTexture_.setFilter(GL_NEAREST, GL_NEAREST);
      keyFramebuffer_ = gl::Framebuffer::create();
      keyFramebuffer_.attach(GL_COLOR_ATTACHMENT0, target_->colorTexture());
      keyFramebuffer_.attach(GL_COLOR_ATTACHMENT1, target_->depthTexture());
      keyFramebuffer_.attach(GL_COLOR_ATTACHMENT2, keyTexture_);
      keyFramebuffer_.setDrawBuffers({GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2});
      keyFramebuffer_.checkComplete();
      keySize_ = size;
    }
    target_->clear(glm::vec4(0.0f), 1.0f);
    keyFramebuffer_.bind();
    glViewport(0, 0, size.x, size.y);
    pass_->draw(p);
    regionKeys_.resize(static_cast<std::size_t>(size.x) * size.y);
    keyTexture_.download(GL_RED, GL_FLOAT, std::as_writable_bytes(std::span(regionKeys_)));
    // Rows top to bottom, as the Image's.
    for (int y = 0; y < size.y / 2; ++y)
      std::swap_ranges(regionKeys_.begin() + static_cast<std::ptrdiff_t>(y) * size.x,
                       regionKeys_.begin() + static_cast<std::ptrdiff_t>(y + 1) * size.x,
                       regionKeys_.begin() + static_cast<std::ptrdiff_t>(size.y - 1 - y) * size.x);
  } else if (!ctx.deadline) {
    regionKeys_.clear();
    target_->clear(glm::vec4(0.0f), 1.0f);
    target_->bind();
    pass_->draw(p);
  } else if (!renderBands(ctx, size)) {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return;  // goes on in the next evaluation; the outport keeps the last image
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  auto image = std::make_shared<Image>(target_->readImage());
  image->setDepthRange(range);
  imageOut_.setData(std::move(image));
}

}  // namespace voxflow
