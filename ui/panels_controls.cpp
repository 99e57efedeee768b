// The control panel: its window, the steering and the joints sections.
#include <imgui.h>
#include <imgui_internal.h>  // GImGui->CurrentItemFlags: RememberWidget

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "sim/angles.h"
#include "ui/panels.h"

namespace snakesim::ui {

namespace {
// A section header; UiState::open_sections (the renderer's --open) opens exactly the listed ones.
bool Section(const UiState& ui, const char* label, const char* key, bool default_open) {
  if (!ui.open_sections.empty())
    ImGui::SetNextItemOpen(
        std::find(ui.open_sections.begin(), ui.open_sections.end(), key) != ui.open_sections.end(),
        ImGuiCond_Always);
  return ImGui::CollapsingHeader(label, default_open ? ImGuiTreeNodeFlags_DefaultOpen : 0);
}
}  // namespace

ScreenRect BeginPanel(const char* name, bool* open, Panel which, PanelPlacement* place, const UiState& ui,
                      int flags) {
  const ImVec2 d = ImGui::GetIO().DisplaySize;
  const ScreenRect def = which == Panel::kControls ? DefaultControlsRect(d.x, d.y, ui.content_scale)
                                                   : DefaultPlotsRect(d.x, d.y, ui.content_scale);
  const std::optional<ScreenRect> r =
      PlacePanel(*place, which, d.x, d.y, ui.content_scale, ui.layout.reset_requested);
  const ScreenRect& to = r ? *r : def;
  const ImGuiCond cond = r ? ImGuiCond_Always : ImGuiCond_FirstUseEver;
  ImGui::SetNextWindowPos(ImVec2(to.x, to.y), cond);
  ImGui::SetNextWindowSize(ImVec2(to.w, to.h), cond);
  if (r) ImGui::SetNextWindowCollapsed(false, ImGuiCond_Always);
  ImGui::Begin(name, open, flags);
  const ImVec2 p = ImGui::GetWindowPos(), sz = ImGui::GetWindowSize();
  const ScreenRect now{p.x, p.y, sz.x, sz.y};
  NotePanel(place, now, d.x, d.y);
  return now;
}

void DisabledTextWrapped(const std::string& text) {
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  ImGui::TextWrapped("%s", text.c_str());
  ImGui::PopStyleColor();
}

void RememberWidget(UiState& ui, const char* name) {
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  ui.widgets[name] = {a.x, a.y, b.x - a.x, b.y - a.y};
  // Disabled (BeginDisabled): scripts and tests can tell (ImGui 1.86 has no public query).
  if (GImGui->CurrentItemFlags & ImGuiItemFlags_Disabled)
    ui.disabled_widgets.insert(name);
  else
    ui.disabled_widgets.erase(name);
}

void DrawControls(UiState& ui, const Session& s, RequestQueue& q) {
  if (!ui.show_controls) {
    ui.controls_rect = {};
    return;
  }
  ui.controls_rect = BeginPanel("Controls", &ui.show_controls, Panel::kControls, &ui.layout.controls, ui, 0);
  ImGui::TextWrapped("%s", s.scenario().name.c_str());
  if (!s.scenario().description.empty() && ImGui::IsItemHovered())
    ImGui::SetTooltip("%s", s.scenario().description.c_str());
  // Wrapped: at 800×500 the line is wider than the panel.
  DisabledTextWrapped(std::string(ToString(s.scenario().plant.type)) + " plant, " + s.controller_name() +
                      " controller, " + s.estimator_name() + " estimator");
  ImGui::Spacing();
  ImGui::PushItemWidth(-ImGui::GetFontSize() * 9.f);  // room for the labels on the right
  if (Section(ui, "Steering", "steering", true)) SteeringSection(ui, s, q);
  if (Section(ui, "Joints", "joints", true)) JointsSection(ui, s, q);
  if (s.scenario().diagnosis.detector != DetectorKind::kOracle && Section(ui, "Diagnosis", "diagnosis", true))
    DiagnosisSection(ui, s);
  if (Section(ui, "Gains", "gains", false)) GainsSection(ui, s, q);
  if (Section(ui, "Scenario, plant, friction", "scenario", false)) ScenarioSection(ui, s, q);
  if (Section(ui, "View", "view", false)) ViewSection(ui, s);
  if (Section(ui, "Export", "export", false)) ExportSection(ui, s, q);
  ui.open_sections.clear();
  ImGui::PopItemWidth();
  ImGui::End();
}

void SteeringSection(UiState& ui, const Session& s, RequestQueue& q) {
  // The reference and the error of the instant shown (a scrubbed timeline, a replay), not of the live run.
  const RefSample& ref = ShownRow(ui.timeline, s).ref;
  const Eigen::VectorXd& q_shown = ShownState(ui.timeline, s).q;
  auto shown_values = [&]() {
    // θ^r wrapped to (−π, π], with its whole turns (it winds without bound in a long run).
    const int turns = static_cast<int>(std::lround((ref.w(2) - WrapAngle(ref.w(2))) / (2. * M_PI)));
    if (turns == 0)
      ImGui::Text("w^r = (%.3f, %.3f, %+.2f rad)", ref.w(0), ref.w(1), ref.w(2));
    else
      ImGui::TextWrapped("w^r = (%.3f, %.3f, %+.2f rad %+d turn%s)", ref.w(0), ref.w(1), WrapAngle(ref.w(2)),
                         turns, std::abs(turns) == 1 ? "" : "s");
    ImGui::Text("error %.3f m, %+.3f rad", std::hypot(ref.w(0) - q_shown(0), ref.w(1) - q_shown(1)),
                WrapAngle(ref.w(2) - q_shown(2)));
  };
  // A replay has nothing to steer: the controls stay in place (the panel keeps its layout), disabled.
  ImGui::BeginDisabled(ui.timeline.replay);
  const bool op = s.reference_mode() == ReferenceMode::kOperator;
  if (ImGui::RadioButton("operator", op) && !op) q.post(UseOperator{s.operator_command()});
  ImGui::SameLine();
  if (ImGui::RadioButton("scripted", !op) && op) q.post(UseScripted{s.scripted_source()});
  ImGui::SameLine();
  ImGui::TextDisabled("(O)");
  const auto& src = s.sources();
  ImGui::SetNextItemWidth(-1);
  if (ImGui::BeginCombo("##source", src[s.scripted_source()].label.c_str())) {
    for (int i = 0; i < static_cast<int>(src.size()); ++i)
      if (ImGui::Selectable(src[i].label.c_str(), !op && i == s.scripted_source())) q.post(UseScripted{i});
    ImGui::EndCombo();
  }
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("a scripted reference, restarted at the head's pose when chosen");
  if (op) {
    const OperatorReference* r = s.operator_reference();
    OperatorCommand c = r && r->target_mode() ? r->command() : s.operator_command();
    const double zero = 0., umax = ui.steering.max_speed, wmax = ui.steering.max_turn, wmin = -wmax;
    bool changed = ImGui::SliderScalar("speed u", ImGuiDataType_Double, &c.speed, &zero, &umax, "%.3f m/s");
    changed |= ImGui::SliderScalar("turn ω", ImGuiDataType_Double, &c.turn_rate, &wmin, &wmax, "%+.3f rad/s");
    if (changed) q.post(SetOperatorCommand{c});
    if (r && r->target_mode()) {
      ImGui::Text("steering to (%.2f, %.2f) m", r->target().x(), r->target().y());
      ImGui::SameLine();
      if (ImGui::SmallButton("clear (T)")) q.post(ClearTarget{});
    } else {
      DisabledTextWrapped(ui.timeline.replay ? "replay: the recorded reference"
                                             : "W/S speed, A/D turn, X stop; right-click: target");
    }
  } else {
    DisabledTextWrapped(ui.timeline.replay ? "replay: the recorded reference"
                                           : "steering keys or a right-click take over");
  }
  ImGui::EndDisabled();
  shown_values();
}

// "fail as": the mode (and its parameters) a click on a joint, a number key or the table's checkbox fails
// it with (sim/failures.h; the same names as the scenario file and the scripts' `fail K MODE`). On the line
// of "repair all", as small as its button (no vertical frame padding), so the panel keeps its layout.
void FailAsChooser(UiState& ui) {
  FailureSpec& f = ui.fail_as;
  ImGui::PushStyleVar(ImGuiStyleVar_FramePadding, ImVec2(ImGui::GetStyle().FramePadding.x, 0.f));
  ImGui::SameLine();
  ImGui::TextUnformatted("  fail as");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 9.f);
  if (ImGui::BeginCombo("##fail_as", LabelOf(f.mode))) {
    for (const EnumName<FailureMode>& m : FailureModes()) {
      if (ImGui::Selectable(LabelOf(m.value), m.value == f.mode)) f.mode = m.value;
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", m.description);
    }
    ImGui::EndCombo();
  }
  RememberWidget(ui, "joints.fail_as");
  if (f.mode == FailureMode::kLocked) {
    ImGui::SameLine();
    ImGui::Checkbox("release##fa", &f.release);
  }
  // The mode's numbers on a line of their own below (the panel is too narrow for them beside the
  // choice): "name [value] unit", the same names as the scripts' KEY=V.
  const float w = ImGui::GetFontSize() * 4.5f;
  bool first = true;
  auto field = [&](const char* name, const char* unit, double& v, double lo, double hi) {
    if (!first) ImGui::SameLine();
    first = false;
    ImGui::TextDisabled("%s", name);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(w);
    ImGui::PushID(name);
    if (ImGui::InputDouble(unit, &v, 0., 0., "%.2f")) v = std::clamp(v, lo, hi);
    ImGui::PopID();
  };
  const double inf = std::numeric_limits<double>::infinity();
  switch (f.mode) {
    case FailureMode::kLocked:
      if (f.release) field("  after", "s", f.release_after, 1e-3, 1e6);
      break;
    case FailureMode::kWeak:
      field("  torque scale", "##v", f.torque_scale, 0., 1.);
      field(" limit", "N m", f.torque_limit, 0., inf);
      break;
    case FailureMode::kIntermittent:
      field("  free", "s", f.on, 1e-3, 1e6);
      field("  working", "s", f.off, 1e-3, 1e6);
      break;
    case FailureMode::kSensorBias:
      field("  bias", "rad", f.bias, -M_PI, M_PI);
      break;
    case FailureMode::kFree:
    case FailureMode::kSensorFrozen:
      break;
  }
  ImGui::PopStyleVar();
}

