// The animation model: every interpolation (at keys and between them), the
// orbit camera, colours in linear RGB, transfer functions of different key
// counts, the network's time, and the "animation" section's JSON round trip.
#include <gtest/gtest.h>

#include <cmath>

#include "test_processors.h"
#include "voxflow/animation/animation.h"
#include "voxflow/animation/camera_interpolation.h"
#include "voxflow/animation/color_interpolation.h"
#include "voxflow/animation/easing.h"
#include "voxflow/animation/interpolation.h"
#include "voxflow/animation/transfer_function_blend.h"
#include "voxflow/workspace/workspace.h"

using namespace voxflow;
using namespace voxflow::animation;
using json = nlohmann::json;

namespace {

Track numberTrack(Interpolation interpolation, Easing easing = Easing::None) {
  Track t{"p.x", {}};
  for (int i = 0; i < 4; ++i) t.keys.push_back({static_cast<double>(i), json(10.0 * i), interpolation, easing});
  return t;
}

Camera cameraAt(glm::vec3 eye, glm::vec3 center = glm::vec3(0.0f)) {
  Camera c;
  c.eye = eye;
  c.center = center;
  c.up = {0.0f, 1.0f, 0.0f};
  return c;
}

}  // namespace

TEST(AnimationEasing, HitsTheEndsAndIsMonotone) {
  for (auto e : {Easing::None, Easing::In, Easing::Out, Easing::InOut}) {
    EXPECT_DOUBLE_EQ(ease(e, 0.0), 0.0);
    EXPECT_DOUBLE_EQ(ease(e, 1.0), 1.0);
    double last = 0.0;
    for (int i = 1; i <= 100; ++i) {
      const double v = ease(e, i / 100.0);
      EXPECT_GE(v, last);
      last = v;
    }
  }
  EXPECT_LT(ease(Easing::In, 0.25), 0.25);   // slow start
  EXPECT_GT(ease(Easing::Out, 0.25), 0.25);  // fast start
  EXPECT_DOUBLE_EQ(ease(Easing::InOut, 0.5), 0.5);
}

TEST(AnimationInterpolation, WeightsSumToOneAndPassThroughTheKeys) {
  for (auto i : {Interpolation::Step, Interpolation::Linear, Interpolation::CatmullRom})
    for (double u : {0.0, 0.3, 0.5, 1.0}) {
      auto w = interpolationWeights(i, u);
      EXPECT_NEAR(w[0] + w[1] + w[2] + w[3], 1.0, 1e-12);
    }
  auto at0 = interpolationWeights(Interpolation::CatmullRom, 0.0);
  auto at1 = interpolationWeights(Interpolation::CatmullRom, 1.0);
  EXPECT_NEAR(at0[1], 1.0, 1e-12);
  EXPECT_NEAR(at1[2], 1.0, 1e-12);
}

TEST(AnimationTrack, NumbersAtKeysAndBetween) {
  for (auto i : {Interpolation::Step, Interpolation::Linear, Interpolation::CatmullRom}) {
    auto t = numberTrack(i);
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(t.valueAt(k, ValueKind::Number).get<double>(), 10.0 * k, 1e-9);
    EXPECT_NEAR(t.valueAt(-1.0, ValueKind::Number).get<double>(), 0.0, 1e-9);  // held before the first key
    EXPECT_NEAR(t.valueAt(9.0, ValueKind::Number).get<double>(), 30.0, 1e-9);  // and after the last
  }
  EXPECT_NEAR(numberTrack(Interpolation::Step).valueAt(1.7, ValueKind::Number).get<double>(), 10.0, 1e-9);
  EXPECT_NEAR(numberTrack(Interpolation::Linear).valueAt(1.25, ValueKind::Number).get<double>(), 12.5, 1e-9);
  // Equally spaced values: Catmull-Rom moves uniformly, as linear does.
  EXPECT_NEAR(numberTrack(Interpolation::CatmullRom).valueAt(1.25, ValueKind::Number).get<double>(), 12.5, 1e-9);
  // But it is smooth, not piecewise linear, where the values bend.
  Track bend{"p.x", {{0, json(0.0), Interpolation::CatmullRom}, {1, json(10.0), Interpolation::CatmullRom},
                     {2, json(0.0), Interpolation::CatmullRom}}};
  EXPECT_NEAR(bend.valueAt(0.5, ValueKind::Number).get<double>(), 5.625, 1e-9);  // rounds the peak at t = 1
  // Catmull-Rom would overshoot 10 on the way into a plateau (10.625 half-way):
  // it stays within the keys, which the property accepted.
  Track plateau{"p.x", {{0, json(0.0), Interpolation::CatmullRom}, {1, json(10.0), Interpolation::CatmullRom},
                        {2, json(10.0), Interpolation::CatmullRom}}};
  for (int s = 0; s <= 20; ++s) EXPECT_LE(plateau.valueAt(1.0 + s / 20.0, ValueKind::Number).get<double>(), 10.0);
  EXPECT_LT(numberTrack(Interpolation::Linear, Easing::InOut).valueAt(1.25, ValueKind::Number).get<double>(), 12.5);
}

