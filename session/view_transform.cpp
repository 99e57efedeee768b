#include "session/view_transform.h"

#include <algorithm>
#include <cmath>

namespace snakesim {

Eigen::Vector2d ViewTransform::to_screen(const Eigen::Vector2d& w) const {
  const Eigen::Vector2d d = w - center;
  return origin + 0.5 * size + pixels_per_meter * Eigen::Vector2d(d.x(), -d.y());
}

Eigen::Vector2d ViewTransform::to_world(const Eigen::Vector2d& s) const {
  const Eigen::Vector2d d = (s - origin - 0.5 * size) / pixels_per_meter;
  return center + Eigen::Vector2d(d.x(), -d.y());
}

void ViewTransform::pan_pixels(const Eigen::Vector2d& d) {
  center -= Eigen::Vector2d(d.x(), -d.y()) / pixels_per_meter;
}

void ViewTransform::zoom_about(const Eigen::Vector2d& screen, double factor) {
  const Eigen::Vector2d before = to_world(screen);
  pixels_per_meter = std::clamp(pixels_per_meter * factor, kMinZoom, kMaxZoom);
  center += before - to_world(screen);
}

void ViewTransform::center_in(const Eigen::Vector2d& w, const Eigen::Vector2d& area_lo,
                              const Eigen::Vector2d& area_hi) {
  // The area's centre should show w: shift the viewport centre by the area's offset from it.
  const Eigen::Vector2d off = 0.5 * (area_lo + area_hi) - (origin + 0.5 * size);
  center = w - Eigen::Vector2d(off.x(), -off.y()) / pixels_per_meter;
}

void ViewTransform::fit(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, const Eigen::Vector2d& area_lo,
                        const Eigen::Vector2d& area_hi, double margin_px) {
  const Eigen::Vector2d extent = (hi - lo).cwiseMax(Eigen::Vector2d(1e-3, 1e-3));
  const Eigen::Vector2d avail =
      (area_hi - area_lo - Eigen::Vector2d::Constant(2. * margin_px)).cwiseMax(Eigen::Vector2d(10., 10.));
  pixels_per_meter = std::clamp(std::min(avail.x() / extent.x(), avail.y() / extent.y()), kMinZoom, kMaxZoom);
  center_in(0.5 * (lo + hi), area_lo, area_hi);
}

std::optional<Eigen::Vector2d> EdgeMarker(const Eigen::Vector2d& p, const Eigen::Vector2d& lo,
                                          const Eigen::Vector2d& hi, double margin) {
  const Eigen::Vector2d a = lo.array() + margin, b = hi.array() - margin;
  if ((p.array() >= lo.array()).all() && (p.array() <= hi.array()).all()) return std::nullopt;
  if (!((b - a).array() > 0.).all() || !p.allFinite()) return std::nullopt;
  const Eigen::Vector2d c = 0.5 * (a + b), d = p - c, half = 0.5 * (b - a);
  // The largest s with c + s d inside [a, b].
  double s = 1.;
  for (int k = 0; k < 2; ++k)
    if (std::abs(d(k)) > 1e-12) s = std::min(s, half(k) / std::abs(d(k)));
  return Eigen::Vector2d(c + s * d);
}

}  // namespace snakesim
