// MultiChannelRayCaster, measured on the channel-spheres phantom (three
// channels, one sphere each at a known place, phantoms/channel_spheres.h):
//  - with channel 0 red and channel 1 green, the pixels of sphere 0 alone
//    are red, of sphere 1 alone green, of their overlap yellowish, in over
//    and sum (and max), classified by the geometry, not by eye;
//  - max of one channel equals the RayCaster's MIP of that channel taken
//    out as a one-channel volume, colour and depth; over of one channel
//    equals the RayCaster's unshaded DVR of it (same rays, samples, tables);
//  - each channel is classified over its own range (the dim channel's
//    sphere passes a step at 90% of its range), and int16, uint16 and
//    float32 channels give the picture of the same values as bytes;
//  - a fully transparent function removes its channel's colour;
//  - 1 and 5 channels are refused with messages; the functions of channels
//    the input lacks are hidden.
#include <gmock/gmock.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <vector>

#include "phantoms/channel_spheres.h"
#include "volume/multichannel_raycaster/multichannel_raycaster.h"
#include "volume/tests/gl/test_raycaster_support.h"

namespace voxflow::test {
namespace {

using ::testing::HasSubstr;

constexpr int kSize = 64;     // voxels per side of the phantom
constexpr int kImage = 64;    // pixels per side of the pictures
constexpr float kView = 140.0f;  // mm the (nearly parallel) view spans

// The channels `pick` of `v` as a volume of their own (same grid and placement).
std::shared_ptr<const Volume> pickChannels(const Volume& v, const std::vector<int>& pick) {
  const std::size_t count = v.voxelCount();
  const std::size_t from = static_cast<std::size_t>(v.channels());
  std::vector<std::byte> bytes(count * pick.size());
  const auto* src = v.bytes().data();
  for (std::size_t i = 0; i < count; ++i)
    for (std::size_t k = 0; k < pick.size(); ++k) bytes[i * pick.size() + k] = src[i * from + static_cast<std::size_t>(pick[k])];
  auto out = std::make_shared<Volume>(v.dimensions(), v.voxelType(), static_cast<int>(pick.size()), std::move(bytes),
                                      v.spacing());
  out->setModelToWorld(v.modelToWorld());
  return out;
}

std::shared_ptr<const Volume> spheres() { return makeChannelSpheres(kSize).step(0); }

// The uint8 volume `v` stored as `type`, each value a * v + b (all channels).
std::shared_ptr<const Volume> asType(const Volume& v, VoxelType type, float a, float b) {
  const std::size_t n = v.voxelCount() * static_cast<std::size_t>(v.channels());
  const auto* src = reinterpret_cast<const std::uint8_t*>(v.bytes().data());
  std::vector<std::byte> bytes(n * voxelSize(type));
  for (std::size_t i = 0; i < n; ++i) {
    const float value = a * static_cast<float>(src[i]) + b;
    if (type == VoxelType::Int16) {
      const auto x = static_cast<std::int16_t>(std::lround(value));
      std::memcpy(&bytes[i * 2], &x, 2);
    } else if (type == VoxelType::UInt16) {
      const auto x = static_cast<std::uint16_t>(std::lround(value));
      std::memcpy(&bytes[i * 2], &x, 2);
    } else {
      std::memcpy(&bytes[i * 4], &value, 4);
    }
  }
  auto out = std::make_shared<Volume>(v.dimensions(), type, v.channels(), std::move(bytes), v.spacing());
  out->setModelToWorld(v.modelToWorld());
  return out;
}

nlohmann::json transparent() {
  return nlohmann::json::array({{{"pos", 0.0}, {"color", {0.0, 0.0, 0.0, 0.0}}}});
}
// Transparent up to `from` - `width`, then `rgb` at opacity `alpha` (per voxel) from `from` on.
nlohmann::json step(glm::vec3 rgb, float from, float alpha, float width = 0.05f) {
  return nlohmann::json::array({{{"pos", 0.0}, {"color", {rgb.r, rgb.g, rgb.b, 0.0}}},
                                {{"pos", from - width}, {"color", {rgb.r, rgb.g, rgb.b, 0.0}}},
                                {{"pos", from}, {"color", {rgb.r, rgb.g, rgb.b, alpha}}},
                                {{"pos", 1.0}, {"color", {rgb.r, rgb.g, rgb.b, alpha}}}});
}
const glm::vec3 kRed{1.0f, 0.0f, 0.0f}, kGreen{0.0f, 1.0f, 0.0f}, kBlue{0.0f, 0.0f, 1.0f};

// Which spheres a pixel's (nearly parallel) ray runs through, at least
// `margin` model units inside (or outside) each sphere's outline.
struct Cover {
  bool in[3] = {false, false, false};
  bool out[3] = {false, false, false};
};
Cover coverOf(int x, int y) {
  const ChannelSpheresGeometry g;
  // Image rows run top to bottom; the view is centred on the phantom, which spans 128 mm.
  const glm::vec2 world(((x + 0.5f) / kImage - 0.5f) * kView, (0.5f - (y + 0.5f) / kImage) * kView);
  const glm::vec2 model = world / g.worldSize + 0.5f;
  const float margin = 2.5f / kSize;
  Cover c;
  for (int s = 0; s < 3; ++s) {
    const auto& sphere = g.spheres[static_cast<std::size_t>(s)];
    const float d = glm::length(model - glm::vec2(sphere.centre)) - sphere.radii.x;
    c.in[s] = d < -margin;
    c.out[s] = d > margin;
  }
  return c;
}
bool only(const Cover& c, int s) {
  for (int o = 0; o < 3; ++o)
    if (o != s && !c.out[o]) return false;
  return c.in[s];
}
// Inside 0 and 1 near the middle (equal chords), outside 2.
bool overlap01(const Cover& c, int x) {
  const float modelX = ((x + 0.5f) / kImage - 0.5f) * kView / 128.0f + 0.5f;
  return c.in[0] && c.in[1] && c.out[2] && std::abs(modelX - 0.5f) < 0.03f;
}

class MultiChannel : public ::testing::Test {
 protected:
  void SetUp() override {
    context_ = gl::createHeadlessContext();
    ctx_.gl = context_.get();
    ctx_.volumeTextures = &textures_;
  }
  void TearDown() override {
    multiPipe_.net.reset();  // GL objects go while the context is current
    singlePipe_.net.reset();
    textures_.clear();
  }

