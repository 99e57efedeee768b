#include "ui/view_update.h"

#include <algorithm>

#include "session/scene.h"

namespace snakesim::ui {

void ViewArea(const UiState& ui, Eigen::Vector2d* lo, Eigen::Vector2d* hi) {
  const ViewTransform& v = ui.view;
  *lo = v.origin;
  *hi = v.origin + v.size;
  const ScreenRect& c = ui.controls_rect;
  if (ui.show_controls && c.w > 0 && c.x + c.w >= hi->x() - 4 && c.x > lo->x() + 100) hi->x() = c.x;
  const ScreenRect& p = ui.plots_rect;
  if (ui.show_plots && p.h > 0 && p.y + p.h >= hi->y() - 4 && p.y > lo->y() + 100) hi->y() = p.y;
  const ScreenRect& t = ui.toolbar_rect;
  if (t.h > 0 && t.y <= lo->y() + 4 && t.y + t.h < hi->y() - 100) lo->y() = t.y + t.h;
}

void UpdateView(UiState& ui, const Session& s) {
  Eigen::Vector2d lo, hi;
  ViewArea(ui, &lo, &hi);
  const SnakeGeometry g = SnakeGeometryOf(s.scenario().robot, ShownState(ui.timeline, s));
  if (ui.fit_requested) {
    Eigen::Vector2d blo = g.lo, bhi = g.hi;
    for (const Eigen::Vector3d& w : s.preview(std::min(ui.view_options.ahead_seconds, 5.), 20)) {
      blo = blo.cwiseMin(w.head<2>());
      bhi = bhi.cwiseMax(w.head<2>());
    }
    // At least a square of the robot's length, so that it fits whatever shape it takes next.
    const double L = s.scenario().robot.total_length();
    const Eigen::Vector2d c = 0.5 * (blo + bhi);
    const Eigen::Vector2d half = (0.5 * (bhi - blo)).cwiseMax(Eigen::Vector2d(0.5 * L, 0.5 * L));
    ui.view.fit(c - half, c + half, lo, hi, 30. * ui.content_scale);
    // The first frame has no panel rectangles yet: fit again once they are known.
    const bool panels_known =
        (!ui.show_controls || ui.controls_rect.w > 0) && (!ui.show_plots || ui.plots_rect.h > 0);
    ui.fit_requested = !panels_known;
  }
  // Not while a link is dragged: the cursor's world point (the spring's target) must stay where the user
  // put it, not run ahead with a view that re-centres on the robot it pulls.
  if (ui.view_options.follow_head && ui.drag != DragKind::kPan && ui.drag != DragKind::kLink) {
    // Keep the robot's centre of mass (the mean of the link centres) in the middle of the free area.
    Eigen::Vector2d com = Eigen::Vector2d::Zero();
    for (const LinkSegment& l : g.links) com += 0.5 * (l.tail + l.head);
    ui.view.center_in(com / std::max<std::size_t>(1, g.links.size()), lo, hi);
  }
}

}  // namespace snakesim::ui
