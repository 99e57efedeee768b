#include "ui/plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "figure/axes_layout.h"
#include "ui/draw_util.h"

namespace snakesim::ui {

namespace {

using figure::TickLabel;  // the tick labels of figure/axes_layout.h, as the cairo figures

// Index range [i0, i1) of a sorted series covering [x0, x1], with one point either side for continuity.
void VisibleRange(const PlotSeries& s, double x0, double x1, bool sorted, int* i0, int* i1) {
  if (!sorted) {
    *i0 = 0;
    *i1 = s.count;
    return;
  }
  *i0 = std::max(0, static_cast<int>(std::lower_bound(s.x, s.x + s.count, x0) - s.x) - 1);
  *i1 = std::min(s.count, static_cast<int>(std::upper_bound(s.x, s.x + s.count, x1) - s.x) + 1);
}

struct Mapper {
  double x0, x1, y0, y1;
  ImVec2 p0, p1;
  ImVec2 operator()(double x, double y) const {
    return ImVec2(static_cast<float>(p0.x + (x - x0) / (x1 - x0) * (p1.x - p0.x)),
                  static_cast<float>(p1.y - (y - y0) / (y1 - y0) * (p1.y - p0.y)));
  }
};

// reduced: the min/max pairs reverse direction at every column, where a polyline's mitred joins break up;
// separate segments draw them cleanly.
void Flush(ImDrawList* dl, std::vector<ImVec2>& pts, const PlotSeries& s, bool reduced = false) {
  SimplifyPolyline(&pts, 0.3f);  // straight runs at the screen's resolution: one segment
  if (pts.size() >= 2) {
    if (s.dashed) {
      AddDashedPolyline(dl, pts.data(), static_cast<int>(pts.size()), s.color, s.thickness, 6.f, 4.f);
    } else if (reduced) {
      for (std::size_t i = 0; i + 1 < pts.size(); ++i) dl->AddLine(pts[i], pts[i + 1], s.color, s.thickness);
    } else {
      dl->AddPolyline(pts.data(), static_cast<int>(pts.size()), s.color, 0, s.thickness);
    }
  }
  pts.clear();
}

// Draws one series; a sorted series with more points than 2× the pixel width keeps each column's min/max
// (one point where they are within a pixel), so that a full window costs its width in pixels whatever the
// sample count. Widths are whole pixels (WholePixels: textured lines, a third of the triangles).
void DrawSeries(ImDrawList* dl, const PlotSeries& series, const Mapper& m, bool sorted) {
  PlotSeries s = series;
  s.thickness = WholePixels(s.thickness);
  int i0, i1;
  VisibleRange(s, m.x0, m.x1, sorted, &i0, &i1);
  std::vector<ImVec2> pts;
  const float width = m.p1.x - m.p0.x;
  const bool reduce = sorted && (i1 - i0) > 2 * static_cast<int>(width);
  if (!reduce) {
    const int stride = std::max(1, (i1 - i0) / 8000);
    for (int i = i0; i < i1; i += stride) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
        Flush(dl, pts, s);
        continue;
      }
      pts.push_back(m(s.x[i], s.y[i]));
    }
    Flush(dl, pts, s);
    return;
  }
  int col = -1, imin = -1, imax = -1;
  auto emit = [&]() {
    if (imin < 0) return;
    const int a = std::min(imin, imax), b = std::max(imin, imax);
    const ImVec2 pa = m(s.x[a], s.y[a]), pb = m(s.x[b], s.y[b]);
    pts.push_back(pa);
    if (b != a && std::abs(pb.y - pa.y) >= 1.f) pts.push_back(pb);
  };
  for (int i = i0; i < i1; ++i) {
    if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
      emit();
      imin = imax = -1;
      Flush(dl, pts, s, true);
      continue;
    }
    const int c = static_cast<int>(m(s.x[i], 0.).x);
    if (c != col || imin < 0) {  // a new column, or the first point after a gap (ASan: y[-1] was read)
      emit();
      col = c;
      imin = imax = i;
    } else {
      if (s.y[i] < s.y[imin]) imin = i;
      if (s.y[i] > s.y[imax]) imax = i;
    }
  }
  emit();
  Flush(dl, pts, s, true);
}

