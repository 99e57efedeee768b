#pragma once
// The paper's panels drawn from a trace.csv with the app's plot widget (`snakesim plot`): the head path
// in the plane, x_h, y_h, θ_h against their references (dashed), the position and heading errors, ‖τ‖
// and V, on white for reports.
#include <imgui.h>

#include <string>

#include "io/trace_csv.h"

namespace snakesim::ui {

// Draws the figure into [p0, p1] of dl.
void DrawTraceFigure(ImDrawList* dl, ImVec2 p0, ImVec2 p1, const TraceData& trace, const std::string& title);

}  // namespace snakesim::ui
