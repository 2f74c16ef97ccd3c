// LabelRenderer pictures measured against what they show: with shading off
// every pixel is exactly a table colour or the background, also where two
// labels meet and from an oblique view (a RayCaster would blend 1 and 3
// into a 2 there); hiding a label removes its colour from the picture and
// shows what it hid; opacity and highlight scale exactly; the first hit's
// depth is the RayCaster's convention; a volume without labels is refused.
#include <gmock/gmock.h>

#include <cmath>
#include <cstring>
#include <map>
#include <set>

#include "base/canvas/canvas.h"
#include "labels/label_renderer/label_renderer.h"
#include "labels/tests/label_volumes.h"
#include "phantoms/heart_labels.h"
#include "volume/raycaster/raycaster.h"
#include "voxflow/gl/egl_context.h"
#include "voxflow/gl/volume_textures.h"
#include "voxflow/graph/evaluator.h"
#include "voxflow/graph/network.h"

namespace voxflow::test {
namespace {

using ::testing::HasSubstr;

const glm::vec3 kRed(0.9f, 0.1f, 0.1f), kBlue(0.1f, 0.2f, 0.9f);

// A 16^3 block of 1 mm voxels in a 32^3 grid (world -8..8 mm on each axis):
// label 1 on its -x half, label 3 on its +x half.
std::shared_ptr<Volume> twoHalves() {
  return labelMap(glm::ivec3(32), glm::vec3(1.0f), {namedLabel(1, "left", kRed), namedLabel(3, "right", kBlue)},
                  [](int x, int y, int z) {
                    const bool in = x >= 8 && x < 24 && y >= 8 && y < 24 && z >= 8 && z < 24;
                    return !in ? 0 : x < 16 ? 1 : 3;
                  });
}

Camera lookingFrom(glm::vec3 eye) {
  Camera c;
  c.eye = eye;
  c.center = glm::vec3(0.0f);
  c.fovY = 12.0f;
  c.farPlane = 2000.0f;
  return c;
}

class LabelRendererGl : public ::testing::Test {
 protected:
  void SetUp() override {
    context_ = gl::createHeadlessContext();
    ctx_.gl = context_.get();
    ctx_.volumeTextures = &textures_;
  }
  void TearDown() override {
    net_.reset();
    textures_.clear();
  }
  void build(std::shared_ptr<const Volume> volume, int size) {
    net_ = std::make_unique<Network>();
    net_->add(std::make_unique<GivenLabels>(std::move(volume)), "source");
    renderer_ = static_cast<LabelRenderer*>(&net_->add(std::make_unique<LabelRenderer>(), "labels"));
    auto& canvas = static_cast<Canvas&>(net_->add(std::make_unique<Canvas>(), "canvas"));
    net_->connect("source.volume", "labels.volume");
    net_->connect("labels.image", "canvas.image");
    canvas.setSize({size, size});
    evaluator_ = std::make_unique<Evaluator>(*net_);
    set("shading", "none");
  }
  void set(const std::string& id, const nlohmann::json& value) {
    auto err = renderer_->property(id)->fromJson(value);
    ASSERT_FALSE(err.has_value()) << id << ": " << *err;
  }
  const Image& render() {
    evaluator_->evaluate(ctx_);
    EXPECT_TRUE(renderer_->status().isReady()) << renderer_->status().toString();
    static const Image kNone;
    const auto* out = static_cast<ImageOutport*>(renderer_->outport("image"));
    return out->data() ? *out->data() : kNone;
  }
  // Pixels per colour; fails on any pixel that is neither the background
  // nor exactly one of `colours` (opaque).
  std::map<int, int> countColours(const Image& image, const std::vector<glm::vec3>& colours) {
    std::map<int, int> counts;
    for (int y = 0; y < image.height(); ++y)
      for (int x = 0; x < image.width(); ++x) {
        const glm::vec4 c = image.color(x, y);
        if (c == glm::vec4(0.0f)) {
          EXPECT_EQ(image.depth(x, y), 1.0f) << x << "," << y;
          ++counts[-1];
          continue;
        }
        int which = -1;
        for (std::size_t i = 0; i < colours.size(); ++i)
          if (c == glm::vec4(colours[i], 1.0f)) which = static_cast<int>(i);
        EXPECT_GE(which, 0) << "pixel " << x << "," << y << " is (" << c.r << ", " << c.g << ", " << c.b << ", "
                            << c.a << "), no table colour";
        if (which < 0) return counts;
        EXPECT_LT(image.depth(x, y), 1.0f);
        ++counts[which];
      }
    return counts;
  }

