// The world part of the control panel's "Scenario, plant, friction" section (its end; "World" below): the
// obstacle tool (add a circle or a box by click-dragging in the
// viewport, move and delete obstacles: ui/viewport.cpp), the obstacle list, the joint stops (live) and a
// reminder of Ctrl + drag. Everything goes through requests (session/requests.h AddObstacle …).
#include <imgui.h>

#include <cmath>

#include "ui/panels.h"

namespace snakesim::ui {

void WorldSection(UiState& ui, const Session& s, RequestQueue& q) {
  const bool box2d = s.scenario().plant.type == PlantType::kBox2d;
  if (!box2d)
    ImGui::TextWrapped(
        "The analytic model has no contacts and no external forces: obstacles, joint stops and "
        "dragging need the Box2D plant (Scenario, plant, friction).");
  int tool = static_cast<int>(ui.obstacle_tool);
  ImGui::TextDisabled("world (live: applies now, kept by a reset)");
  ImGui::TextUnformatted("obstacle tool");
  bool picked = ImGui::RadioButton("off", &tool, 0);
  ImGui::SameLine();
  picked |= ImGui::RadioButton("circle", &tool, 1);
  RememberWidget(ui, "world.circle");
  ImGui::SameLine();
  picked |= ImGui::RadioButton("box", &tool, 2);
  RememberWidget(ui, "world.box");
  if (picked) {
    if (tool != 0 && !box2d) {
      ui.log("the obstacle tool needs the Box2D plant (the model plant has no contacts)", true);
      tool = 0;
    }
    ui.obstacle_tool = static_cast<ObstacleTool>(tool);
    if (tool == 0) ui.selected_obstacle = -1;
  }
  if (ui.obstacle_tool != ObstacleTool::kNone)
    ImGui::TextWrapped(
        "Left-drag on the ground: a %s. Drag an obstacle to move it; right-click it, or select "
        "it and press Del, to delete it.",
        ui.obstacle_tool == ObstacleTool::kCircle ? "circle (centre, then radius)"
                                                  : "box (corner to corner)");
  const std::vector<Obstacle>& obstacles = s.scenario().plant.world.obstacles;
  if (obstacles.empty()) ImGui::TextDisabled("no obstacles");
  for (int k = 0; k < static_cast<int>(obstacles.size()); ++k) {
    const Obstacle& o = obstacles[k];
    if (!ObstacleActive(o, s.sim().time())) continue;  // deleted earlier (or not there yet)
    char label[96];
    if (o.type == Obstacle::Type::kCircle)
      std::snprintf(label, sizeof label, "%d  circle (%.2f, %.2f) r %.2f m##obstacle%d", k + 1, o.x, o.y, o.r,
                    k);
    else
      std::snprintf(label, sizeof label, "%d  box (%.2f, %.2f) %.2f × %.2f m##obstacle%d", k + 1, o.x, o.y,
                    o.w, o.h, k);
    ImGui::PushID(k);
    if (ImGui::SmallButton("x")) {
      q.post(RemoveObstacle{k});
      if (ui.selected_obstacle == k) ui.selected_obstacle = -1;
    }
    ImGui::SameLine();
    if (ImGui::Selectable(label, ui.selected_obstacle == k)) ui.selected_obstacle = k;
    ImGui::PopID();
  }
  if (!obstacles.empty() && ImGui::SmallButton("delete all")) {
    for (int k = static_cast<int>(obstacles.size()); k-- > 0;) q.post(RemoveObstacle{k});
    ui.selected_obstacle = -1;
  }
  // Joint stops, live (session/requests.h SetJointLimits).
  ImGui::BeginDisabled(!box2d);
  bool stops = s.scenario().plant.box2d.joint_limits;
  double deg = s.scenario().plant.box2d.joint_limit * 180. / M_PI;
  const double lo = 1., hi = 180.;
  bool changed = ImGui::Checkbox("joint stops (live)", &stops);
  changed |= ImGui::DragScalar("|φ| limit [°]", ImGuiDataType_Double, &deg, 0.5f, &lo, &hi, "%.1f",
                               ImGuiSliderFlags_AlwaysClamp);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "plant.box2d.joint_limits / joint_limit: Box2D's revolute limits, applied at once "
        "and kept by a reset");
  if (changed) q.post(SetJointLimits{stops, deg * M_PI / 180.});
  ImGui::EndDisabled();
  ImGui::TextDisabled("Ctrl + left-drag a link: pull it with a spring");
}

}  // namespace snakesim::ui
