#include "ui/trace_figure.h"

#include "figure/trace_figures.h"
#include "ui/figure_draw.h"

namespace snakesim::ui {

void DrawTraceFigure(ImDrawList* dl, ImVec2 p0, ImVec2 p1, const TraceData& d, const std::string& title) {
  DrawFigure(dl, p0, p1, figure::TraceFigure(d, title));
}

}  // namespace snakesim::ui