void DataRange(const std::vector<PlotSeries>& series, bool sorted, double x0, double x1, bool use_x,
               double* lo, double* hi, bool want_x) {
  for (const PlotSeries& s : series) {
    int i0 = 0, i1 = s.count;
    if (use_x) VisibleRange(s, x0, x1, sorted, &i0, &i1);
    for (int i = i0; i < i1; ++i) {
      const double v = want_x ? s.x[i] : s.y[i];
      if (use_x && sorted && (s.x[i] < x0 || s.x[i] > x1)) continue;
      if (!std::isfinite(v)) continue;
      *lo = std::min(*lo, v);
      *hi = std::max(*hi, v);
    }
  }
}

}  // namespace

std::vector<double> NiceTicks(double lo, double hi, int max_ticks) {
  return figure::NiceTicks(lo, hi, max_ticks);
}

ImU32 SeriesColor(int i, int alpha) {
  static constexpr unsigned char kPalette[][3] = {
      {86, 180, 233}, {230, 159, 0},   {0, 200, 140},   {240, 228, 66},  {204, 121, 167},
      {213, 94, 0},   {160, 160, 255}, {180, 220, 120}, {255, 120, 120}, {120, 220, 220}};
  const auto& c = kPalette[static_cast<unsigned>(i) % 10];
  return IM_COL32(c[0], c[1], c[2], alpha);
}

