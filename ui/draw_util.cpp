#include "ui/draw_util.h"

#include <algorithm>
#include <cmath>

namespace snakesim::ui {

namespace {
// Liang–Barsky: the parameter interval [t0, t1] ⊂ [0, 1] of a + t (b − a) inside the rectangle.
bool ClipSegment(ImVec2 a, ImVec2 b, ImVec2 lo, ImVec2 hi, float* t0, float* t1) {
  *t0 = 0.f, *t1 = 1.f;
  const float d[2] = {b.x - a.x, b.y - a.y}, p[2] = {a.x, a.y}, l[2] = {lo.x, lo.y}, h[2] = {hi.x, hi.y};
  for (int k = 0; k < 2; ++k) {
    if (std::fabs(d[k]) < 1e-12f) {
      if (p[k] < l[k] || p[k] > h[k]) return false;
      continue;
    }
    float ta = (l[k] - p[k]) / d[k], tb = (h[k] - p[k]) / d[k];
    if (ta > tb) std::swap(ta, tb);
    *t0 = std::fmax(*t0, ta);
    *t1 = std::fmin(*t1, tb);
    if (*t0 > *t1) return false;
  }
  return true;
}
}  // namespace

void AddDashedPolyline(ImDrawList* dl, const ImVec2* pts, int count, ImU32 col, float thickness, float dash,
                       float gap) {
  const float period = std::fmax(1.f, dash + gap);
  // Only the part inside the clip rectangle is dashed: a segment may run far off screen.
  const ImVec4 cr =
      dl->_ClipRectStack.Size > 0 ? dl->_ClipRectStack.back() : ImVec4(-1e4f, -1e4f, 1e4f, 1e4f);
  const ImVec2 lo(cr.x - 8.f, cr.y - 8.f), hi(cr.z + 8.f, cr.w + 8.f);
  double along = 0.;  // distance along the polyline, for the dash phase
  for (int i = 0; i + 1 < count; ++i) {
    const ImVec2 a = pts[i], b = pts[i + 1];
    const float dx = b.x - a.x, dy = b.y - a.y;
    const float len = std::sqrt(dx * dx + dy * dy);
    if (!(len > 1e-6f) || !std::isfinite(len)) continue;
    float t0, t1;
    if (ClipSegment(a, b, lo, hi, &t0, &t1)) {
      // Dash boundaries are multiples of the period from the polyline's start.
      const double s0 = along + t0 * len, s1 = along + t1 * len;
      for (double k = std::floor(s0 / period) * period; k < s1; k += period) {
        const double d0 = std::fmax(k, s0), d1 = std::fmin(k + dash, s1);
        if (d1 <= d0) continue;
        const float u0 = static_cast<float>((d0 - along) / len), u1 = static_cast<float>((d1 - along) / len);
        dl->AddLine(ImVec2(a.x + dx * u0, a.y + dy * u0), ImVec2(a.x + dx * u1, a.y + dy * u1), col,
                    thickness);
      }
    }
    along += len;
  }
}

std::vector<ImVec2> ThinPolyline(const std::vector<ImVec2>& pts, float min_px) {
  if (pts.size() <= 2) return pts;
  std::vector<ImVec2> out;
  out.reserve(std::min<std::size_t>(pts.size(), 1024));
  out.push_back(pts.front());
  const float min2 = min_px * min_px;
  for (std::size_t i = 1; i + 1 < pts.size(); ++i) {
    const float dx = pts[i].x - out.back().x, dy = pts[i].y - out.back().y;
    if (dx * dx + dy * dy >= min2) out.push_back(pts[i]);
  }
  out.push_back(pts.back());
  return out;
}

void SimplifyPolyline(std::vector<ImVec2>* pts_in, float tol) {
  std::vector<ImVec2>& pts = *pts_in;
  if (pts.size() <= 2) return;
  const float tol2 = tol * tol;
  // Distance² of p from the segment a–b.
  auto off = [](ImVec2 p, ImVec2 a, ImVec2 b) {
    const float dx = b.x - a.x, dy = b.y - a.y, l2 = dx * dx + dy * dy;
    float u = l2 > 0.f ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / l2 : 0.f;
    u = std::fmin(1.f, std::fmax(0.f, u));
    const float ex = a.x + u * dx - p.x, ey = a.y + u * dy - p.y;
    return ex * ex + ey * ey;
  };
  std::size_t kept = 1, anchor = 0;  // pts[0, kept) are the output; pts[anchor + 1 … i) are dropped so far
  constexpr std::size_t kMaxRun = 256;  // bounds the checks per point
  for (std::size_t i = 1; i + 1 < pts.size(); ++i) {
    const ImVec2 a = pts[kept - 1], c = pts[i + 1];
    bool drop = i - anchor < kMaxRun;
    for (std::size_t j = anchor + 1; drop && j <= i; ++j) drop = off(pts[j], a, c) <= tol2;
    if (drop) continue;
    pts[kept++] = pts[i];
    anchor = i;
  }
  pts[kept++] = pts.back();
  pts.resize(kept);
}

void AddArrow(ImDrawList* dl, ImVec2 from, ImVec2 to, ImU32 col, float thickness, float head) {
  const float dx = to.x - from.x, dy = to.y - from.y;
  const float len = std::sqrt(dx * dx + dy * dy);
  if (len < 1e-3f) return;
  const float ux = dx / len, uy = dy / len;
  const float h = std::fmin(head, 0.6f * len + head * 0.4f);
  const ImVec2 base(to.x - ux * h, to.y - uy * h);
  dl->AddLine(from, base, col, thickness);
  dl->AddTriangleFilled(to, ImVec2(base.x - uy * h * 0.5f, base.y + ux * h * 0.5f),
                        ImVec2(base.x + uy * h * 0.5f, base.y - ux * h * 0.5f), col);
}

void AddCapsule(ImDrawList* dl, ImVec2 a, ImVec2 b, float r, ImU32 fill, ImU32 outline, float outline_w) {
  const float dx = b.x - a.x, dy = b.y - a.y;
  const float ang = std::atan2(dy, dx);
  // One convex path: half circle around b, then half circle around a.
  const int segs = r > 6.f ? 10 : 6;
  dl->PathClear();
  dl->PathArcTo(b, r, ang - kPi * 0.5f, ang + kPi * 0.5f, segs);
  dl->PathArcTo(a, r, ang + kPi * 0.5f, ang + kPi * 1.5f, segs);
  dl->PathFillConvex(fill);
  if (outline_w > 0.f) {
    dl->PathArcTo(b, r, ang - kPi * 0.5f, ang + kPi * 0.5f, segs);
    dl->PathArcTo(a, r, ang + kPi * 0.5f, ang + kPi * 1.5f, segs);
    dl->PathStroke(outline, ImDrawFlags_Closed, outline_w);
  }
}

void AddTextShadowed(ImDrawList* dl, ImVec2 p, ImU32 col, const char* text) {
  const ImU32 shadow = IM_COL32(0, 0, 0, 200);
  dl->AddText(ImVec2(p.x + 1, p.y + 1), shadow, text);
  dl->AddText(p, col, text);
}

double NiceStep(double raw) {
  if (!(raw > 0.) || !std::isfinite(raw)) return 1.;
  const double p = std::pow(10., std::floor(std::log10(raw)));
  const double f = raw / p;
  const double m = f <= 1. ? 1. : f <= 2. ? 2. : f <= 5. ? 5. : 10.;
  return m * p;
}

}  // namespace snakesim::ui
