#pragma once
// Shared set-up of the RayCaster and Background GL tests: a headless context,
// the volume texture cache, a processor that hands out a given Volume, and
// small networks "volume -> RayCaster [-> Background] -> Canvas".
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "base/background/background.h"
#include "base/canvas/canvas.h"
#include "volume/raycaster/raycaster.h"
#include "voxflow/graph/evaluator.h"
#include "voxflow/gl/egl_context.h"
#include "voxflow/gl/volume_textures.h"
#include "voxflow/graph/network.h"
#include "voxflow/ports/volume_port.h"

namespace voxflow::test {

// Emits a fixed volume (tests build volumes with known contents).
class GivenVolume : public Processor {
 public:
  static inline const ProcessorInfo processorInfo{"GivenVolume", "Given volume", "Test", "Emits a given volume."};
  explicit GivenVolume(std::shared_ptr<const Volume> v = nullptr) : Processor(processorInfo), volume(std::move(v)) {
    addPort(out);
  }
  void setVolume(std::shared_ptr<const Volume> v) {
    volume = std::move(v);
    invalidate();
  }
  std::shared_ptr<const Volume> volume;
  VolumeOutport out{"volume"};

 protected:
  void process(EvaluationContext&) override { out.setData(volume); }
};

// A float32 volume of `dims` with the given spacing, value f(world position
// of the voxel centre), placed as Volume places it (centred at the origin).
template <class F>
std::shared_ptr<const Volume> floatVolume(glm::ivec3 dims, glm::vec3 spacing, F f) {
  std::vector<float> values(static_cast<std::size_t>(dims.x) * dims.y * dims.z);
  const glm::vec3 extent = glm::vec3(dims) * spacing;
  for (int z = 0; z < dims.z; ++z)
    for (int y = 0; y < dims.y; ++y)
      for (int x = 0; x < dims.x; ++x) {
        const glm::vec3 world = (glm::vec3(x, y, z) + 0.5f) * spacing - 0.5f * extent;
        values[(static_cast<std::size_t>(z) * dims.y + y) * dims.x + x] = f(world);
      }
  std::vector<std::byte> bytes(values.size() * sizeof(float));
  std::memcpy(bytes.data(), values.data(), bytes.size());
  return std::make_shared<const Volume>(dims, VoxelType::Float32, std::move(bytes), spacing);
}

// The transfer function that makes a MIP's colour (m, m, m, m): white, opacity = value.
inline nlohmann::json whiteRampTf() {
  return nlohmann::json::array({{{"pos", 0.0}, {"color", {1.0, 1.0, 1.0, 0.0}}},
                                {{"pos", 1.0}, {"color", {1.0, 1.0, 1.0, 1.0}}}});
}

class RayCasterGlTest : public ::testing::Test {
 protected:
  void SetUp() override {
    context_ = gl::createHeadlessContext();
    ctx_.gl = context_.get();
    ctx_.volumeTextures = &textures_;
  }
  void TearDown() override {
    net_.reset();  // GL objects go while the context is current
    textures_.clear();
  }

  // volume -> raycaster [-> background] -> canvas (size x size).
  void build(std::shared_ptr<const Volume> volume, int size, bool withBackground = false) {
    net_ = std::make_unique<Network>();
    source_ = static_cast<GivenVolume*>(&net_->add(std::make_unique<GivenVolume>(std::move(volume)), "source"));
    raycaster_ = static_cast<RayCaster*>(&net_->add(std::make_unique<RayCaster>(), "raycaster"));
    canvas_ = static_cast<Canvas*>(&net_->add(std::make_unique<Canvas>(), "canvas"));
    net_->connect("source.volume", "raycaster.volume");
    if (withBackground) {
      background_ = static_cast<Background*>(&net_->add(std::make_unique<Background>(), "background"));
      net_->connect("raycaster.image", "background.image");
      net_->connect("background.image", "canvas.image");
    } else {
      net_->connect("raycaster.image", "canvas.image");
    }
    canvas_->setSize({size, size});
    evaluator_ = std::make_unique<Evaluator>(*net_);
  }

  void set(Processor* p, const std::string& id, const nlohmann::json& value) {
    Property* prop = p->property(id);
    ASSERT_NE(prop, nullptr) << id;
    auto err = prop->fromJson(value);
    ASSERT_FALSE(err.has_value()) << id << ": " << *err;
  }
  void set(const std::string& id, const nlohmann::json& value) { set(raycaster_, id, value); }

