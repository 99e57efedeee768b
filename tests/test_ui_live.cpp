// Issue 25's window defects, driven through the same frame function as the window (ui/frame.h) with
// synthetic ImGui input: a Ctrl+drag with follow on keeps the spring's target where the cursor is, a
// Ctrl+click off a link does nothing, a replay shows the run's controls disabled, angles are wrapped, and no
// text is cut off at a panel's edge at 800×500 or 1600×1000.
#include <gtest/gtest.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "io/scenario_file.h"
#include "session/commands.h"
#include "session/loop.h"
#include "session/registry.h"
#include "session/scene.h"
#include "sim/angles.h"
#include "tests/test_support.h"
#include "ui/frame.h"
#include "ui/headless/renderer.h"
#include "ui/view_update.h"

namespace snakesim::ui {
namespace {

// An ImGui context with a built font atlas and a 1280×800 display (no rasteriser).
class LiveUi {
 public:
  explicit LiveUi(const Scenario& sc = test::Default()) : session(sc) {
    ctx_ = ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.DisplaySize = ImVec2(1280, 800);
    unsigned char* px;
    int w, h;
    io.Fonts->GetTexDataAsRGBA32(&px, &w, &h);
  }
  ~LiveUi() { ImGui::DestroyContext(ctx_); }
  void frame(double dt = 1. / 60.) {
    ImGui::GetIO().DeltaTime = static_cast<float>(dt);
    ImGui::NewFrame();
    DrawFrame(ui, session, queue, {dt, {}});
    ImGui::Render();
    AdvanceFrame(ui, session, queue, dt, 1.);  // a generous budget: every frame advances dt
  }
  ImGuiIO& io() { return ImGui::GetIO(); }
  void mouse(const Eigen::Vector2d& p) {
    io().MousePos = ImVec2(static_cast<float>(p.x()), static_cast<float>(p.y()));
  }

  Session session;
  UiState ui;
  RequestQueue queue;

