#pragma once
// A figure as data, with no drawing in it: a title over a grid of panels (axes), each with series, ranges,
// a title, axis labels with units and a legend. Two renderers draw the same description: the ImGui plot
// widget (ui/figure_draw.h: in the app and in the screenshot tests) and cairo (figure/cairo_figure.h: the
// PNG, SVG and PDF files of `snakesim plot` and `snakesim reproduce`).
//
// Text: Figure::title is plain text (it names scenarios, whose underscores are not subscripts); a panel's
// title, axis labels and the series' labels are markup (figure/markup.h: `x_h^r` is x with subscript h and
// superscript r).
#include <cstdint>
#include <deque>
#include <limits>
#include <string>
#include <vector>

namespace snakesim::figure {

struct Rgba {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
};

// A line through (x[i], y[i]), i < count; a NaN in x or y breaks it. The arrays belong to whoever built the
// figure (a TraceData, or Figure::keep).
struct Series {
  std::string label;  // markup; empty: not in the legend
  const double* x = nullptr;
  const double* y = nullptr;
  int count = 0;
  Rgba color;
  float thickness = 1.6f;  // [px at scale 1]
  bool dashed = false;
};

struct Axes {
  static constexpr double kAuto = std::numeric_limits<double>::quiet_NaN();
  std::string title, x_label, y_label;                                // markup; units in the labels
  double x_min = kAuto, x_max = kAuto, y_min = kAuto, y_max = kAuto;  // NaN: fitted to the data shown
  double y_min_span = 1e-6;                                           // auto y range at least this wide
  bool x_sorted = true;                                               // x increasing (time series)
  bool equal_aspect = false;  // one metre as long on both axes (a path in the plane)
  bool legend = true;
  std::vector<Series> series;
};

// Colours of a report figure: dark on white.
struct Palette {
  Rgba background{255, 255, 255, 255}, frame{120, 120, 120, 255}, grid{225, 225, 225, 255};
  Rgba text{40, 40, 40, 255}, title{0, 0, 0, 255}, legend_background{255, 255, 255, 220};
};

struct Figure {
  std::string title;  // plain text, above the panels; empty: none
  int columns = 1;    // panels fill a grid of this many columns, row by row
  std::vector<Axes> panels;
  Palette palette;

  // Keeps derived data (errors, differences) alive as long as the figure; the pointer stays valid when the
  // figure is moved (a deque never moves its elements).
  const double* keep(std::vector<double> v) {
    data_.push_back(std::move(v));
    return data_.back().data();
  }

  Figure() = default;
  Figure(Figure&&) = default;
  Figure& operator=(Figure&&) = default;
  Figure(const Figure&) = delete;  // series would point into the original's data
  Figure& operator=(const Figure&) = delete;

 private:
  std::deque<std::vector<double>> data_;
};

// Points of a renderer's surface: [x0, x1] × [y0, y1], y down.
struct Box {
  double x0 = 0., y0 = 0., x1 = 0., y1 = 0.;
  double width() const { return x1 - x0; }
  double height() const { return y1 - y0; }
};

// Where each panel of `f` goes on a w × h surface whose base font size is fs: the title's band on top, then
// the grid with gaps of fs.
std::vector<Box> PanelBoxes(const Figure& f, double w, double h, double fs);

}  // namespace snakesim::figure
