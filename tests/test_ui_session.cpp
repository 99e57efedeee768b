// The interactive simulator's logic without a window (ui/session.h, ui/commands.h, ui/requests.h,
// ui/loop.h): a click on a joint's screen position fails it, steering keys drive the operator reference,
// gains reach the controller, the run pauses on divergence, exports match `snakesim run`.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "io/scenario_file.h"
#include "io/trace_csv.h"
#include "session/anchored_reference.h"
#include "session/commands.h"
#include "session/loop.h"
#include "session/registry.h"
#include "session/session.h"
#include "session/status.h"
#include "sim/reference.h"
#include "ui/ui_state.h"

namespace snakesim::ui {
namespace {

Scenario Default() { return LoadScenario(ResolveScenarioPath("default")); }

// A view that shows the whole robot on a 1280×800 screen.
ViewTransform FitView(const Session& s) {
  ViewTransform v;
  const SnakeGeometry g = SnakeGeometryOf(s.scenario().robot, s.sim().true_state());
  v.fit(g.lo, g.hi, Eigen::Vector2d(0, 0), Eigen::Vector2d(1280, 800), 40.);
  return v;
}

TEST(UiView, ScreenWorldRoundTripAndZoomAboutCursor) {
  ViewTransform v;
  v.center = {0.3, -0.2};
  v.pixels_per_meter = 731.;
  const Eigen::Vector2d p(1.25, -0.5);
  EXPECT_LT((v.to_world(v.to_screen(p)) - p).norm(), 1e-12);
  EXPECT_GT(v.to_screen({0.3, 0.0}).y(), v.to_screen({0.3, 1.0}).y());  // world y up is screen y down
  const Eigen::Vector2d cursor(200., 650.);
  const Eigen::Vector2d under = v.to_world(cursor);
  v.zoom_about(cursor, 1.7);
  EXPECT_LT((v.to_world(cursor) - under).norm(), 1e-12);
  v.pan_pixels({10., 0.});
  EXPECT_NEAR(v.to_world(cursor + Eigen::Vector2d(10., 0.)).x(), under.x(), 1e-12);
}

TEST(UiCommands, ClickAtAJointsScreenPositionFailsThatJoint) {
  Session s(Default());
  for (int k = 0; k < 200; ++k) ASSERT_TRUE(s.step());
  const ViewTransform v = FitView(s);
  const std::vector<Eigen::Vector2d> joints = JointScreenPositions(v, s);
  ASSERT_EQ(joints.size(), 9u);
  RequestQueue q;
  ASSERT_TRUE(ClickAt(v, s, joints[4] + Eigen::Vector2d(2., -1.), 1., q));  // a couple of pixels off
  ApplyRequests(s, q);
  EXPECT_TRUE(s.joint_failed(4));  // shown failed at once, even while paused
  for (int j = 0; j < 9; ++j)
    if (j != 4) {
      EXPECT_FALSE(s.joint_failed(j)) << j;
    }
  ASSERT_TRUE(s.step());
  EXPECT_TRUE(s.sim().failed()[4]);
  EXPECT_TRUE(s.sim().last_row().failed[4]);
  EXPECT_EQ(s.sim().last_row().tau(4), 0.);
  // Nothing under an empty spot; a second click on the joint repairs it.
  EXPECT_FALSE(ClickAt(v, s, Eigen::Vector2d(5., 5.), 1., q));
  ASSERT_TRUE(ClickAt(v, s, JointScreenPositions(v, s)[4], 1., q));
  ApplyRequests(s, q);
  ASSERT_TRUE(s.step());
  EXPECT_FALSE(s.sim().failed()[4]);
}

TEST(UiCommands, ToggleTwiceWhilePausedIsANoOp) {
  Session s(Default());
  RequestQueue q;
  q.post(ToggleJoint{2});
  q.post(ToggleJoint{2});
  ApplyRequests(s, q);
  ASSERT_TRUE(s.step());
  EXPECT_FALSE(s.sim().failed()[2]);
}

TEST(UiSteering, KeysRampSpeedAndTurnRate) {
  SteeringLimits L;
  SteerKeys keys;
  keys.forward = keys.left = true;
  OperatorCommand c;
  for (int k = 0; k < 10; ++k) c = SteerFromKeys(keys, c, 0.1, L);
  EXPECT_NEAR(c.speed, std::min(L.max_speed, 1.0 * L.accel), 1e-12);
  EXPECT_NEAR(c.turn_rate, L.max_turn, 1e-12);
  keys = {};
  keys.right = true;
  c = SteerFromKeys(keys, c, 0.1, L);
  EXPECT_LT(c.turn_rate, L.max_turn);
  for (int k = 0; k < 20; ++k) c = SteerFromKeys(SteerKeys{}, c, 0.1, L);  // released: back to straight
  EXPECT_EQ(c.turn_rate, 0.);
  keys = {};
  keys.stop = true;
  c = SteerFromKeys(keys, c, 0.1, L);
  EXPECT_EQ(c.speed, 0.);
}

TEST(UiSteering, GamepadStickOverridesWithADeadZone) {
  GamepadInput pad;
  pad.present = true;
  OperatorCommand c;
  pad.axes[0] = 0.05f;
  EXPECT_FALSE(CommandFromGamepad(pad, {}, &c));
  pad.axes[1] = -1.f;  // stick up
  pad.axes[0] = -1.f;  // stick left
  ASSERT_TRUE(CommandFromGamepad(pad, {}, &c));
  EXPECT_NEAR(c.speed, SteeringLimits{}.max_speed, 1e-9);
  EXPECT_NEAR(c.turn_rate, SteeringLimits{}.max_turn, 1e-9);
}

TEST(UiSteering, SteeringKeysTakeOverAndTurnTheOperatorReferenceLeft) {
  Scenario sc = Default();
  sc.reference.kind = ReferenceKind::kStraight;  // start scripted
  sc.reference.speed = 0.05;
  Session s(sc);
  RequestQueue q;
  for (int k = 0; k < 100; ++k) ASSERT_TRUE(s.step());
  ASSERT_EQ(s.reference_mode(), ReferenceMode::kScripted);
  const double theta0 = s.sim().last_row().ref.w(2);
  SteerKeys left;
  left.left = true;
  SteeringState st;
  for (int frame = 0; frame < 60; ++frame) {  // one second of holding A at 60 frames per second
    SteerFrame(left, {}, 1. / 60., SteeringLimits{}, st, s, q);
    ApplyRequests(s, q);
    s.advance(1. / 60., 1.);
  }
  ASSERT_EQ(s.reference_mode(), ReferenceMode::kOperator);
  EXPECT_GT(s.operator_command().turn_rate, 0.5);
  EXPECT_NEAR(s.operator_command().speed, 0.05, 1e-9);  // took over at the scripted reference's speed
  const double theta1 = s.sim().last_row().ref.w(2);
  EXPECT_GT(theta1 - theta0, 0.3);  // the reference heading turned left (counter-clockwise)
  // Released: the turn rate decays to zero and the heading stops changing.
  for (int frame = 0; frame < 60; ++frame) {
    SteerFrame({}, {}, 1. / 60., SteeringLimits{}, st, s, q);
    ApplyRequests(s, q);
    s.advance(1. / 60., 1.);
  }
  EXPECT_EQ(s.operator_command().turn_rate, 0.);
}

TEST(UiSteering, TheScenariosOwnTurnRateIsLeftAlone) {
  Session s(Default());  // the default's operator reference turns at 0.02 rad/s
  ASSERT_EQ(s.reference_mode(), ReferenceMode::kOperator);
  const double w = s.operator_command().turn_rate;
  ASSERT_NE(w, 0.);
  SteeringState st;
  RequestQueue q;
  for (int frame = 0; frame < 30; ++frame) {
    SteerFrame({}, {}, 1. / 60., SteeringLimits{}, st, s, q);
    ApplyRequests(s, q);
  }
  EXPECT_EQ(s.operator_command().turn_rate, w);
}

TEST(UiSteering, OperatorRestartsAtTheHeadAndPreviewDoesNotAdvanceIt) {
  Session s(Default());
  for (int k = 0; k < 500; ++k) ASSERT_TRUE(s.step());
  RequestQueue q;
  q.post(UseOperator{OperatorCommand{0.1, 0.2}});
  ApplyRequests(s, q);
  const OperatorReference* r = s.operator_reference();
  ASSERT_NE(r, nullptr);
  EXPECT_LT((r->pose() - s.head_pose()).norm(), 1e-12);
  const std::vector<Eigen::Vector3d> ahead = s.preview(5., 11);
  ASSERT_EQ(ahead.size(), 11u);
  EXPECT_NEAR(ahead.back()(2) - ahead.front()(2), 0.2 * 5., 1e-9);  // θ̇ = ω
  EXPECT_LT((r->pose() - s.head_pose()).norm(), 1e-12);             // the live reference did not move
  // A target drags the operator reference towards it.
  q.post(SetTarget{s.head_pose().head<2>() + Eigen::Vector2d(0., 1.)});
  ApplyRequests(s, q);
  EXPECT_TRUE(s.operator_reference()->target_mode());
  q.post(ClearTarget{});
  ApplyRequests(s, q);
  EXPECT_FALSE(s.operator_reference()->target_mode());
}

TEST(UiReference, AnchoredReferenceStartsAtTheAnchorPose) {
  auto inner = std::make_unique<StraightReference>(Eigen::Vector2d(3., 4.), 0., 0.1);
  AnchoredReference r(std::move(inner), Eigen::Vector3d(1., 2., M_PI / 2.), 5.);
  const RefSample a = r.sample(5.), b = r.sample(7.);
  EXPECT_LT((a.w - Eigen::Vector3d(1., 2., M_PI / 2.)).norm(), 1e-12);
  EXPECT_LT((b.w - Eigen::Vector3d(1., 2.2, M_PI / 2.)).norm(), 1e-12);
  EXPECT_LT((b.wd - Eigen::Vector3d(0., 0.1, 0.)).norm(), 1e-12);
}

TEST(UiGains, AGainChangeReachesTheController) {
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

// A controller that records the gains it computed with.
class RecordingController : public Controller {
 public:
  ControlOutput compute(double, const State& x, const RefSample&, const JointMask&) override {
    used = g_;
    ControlOutput o;
    o.tau = Eigen::VectorXd::Zero(x.links() - 1);
    if (nan) o.tau(0) = std::numeric_limits<double>::quiet_NaN();
    return o;
  }
  std::string name() const override { return "recording"; }
  void set_gains(const ControllerGains& g) override { g_ = g; }
  ControllerGains gains() const override { return g_; }
  ControllerGains g_, used;
  bool nan = false;
};

TEST(UiGains, NewGainsActOnTheNextControlStep) {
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

TEST(UiGains, AControlPeriodChangeChangesThePlantStepsPerControlStep) {
  Session s(Default());
  const double dt = s.scenario().plant.dt;
  ASSERT_NEAR(s.control_dt(), s.scenario().control_dt(), 1e-15);
  ControllerGains g = s.gains();
  g.period = 10.4 * dt;  // not a whole number of plant steps: snapped to 10
  RequestQueue q;
  q.post(SetGains{g});
  ApplyRequests(s, q);
  EXPECT_EQ(s.sim().substeps(), 10);
  EXPECT_NEAR(s.gains().period, 10. * dt, 1e-15);
  EXPECT_NEAR(s.control_dt(), 10. * dt, 1e-15);
  double t = s.sim().time();
  ASSERT_TRUE(s.step());
  EXPECT_NEAR(s.sim().time() - t, 10. * dt, 1e-12);
  // The torque is held over the period: one trace row per control step.
  EXPECT_EQ(s.rows(), 1);
  // A reset keeps the live period; the scenario's gains bring the scenario's back.
  q.post(ResetRun{});
  ApplyRequests(s, q);
  EXPECT_EQ(s.sim().substeps(), 10);
  q.post(SetGains{s.built_gains()});
  ApplyRequests(s, q);
  EXPECT_NEAR(s.control_dt(), s.scenario().control_dt(), 1e-15);
  t = s.sim().time();
  ASSERT_TRUE(s.step());
  EXPECT_NEAR(s.sim().time() - t, s.scenario().control_dt(), 1e-12);
  // A control period changed in the scenario section (a rebuild) replaces the live one.
  g.period = 5. * dt;
  q.post(SetGains{g});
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

TEST(UiLoop, DivergencePausesWithAMessage) {
  Session s(Default());
  auto c = std::make_unique<RecordingController>();
  c->nan = true;
  s.sim().set_controller(std::move(c));
  UiState ui;
  RequestQueue q;
  AdvanceFrame(ui, s, q, 0.05);
  EXPECT_TRUE(s.sim().diverged());
  EXPECT_FALSE(ui.run.playing);
  ASSERT_FALSE(ui.messages.empty());
  EXPECT_NE(ui.messages.back().text.find("diverged"), std::string::npos);
  const std::vector<Banner> b = StatusBanners(ui, s);
  ASSERT_FALSE(b.empty());
  EXPECT_EQ(b[0].kind, BannerKind::kError);
  EXPECT_NE(b[0].text.find("R resets"), std::string::npos) << b[0].text;
  // Stays paused: playing again does not step a diverged run.
  ui.run.playing = true;
  const double t = s.sim().time();
  AdvanceFrame(ui, s, q, 0.05);
  EXPECT_EQ(s.sim().time(), t);
  EXPECT_FALSE(ui.run.playing);
  q.post(ResetRun{});
  AdvanceFrame(ui, s, q, 0.05);
  EXPECT_FALSE(s.sim().diverged());
  EXPECT_EQ(s.sim().time(), 0.);
  EXPECT_FALSE(ui.run.diverged_noted);
  for (const Banner& x : StatusBanners(ui, s)) EXPECT_NE(x.kind, BannerKind::kError) << x.text;
  // Played again, the reset run (the scenario's own controller) steps.
  ui.run.playing = true;
  AdvanceFrame(ui, s, q, 0.05);
  EXPECT_GT(s.sim().time(), 0.);
}

TEST(UiLoop, AMachineThatCannotKeepUpRunsSlowerAndSaysSo) {
  Session s(Default());
  UiState ui;
  RequestQueue q;
  ui.run.speed = 20.;
  const double frame = 1. / 30.;
  for (int k = 0; k < 30; ++k) AdvanceFrame(ui, s, q, frame, 1e-5);  // 10 µs of stepping a frame
  const double asked = 30 * frame * ui.run.speed;
  EXPECT_GT(s.sim().time(), 0.);
  EXPECT_LT(s.sim().time(), 0.5 * asked);
  EXPECT_LT(ui.run.rtf, ui.run.speed);
  EXPECT_TRUE(Lagging(ui));
  bool said = false;
  for (const Banner& b : StatusBanners(ui, s))
    said |= b.kind == BannerKind::kLagging && b.text.find("cannot keep up") != std::string::npos;
  EXPECT_TRUE(said);
  // With the time it needs, it catches up and the banner goes.
  ui.run.speed = 1.;
  for (int k = 0; k < 60; ++k) AdvanceFrame(ui, s, q, frame, std::numeric_limits<double>::infinity());
  EXPECT_FALSE(Lagging(ui));
  for (const Banner& b : StatusBanners(ui, s)) EXPECT_NE(b.kind, BannerKind::kLagging) << b.text;
}

TEST(UiLoop, FixedStepsFollowWallTimeTimesSpeed) {
  Session s(Default());
  UiState ui;
  RequestQueue q;
  ui.run.speed = 0.5;
  for (int k = 0; k < 10; ++k) AdvanceFrame(ui, s, q, 0.02);
  EXPECT_NEAR(s.sim().time(), 10 * 0.02 * 0.5, 1.5 * s.scenario().control_dt());
  ui.run.playing = false;
  AdvanceFrame(ui, s, q, 0.02);
  const double t = s.sim().time();
  q.post(StepOnce{});
  AdvanceFrame(ui, s, q, 0.02);
  EXPECT_NEAR(s.sim().time() - t, s.scenario().control_dt(), 1e-12);
  // A budget too small for the request: the run goes slower and says so.
  const AdvanceResult r = s.advance(10., 1e-4);
  EXPECT_TRUE(r.limited);
  EXPECT_LT(r.sim_seconds, 10.);
}

TEST(UiSession, ScheduledFailureFiresAtItsTime) {
  Session s(Default());
  RequestQueue q;
  q.post(ScheduleFailure{6, 0.05, true});
  ApplyRequests(s, q);
  while (s.sim().time() < 0.049) ASSERT_TRUE(s.step());
  EXPECT_FALSE(s.sim().failed()[6]);
  ASSERT_TRUE(s.step());
  ASSERT_TRUE(s.step());
  EXPECT_TRUE(s.sim().failed()[6]);
  EXPECT_TRUE(s.schedule()[0].done);
}

TEST(UiSession, ExportWritesTheRunFormats) {
  Session s(Default());
  for (int k = 0; k < 50; ++k) ASSERT_TRUE(s.step());
  const std::string dir = std::string(SNAKESIM_BINARY_DIR) + "/test_ui_export";
  std::filesystem::remove_all(dir);
  RequestQueue q;
  q.post(ExportSession{dir});
  const std::vector<std::string> msg = ApplyRequests(s, q);
  ASSERT_EQ(msg.size(), 1u);
  EXPECT_NE(msg[0].find("exported"), std::string::npos) << msg[0];
  std::ifstream in(dir + "/trace.csv");
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  EXPECT_EQ(line + "\n", TraceHeader(s.scenario().robot.n));
  int rows = 0;
  while (std::getline(in, line)) ++rows;
  EXPECT_EQ(rows, 50);
  std::ifstream m(dir + "/metrics.json");
  const std::string json((std::istreambuf_iterator<char>(m)), std::istreambuf_iterator<char>());
  EXPECT_NE(json.find("\"control_steps\": 50"), std::string::npos) << json;
  // The session goes on after an export, and the next export has the new rows.
  for (int k = 0; k < 10; ++k) ASSERT_TRUE(s.step());
  q.post(ExportSession{dir});
  ApplyRequests(s, q);
  std::ifstream in2(dir + "/trace.csv");
  rows = -1;
  while (std::getline(in2, line)) ++rows;
  EXPECT_EQ(rows, 60);
}

TEST(UiSession, PlantFrictionAndScenarioChangesResetTheRun) {
  Session s(Default());
  RequestQueue q;
  ControllerGains g = s.gains();
  g.K_w1(0) = 1.25;
  q.post(SetGains{g});
  ApplyRequests(s, q);
  for (int k = 0; k < 100; ++k) ASSERT_TRUE(s.step());
  // Friction (Table II) and the plant (the analytic model), as the scenario section's apply posts them.
  Scenario sc = s.scenario();
  sc.plant_friction = FrictionParams::TableII();
  sc.controller_friction = sc.plant_friction;
  sc.plant.type = PlantType::kModel;
  q.post(RebuildRun{sc});
  std::vector<std::string> msg = ApplyRequests(s, q);
  ASSERT_EQ(msg.size(), 1u);
  EXPECT_NE(msg[0].find("run reset"), std::string::npos) << msg[0];
  EXPECT_EQ(s.sim().time(), 0.);
  EXPECT_EQ(s.rows(), 0);
  EXPECT_TRUE(s.history().empty());
  EXPECT_EQ(s.sim().scenario().plant.type, PlantType::kModel);
  EXPECT_EQ(s.sim().scenario().plant_friction.mu_n, FrictionParams::TableII().mu_n);
  EXPECT_EQ(s.gains().K_w1(0), 1.25);  // the same scenario: live gains stay
  ASSERT_TRUE(s.step());
  // Another scenario: its own gains, reference and robot.
  q.post(RebuildRun{LoadScenario(ResolveScenarioPath("case1_sine"))});
  msg = ApplyRequests(s, q);
  EXPECT_EQ(s.scenario().name, "case1_sine");
  EXPECT_EQ(s.sim().time(), 0.);
  EXPECT_EQ(s.gains().K_w1, s.built_gains().K_w1);
  EXPECT_EQ(s.reference_mode(), ReferenceMode::kScripted);
  // An invalid edit is refused with a message and the run goes on untouched.
  ASSERT_TRUE(s.step());
  Scenario bad = s.scenario();
  bad.robot.m = -1.;
  q.post(RebuildRun{bad});
  msg = ApplyRequests(s, q);
  ASSERT_EQ(msg.size(), 1u);
  EXPECT_EQ(msg[0].rfind("not applied", 0), 0u) << msg[0];
  EXPECT_GT(s.sim().time(), 0.);
}

// The scripted references offer every registered file but the current scenario's, and follow a switch of
// scenario: the file left behind comes back, the new one goes.
TEST(UiSession, ScriptedReferencesLeaveOutTheCurrentScenarioAndFollowASwitch) {
  const std::vector<ScriptedSource> all = RegisteredReferences();
  ASSERT_GT(all.size(), 3u);
  Session s(LoadScenario(ResolveScenarioPath("paper/case1_right_turn")), all);
  const auto offered = [&s](const std::string& name) {
    for (std::size_t i = 1; i < s.sources().size(); ++i)
      if (s.sources()[i].label == "reference of " + name) return true;
    return false;
  };
  EXPECT_EQ(s.sources().size(), all.size());  // its own first, then all but the one from its file
  EXPECT_FALSE(offered("paper/case1_right_turn"));
  EXPECT_TRUE(offered("default"));
  RequestQueue q;
  q.post(RebuildRun{Default()});
  ApplyRequests(s, q);
  EXPECT_EQ(s.sources().size(), all.size());
  EXPECT_TRUE(offered("paper/case1_right_turn"));
  EXPECT_FALSE(offered("default"));
  EXPECT_EQ(s.sources()[0].scenario.name, "default");
  // An edit of the same scenario keeps the list and the chosen entry.
  const int last = static_cast<int>(s.sources().size()) - 1;
  s.use_scripted(last);
  Scenario edited = s.scenario();
  edited.robot.m *= 1.1;
  q.post(RebuildRun{edited});
  ApplyRequests(s, q);
  EXPECT_EQ(s.sources().size(), all.size());
  EXPECT_EQ(s.scripted_source(), last);
}

TEST(UiSession, RebuildWithNewNResizesEverything) {
  Session s(Default());
  Scenario sc = s.scenario();
  sc.robot.n = 6;
  RequestQueue q;
  q.post(RebuildRun{sc});
  ApplyRequests(s, q);
  EXPECT_EQ(s.sim().time(), 0.);
  ASSERT_TRUE(s.step());
  EXPECT_EQ(s.sim().true_state().links(), 6);
  EXPECT_EQ(s.history().tau.size(), 5u);
  EXPECT_EQ(JointScreenPositions(ViewTransform{}, s).size(), 5u);
}

}  // namespace
}  // namespace snakesim::ui