  std::unique_ptr<gl::Context> context_;
  gl::VolumeTextures textures_;
  EvaluationContext ctx_;
  std::unique_ptr<Network> net_;
  std::unique_ptr<Evaluator> evaluator_;
  LabelRenderer* renderer_ = nullptr;
};

TEST_F(LabelRendererGl, EveryPixelIsATableColourOrBackgroundAlsoWhereLabelsMeet) {
  build(twoHalves(), 64);
  for (const glm::vec3 eye : {glm::vec3(0, 0, 200), glm::vec3(120, 90, 150), glm::vec3(-60, -150, -110)}) {
    set("camera", lookingFrom(eye));
    const auto counts = countColours(render(), {kRed, kBlue});
    EXPECT_GT(counts.count(0) ? counts.at(0) : 0, 200) << "red half, eye " << eye.x;
    EXPECT_GT(counts.count(1) ? counts.at(1) : 0, 200) << "blue half, eye " << eye.x;
    EXPECT_GT(counts.count(-1) ? counts.at(-1) : 0, 500) << "background around the block";
  }
  // From the front, the left half of the block is red and the right blue.
  set("camera", lookingFrom({0, 0, 200}));
  const Image& image = render();
  EXPECT_EQ(image.color(24, 32), glm::vec4(kRed, 1.0f));
  EXPECT_EQ(image.color(40, 32), glm::vec4(kBlue, 1.0f));
}

TEST_F(LabelRendererGl, FirstHitDepthIsTheRayCastersConvention) {
  build(twoHalves(), 63);  // odd: a pixel centre on the axis
  const Camera camera = lookingFrom({0, 0, 200});
  set("camera", camera);
  const Image& image = render();
  const glm::vec2 range = RayCaster::depthRange(camera, twoHalves()->modelToWorld());
  EXPECT_EQ(image.depthRange(), range);
  // The block's front face is at z = 8 mm: 192 mm from the eye on the axis.
  EXPECT_NEAR(image.worldDepth(image.depth(31, 31)), 192.0f, 1e-3f);
}

TEST_F(LabelRendererGl, HidingALabelRemovesItsColourAndShowsWhatItHid) {
  const auto heart = makeHeartLabels(48).step(0);
  const LabelTable& table = *heart->labels();
  std::vector<glm::vec3> colours;
  for (const Label& l : table.labels()) colours.push_back(glm::vec3(l.color));
  auto index = [&](const char* name) {
    for (std::size_t i = 0; i < table.size(); ++i)
      if (table.labels()[i].name == name) return static_cast<int>(i);
    return -1;
  };
  build(heart, 96);
  set("camera", lookingFrom({0, 0, 1800}));  // the 360 mm torso from the front
  auto counts = countColours(render(), colours);
  EXPECT_GT(counts[index("body")], 1000) << "the torso hides everything inside";
  EXPECT_EQ(counts[index("myocardium")], 0);

  set("label_settings", R"([{"label": "body", "visible": false}])");
  counts = countColours(render(), colours);
  EXPECT_EQ(counts[index("body")], 0) << "hidden";
  EXPECT_GT(counts[index("myocardium")], 50) << "the heart shows once the body is hidden";
  EXPECT_GT(counts[index("lung")], 50);

  set("label_settings", R"([{"label": "body", "visible": false}, {"label": "myocardium", "visible": false}])");
  counts = countColours(render(), colours);
  EXPECT_EQ(counts[index("myocardium")], 0) << "hidden";
  EXPECT_GT(counts[index("blood")], 50) << "the ventricles' blood shows without their walls";
}

TEST_F(LabelRendererGl, OpacityAndHighlightScaleTheLabelsExactly) {
  build(twoHalves(), 64);
  set("camera", lookingFrom({0, 0, 200}));
  set("label_settings", R"([{"label": 3, "opacity": 0.5}])");
  const Image& image = render();
  EXPECT_EQ(image.color(40, 32), glm::vec4(kBlue * 0.5f, 0.5f)) << "nothing behind the right half";
  EXPECT_EQ(image.color(24, 32), glm::vec4(kRed, 1.0f));
  // Highlighting the left half dims the right to context_opacity.
  set("label_settings", R"([{"label": "left", "highlight": true}])");
  set("context_opacity", 0.25);
  const Image& highlighted = render();
  EXPECT_EQ(highlighted.color(24, 32), glm::vec4(kRed, 1.0f));
  EXPECT_EQ(highlighted.color(40, 32), glm::vec4(kBlue * 0.25f, 0.25f));
}

TEST_F(LabelRendererGl, ShadingKeepsEachLabelsHueAndAVolumeWithoutLabelsIsRefused) {
  build(twoHalves(), 64);
  set("shading", "phong");
  set("camera", lookingFrom({120, 90, 150}));
  const Image& image = render();
  std::set<std::pair<float, float>> shades;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x)
      if (image.depth(x, y) < 1.0f) shades.insert({image.color(x, y).r, image.color(x, y).b});
  EXPECT_GE(shades.size(), 4u) << "faces facing the light differently are lit differently";

