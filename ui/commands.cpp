#include "ui/commands.h"

#include <algorithm>
#include <cmath>

namespace snakesim::ui {

std::vector<Eigen::Vector2d> JointScreenPositions(const ViewTransform& view, const Session& s) {
  const SnakeGeometry g = SnakeGeometryOf(s.scenario().robot, s.sim().true_state());
  std::vector<Eigen::Vector2d> out;
  for (const auto& j : g.joints) out.push_back(view.to_screen(j));
  return out;
}

int JointUnderPoint(const ViewTransform& view, const std::vector<Eigen::Vector2d>& joints_world,
                    const Eigen::Vector2d& screen, double radius_px) {
  int best = -1;
  double best_d = radius_px;
  for (std::size_t i = 0; i < joints_world.size(); ++i) {
    const double d = (view.to_screen(joints_world[i]) - screen).norm();
    if (d <= best_d) {
      best_d = d;
      best = static_cast<int>(i);
    }
  }
  return best;
}

double JointPickRadius(const ViewTransform& view, double content_scale) {
  // Half the distance between neighbouring joints (2l apart) at most, so the nearest one always wins.
  return std::max(6. * content_scale, std::min(14. * content_scale, view.to_pixels(0.06)));
}

bool ClickAt(const ViewTransform& view, const Session& s, const Eigen::Vector2d& screen, double content_scale,
             RequestQueue& q) {
  const SnakeGeometry g = SnakeGeometryOf(s.scenario().robot, s.sim().true_state());
  const int j = JointUnderPoint(view, g.joints, screen, JointPickRadius(view, content_scale));
  if (j < 0) return false;
  q.post(ToggleJoint{j});
  return true;
}

void TargetAt(const ViewTransform& view, const Eigen::Vector2d& screen, RequestQueue& q) {
  q.post(SetTarget{view.to_world(screen)});
}

void SteerFrame(const SteerKeys& keys, const GamepadInput& pad, double dt, const SteeringLimits& limits,
                SteeringState& state, const Session& s, RequestQueue& q) {
  OperatorCommand pad_cmd;
  const bool pad_active = CommandFromGamepad(pad, limits, &pad_cmd);
  const OperatorReference* r = s.operator_reference();
  if (!keys.any() && !pad_active) {
    // A released turn key: the turn rate decays to zero (unless a target steers).
    if (state.turn_decaying && r && !r->target_mode()) {
      const OperatorCommand c = SteerFromKeys({}, s.operator_command(), dt, limits);
      q.post(SetOperatorCommand{c});
      state.turn_decaying = c.turn_rate != 0.;
    } else {
      state.turn_decaying = false;
    }
    return;
  }
  OperatorCommand start = s.operator_command();
  if (!r) {
    // Taking over from a scripted reference: carry on at its speed, straight ahead.
    const Eigen::Vector3d& wd = s.sim().last_row().ref.wd;
    start.speed = std::clamp(wd.head<2>().norm(), 0., limits.max_speed);
    start.turn_rate = 0.;
  } else if (r->target_mode()) {
    start = r->command();
  }
  OperatorCommand cmd = pad_active ? pad_cmd : SteerFromKeys(keys, start, dt, limits);
  const bool turning = keys.left || keys.right;
  if (!pad_active && !turning && !state.turn_decaying && !keys.stop)
    cmd.turn_rate = start.turn_rate;  // W/S only
  state.turn_decaying = !pad_active && (turning || state.turn_decaying) && cmd.turn_rate != 0.;
  if (!r)
    q.post(UseOperator{cmd});
  else
    q.post(SetOperatorCommand{cmd});
}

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
  const SnakeGeometry g = SnakeGeometryOf(s.scenario().robot, s.sim().true_state());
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
  if (ui.view_options.follow_head && ui.drag != DragKind::kPan) {
    // Keep the robot's centre of mass (the mean of the link centres) in the middle of the free area.
    Eigen::Vector2d com = Eigen::Vector2d::Zero();
    for (const LinkSegment& l : g.links) com += 0.5 * (l.tail + l.head);
    ui.view.center_in(com / std::max<std::size_t>(1, g.links.size()), lo, hi);
  }
}

}  // namespace snakesim::ui