namespace {

// The data ranges: x as given or from all data; y from the data within the x range.
void PlotRanges(const PlotOptions& o, const std::vector<PlotSeries>& series, double* x0, double* x1,
                double* y0, double* y1) {
  *x0 = o.x_min, *x1 = o.x_max;
  if (std::isnan(*x0) || std::isnan(*x1)) {
    double lo = 1e300, hi = -1e300;
    DataRange(series, o.x_sorted, 0., 0., false, &lo, &hi, true);
    if (std::isnan(*x0)) *x0 = lo <= hi ? lo : 0.;
    if (std::isnan(*x1)) *x1 = lo <= hi ? hi : 1.;
  }
  if (!(*x1 > *x0)) *x1 = *x0 + 1.;
  *y0 = o.y_min, *y1 = o.y_max;
  if (std::isnan(*y0) || std::isnan(*y1)) {
    double lo = 1e300, hi = -1e300;
    DataRange(series, o.x_sorted, *x0, *x1, true, &lo, &hi, false);
    if (lo > hi) lo = 0., hi = 1.;
    const double span = std::max({hi - lo, o.y_min_span, 1e-6 * std::max(std::abs(lo), std::abs(hi))});
    const double mid = 0.5 * (lo + hi);
    if (std::isnan(*y0)) *y0 = mid - 0.55 * span;
    if (std::isnan(*y1)) *y1 = mid + 0.55 * span;
  }
  if (!(*y1 > *y0)) *y1 = *y0 + 1.;
}

// The legend's entries laid out in lines of at most `width` px, above the data (never over a curve).
struct LegendLayout {
  std::vector<std::vector<const PlotSeries*>> lines;
  float line_h = 0.f;
};

float LegendEntryWidth(ImFont* font, float fs, const PlotSeries& s) {
  const float pad = 4.f;
  return 1.6f * fs + pad + font->CalcTextSizeA(fs, 1e9f, 0.f, s.label.c_str()).x + 3 * pad;
}

LegendLayout LayoutLegend(ImFont* font, float fs, const std::vector<PlotSeries>& series, float first_width,
                          float width) {
  LegendLayout l;
  l.line_h = fs + 4.f;
  float room = first_width, used = 0.f;
  l.lines.emplace_back();
  for (const PlotSeries& s : series) {
    if (s.label.empty()) continue;
    const float w = LegendEntryWidth(font, fs, s);
    if (used + w > room && !(l.lines.back().empty() && l.lines.size() > 1)) {
      l.lines.emplace_back();
      room = width, used = 0.f;
    }
    l.lines.back().push_back(&s);
    used += w;
  }
  return l;
}

void DrawLegendLine(ImDrawList* dl, ImFont* font, float fs, const PlotOptions& o,
                    const std::vector<const PlotSeries*>& line, float right, float y) {
  const float pad = 4.f;
  float w = 0.f;
  for (const PlotSeries* s : line) w += LegendEntryWidth(font, fs, *s);
  float x = right - w + 3 * pad;
  for (const PlotSeries* s : line) {
    const float sample = 1.6f * fs;
    const ImVec2 la(x, y + 0.5f * fs), lb(x + sample, y + 0.5f * fs);
    if (s->dashed) {
      const ImVec2 seg[2] = {la, lb};
      AddDashedPolyline(dl, seg, 2, s->color, WholePixels(s->thickness), 5.f, 3.f);
    } else {
      dl->AddLine(la, lb, s->color, WholePixels(s->thickness));
    }
    dl->AddText(font, fs, ImVec2(lb.x + pad, y), o.text, s->label.c_str());
    x += LegendEntryWidth(font, fs, *s);
  }
}

// Tick lines and labels of both axes, and the x label.
void DrawAxes(ImDrawList* dl, ImFont* font, float fs, const PlotOptions& o, const Mapper& m,
              const std::vector<double>& yt) {
  const float pad = 4.f;
  const ImVec2 a = m.p0, b = m.p1;
  const double ys = yt.size() > 1 ? yt[1] - yt[0] : 1.;
  for (double v : yt) {
    const float y = m(m.x0, v).y;
    dl->AddRectFilled(ImVec2(a.x, std::floor(y)), ImVec2(b.x, std::floor(y) + 1.f), o.grid);  // no AA needed
    const std::string s = TickLabel(v, ys);
    const float w = font->CalcTextSizeA(fs, 1e9f, 0.f, s.c_str()).x;
    dl->AddText(font, fs, ImVec2(a.x - pad - w, y - 0.5f * fs), o.text, s.c_str());
  }
  const float xlabel_w = o.x_label.empty() ? 0.f : font->CalcTextSizeA(fs, 1e9f, 0.f, o.x_label.c_str()).x;
  const std::vector<double> xt =
      NiceTicks(m.x0, m.x1, std::max(2, static_cast<int>((b.x - a.x) / (5.f * fs))));
  const double xs = xt.size() > 1 ? xt[1] - xt[0] : 1.;
  for (double v : xt) {
    const float x = m(v, m.y0).x;
    dl->AddRectFilled(ImVec2(std::floor(x), a.y), ImVec2(std::floor(x) + 1.f, b.y), o.grid);
    const std::string s = TickLabel(v, xs);
    const float w = font->CalcTextSizeA(fs, 1e9f, 0.f, s.c_str()).x;
    if (x + 0.5f * w < b.x - xlabel_w - 2 * pad)
      dl->AddText(font, fs, ImVec2(x - 0.5f * w, b.y + pad), o.text, s.c_str());
  }
  if (!o.x_label.empty()) dl->AddText(font, fs, ImVec2(b.x - xlabel_w, b.y + pad), o.text, o.x_label.c_str());
  dl->AddRect(a, b, o.frame);
}

// The header's layout (title, y label, legend) and the data rectangle [a, b] it leaves.
struct PlotLayout {
  bool ylabel_below = false;
  float ylabel_x = 0.f;
  LegendLayout legend;
  std::vector<double> yt;
  ImVec2 a, b;
  bool fits() const { return b.x - a.x >= 20.f && b.y - a.y >= 10.f; }
};

PlotLayout LayoutPlot(ImFont* font, float fs, ImVec2 p0, ImVec2 p1, const PlotOptions& o,
                      const std::vector<PlotSeries>& series, double y0, double y1, bool with_legend) {
  // Layout: the header (title, y label, the legend right-aligned, on more lines when it does not fit
  // beside them), y tick labels on the left, x tick labels below. The legend is never over the data.
  const float pad = 4.f;
  PlotLayout l;
  float hx = p0.x + pad;  // where the header's text ends
  if (!o.title.empty()) hx += font->CalcTextSizeA(fs, 1e9f, 0.f, o.title.c_str()).x + 2 * pad;
  const float ylabel_w =
      o.y_label.empty() ? 0.f : font->CalcTextSizeA(fs, 1e9f, 0.f, o.y_label.c_str()).x + 2 * pad;
  bool any_label = false;
  for (const PlotSeries& s : series) any_label |= !s.label.empty();
  // A narrow plot: the y label on a line of its own below the title (never over the next plot).
  l.ylabel_below = !o.title.empty() && !o.y_label.empty() && hx + ylabel_w > p1.x - pad;
  l.ylabel_x = l.ylabel_below ? p0.x + pad : hx;
  if (with_legend && o.legend && any_label)
    l.legend = LayoutLegend(font, fs, series, p1.x - pad - (l.ylabel_below ? l.ylabel_x : hx) - ylabel_w,
                            p1.x - p0.x - 2 * pad);
  const int header_lines =
      (l.ylabel_below ? 1 : 0) +
      std::max<int>(o.title.empty() && o.y_label.empty() ? 0 : 1, static_cast<int>(l.legend.lines.size()));
  const float header = header_lines * (fs + pad);
  l.yt = NiceTicks(y0, y1, std::max(2, static_cast<int>((p1.y - p0.y - header) / (2.6f * fs))));
  const double ystep = l.yt.size() > 1 ? l.yt[1] - l.yt[0] : 1.;
  float label_w = 0.f;
  for (double v : l.yt)
    label_w = std::max(label_w, font->CalcTextSizeA(fs, 1e9f, 0.f, TickLabel(v, ystep).c_str()).x);
  l.a = ImVec2(p0.x + label_w + 2 * pad, p0.y + header + pad);
  l.b = ImVec2(p1.x - pad, p1.y - fs - 2 * pad);
  return l;
}

}  // namespace

