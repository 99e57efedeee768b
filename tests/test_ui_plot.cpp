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

}  // namespace
}  // namespace snakesim::ui
