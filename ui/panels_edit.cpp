// Gains (live) and the scenario, plant and friction (applied by rebuilding the run).
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "io/scenario_file.h"
#include "ui/panels.h"

namespace snakesim::ui {

namespace {
bool DragD(const char* label, double* v, float speed, double lo, double hi, const char* fmt = "%.4g") {
  return ImGui::DragScalar(label, ImGuiDataType_Double, v, speed, &lo, &hi, fmt,
                           ImGuiSliderFlags_AlwaysClamp);
}
bool DragD3(const char* label, double* v, float speed, double lo, double hi) {
  return ImGui::DragScalarN(label, ImGuiDataType_Double, v, 3, speed, &lo, &hi, "%.4g",
                            ImGuiSliderFlags_AlwaysClamp);
}
}  // namespace

void GainsSection(UiState& ui, const Session& s, RequestQueue& q) {
  const int n = s.scenario().robot.n;
  ControllerGains g = s.gains();
  if (!s.gains_supported())
    ImGui::TextWrapped("The %s controller has no tunable gains: these act on the cost-descent controller.",
                       s.controller_name().c_str());
  ImGui::BeginDisabled(!s.gains_supported());
  bool ch = false;
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  ImGui::TextWrapped("paper eqs. 9, 15: (x, y, θ) entries; a change acts on the next control step");
  ImGui::PopStyleColor();
  ch |= DragD3("K_w1", g.K_w1.data(), 0.02f, 0., 1e4);
  ch |= DragD3("K_w2", g.K_w2.data(), 1.f, 0., 1e6);
  Eigen::VectorXd k = g.K_phi_for(n);
  ImGui::Text("K_φ");
  for (int j = 0; j < n - 1; ++j) {
    if (j % 5 != 0) ImGui::SameLine();
    ImGui::PushID(j);
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 3.2f);
    if (DragD("##kphi", &k(j), 0.2f, 0., 1e5, "%.3g")) {
      g.K_phi = k;
      ch = true;
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("K_φ for joint %d", j + 1);
    ImGui::PopID();
  }
  ImGui::TextDisabled("serpenoid (eq. 14)");
  ch |= DragD("α [rad]", &g.serpenoid.alpha, 0.005f, 0., 1.5);
  ch |= DragD("v [rad/s]", &g.serpenoid.v, 0.01f, 0., 20.);
  ch |= DragD("T", &g.serpenoid.T, 0.01f, 0., 10.);
  // In whole plant steps: the period is a multiple of the plant step (the torque is held over them).
  const double dt = s.scenario().plant.dt;
  int steps = static_cast<int>(std::lround(s.control_dt() / dt));
  char label[48];
  std::snprintf(label, sizeof label, "%%d × %g s = %.4g s", dt, steps * dt);
  if (ImGui::DragInt("control period", &steps, 0.1f, 1, 1000, label, ImGuiSliderFlags_AlwaysClamp))
    q.post(SetControlPeriod{std::clamp(steps, 1, 1000) * dt});
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "control period in plant steps: the torque is held over them; a change acts from the next control "
        "step (the scenario's: %.4g s)",
        s.scenario().control_dt());
  bool limited = std::isfinite(g.torque_limit);
  if (ImGui::Checkbox("torque limit", &limited)) {
    g.torque_limit = limited ? 2. : std::numeric_limits<double>::infinity();
    ch = true;
  }
  if (limited) {
    ImGui::SameLine();
    ImGui::SetNextItemWidth(-1);
    ch |= DragD("##tl", &g.torque_limit, 0.01f, 1e-3, 100., "|τ_i| ≤ %.3g N m");
  }
  if (ch) q.post(SetGains{g});
  if (ImGui::Button("paper defaults (eq. 15)")) {
    ControllerGains p = ControllerGains::Paper();  // the control period stays
    p.torque_limit = g.torque_limit;
    q.post(SetGains{p});
  }
  RememberWidget(ui, "gains.paper_defaults");
  ImGui::SameLine();
  if (ImGui::Button("scenario's")) {
    q.post(SetGains{s.built_gains()});
    q.post(SetControlPeriod{s.scenario().control_period});
  }
  RememberWidget(ui, "gains.scenario");
  ImGui::EndDisabled();
}

