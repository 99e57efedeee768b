#include "figure/cairo_figure.h"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>

#include "figure/axes_layout.h"
#include "figure/markup.h"
#include "io/atomic_file.h"
#include "io/input_error.h"

namespace snakesim::figure {

namespace {

constexpr const char* kFontFamily =
    "DejaVu Sans";  // Greek, ‖, − and the modifier letters (fonts-dejavu-core)

void SetColor(cairo_t* cr, Rgba c) {
  cairo_set_source_rgba(cr, c.r / 255., c.g / 255., c.b / 255., c.a / 255.);
}

double PlainWidth(cairo_t* cr, const std::string& s, double fs) {
  cairo_set_font_size(cr, fs);
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  return e.x_advance;
}

// Draws (draw) or measures markup with its top-left corner at (x, top); returns the width.
double Markup(cairo_t* cr, const std::string& markup, double x, double top, double fs, bool draw) {
  double total = 0.;
  const std::vector<PlacedRun> runs = LayoutMarkup(
      markup, fs, [cr](const std::string& t, double size) { return PlainWidth(cr, t, size); }, &total);
  if (draw)
    for (const PlacedRun& r : runs) {
      cairo_set_font_size(cr, r.size);
      cairo_move_to(cr, x + r.x, top + 0.8 * fs + r.shift);
      cairo_show_text(cr, r.text.c_str());
    }
  return total;
}

double MarkupWidth(cairo_t* cr, const std::string& m, double fs) { return Markup(cr, m, 0., 0., fs, false); }

void Line(cairo_t* cr, double x0, double y0, double x1, double y1) {
  cairo_move_to(cr, x0, y0);
  cairo_line_to(cr, x1, y1);
}

// The series as polylines (NaN gaps): a sorted series with more than four points per unit of width keeps
// each column's min and max (spikes stay); then points closer than 0.3 units to the last one are skipped,
// which keeps the shape to a fraction of a pixel and the SVG/PDF files small.
void CairoSeries(cairo_t* cr, const Series& s, const Mapper& m, bool sorted, double scale) {
  if (s.count < 1) return;
  SetColor(cr, s.color);
  cairo_set_line_width(cr, s.thickness * scale);
  const double dash[2] = {6. * scale, 4. * scale};
  cairo_set_dash(cr, dash, s.dashed ? 2 : 0, 0.);
  int i0 = 0, i1 = s.count;
  if (sorted) {  // the visible part, one point either side
    i0 = std::max(0, static_cast<int>(std::lower_bound(s.x, s.x + s.count, m.r.x0) - s.x) - 1);
    i1 = std::min(s.count, static_cast<int>(std::upper_bound(s.x, s.x + s.count, m.r.x1) - s.x) + 1);
  }
  const bool reduce = sorted && (i1 - i0) > 4 * static_cast<int>(m.area.width());
  bool open = false;
  double lx = 0., ly = 0.;
  auto point = [&](int i, bool force) {
    const double px = m.x(s.x[i]), py = m.y(s.y[i]);
    if (!open) {
      cairo_move_to(cr, px, py);
      open = true;
      lx = px, ly = py;
    } else if (force || std::hypot(px - lx, py - ly) >= 0.3) {
      cairo_line_to(cr, px, py);
      lx = px, ly = py;
    }
  };
  auto gap = [&]() {
    if (open) cairo_stroke(cr);
    open = false;
  };
  int col = -1, imin = -1, imax = -1, ilast = -1;
  auto emit = [&]() {
    if (imin < 0) return;
    point(std::min(imin, imax), false);
    point(std::max(imin, imax), false);
  };
  for (int i = i0; i < i1; ++i) {
    if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
      if (reduce) emit(), imin = imax = -1;
      if (ilast >= 0 && open) point(ilast, true);
      ilast = -1;
      gap();
      continue;
    }
    ilast = i;
    if (!reduce) {
      point(i, i == i1 - 1);
      continue;
    }
    const int c = static_cast<int>(std::floor(m.x(s.x[i]) * 2.));  // half-unit columns
    if (c != col || imin < 0) {
      emit();
      col = c, imin = imax = i;
    } else {
      if (s.y[i] < s.y[imin]) imin = i;
      if (s.y[i] > s.y[imax]) imax = i;
    }
  }
  if (reduce) emit();
  if (ilast >= 0 && open) point(ilast, true);
  gap();
  cairo_set_dash(cr, nullptr, 0, 0.);
}

// One legend entry (the line sample and the label) at (x, top); returns the x after it.
double LegendEntry(cairo_t* cr, const Series& s, double x, double top, double fs, double pad, double scale,
                   Rgba text) {
  const double sample = 1.6 * fs, y = top + 0.5 * fs;
  SetColor(cr, s.color);
  cairo_set_line_width(cr, s.thickness * scale);
  const double dash[2] = {5. * scale, 3. * scale};
  cairo_set_dash(cr, dash, s.dashed ? 2 : 0, 0.);
  Line(cr, x, y, x + sample, y);
  cairo_stroke(cr);
  cairo_set_dash(cr, nullptr, 0, 0.);
  SetColor(cr, text);
  const double w = Markup(cr, s.label, x + sample + pad, top, fs, true);
  return x + sample + pad + w + 3 * pad;
}

// The y grid lines and their labels left of the data box a.
void CairoYTicks(cairo_t* cr, const Box& a, const Mapper& m, const std::vector<double>& yt,
                 const Palette& pal, double fs, double pad) {
  const double ys = yt.size() > 1 ? yt[1] - yt[0] : 1.;
  for (double v : yt) {
    const double y = m.y(v);
    SetColor(cr, pal.grid);
    Line(cr, a.x0, y, a.x1, y);
    cairo_stroke(cr);
    const std::string s = TickLabel(v, ys);
    SetColor(cr, pal.text);
    cairo_move_to(cr, a.x0 - pad - PlainWidth(cr, s, fs), y - 0.5 * fs + 0.8 * fs);
    cairo_show_text(cr, s.c_str());
  }
}

// The x grid lines, their labels under the data box a (none under the x label) and the x label.
void CairoXTicks(cairo_t* cr, const Axes& ax, const Box& a, const Mapper& m, const Range& r,
                 const Palette& pal, double fs, double pad) {
  const double xlabel_w = ax.x_label.empty() ? 0. : MarkupWidth(cr, ax.x_label, fs);
  const std::vector<double> xt = NiceTicks(r.x0, r.x1, std::max(2, static_cast<int>(a.width() / (5. * fs))));
  const double xs = xt.size() > 1 ? xt[1] - xt[0] : 1.;
  for (double v : xt) {
    const double x = m.x(v);
    SetColor(cr, pal.grid);
    Line(cr, x, a.y0, x, a.y1);
    cairo_stroke(cr);
    const std::string s = TickLabel(v, xs);
    const double w = PlainWidth(cr, s, fs);
    if (x + 0.5 * w < a.x1 - xlabel_w - 2 * pad) {
      SetColor(cr, pal.text);
      cairo_move_to(cr, x - 0.5 * w, a.y1 + pad + 0.8 * fs);
      cairo_show_text(cr, s.c_str());
    }
  }
  SetColor(cr, pal.text);
  if (!ax.x_label.empty()) Markup(cr, ax.x_label, a.x1 - xlabel_w, a.y1 + pad, fs, true);
}

// Where the panel's layout puts things: the panel p, its data box a, the header's height and the x where the
// header's text ends.
struct PanelLayout {
  Box p, a;
  double header, header_end;
};

// The legend: in the header row when it fits there, else inside the data in the corner covering the fewest
// points. Called with the data clip saved (it restores and saves it again for the header row).
void CairoLegend(cairo_t* cr, const Axes& ax, const PanelLayout& lay, const Mapper& m, const Palette& pal,
                 double fs, double pad, double scale) {
  const Box &p = lay.p, &a = lay.a;
  const double sample = 1.6 * fs, rh = fs + 2. * scale;
  double w = 0., row_w = 0.;
  int rows = 0;
  for (const Series& s : ax.series)
    if (!s.label.empty()) {
      const double tw = MarkupWidth(cr, s.label, fs);
      w = std::max(w, tw), row_w += sample + pad + tw + 3 * pad, ++rows;
    }
  const double header_room =
      p.x1 - pad - lay.header_end - (ax.y_label.empty() ? 0. : MarkupWidth(cr, ax.y_label, fs) + 2 * pad);
  if (rows > 0 && lay.header > 0. && row_w <= header_room) {  // outside the data: the header row
    cairo_restore(cr);
    cairo_save(cr);
    double x = p.x1 - pad - row_w + 3 * pad;
    for (const Series& s : ax.series)
      if (!s.label.empty()) x = LegendEntry(cr, s, x, p.y0 + pad, fs, pad, scale, pal.text);
  } else if (rows > 0) {  // inside: the corner covering the fewest points
    const double lw = w + sample + 4 * pad, lh = pad + rows * rh;
    const std::vector<Box> corners = {{a.x1 - pad - lw, a.y0 + pad, a.x1 - pad, a.y0 + pad + lh},
                                      {a.x0 + pad, a.y0 + pad, a.x0 + pad + lw, a.y0 + pad + lh},
                                      {a.x1 - pad - lw, a.y1 - pad - lh, a.x1 - pad, a.y1 - pad},
                                      {a.x0 + pad, a.y1 - pad - lh, a.x0 + pad + lw, a.y1 - pad}};
    const Box l = corners[LeastCoveredBox(corners, PointSets(ax.series), m)];
    SetColor(cr, pal.legend_background);
    cairo_rectangle(cr, l.x0, l.y0, l.width(), l.height());
    cairo_fill(cr);
    double y = l.y0 + pad;
    for (const Series& s : ax.series)
      if (!s.label.empty()) LegendEntry(cr, s, l.x0 + pad, y, fs, pad, scale, pal.text), y += rh;
  }
}

// One panel into box, as ui/plot.cpp's DrawPlot lays it out.
void CairoPanel(cairo_t* cr, const Axes& ax, const Box& p, const Palette& pal, double fs, double scale) {
  SetColor(cr, pal.background);
  cairo_rectangle(cr, p.x0, p.y0, p.width(), p.height());
  cairo_fill(cr);
  Range r = FitRange(ax);
  const double pad = 4. * scale;
  const double header = ax.title.empty() && ax.y_label.empty() ? 0. : fs + pad;
  std::vector<double> yt =
      NiceTicks(r.y0, r.y1, std::max(2, static_cast<int>((p.height() - header) / (2.6 * fs))));
  double label_w = 0.;
  {
    const double ys = yt.size() > 1 ? yt[1] - yt[0] : 1.;
    for (double v : yt) label_w = std::max(label_w, PlainWidth(cr, TickLabel(v, ys), fs));
  }
  const Box a{p.x0 + label_w + 2 * pad, p.y0 + header + pad, p.x1 - pad, p.y1 - fs - 2 * pad};
  if (a.width() < 20. * scale || a.height() < 10. * scale) return;
  if (ax.equal_aspect) {
    EqualAspect(r, a.width(), a.height());
    yt = NiceTicks(r.y0, r.y1, std::max(2, static_cast<int>(a.height() / (2.6 * fs))));
  }
  const Mapper m{r, a};
  cairo_set_line_width(cr, 1. * scale);
  CairoYTicks(cr, a, m, yt, pal, fs, pad);
  CairoXTicks(cr, ax, a, m, r, pal, fs, pad);
  SetColor(cr, pal.frame);
  cairo_rectangle(cr, a.x0, a.y0, a.width(), a.height());
  cairo_stroke(cr);
  double hx = p.x0 + pad;
  if (!ax.title.empty()) {
    SetColor(cr, pal.title);
    hx += Markup(cr, ax.title, hx, p.y0 + pad, fs, true) + 2 * pad;
  }
  if (!ax.y_label.empty()) {
    SetColor(cr, pal.text);
    Markup(cr, ax.y_label, hx, p.y0 + pad, fs, true);
  }
  cairo_save(cr);
  cairo_rectangle(cr, a.x0, a.y0, a.width(), a.height());
  cairo_clip(cr);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  for (const Series& s : ax.series) CairoSeries(cr, s, m, ax.x_sorted, scale);
  if (ax.legend) CairoLegend(cr, ax, PanelLayout{p, a, header, hx}, m, pal, fs, pad, scale);
  cairo_restore(cr);
}

void CairoFigure(cairo_t* cr, const Figure& f, const FigureSize& size) {
  const double fs = 15. * size.scale;
  cairo_select_font_face(cr, kFontFamily, CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  SetColor(cr, f.palette.background);
  cairo_paint(cr);
  if (!f.title.empty()) {
    SetColor(cr, f.palette.title);
    cairo_set_font_size(cr, 1.2 * fs);
    cairo_move_to(cr, fs, 0.5 * fs + 0.8 * 1.2 * fs);
    cairo_show_text(cr, f.title.c_str());
  }
  const std::vector<Box> boxes = PanelBoxes(f, size.width, size.height, fs);
  for (std::size_t i = 0; i < boxes.size(); ++i)
    CairoPanel(cr, f.panels[i], boxes[i], f.palette, fs, size.scale);
}

cairo_status_t AppendToString(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

}  // namespace

const char* ToString(FigureFormat f) {
  switch (f) {
    case FigureFormat::kPng:
      return "png";
    case FigureFormat::kSvg:
      return "svg";
    case FigureFormat::kPdf:
      return "pdf";
  }
  return "?";
}

FigureFormat ParseFigureFormat(const std::string& text, const std::string& option) {
  for (FigureFormat f : {FigureFormat::kPng, FigureFormat::kSvg, FigureFormat::kPdf})
    if (text == ToString(f)) return f;
  throw InputError(option + " '" + text + "': unknown figure format; expected png, svg or pdf");
}

FigureFormat FigureFormatOf(const std::string& path, const std::string& option) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".png") return FigureFormat::kPng;
  if (ext == ".svg") return FigureFormat::kSvg;
  if (ext == ".pdf") return FigureFormat::kPdf;
  throw InputError(option + " " + path + ": unknown figure format " +
                   (ext.empty() ? "(no extension)" : "'" + ext + "'") +
                   "; the extension chooses it: .png, .svg or .pdf");
}

