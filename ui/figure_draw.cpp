#include "ui/figure_draw.h"

#include "figure/axes_layout.h"
#include "figure/markup.h"

namespace snakesim::ui {

ImU32 ToImU32(figure::Rgba c) { return IM_COL32(c.r, c.g, c.b, c.a); }

PlotOptions ToPlotOptions(const figure::Axes& a, const figure::Palette& p) {
  PlotOptions o;
  o.title = figure::MarkupToUnicode(a.title);
  o.x_label = figure::MarkupToUnicode(a.x_label), o.y_label = figure::MarkupToUnicode(a.y_label);
  o.x_min = a.x_min, o.x_max = a.x_max, o.y_min = a.y_min, o.y_max = a.y_max, o.y_min_span = a.y_min_span;
  o.x_sorted = a.x_sorted, o.equal_aspect = a.equal_aspect, o.legend = a.legend;
  o.background = ToImU32(p.background), o.frame = ToImU32(p.frame), o.grid = ToImU32(p.grid);
  o.text = ToImU32(p.text), o.title_color = ToImU32(p.title),
  o.legend_background = ToImU32(p.legend_background);
  return o;
}

std::vector<PlotSeries> ToPlotSeries(const figure::Axes& a) {
  std::vector<PlotSeries> out;
  for (const figure::Series& s : a.series)
    out.push_back(PlotSeries{figure::MarkupToUnicode(s.label), s.x, s.y, s.count, ToImU32(s.color),
                             s.thickness, s.dashed});
  return out;
}

void DrawFigure(ImDrawList* dl, ImVec2 p0, ImVec2 p1, const figure::Figure& f) {
  dl->AddRectFilled(p0, p1, ToImU32(f.palette.background));
  const float fs = ImGui::GetFontSize();
  if (!f.title.empty())
    dl->AddText(ImGui::GetFont(), fs * 1.2f, ImVec2(p0.x + fs, p0.y + 0.5f * fs), ToImU32(f.palette.title),
                f.title.c_str());
  const std::vector<figure::Box> boxes = figure::PanelBoxes(f, p1.x - p0.x, p1.y - p0.y, fs);
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const figure::Box& b = boxes[i];
    DrawPlot(dl, ImVec2(p0.x + static_cast<float>(b.x0), p0.y + static_cast<float>(b.y0)),
             ImVec2(p0.x + static_cast<float>(b.x1), p0.y + static_cast<float>(b.y1)),
             ToPlotOptions(f.panels[i], f.palette), ToPlotSeries(f.panels[i]));
  }
}

}  // namespace snakesim::ui
