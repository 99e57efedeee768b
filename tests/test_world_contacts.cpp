// Contacts in the Box2D world (sim/world.h, sim/box2d_plant.h): links against obstacles and against each
// other, the contact force they report, and the scenario keys that describe the world.
//
// Momentum check: with every ground friction coefficient 0 and no joint torque, the only external force on
// the robot is the contact force, so a straight robot moving at v0 straight at a wall loses its momentum
// n m v0 to the wall: Σ_steps Σ_i ‖F_i‖ dt = n m v0 (restitution 0, all impulses along the wall's normal).
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "io/input_error.h"
#include "io/scenario_file.h"
#include "sim/box2d_plant.h"
#include "sim/factories.h"
#include "sim/metrics.h"
#include "sim/simulation.h"
#include "sim/snake_model.h"
#include "tests/test_support.h"

namespace snakesim {
namespace {

constexpr double kWorldDt = 1e-3;

FrictionParams WorldNoFriction() {
  FrictionParams f;
  f.c_t = f.c_n = f.c_theta = 0.;
  f.mu_t = f.mu_n = 0.;
  return f;
}

ActuatorCommand WorldZeroTorque(int n) {
  ActuatorCommand c;
  c.tau = Eigen::VectorXd::Zero(n - 1);
  return c;
}

// The smallest distance between the centres of two links i, j with |i − j| >= 2.
double WorldMinNonAdjacentDistance(const RobotParams& r, const State& s) {
  const SnakeModel model(r, FrictionParams{});
  const std::vector<LinkPose> links = model.links(s);
  double d = 1e9;
  for (size_t i = 0; i < links.size(); ++i)
    for (size_t j = i + 2; j < links.size(); ++j) d = std::min(d, (links[i].p - links[j].p).norm());
  return d;
}

TEST(WorldContacts, WallTakesTheMomentumOfAStraightRobot) {
  const RobotParams r = test::Robot(6);
  PlantOptions o;
  o.world.obstacles.push_back({Obstacle::Type::kBox, 0.5, 0., 0.1, 0.1, 2., 0.});  // wall x ∈ [0.45, 0.55]
  Box2dPlant plant(r, WorldNoFriction(), o);
  State s(r.n);  // head at x = 0.3 facing +x, moving at v0 along +x
  const double v0 = 0.5;
  s.q << 0.3, 0., 0., Eigen::VectorXd::Zero(r.n - 1);
  s.qd(0) = v0;
  plant.reset(s);
  double impulse = 0., t_first = -1., x_max = 0.;
  for (int k = 0; k < 1000; ++k) {
    plant.step(WorldZeroTorque(r.n), kWorldDt);
    impulse += plant.contact_force().sum() * kWorldDt;
    if (t_first < 0. && plant.contact_force().sum() > 0.) t_first = (k + 1) * kWorldDt;
    x_max = std::max(x_max, plant.state().q(0));
  }
  // The mean velocity of the links' centres of mass after the impact (no friction: it stays).
  const SnakeModel model(r, FrictionParams{});
  double v_cm = 0.;
  for (const LinkPose& l : model.links(plant.state())) v_cm += l.v.x() / r.n;
  // The head link's front reaches the wall's face (less Box2D's polygon skin of 0.01 m) after ~0.28 s and
  // never goes beyond it; the chain comes away slower than it came (restitution 0).
  EXPECT_NEAR(t_first, (0.44 - 0.3) / v0, 0.02);
  EXPECT_LT(x_max, 0.451);
  EXPECT_LT(std::abs(v_cm), 0.2 * v0);
  // Momentum: the contact impulses (all along the wall's normal) are the change of the chain's momentum.
  EXPECT_NEAR(impulse, r.n * r.m * (v0 - v_cm), 0.02 * r.n * r.m * v0);
}

TEST(WorldContacts, ZeroWithoutObstaclesAndOnTheModelPlant) {
  const RobotParams r = test::Robot(5);
  for (PlantType type : {PlantType::kBox2d, PlantType::kModel}) {
    PlantOptions o;
    o.type = type;
    std::unique_ptr<Plant> p = MakePlant(o, r, FrictionParams{});
    State s(r.n);
    s.qd(0) = 0.2;
    p->reset(s);
    for (int k = 0; k < 100; ++k) p->step(WorldZeroTorque(r.n), kWorldDt);
    ASSERT_EQ(p->contact_force().size(), r.n);
    EXPECT_EQ(p->contact_force().maxCoeff(), 0.) << ToString(type);
  }
}

// Joint PD control towards φ_i = 1 rad on every joint coils the body: 9 joints × 1 rad is more than a full
// turn, so without self-collision the coil passes through itself; with it, non-adjacent links stay about a
// link width apart and touch.
double WorldCurlMinDistance(bool self_collision, double* max_contact) {
  const RobotParams r = test::Robot(10);
  PlantOptions o;
  o.box2d.self_collision = self_collision;
  Box2dPlant plant(r, FrictionParams{}, o);
  plant.reset(State(r.n));
  ActuatorCommand c;
  double dmin = 1e9;
  *max_contact = 0.;
  for (int k = 0; k < 4000; ++k) {
    const State x = plant.state();
    c.tau = 0.5 * (Eigen::VectorXd::Ones(r.n - 1) - x.q.tail(r.n - 1)) - 0.05 * x.qd.tail(r.n - 1);
    plant.step(c, kWorldDt);
    dmin = std::min(dmin, WorldMinNonAdjacentDistance(r, plant.state()));
    *max_contact = std::max(*max_contact, plant.contact_force().maxCoeff());
  }
  return dmin;
}

TEST(WorldContacts, SelfCollisionKeepsLinksApart) {
  double f_off = 0., f_on = 0.;
  const double d_off = WorldCurlMinDistance(false, &f_off);
  const double d_on = WorldCurlMinDistance(true, &f_on);
  const double width = Box2dOptions{}.link_width;
  EXPECT_LT(d_off, 0.5 * width) << "the spiral should pass through itself without self-collision";
  EXPECT_EQ(f_off, 0.);
  EXPECT_GT(d_on, 0.9 * width);
  EXPECT_GT(f_on, 0.);
}

TEST(WorldContacts, CircleObstacleIsNotPenetrated) {
  const RobotParams r = test::Robot(4);
  PlantOptions o;
  Obstacle peg;
  peg.type = Obstacle::Type::kCircle;
  peg.x = 0.6;
  peg.y = 0.;
  peg.r = 0.05;
  o.world.obstacles.push_back(peg);
  Box2dPlant plant(r, WorldNoFriction(), o);
  State s(r.n);
  s.q(0) = 0.3;
  s.qd(0) = 0.4;
  plant.reset(s);
  for (int k = 0; k < 2000; ++k) plant.step(WorldZeroTorque(r.n), kWorldDt);
  const SnakeModel model(r, FrictionParams{});
  for (const LinkPose& l : model.links(plant.state())) {
    // The head link's box (half width 0.02) never reaches into the peg: its centre stays beyond r + l·0 …
    // at least the box's half width from the peg's rim along the axis the robot moved on.
    EXPECT_GT((l.p - Eigen::Vector2d(peg.x, peg.y)).norm(), peg.r + 0.5 * o.box2d.link_width - 0.01);
  }
}

nlohmann::json WorldDoc() {
  return nlohmann::json::parse(R"({
    "duration": 2, "robot": {"n": 6}, "controller": {"type": "gait"},
    "world": {"contact_friction": 0.5, "obstacles": [
      {"type": "circle", "x": 1, "y": 2, "r": 0.1},
      {"type": "box", "x": -1, "y": 0, "w": 3, "h": 0.1, "angle": 0.5}]}})");
}

TEST(WorldScenario, ParsesObstacles) {
  const Scenario s = ParseScenario(WorldDoc(), "w.json");
  ASSERT_EQ(s.plant.world.obstacles.size(), 2u);
  EXPECT_EQ(s.plant.world.contact_friction, 0.5);
  EXPECT_EQ(s.plant.world.obstacles[0].type, Obstacle::Type::kCircle);
  EXPECT_EQ(s.plant.world.obstacles[0].r, 0.1);
  EXPECT_EQ(s.plant.world.obstacles[1].type, Obstacle::Type::kBox);
  EXPECT_EQ(s.plant.world.obstacles[1].angle, 0.5);
  EXPECT_TRUE(s.plant.box2d.self_collision);  // new scenarios: on
}

void ExpectWorldError(nlohmann::json doc, const std::string& needle) {
  try {
    ParseScenario(doc, "w.json");
    ADD_FAILURE() << "accepted; expected an error with: " << needle;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("w.json"), std::string::npos) << e.what();
  }
}