  // volume -> R -> canvas (kImage^2), the camera and rate every test shares.
  struct Pipeline {
    std::unique_ptr<Network> net;
    GivenVolume* source = nullptr;
    Canvas* canvas = nullptr;
  };
  template <class R>
  R* build(Pipeline& pipe, std::shared_ptr<const Volume> volume) {
    pipe.net = std::make_unique<Network>();
    pipe.source = static_cast<GivenVolume*>(&pipe.net->add(std::make_unique<GivenVolume>(std::move(volume)), "source"));
    auto* renderer = static_cast<R*>(&pipe.net->add(std::make_unique<R>(), "renderer"));
    pipe.canvas = static_cast<Canvas*>(&pipe.net->add(std::make_unique<Canvas>(), "canvas"));
    pipe.net->connect("source.volume", "renderer.volume");
    pipe.net->connect("renderer.image", "canvas.image");
    pipe.canvas->setSize({kImage, kImage});
    set(renderer, "camera", axialCamera(2000.0f, kView));
    set(renderer, "sampling_rate", 1.5f);
    return renderer;
  }
  void buildMulti(std::shared_ptr<const Volume> volume) {
    multi_ = build<MultiChannelRayCaster>(multiPipe_, std::move(volume));
    multiSource_ = multiPipe_.source;
  }
  // The RayCaster on the same camera and rate, for comparisons.
  void buildSingle(std::shared_ptr<const Volume> volume) { single_ = build<RayCaster>(singlePipe_, std::move(volume)); }
  void set(Processor* p, const std::string& id, const nlohmann::json& value) {
    Property* prop = p->property(id);
    ASSERT_NE(prop, nullptr) << id;
    auto err = prop->fromJson(value);
    ASSERT_FALSE(err.has_value()) << id << ": " << *err;
  }
  // Channel c's function; the others of the first `channels` transparent.
  void onlyChannel(int c, const nlohmann::json& tf, int channels = 3) {
    for (int k = 0; k < channels; ++k) set(multi_, "transfer_function_" + std::to_string(k), k == c ? tf : transparent());
  }
  std::shared_ptr<const Image> render(const Pipeline& pipe, const Processor* renderer) {
    Evaluator(*pipe.net).evaluate(ctx_);
    EXPECT_TRUE(renderer->status().isReady()) << renderer->status().toString();
    auto image = pipe.canvas->image();
    EXPECT_NE(image, nullptr);
    return image;
  }
  std::shared_ptr<const Image> renderMulti() { return render(multiPipe_, multi_); }
  std::shared_ptr<const Image> renderSingle() { return render(singlePipe_, single_); }