  net_ = std::make_unique<Network>();
  net_->add(std::make_unique<GivenLabels>(
                std::make_shared<Volume>(glm::ivec3(4), VoxelType::UInt8, std::vector<std::byte>(64))),
            "source");
  auto& renderer = net_->add(std::make_unique<LabelRenderer>(), "labels");
  auto& canvas = net_->add(std::make_unique<Canvas>(), "canvas");
  net_->connect("source.volume", "labels.volume");
  net_->connect("labels.image", "canvas.image");
  (void)canvas;
  Evaluator(*net_).evaluate(ctx_);
  EXPECT_THAT(renderer.status().toString(), HasSubstr("not a label map"));
}

TEST_F(LabelRendererGl, SixteenBitLabelsBeyond255KeepTheirOwnColours) {
  // uint16 values 7 and 300 (the second row of the colour table): both
  // halves in their colours, exactly.
  std::vector<std::uint16_t> values(static_cast<std::size_t>(32) * 32 * 32, 0);
  for (int z = 8; z < 24; ++z)
    for (int y = 8; y < 24; ++y)
      for (int x = 8; x < 24; ++x) values[(static_cast<std::size_t>(z) * 32 + y) * 32 + x] = x < 16 ? 7 : 300;
  std::vector<std::byte> bytes(values.size() * 2);
  std::memcpy(bytes.data(), values.data(), bytes.size());
  auto v = std::make_shared<Volume>(glm::ivec3(32), VoxelType::UInt16, std::move(bytes));
  v->setLabels(std::make_shared<const LabelTable>(
      std::vector<Label>{namedLabel(7, "seven", kRed), namedLabel(300, "three hundred", kBlue)}));
  build(v, 64);
  set("camera", lookingFrom({0, 0, 200}));
  const Image& image = render();
  EXPECT_EQ(image.color(24, 32), glm::vec4(kRed, 1.0f));
  EXPECT_EQ(image.color(40, 32), glm::vec4(kBlue, 1.0f));
  countColours(image, {kRed, kBlue});
}

TEST_F(LabelRendererGl, ThirtyTwoBitLabelsKeepTheirOwnColoursWhateverTheirValues) {
  // uint32 stripes along x: neighbouring values (65536, 65537; 4194302 and
  // the last) each in its own colour, exactly. With the last at 4194303 the
  // style texture indexes the values directly; from 4194304 (a float no
  // longer holds value / (2^32 - 1) exactly) up to 2^32 - 1, and for an
  // atlas's sparse ids, the map is drawn through its ranks.
  const std::vector<std::uint32_t> stripes{65536, 65537, 1000003, 4194302};
  const std::vector<glm::vec3> colours{{0.9f, 0.1f, 0.1f}, {0.1f, 0.9f, 0.1f}, {0.1f, 0.1f, 0.9f},
                                       {0.9f, 0.9f, 0.1f}, {0.1f, 0.9f, 0.9f}};
  auto make = [&](std::uint32_t last) {
    std::vector<std::uint32_t> values(static_cast<std::size_t>(32) * 32 * 32, 0);
    for (int z = 8; z < 24; ++z)
      for (int y = 8; y < 24; ++y)
        for (int x = 8; x < 23; ++x)
          values[(static_cast<std::size_t>(z) * 32 + y) * 32 + x] = x < 20 ? stripes[(x - 8) / 3] : last;
    std::vector<std::byte> bytes(values.size() * 4);
    std::memcpy(bytes.data(), values.data(), bytes.size());
    auto v = std::make_shared<Volume>(glm::ivec3(32), VoxelType::UInt32, std::move(bytes));
    std::vector<Label> table;
    for (std::size_t i = 0; i < stripes.size(); ++i) table.push_back(namedLabel(stripes[i], "stripe", colours[i]));
    table.push_back(namedLabel(last, "last stripe", colours.back()));
    // A label the table names but no voxel holds: no colour of its own in
    // the picture (drawn through ranks, it has no rank). (Named with the
    // last at 4194303, it would make the map need ranks.)
    if (last > 4194303u && last != 4000000000u) table.push_back(namedLabel(4000000000u, "absent", {1.0f, 1.0f, 1.0f}));
    v->setLabels(std::make_shared<const LabelTable>(std::move(table)));
    return v;
  };
  for (const std::uint32_t last : {4194303u, 4194304u, 4000000000u, 4294967295u}) {
    build(make(last), 96);
    set("camera", lookingFrom({0, 0, 200}));
    const auto counts = countColours(render(), colours);
    for (int i = 0; i < 5; ++i)
      EXPECT_GT(counts.count(i) ? counts.at(i) : 0, 40) << "stripe " << i << ", the last " << last;
    EXPECT_EQ(renderer_->drawsThroughRanks(), last > 4194303u) << last;
  }
}

// The silhouette's radius (pixels) from the image centre in `n` directions:
// where the covered pixels end.
std::vector<double> silhouetteRadii(const Image& image, int n) {
  std::vector<double> radii;
  const glm::dvec2 c(0.5 * image.width(), 0.5 * image.height());
  for (int k = 0; k < n; ++k) {
    const double a = 2.0 * 3.14159265358979 * (k + 0.5) / n;
    double r = 0.0;
    for (; r < 0.5 * image.width(); r += 0.25) {
      const glm::ivec2 p(glm::floor(c + r * glm::dvec2(std::cos(a), std::sin(a))));
      if (image.depth(p.x, p.y) == 1.0f) break;
    }
    radii.push_back(r);
  }
  return radii;
}

double spread(const std::vector<double>& v) {
  double mean = 0.0, sq = 0.0;
  for (double x : v) mean += x / v.size();
  for (double x : v) sq += (x - mean) * (x - mean) / v.size();
  return std::sqrt(sq);
}

TEST_F(LabelRendererGl, SmoothSurfacesAreRoundAndStillOnlyTableColours) {
  // A sphere of radius 7 voxels seen at about 14 pixels per voxel.
  const auto sphere = labelSphere(20, 7.0f);
  build(sphere, 256);
  set("camera", lookingFrom({30, 20, 120}));
  const std::vector<glm::vec3> colours{glm::vec3(sphere->labels()->labels()[0].color)};
  set("surface", "crisp");
  const Image crisp = render();
  set("surface", "smooth");
  const Image smooth = render();
  countColours(smooth, colours);  // fails on any pixel that is no table colour or background
  const auto crispRadii = silhouetteRadii(crisp, 90), smoothRadii = silhouetteRadii(smooth, 90);
  // Measured on llvmpipe: about 0.93 px against 1.69 px (a perfect circle
  // on this pixel grid and probe step would still spread about 0.3 px).
  EXPECT_LT(spread(smoothRadii), 0.65 * spread(crispRadii))
      << "smooth spread " << spread(smoothRadii) << " px, crisp " << spread(crispRadii) << " px";
  // Two labels meeting stay two colours, smooth or not, from an oblique view.
  build(twoHalves(), 64);
  set("surface", "smooth");
  set("camera", lookingFrom({120, 90, 150}));
  const auto counts = countColours(render(), {kRed, kBlue});
  EXPECT_GT(counts.count(0) ? counts.at(0) : 0, 200);
  EXPECT_GT(counts.count(1) ? counts.at(1) : 0, 200);
}

}  // namespace
}  // namespace voxflow::test

