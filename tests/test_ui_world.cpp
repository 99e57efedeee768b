// The world in the window, rendered headless (OSMesa) and compared with screenshots/ (as
// tests/test_ui_screenshots.cpp; regenerate with SNAKESIM_UPDATE_GOLDEN=1 and
// --gtest_filter='UiWorld*'): the world scenarios (the peg field, the wall holding the head, the robot inside
// the corridor) with their contacts, and the obstacle tool with a selected obstacle and the drag's spring
// line.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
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

// The session rendered headless at `at` seconds (empty, the error reported, if it could not be).
Image WorldRenderAt(Session& s, double at) {
  UiState ui;
  RenderOptions o;
  o.at = at;
  std::string err;
  Image im = RenderSession(s, ui, o, &err);
  EXPECT_FALSE(im.empty()) << err;
  return im;
}

TEST(UiWorldScreenshot, PegFieldAt12s) {
  Session s(LoadScenario(ResolveScenarioPath("peg_field")));
  const Image im = WorldRenderAt(s, 12.);
  ASSERT_FALSE(im.empty());
  EXPECT_GT(s.metrics().get("contact_time"), 0.) << "the pegs were touched by t = 12 s";
  testing::ExpectMatchesReference("world_peg_field_12s", im);
}

TEST(UiWorldScreenshot, WallAt25sHoldsTheHead) {
  // The wall's face is at x = 1.5 m; the reference (0.1 m/s along +x) is at 2.5 m by then.
  Session s(LoadScenario(ResolveScenarioPath("world/wall")));
  const Image im = WorldRenderAt(s, 25.);
  ASSERT_FALSE(im.empty());
  EXPECT_GT(s.metrics().get("contact_time"), 5.) << "the head has been at the wall for seconds";
  const TraceRow& row = s.sim().last_row();
  EXPECT_GT(row.x.q(0), 1.4) << "the head is at the wall";
  EXPECT_LT(row.x.q(0), 1.5) << "the head is held in front of the wall";
  EXPECT_GT(row.ref.w(0) - row.x.q(0), 0.8) << "the reference has moved on";
  testing::ExpectMatchesReference("world_wall_25s", im);
}

TEST(UiWorldScreenshot, CorridorAt13sHasTheRobotInsideAgainstAWall) {
  // The walls' inner faces are at y = ±0.175 m (0.05 m thick boxes at ±0.2 m), from x = −1 m to 4 m; at
  // t = 13.3 s the body wave presses link 5 against a wall.
  Session s(LoadScenario(ResolveScenarioPath("world/corridor")));
  const Image im = WorldRenderAt(s, 13.3);
  ASSERT_FALSE(im.empty());
  const SnakeGeometry g = SnakeGeometryOf(s.scenario().robot, s.sim().true_state());
  const Eigen::VectorXd& contact = s.sim().last_row().contact_force;
  ASSERT_EQ(contact.size(), static_cast<Eigen::Index>(g.links.size()));
  int against_a_wall = 0;
  for (std::size_t i = 0; i < g.links.size(); ++i) {
    double y = 0.;
    for (const Eigen::Vector2d& p : {g.links[i].head, g.links[i].tail}) {
      EXPECT_LT(std::abs(p.y()), 0.175) << "link " << i + 1 << " is inside the corridor";
      EXPECT_GT(p.x(), -1.) << "link " << i + 1 << " is inside the corridor";
      y = std::max(y, std::abs(p.y()));
    }
    // A link within its half width (and a margin) of a wall's face, with a contact force.
    if (contact(static_cast<Eigen::Index>(i)) > 0. && y > 0.175 - 0.05) ++against_a_wall;
  }
  EXPECT_GE(against_a_wall, 1) << "a link is pressed against a wall at t = 13.3 s";
  testing::ExpectMatchesReference("world_corridor_13s", im);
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
