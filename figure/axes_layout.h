#pragma once
// The arithmetic of one panel that both renderers share (ui/plot.cpp with ImGui, figure/cairo_figure.cpp
// with cairo): nice tick steps, tick labels, the fitted data range, the data → surface mapping and where
// the legend goes.
//
// Legend placement: the candidates are the panel's header row (outside the data, when the entries fit in it)
// and the four inside corners; the legend goes to the candidate that covers the fewest data points (the
// series' points mapped to the surface; a line between two points outside a box may still cross it, which
// a dense trace makes rare), the first candidate in the caller's order on a tie.
#include <string>
#include <vector>

#include "figure/figure.h"

namespace snakesim::figure {

// The smallest step of 1, 2 or 5 × 10^k that is at least `raw`.
double NiceStep(double raw);
// Tick positions: multiples of a nice step within [lo, hi], at most about max_ticks (at least two).
std::vector<double> NiceTicks(double lo, double hi, int max_ticks);
// "0.25", "-3", "1e+05": as many decimals as the step needs.
std::string TickLabel(double v, double step);

struct Range {
  double x0 = 0., x1 = 1., y0 = 0., y1 = 1.;
};
// x as given or spanning all the data; y as given or the data within [x0, x1] with a 5 % margin each side.
Range FitRange(const Axes& a);
// Widens the tighter axis of r so that a unit is as long on both on a w × h plot area.
void EqualAspect(Range& r, double w, double h);

// Data → surface (y down) for a plot area.
struct Mapper {
  Range r;
  Box area;
  double x(double v) const { return area.x0 + (v - r.x0) / (r.x1 - r.x0) * area.width(); }
  double y(double v) const { return area.y1 - (v - r.y0) / (r.y1 - r.y0) * area.height(); }
};

// The points of one series (figure::Series or the widget's PlotSeries).
struct PointSet {
  const double* x = nullptr;
  const double* y = nullptr;
  int count = 0;
};
std::vector<PointSet> PointSets(const std::vector<Series>& series);
// The index of the box among `candidates` that covers the fewest points (at most ~20 000 points per set
// are looked at, evenly spread); -1 if there is no candidate.
int LeastCoveredBox(const std::vector<Box>& candidates, const std::vector<PointSet>& points, const Mapper& m);
// The number of points that `m` maps into `box` (the count LeastCoveredBox compares).
int PointsInBox(const Box& box, const std::vector<PointSet>& points, const Mapper& m);

}  // namespace snakesim::figure