  // Pixels whose cover passes `where`, and how many of them pass `test`.
  struct Tally {
    int pixels = 0;
    int passed = 0;
  };
  static Tally tally(const Image& image, const std::function<bool(const Cover&, int x)>& where,
                     const std::function<bool(glm::vec4)>& test) {
    Tally t;
    for (int y = 0; y < image.height(); ++y)
      for (int x = 0; x < image.width(); ++x) {
        if (!where(coverOf(x, y), x)) continue;
        ++t.pixels;
        if (test(image.color(x, y))) ++t.passed;
      }
    return t;
  }
  // Red, green and yellowish where the spheres say, in the current mode.
  void expectRedGreenYellow(const Image& image) {
    const auto red = [](glm::vec4 c) { return c.r > 0.2f && c.g < 0.01f && c.b < 0.01f; };
    const auto green = [](glm::vec4 c) { return c.g > 0.2f && c.r < 0.01f && c.b < 0.01f; };
    const auto yellowish = [](glm::vec4 c) {
      return c.r > 0.15f && c.g > 0.15f && std::min(c.r, c.g) > 0.6f * std::max(c.r, c.g) && c.b < 0.01f;
    };
    const Tally left = tally(image, [](const Cover& c, int) { return only(c, 0); }, red);
    const Tally right = tally(image, [](const Cover& c, int) { return only(c, 1); }, green);
    const Tally middle = tally(image, overlap01, yellowish);
    EXPECT_GT(left.pixels, 100);
    EXPECT_GT(right.pixels, 100);
    EXPECT_GT(middle.pixels, 10);
    EXPECT_EQ(left.passed, left.pixels) << "sphere 0 alone is red";
    EXPECT_EQ(right.passed, right.pixels) << "sphere 1 alone is green";
    EXPECT_EQ(middle.passed, middle.pixels) << "their overlap is yellowish";
    // Away from every sphere nothing is drawn.
    const Tally empty = tally(image, [](const Cover& c, int) { return c.out[0] && c.out[1] && c.out[2]; },
                              [](glm::vec4 c) { return c == glm::vec4(0.0f); });
    EXPECT_EQ(empty.passed, empty.pixels);
  }
  void showRedAndGreen() {
    set(multi_, "transfer_function_0", step(kRed, 0.3f, 0.15f));
    set(multi_, "transfer_function_1", step(kGreen, 0.3f, 0.15f));
    set(multi_, "transfer_function_2", transparent());
    set(multi_, "shading", "none");
  }

