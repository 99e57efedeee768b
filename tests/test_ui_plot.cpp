// The plot widget's axis ticks (ui/plot.h) and the polyline reductions behind its curves (ui/draw_util.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "ui/draw_util.h"
#include "ui/plot.h"

namespace snakesim::ui {
namespace {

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

// Distance of p from the polyline q.
float UiPlotDistanceToPolyline(ImVec2 p, const std::vector<ImVec2>& q) {
  float best = 1e9f;
  for (std::size_t i = 0; i + 1 < q.size(); ++i) {
    const float dx = q[i + 1].x - q[i].x, dy = q[i + 1].y - q[i].y, l2 = dx * dx + dy * dy;
    const float u = l2 > 0.f ? std::clamp(((p.x - q[i].x) * dx + (p.y - q[i].y) * dy) / l2, 0.f, 1.f) : 0.f;
    best = std::min(best, std::hypot(q[i].x + u * dx - p.x, q[i].y + u * dy - p.y));
  }
  return best;
}

TEST(UiPlot, SimplifiedPolylinesStayWithinTheToleranceAndKeepSpikes) {
  std::vector<ImVec2> pts;  // one point per pixel column: a slow sine, a straight run, a one-column spike
  for (int x = 0; x < 600; ++x) {
    float y = 100.f + 40.f * std::sin(0.02f * static_cast<float>(std::min(x, 300)));
    if (x == 450) y -= 60.f;
    pts.emplace_back(static_cast<float>(x), y);
  }
  std::vector<ImVec2> s = pts;
  SimplifyPolyline(&s, 0.3f);
  EXPECT_LT(s.size(), pts.size() / 4) << "the straight run and the smooth sine lose most points";
  EXPECT_EQ(s.front().x, pts.front().x);
  EXPECT_EQ(s.back().x, pts.back().x);
  float worst = 0.f;
  for (const ImVec2& p : pts) worst = std::max(worst, UiPlotDistanceToPolyline(p, s));
  EXPECT_LE(worst, 0.3f + 1e-4f);
  EXPECT_TRUE(std::any_of(s.begin(), s.end(), [](ImVec2 p) { return p.x == 450.f; })) << "the spike is kept";
  // Thinning drops the points closer than min_px to the last kept one, and keeps both ends.
  std::vector<ImVec2> dense;
  for (int k = 0; k <= 1000; ++k) dense.emplace_back(0.1f * static_cast<float>(k), 0.f);
  const std::vector<ImVec2> t = ThinPolyline(dense, 1.f);
  EXPECT_GE(t.size(), 100u);
  EXPECT_LE(t.size(), 102u);
  EXPECT_EQ(t.back().x, dense.back().x);
  EXPECT_EQ(WholePixels(1.5f), 2.f);
  EXPECT_EQ(WholePixels(0.3f), 1.f);
}

// An ImGui context of an 800×500 window with its font atlas built, for drawing plots outside a frame loop.
ImGuiContext* PlotTestContext() {
  ImGuiContext* ctx = ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.DisplaySize = ImVec2(800, 500);
  io.DeltaTime = 1.f / 60.f;
  unsigned char* px;
  int tw, th;
  io.Fonts->GetTexDataAsRGBA32(&px, &tw, &th);
  return ctx;
}

// Issue 25 #9: in a narrow plot (the θ_h plot at 800×500) the y label ran past the plot's right edge, over
// the next plot. Every glyph of the title, the y label and the legend stays inside the plot's rectangle.
TEST(UiPlot, ANarrowPlotKeepsItsTextInsideItsRectangle) {
  ImGuiContext* ctx = PlotTestContext();
  ImGuiIO& io = ImGui::GetIO();
  const std::vector<double> x = {0., 1., 2., 3.}, y = {0., 0.5, 0.2, 0.4};
  const ImVec2 white = io.Fonts->TexUvWhitePixel;
  for (const float width : {120.f, 160.f, 400.f}) {
    ImGui::NewFrame();
    ImDrawList* dl = ImGui::GetForegroundDrawList();
    const int first = dl->VtxBuffer.Size;
    PlotOptions o;
    o.title = "θ_h", o.y_label = "[rad], wrapped", o.x_label = "t [s]";
    const ImVec2 p0(100.f, 100.f), p1(100.f + width, 260.f);
    DrawPlot(dl, p0, p1, o,
             {{"θ_h^r", x.data(), y.data(), 4, IM_COL32(255, 160, 0, 255), 1.5f, true},
              {"θ_h", x.data(), y.data(), 4, IM_COL32(80, 180, 255, 255)}});
    int outside = 0, glyphs = 0;
    for (int i = first; i < dl->VtxBuffer.Size; ++i) {
      const ImDrawVert& v = dl->VtxBuffer[i];
      if (std::abs(v.uv.x - white.x) < 1e-6f && std::abs(v.uv.y - white.y) < 1e-6f) continue;
      ++glyphs;
      if (v.pos.x < p0.x - 0.5f || v.pos.x > p1.x + 0.5f || v.pos.y < p0.y - 0.5f || v.pos.y > p1.y + 0.5f)
        ++outside;
    }
    EXPECT_GT(glyphs, 0) << width;
    EXPECT_EQ(outside, 0) << "a plot " << width << " px wide draws text outside its rectangle";
    ImGui::EndFrame();
  }
  ImGui::DestroyContext(ctx);
}

// The θ_h plot at 800×500 (case2_right_turn): too short for its title, y label and two legend lines, it
// drew nothing at all. A plot too short for its legend drops the legend and draws the data; one too small
// for any data shows its title.
TEST(UiPlot, AShortPlotDropsItsLegendAndKeepsItsData) {
  ImGuiContext* ctx = PlotTestContext();
  ImGuiIO& io = ImGui::GetIO();
  const std::vector<double> x = {0., 1., 2., 3.}, y = {0., 0.5, 0.2, 0.4};
  const ImU32 blue = IM_COL32(80, 180, 255, 255);
  const ImVec2 white = io.Fonts->TexUvWhitePixel;
  // The vertices in the series' colour (its line; the legend's sample too, when there is a legend), and the
  // glyphs, in a plot of the given height.
  auto draw = [&](float height, int* line, int* glyphs) {
    ImGui::NewFrame();
    ImDrawList* dl = ImGui::GetForegroundDrawList();
    const int first = dl->VtxBuffer.Size;
    PlotOptions o;
    o.title = "θ_h", o.y_label = "[rad], wrapped", o.x_label = "t [s]";
    DrawPlot(dl, ImVec2(100.f, 100.f), ImVec2(210.f, 100.f + height), o,
             {{"θ_h^r", x.data(), y.data(), 4, IM_COL32(255, 160, 0, 255), 1.5f, true},
              {"θ_h", x.data(), y.data(), 4, blue}});
    *line = *glyphs = 0;
    for (int i = first; i < dl->VtxBuffer.Size; ++i) {
      const ImDrawVert& v = dl->VtxBuffer[i];
      const bool shape = std::abs(v.uv.x - white.x) < 1e-6f && std::abs(v.uv.y - white.y) < 1e-6f;
      *line += v.col == blue;
      *glyphs += !shape;
    }
    ImGui::EndFrame();
  };
  int line = 0, glyphs = 0;
  draw(75.f, &line, &glyphs);
  EXPECT_GT(line, 0) << "a 75-px plot draws its data";
  int tall_line = 0, tall_glyphs = 0;
  draw(160.f, &tall_line, &tall_glyphs);
  EXPECT_GT(tall_glyphs, glyphs) << "a tall plot keeps its legend (more text than the short one)";
  int tiny_line = 0, tiny_glyphs = 0;
  draw(30.f, &tiny_line, &tiny_glyphs);
  EXPECT_EQ(tiny_line, 0);
  EXPECT_GT(tiny_glyphs, 0) << "a plot too small for data still shows its title";
  ImGui::DestroyContext(ctx);
}

}  // namespace
}  // namespace snakesim::ui
