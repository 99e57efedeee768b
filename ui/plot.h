#pragma once
// A small plot widget drawn with ImGui draw lists: axes with "nice" ticks and labels, a title, a legend,
// several series, solid or dashed, NaN gaps. It draws into any draw list (a window's in the app, the
// headless frame's in tests); figure descriptions (figure/figure.h) reach it through ui/figure_draw.h, and
// cairo draws the same descriptions into files (figure/cairo_figure.h) with the same layout arithmetic.
// Long time series are reduced to a min/max pair per pixel column, so spikes stay visible.
#include <imgui.h>

#include <limits>
#include <string>
#include <vector>

namespace snakesim::ui {

struct PlotSeries {
  std::string label;
  const double* x = nullptr;
  const double* y = nullptr;
  int count = 0;
  ImU32 color = IM_COL32(255, 255, 255, 255);
  float thickness = 1.5f;
  bool dashed = false;
};

struct PlotOptions {
  static constexpr double kAuto = std::numeric_limits<double>::quiet_NaN();
  std::string title;
  std::string x_label, y_label;
  double x_min = kAuto, x_max = kAuto, y_min = kAuto, y_max = kAuto;  // NaN: fitted to the data shown
  double y_min_span = 1e-6;                                           // auto y range at least this wide
  bool x_sorted = true;       // x increasing (time series): visible range found by bisection, decimated
  bool equal_aspect = false;  // same scale on both axes (a path in the plane)
  bool legend = true;
  float font_scale = 1.f;
  ImU32 background = IM_COL32(24, 26, 31, 255);
  ImU32 frame = IM_COL32(70, 75, 85, 255);
  ImU32 grid = IM_COL32(48, 52, 60, 255);
  ImU32 text = IM_COL32(200, 205, 215, 255);
  ImU32 title_color = IM_COL32(235, 238, 245, 255);
  ImU32 legend_background = IM_COL32(16, 18, 22, 200);
  // Instants marked by a vertical line across the data (the fault detector's declarations on the live
  // plots), with one colour each (marker_colors[k], or the last colour given).
  std::vector<double> x_markers;
  std::vector<ImU32> marker_colors;

  // Dark text on white, for report figures.
  void light() {
    background = IM_COL32(255, 255, 255, 255), frame = IM_COL32(120, 120, 120, 255);
    grid = IM_COL32(225, 225, 225, 255), text = IM_COL32(40, 40, 40, 255),
    title_color = IM_COL32(0, 0, 0, 255);
    legend_background = IM_COL32(255, 255, 255, 220);
  }
};

// Draws the plot in the screen rectangle [p0, p1].
void DrawPlot(ImDrawList* dl, ImVec2 p0, ImVec2 p1, const PlotOptions& options,
              const std::vector<PlotSeries>& series);
// The plot as an item of the current ImGui window (size.x or size.y ≤ 0: the available width or height).
void Plot(const char* id, ImVec2 size, const PlotOptions& options, const std::vector<PlotSeries>& series);

// Tick positions: multiples of a nice step (1, 2, 5 × 10^k) within [lo, hi], at most about max_ticks.
std::vector<double> NiceTicks(double lo, double hi, int max_ticks);

// Colours for series 0, 1, 2, … (a qualitative palette readable on a dark background).
ImU32 SeriesColor(int i, int alpha = 255);

}  // namespace snakesim::ui
