// The world in the window, rendered headless (OSMesa) and compared with screenshots/ (as
// tests/test_ui_screenshots.cpp; regenerate with SNAKESIM_UPDATE_SCREENSHOTS=1 and
// --gtest_filter='UiWorld*'): a world scenario (the peg field) with its contacts, and the obstacle tool with
// a selected obstacle and the drag's spring line.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>

#include "io/scenario_file.h"
#include "session/requests.h"
#include "session/scene.h"
#include "tests/screenshot_check.h"
#include "ui/headless/render.h"

namespace snakesim::ui {
namespace {

// Pixels of the drag line's yellow (255, 230, 90) in the image.
int WorldDragPixels(const Image& im) {
  int n = 0;
  for (std::size_t i = 0; i + 3 < im.rgba.size(); i += 4)
    if (im.rgba[i] > 230 && im.rgba[i + 1] > 205 && im.rgba[i + 1] < 250 && im.rgba[i + 2] < 130) ++n;
  return n;
}

TEST(UiWorldScreenshot, PegFieldAt12s) {
  Session s(LoadScenario(ResolveScenarioPath("peg_field")));
  UiState ui;
  RenderOptions o;
  o.at = 12.;
  std::string err;
  const Image im = RenderSession(s, ui, o, &err);
  ASSERT_FALSE(im.empty()) << err;
  EXPECT_GT(s.metrics().get("contact_time"), 0.) << "the pegs were touched by t = 12 s";
  testing::ExpectMatchesReference("world_peg_field_12s", im);
}

TEST(UiWorldScreenshot, ObstacleToolWithASelectedObstacleAndADrag) {
  Session s(LoadScenario(ResolveScenarioPath("default")));
  RequestQueue q;
  Obstacle circle;
  circle.type = Obstacle::Type::kCircle;
  circle.x = 0.45;
  circle.y = 0.12;
  circle.r = 0.06;
  Obstacle box;
  box.type = Obstacle::Type::kBox;
  box.x = 0.2;
  box.y = -0.3;
  box.w = 0.5;
  box.h = 0.06;
  q.post(AddObstacle{circle});
  q.post(AddObstacle{box});
  ApplyRequests(s, q);
  for (int k = 0; k < 2800; ++k) ASSERT_TRUE(s.step());
  Perturbation p;  // grabbed 0.2 s before the picture: the spring still stretched
  p.link = 6;
  p.target = Eigen::Vector2d(0.05, 0.4);
  q.post(SetDrag{p});
  ApplyRequests(s, q);
  UiState ui;
  ui.obstacle_tool = ObstacleTool::kCircle;
  ui.selected_obstacle = 0;
  RenderOptions o;
  o.at = 3.;
  o.open = {"scenario"};
  std::string err;
  const Image im = RenderSession(s, ui, o, &err);
  ASSERT_FALSE(im.empty()) << err;
  ASSERT_TRUE(s.drag());
  EXPECT_GT(WorldDragPixels(im), 100) << "the drag's line is drawn";
  testing::ExpectMatchesReference("world_obstacle_tool", im);
}

}  // namespace
}  // namespace snakesim::ui
