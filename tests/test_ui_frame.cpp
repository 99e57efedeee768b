// The whole UI frame (ui/frame.h) driven through Dear ImGui with synthetic input and no window or GL
// context (ImGui builds draw lists without a renderer): hovering and clicking a joint in the viewport
// fails it; holding A steers the operator reference left; Space pauses; a gamepad steers, stops and pauses.
#include <gtest/gtest.h>
#include <imgui.h>

#include "io/scenario_file.h"
#include "session/commands.h"
#include "session/gamepad.h"
#include "session/keys.h"
#include "session/loop.h"
#include "tests/test_support.h"
#include "ui/frame.h"
#include "ui/view_update.h"

namespace snakesim::ui {
namespace {

using test::PadState;

// An ImGui context with a built font atlas and a 1280×800 display, nothing else.
class HeadlessUi {
 public:
  HeadlessUi() : session(LoadScenario(ResolveScenarioPath("default"))) {
    ctx_ = ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.DisplaySize = ImVec2(1280, 800);
    unsigned char* px;
    int w, h;
    io.Fonts->GetTexDataAsRGBA32(&px, &w, &h);
  }
  ~HeadlessUi() { ImGui::DestroyContext(ctx_); }
  void frame(double dt = 1. / 60., const GamepadInput& pad = {}) {
    ImGui::GetIO().DeltaTime = static_cast<float>(dt);
    ImGui::NewFrame();
    DrawFrame(ui, session, queue, {dt, pad});
    ImGui::Render();
    AdvanceFrame(ui, session, queue, dt);
  }
  ImGuiIO& io() { return ImGui::GetIO(); }

  Session session;
  UiState ui;
  RequestQueue queue;

 private:
  ImGuiContext* ctx_;
};

TEST(UiFrame, ClickingAJointInTheViewportFailsIt) {
  HeadlessUi h;
  h.ui.run.playing = false;
  h.frame();
  h.frame();  // the panels have their rectangles, the view has been fitted
  const std::vector<Eigen::Vector2d> joints = JointScreenPositions(h.ui.view, h.session);
  Eigen::Vector2d lo, hi;
  ViewArea(h.ui, &lo, &hi);
  const int k = 3;
  const Eigen::Vector2d p = joints[k];
  ASSERT_TRUE(p.x() > lo.x() && p.x() < hi.x() && p.y() > lo.y() && p.y() < hi.y()) << p.transpose();
  h.io().MousePos = ImVec2(static_cast<float>(p.x()), static_cast<float>(p.y()));
  h.frame();
  EXPECT_EQ(h.ui.hovered_joint, k);
  h.io().MouseDown[0] = true;
  h.frame();
  h.io().MouseDown[0] = false;
  h.frame();
  EXPECT_TRUE(h.session.joint_failed(k));
  h.ui.run.playing = true;
  h.frame(0.05);
  EXPECT_TRUE(h.session.sim().failed()[k]);
  // A drag that starts on the joint pans instead of toggling it.
  h.ui.run.playing = false;
  h.frame();
  const Eigen::Vector2d q = JointScreenPositions(h.ui.view, h.session)[k];
  h.io().MousePos = ImVec2(static_cast<float>(q.x()), static_cast<float>(q.y()));
  h.frame();
  h.io().MouseDown[0] = true;
  h.frame();
  for (int i = 1; i <= 5; ++i) {
    h.io().MousePos = ImVec2(static_cast<float>(q.x() + 10 * i), static_cast<float>(q.y()));
    h.frame();
  }
  h.io().MouseDown[0] = false;
  h.frame();
  EXPECT_TRUE(h.session.joint_failed(k));
  EXPECT_FALSE(h.ui.view_options.follow_head);
}

TEST(UiFrame, HoldingASteersTheOperatorReferenceLeft) {
  HeadlessUi h;
  h.frame();
  const double w0 = h.session.sim().last_row().ref.w(2);
  h.io().KeysDown[key::kA] = true;
  h.io().KeysDown[key::kW] = true;
  for (int i = 0; i < 30; ++i) h.frame(1. / 30.);
  h.io().KeysDown[key::kA] = false;
  h.io().KeysDown[key::kW] = false;
  h.frame(1. / 30.);
  EXPECT_EQ(h.session.reference_mode(), ReferenceMode::kOperator);
  EXPECT_GT(h.session.operator_command().turn_rate, 0.);
  EXPECT_GT(h.session.operator_command().speed, 0.05);
  EXPECT_GT(h.session.sim().last_row().ref.w(2) - w0, 0.2);
}

TEST(UiFrame, SpacePausesAndHelpOpens) {
  HeadlessUi h;
  h.frame();
  ASSERT_TRUE(h.ui.run.playing);
  h.io().KeysDown[key::kSpace] = true;
  h.frame();
  h.io().KeysDown[key::kSpace] = false;
  h.frame();
  EXPECT_FALSE(h.ui.run.playing);
  const double t = h.session.sim().time();
  h.frame();
  EXPECT_EQ(h.session.sim().time(), t);
  h.io().KeysDown[key::kF1] = true;
  h.frame();
  h.io().KeysDown[key::kF1] = false;
  h.frame();
  EXPECT_TRUE(h.ui.show_help);
}

TEST(UiFrame, AGamepadSteersLeftStopsAndPauses) {
  HeadlessUi h;
  h.frame();
  const double w0 = h.session.sim().last_row().ref.w(2);
  gamepad::Edges edges;
  PadState st;
  st.axes[gamepad::kAxisLeftY] = -0.8f;
  st.axes[gamepad::kAxisRightX] = -1.f;  // the right stick turns too
  for (int i = 0; i < 30; ++i) h.frame(1. / 30., gamepad::FromState(st.axes, st.buttons, "pad", &edges));
  EXPECT_EQ(h.session.reference_mode(), ReferenceMode::kOperator);
  EXPECT_NEAR(h.session.operator_command().turn_rate, h.ui.steering.max_turn, 1e-9);
  EXPECT_GT(h.session.operator_command().speed, 0.1);
  EXPECT_GT(h.session.sim().last_row().ref.w(2) - w0, 0.3);
  // Stick released, B pressed: the operator stops.
  PadState rest;
  rest.buttons[gamepad::kButtonB] = gamepad::kPress;
  h.frame(1. / 30., gamepad::FromState(rest.axes, rest.buttons, "pad", &edges));
  h.frame(1. / 30., gamepad::FromState(rest.axes, rest.buttons, "pad", &edges));
  EXPECT_EQ(h.session.operator_command().speed, 0.);
  EXPECT_EQ(h.session.operator_command().turn_rate, 0.);
  // Start pauses; held, it does not toggle again.
  ASSERT_TRUE(h.ui.run.playing);
  rest.buttons[gamepad::kButtonStart] = gamepad::kPress;
  for (int i = 0; i < 3; ++i) h.frame(1. / 30., gamepad::FromState(rest.axes, rest.buttons, "pad", &edges));
  EXPECT_FALSE(h.ui.run.playing);
}

}  // namespace
}  // namespace snakesim::ui