void DrawPlot(ImDrawList* dl, ImVec2 p0, ImVec2 p1, const PlotOptions& o,
              const std::vector<PlotSeries>& series) {
  ImFont* font = ImGui::GetFont();
  const float fs = ImGui::GetFontSize() * o.font_scale;
  const float pad = 4.f;
  dl->AddRectFilled(p0, p1, o.background, 3.f);
  double x0, x1, y0, y1;
  PlotRanges(o, series, &x0, &x1, &y0, &y1);
  // A plot too short for its legend's lines keeps its data and drops the legend (the series' colours are
  // the same in every plot of the row); one too small for any data shows its title alone.
  PlotLayout l = LayoutPlot(font, fs, p0, p1, o, series, y0, y1, true);
  if (!l.fits() && !l.legend.lines.empty()) l = LayoutPlot(font, fs, p0, p1, o, series, y0, y1, false);
  if (!l.fits()) {
    dl->PushClipRect(p0, p1, true);
    if (!o.title.empty())
      dl->AddText(font, fs, ImVec2(p0.x + pad, p0.y + pad), o.title_color, o.title.c_str());
    dl->PopClipRect();
    return;
  }
  const bool ylabel_below = l.ylabel_below;
  const float ylabel_x = l.ylabel_x;
  const LegendLayout& legend = l.legend;
  std::vector<double>& yt = l.yt;
  const ImVec2 a = l.a, b = l.b;
  if (o.equal_aspect) {  // widen the tighter axis so that one metre is as long on both
    const double sx = (x1 - x0) / (b.x - a.x), sy = (y1 - y0) / (b.y - a.y);
    if (sx > sy) {
      const double c = 0.5 * (y0 + y1), h = 0.5 * sx * (b.y - a.y);
      y0 = c - h, y1 = c + h;
    } else {
      const double c = 0.5 * (x0 + x1), h = 0.5 * sy * (b.x - a.x);
      x0 = c - h, x1 = c + h;
    }
    yt = NiceTicks(y0, y1, std::max(2, static_cast<int>((b.y - a.y) / (2.6f * fs))));
  }
  const Mapper m{x0, x1, y0, y1, a, b};
  DrawAxes(dl, font, fs, o, m, yt);
  if (!o.title.empty()) dl->AddText(font, fs, ImVec2(p0.x + pad, p0.y + pad), o.title_color, o.title.c_str());
  float ly = p0.y + pad + (ylabel_below ? fs + pad : 0.f);
  if (!o.y_label.empty()) dl->AddText(font, fs, ImVec2(ylabel_x, ly), o.text, o.y_label.c_str());
  for (const auto& line : legend.lines) {
    if (!line.empty()) DrawLegendLine(dl, font, fs, o, line, p1.x - pad, ly);
    ly += fs + pad;
  }
  dl->PushClipRect(a, b, true);
  for (std::size_t k = 0; k < o.x_markers.size() && !o.marker_colors.empty(); ++k) {
    const double x = o.x_markers[k];
    if (x < m.x0 || x > m.x1) continue;
    const float px = std::floor(m(x, m.y0).x);
    dl->AddRectFilled(ImVec2(px, a.y), ImVec2(px + 2.f, b.y),
                      o.marker_colors[std::min(k, o.marker_colors.size() - 1)]);
  }
  for (const PlotSeries& s : series)
    if (s.count > 0) DrawSeries(dl, s, m, o.x_sorted);
  dl->PopClipRect();
}

void Plot(const char* id, ImVec2 size, const PlotOptions& options, const std::vector<PlotSeries>& series) {
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  if (size.x <= 0.f) size.x = std::max(50.f, avail.x + size.x);
  if (size.y <= 0.f) size.y = std::max(50.f, avail.y + size.y);
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  ImGui::InvisibleButton(id, size);
  DrawPlot(ImGui::GetWindowDrawList(), p0, ImVec2(p0.x + size.x, p0.y + size.y), options, series);
}

}  // namespace snakesim::ui
