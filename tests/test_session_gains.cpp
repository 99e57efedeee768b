// Live gains of a session (session/session.h, session/requests.h): a change reaches the controller, acts on
// the next control step and survives a reset; a new control period changes the plant steps per control step.
#include <gtest/gtest.h>

#include <limits>

#include "session/loop.h"
#include "session/requests.h"
#include "session/session.h"
#include "tests/test_support.h"
#include "ui/ui_state.h"

namespace snakesim {
namespace {

using test::Default;
using test::RecordingController;
using ui::UiState;

TEST(SessionGains, AGainChangeReachesTheController) {
  Session s(Default());
  ASSERT_TRUE(s.gains_supported()) << s.controller_name();
  ControllerGains g = s.gains();
  g.K_w1 = Eigen::Vector3d(1., 1.5, 2.5);
  g.K_w2(2) = 30.;
  RequestQueue q;
  q.post(SetGains{g});
  ApplyRequests(s, q);
  EXPECT_EQ(s.sim().scenario().controller, ControllerKind::kCostDescent);
  EXPECT_EQ(s.gains().K_w1, g.K_w1);
  EXPECT_EQ(s.gains().K_w2(2), 30.);
  // Live gains survive a reset (they are the user's, not the scenario's).
  q.post(ResetRun{});
  ApplyRequests(s, q);
  EXPECT_EQ(s.gains().K_w1, g.K_w1);
  q.post(SetGains{ControllerGains::Paper()});
  ApplyRequests(s, q);
  EXPECT_EQ(s.gains().K_w1, ControllerGains::Paper().K_w1);
}

TEST(SessionGains, NewGainsActOnTheNextControlStep) {
  Session s(Default());
  auto c = std::make_unique<RecordingController>();
  RecordingController* rc = c.get();
  s.sim().set_controller(std::move(c));
  ControllerGains g;
  g.K_w2 = Eigen::Vector3d(1., 2., 3.);
  RequestQueue q;
  q.post(SetGains{g});
  ApplyRequests(s, q);
  ASSERT_TRUE(s.step());
  EXPECT_EQ(rc->used.K_w2, g.K_w2);
}

TEST(SessionGains, AControlPeriodChangeChangesThePlantStepsPerControlStep) {
  Session s(Default());
  const double dt = s.scenario().plant.dt;
  ASSERT_NEAR(s.control_dt(), s.scenario().control_dt(), 1e-15);
  RequestQueue q;
  q.post(SetControlPeriod{10.4 * dt});  // not a whole number of plant steps: snapped to 10
  ApplyRequests(s, q);
  EXPECT_EQ(s.sim().substeps(), 10);
  EXPECT_NEAR(s.sim().control_period(), 10. * dt, 1e-15);
  EXPECT_NEAR(s.control_dt(), 10. * dt, 1e-15);
  double t = s.sim().time();
  ASSERT_TRUE(s.step());
  EXPECT_NEAR(s.sim().time() - t, 10. * dt, 1e-12);
  // The torque is held over the period: one trace row per control step.
  EXPECT_EQ(s.rows(), 1);
  // A reset keeps the live period; the scenario's (the gains panel's "scenario's" button) brings it back.
  q.post(ResetRun{});
  ApplyRequests(s, q);
  EXPECT_EQ(s.sim().substeps(), 10);
  q.post(SetGains{s.built_gains()});
  q.post(SetControlPeriod{s.scenario().control_period});
  ApplyRequests(s, q);
  EXPECT_NEAR(s.control_dt(), s.scenario().control_dt(), 1e-15);
  t = s.sim().time();
  ASSERT_TRUE(s.step());
  EXPECT_NEAR(s.sim().time() - t, s.scenario().control_dt(), 1e-12);
  // A control period changed in the scenario section (a rebuild) replaces the live one.
  q.post(SetControlPeriod{5. * dt});
  Scenario sc = s.scenario();
  sc.control_period = 20. * dt;
  q.post(RebuildRun{sc});
  ApplyRequests(s, q);
  EXPECT_EQ(s.sim().substeps(), 20);
  // The loop's fixed steps follow the new period too.
  UiState ui;
  AdvanceFrame(ui, s, q, 0.1, std::numeric_limits<double>::infinity());
  EXPECT_NEAR(s.sim().time(), 0.1, 1e-9);
  EXPECT_EQ(s.rows(), 5);
}

}  // namespace
}  // namespace snakesim