TEST(WorldScenario, RefusesBadObstacles) {
  nlohmann::json d = WorldDoc();
  d["plant"] = {{"type", "model"}};
  ExpectWorldError(d, "model plant has no contacts");
  d = WorldDoc();
  d["world"]["obstacles"][0]["r"] = -1;
  ExpectWorldError(d, "world.obstacles[0].r");
  d = WorldDoc();
  d["world"]["obstacles"][1].erase("h");
  ExpectWorldError(d, "h");
  d = WorldDoc();
  d["world"]["obstacles"][0]["type"] = "triangle";
  ExpectWorldError(d, "triangle");
  d = WorldDoc();
  d["world"]["obstacles"][0]["w"] = 1;  // a circle has no width
  ExpectWorldError(d, "w");
  d = WorldDoc();
  d["world"]["contact_friction"] = -0.1;
  ExpectWorldError(d, "contact_friction");
}

TEST(WorldScenario, PaperScenariosHaveNoSelfCollision) {
  for (const char* name :
       {"case1_right_turn", "case2_right_turn_truth", "case3_sine", "section6_physics_engine"})
    EXPECT_FALSE(LoadScenario(ResolveScenarioPath(name)).plant.box2d.self_collision) << name;
  EXPECT_TRUE(LoadScenario(ResolveScenarioPath("default")).plant.box2d.self_collision);
}

TEST(WorldMetrics, ContactTimeAndForce) {
  Scenario s = LoadScenario(ResolveScenarioPath("world/wall"));
  s.duration = 30.;
  Simulation sim(s);
  MetricsAccumulator acc;
  while (sim.time() < s.duration - 1e-9 && sim.step()) acc.add(sim.last_row());
  const Metrics m = acc.finish(sim);
  EXPECT_GT(m.get("contact_time"), 1.);
  EXPECT_LT(m.get("contact_time"), s.duration);
  EXPECT_GT(m.get("max_contact_force"), 0.);
  ASSERT_EQ(sim.last_row().contact_force.size(), s.robot.n);
}

}  // namespace
}  // namespace snakesim
