#include "ui/heatmap.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "figure/axes_layout.h"
#include "ui/draw_util.h"
#include "ui/plot.h"

namespace snakesim::ui {

namespace {

// Viridis at 9 stops (matplotlib's, rounded), linearly interpolated.
constexpr unsigned char kHeatmapStops[][3] = {{68, 1, 84},    {71, 44, 122},  {59, 81, 139},
                                              {44, 113, 142}, {33, 144, 141}, {39, 173, 129},
                                              {92, 200, 99},  {170, 220, 50}, {253, 231, 37}};

bool HeatmapIsDark(ImU32 c) {
  const double r = (c >> IM_COL32_R_SHIFT) & 0xFF, g = (c >> IM_COL32_G_SHIFT) & 0xFF,
               b = (c >> IM_COL32_B_SHIFT) & 0xFF;
  return 0.299 * r + 0.587 * g + 0.114 * b < 140.;
}

}  // namespace

ImU32 HeatmapColor(double t) {
  if (std::isnan(t)) return IM_COL32(128, 128, 128, 255);
  t = std::clamp(t, 0., 1.) * 8.;
  const int i = std::min(7, static_cast<int>(t));
  const double f = t - i;
  unsigned char c[3];
  for (int k = 0; k < 3; ++k)
    c[k] = static_cast<unsigned char>(
        std::lround(kHeatmapStops[i][k] + f * (kHeatmapStops[i + 1][k] - kHeatmapStops[i][k])));
  return IM_COL32(c[0], c[1], c[2], 255);
}

namespace {

// What the parts of a heatmap share: where they draw, the font, and the colour scale [lo, hi].
struct HeatmapPen {
  ImDrawList* dl;
  ImFont* font;
  float fs, pad;
  const HeatmapOptions& o;
  double lo = 0., hi = 1.;
  float text_w(const std::string& s) const { return font->CalcTextSizeA(fs, 1e9f, 0.f, s.c_str()).x; }
  ImU32 colour_of(double x) const {
    if (!std::isfinite(x)) return o.missing;
    const double t = (x - lo) / (hi - lo);
    return HeatmapColor(o.reverse ? 1. - t : t);
  }
};

// The colour scale: the options' limits, a NaN limit taken from the finite values, never an empty range.
void HeatmapScale(HeatmapPen& h, const std::vector<double>& v, int cells) {
  double lo = h.o.v_min, hi = h.o.v_max;
  if (std::isnan(lo) || std::isnan(hi)) {
    double dlo = 1e300, dhi = -1e300;
    for (int k = 0; k < cells; ++k)
      if (std::isfinite(v[k])) dlo = std::min(dlo, v[k]), dhi = std::max(dhi, v[k]);
    if (dlo > dhi) dlo = 0., dhi = 1.;
    if (std::isnan(lo)) lo = dlo;
    if (std::isnan(hi)) hi = dhi;
  }
  if (!(hi > lo)) hi = lo + (lo == 0. ? 1. : 1e-3 * std::abs(lo));
  h.lo = lo, h.hi = hi;
}

// The cells of the grid [a, b], each annotated with its value where the text fits.
void HeatmapCells(const HeatmapPen& h, ImVec2 a, ImVec2 b, const std::vector<double>& v, int rows, int cols) {
  const HeatmapOptions& o = h.o;
  const float cw = (b.x - a.x) / cols, ch = (b.y - a.y) / rows;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const double x = v[r * cols + c];
      const ImVec2 c0(a.x + c * cw, a.y + r * ch), c1(a.x + (c + 1) * cw, a.y + (r + 1) * ch);
      const ImU32 col = h.colour_of(x);
      h.dl->AddRectFilled(c0, c1, col);
      if (!o.annotate) continue;
      char buf[32];
      if (std::isfinite(x))
        std::snprintf(buf, sizeof buf, o.format, x);
      else
        std::snprintf(buf, sizeof buf, "%s", "–");
      const float w = h.text_w(buf);
      if (w + 2 * h.pad > cw || h.fs > ch) continue;
      h.dl->AddText(h.font, h.fs, ImVec2(0.5f * (c0.x + c1.x) - 0.5f * w, 0.5f * (c0.y + c1.y) - 0.5f * h.fs),
                    HeatmapIsDark(col) ? IM_COL32(255, 255, 255, 255) : IM_COL32(0, 0, 0, 255), buf);
    }
}

// Row labels left of the grid, column labels (each that fits beside the last one drawn) and the x label under
// it, the title and y label in the header row from p0.
void HeatmapLabels(const HeatmapPen& h, ImVec2 p0, ImVec2 a, ImVec2 b, int rows, int cols) {
  const HeatmapOptions& o = h.o;
  const float fs = h.fs, pad = h.pad, cw = (b.x - a.x) / cols, ch = (b.y - a.y) / rows;
  for (int r = 0; r < rows && r < static_cast<int>(o.rows.size()); ++r)
    h.dl->AddText(h.font, fs, ImVec2(a.x - pad - h.text_w(o.rows[r]), a.y + (r + 0.5f) * ch - 0.5f * fs),
                  o.text, o.rows[r].c_str());
  float last_end = -1e9f;
  for (int c = 0; c < cols && c < static_cast<int>(o.columns.size()); ++c) {
    const float w = h.text_w(o.columns[c]), x = a.x + (c + 0.5f) * cw - 0.5f * w;
    if (x < last_end + pad) continue;
    h.dl->AddText(h.font, fs, ImVec2(x, b.y + pad), o.text, o.columns[c].c_str());
    last_end = x + w;
  }
  if (!o.x_label.empty())
    h.dl->AddText(h.font, fs,
                  ImVec2(0.5f * (a.x + b.x) - 0.5f * h.text_w(o.x_label),
                         b.y + pad + (o.columns.empty() ? 0.f : fs + pad)),
                  o.text, o.x_label.c_str());
  float hx = p0.x + pad;
  if (!o.title.empty()) {
    h.dl->AddText(h.font, fs, ImVec2(hx, p0.y + pad), o.title_color, o.title.c_str());
    hx += h.text_w(o.title) + 3 * pad;
  }
  if (!o.y_label.empty()) h.dl->AddText(h.font, fs, ImVec2(hx, p0.y + pad), o.text, o.y_label.c_str());
}

// The colour bar right of the grid [a, b]: a vertical ramp from lo (bottom) to hi (top), with ticks and the
// label above it (kept left of p1_x).
void HeatmapColorBar(const HeatmapPen& h, ImVec2 a, ImVec2 b, float p1_x, float bar_w,
                     const std::vector<double>& ticks, double tstep) {
  const HeatmapOptions& o = h.o;
  const float fs = h.fs, pad = h.pad;
  const double lo = h.lo, hi = h.hi;
  const ImVec2 ba(b.x + 3 * pad, a.y + (o.colorbar_label.empty() ? 0.5f * fs : 1.5f * fs + pad)),
      bb(ba.x + bar_w, b.y);
  if (bb.y - ba.y <= 10.f) return;
  const int steps = std::max(2, static_cast<int>(bb.y - ba.y));
  for (int k = 0; k < steps; ++k) {
    const float y0 = bb.y - (bb.y - ba.y) * k / steps, y1 = bb.y - (bb.y - ba.y) * (k + 1) / steps;
    h.dl->AddRectFilled(ImVec2(ba.x, y1), ImVec2(bb.x, y0 + 0.5f),
                        h.colour_of(lo + (hi - lo) * (k + 0.5) / steps));
  }
  h.dl->AddRect(ba, bb, o.frame);
  for (double t : ticks) {
    const float y = static_cast<float>(bb.y - (t - lo) / (hi - lo) * (bb.y - ba.y));
    h.dl->AddLine(ImVec2(bb.x, y), ImVec2(bb.x + pad, y), o.frame);
    h.dl->AddText(h.font, fs, ImVec2(bb.x + 2 * pad, y - 0.5f * fs), o.text,
                  figure::TickLabel(t, tstep).c_str());
  }
  if (!o.colorbar_label.empty()) {
    const float w = h.text_w(o.colorbar_label);
    h.dl->AddText(h.font, fs, ImVec2(std::min(ba.x, p1_x - pad - w), a.y), o.text,
                  o.colorbar_label.c_str());  // in the column right of the grid, above the bar
  }
}

}  // namespace