namespace {

// The robot, controller and plant fields of the scenario editor; true when one changed.
bool RobotAndPlantFields(Scenario& e) {
  bool ch = false;
  ImGui::TextDisabled("robot");
  ch |= ImGui::SliderInt("links n", &e.robot.n, 2, 30);
  double len = 2. * e.robot.l;
  if (DragD("link length [m]", &len, 0.001f, 0.01, 1.)) e.robot.l = 0.5 * len, ch = true;
  ch |= DragD("link mass [kg]", &e.robot.m, 0.002f, 1e-3, 10.);
  ch |= DragD("inertia J [kg m²]", &e.robot.J, 1e-5f, 1e-7, 1., "%.3g");
  // The controller (ControllerKind's order; the scenario's gains and serpenoid go with it).
  int controller = static_cast<int>(e.controller);
  if (ImGui::Combo("controller", &controller,
                   "gait\0cost descent (paper)\0LOS path following\0cost descent, failure-aware\0"))
    e.controller = static_cast<ControllerKind>(controller), ch = true;
  ImGui::TextDisabled("plant");
  int plant = e.plant.type == PlantType::kModel ? 1 : 0;
  if (ImGui::Combo("plant", &plant, "box2d\0analytic model (RK4)\0")) {
    e.plant.type = plant == 1 ? PlantType::kModel : PlantType::kBox2d;
    if (plant == 1) e.plant.actuation = Actuation::kTorque;
    ch = true;
  }
  int act = e.plant.actuation == Actuation::kServo ? 1 : 0;
  ImGui::BeginDisabled(e.plant.type != PlantType::kBox2d);
  if (ImGui::Combo("actuation", &act, "torque\0servo (Sec. VI)\0"))
    e.plant.actuation = act == 1 ? Actuation::kServo : Actuation::kTorque, ch = true;
  ImGui::EndDisabled();
  ch |= DragD("plant step dt [s]", &e.plant.dt, 1e-5f, 1e-5, 0.02, "%.5f");
  ch |= DragD("control period [s]", &e.control_period, 1e-4f, 0., 1., "%.4f");
  return ch;
}

// The ground friction and start-shape fields of the scenario editor; true when one changed.
bool FrictionAndShapeFields(UiState& ui, Scenario& e) {
  bool ch = false;
  ImGui::TextDisabled("ground friction (Table I / II)");
  if (ImGui::SmallButton("Table I")) e.plant_friction = FrictionParams{}, ch = true;
  ImGui::SameLine();
  if (ImGui::SmallButton("Table II (Coulomb)")) e.plant_friction = FrictionParams::TableII(), ch = true;
  FrictionParams& f = e.plant_friction;
  ch |= DragD("c_t [N s/m]", &f.c_t, 0.01f, 0., 100.);
  ch |= DragD("c_n [N s/m]", &f.c_n, 0.05f, 0., 1000.);
  ch |= DragD("c_θ [N m s]", &f.c_theta, 1e-4f, 0., 1., "%.4f");
  ch |= DragD("μ_t", &f.mu_t, 0.005f, 0., 2.);
  ch |= DragD("μ_n", &f.mu_n, 0.005f, 0., 2.);
  ch |= ImGui::Checkbox("controller assumes the same friction", &ui.same_controller_friction);
  int shape = static_cast<int>(e.initial.shape);
  if (e.initial.shape != InitialShape::kExplicit &&
      ImGui::Combo("start shape", &shape, "straight\0serpenoid (eq. 14 integrated)\0serpenoid (plain)\0"))
    e.initial.shape = static_cast<InitialShape>(shape), ch = true;
  return ch;
}

}  // namespace

void ScenarioSection(UiState& ui, const Session& s, RequestQueue& q) {
  if (!ui.scenario_edit_valid) {
    ui.scenario_edit = s.scenario();
    ui.scenario_edit_valid = true;
    ui.scenario_dirty = false;
    ui.same_controller_friction = true;
  }
  ImGui::SetNextItemWidth(-1);
  if (ImGui::BeginCombo("##scenario", s.scenario().name.c_str())) {
    for (const std::string& name : ui.scenario_names)
      if (ImGui::Selectable(name.c_str(), name == s.scenario().name)) {
        try {
          q.post(RebuildRun{LoadScenario(ResolveScenarioPath(name))});
          ui.scenario_edit_valid = false;
        } catch (const std::exception& e) {
          ui.log(e.what(), true);
        }
      }
    ImGui::EndCombo();
  }
  Scenario& e = ui.scenario_edit;
  // The world tools (ui/panels_world.cpp) edit these live: the edit keeps the session's (an apply does not
  // undo them).
  e.plant.world.obstacles = s.scenario().plant.world.obstacles;
  e.plant.box2d.joint_limits = s.scenario().plant.box2d.joint_limits;
  e.plant.box2d.joint_limit = s.scenario().plant.box2d.joint_limit;
  bool ch = RobotAndPlantFields(e);
  ch |= FrictionAndShapeFields(ui, e);
  if (ch) ui.scenario_dirty = true;
  if (ui.same_controller_friction) e.controller_friction = e.plant_friction;
  const std::string err = ValidateScenario(e);
  if (!err.empty()) ImGui::TextColored(ImVec4(1.f, 0.4f, 0.4f, 1.f), "%s", err.c_str());
  ImGui::BeginDisabled(!err.empty() || !ui.scenario_dirty);
  if (ImGui::Button("apply (resets the run)")) {
    q.post(RebuildRun{e});
    ui.scenario_edit_valid = false;
  }
  RememberWidget(ui, "scenario.apply");
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (ImGui::Button("revert")) ui.scenario_edit_valid = false;
  // The world, edited live (not by apply): obstacles, joint stops (ui/panels_world.cpp).
  ImGui::Separator();
  WorldSection(ui, s, q);
}

}  // namespace snakesim::ui