void JointsSection(UiState& ui, const Session& s, RequestQueue& q) {
  const int joints = s.scenario().robot.n - 1;
  const State& x = ShownState(ui.timeline, s);  // a past instant while the timeline is scrubbed
  const Eigen::VectorXd& tau = ShownRow(ui.timeline, s).tau;
  const ImGuiTableFlags flags = ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV |
                                ImGuiTableFlags_SizingStretchProp | ImGuiTableFlags_ScrollY;
  const float rows_h =
      ImGui::GetFrameHeightWithSpacing() * (static_cast<float>(std::min(joints, 12)) + 0.6f) +
      ImGui::GetTextLineHeightWithSpacing();
  if (ImGui::BeginTable("joints", 4, flags, ImVec2(0, rows_h))) {
    ImGui::TableSetupScrollFreeze(0, 1);
    ImGui::TableSetupColumn("joint");
    ImGui::TableSetupColumn("failed");
    ImGui::TableSetupColumn("φ [°]");
    ImGui::TableSetupColumn("τ [N m]");
    ImGui::TableHeadersRow();
    for (int j = 0; j < joints; ++j) {
      ImGui::TableNextRow();
      ImGui::PushID(j);
      const bool failed = ShownJointFailed(ui.timeline, s, j);
      if (j == ui.hovered_joint) ImGui::TableSetBgColor(ImGuiTableBgTarget_RowBg1, IM_COL32(90, 90, 40, 160));
      ImGui::TableNextColumn();
      ImGui::Text("%d", j + 1);
      ImGui::TableNextColumn();
      bool f = failed;
      ImGui::BeginDisabled(ui.timeline.replay);  // a replay has no run to fail a joint of
      if (ImGui::Checkbox("##failed", &f)) q.post(SetJointFailed{j, f, ui.fail_as});
      ImGui::EndDisabled();
      if (const std::optional<FailureMode> m = ShownJointFault(ui.timeline, s, j);
          m && *m != FailureMode::kFree) {
        ImGui::SameLine();
        ImGui::TextDisabled("%s", LabelOf(*m));
      }
      ImGui::TableNextColumn();
      // φ wrapped to (−180°, 180°], with the whole turns it has wound through (sim/angles.h).
      char phi[48];
      const int turns = Winding(x.q(3 + j));
      if (turns != 0)
        std::snprintf(phi, sizeof phi, "%+7.1f %+d turn%s", WrapAngle(x.q(3 + j)) * 180. / M_PI, turns,
                      std::abs(turns) == 1 ? "" : "s");
      else
        std::snprintf(phi, sizeof phi, "%+7.1f", WrapAngle(x.q(3 + j)) * 180. / M_PI);
      if (failed)
        ImGui::TextColored(ImVec4(1.f, 0.35f, 0.35f, 1.f), "%s", phi);
      else
        ImGui::TextUnformatted(phi);
      ImGui::TableNextColumn();
      ImGui::Text("%+8.4f", tau.size() > j ? tau(j) : 0.);
      ImGui::PopID();
    }
    ImGui::EndTable();
  }
  ImGui::BeginDisabled(ui.timeline.replay);  // the failures of a replay are the recorded ones
  if (ImGui::SmallButton("repair all"))
    for (int j = 0; j < joints; ++j) q.post(SetJointFailed{j, false});
  RememberWidget(ui, "joints.repair_all");
  FailAsChooser(ui);
  ImGui::Separator();
  ImGui::TextDisabled("schedule");
  ui.schedule_joint = std::clamp(ui.schedule_joint, 0, std::max(0, joints - 1));
  int shown = ui.schedule_joint + 1;
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 5.f);
  if (ImGui::InputInt("##joint", &shown)) ui.schedule_joint = std::clamp(shown - 1, 0, joints - 1);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 6.f);
  ImGui::InputDouble("s##at", &ui.schedule_at, 1., 10., "%.2f");
  ImGui::SameLine();
  ImGui::Checkbox("fail", &ui.schedule_fail);
  ImGui::SameLine();
  if (ImGui::Button("add"))
    q.post(ScheduleFailure{ui.schedule_joint, std::max(0., ui.schedule_at), ui.schedule_fail, ui.fail_as});
  RememberWidget(ui, "joints.schedule_add");
  const auto& sch = s.schedule();
  for (int i = 0; i < static_cast<int>(sch.size()); ++i) {
    ImGui::PushID(1000 + i);
    ImGui::BulletText("%s joint %d%s at %.2f s%s", sch[i].fail ? "fail" : "repair", sch[i].joint + 1,
                      sch[i].fail && sch[i].spec.mode != FailureMode::kFree
                          ? (std::string(" as ") + LabelOf(sch[i].spec.mode)).c_str()
                          : "",
                      sch[i].at, sch[i].done ? "  (done)" : "");
    ImGui::SameLine();
    if (ImGui::SmallButton("x")) q.post(CancelScheduled{i});
    ImGui::PopID();
  }
  ImGui::EndDisabled();
  if (ui.timeline.replay) ImGui::TextDisabled("replay: the failures as recorded");
  for (const FailureSpec& f : s.scenario().failures)
    ImGui::TextDisabled("scenario: joint %d %s from %.1f s", f.joint + 1,
                        f.mode == FailureMode::kFree ? "failed" : LabelOf(f.mode), f.at);
}

}  // namespace snakesim::ui