  std::unique_ptr<gl::Context> context_;
  gl::VolumeTextures textures_;
  EvaluationContext ctx_;
  Pipeline multiPipe_, singlePipe_;
  GivenVolume* multiSource_ = nullptr;
  MultiChannelRayCaster* multi_ = nullptr;
  RayCaster* single_ = nullptr;
};

TEST_F(MultiChannel, OverMakesSphereZeroRedSphereOneGreenAndTheirOverlapYellowish) {
  buildMulti(spheres());
  showRedAndGreen();
  set(multi_, "combine", "over");
  auto image = renderMulti();
  ASSERT_TRUE(image);
  expectRedGreenYellow(*image);
}

TEST_F(MultiChannel, SumDoesTooAndIsBrighterWhereTheyOverlap) {
  buildMulti(spheres());
  showRedAndGreen();
  set(multi_, "combine", "sum");
  auto sum = renderMulti();
  ASSERT_TRUE(sum);
  expectRedGreenYellow(*sum);
  // Two channels that both hold sphere 0, opaque red and opaque green: each
  // sample has the two alike, so over shares one opacity between the two
  // colours (olive, r = g = 1/2) where sum adds both emissions (yellow,
  // r = g = 1).
  multiSource_->setVolume(pickChannels(*makeChannelSpheres(kSize).step(0), {0, 0}));
  // (Sharp steps: a sample is transparent or opaque, the first one it meets
  // decides.)
  set(multi_, "transfer_function_0", step(kRed, 0.3f, 1.0f, 1e-4f));
  set(multi_, "transfer_function_1", step(kGreen, 0.3f, 1.0f, 1e-4f));
  auto opaqueSum = renderMulti();
  set(multi_, "combine", "over");
  auto opaqueOver = renderMulti();
  ASSERT_TRUE(opaqueSum && opaqueOver);
  int pixels = 0, yellow = 0;
  for (int y = 0; y < kImage; ++y)
    for (int x = 0; x < kImage; ++x)
      if (coverOf(x, y).in[0]) {
        ++pixels;
        const glm::vec4 o = opaqueOver->color(x, y), u = opaqueSum->color(x, y);
        EXPECT_NEAR(o.r, 0.5f, 1.5f / 255.0f) << x << "," << y;
        EXPECT_NEAR(o.g, 0.5f, 1.5f / 255.0f) << x << "," << y;
        EXPECT_EQ(u.a, 1.0f) << x << "," << y;
        EXPECT_EQ(u.r, u.g) << x << "," << y;
        yellow += u.r > 1.0f - 1.5f / 255.0f ? 1 : 0;
      }
  EXPECT_GT(pixels, 200);  // a disc of about 20 mm radius at 2.2 mm per pixel
  // All but a few rays whose first sample falls on the step itself.
  EXPECT_GT(yellow, pixels * 95 / 100);
}

TEST_F(MultiChannel, MaxMakesThemRedGreenAndYellowish) {
  buildMulti(spheres());
  showRedAndGreen();
  set(multi_, "combine", "max");
  set(multi_, "transfer_function_0", step(kRed, 0.3f, 0.8f));
  set(multi_, "transfer_function_1", step(kGreen, 0.3f, 0.8f));
  auto image = renderMulti();
  ASSERT_TRUE(image);
  expectRedGreenYellow(*image);
}

TEST_F(MultiChannel, MaxOfOneChannelIsTheRayCastersMipOfThatChannelAlone) {
  const auto volume = spheres();
  buildMulti(volume);
  set(multi_, "combine", "max");
  const nlohmann::json ramp = nlohmann::json::array(
      {{{"pos", 0.0}, {"color", {1.0, 0.5, 0.2, 0.0}}}, {{"pos", 1.0}, {"color", {1.0, 0.5, 0.2, 1.0}}}});
  for (int c = 0; c < 3; ++c) {
    onlyChannel(c, ramp);
    auto multi = renderMulti();
    buildSingle(pickChannels(*volume, {c}));
    set(single_, "mode", "mip");
    set(single_, "transfer_function", ramp);
    auto single = renderSingle();
    ASSERT_TRUE(multi && single);
    double worst = 0.0;
    int visible = 0;
    for (int y = 0; y < kImage; ++y)
      for (int x = 0; x < kImage; ++x) {
        const glm::vec4 a = multi->color(x, y), b = single->color(x, y);
        for (int k = 0; k < 4; ++k) worst = std::max(worst, double(std::abs(a[k] - b[k])));
        if (b.a > 0.5f) {
          ++visible;
          EXPECT_NEAR(multi->worldDepth(multi->depth(x, y)), single->worldDepth(single->depth(x, y)), 0.5)
              << "channel " << c << " pixel " << x << "," << y;
        }
      }
    EXPECT_LE(worst, 2.0 / 255.0) << "channel " << c;
    EXPECT_GT(visible, 150) << "channel " << c << "'s sphere is in the picture";
    std::printf("max of channel %d vs RayCaster MIP: worst %.3f/255\n", c, worst * 255.0);
  }
}

TEST_F(MultiChannel, OverOfOneChannelIsTheRayCastersUnshadedDvrOfIt) {
  const auto volume = spheres();
  const nlohmann::json tf = step({0.9f, 0.6f, 0.3f}, 0.4f, 0.2f);
  buildMulti(volume);
  set(multi_, "shading", "none");
  onlyChannel(1, tf);
  auto multi = renderMulti();
  buildSingle(pickChannels(*volume, {1}));
  set(single_, "mode", "dvr");
  set(single_, "shading", "none");
  set(single_, "skip_empty_space", false);
  set(single_, "transfer_function", tf);
  auto single = renderSingle();
  ASSERT_TRUE(multi && single);
  double worst = 0.0;
  int visible = 0;
  for (int y = 0; y < kImage; ++y)
    for (int x = 0; x < kImage; ++x) {
      for (int k = 0; k < 4; ++k) worst = std::max(worst, double(std::abs(multi->color(x, y)[k] - single->color(x, y)[k])));
      visible += single->color(x, y).a > 0.5f ? 1 : 0;
    }
  EXPECT_LE(worst, 2.0 / 255.0);
  EXPECT_GT(visible, 150);
}

// Lit, one visible channel: the other channels' functions are transparent,
// so their gradients weigh nothing and the packed normal is the channel's
// own, taken as the RayCaster takes it: the same picture.
TEST_F(MultiChannel, LitOverOfOneChannelIsTheRayCastersPhongDvrOfIt) {
  const auto volume = spheres();
  const nlohmann::json tf = step({0.9f, 0.6f, 0.3f}, 0.4f, 0.2f);
  buildMulti(volume);
  onlyChannel(1, tf);
  auto multi = renderMulti();
  buildSingle(pickChannels(*volume, {1}));
  set(single_, "mode", "dvr");
  set(single_, "skip_empty_space", false);
  set(single_, "transfer_function", tf);
  auto single = renderSingle();
  ASSERT_TRUE(multi && single);
  double worst = 0.0, sum = 0.0;
  int visible = 0;
  for (int y = 0; y < kImage; ++y)
    for (int x = 0; x < kImage; ++x) {
      if (single->color(x, y).a <= 0.5f) continue;
      ++visible;
      for (int k = 0; k < 3; ++k) {
        const double d = std::abs(multi->color(x, y)[k] - single->color(x, y)[k]);
        worst = std::max(worst, d);
        sum += d;
      }
    }
  std::printf("lit over vs RayCaster phong: worst %.1f/255, mean %.2f/255 over %d pixels\n", worst * 255.0,
              sum / (3.0 * visible) * 255.0, visible);
  EXPECT_LE(worst, 1.0 / 255.0);
  EXPECT_GT(visible, 150);
}

TEST_F(MultiChannel, AFunctionEditMakesTheLitGradientAgainACameraOrRateChangeDoesNot) {
  const auto volume = spheres();
  buildMulti(volume);
  auto first = renderMulti();
  ASSERT_TRUE(first);
  EXPECT_EQ(multi_->gradientPackCount(), 1);
  set(multi_, "sampling_rate", 2.5f);
  set(multi_, "camera", axialCamera(2500.0f, kView));
  renderMulti();
  EXPECT_EQ(multi_->gradientPackCount(), 1);
  set(multi_, "combine", "sum");
  renderMulti();
  EXPECT_EQ(multi_->gradientPackCount(), 2) << "a combine change rebuilds the programs, and the packing with them";
  set(multi_, "transfer_function_1", transparent());
  renderMulti();
  EXPECT_EQ(multi_->gradientPackCount(), 3);
  set(multi_, "shading", "none");
  renderMulti();
  EXPECT_EQ(multi_->gradientPackCount(), 3) << "unlit needs no gradient";
}

TEST_F(MultiChannel, EachChannelIsClassifiedOverItsOwnRange) {
  // Channel 1 peaks at 120 of the volume's 0..255: over its own range its
  // sphere's inside is 1.0, so a step at 0.9 shows it; over the union range
  // it would be 0.47 and vanish.
  buildMulti(spheres());
  set(multi_, "shading", "none");
  onlyChannel(1, step(kGreen, 0.9f, 1.0f));
  auto image = renderMulti();
  ASSERT_TRUE(image);
  const Tally right = tally(*image, [](const Cover& c, int) { return only(c, 1); },
                            [](glm::vec4 c) { return c.a > 0.9f && c.g > 0.9f; });
  EXPECT_GT(right.pixels, 100);
  EXPECT_EQ(right.passed, right.pixels);
}

TEST_F(MultiChannel, ATransparentFunctionRemovesItsChannelsColour) {
  // Shaded (phong): the highlight is white, so a channel's own colour is
  // measured as green above blue (channel 2, blue, stays hidden).
  buildMulti(spheres());
  set(multi_, "transfer_function_0", step(kRed, 0.3f, 0.3f));
  set(multi_, "transfer_function_1", step(kGreen, 0.3f, 0.3f));
  set(multi_, "transfer_function_2", transparent());
  auto shown = renderMulti();
  set(multi_, "transfer_function_1", transparent());
  auto hidden = renderMulti();
  ASSERT_TRUE(shown && hidden);
  int greenBefore = 0;
  float greenAfter = 0.0f;
  for (int y = 0; y < kImage; ++y)
    for (int x = 0; x < kImage; ++x) {
      greenBefore += shown->color(x, y).g - shown->color(x, y).b > 0.1f ? 1 : 0;
      greenAfter = std::max(greenAfter, hidden->color(x, y).g - hidden->color(x, y).b);
    }
  EXPECT_GT(greenBefore, 100);
  EXPECT_LE(greenAfter, 1.0f / 255.0f);
  const Tally right = tally(*hidden, [](const Cover& c, int) { return only(c, 1); },
                            [](glm::vec4 c) { return c == glm::vec4(0.0f); });
  EXPECT_GT(right.pixels, 100);
  EXPECT_EQ(right.passed, right.pixels) << "sphere 1 alone is gone";
  // And the shading did light the red sphere (it is not flat).
  float lo = 1.0f, hi = 0.0f;
  for (int y = 0; y < kImage; ++y)
    for (int x = 0; x < kImage; ++x)
      if (only(coverOf(x, y), 0)) {
        lo = std::min(lo, hidden->color(x, y).r);
        hi = std::max(hi, hidden->color(x, y).r);
      }
  EXPECT_GT(hi - lo, 0.1f);
}

TEST_F(MultiChannel, TwoAndFourChannelVolumesRender) {
  const auto volume = spheres();
  buildMulti(pickChannels(*volume, {0, 1}));
  showRedAndGreen();
  auto two = renderMulti();
  ASSERT_TRUE(two);
  expectRedGreenYellow(*two);
  // Four channels: the three spheres and sphere 0 again as channel 3 (blue),
  // so sphere 0 alone turns magenta-ish and sphere 1 stays green.
  multiSource_->setVolume(pickChannels(*volume, {0, 1, 2, 0}));
  set(multi_, "transfer_function_3", step(kBlue, 0.3f, 0.15f));
  auto four = renderMulti();
  ASSERT_TRUE(four);
  const Tally left = tally(*four, [](const Cover& c, int) { return only(c, 0); },
                           [](glm::vec4 c) { return c.r > 0.1f && c.b > 0.1f && c.g < 0.01f; });
  const Tally right = tally(*four, [](const Cover& c, int) { return only(c, 1); },
                            [](glm::vec4 c) { return c.g > 0.2f && c.r < 0.01f && c.b < 0.01f; });
  EXPECT_EQ(left.passed, left.pixels);
  EXPECT_EQ(right.passed, right.pixels);
  EXPECT_GT(left.pixels, 100);
}

TEST_F(MultiChannel, SixteenBitAndFloatChannelsLookAsTheBytesDo) {
  // The same spheres scaled and shifted into int16 (negative values: the
  // SNORM texture), uint16 and float32: each channel normalised by its own
  // range, the pictures are one picture. The 16-bit ones are held to the
  // float one within 1/255; the uint8 one within 5/255, because llvmpipe
  // filters 8-bit textures in 8 bits (weights and result), which the steep
  // transfer functions here magnify.
  const auto bytes = spheres();
  buildMulti(asType(*bytes, VoxelType::Float32, 0.01f, -1.0f));
  set(multi_, "shading", "none");
  set(multi_, "transfer_function_0", step(kRed, 0.3f, 0.15f));
  set(multi_, "transfer_function_1", step(kGreen, 0.3f, 0.15f));
  set(multi_, "transfer_function_2", step(kBlue, 0.3f, 0.15f));
  auto reference = renderMulti();
  ASSERT_TRUE(reference);
  EXPECT_EQ(textures_.getChannels(multiSource_->volume).internalFormat(), static_cast<GLenum>(GL_RGBA32F));
  struct Case {
    std::shared_ptr<const Volume> volume;
    GLenum format;
    double tolerance;
  };
  for (const Case& c : {Case{asType(*bytes, VoxelType::Int16, 100.0f, -12000.0f), GL_RGBA16_SNORM, 1.0 / 255.0},
                        Case{asType(*bytes, VoxelType::UInt16, 200.0f, 7.0f), GL_RGBA16, 1.0 / 255.0},
                        Case{bytes, GL_RGBA8, 5.0 / 255.0}}) {
    multiSource_->setVolume(c.volume);
    auto image = renderMulti();
    ASSERT_TRUE(image);
    EXPECT_EQ(textures_.getChannels(c.volume).internalFormat(), c.format);
    double worst = 0.0;
    for (int y = 0; y < kImage; ++y)
      for (int x = 0; x < kImage; ++x)
        for (int k = 0; k < 4; ++k)
          worst = std::max(worst, double(std::abs(image->color(x, y)[k] - reference->color(x, y)[k])));
    const std::string type(voxelTypeName(c.volume->voxelType()));
    EXPECT_LE(worst, c.tolerance) << type;
    std::printf("%s channels vs float32: worst %.3f/255\n", type.c_str(), worst * 255.0);
  }
}

TEST_F(MultiChannel, OneAndFiveChannelsAreRefusedWithAMessage) {
  const auto volume = spheres();
  buildMulti(pickChannels(*volume, {0}));
  Evaluator(*multiPipe_.net).evaluate(ctx_);
  EXPECT_TRUE(multi_->status().isError());
  EXPECT_THAT(multi_->status().reason(), HasSubstr("1 channel"));
  EXPECT_THAT(multi_->status().reason(), HasSubstr("use the RayCaster"));
  EXPECT_EQ(multiPipe_.canvas->image(), nullptr);

  multiSource_->setVolume(pickChannels(*volume, {0, 1, 2, 0, 1}));
  Evaluator(*multiPipe_.net).evaluate(ctx_);
  EXPECT_TRUE(multi_->status().isError());
  EXPECT_THAT(multi_->status().reason(), HasSubstr("5 channels"));
  EXPECT_THAT(multi_->status().reason(), HasSubstr("2 to 4"));

  // And a good volume afterwards renders.
  multiSource_->setVolume(volume);
  renderMulti();
  EXPECT_TRUE(multi_->status().isReady());
}

TEST_F(MultiChannel, OnlyTheFunctionsOfChannelsTheInputHasAreShown) {
  const auto volume = spheres();
  buildMulti(pickChannels(*volume, {0, 1}));
  EXPECT_TRUE(multi_->property("transfer_function_0")->isVisible());
  EXPECT_TRUE(multi_->property("transfer_function_1")->isVisible());
  EXPECT_FALSE(multi_->property("transfer_function_2")->isVisible()) << "no input yet";
  renderMulti();
  EXPECT_FALSE(multi_->property("transfer_function_2")->isVisible());
  EXPECT_FALSE(multi_->property("transfer_function_3")->isVisible());
  multiSource_->setVolume(volume);
  renderMulti();
  EXPECT_TRUE(multi_->property("transfer_function_2")->isVisible());
  EXPECT_FALSE(multi_->property("transfer_function_3")->isVisible());
  EXPECT_THAT(multi_->property("transfer_function_3")->visibilityCondition(), HasSubstr("4 channels"));
}

TEST_F(MultiChannel, AChannelCountChangeRebuildsTheProgramAPropertyChangeDoesNot) {
  const auto volume = spheres();
  buildMulti(volume);
  renderMulti();
  const int builds = multi_->programBuildCount();
  set(multi_, "sampling_rate", 2.5f);
  renderMulti();
  EXPECT_EQ(multi_->programBuildCount(), builds);
  multiSource_->setVolume(pickChannels(*volume, {0, 1}));
  renderMulti();
  EXPECT_EQ(multi_->programBuildCount(), builds + 1);
  set(multi_, "combine", "max");
  renderMulti();
  EXPECT_EQ(multi_->programBuildCount(), builds + 2);
}

// The multi-channel texture itself: RG for two channels, RGBA for three and
// four, the voxels exact; the scalar path refuses colour volumes.
TEST_F(MultiChannel, TheChannelTextureHoldsTheVoxelsAndTheScalarPathRefusesThem) {
  const auto three = spheres();
  const gl::Texture& t3 = textures_.getChannels(three);
  EXPECT_EQ(t3.internalFormat(), static_cast<GLenum>(GL_RGBA8));
  const auto texels = t3.download<std::uint8_t>(GL_RGBA, GL_UNSIGNED_BYTE);
  const auto* voxels = reinterpret_cast<const std::uint8_t*>(three->bytes().data());
  std::size_t mismatches = 0;
  for (std::size_t i = 0; i < three->voxelCount(); ++i) {
    for (std::size_t c = 0; c < 3; ++c) mismatches += texels[4 * i + c] != voxels[3 * i + c] ? 1 : 0;
    mismatches += texels[4 * i + 3] != 255 ? 1 : 0;
  }
  EXPECT_EQ(mismatches, 0u);
  const auto two = pickChannels(*three, {2, 0});
  const gl::Texture& t2 = textures_.getChannels(two);
  EXPECT_EQ(t2.internalFormat(), static_cast<GLenum>(GL_RG8));
  EXPECT_EQ(t2.download<std::uint8_t>(GL_RG, GL_UNSIGNED_BYTE),
            std::vector<std::uint8_t>(reinterpret_cast<const std::uint8_t*>(two->bytes().data()),
                                      reinterpret_cast<const std::uint8_t*>(two->bytes().data()) + two->bytes().size()));
  EXPECT_EQ(textures_.residentBytes(), three->voxelCount() * 4 + two->voxelCount() * 2);
  // Each channel maps its own range to [0,1].
  const gl::ChannelMapping m = gl::VolumeTextures::channelMapping(*three);
  EXPECT_FLOAT_EQ(m.apply(glm::vec4(200.0f / 255.0f, 120.0f / 255.0f, 1.0f, 0.0f)).x, 1.0f);
  EXPECT_FLOAT_EQ(m.apply(glm::vec4(200.0f / 255.0f, 120.0f / 255.0f, 1.0f, 0.0f)).y, 1.0f);
  EXPECT_FLOAT_EQ(m.apply(glm::vec4(200.0f / 255.0f, 120.0f / 255.0f, 1.0f, 0.0f)).z, 1.0f);
  EXPECT_EQ(m.scale.w, 0.0f);

  try {
    textures_.get(three);
    ADD_FAILURE() << "the scalar path took a 3-channel volume";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("3 channels"));
    EXPECT_THAT(e.what(), HasSubstr("MultiChannelRayCaster"));
  }
  EXPECT_THROW(textures_.getChannels(pickChannels(*three, {0})), std::runtime_error);
  EXPECT_THROW(textures_.getChannels(pickChannels(*three, {0, 1, 2, 0, 1})), std::runtime_error);
}

}  // namespace
}  // namespace voxflow::test