TEST(AnimationTrack, VectorsIntsAndDiscreteValues) {
  Track v{"p.v", {{0, json::array({0.0, 10.0}), Interpolation::Linear}, {2, json::array({1.0, 20.0})}}};
  EXPECT_EQ(v.valueAt(1.0, ValueKind::Number), json::array({0.5, 15.0}));
  Track i{"p.i", {{0, json(0)}, {1, json(3)}}};
  EXPECT_EQ(i.valueAt(0.5, ValueKind::Integer), json(2));  // 1.5 rounded away from zero
  Track option{"p.mode", {{0, json("dvr"), Interpolation::Step}, {1, json("mip"), Interpolation::Step}}};
  EXPECT_EQ(option.valueAt(0.99, ValueKind::Discrete), json("dvr"));
  EXPECT_EQ(option.valueAt(1.0, ValueKind::Discrete), json("mip"));
}

TEST(AnimationColor, BlendsInLinearRgb) {
  EXPECT_NEAR(srgbToLinear(linearToSrgb(0.3f)), 0.3f, 1e-6f);
  Track c{"p.color", {{0, json::array({0, 0, 0, 1})}, {1, json("#ffffff")}}};
  const json mid = c.valueAt(0.5, ValueKind::Color);
  // Half the light of white is sRGB 0.735, not 0.5 (which would be 21% of the light).
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(mid[k].get<float>(), linearToSrgb(0.5f), 1e-5f);
  EXPECT_NEAR(mid[3].get<float>(), 1.0f, 1e-6f);
  EXPECT_EQ(c.valueAt(1.0, ValueKind::Color), json("#ffffff"));  // a key's value is the key's own
  // Alpha blends as it is.
  Track a{"p.color", {{0, json::array({1, 0, 0, 0})}, {1, json::array({1, 0, 0, 1})}}};
  EXPECT_NEAR(a.valueAt(0.25, ValueKind::Color)[3].get<float>(), 0.25f, 1e-6f);
}

TEST(AnimationCamera, OrbitRoundTripsAndKeysAreHit) {
  const Camera c = cameraAt({100.0f, 50.0f, 200.0f}, {10.0f, 0.0f, 0.0f});
  const Camera back = fromOrbit(toOrbit(c));
  EXPECT_NEAR(glm::length(back.eye - c.eye), 0.0f, 1e-3f);
  EXPECT_NEAR(glm::length(back.center - c.center), 0.0f, 1e-4f);
  EXPECT_NEAR(glm::dot(glm::normalize(back.up), glm::normalize(c.up - glm::dot(c.up, c.forward()) * c.forward())),
              1.0f, 1e-5f);
  const std::array<Camera, 4> cams{cameraAt({0, 0, 300}), cameraAt({0, 0, 300}), cameraAt({300, 0, 0}),
                                   cameraAt({0, 0, -300})};
  for (auto i : {Interpolation::Linear, Interpolation::CatmullRom}) {
    EXPECT_NEAR(glm::length(interpolateCameras(cams, i, 0.0).eye - cams[1].eye), 0.0f, 1e-3f);
    EXPECT_NEAR(glm::length(interpolateCameras(cams, i, 1.0).eye - cams[2].eye), 0.0f, 1e-3f);
  }
}