namespace voxflow::test {
namespace {

TEST_F(LabelRendererGl, SkippingEmptyBricksKeepsThePicture) {
  // The heart phantom's tissues (body hidden, so rays cross air, hidden
  // body and lungs before the organs), from three directions, flat and lit:
  // the walk that leaps over bricks with nothing drawn gives the walk's
  // picture, but for rays that graze a voxel edge.
  const auto heart = makeHeartLabels(64).step(0);
  build(heart, 96);
  set("label_settings", nlohmann::json::array({{{"label", "body"}, {"visible", false}}}));
  for (const char* shading : {"none", "phong"})
    for (glm::vec3 eye : {glm::vec3(0, 0, 600), glm::vec3(-400, 250, 380), glm::vec3(300, -500, -200)}) {
      set("shading", shading);
      set("camera", lookingFrom(eye));
      set("skip_empty_space", false);
      const Image walked = render();
      set("skip_empty_space", true);
      const Image& leapt = render();
      int differ = 0, drawn = 0;
      for (std::size_t i = 0; i < walked.colors().size(); ++i) {
        drawn += walked.colors()[i].a > 0.0f;
        differ += walked.colors()[i] != leapt.colors()[i] ||
                  std::abs(walked.depths()[i] - leapt.depths()[i]) > 1e-5f;
      }
      EXPECT_GT(drawn, 1000) << shading;  // the organs are in view
      // A grazing ray may enter a label one voxel earlier or later (2 of
      // about 4000 drawn pixels here): at most one in 500.
      EXPECT_LE(differ, drawn / 500) << shading << " from " << eye.x << "," << eye.y << "," << eye.z;
    }
}

TEST_F(LabelRendererGl, OverlappingLayersAreDrawnAtOnceEachLabelInItsLayer) {
  // The organ (layer 0) and the tumour inside it reaching out on +x (layer
  // 1), both label 1: label_volumes.h.
  const glm::vec3 organ(0.9f, 0.2f, 0.1f), tumour(0.1f, 0.8f, 0.2f);
  build(organWithTumour(), 64);
  // Crisp, and smooth: a surface per layer, each from its own layer's
  // occupancies. The same facts hold for both.
  for (const char* surface : {"crisp", "smooth"}) {
    set("surface", surface);
    set("label_settings", "[]");
    // From +x the tumour's bulge is in front of the organ; from -x the organ hides it.
    set("camera", lookingFrom({200, 0, 0}));
    auto counts = countColours(render(), {organ, tumour});
    EXPECT_GT(counts[0], 100) << surface << ": the organ around the bulge";
    EXPECT_GT(counts[1], 50) << surface << ": the tumour where it leaves the organ";
    EXPECT_EQ(render().color(32, 32), glm::vec4(tumour, 1.0f)) << surface;
    set("camera", lookingFrom({-200, 0, 0}));
    counts = countColours(render(), {organ, tumour});
    EXPECT_EQ(counts[1], 0) << surface << ": inside the opaque organ";
    // Hidden by its layer and value, the organ shows the tumour inside it.
    set("label_settings", R"([{"label": 1, "layer": 0, "visible": false}])");
    counts = countColours(render(), {organ, tumour});
    EXPECT_EQ(counts[0], 0) << surface;
    EXPECT_GT(counts[1], 50) << surface;
    EXPECT_EQ(render().color(32, 32), glm::vec4(tumour, 1.0f)) << surface;
    // Half see-through, the organ is composited over the tumour behind it: exactly.
    set("label_settings", R"([{"label": "organ", "opacity": 0.5}])");
    EXPECT_EQ(render().color(32, 32), glm::vec4(organ * 0.5f + 0.5f * tumour, 1.0f)) << surface;
  }
  // A value both layers use needs its layer.
  set("label_settings", R"([{"label": 1, "visible": false}])");
  evaluator_->evaluate(ctx_);
  EXPECT_THAT(renderer_->status().toString(), HasSubstr("give \"layer\" as well"));
}

TEST_F(LabelRendererGl, AnEmptySecondLayerDrawsTheOneLayerPictureExactly) {
  const auto one = twoHalves();
  const auto two = layeredLabelMap(glm::ivec3(32), 2, {namedLabel(1, "left", kRed), namedLabel(3, "right", kBlue)},
                                   [&](int x, int y, int z, int layer) {
                                     return layer == 0 ? static_cast<int>(one->valueAt(x, y, z)) : 0;
                                   });
  for (const char* surface : {"crisp", "smooth"})
    for (const char* shading : {"none", "phong"})
      for (const bool skip : {true, false}) {
        if (std::string(surface) == "smooth" && !skip) continue;  // skipping is crisp's
        auto picture = [&](const std::shared_ptr<Volume>& map) {
          build(map, 64);
          set("surface", surface);
          set("shading", shading);
          set("skip_empty_space", skip);
          set("camera", lookingFrom({120, 90, 150}));
          return render();
        };
        const Image a = picture(one);
        const Image b = picture(two);
        EXPECT_EQ(a.colors(), b.colors()) << surface << ", " << shading << (skip ? ", skipping" : "");
      }
}

}  // namespace
}  // namespace voxflow::test
