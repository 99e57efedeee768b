#include "ui/report_figures.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "ui/plot.h"

namespace snakesim::ui {

namespace {

constexpr ImU32 kBlue = IM_COL32(0, 114, 178, 255);
constexpr ImU32 kOrange = IM_COL32(230, 120, 0, 255);

PlotOptions Light(const std::string& title, const std::string& x_label, const std::string& y_label) {
  PlotOptions o;
  o.light();
  o.title = title, o.x_label = x_label, o.y_label = y_label;
  return o;
}

void Title(ImDrawList* dl, ImVec2 p0, ImVec2 p1, const std::string& title) {
  dl->AddRectFilled(p0, p1, IM_COL32(255, 255, 255, 255));
  const float fs = ImGui::GetFontSize();
  dl->AddText(ImGui::GetFont(), fs * 1.2f, ImVec2(p0.x + fs, p0.y + 0.5f * fs), IM_COL32(0, 0, 0, 255),
              title.c_str());
}

// Panels stacked vertically below the title.
void Stack(ImDrawList* dl, ImVec2 p0, ImVec2 p1, const std::vector<PlotOptions>& options,
           const std::vector<std::vector<PlotSeries>>& series) {
  const float fs = ImGui::GetFontSize(), top = p0.y + 2.2f * fs, gap = fs;
  const int rows = static_cast<int>(options.size());
  const float h = (p1.y - top - gap * rows) / rows;
  for (int i = 0; i < rows; ++i) {
    const float y = top + i * (h + gap);
    DrawPlot(dl, ImVec2(p0.x + gap, y), ImVec2(p1.x - gap, y + h), options[i], series[i]);
  }
}

int Count(const std::vector<double>& v) { return static_cast<int>(v.size()); }

}  // namespace

std::vector<double> DrawSerpenoidDifference(ImDrawList* dl, ImVec2 p0, ImVec2 p1, const TraceData& d,
                                            const SerpenoidParams& sp, const std::vector<int>& joints,
                                            const std::string& title) {
  Title(dl, p0, p1, title);
  const std::vector<double>& t = *d.column("t");
  int n = 1;
  while (d.column(fmt::format("phi_{}", n))) ++n;  // n links: phi_1 .. phi_{n-1}
  const double k = 2. * M_PI * sp.T / n;
  std::vector<std::vector<double>> diffs;
  std::vector<double> max_diff;
  for (int j : joints) {
    const std::vector<double>* phi = d.column(fmt::format("phi_{}", j));
    std::vector<double> e(d.rows, NAN);
    double m = NAN;
    if (phi && j >= 1 && j < n && d.rows > 0) {
      m = 0.;
      // ∫₀ᵗ (2πT/n) α v cos(v s − k j) ds = (2πT/n) α (sin(v t − k j) − sin(−k j)).
      for (std::size_t r = 0; r < d.rows; ++r) {
        const double ref = (*phi)[0] + k * sp.alpha * (std::sin(sp.v * t[r] - k * j) - std::sin(-k * j));
        e[r] = (*phi)[r] - ref;
        m = std::max(m, std::abs(e[r]));
      }
    }
    diffs.push_back(std::move(e));
    max_diff.push_back(m);
  }
  std::vector<PlotOptions> o;
  std::vector<std::vector<PlotSeries>> s;
  for (std::size_t i = 0; i < joints.size(); ++i) {
    o.push_back(
        Light(fmt::format("joint {}: φ_{} − φ_{}^r", joints[i], joints[i], joints[i]), "t [s]", "[rad]"));
    o.back().legend = false;
    s.push_back({PlotSeries{"", t.data(), diffs[i].data(), Count(diffs[i]), kBlue, 1.4f, false}});
  }
  Stack(dl, p0, p1, o, s);
  return max_diff;
}

void DrawSweepFigure(ImDrawList* dl, ImVec2 p0, ImVec2 p1, const std::vector<double>& vx,
                     const std::vector<double>& e_p, const std::vector<double>& e_o,
                     const std::vector<bool>& outlier, const std::string& title) {
  Title(dl, p0, p1, title);
  std::vector<double> p(e_p), o(e_o);
  int dropped = 0;
  for (std::size_t k = 0; k < vx.size(); ++k)
    if (k < outlier.size() && outlier[k]) p[k] = o[k] = NAN, ++dropped;
  const std::string note =
      dropped ? fmt::format(" ({} outlier{} left out)", dropped, dropped > 1 ? "s" : "") : "";
  std::vector<PlotOptions> opts = {Light("(a) e_p (eq. 19)" + note, "v_x [m/s]", "e_p"),
                                   Light("(b) e_o (eq. 20)" + note, "v_x [m/s]", "e_o")};
  for (PlotOptions& op : opts) op.legend = false, op.y_min = 0.;
  const int c = static_cast<int>(std::min({vx.size(), p.size(), o.size()}));
  Stack(dl, p0, p1, opts,
        {{PlotSeries{"", vx.data(), p.data(), c, kBlue, 2.f, false}},
         {PlotSeries{"", vx.data(), o.data(), c, kBlue, 2.f, false}}});
}

std::vector<TorqueComparison> DrawTorqueComparison(ImDrawList* dl, ImVec2 p0, ImVec2 p1, const TraceData& d,
                                                   const std::vector<int>& joints, double t_max,
                                                   const std::string& title) {
  Title(dl, p0, p1, title);
  const std::vector<double>& t = *d.column("t");
  const int rows = static_cast<int>(std::upper_bound(t.begin(), t.end(), t_max) - t.begin());
  std::vector<TorqueComparison> out;
  std::vector<PlotOptions> o;
  std::vector<std::vector<PlotSeries>> s;
  for (int j : joints) {
    const std::vector<double>* cmd = d.column(fmt::format("tau_cmd_{}", j));
    const std::vector<double>* tau = d.column(fmt::format("tau_{}", j));
    TorqueComparison c{NAN, NAN};
    std::vector<PlotSeries> ps;
    if (cmd && tau && rows > 0) {
      c = {0., 0.};
      for (int r = 0; r < rows; ++r) {
        c.mean_abs_diff += std::abs((*cmd)[r] - (*tau)[r]) / rows;
        c.max_abs_cmd = std::max(c.max_abs_cmd, std::abs((*cmd)[r]));
      }
      ps.push_back(PlotSeries{"calculated by (7)", t.data(), cmd->data(), rows, kOrange, 1.4f, true});
      ps.push_back(PlotSeries{"applied", t.data(), tau->data(), rows, kBlue, 1.4f, false});
    }
    out.push_back(c);
    o.push_back(Light(fmt::format("joint {}", j), "t [s]", "τ [N m]"));
    s.push_back(std::move(ps));
  }
  Stack(dl, p0, p1, o, s);
  return out;
}

}  // namespace snakesim::ui
