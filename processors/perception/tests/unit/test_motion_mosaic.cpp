// ImageMosaic: grid layout, the size it asks of each input, and mouse
// events routed to the cell under the cursor in the cell's coordinates.
#include <gtest/gtest.h>

#include "base/image_mosaic/image_mosaic.h"
#include "perception/tests/unit/test_motion_helpers.h"
#include "voxflow/graph/evaluator.h"
#include "voxflow/graph/event.h"

using namespace voxflow;
using namespace voxflow::motion_test;

TEST(MosaicLayout, GridCellsAndPositions) {
  const MosaicLayout l = mosaicLayout({300, 200}, 5, 0, 2);
  EXPECT_EQ(l.columns, 3);
  EXPECT_EQ(l.rows, 2);
  EXPECT_EQ(l.cell, glm::ivec2(98, 99));
  EXPECT_EQ(l.origin(0), glm::ivec2(0, 0));
  EXPECT_EQ(l.origin(2), glm::ivec2(200, 0));
  EXPECT_EQ(l.origin(4), glm::ivec2(100, 101));
  EXPECT_EQ(l.cellAt({10, 10}), 0);
  EXPECT_EQ(l.cellAt({97.9f, 98.9f}), 0);
  EXPECT_EQ(l.cellAt({98.5f, 10}), std::nullopt);  // spacing
  EXPECT_EQ(l.cellAt({150, 150}), 4);
  EXPECT_EQ(l.cellAt({250, 150}), std::nullopt);  // the empty sixth cell
  EXPECT_EQ(l.cellAt({-1, 5}), std::nullopt);
  EXPECT_EQ(l.cellAt({299, 5}), std::nullopt);  // right of the last full cell (3 * 98 + 2 * 2 = 298)
  const MosaicLayout fixed = mosaicLayout({400, 100}, 4, 4, 0);
  EXPECT_EQ(fixed.columns, 4);
  EXPECT_EQ(fixed.rows, 1);
  EXPECT_EQ(fixed.cell, glm::ivec2(100, 100));
  EXPECT_EQ(mosaicLayout({100, 100}, 2, 8, 0).columns, 2);  // never more columns than images
}

namespace {

struct Grid {
  Network net;
  std::vector<ImageSource*> sources;
  ImageMosaic& mosaic = add<ImageMosaic>(net, "mosaic");
  Canvas& canvas = add<Canvas>(net, "canvas");
  Evaluator evaluator{net};
  EvaluationContext ctx;
  explicit Grid(int n) {
    for (int i = 0; i < n; ++i) {
      auto& s = add<ImageSource>(net, "img" + std::to_string(i));
      s.fill = glm::vec4(0.1f * (i + 1), 0.0f, 0.0f, 1.0f);
      sources.push_back(&s);
      net.connect("img" + std::to_string(i) + ".image", "mosaic.images");
    }
    net.connect("mosaic.image", "canvas.image");
    set(net, "mosaic.spacing", 2);
    set(net, "mosaic.background", {0, 0, 1, 1});
    canvas.setSize({202, 102});
  }
};

}  // namespace

TEST(ImageMosaic, AsksEachInputForItsCellAndPlacesThemInConnectionOrder) {
  Grid g(4);
  g.evaluator.evaluate(g.ctx);
  const auto img = g.canvas.image();
  ASSERT_TRUE(img);
  EXPECT_EQ(img->size(), glm::ivec2(202, 102));
  for (auto* s : g.sources) EXPECT_EQ(s->lastRequest, glm::ivec2(100, 50));
  const MosaicLayout l = g.mosaic.layout({202, 102});
  for (int i = 0; i < 4; ++i) {
    const glm::ivec2 o = l.origin(i);
    EXPECT_EQ(img->color(o.x, o.y), g.sources[i]->fill);
    EXPECT_EQ(img->color(o.x + 99, o.y + 49), g.sources[i]->fill);
    EXPECT_EQ(img->depth(o.x + 50, o.y + 20), 0.5f);
  }
  EXPECT_EQ(img->color(100, 10), glm::vec4(0, 0, 1, 1));  // spacing
  EXPECT_EQ(img->color(10, 50), glm::vec4(0, 0, 1, 1));
  // Resizing the canvas re-requests every input.
  g.canvas.setSize({402, 202});
  g.evaluator.evaluate(g.ctx);
  for (auto* s : g.sources) EXPECT_EQ(s->lastRequest, glm::ivec2(200, 100));
  // Three columns: 2 rows, the last row half empty.
  set(g.net, "mosaic.columns", 3);
  g.evaluator.evaluate(g.ctx);
  for (auto* s : g.sources) EXPECT_EQ(s->lastRequest, glm::ivec2((402 - 4) / 3, 100));
}

TEST(ImageMosaic, ScalesInputsOfAnotherSizeToFitTheirCell) {
  Grid g(2);
  auto fixed = std::make_shared<Image>(10, 20, glm::vec4(0, 1, 0, 1));
  g.sources[0]->fixed = fixed;  // 10x20 into a 100x100 cell: 50x100, centred
  g.canvas.setSize({202, 100});
  g.evaluator.evaluate(g.ctx);
  const auto img = g.canvas.image();
  EXPECT_EQ(img->color(24, 50), glm::vec4(0, 0, 1, 1));
  EXPECT_EQ(img->color(25, 50), glm::vec4(0, 1, 0, 1));
  EXPECT_EQ(img->color(50, 50), glm::vec4(0, 1, 0, 1));
  EXPECT_EQ(img->color(74, 99), glm::vec4(0, 1, 0, 1));
  EXPECT_EQ(img->color(76, 50), glm::vec4(0, 0, 1, 1));
}

TEST(ImageMosaic, RoutesMouseEventsToTheCellUnderTheCursorInItsCoordinates) {
  Grid g(4);
  g.evaluator.evaluate(g.ctx);
  const glm::ivec2 view(202, 102);
  auto send = [&](MouseEvent::Action a, glm::vec2 p) {
    MouseEvent e(a, p, view, MouseButton::Left);
    g.canvas.propagateEvent(e);
  };
  send(MouseEvent::Action::Move, {150, 75});  // cell 3 (bottom right) at (48, 23)
  ASSERT_EQ(g.sources[3]->events.size(), 1u);
  EXPECT_EQ(g.sources[3]->events[0].first, glm::vec2(48, 23));
  EXPECT_EQ(g.sources[3]->events[0].second, glm::ivec2(100, 50));
  for (int i : {0, 1, 2}) EXPECT_TRUE(g.sources[i]->events.empty());
  send(MouseEvent::Action::Move, {101, 75});  // the spacing: nobody
  EXPECT_EQ(g.sources[3]->events.size(), 1u);
  EXPECT_TRUE(g.sources[2]->events.empty());
  // A drag that starts in cell 0 stays with it, even beyond the cell.
  send(MouseEvent::Action::Press, {10, 10});
  send(MouseEvent::Action::Move, {130, 20});
  send(MouseEvent::Action::Release, {130, 20});
  ASSERT_EQ(g.sources[0]->events.size(), 3u);
  EXPECT_EQ(g.sources[0]->events[1].first, glm::vec2(130, 20));
  EXPECT_TRUE(g.sources[1]->events.empty());
  // After the release, the cell under the cursor gets events again.
  send(MouseEvent::Action::Move, {130, 20});
  EXPECT_EQ(g.sources[1]->events.size(), 1u);
  EXPECT_EQ(g.sources[1]->events[0].first, glm::vec2(28, 20));
}
