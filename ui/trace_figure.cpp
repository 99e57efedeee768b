#include "ui/trace_figure.h"

#include <algorithm>
#include <cmath>

#include "ui/plot.h"

namespace snakesim::ui {

namespace {

constexpr ImU32 kTrue = IM_COL32(0, 114, 178, 255);
constexpr ImU32 kRef = IM_COL32(230, 120, 0, 255);
constexpr ImU32 kOther = IM_COL32(0, 158, 115, 255);

PlotSeries S(const TraceData& d, const std::vector<double>& x, const char* col, const char* label, ImU32 c,
             bool dashed = false) {
  PlotSeries s;
  const std::vector<double>* y = d.column(col);
  if (!y) return s;
  s.label = label, s.x = x.data(), s.y = y->data(), s.count = static_cast<int>(std::min(x.size(), y->size()));
  s.color = c, s.dashed = dashed, s.thickness = 1.6f;
  return s;
}

}  // namespace

void DrawTraceFigure(ImDrawList* dl, ImVec2 p0, ImVec2 p1, const TraceData& d, const std::string& title) {
  dl->AddRectFilled(p0, p1, IM_COL32(255, 255, 255, 255));
  const float fs = ImGui::GetFontSize();
  dl->AddText(ImGui::GetFont(), fs * 1.2f, ImVec2(p0.x + fs, p0.y + 0.5f * fs), IM_COL32(0, 0, 0, 255),
              title.c_str());
  const std::vector<double>& t = *d.column("t");
  // Derived series: e_p = ‖p^r − p_h‖, e_θ = wrap(θ^r − θ_h) (the paper's errors).
  std::vector<double> ep(d.rows, NAN), eth(d.rows, NAN);
  const auto *x = d.column("x_h"), *y = d.column("y_h"), *th = d.column("theta_1");
  const auto *xr = d.column("xr_h"), *yr = d.column("yr_h"), *thr = d.column("thetar_h");
  if (x && y && th && xr && yr && thr)
    for (std::size_t i = 0; i < d.rows; ++i) {
      ep[i] = std::hypot((*xr)[i] - (*x)[i], (*yr)[i] - (*y)[i]);
      eth[i] = std::remainder((*thr)[i] - (*th)[i], 2. * M_PI);
    }
  struct Panel {
    PlotOptions o;
    std::vector<PlotSeries> s;
  };
  auto axes = [&](const char* title, const char* unit) {
    PlotOptions o;
    o.light();
    o.title = title, o.y_label = unit, o.x_label = "t [s]";
    return o;
  };
  std::vector<Panel> panels;
  PlotOptions path = axes("head path", "y [m]");
  path.x_label = "x [m]", path.x_sorted = false, path.equal_aspect = true;
  PlotSeries hp = S(d, *d.column("t"), "y_h", "head", kTrue), rp = S(d, t, "yr_h", "reference", kRef, true);
  if (x) hp.x = x->data();
  if (xr) rp.x = xr->data();
  panels.push_back({path, {rp, hp}});
  panels.push_back(
      {axes("x_h", "[m]"), {S(d, t, "xr_h", "x_h^r", kRef, true), S(d, t, "x_h", "x_h", kTrue)}});
  panels.push_back(
      {axes("y_h", "[m]"), {S(d, t, "yr_h", "y_h^r", kRef, true), S(d, t, "y_h", "y_h", kTrue)}});
  panels.push_back(
      {axes("θ_h", "[rad]"), {S(d, t, "thetar_h", "θ_h^r", kRef, true), S(d, t, "theta_1", "θ_h", kTrue)}});
  PlotSeries eps{"", t.data(), ep.data(), static_cast<int>(d.rows), kTrue, 1.6f, false};
  PlotSeries eths{"", t.data(), eth.data(), static_cast<int>(d.rows), kTrue, 1.6f, false};
  panels.push_back({axes("position error", "‖p^r − p_h‖ [m]"), {eps}});
  panels.push_back({axes("heading error", "θ^r − θ_h [rad]"), {eths}});
  panels.push_back({axes("‖τ‖", "[N m]"), {S(d, t, "tau_norm", "", kOther)}});
  panels.push_back({axes("cost V (eq. 9)", ""), {S(d, t, "V", "", kOther)}});
  for (Panel& p : panels)
    p.s.erase(std::remove_if(p.s.begin(), p.s.end(), [](const PlotSeries& s) { return s.count == 0; }),
              p.s.end());
  const int cols = 2, rows = static_cast<int>((panels.size() + 1) / 2);
  const float top = p0.y + 2.2f * fs, gap = fs;
  const float w = (p1.x - p0.x - gap * (cols + 1)) / cols, h = (p1.y - top - gap * rows) / rows;
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const float px = p0.x + gap + static_cast<float>(i % cols) * (w + gap);
    const float py = top + static_cast<float>(i / cols) * (h + gap);
    DrawPlot(dl, ImVec2(px, py), ImVec2(px + w, py + h), panels[i].o, panels[i].s);
  }
}

}  // namespace snakesim::ui