TEST(AnimationCamera, TurnsOnTheSphereWithUnitQuaternions) {
  const std::array<Camera, 4> cams{cameraAt({0, 0, 300}), cameraAt({0, 0, 300}), cameraAt({300, 0, 0}),
                                   cameraAt({0, 0, -300})};
  for (auto i : {Interpolation::Linear, Interpolation::CatmullRom})
    for (int s = 0; s <= 10; ++s) {
      const Camera c = interpolateCameras(cams, i, s / 10.0);
      EXPECT_NEAR(glm::length(c.eye - c.center), 300.0f, 1e-2f);  // never cuts through the object
      EXPECT_NEAR(glm::length(glm::dquat(toOrbit(c).orientation)), 1.0, 1e-9);
      EXPECT_NEAR(c.eye.y, 0.0f, 1e-2f);
    }
  // Half-way between a view from +z and one from +x is the view from the diagonal.
  const Camera mid = interpolateCameras(cams, Interpolation::Linear, 0.5);
  EXPECT_NEAR(mid.eye.x, mid.eye.z, 1e-2f);
}

TEST(AnimationCamera, DistanceIsLogarithmicAndMonotone) {
  const std::array<Camera, 4> cams{cameraAt({0, 0, 100}), cameraAt({0, 0, 100}), cameraAt({0, 0, 400}),
                                   cameraAt({0, 0, 400})};
  EXPECT_NEAR(interpolateCameras(cams, Interpolation::Linear, 0.5).eye.z, 200.0f, 1e-2f);
  for (auto i : {Interpolation::Linear, Interpolation::CatmullRom}) {
    float last = 0.0f;
    for (int s = 0; s <= 20; ++s) {
      const float d = glm::length(interpolateCameras(cams, i, s / 20.0).eye);
      EXPECT_GE(d, last - 1e-3f);
      last = d;
    }
  }
}

TEST(AnimationCamera, FocalPointMovesLinearly) {
  const std::array<Camera, 4> cams{cameraAt({0, 0, 300}), cameraAt({0, 0, 300}), cameraAt({100, 0, 300}, {100, 0, 0}),
                                   cameraAt({100, 0, 300}, {100, 0, 0})};
  const Camera mid = interpolateCameras(cams, Interpolation::Linear, 0.5);
  EXPECT_NEAR(mid.center.x, 50.0f, 1e-3f);
  EXPECT_NEAR(mid.eye.x, 50.0f, 1e-2f);
}

TEST(AnimationTransferFunction, BlendsFunctionsOfDifferentKeyCounts) {
  const TransferFunction a({{0.0f, {0, 0, 0, 0}}, {1.0f, {1, 1, 1, 1}}});
  const TransferFunction b({{0.0f, {1, 0, 0, 0}}, {0.3f, {1, 0, 0, 0.5f}}, {0.7f, {0, 0, 1, 0.2f}}});
  EXPECT_EQ(commonPositions({&a, &b, nullptr, nullptr}).size(), 4u);
  const TransferFunction half = blendTransferFunctions({&a, &a, &b, &b}, interpolationWeights(Interpolation::Linear, 0.5));
  for (float x : {0.0f, 0.15f, 0.3f, 0.5f, 0.7f, 0.85f, 1.0f}) {
    const glm::vec4 expected = 0.5f * (a.evaluate(x) + b.evaluate(x));
    EXPECT_NEAR(glm::length(half.evaluate(x) - expected), 0.0f, 1e-5f) << "at " << x;
  }
  const TransferFunction whole = blendTransferFunctions({&a, &a, &b, &b}, interpolationWeights(Interpolation::Linear, 1.0));
  for (float x : {0.0f, 0.2f, 0.3f, 0.9f}) EXPECT_NEAR(glm::length(whole.evaluate(x) - b.evaluate(x)), 0.0f, 1e-6f);
  // Through a track, with a preset name as a key's value.
  Track t{"r.tf", {{0, json(a)}, {1, json("hot")}}};
  const auto at1 = t.valueAt(1.0, ValueKind::TransferFunction).get<TransferFunction>();
  EXPECT_EQ(at1, TransferFunction::preset("hot"));
  EXPECT_NO_THROW((void)t.valueAt(0.5, ValueKind::TransferFunction).get<TransferFunction>());
}

