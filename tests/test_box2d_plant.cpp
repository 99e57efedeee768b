// The Box2D plant (sim/box2d_plant.h) on cases with closed-form answers, and its interface contracts.
//
// Sliding: a straight snake (φ = 0) moving along (across) its axis feels −c v on each link of mass m, the
// joints carry nothing, so v(t) = v0 exp(−c t/m) and the head travels v0 (m/c)(1 − exp(−c t/m)), with c = c_t
// along and c = c_n across. With Coulomb friction alone, v(t) = v0 − g μ t while v ≫ v_reg.
// Tolerances: RK4 (ModelPlant) is exact to ~(c dt/m)⁵ per step, so 1e-6 relative. Box2D applies the friction
// of the velocity at the start of the step (semi-implicit Euler): v_k = v0 (1 − x)^k, x = c dt/m, which is
// v0 exp(−c t/m) (1 − (c t/m) x/2 + …); the bound below is 0.6 (c t/m) x plus float rounding.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <string>

#include "sim/box2d_plant.h"
#include "sim/factories.h"
#include "sim/model_plant.h"
#include "sim/plant.h"

namespace snakesim {
namespace {

constexpr double kDt = 1e-3;

// A straight snake with its head at (0.3, −0.2), facing θ_1 = 0.7, moving with head velocity v.
State StraightState(int n, const Eigen::Vector2d& v) {
  State s(n);
  s.q << 0.3, -0.2, 0.7, Eigen::VectorXd::Zero(n - 1);
  s.qd.head<2>() = v;
  return s;
}

ActuatorCommand ZeroTorque(int n) {
  ActuatorCommand c;
  c.tau = Eigen::VectorXd::Zero(n - 1);
  return c;
}

// A curved, moving state: serpenoid-like shape, every coordinate with a nonzero rate.
State CurvedState(int n) {
  State s(n);
  s.q(0) = 1.2;
  s.q(1) = -0.7;
  s.q(2) = 2.5;
  s.qd(0) = 0.05;
  s.qd(1) = -0.03;
  s.qd(2) = 0.4;
  for (int i = 0; i < n - 1; ++i) {
    s.q(3 + i) = 0.5 * std::sin(-2. * M_PI * 1.5 * (i + 1) / n);
    s.qd(3 + i) = 1.0 * std::cos(-2. * M_PI * 1.5 * (i + 1) / n);
  }
  return s;
}

class Sliding : public ::testing::TestWithParam<PlantType> {
 protected:
  std::unique_ptr<Plant> Make(const FrictionParams& f) const {
    PlantOptions o;
    o.type = GetParam();
    o.dt = kDt;
    return MakePlant(o, RobotParams{}, f);
  }
  // Relative tolerance at time t for a viscous decay with rate c/m.
  double Tolerance(double rate, double t) const {
    if (GetParam() == PlantType::kModel) return 1e-6;
    return 0.6 * (rate * t) * (rate * kDt) + 1e-4;  // Euler bound + float rounding (measured ~1e-6)
  }
  // Box2D moves with the end-of-step velocity, so the distance lags by up to a factor (1 − c dt/m).
  double PositionLag(double rate) const { return GetParam() == PlantType::kModel ? 0. : 1.1 * rate * kDt; }
  // Slides along unit direction u (world frame) and checks speed and distance against the exponential.
  void CheckViscousDecay(const Eigen::Vector2d& u, double c, double t_end) {
    const FrictionParams f;  // Table I viscous, no Coulomb
    ASSERT_FALSE(f.has_coulomb());
    const RobotParams r;
    const double v0 = 0.1, rate = c / r.m;
    auto plant = Make(f);
    const State s0 = StraightState(r.n, v0 * u);
    plant->reset(s0);
    const ActuatorCommand cmd = ZeroTorque(r.n);
    double worst_v = 0.;
    const int steps = static_cast<int>(std::lround(t_end / kDt));
    for (int k = 1; k <= steps; ++k) {
      plant->step(cmd, kDt);
      const double t = k * kDt;
      const State s = plant->state();
      const double v_exact = v0 * std::exp(-rate * t);
      const double d_exact = v0 / rate * (1. - std::exp(-rate * t));
      const double v = s.qd.head<2>().dot(u), d = (s.q.head<2>() - s0.q.head<2>()).dot(u);
      const double tol = Tolerance(rate, t);
      worst_v = std::max(worst_v, std::abs(v / v_exact - 1.));
      ASSERT_NEAR(v / v_exact, 1., tol) << "t = " << t;
      ASSERT_NEAR(d / d_exact, 1., tol + PositionLag(rate)) << "t = " << t;
      // Still straight, still facing the same way, no sideways drift.
      ASSERT_NEAR(s.q(2), 0.7, 1e-4);
      ASSERT_LT(s.q.tail(r.n - 1).cwiseAbs().maxCoeff(), 1e-4);  // float: ~1e-5 rad after 3.6 s
    }
    std::cout << ToString(GetParam()) << ": worst relative speed error " << worst_v << " over " << t_end
              << " s (c dt/m = " << rate * kDt << ")\n";
    RecordProperty("worst_relative_speed_error", std::to_string(worst_v));
  }
};

TEST_P(Sliding, AlongAxisDecaysWithTangentialFriction) {
  const FrictionParams f;
  const double t_end = 2. * RobotParams{}.m / f.c_t;  // two time constants, 3.6 s
  CheckViscousDecay(Eigen::Vector2d(std::cos(0.7), std::sin(0.7)), f.c_t, t_end);
}

TEST_P(Sliding, SidewaysDecaysWithNormalFriction) {
  const FrictionParams f;
  const double t_end = 3. * RobotParams{}.m / f.c_n;  // three time constants, 55 ms
  CheckViscousDecay(Eigen::Vector2d(-std::sin(0.7), std::cos(0.7)), f.c_n, t_end);
}

TEST_P(Sliding, SidewaysCoulombDeceleratesAtGMu) {
  FrictionParams f;
  f.c_t = f.c_n = f.c_theta = 0.;
  f.mu_n = 0.15;  // Table II
  const RobotParams r;
  auto plant = Make(f);
  const Eigen::Vector2d u(-std::sin(0.7), std::cos(0.7));
  const double v0 = 0.1;
  plant->reset(StraightState(r.n, v0 * u));
  // Until v ≈ 8 v_reg the regularised sign is 1 to 2e-7; constant deceleration is exact in Euler too.
  for (int k = 1; k <= 40; ++k) {
    plant->step(ZeroTorque(r.n), kDt);
    const double v = plant->state().qd.head<2>().dot(u);
    ASSERT_NEAR(v, v0 - f.g * f.mu_n * k * kDt, 1e-6 + 1e-6 * k) << "step " << k;
  }
}

INSTANTIATE_TEST_SUITE_P(BothPlants, Sliding, ::testing::Values(PlantType::kModel, PlantType::kBox2d),
                         [](const ::testing::TestParamInfo<PlantType>& i) { return ToString(i.param); });

TEST(Box2dPlant, StateAfterResetReturnsTheState) {
  const RobotParams r;
  for (double d : {0., 0.02}) {  // com_offset moves Box2D's centre of mass, not the model coordinates
    for (double th1 : {2.5, 7.0, -20.}) {  // unwrapped angles come back unwrapped
      RobotParams rd = r;
      rd.com_offset = d;
      Box2dPlant plant(rd, FrictionParams{}, PlantOptions{});
      State s = CurvedState(r.n);
      s.q(2) = th1;
      plant.reset(s);
      const State out = plant.state();
      // Float storage of positions, angles and rates (measured ≤ 1.5e-7).
      EXPECT_LT((out.q - s.q).cwiseAbs().maxCoeff(), 1e-6) << "d = " << d << ", θ_1 = " << th1;
      EXPECT_LT((out.qd - s.qd).cwiseAbs().maxCoeff(), 1e-6) << "d = " << d << ", θ_1 = " << th1;
    }
  }
}

TEST(Box2dPlant, ZeroCommandedTorqueIsAppliedAsExactlyZero) {
  const RobotParams r;
  Box2dPlant plant(r, FrictionParams{}, PlantOptions{});
  plant.reset(CurvedState(r.n));
  ActuatorCommand cmd = ZeroTorque(r.n);
  cmd.tau(0) = 0.1;
  cmd.tau(4) = -0.05;
  for (int k = 0; k < 10; ++k) {
    plant.step(cmd, kDt);
    const Eigen::VectorXd applied = plant.applied_torque();
    ASSERT_EQ(applied.size(), r.n - 1);
    for (int i = 0; i < r.n - 1; ++i) EXPECT_EQ(applied(i), cmd.tau(i)) << "joint " << i;
  }
}

TEST(Box2dPlant, ServoWithZeroMaxTorqueIsPassive) {
  const RobotParams r;
  PlantOptions servo;
  servo.actuation = Actuation::kServo;
  // All motors at zero max torque: the chain must move exactly as the torque plant with τ = 0.
  Box2dPlant passive(r, FrictionParams{}, servo), free(r, FrictionParams{}, PlantOptions{});
  ActuatorCommand cmd;
  cmd.servo_speed = Eigen::VectorXd::Constant(r.n - 1, 1.);
  cmd.servo_max_torque = Eigen::VectorXd::Zero(r.n - 1);
  passive.reset(CurvedState(r.n));
  free.reset(CurvedState(r.n));
  for (int k = 0; k < 200; ++k) {
    passive.step(cmd, kDt);
    free.step(ZeroTorque(r.n), kDt);
    for (int i = 0; i < r.n - 1; ++i) ASSERT_EQ(passive.applied_torque()(i), 0.) << "joint " << i;
  }
  EXPECT_LT((passive.state().eta() - free.state().eta()).cwiseAbs().maxCoeff(), 1e-9);

  // One passive joint among driven ones: its torque stays exactly 0 while the others work.
  cmd.servo_max_torque.setConstant(5.);
  cmd.servo_max_torque(3) = 0.;
  passive.reset(CurvedState(r.n));
  double others = 0.;
  for (int k = 0; k < 100; ++k) {
    passive.step(cmd, kDt);
    ASSERT_EQ(passive.applied_torque()(3), 0.);
    others = std::max(others, passive.applied_torque().cwiseAbs().maxCoeff());
  }
  EXPECT_GT(others, 1e-3);
}

TEST(Box2dPlant, ServoTracksCommandedJointSpeed) {
  const RobotParams r;
  PlantOptions o;
  o.actuation = Actuation::kServo;
  Box2dPlant plant(r, FrictionParams{}, o);
  plant.reset(CurvedState(r.n));
  ActuatorCommand cmd;
  cmd.servo_speed.resize(r.n - 1);
  for (int i = 0; i < r.n - 1; ++i) cmd.servo_speed(i) = (i % 2 ? 0.5 : -0.3) + 0.02 * i;
  const double max_torque = 5.;  // ample: holding these speeds against friction takes ≤ 0.4 N m
  cmd.servo_max_torque = Eigen::VectorXd::Constant(r.n - 1, max_torque);
  double worst = 0.;
  for (int k = 1; k <= 300; ++k) {
    plant.step(cmd, kDt);
    ASSERT_LE(plant.applied_torque().cwiseAbs().maxCoeff(), max_torque * (1. + 1e-6));
    if (k > 100)
      worst = std::max(worst, (plant.state().qd.tail(r.n - 1) - cmd.servo_speed).cwiseAbs().maxCoeff());
  }
  const double last = (plant.state().qd.tail(r.n - 1) - cmd.servo_speed).cwiseAbs().maxCoeff();
  std::cout << "servo: worst |φ̇ − φ̇_cmd| over 0.1-0.3 s: " << worst << " rad/s, at 0.3 s: " << last
            << " rad/s\n";
  RecordProperty("worst_servo_speed_error", std::to_string(worst));
  // Each step's velocity iterations solve the motors before the point constraints, so one step leaves a
  // residual that warm starting removes over the next steps: at 20 iterations ~1e-1 rad/s after the
  // command step, ~1e-3 after 0.1 s, ~1e-5 after 0.3 s.
  EXPECT_LT(worst, 5e-3);
  EXPECT_LT(last, 1e-4);
}

TEST(Box2dPlant, PositiveJointTorqueOpensTheJointCounterClockwise) {
  const RobotParams r;
  Box2dPlant plant(r, FrictionParams{}, PlantOptions{});
  plant.reset(State(r.n));
  ActuatorCommand cmd = ZeroTorque(r.n);
  cmd.tau(2) = 0.01;
  plant.step(cmd, kDt);
  const State s = plant.state();
  EXPECT_GT(s.qd(3 + 2), 0.);  // φ̇_3 = θ̇_4 − θ̇_3 > 0: +τ on the link behind, −τ on the one in front
}

TEST(Box2dPlant, JointLimitsHoldTheJointAngle) {
  const RobotParams r;
  PlantOptions o;
  o.box2d.joint_limits = true;
  o.box2d.joint_limit = 0.3;
  Box2dPlant plant(r, FrictionParams{}, o);
  plant.reset(State(r.n));
  ActuatorCommand cmd = ZeroTorque(r.n);
  cmd.tau.setConstant(0.2);
  for (int k = 0; k < 1000; ++k) plant.step(cmd, kDt);
  // Box2D solves the limit as a velocity inequality each step (measured overshoot 2e-4 rad).
  EXPECT_LT(plant.state().q.tail(r.n - 1).cwiseAbs().maxCoeff(), 0.3 + 5e-3);
  EXPECT_GT(plant.state().q.tail(r.n - 1).cwiseAbs().maxCoeff(), 0.25);
}

}  // namespace
}  // namespace snakesim
