#include "figure/axes_layout.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace snakesim::figure {

namespace {

// lo/hi over the finite values of x (want_x) or y of the series; with use_x only where x ∈ [x0, x1].
void AxesDataRange(const std::vector<Series>& series, bool want_x, bool use_x, double x0, double x1,
                   double* lo, double* hi) {
  for (const Series& s : series)
    for (int i = 0; i < s.count; ++i) {
      if (use_x && !(s.x[i] >= x0 && s.x[i] <= x1)) continue;
      const double v = want_x ? s.x[i] : s.y[i];
      if (!std::isfinite(v)) continue;
      *lo = std::min(*lo, v), *hi = std::max(*hi, v);
    }
}

}  // namespace

double NiceStep(double raw) {
  if (!(raw > 0.) || !std::isfinite(raw)) return 1.;
  const double p = std::pow(10., std::floor(std::log10(raw)));
  const double f = raw / p;
  return (f <= 1. ? 1. : f <= 2. ? 2. : f <= 5. ? 5. : 10.) * p;
}

std::vector<double> NiceTicks(double lo, double hi, int max_ticks) {
  std::vector<double> t;
  if (!(hi > lo) || max_ticks < 1) return t;
  for (int n = max_ticks; n <= 8 * max_ticks && t.size() < 2; n *= 2) {
    t.clear();
    const double step = NiceStep((hi - lo) / n);
    for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + step * 1e-9; v += step) t.push_back(v);
  }
  return t;
}

std::string TickLabel(double v, double step) {
  char buf[32];
  if (std::abs(v) < std::abs(step) * 1e-6) return "0";
  const double a = std::abs(step);
  if (a >= 1e5 || a < 1e-4)
    std::snprintf(buf, sizeof buf, "%.2g", v);
  else
    std::snprintf(buf, sizeof buf, "%.*f", std::max(0, static_cast<int>(-std::floor(std::log10(a) + 1e-9))),
                  v);
  return buf;
}

Range FitRange(const Axes& a) {
  Range r{a.x_min, a.x_max, a.y_min, a.y_max};
  if (std::isnan(r.x0) || std::isnan(r.x1)) {
    double lo = 1e300, hi = -1e300;
    AxesDataRange(a.series, true, false, 0., 0., &lo, &hi);
    if (std::isnan(r.x0)) r.x0 = lo <= hi ? lo : 0.;
    if (std::isnan(r.x1)) r.x1 = lo <= hi ? hi : 1.;
  }
  if (!(r.x1 > r.x0)) r.x1 = r.x0 + 1.;
  if (std::isnan(r.y0) || std::isnan(r.y1)) {
    double lo = 1e300, hi = -1e300;
    AxesDataRange(a.series, false, true, r.x0, r.x1, &lo, &hi);
    if (lo > hi) lo = 0., hi = 1.;
    const double span = std::max({hi - lo, a.y_min_span, 1e-6 * std::max(std::abs(lo), std::abs(hi))});
    const double mid = 0.5 * (lo + hi);
    if (std::isnan(r.y0)) r.y0 = mid - 0.55 * span;
    if (std::isnan(r.y1)) r.y1 = mid + 0.55 * span;
  }
  if (!(r.y1 > r.y0)) r.y1 = r.y0 + 1.;
  return r;
}

void EqualAspect(Range& r, double w, double h) {
  if (!(w > 0.) || !(h > 0.)) return;
  const double sx = (r.x1 - r.x0) / w, sy = (r.y1 - r.y0) / h;
  if (sx > sy) {
    const double c = 0.5 * (r.y0 + r.y1), half = 0.5 * sx * h;
    r.y0 = c - half, r.y1 = c + half;
  } else {
    const double c = 0.5 * (r.x0 + r.x1), half = 0.5 * sy * w;
    r.x0 = c - half, r.x1 = c + half;
  }
}

std::vector<PointSet> PointSets(const std::vector<Series>& series) {
  std::vector<PointSet> out;
  for (const Series& s : series) out.push_back(PointSet{s.x, s.y, s.count});
  return out;
}

int PointsInBox(const Box& box, const std::vector<PointSet>& series, const Mapper& m) {
  int n = 0;
  for (const PointSet& s : series)
    for (int k = 0, step = std::max(1, s.count / 20000); k < s.count; k += step) {
      const double px = m.x(s.x[k]), py = m.y(s.y[k]);  // NaN compares false: not counted
      n += px >= box.x0 && px <= box.x1 && py >= box.y0 && py <= box.y1;
    }
  return n;
}

int LeastCoveredBox(const std::vector<Box>& candidates, const std::vector<PointSet>& series,
                    const Mapper& m) {
  int best = -1, best_n = 0;
  for (int c = 0; c < static_cast<int>(candidates.size()); ++c) {
    const int n = PointsInBox(candidates[c], series, m);
    if (best < 0 || n < best_n) best = c, best_n = n;
  }
  return best;
}

std::vector<Box> PanelBoxes(const Figure& f, double w, double h, double fs) {
  std::vector<Box> out;
  const int count = static_cast<int>(f.panels.size());
  if (count == 0) return out;
  const int cols = std::max(1, std::min(f.columns, count)), rows = (count + cols - 1) / cols;
  const double top = f.title.empty() ? 0.5 * fs : 2.2 * fs, gap = fs;
  const double pw = (w - gap * (cols + 1)) / cols, ph = (h - top - gap * rows) / rows;
  for (int i = 0; i < count; ++i) {
    const double x = gap + (i % cols) * (pw + gap), y = top + (i / cols) * (ph + gap);
    out.push_back(Box{x, y, x + pw, y + ph});
  }
  return out;
}

}  // namespace snakesim::figure
