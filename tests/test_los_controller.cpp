// The LOS path-following baseline (sim/los_path_following.h): on a straight path, started off the path and
// turned away from it, the mean heading converges to the path's and the path error of the centre of mass
// shrinks; a failed joint gets exactly zero torque; and its scenario keys parse with the usual strictness.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "io/scenario_file.h"
#include "sim/angles.h"
#include "sim/factories.h"
#include "sim/los_path_following.h"
#include "sim/simulation.h"

namespace snakesim {
namespace {

using nlohmann::json;

// A straight path along +x through the origin; the head starts 0.3 m to its left, turned 0.5 rad away.
Scenario LosStraightScenario() {
  Scenario s;
  s.controller = ControllerKind::kLosPathFollowing;
  s.reference.kind = ReferenceKind::kStraight;
  s.reference.origin = Eigen::Vector2d(0., 0.);
  s.reference.heading = 0.;
  s.reference.speed = 0.1;
  s.initial.y_h = 0.3;
  s.initial.theta_1 = 0.5;
  s.initial.shape = InitialShape::kSerpenoid;
  s.duration = 60.;
  return s;
}

struct LosTrackStats {
  double first_abs_py = 0., late_abs_py = 0., late_abs_heading = 0., progress = 0.;
};

LosTrackStats LosRunStraight(Scenario s) {
  Simulation sim(s);
  auto* los = dynamic_cast<LosPathFollowingController*>(&sim.controller());
  EXPECT_NE(los, nullptr);
  LosTrackStats st;
  long late = 0;
  while (sim.time() < s.duration - 1e-9) {
    EXPECT_TRUE(sim.step()) << sim.divergence_message();
    if (sim.diverged()) break;
    if (sim.steps() == 1) st.first_abs_py = std::abs(los->cross_track_error());
    if (sim.time() > s.duration - 10.) {  // the last 10 s
      st.late_abs_py += std::abs(los->cross_track_error());
      st.late_abs_heading += std::abs(WrapAngle(los->mean_heading() - 0.));
      ++late;
    }
  }
  st.late_abs_py /= std::max(1L, late);
  st.late_abs_heading /= std::max(1L, late);
  st.progress = sim.true_state().q(0) - s.initial.x_h;
  return st;
}

TEST(LosController, HeadingConvergesAndCentreOfMassPathErrorShrinksOnAStraightPath) {
  const LosTrackStats st = LosRunStraight(LosStraightScenario());
  std::printf(
      "LOS straight: |p_y| %.3f m at t = 0, %.4f m (mean over the last 10 s); |θ̄ − ψ_p| %.4f rad; "
      "progress %.2f m\n",
      st.first_abs_py, st.late_abs_py, st.late_abs_heading, st.progress);
  EXPECT_GT(st.first_abs_py, 0.2);
  EXPECT_LT(st.late_abs_py, 0.25 * st.first_abs_py);
  EXPECT_LT(st.late_abs_heading, 0.15);
  EXPECT_GT(st.progress, 2.);  // it crawls forward along the path (0.1 m/s reference: 6 m in 60 s)
}

TEST(LosController, PurePathFollowingAlsoConverges) {
  Scenario s = LosStraightScenario();
  s.los.speed_gain = 0.;  // the sources' controller: no along-track regulation
  const LosTrackStats st = LosRunStraight(s);
  EXPECT_LT(st.late_abs_py, 0.25 * st.first_abs_py);
  EXPECT_LT(st.late_abs_heading, 0.15);
}

TEST(LosController, FailedJointsGetExactlyZeroTorque) {
  RobotParams rp;
  LosOptions o;
  LosPathFollowingController c(rp, o);
  State x(rp.n);
  x.q(2) = 0.3;
  for (int j = 0; j < rp.n - 1; ++j) {
    x.q(3 + j) = 0.1 * std::sin(j + 1.);
    x.qd(3 + j) = 0.2 * std::cos(j + 2.);
  }
  RefSample ref;
  ref.w = Eigen::Vector3d(0.2, -0.1, 0.);
  ref.wd = Eigen::Vector3d(0.1, 0., 0.);
  JointMask failed(rp.n - 1, false);
  failed[2] = failed[4] = true;
  for (double t : {0., 0.37, 1.9}) {
    const ControlOutput& u = c.compute(t, x, ref, KnownFaults::FreeJoints(failed));
    for (int j = 0; j < rp.n - 1; ++j) {
      if (failed[j])
        EXPECT_EQ(u.tau(j), 0.) << "joint " << j + 1;
      else
        EXPECT_NE(u.tau(j), 0.) << "joint " << j + 1;
    }
    EXPECT_TRUE(std::isnan(u.V));
  }
  // Through a run with joint 5 failed: the plant gets none there.
  Scenario s = LosStraightScenario();
  s.duration = 2.;
  s.failures = {FailureSpec{4, 0.5, std::numeric_limits<double>::infinity()}};
  Simulation sim(s);
  while (sim.time() < s.duration - 1e-9) {
    ASSERT_TRUE(sim.step());
    const TraceRow& r = sim.last_row();
    if (r.t >= 0.5) {
      EXPECT_EQ(r.tau_cmd(4), 0.);
      EXPECT_EQ(r.tau(4), 0.);
    }
    EXPECT_GT(r.tau.norm(), 0.);
  }
}

// Parsing `controller` into a right-turn scenario; the message of a failure names the file and each of
// `names`.
void LosExpectError(const json& controller, const std::vector<std::string>& names) {
  json j = {{"controller", controller}, {"reference", {{"type", "right_turn"}}}};
  try {
    ParseScenario(j, "tests/los.json");
    ADD_FAILURE() << "accepted: " << controller.dump();
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("tests/los.json"), std::string::npos) << msg;
    for (const std::string& n : names)
      EXPECT_NE(msg.find(n), std::string::npos) << "'" << n << "' not in: " << msg;
  }
}

TEST(LosController, ScenarioKeys) {
  const Scenario d = ParseScenario(json{{"controller", {{"type", "los_path_following"}}}}, "tests/los.json");
  EXPECT_EQ(d.controller, ControllerKind::kLosPathFollowing);
  EXPECT_STREQ(ToString(d.controller), "los_path_following");
  EXPECT_EQ(MakeController(d)->name(), "los_path_following");
  const LosOptions def;
  EXPECT_EQ(d.los.k_theta, def.k_theta);
  EXPECT_EQ(d.los.lookahead, def.lookahead);
  EXPECT_EQ(d.los.point, LosPoint::kCentreOfMass);

  const Scenario s = ParseScenario(json{{"controller",
                                         {{"type", "los_path_following"},
                                          {"serpenoid", {{"alpha", 0.4}, {"v", 3.}, {"T", 1.}}},
                                          {"gains", {{"torque_limit", 1.5}}},
                                          {"los",
                                           {{"kp", 3.},
                                            {"kd", 0.04},
                                            {"k_theta", 0.7},
                                            {"lookahead", 2.},
                                            {"phi0_max", 0.2},
                                            {"speed_gain", 0.},
                                            {"omega_max_ratio", 2.},
                                            {"point", "head"}}}}}},
                                   "tests/los.json");
  EXPECT_EQ(s.los.kp, 3.);
  EXPECT_EQ(s.los.kd, 0.04);
  EXPECT_EQ(s.los.k_theta, 0.7);
  EXPECT_EQ(s.los.lookahead, 2.);
  EXPECT_EQ(s.los.phi0_max, 0.2);
  EXPECT_EQ(s.los.speed_gain, 0.);
  EXPECT_EQ(s.los.omega_max_ratio, 2.);
  EXPECT_EQ(s.los.point, LosPoint::kHead);
  auto c = MakeController(s);
  auto* los = dynamic_cast<LosPathFollowingController*>(c.get());
  ASSERT_NE(los, nullptr);
  EXPECT_EQ(los->options().alpha, 0.4);  // the gait is the scenario's serpenoid
  EXPECT_EQ(los->options().omega, 3.);
  EXPECT_DOUBLE_EQ(los->options().delta, 2. * M_PI / 10.);
  EXPECT_EQ(los->options().torque_limit, 1.5);

  const json t = "los_path_following";
  LosExpectError({{"type", t}, {"los", {{"kp", -1}}}}, {"controller.los.kp", "-1"});
  LosExpectError({{"type", t}, {"los", {{"lookahead", 0}}}}, {"controller.los.lookahead", "0"});
  LosExpectError({{"type", t}, {"los", {{"point", "tail"}}}}, {"controller.los.point", "tail", "cm"});
  LosExpectError({{"type", t}, {"los", {{"k_thta", 1}}}}, {"controller.los.k_thta", "k_theta"});
  LosExpectError({{"type", t}, {"los", {{"omega_max_ratio", 0.5}}}}, {"controller.los.omega_max_ratio"});
  LosExpectError({{"type", t}, {"gait", {{"kp", 1}}}}, {"controller.gait", "'gait'"});
  LosExpectError({{"type", "cost_descent"}, {"los", json::object()}},
                 {"controller.los", "los_path_following"});
  LosExpectError({{"type", "los_path"}}, {"controller.type", "los_path_following"});
}

}  // namespace
}  // namespace snakesim
