// The heatmap widget (ui/heatmap.h): its colour map, and cells drawn headless in the colours of their values
// (NaN grey), with the colour bar beside them.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "ui/headless/renderer.h"
#include "ui/heatmap.h"

namespace snakesim::ui {
namespace {

ImU32 HeatmapTestPixel(const std::vector<unsigned char>& rgba, int w, int x, int y) {
  const unsigned char* p = &rgba[4 * (static_cast<size_t>(y) * w + x)];
  return IM_COL32(p[0], p[1], p[2], 255);
}

bool HeatmapTestClose(ImU32 a, ImU32 b) {
  for (int s : {IM_COL32_R_SHIFT, IM_COL32_G_SHIFT, IM_COL32_B_SHIFT})
    if (std::abs(static_cast<int>((a >> s) & 0xFF) - static_cast<int>((b >> s) & 0xFF)) > 3) return false;
  return true;
}

TEST(UiHeatmap, ColourMapRunsFromDarkToBright) {
  EXPECT_EQ(HeatmapColor(0.), IM_COL32(68, 1, 84, 255));
  EXPECT_EQ(HeatmapColor(1.), IM_COL32(253, 231, 37, 255));
  EXPECT_EQ(HeatmapColor(-5.), HeatmapColor(0.));
  EXPECT_EQ(HeatmapColor(7.), HeatmapColor(1.));
  EXPECT_EQ(HeatmapColor(std::nan("")), IM_COL32(128, 128, 128, 255));
}

TEST(UiHeatmap, CellsTakeTheColoursOfTheirValues) {
  constexpr int kW = 800, kH = 500;
  HeadlessRenderer r(kW, kH);
  ASSERT_TRUE(r.ok()) << r.error();
  HeatmapOptions o;
  o.light();
  o.title = "test";
  o.rows = {"a", "b"};
  o.columns = {"x", "y", "z"};
  o.colorbar_label = "value [m]";
  o.annotate = false;
  o.v_min = 0., o.v_max = 1.;
  const std::vector<double> v = {0., 0.5, 1., 0.25, std::nan(""), 2.};
  for (int k = 0; k < 2; ++k)
    r.draw([&](ImDrawList* dl) { DrawHeatmap(dl, ImVec2(0, 0), ImVec2(kW, kH), o, v, 2, 3); });
  const std::vector<unsigned char> px = r.pixels();
  // Find the grid: the first cell's colour along the middle of the top row, scanning from the left.
  const ImU32 c00 = HeatmapColor(0.);
  int x0 = -1, y0 = -1;
  for (int y = 0; y < kH && x0 < 0; y += 2)
    for (int x = 0; x < kW / 2; ++x)
      if (HeatmapTestPixel(px, kW, x, y) == c00) {
        x0 = x, y0 = y;
        break;
      }
  ASSERT_GE(x0, 0) << "no cell of value 0 found";
  int x1 = x0, y1 = y0;
  while (x1 + 1 < kW && HeatmapTestPixel(px, kW, x1 + 1, y0) == c00) ++x1;
  while (y1 + 1 < kH && HeatmapTestPixel(px, kW, x0, y1 + 1) == c00) ++y1;
  const int cw = x1 - x0 + 1, ch = y1 - y0 + 1;
  ASSERT_GT(cw, 50);
  ASSERT_GT(ch, 50);
  const ImU32 expect[6] = {HeatmapColor(0.),   HeatmapColor(0.5), HeatmapColor(1.),
                           HeatmapColor(0.25), o.missing,         HeatmapColor(1.)};  // 2 clamps to v_max
  for (int rr = 0; rr < 2; ++rr)
    for (int c = 0; c < 3; ++c) {
      const ImU32 got = HeatmapTestPixel(px, kW, x0 + c * cw + cw / 2, y0 + rr * ch + ch / 2);
      EXPECT_TRUE(HeatmapTestClose(got, expect[rr * 3 + c])) << rr << "," << c << ": " << std::hex << got;
    }
  // The colour bar, right of the grid: bright at its top, dark at its bottom.
  bool bright = false, dark = false;
  for (int x = x0 + 3 * cw + 2; x < kW; ++x) {
    const ImU32 top = HeatmapTestPixel(px, kW, x, y0 + 30),
                bottom = HeatmapTestPixel(px, kW, x, y0 + 2 * ch - 3);
    // Yellow-green at the top (red and green high, blue low), dark purple at the bottom.
    bright = bright || (((top >> IM_COL32_G_SHIFT) & 0xFF) > 190 && ((top >> IM_COL32_B_SHIFT) & 0xFF) < 90);
    dark = dark || HeatmapTestClose(bottom, HeatmapColor(0.)) || HeatmapTestClose(bottom, HeatmapColor(0.01));
  }
  EXPECT_TRUE(bright);
  EXPECT_TRUE(dark);
}

}  // namespace
}  // namespace snakesim::ui