 private:
  ImGuiContext* ctx_;
};

Eigen::Vector2d LinkCentre(const Session& s, int link) {
  const SnakeGeometry g = SnakeGeometryOf(s.scenario().robot, s.sim().true_state());
  return 0.5 * (g.links[link].tail + g.links[link].head);
}

TEST(UiLive, ACtrlDragWithFollowOnKeepsTheTargetWhereTheCursorIs) {
  // Issue 25 #3: the view re-centred during a link drag, so the cursor's world point (the spring's target)
  // ran ahead of the robot and flung it.
  LiveUi h;
  ASSERT_TRUE(h.ui.view_options.follow_head);
  h.ui.run.playing = true;
  h.frame();
  h.frame();
  h.mouse(h.ui.view.to_screen(LinkCentre(h.session, 4)));
  h.io().KeyCtrl = true;
  h.frame();
  h.io().MouseDown[0] = true;
  h.frame();
  ASSERT_TRUE(h.session.drag()) << "the Ctrl+press on link 5 grabbed it";
  const Eigen::Vector2d at = h.ui.view.to_screen(LinkCentre(h.session, 4)) + Eigen::Vector2d(60., -40.);
  h.mouse(at);
  h.frame();
  const Eigen::Vector2d target = h.session.drag()->target;
  double drift = 0.;
  for (int k = 0; k < 120; ++k) {  // 2 s with the mouse held still
    h.frame();
    ASSERT_TRUE(h.session.drag());
    drift = std::max(drift, (h.session.drag()->target - target).norm());
  }
  EXPECT_LT(drift, 1e-9) << "the target moved " << drift << " m while the cursor stood still";
  h.io().MouseDown[0] = false;
  h.frame();
  EXPECT_FALSE(h.session.drag());
  EXPECT_TRUE(h.ui.view_options.follow_head) << "follow is back on after the drag";
}

TEST(UiLive, ACtrlClickOffALinkDoesNothing) {
  LiveUi h;
  h.ui.run.playing = false;
  h.frame();
  h.frame();
  const Eigen::Vector2d far = h.ui.view.to_screen(LinkCentre(h.session, 0) + Eigen::Vector2d(0.0, 0.45));
  h.mouse(far);
  h.io().KeyCtrl = true;
  h.frame();
  const Eigen::Vector2d origin = h.ui.view.origin;
  const double zoom = h.ui.view.pixels_per_meter;
  const Eigen::Vector2d world_before = h.ui.view.to_world(far);
  h.io().MouseDown[0] = true;
  h.frame();
  for (int k = 1; k <= 10; ++k) {
    h.mouse(far + Eigen::Vector2d(12. * k, 8. * k));
    h.frame();
  }
  h.io().MouseDown[0] = false;
  h.frame();
  EXPECT_FALSE(h.session.drag());
  EXPECT_TRUE(h.ui.view_options.follow_head) << "a Ctrl+drag on the ground turned follow off";
  EXPECT_EQ(h.ui.view.pixels_per_meter, zoom);
  EXPECT_LT((h.ui.view.to_world(far) - world_before).norm(), 1e-9) << "the view was panned";
  (void)origin;
}

TEST(UiLive, AReplayShowsTheControlsItDoesNotHonourDisabled) {
  // Issue 25 #11: the fail / repair / schedule controls were enabled in a replay, where they do nothing.
  LiveUi h;
  for (int k = 0; k < 300; ++k) ASSERT_TRUE(h.session.step());
  h.ui.open_sections = {"joints", "steering"};
  h.ui.run.playing = false;
  h.frame();
  h.frame();
  EXPECT_EQ(h.ui.disabled_widgets.count("joints.repair_all"), 0u) << "live: enabled";
  EXPECT_EQ(h.ui.disabled_widgets.count("joints.schedule_add"), 0u);
  h.ui.timeline.replay = true;
  h.ui.timeline.row = 0;
  h.ui.open_sections = {"joints", "steering"};
  h.frame();
  h.frame();
  EXPECT_EQ(h.ui.disabled_widgets.count("joints.repair_all"), 1u);
  EXPECT_EQ(h.ui.disabled_widgets.count("joints.schedule_add"), 1u);
}

TEST(UiLive, AnglesAreShownWrappedWithTheirTurns) {
  // Issue 25 #6: the joints table showed +552°, θ_h reached 216 rad in the plots.
  EXPECT_NEAR(WrapAngle(552. * M_PI / 180.) * 180. / M_PI, -168., 1e-9);
  EXPECT_EQ(Winding(552. * M_PI / 180.), 2);
  EXPECT_EQ(Winding(-208. * M_PI / 180.), -1);
  EXPECT_NEAR(WrapAngle(-208. * M_PI / 180.) * 180. / M_PI, 152., 1e-9);
  EXPECT_EQ(WrapAngle(-M_PI), M_PI) << "(−π, π]";
  History hist;
  hist.sample_period = 0.;
  hist.clear(1);
  TraceRow row;
  row.x.q = Eigen::VectorXd::Zero(4);
  row.tau = Eigen::VectorXd::Zero(1);
  int breaks = 0;
  for (int k = 0; k < 2000; ++k) {  // θ_h winds 216 rad, θ_h^r the other way
    row.t = 0.01 * k;
    row.x.q(2) = 0.108 * k;
    row.ref.w = Eigen::Vector3d(0., 0., -0.05 * k);
    hist.add(row);
  }
  for (std::size_t i = 0; i < hist.size(); ++i) {
    if (std::isnan(hist.theta_hw[i])) {
      ++breaks;
      continue;
    }
    // θ_h^r wrapped; θ_h on its branch: the gap drawn is the heading error e_θ, and θ_h is θ_h mod 2π.
    if (std::isnan(hist.thetarw[i])) continue;  // θ_h^r's own break
    EXPECT_GT(hist.thetarw[i], -M_PI);
    EXPECT_LE(hist.thetarw[i], M_PI);
    EXPECT_NEAR(hist.thetarw[i] - hist.theta_hw[i], hist.e_theta[i], 1e-12);
    EXPECT_NEAR(WrapAngle(hist.theta_hw[i]), WrapAngle(hist.theta_h[i]), 1e-9);
  }
  EXPECT_NEAR(hist.theta_h.back(), 0.108 * 1999, 1e-9) << "the unwrapped series is kept for the toggle";
  // θ_h's line breaks where θ_h^r wraps (0.05 × 1999 / 2π ≈ 16 times) and where e_θ does (0.158 × 1999 / 2π
  // ≈ 50 times), at most once per sample.
  EXPECT_GE(breaks, 15);
  EXPECT_LE(breaks, 68);
  // The case that the screenshot case2_joint5_failed_20s showed: θ_h^r just below π, θ_h just past it.
  // Wrapped each on its own they sat 2π apart; θ_h is drawn beside its reference.
  hist.clear(1);
  row.ref.w = Eigen::Vector3d(0., 0., M_PI - 0.01);
  row.x.q(2) = M_PI + 0.05;
  hist.add(row);
  EXPECT_NEAR(hist.theta_hw.back() - hist.thetarw.back(), 0.06, 1e-12);
}

// The number of glyph vertices drawn to the left or right of their clip rectangle (text cut off at a
// window's edge), and the windows that have them. A glyph samples the font atlas's glyphs; shapes sample
// its white pixel, and anti-aliased lines its baked line textures (TexUvLines), both left out.
// The foreground list (the status banners over the view) counts glyphs right of the view (over a panel).
int ClippedGlyphs(std::string* where, float view_right) {
  const ImDrawData* d = ImGui::GetDrawData();
  const ImFontAtlas* atlas = ImGui::GetIO().Fonts;
  const ImVec2 white = atlas->TexUvWhitePixel;
  ImVec4 lines(1e9f, 1e9f, -1e9f, -1e9f);  // the baked lines' uv rectangle
  for (const ImVec4& u : atlas->TexUvLines) {
    lines.x = std::min({lines.x, u.x, u.z}), lines.y = std::min({lines.y, u.y, u.w});
    lines.z = std::max({lines.z, u.x, u.z}), lines.w = std::max({lines.w, u.y, u.w});
  }
  const auto in_lines = [&](const ImVec2& uv) {
    return uv.x >= lines.x - 1e-6f && uv.x <= lines.z + 1e-6f && uv.y >= lines.y - 1e-6f &&
           uv.y <= lines.w + 1e-6f;
  };
  int clipped = 0;
  for (int l = 0; l < d->CmdListsCount; ++l) {
    const ImDrawList* dl = d->CmdLists[l];
    for (const ImDrawCmd& c : dl->CmdBuffer) {
      for (unsigned i = c.IdxOffset; i < c.IdxOffset + c.ElemCount; ++i) {
        const ImDrawVert& v =
            dl->VtxBuffer[static_cast<int>(dl->IdxBuffer[static_cast<int>(i)] + c.VtxOffset)];
        if ((std::abs(v.uv.x - white.x) < 1e-6f && std::abs(v.uv.y - white.y) < 1e-6f) || in_lines(v.uv))
          continue;
        const std::string name = dl->_OwnerName ? dl->_OwnerName : "?";
        const float right = name == "##Foreground" ? std::min(view_right, c.ClipRect.z) : c.ClipRect.z;
        if (v.pos.x < c.ClipRect.x - 1.f || v.pos.x > right + 1.f) {
          ++clipped;
          if (where->find(" " + name + " ") == std::string::npos)
            *where += " " + name + " (a glyph at x = " + std::to_string(static_cast<int>(v.pos.x)) +
                      ", y = " + std::to_string(static_cast<int>(v.pos.y)) + ", clip x " +
                      std::to_string(static_cast<int>(c.ClipRect.x)) + " … " +
                      std::to_string(static_cast<int>(c.ClipRect.z)) + ") ";
        }
      }
    }
  }
  return clipped;
}

void NoTextCutOff(int w, int h, const Session& s, const std::string& name) {
  HeadlessRenderer r(w, h);
  ASSERT_TRUE(r.ok()) << r.error();
  UiState ui;
  ui.scenario_names = ListScenarios();
  ui.show_toolbar = ui.show_controls = ui.show_plots = true;
  ui.show_help = false;
  ui.export_dir = "/home/someone/.local/share/snakesim";
  UiState::Message m;
  m.text =
      "video: /home/someone/.local/share/snakesim/snakesim-20261222-111942.mp4 (0.2 MB, 23 frames = "
      "0.77 s at 30 fps: 0.77 s of simulated time at 1x)";
  m.wall_time = 0.;
  ui.messages.push_back(m);
  RequestQueue q;
  for (const char* tab : {"tracking", "errors", "cost"}) {
    std::string where;
    int clipped = 0;
    for (const std::vector<std::string>& open :
         {std::vector<std::string>{"steering", "joints", "gains"}, {"scenario", "view"}, {"export"}}) {
      for (int k = 0; k < 3; ++k) {
        ui.open_sections = open;
        ui.select_plot_tab = tab;
        ui.run.playing = false;
        r.frame(ui, s, q, {}, false);
        q.items.clear();
      }
      Eigen::Vector2d lo, hi;
      ViewArea(ui, &lo, &hi);
      clipped += ClippedGlyphs(&where, static_cast<float>(hi.x()));
    }
    EXPECT_EQ(clipped, 0) << name << ", " << w << "x" << h << ", plots tab " << tab << ": text cut off in"
                          << where;
  }
}

class UiLiveClipping : public ::testing::TestWithParam<std::pair<int, int>> {};

TEST_P(UiLiveClipping, NoTextIsCutOffAtAPanelsEdge) {
  // Issue 25 #9: the Export panel's help lines ran past the panel's edge; the plots' legends were clipped
  // at 800×500. Every section open, each plot tab in turn; peg_field (scripted, Box2D) and the default
  // scenario (operator steering); a long message (a video's path) in the banner over the view.
  const auto [w, h] = GetParam();
  for (const char* name : {"peg_field", "default"}) {
    Session s(LoadScenario(ResolveScenarioPath(name)), RegisteredReferences());
    while (s.sim().time() < 3.) ASSERT_TRUE(s.step());
    NoTextCutOff(w, h, s, name);
  }
}

INSTANTIATE_TEST_SUITE_P(Sizes, UiLiveClipping,
                         ::testing::Values(std::make_pair(800, 500), std::make_pair(1600, 1000)));

}  // namespace
}  // namespace snakesim::ui
