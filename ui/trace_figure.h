#pragma once
// The paper's panels drawn from a trace.csv with the app's plot widget (`snakesim plot`): the head path
// in the plane, x_h, y_h, θ_h against their references (dashed), the position and heading errors, ‖τ‖
// and V, on white for reports.
#include <imgui.h>

#include <map>
#include <string>
#include <vector>

namespace snakesim::ui {

struct TraceData {
  std::string source;
  std::vector<std::string> columns;
  std::map<std::string, std::vector<double>> values;  // column → one value per row ("nan" is NaN)
  std::size_t rows = 0;
  const std::vector<double>* column(const std::string& name) const;
};

// Throws InputError naming the file for a missing file, a ragged row or a missing t column.
TraceData LoadTrace(const std::string& path);

// Draws the figure into [p0, p1] of dl.
void DrawTraceFigure(ImDrawList* dl, ImVec2 p0, ImVec2 p1, const TraceData& trace, const std::string& title);

}  // namespace snakesim::ui