  // Evaluates and returns the canvas image (fails the test when there is none).
  std::shared_ptr<const Image> render() {
    evaluator_->evaluate(ctx_);
    EXPECT_TRUE(raycaster_->status().isReady()) << raycaster_->status().toString();
    auto image = canvas_->image();
    EXPECT_NE(image, nullptr);
    return image;
  }

  std::unique_ptr<gl::Context> context_;
  gl::VolumeTextures textures_;
  EvaluationContext ctx_;
  std::unique_ptr<Network> net_;
  std::unique_ptr<Evaluator> evaluator_;
  GivenVolume* source_ = nullptr;
  RayCaster* raycaster_ = nullptr;
  Background* background_ = nullptr;
  Canvas* canvas_ = nullptr;
};

// Camera looking along -z from (0, 0, distance) whose view just spans `height` mm at z = 0.
inline Camera axialCamera(float distance, float height) {
  Camera c;
  c.eye = {0.0f, 0.0f, distance};
  c.center = {0.0f, 0.0f, 0.0f};
  c.fovY = glm::degrees(2.0f * std::atan(0.5f * height / distance));
  c.farPlane = 10.0f * distance;
  return c;
}

// The ray of pixel (x, y) of a w x h image as raycaster.frag builds it, and
// its interval inside the volume's unit cube (model space), in world distance.
struct PixelRay {
  glm::dvec3 eye;
  glm::dvec3 dir;       // world, unit
  glm::dvec3 modelEye;  // model space
  glm::dvec3 modelDir;  // model space, not normalised: t stays the world distance
  double tEnter = 0.0;
  double tExit = -1.0;
  bool hits() const { return tExit > tEnter; }
  glm::dvec3 modelAt(double t) const { return modelEye + t * modelDir; }
};

inline PixelRay pixelRay(const Camera& cam, const Volume& volume, int x, int y, int w, int h) {
  PixelRay r;
  const float aspect = static_cast<float>(w) / static_cast<float>(h);
  r.dir = glm::dvec3(cam.rayDirection({(x + 0.5f) / w, (y + 0.5f) / h}, aspect));
  r.eye = glm::dvec3(cam.eye);
  const glm::dmat4 toModel = glm::inverse(glm::dmat4(volume.modelToWorld()));
  r.modelEye = glm::dvec3(toModel * glm::dvec4(r.eye, 1.0));
  r.modelDir = glm::dmat3(toModel) * r.dir;
  const double cosAngle = glm::dot(r.dir, glm::dvec3(cam.forward()));
  r.tEnter = cam.nearPlane / cosAngle;
  r.tExit = cam.farPlane / cosAngle;
  for (int i = 0; i < 3; ++i) {
    const double d = std::abs(r.modelDir[i]) < 1e-20 ? 1e-20 : r.modelDir[i];
    const double a = -r.modelEye[i] / d, b = (1.0 - r.modelEye[i]) / d;
    r.tEnter = std::max(r.tEnter, std::min(a, b));
    r.tExit = std::min(r.tExit, std::max(a, b));
  }
  return r;
}

// The volume's normalised value at model point p, trilinear with clamp to
// edge, as the GPU samples its texture (voxel centres at (i + 0.5) / dims).
inline double trilinear(const Volume& v, glm::dvec3 p) {
  const glm::ivec3 n = v.dimensions();
  const glm::dvec3 u = p * glm::dvec3(n) - 0.5;
  const glm::dvec3 f0 = glm::floor(u);
  const glm::dvec3 f = u - f0;
  double sum = 0.0;
  for (int c = 0; c < 8; ++c) {
    glm::ivec3 i(static_cast<int>(f0.x) + (c & 1), static_cast<int>(f0.y) + ((c >> 1) & 1),
                 static_cast<int>(f0.z) + ((c >> 2) & 1));
    i = glm::clamp(i, glm::ivec3(0), n - 1);
    const double w = ((c & 1) ? f.x : 1.0 - f.x) * (((c >> 1) & 1) ? f.y : 1.0 - f.y) *
                     (((c >> 2) & 1) ? f.z : 1.0 - f.z);
    sum += w * v.normalizedAt(i.x, i.y, i.z);
  }
  return sum;
}

}  // namespace voxflow::test