TEST(AnimationClock, FramesExcludeTheEnd) {
  AnimationClock c{2.0, 12.5};
  EXPECT_EQ(c.frameCount(), 25);
  EXPECT_DOUBLE_EQ(c.timeOfFrame(5), 0.4);
  EXPECT_EQ((AnimationClock{2.0, 29.97}).frameCount(), 60);
}

TEST(AnimationNetworkTime, FramesPerStepWrapAndSnappedKeys) {
  NetworkTimeTrack t;
  t.framesPerStep = 2;
  t.steps = 3;
  AnimationClock clock{10.0, 10.0};
  std::vector<int> steps;
  for (int f = 0; f < 8; ++f) steps.push_back(t.stepAt(f, clock));
  EXPECT_EQ(steps, (std::vector<int>{0, 0, 1, 1, 2, 2, 0, 0}));
  NetworkTimeTrack k;
  k.keys = {{0.0, json(0)}, {1.0, json(4)}};
  EXPECT_EQ(k.stepAt(0, clock), 0);
  EXPECT_EQ(k.stepAt(4, clock), 2);  // 1.6 snaps to 2
  EXPECT_EQ(k.stepAt(20, clock), 4);
}

namespace {

const char* kAnimated = R"({
  "format": "voxflow-workspace", "version": 3,
  "processors": [
    {"id": "src", "type": "NumberSource", "properties": {"value": 5}},
    {"id": "other", "type": "NumberSource"},
    {"id": "add", "type": "AddNumbers"},
    {"id": "clicks", "type": "ClickCounter"},
    {"id": "sink", "type": "NumberSink"}
  ],
  "connections": [["src.value", "add.a"], ["other.value", "add.b"], ["add.sum", "sink.in"]],
  "links": [{"from": "src.value", "to": "other.value"}],
  "animation": {"duration": 2, "fps": 10,
    "tracks": [
      {"target": "src.value", "keys": [{"time": 0, "value": 0}, {"time": 2, "value": 20, "interpolation": "step"}]},
      {"target": "add.offset", "keys": [{"time": 0, "value": -2.0, "easing": "in-out"}, {"time": 1, "value": 2.0}]},
      {"target": "sink.label", "keys": [{"time": 0, "value": "a", "interpolation": "step"}, {"time": 1, "value": "b", "interpolation": "step"}]},
      {"target": "clicks.camera", "keys": [
        {"time": 0, "value": {"eye": [0, 0, 300], "center": [0, 0, 0], "up": [0, 1, 0], "fov": 30}, "interpolation": "catmull-rom"},
        {"time": 2, "value": {"eye": [300, 0, 0], "center": [0, 0, 0], "up": [0, 1, 0], "fov": 30}}]}
    ]}
})";

ProcessorRegistry registry() {
  ProcessorRegistry r;
  test::registerTestProcessors(r);
  return r;
}

std::string problemsText(const LoadedWorkspace& w) {
  std::string s;
  for (const auto& p : w.problems) s += p.toString() + "\n";
  return s;
}

bool anyProblem(const LoadedWorkspace& w, const std::string& text) {
  return problemsText(w).find(text) != std::string::npos;
}

}  // namespace

