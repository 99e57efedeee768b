#include "figure/trace_figures.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "sim/angles.h"

namespace snakesim::figure {

namespace {

constexpr Rgba kTrue{0, 114, 178, 255};
constexpr Rgba kRef{230, 120, 0, 255};
constexpr Rgba kOther{0, 158, 115, 255};

// Column `col` of d against x; an empty series if the trace lacks the column.
Series TraceSeries(const TraceData& d, const std::vector<double>& x, const char* col, const char* label,
                   Rgba c, bool dashed = false) {
  Series s;
  const std::vector<double>* y = d.column(col);
  if (!y) return s;
  s.label = label, s.x = x.data(), s.y = y->data(), s.count = static_cast<int>(std::min(x.size(), y->size()));
  s.color = c, s.dashed = dashed;
  return s;
}

Axes TimeAxes(const std::string& title, const std::string& y_label) {
  Axes a;
  a.title = title, a.y_label = y_label, a.x_label = "t [s]";
  return a;
}

void DropEmptySeries(Figure& f) {
  for (Axes& a : f.panels)
    a.series.erase(
        std::remove_if(a.series.begin(), a.series.end(), [](const Series& s) { return s.count == 0; }),
        a.series.end());
}

}  // namespace

Figure TraceFigure(const TraceData& d, const std::string& title) {
  Figure f;
  f.title = title, f.columns = 2;
  const std::vector<double>& t = *d.column("t");
  const int rows = static_cast<int>(d.rows);
  // Derived series: e_p = ‖p_h^r − p_h‖, e_θ = wrap(θ_h^r − θ_h) (the paper's errors).
  std::vector<double> ep(d.rows, NAN), eth(d.rows, NAN);
  const auto *x = d.column("x_h"), *y = d.column("y_h"), *th = d.column("theta_1");
  const auto *xr = d.column("xr_h"), *yr = d.column("yr_h"), *thr = d.column("thetar_h");
  if (x && y && th && xr && yr && thr)
    for (std::size_t i = 0; i < d.rows; ++i) {
      ep[i] = std::hypot((*xr)[i] - (*x)[i], (*yr)[i] - (*y)[i]);
      eth[i] = WrapAngle((*thr)[i] - (*th)[i]);
    }
  Axes path;
  path.title = "head path", path.x_label = "x [m]", path.y_label = "y [m]";
  path.x_sorted = false, path.equal_aspect = true;
  Series rp = TraceSeries(d, t, "yr_h", "reference", kRef, true),
         hp = TraceSeries(d, t, "y_h", "head", kTrue);
  if (xr) rp.x = xr->data();
  if (x) hp.x = x->data();
  path.series = {rp, hp};
  f.panels.push_back(std::move(path));
  f.panels.push_back(TimeAxes("x_h", "[m]"));
  f.panels.back().series = {TraceSeries(d, t, "xr_h", "x_h^r", kRef, true),
                            TraceSeries(d, t, "x_h", "x_h", kTrue)};
  f.panels.push_back(TimeAxes("y_h", "[m]"));
  f.panels.back().series = {TraceSeries(d, t, "yr_h", "y_h^r", kRef, true),
                            TraceSeries(d, t, "y_h", "y_h", kTrue)};
  f.panels.push_back(TimeAxes("θ_h", "[rad]"));
  f.panels.back().series = {TraceSeries(d, t, "thetar_h", "θ_h^r", kRef, true),
                            TraceSeries(d, t, "theta_1", "θ_h", kTrue)};
  f.panels.push_back(TimeAxes("position error", "‖p_h^r − p_h‖ [m]"));
  f.panels.back().series = {Series{"", t.data(), f.keep(std::move(ep)), rows, kTrue}};
  f.panels.push_back(TimeAxes("heading error", "θ_h^r − θ_h [rad]"));
  f.panels.back().series = {Series{"", t.data(), f.keep(std::move(eth)), rows, kTrue}};
  f.panels.push_back(TimeAxes("‖τ‖", "[N m]"));
  f.panels.back().series = {TraceSeries(d, t, "tau_norm", "", kOther)};
  f.panels.push_back(TimeAxes("cost V (eq. 9)", ""));
  f.panels.back().series = {TraceSeries(d, t, "V", "", kOther)};
  DropEmptySeries(f);
  return f;
}

Figure SerpenoidDifferenceFigure(const TraceData& d, const SerpenoidParams& sp,
                                 const std::vector<int>& joints, const std::string& title,
                                 std::vector<double>* max_diff) {
  Figure f;
  f.title = title;
  const std::vector<double>& t = *d.column("t");
  int n = 1;
  while (d.column(fmt::format("phi_{}", n))) ++n;  // n links: phi_1 .. phi_{n-1}
  if (max_diff) max_diff->clear();
  for (int j : joints) {
    const std::vector<double>* phi = d.column(fmt::format("phi_{}", j));
    std::vector<double> e(d.rows, NAN);
    double m = NAN;
    if (phi && j >= 1 && j < n && d.rows > 0) {
      m = 0.;
      // φ_j(0) + ∫₀ᵗ φ̇ʳ_j (paper eq. 14).
      const double start = SerpenoidAngle(sp, n, j, 0., SerpenoidRate::kPaperEq14);
      for (std::size_t r = 0; r < d.rows; ++r) {
        const double ref = (*phi)[0] + SerpenoidAngle(sp, n, j, t[r], SerpenoidRate::kPaperEq14) - start;
        e[r] = (*phi)[r] - ref;
        m = std::max(m, std::abs(e[r]));
      }
    }
    if (max_diff) max_diff->push_back(m);
    Axes a = TimeAxes(fmt::format("joint {}: φ_{{{}}} − φ_{{{}}}^r", j, j, j), "[rad]");
    a.legend = false;
    const int count = static_cast<int>(e.size());
    a.series = {Series{"", t.data(), f.keep(std::move(e)), count, kTrue, 1.4f, false}};
    f.panels.push_back(std::move(a));
  }
  return f;
}

Figure SweepFigure(const std::vector<double>& vx, const std::vector<double>& e_p,
                   const std::vector<double>& e_o, const std::vector<bool>& outlier,
                   const std::string& title) {
  Figure f;
  f.title = title;
  std::vector<double> p(e_p), o(e_o);
  int dropped = 0;
  for (std::size_t k = 0; k < vx.size(); ++k)
    if (k < outlier.size() && outlier[k]) {
      if (k < p.size()) p[k] = NAN;
      if (k < o.size()) o[k] = NAN;
      ++dropped;
    }
  const std::string note =
      dropped ? fmt::format(" ({} outlier{} left out)", dropped, dropped > 1 ? "s" : "") : "";
  const int c = static_cast<int>(std::min({vx.size(), p.size(), o.size()}));
  const char* titles[2] = {"(a) e_p (eq. 19)", "(b) e_o (eq. 20)"};
  const char* labels[2] = {"e_p", "e_o"};
  std::vector<double>* values[2] = {&p, &o};
  for (int i = 0; i < 2; ++i) {
    Axes a;
    a.title = titles[i] + note, a.x_label = "v_x [m/s]", a.y_label = labels[i];
    a.legend = false, a.y_min = 0.;
    a.series = {Series{"", vx.data(), f.keep(std::move(*values[i])), c, kTrue, 2.f, false}};
    f.panels.push_back(std::move(a));
  }
  return f;
}

Figure TorqueComparisonFigure(const TraceData& d, const std::vector<int>& joints, double t_max,
                              const std::string& title, std::vector<TorqueComparison>* stats) {
  Figure f;
  f.title = title;
  const std::vector<double>& t = *d.column("t");
  const int rows = static_cast<int>(std::upper_bound(t.begin(), t.end(), t_max) - t.begin());
  if (stats) stats->clear();
  for (int j : joints) {
    const std::vector<double>* cmd = d.column(fmt::format("tau_cmd_{}", j));
    const std::vector<double>* tau = d.column(fmt::format("tau_{}", j));
    TorqueComparison c{NAN, NAN};
    Axes a = TimeAxes(fmt::format("joint {}", j), fmt::format("τ_{{{}}} [N m]", j));
    if (cmd && tau && rows > 0) {
      c = {0., 0.};
      for (int r = 0; r < rows; ++r) {
        c.mean_abs_diff += std::abs((*cmd)[r] - (*tau)[r]) / rows;
        c.max_abs_cmd = std::max(c.max_abs_cmd, std::abs((*cmd)[r]));
      }
      a.series = {Series{"calculated by (7)", t.data(), cmd->data(), rows, kRef, 1.4f, true},
                  Series{"applied", t.data(), tau->data(), rows, kTrue, 1.4f, false}};
    }
    if (stats) stats->push_back(c);
    f.panels.push_back(std::move(a));
  }
  return f;
}

}  // namespace snakesim::figure