std::string RenderFigure(const Figure& f, FigureFormat format, const FigureSize& size) {
  std::string bytes;
  cairo_surface_t* surface = nullptr;
  switch (format) {
    case FigureFormat::kPng:
      surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, size.width, size.height);
      break;
    case FigureFormat::kSvg:
      surface = cairo_svg_surface_create_for_stream(AppendToString, &bytes, size.width, size.height);
      break;
    case FigureFormat::kPdf:
      surface = cairo_pdf_surface_create_for_stream(AppendToString, &bytes, size.width, size.height);
      break;
  }
  cairo_t* cr = cairo_create(surface);
  CairoFigure(cr, f, size);
  const cairo_status_t drawn = cairo_status(cr);
  cairo_destroy(cr);
  if (format == FigureFormat::kPng && drawn == CAIRO_STATUS_SUCCESS)
    cairo_surface_write_to_png_stream(surface, AppendToString, &bytes);
  cairo_surface_finish(surface);
  const cairo_status_t st = drawn != CAIRO_STATUS_SUCCESS ? drawn : cairo_surface_status(surface);
  cairo_surface_destroy(surface);
  if (st != CAIRO_STATUS_SUCCESS)
    throw InputError(std::string("cairo could not draw the figure: ") + cairo_status_to_string(st));
  return bytes;
}

void WriteFigure(const Figure& f, const std::string& path, const FigureSize& size) {
  const FigureFormat format = FigureFormatOf(path, "figure");
  WriteFileAtomically(path, RenderFigure(f, format, size));
}

}  // namespace snakesim::figure
