#pragma once
// The paper's panels of a trace (figure/trace_figures.h's TraceFigure) drawn with the app's plot widget:
// the head path, x_h, y_h, θ_h against their references (dashed), the errors, ‖τ‖ and V, on white. The
// files of `snakesim plot` draw the same figure with cairo (figure/cairo_figure.h).
#include <imgui.h>

#include <string>

#include "io/trace_csv.h"

namespace snakesim::ui {

// Draws the figure into [p0, p1] of dl.
void DrawTraceFigure(ImDrawList* dl, ImVec2 p0, ImVec2 p1, const TraceData& trace, const std::string& title);

}  // namespace snakesim::ui
