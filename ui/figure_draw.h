#pragma once
// A figure description (figure/figure.h) drawn with the plot widget (ui/plot.h): the same panels, ranges
// and legend placement as the cairo files (figure/cairo_figure.h). ImGui has one font size, so the labels'
// markup is shown with Unicode's sub- and superscript characters (figure::MarkupToUnicode: x_h^r → xₕʳ).
#include <imgui.h>

#include "figure/figure.h"
#include "ui/plot.h"

namespace snakesim::ui {

ImU32 ToImU32(figure::Rgba c);
// The widget's options and series for one panel, in the figure's colours.
PlotOptions ToPlotOptions(const figure::Axes& a, const figure::Palette& p);
std::vector<PlotSeries> ToPlotSeries(const figure::Axes& a);

// Draws the figure into [p0, p1] of dl: its title, then the panels in their grid (figure::PanelBoxes).
void DrawFigure(ImDrawList* dl, ImVec2 p0, ImVec2 p1, const figure::Figure& f);

}  // namespace snakesim::ui