TEST(AnimationWorkspace, SectionRoundTrips) {
  auto r = registry();
  auto w = workspaceFromText(kAnimated, r);
  ASSERT_TRUE(w.ok()) << problemsText(w);
  ASSERT_TRUE(w.animation);
  EXPECT_EQ(w.animation->tracks.size(), 4u);
  EXPECT_EQ(w.animation->clock.frameCount(), 20);
  const std::string saved = workspaceToText(*w.network, r, {}, &*w.animation);
  auto again = workspaceFromText(saved, r);
  ASSERT_TRUE(again.ok()) << problemsText(again);
  ASSERT_TRUE(again.animation);
  EXPECT_EQ(*again.animation, *w.animation);
  EXPECT_EQ(workspaceToText(*again.network, r, {}, &*again.animation), saved);
  // A workspace without an animation saves none.
  EXPECT_FALSE(json::parse(workspaceToText(*w.network, r)).contains("animation"));
}

TEST(AnimationWorkspace, AFrameSetsTheTracksThroughLinks) {
  auto r = registry();
  auto w = workspaceFromText(kAnimated, r);
  ASSERT_TRUE(w.ok()) << problemsText(w);
  applyAnimationFrame(*w.animation, *w.network, 5);  // t = 0.5 s
  EXPECT_EQ(w.network->findProperty("src.value")->toJson(), json(5));
  EXPECT_EQ(w.network->findProperty("other.value")->toJson(), json(5));  // the link followed
  EXPECT_NEAR(w.network->findProperty("add.offset")->toJson().get<double>(), 0.0, 1e-6);
  EXPECT_EQ(w.network->findProperty("sink.label")->toJson(), json("a"));
  applyAnimationFrame(*w.animation, *w.network, 10);  // t = 1 s
  EXPECT_EQ(w.network->findProperty("sink.label")->toJson(), json("b"));
  const auto cam = w.network->findProperty("clicks.camera")->toJson().get<Camera>();
  EXPECT_NEAR(glm::length(cam.eye), 300.0f, 0.1f);
  EXPECT_NEAR(cam.eye.x, cam.eye.z, 0.1f);
}

TEST(AnimationWorkspace, ProblemsNameTheTrackAndKey) {
  auto r = registry();
  json j = json::parse(kAnimated);
  auto& tracks = j["animation"]["tracks"];
  tracks[0]["keys"][1]["value"] = 1000;                    // outside the int's range
  tracks[1]["keys"][0]["interpolation"] = "cubic";         // no such interpolation
  tracks[2]["keys"][0]["interpolation"] = "linear";        // a string only steps
  tracks.push_back({{"target", "nosuch.value"}, {"keys", json::array()}});
  j["animation"]["fps"] = -1;
  {
    json huge = json::parse(kAnimated);
    huge["animation"]["duration"] = 1e300;
    huge["animation"]["fps"] = 1000;
    EXPECT_TRUE(anyProblem(workspaceFromText(huge.dump(), r), "/animation/duration: duration times fps is more than"));
  }
  j["animation"]["time"] = {{"frames_per_step", 2}};       // nothing drives time here
  auto w = workspaceFromText(j.dump(), r);
  const std::string text = problemsText(w);
  EXPECT_NE(text.find("/animation/tracks/0/keys/1/value (track 'src.value')"), std::string::npos) << text;
  EXPECT_NE(text.find("/animation/tracks/1/keys/0/interpolation: \"cubic\" is not an interpolation"), std::string::npos) << text;
  EXPECT_NE(text.find("/animation/tracks/2/keys/0/interpolation (track 'sink.label'): a string property can only step"),
            std::string::npos) << text;
  EXPECT_NE(text.find("/animation/tracks/4/target: no processor 'nosuch'"), std::string::npos) << text;
  EXPECT_NE(text.find("/animation/fps: fps must be a positive number"), std::string::npos) << text;
  EXPECT_NE(text.find("/animation/time: animates the network's time, but nothing drives time"), std::string::npos) << text;
  // Checking a key's value put the property back as it was.
  EXPECT_EQ(w.network->findProperty("src.value")->toJson(), json(5));
}
