// The whole UI frame (ui/frame.h) driven through Dear ImGui with synthetic input and no window or GL
// context (ImGui builds draw lists without a renderer): hovering and clicking a joint in the viewport
// fails it; holding A steers the operator reference left; Space pauses; the plot widget's ticks.
#include <gtest/gtest.h>
#include <imgui.h>

#include "io/scenario_file.h"
#include "session/commands.h"
#include "session/gamepad.h"
#include "session/keys.h"
#include "session/loop.h"
#include "ui/frame.h"
#include "ui/plot.h"
#include "ui/view_update.h"

namespace snakesim::ui {
namespace {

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

// GLFW's gamepad state as glfwGetGamepadState fills it: 6 axes, 15 buttons.
struct PadState {
  float axes[gamepad::kAxes] = {0, 0, 0, 0, -1, -1};  // triggers rest at −1
  unsigned char buttons[gamepad::kButtons] = {};
};

TEST(UiGamepad, StateBecomesInputAndButtonsActOnThePress) {
  gamepad::Edges edges;
  PadState st;
  st.axes[gamepad::kAxisLeftY] = -1.f;   // stick pushed forward
  st.axes[gamepad::kAxisLeftX] = -0.5f;  // and to the left
  st.buttons[gamepad::kButtonStart] = gamepad::kPress;
  GamepadInput in = gamepad::FromState(st.axes, st.buttons, "test pad", &edges);
  EXPECT_TRUE(in.present);
  EXPECT_STREQ(in.name, "test pad");
  EXPECT_TRUE(in.start);
  EXPECT_FALSE(in.stop);
  OperatorCommand c;
  const SteeringLimits lim;
  ASSERT_TRUE(CommandFromGamepad(in, lim, &c));
  EXPECT_DOUBLE_EQ(c.speed, lim.max_speed);
  EXPECT_NEAR(c.turn_rate, lim.max_turn * (0.5 - lim.dead_zone) / (1. - lim.dead_zone), 1e-6);  // left: > 0
  // Held: no second press. Released and pressed again: a press.
  EXPECT_FALSE(gamepad::FromState(st.axes, st.buttons, "", &edges).start);
  st.buttons[gamepad::kButtonStart] = 0;
  EXPECT_FALSE(gamepad::FromState(st.axes, st.buttons, "", &edges).start);
  st.buttons[gamepad::kButtonStart] = gamepad::kPress;
  st.buttons[gamepad::kButtonB] = gamepad::kPress;
  in = gamepad::FromState(st.axes, st.buttons, nullptr, &edges);
  EXPECT_TRUE(in.start);
  EXPECT_TRUE(in.stop);
  EXPECT_STREQ(in.name, "");
  // Inside the dead zone the stick does nothing (the keys keep the say).
  PadState idle;
  idle.axes[gamepad::kAxisLeftX] = 0.1f;
  EXPECT_FALSE(CommandFromGamepad(gamepad::FromState(idle.axes, idle.buttons, "", &edges), lim, &c));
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

TEST(UiPlot, NiceTicks) {
  const std::vector<double> t = NiceTicks(-0.37, 1.2, 6);
  ASSERT_FALSE(t.empty());
  const double step = t[1] - t[0];
  EXPECT_NEAR(step, 0.5, 1e-12);
  EXPECT_NEAR(t.front(), 0., 1e-12);
  EXPECT_NEAR(t.back(), 1.0, 1e-12);
  EXPECT_TRUE(NiceTicks(1., 1., 5).empty());
  EXPECT_EQ(NiceTicks(0., 100., 5).size(), 6u);  // 0, 20, …, 100
}

}  // namespace
}  // namespace snakesim::ui
