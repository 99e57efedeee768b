#include "session/panel_layout.h"

#include <algorithm>
#include <cmath>

namespace snakesim {

namespace {
// The control panel's width: 370 px at scale 1, less in a narrow window so that the viewport and the toolbar
// keep most of it (at 800 px: 320 px).
float ControlsWidth(float w, double scale) {
  return std::clamp(std::min(370.f * static_cast<float>(scale), 0.4f * w), std::min(w, 220.f), w);
}
float PlotsHeight(float h, double scale) {
  return std::clamp(std::min(280.f * static_cast<float>(scale), 0.38f * h), std::min(h, 120.f), h);
}

template <class Defaults>
std::optional<ScreenRect> Place(const PanelPlacement& p, float w, float h, bool reset, Defaults defaults) {
  if (w <= 0.f || h <= 0.f) return std::nullopt;
  if (reset) return defaults(w, h);
  if (!p.seen) return std::nullopt;  // the first frame: ImGui's saved rectangle, or the default
  const bool resized = p.display_w > 0.f && (p.display_w != w || p.display_h != h);
  if (resized && SameRect(p.rect, defaults(p.display_w, p.display_h))) {
    const ScreenRect d = defaults(w, h);
    if (SameRect(p.rect, d, 0.5f)) return std::nullopt;
    return d;  // docked: stays docked
  }
  if (Inside(p.rect, w, h)) return std::nullopt;
  if (p.rect.w > w + 1.f || p.rect.h > h + 1.f) return defaults(w, h);  // cannot fit: lay it out anew
  return ClampInto(p.rect, w, h);
}

}  // namespace

ScreenRect DefaultControlsRect(float w, float h, double scale) {
  const float cw = ControlsWidth(w, scale);
  return {w - cw, 0.f, cw, h};
}

ScreenRect DefaultPlotsRect(float w, float h, double scale) {
  const float ph = PlotsHeight(h, scale);
  return {0.f, h - ph, std::max(1.f, w - ControlsWidth(w, scale)), ph};
}

bool Inside(const ScreenRect& r, float w, float h, float tol) {
  return r.x >= -tol && r.y >= -tol && r.x + r.w <= w + tol && r.y + r.h <= h + tol;
}

ScreenRect ClampInto(ScreenRect r, float w, float h) {
  r.w = std::min(r.w, w);
  r.h = std::min(r.h, h);
  r.x = std::clamp(r.x, 0.f, w - r.w);
  r.y = std::clamp(r.y, 0.f, h - r.h);
  return r;
}

bool SameRect(const ScreenRect& a, const ScreenRect& b, float tol) {
  return std::abs(a.x - b.x) <= tol && std::abs(a.y - b.y) <= tol && std::abs(a.w - b.w) <= tol &&
         std::abs(a.h - b.h) <= tol;
}

std::optional<ScreenRect> PlacePanel(const PanelPlacement& p, Panel which, float w, float h, double scale,
                                     bool reset) {
  return Place(p, w, h, reset, [&](float dw, float dh) {
    return which == Panel::kControls ? DefaultControlsRect(dw, dh, scale) : DefaultPlotsRect(dw, dh, scale);
  });
}

void NotePanel(PanelPlacement* p, const ScreenRect& rect, float w, float h) {
  if (p->seen) p->display_w = w, p->display_h = h;
  p->seen = true;
  p->rect = rect;
}

}  // namespace snakesim
