#pragma once
// World ↔ screen mapping of the viewport. World: metres, y up. Screen: pixels, y down, origin at the top
// left of the display. s = o + c + k [x − x_c, −(y − y_c)], with o the viewport's top-left corner, c half
// its size, k pixels per metre and x_c the world point at the viewport centre.
#include <Eigen/Core>
#include <optional>

namespace snakesim {

struct ViewTransform {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();  // world point at the middle of the viewport [m]
  double pixels_per_meter = 500.;
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();     // viewport top-left on screen [px]
  Eigen::Vector2d size = Eigen::Vector2d(1280., 800.);  // viewport size [px]

  static constexpr double kMinZoom = 5.;      // px/m: a 250 m wide view on a 1280 px screen
  static constexpr double kMaxZoom = 50000.;  // px/m: a 2.5 cm wide view

  Eigen::Vector2d to_screen(const Eigen::Vector2d& w) const;
  Eigen::Vector2d to_world(const Eigen::Vector2d& s) const;
  double to_pixels(double metres) const { return metres * pixels_per_meter; }

  // Drag the world by d pixels on screen (the point under the cursor follows the cursor).
  void pan_pixels(const Eigen::Vector2d& d);
  // Multiply the zoom by factor, keeping the world point under the screen point fixed.
  void zoom_about(const Eigen::Vector2d& screen, double factor);
  // Show the world box [lo, hi] in the sub-rectangle [area_lo, area_hi] of the screen, with a margin.
  void fit(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, const Eigen::Vector2d& area_lo,
           const Eigen::Vector2d& area_hi, double margin_px);
  // Put world point w at the centre of the screen sub-rectangle [area_lo, area_hi].
  void center_in(const Eigen::Vector2d& w, const Eigen::Vector2d& area_lo, const Eigen::Vector2d& area_hi);
};

// A screen point outside the area [lo, hi] (a steering target scrolled off screen): where to mark it on the
// area's edge, inset by margin px, on the line from the area's centre to it. Nothing if it is inside.
std::optional<Eigen::Vector2d> EdgeMarker(const Eigen::Vector2d& p, const Eigen::Vector2d& lo,
                                          const Eigen::Vector2d& hi, double margin);

}  // namespace snakesim
