#include "ui/viewport.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "session/commands.h"
#include "session/timeline.h"
#include "sim/failures.h"
#include "ui/draw_util.h"
#include "ui/view_update.h"

namespace snakesim::ui {

namespace {

constexpr double kClickSlop = 5.;  // pixels a press may move and still count as a click

bool NearTarget(const UiState& ui, const Session& s, ImVec2 mouse) {
  const OperatorReference* r = s.operator_reference();
  if (!r || !r->target_mode()) return false;
  return (ui.view.to_screen(r->target()) - FromIm(mouse)).norm() < 12. * ui.content_scale;
}

void JointTooltip(const UiState& ui, const Session& s, int j) {
  const State& x = ShownState(ui.timeline, s);
  const TraceRow& row = ShownRow(ui.timeline, s);
  const double phi = x.q(3 + j);
  const double tau = row.tau.size() > j ? row.tau(j) : 0.;
  const bool failed = ShownJointFailed(ui.timeline, s, j);
  ImGui::BeginTooltip();
  // The mode beside FAILED and in the hint, except the paper's free joint (its tooltip as before modes).
  const std::optional<FailureMode> mode = ShownJointFault(ui.timeline, s, j);
  const bool named = failed && mode && *mode != FailureMode::kFree;
  if (named)
    ImGui::Text("Joint %d  (FAILED, %s)", j + 1, LabelOf(*mode));
  else
    ImGui::Text("Joint %d  (%s)", j + 1, failed ? "FAILED" : "active");
  ImGui::Separator();
  ImGui::Text("φ = %+.1f°  (%+.3f rad)", phi * 180. / M_PI, phi);
  ImGui::Text("τ = %+.4f N m", tau);
  if (failed || ui.fail_as.mode == FailureMode::kFree)
    ImGui::TextDisabled("click to %s", failed ? "repair" : "fail");
  else
    ImGui::TextDisabled("click to fail as %s", LabelOf(ui.fail_as.mode));
  ImGui::EndTooltip();
}

void HandleInput(UiState& ui, const Session& s, RequestQueue& q, bool hovered) {
  ImGuiIO& io = ImGui::GetIO();
  const ImVec2 mouse = io.MousePos;
  const Eigen::Vector2d m = FromIm(mouse);
  const SnakeGeometry g = SnakeGeometryOf(s.scenario().robot, ShownState(ui.timeline, s));
  const bool mouse_valid = ImGui::IsMousePosValid(&mouse);
  ui.hovered_joint = hovered && mouse_valid && ui.drag == DragKind::kNone
                         ? JointUnderPoint(ui.view, g.joints, m, JointPickRadius(ui.view, ui.content_scale))
                         : (ui.drag == DragKind::kJoint ? ui.drag_joint : -1);
  if (hovered && io.MouseWheel != 0.f) {
    const Eigen::Vector2d about = ui.view_options.follow_head ? ui.view.origin + 0.5 * ui.view.size : m;
    ui.view.zoom_about(about, std::pow(1.2, io.MouseWheel));
  }
  // The obstacle tool (the world tools, ui/panels_world.cpp): on the live run only.
  const bool tool = ui.obstacle_tool != ObstacleTool::kNone && ui.timeline.live();
  const std::vector<Obstacle>& obstacles = s.scenario().plant.world.obstacles;
  if (ui.selected_obstacle >= static_cast<int>(obstacles.size())) ui.selected_obstacle = -1;
  const Eigen::Vector2d mw = ui.view.to_world(m);
  const double slack = 4. * ui.content_scale / ui.view.pixels_per_meter;
  if (hovered && ui.drag == DragKind::kNone) {
    if (ImGui::IsMouseClicked(0)) {
      ui.drag_distance = 0.;
      // Ctrl + left-drag on a link pulls it with a spring (session/commands.h GrabLinkAt), live runs only;
      // a Ctrl+click that misses a link does nothing (no pan, follow stays as it was).
      if (io.KeyCtrl) {
        if (ui.timeline.live() && GrabLinkAt(ui.view, s, m, JointPickRadius(ui.view, ui.content_scale), q))
          ui.drag = DragKind::kLink;
        return;
      }
      if (tool) {  // press on an obstacle: select and move it; on the ground: draw a new one
        const int k = ObstacleUnderPoint(obstacles, mw, slack, s.sim().time());
        ui.selected_obstacle = k;
        ui.drag = k >= 0 ? DragKind::kMoveObstacle : DragKind::kNewObstacle;
        ui.obstacle_anchor = k >= 0 ? Eigen::Vector2d(obstacles[k].x, obstacles[k].y) - mw : mw;
        ui.obstacle_cursor = mw;
        return;
      }
      if (ui.hovered_joint >= 0) {
        ui.drag = DragKind::kJoint;
        ui.drag_joint = ui.hovered_joint;
      } else {
        ui.drag = NearTarget(ui, s, mouse) ? DragKind::kTarget : DragKind::kPan;
      }
    } else if (ImGui::IsMouseClicked(1) && tool && ObstacleUnderPoint(obstacles, mw, slack, s.sim().time()) >= 0) {
      q.post(RemoveObstacle{ObstacleUnderPoint(obstacles, mw, slack, s.sim().time())});  // right-click deletes
      ui.selected_obstacle = -1;
    } else if (ImGui::IsMouseClicked(1)) {
      ui.drag = DragKind::kTarget;
      TargetAt(ui.view, m, q);
    } else if (ImGui::IsMouseClicked(2)) {
      ui.drag = DragKind::kPan;
    }
  }
  if (ui.drag == DragKind::kNone) return;
  const Eigen::Vector2d d = FromIm(io.MouseDelta);
  if (ImGui::IsMousePosValid(&mouse)) ui.drag_distance += d.norm();
  if (ui.drag == DragKind::kJoint && ui.drag_distance > kClickSlop) ui.drag = DragKind::kPan;
  if (ui.drag == DragKind::kPan && ui.drag_distance > 0.) {
    ui.view.pan_pixels(d);
    if (ui.drag_distance > kClickSlop) ui.view_options.follow_head = false;
  }
  if (ui.drag == DragKind::kTarget && d.squaredNorm() > 0.) TargetAt(ui.view, m, q);
  if (ui.drag == DragKind::kLink && mouse_valid) DragTo(ui.view, s, m, q);
  if (ui.drag == DragKind::kNewObstacle && mouse_valid) ui.obstacle_cursor = mw;
  if (ui.drag == DragKind::kMoveObstacle && mouse_valid && d.squaredNorm() > 0. && ui.selected_obstacle >= 0)
    q.post(MoveObstacle{ui.selected_obstacle, mw + ui.obstacle_anchor});
  if (!ImGui::IsMouseDown(0) && !ImGui::IsMouseDown(1) && !ImGui::IsMouseDown(2)) {
    if (ui.drag == DragKind::kJoint) q.post(ToggleJoint{ui.drag_joint, ui.fail_as});
    if (ui.drag == DragKind::kLink) ReleaseDragAt(q);
    if (ui.drag == DragKind::kNewObstacle) {
      const Obstacle o = ObstacleFromDrag(
          ui.obstacle_tool == ObstacleTool::kBox ? Obstacle::Type::kBox : Obstacle::Type::kCircle,
          ui.obstacle_anchor, ui.obstacle_cursor);
      // A click without a drag (under 1 cm) makes nothing: it only deselects.
      if (o.type == Obstacle::Type::kCircle ? o.r >= 0.01 : std::min(o.w, o.h) >= 0.01) {
        q.post(AddObstacle{o});
        ui.selected_obstacle = static_cast<int>(obstacles.size());
      }
    }
    ui.drag = DragKind::kNone;
    ui.drag_joint = -1;
  }
}

}  // namespace

void DrawViewport(UiState& ui, const Session& s, RequestQueue& q) {
  ImGuiIO& io = ImGui::GetIO();
  ui.view.origin = Eigen::Vector2d::Zero();
  ui.view.size = Eigen::Vector2d(io.DisplaySize.x, io.DisplaySize.y);
  UpdateView(ui, s);
  ImGui::SetNextWindowPos(ImVec2(0, 0));
  ImGui::SetNextWindowSize(io.DisplaySize);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowBorderSize, 0.f);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowRounding, 0.f);
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                                 ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus |
                                 ImGuiWindowFlags_NoNav | ImGuiWindowFlags_NoBackground |
                                 ImGuiWindowFlags_NoScrollWithMouse;
  ImGui::Begin("##viewport", nullptr, flags);
  ImGui::PopStyleVar(3);
  ImGui::SetCursorScreenPos(ImVec2(0, 0));
  ImGui::InvisibleButton("##scene", io.DisplaySize,
                         ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight |
                             ImGuiButtonFlags_MouseButtonMiddle);
  const bool hovered = ImGui::IsItemHovered();
  HandleInput(ui, s, q, hovered);
  DrawScene(ImGui::GetWindowDrawList(), ui, s, false);
  if (ui.hovered_joint >= 0 && ui.drag != DragKind::kPan)
    JointTooltip(ui, s, ui.hovered_joint);
  else if (hovered && ui.drag == DragKind::kNone && ui.obstacle_tool != ObstacleTool::kNone &&
           ObstacleUnderPoint(s.scenario().plant.world.obstacles, ui.view.to_world(FromIm(io.MousePos)),
                              4. * ui.content_scale / ui.view.pixels_per_meter, s.sim().time()) >= 0)
    ImGui::SetTooltip("obstacle: drag to move, right-click or Del to delete");
  else if (hovered && ui.drag == DragKind::kNone && NearTarget(ui, s, io.MousePos))
    ImGui::SetTooltip("target: drag to move");
  ImGui::End();
}

}  // namespace snakesim::ui
