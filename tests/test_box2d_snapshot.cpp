// Plant snapshots (sim/plant.h PlantSnapshot; sim/box2d_world_state.h): a plant restored from a snapshot
// steps to the same bits as the plant it was taken from. The Box2D case runs a curled, self-colliding
// snake among obstacles, with joint stops, a drag that pulls it more than 1 m (so the float origin has
// moved, b2World::ShiftOrigin) and obstacles changed live, and compares every state and contact force bit
// for bit over the steps after the snapshot.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "sim/box2d_plant.h"
#include "sim/model_plant.h"
#include "tests/test_support.h"

namespace snakesim {
namespace {

bool SnapSameBits(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0;
}

// Joint torques that curl the body into a tight coil and keep it moving (links touch each other).
ActuatorCommand SnapTorques(int n, long k) {
  ActuatorCommand c;
  c.tau.resize(n - 1);
  for (int i = 0; i < n - 1; ++i) c.tau(i) = 0.25 * std::sin(2e-3 * k + 0.6 * i) + 0.12;
  return c;
}

// Steps a and b with the same commands from step k0 for `steps` steps; the count of steps whose state or
// contact forces differ in any bit.
long SnapDiffering(Plant& a, Plant& b, long k0, long steps, double* max_contact) {
  const int n = a.robot().n;
  long differing = 0;
  for (long k = k0; k < k0 + steps; ++k) {
    const ActuatorCommand c = SnapTorques(n, k);
    a.step(c, 1e-3);
    b.step(c, 1e-3);
    const State sa = a.state(), sb = b.state();
    differing += !(SnapSameBits(sa.q, sb.q) && SnapSameBits(sa.qd, sb.qd) &&
                   SnapSameBits(a.contact_force(), b.contact_force()));
    *max_contact = std::max(*max_contact, a.contact_force().maxCoeff());
  }
  return differing;
}

TEST(PlantSnapshot, ABox2dWorldRestoredStepsToTheSameBits) {
  const int n = 10;
  PlantOptions o;
  o.type = PlantType::kBox2d;
  o.box2d.self_collision = true;
  o.box2d.joint_limits = true;
  o.box2d.joint_limit = 2.0;
  o.world.obstacles = {{Obstacle::Type::kCircle, 0.35, 0.25, 0.08}, {Obstacle::Type::kBox, -0.3, -0.35, 0., 0.5, 0.1, 0.3}};
  Box2dPlant a(test::Robot(n), FrictionParams{}, o);
  a.reset(State(n));
  Perturbation p;
  p.link = 0;
  p.target = Eigen::Vector2d(2.5, 1.5);
  p.stiffness = 30.;
  p.damping = 0.5;
  p.max_force = 10.;
  ASSERT_EQ(a.set_perturbation(p), "");
  long k = 0;
  for (; k < 2500; ++k) a.step(SnapTorques(n, k), 1e-3);
  // A live edit (the obstacle tool) before the snapshot: the restored world must have the same bodies.
  std::vector<Obstacle> w = o.world.obstacles;
  w.push_back({Obstacle::Type::kCircle, 1.2, 0.9, 0.1});
  ASSERT_EQ(a.set_obstacles(w), "");
  for (; k < 4000; ++k) a.step(SnapTorques(n, k), 1e-3);
  EXPECT_GT(a.state().q.head<2>().norm(), 1.) << "the drag moves the head over 1 m (an origin shift)";

  const std::unique_ptr<PlantSnapshot> snap = a.snapshot();
  ASSERT_TRUE(snap);
  std::unique_ptr<Plant> b = snap->restore();
  EXPECT_TRUE(SnapSameBits(a.state().q, b->state().q));
  double max_contact = 0.;
  EXPECT_EQ(SnapDiffering(a, *b, k, 3000, &max_contact), 0);
  EXPECT_GT(max_contact, 0.) << "links touched something after the snapshot";
  // A second restore from the same snapshot is as good as the first (the snapshot is not consumed).
  std::unique_ptr<Plant> c = snap->restore(), d = snap->restore();
  EXPECT_EQ(SnapDiffering(*c, *d, k, 500, &max_contact), 0);
}

TEST(PlantSnapshot, WithoutTheContactsAndTheJointImpulsesTheBitsDiffer) {
  // The control experiment: a world rebuilt from the bodies' poses and velocities alone (a fresh plant
  // reset to the state) does not step to the same bits, so the test above checks something.
  const int n = 10;
  PlantOptions o;
  o.type = PlantType::kBox2d;
  Box2dPlant a(test::Robot(n), FrictionParams{}, o);
  a.reset(State(n));
  for (long k = 0; k < 1500; ++k) a.step(SnapTorques(n, k), 1e-3);
  Box2dPlant b(test::Robot(n), FrictionParams{}, o);
  b.reset(a.state());
  double max_contact = 0.;
  EXPECT_GT(SnapDiffering(a, b, 1500, 200, &max_contact), 0);
}

TEST(PlantSnapshot, AModelPlantRestoredStepsToTheSameBits) {
  const int n = 6;
  ModelPlant a(test::Robot(n), FrictionParams{});
  a.reset(State(n));
  for (long k = 0; k < 300; ++k) a.step(SnapTorques(n, k), 1e-3);
  std::unique_ptr<Plant> b = a.snapshot()->restore();
  double max_contact = 0.;
  EXPECT_EQ(SnapDiffering(a, *b, 300, 300, &max_contact), 0);
}

}  // namespace
}  // namespace snakesim
