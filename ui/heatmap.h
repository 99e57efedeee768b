#pragma once
// A heatmap widget drawn with ImGui draw lists, beside the plot widget (ui/plot.h): a grid of rows × cols
// cells, each coloured by its value on a sequential colour map (dark blue → green → yellow, viridis-like),
// with row and column labels, the value written in each cell, a colour bar with nice ticks and a title.
// NaN cells are grey with "–". It draws into any draw list (a window's in the app via Heatmap(), the
// headless frame's for report figures: `snakesim atlas`), so both are the same code.
//   colour of v: t = (v − v_min) / (v_max − v_min), clamped to [0, 1], reversed when `reverse`.
#include <imgui.h>

#include <limits>
#include <string>
#include <vector>

namespace snakesim::ui {

struct HeatmapOptions {
  static constexpr double kAuto = std::numeric_limits<double>::quiet_NaN();
  std::string title;
  std::string x_label, y_label;         // under the columns, above the row labels
  std::string colorbar_label;           // beside the colour bar (the value's name and unit)
  std::vector<std::string> columns;     // one label per column (empty: none)
  std::vector<std::string> rows;        // one label per row
  double v_min = kAuto, v_max = kAuto;  // NaN: the finite values' range
  bool reverse = false;                 // high values dark (e.g. a success rate: high is good)
  bool annotate = true;                 // the value in each cell
  const char* format = "%.3g";          // of the cell values
  float font_scale = 1.f;
  ImU32 background = IM_COL32(24, 26, 31, 255);
  ImU32 frame = IM_COL32(70, 75, 85, 255);
  ImU32 text = IM_COL32(200, 205, 215, 255);
  ImU32 title_color = IM_COL32(235, 238, 245, 255);
  ImU32 missing = IM_COL32(128, 128, 128, 255);

  // Dark text on white, for report figures.
  void light() {
    background = IM_COL32(255, 255, 255, 255), frame = IM_COL32(120, 120, 120, 255);
    text = IM_COL32(40, 40, 40, 255), title_color = IM_COL32(0, 0, 0, 255);
    missing = IM_COL32(200, 200, 200, 255);
  }
};

// The colour map at t ∈ [0, 1] (clamped; NaN: grey).
ImU32 HeatmapColor(double t);

// Draws the heatmap in the screen rectangle [p0, p1]; values are row-major, values[r * cols + c].
void DrawHeatmap(ImDrawList* dl, ImVec2 p0, ImVec2 p1, const HeatmapOptions& options,
                 const std::vector<double>& values, int rows, int cols);
// The heatmap as an item of the current ImGui window (size.x or size.y ≤ 0: the available width or height).
void Heatmap(const char* id, ImVec2 size, const HeatmapOptions& options, const std::vector<double>& values,
             int rows, int cols);

}  // namespace snakesim::ui