void DrawHeatmap(ImDrawList* dl, ImVec2 p0, ImVec2 p1, const HeatmapOptions& o, const std::vector<double>& v,
                 int rows, int cols) {
  HeatmapPen h{dl, ImGui::GetFont(), ImGui::GetFontSize() * o.font_scale, 4.f, o};
  const float fs = h.fs, pad = h.pad;
  dl->AddRectFilled(p0, p1, o.background, 3.f);
  if (rows <= 0 || cols <= 0 || static_cast<int>(v.size()) < rows * cols) return;
  HeatmapScale(h, v, rows * cols);
  // Layout: title and y label on top, row labels left, column labels and x label below, colour bar right.
  const float header = o.title.empty() && o.y_label.empty() ? pad : fs + 2 * pad;
  float row_w = 0.f;
  for (int r = 0; r < rows && r < static_cast<int>(o.rows.size()); ++r)
    row_w = std::max(row_w, h.text_w(o.rows[r]));
  const std::vector<double> ticks = NiceTicks(h.lo, h.hi, 6);
  const double tstep = ticks.size() > 1 ? ticks[1] - ticks[0] : 1.;
  float tick_w = 0.f;
  for (double t : ticks) tick_w = std::max(tick_w, h.text_w(figure::TickLabel(t, tstep)));
  const float bar_w = 1.2f * fs;
  const float label_w = o.colorbar_label.empty() ? 0.f : h.text_w(o.colorbar_label) + 3 * pad;
  const float right = std::max(3 * pad + bar_w + pad + tick_w + pad, label_w);
  const float footer = (o.columns.empty() ? 0.f : fs + pad) + (o.x_label.empty() ? 0.f : fs + pad) + pad;
  const ImVec2 a(p0.x + pad + row_w + (row_w > 0.f ? pad : 0.f), p0.y + header + pad);
  const ImVec2 b(p1.x - right, p1.y - footer);
  if (b.x - a.x < 10.f || b.y - a.y < 10.f) return;
  HeatmapCells(h, a, b, v, rows, cols);
  dl->AddRect(a, b, o.frame);
  HeatmapLabels(h, p0, a, b, rows, cols);
  HeatmapColorBar(h, a, b, p1.x, bar_w, ticks, tstep);
}

void Heatmap(const char* id, ImVec2 size, const HeatmapOptions& options, const std::vector<double>& values,
             int rows, int cols) {
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  if (size.x <= 0.f) size.x = std::max(50.f, avail.x + size.x);
  if (size.y <= 0.f) size.y = std::max(50.f, avail.y + size.y);
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  ImGui::InvisibleButton(id, size);
  DrawHeatmap(ImGui::GetWindowDrawList(), p0, ImVec2(p0.x + size.x, p0.y + size.y), options, values, rows,
              cols);
}

}  // namespace snakesim::ui
