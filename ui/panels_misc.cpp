// View options, export, and the help overlay.
#include <imgui.h>
#include <imgui_stdlib.h>

#include "session/keys.h"
#include "ui/panels.h"

namespace snakesim::ui {

void ViewSection(UiState& ui, const Session& s) {
  ViewOptions& o = ui.view_options;
  ImGui::Checkbox("follow the robot (F)", &o.follow_head);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("keeps the robot's centre of mass in the middle of the view");
  ImGui::SameLine();
  if (ImGui::Button("fit (C)")) ui.fit_requested = true;
  ImGui::Checkbox("grid", &o.show_grid);
  ImGui::SameLine();
  ImGui::Checkbox("trail", &o.show_trail);
  ImGui::SameLine();
  ImGui::Checkbox("reference", &o.show_reference);
  const bool truth = s.scenario().estimator == EstimatorKind::kTruth;
  ImGui::BeginDisabled(truth);
  ImGui::Checkbox(truth ? "estimate ghost (estimator is the truth)" : "estimate ghost", &o.show_ghost);
  ImGui::EndDisabled();
  ImGui::Checkbox("friction forces", &o.show_friction);
  if (o.show_friction) {
    ImGui::SameLine();
    ImGui::SetNextItemWidth(-1);
    const double lo = 0.002, hi = 2.;
    ImGui::SliderScalar("##fs", ImGuiDataType_Double, &o.friction_scale, &lo, &hi, "%.3f m/N",
                        ImGuiSliderFlags_Logarithmic);
  }
  const double t0 = 1., t1 = 600.;
  ImGui::SliderScalar("trail [s]", ImGuiDataType_Double, &o.trail_seconds, &t0, &t1, "%.0f",
                      ImGuiSliderFlags_Logarithmic);
  ImGui::SliderScalar("ahead [s]", ImGuiDataType_Double, &o.ahead_seconds, &t0, &t1, "%.0f",
                      ImGuiSliderFlags_Logarithmic);
  ImGui::TextDisabled("zoom %.0f px/m", ui.view.pixels_per_meter);
}

void ExportSection(UiState& ui, const Session& s, RequestQueue& q) {
  ImGui::TextWrapped(
      "The session so far (%ld control steps, %.2f s) as trace.csv and metrics.json, the formats of "
      "snakesim run.",
      s.rows(), s.sim().time());
  ImGui::SetNextItemWidth(-ImGui::GetFontSize() * 6.f);
  ImGui::InputText("##dir", &ui.export_dir);
  ImGui::SameLine();
  if (ImGui::Button("export")) q.post(ExportSession{ui.export_dir});
  RememberWidget(ui, "export.export");
  ImGui::SetNextItemWidth(-ImGui::GetFontSize() * 6.f);
  ImGui::InputText("##shots", &ui.screenshot_dir);
  ImGui::SameLine();
  if (ImGui::Button("screenshot")) ui.screenshot_requested = true;
  ImGui::TextDisabled("Ctrl+E exports, F12 saves a screenshot");
  if (ImGui::TreeNode("log")) {
    for (auto it = ui.messages.rbegin(); it != ui.messages.rend(); ++it)
      ImGui::TextWrapped("%s", it->text.c_str());
    ImGui::TreePop();
  }
}

void DrawHelp(UiState& ui) {
  if (!ui.show_help) return;
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(0.5f * io.DisplaySize.x, 0.5f * io.DisplaySize.y), ImGuiCond_Always,
                          ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowBgAlpha(0.94f);
  ImGui::Begin(
      "Help", &ui.show_help,
      ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings);
  ImGui::Text("snakesim: keys and mouse");
  ImGui::Separator();
  if (ImGui::BeginTable("bindings", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit)) {
    for (const key::Binding& b : key::kBindings) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextColored(ImVec4(1.f, 0.8f, 0.4f, 1.f), "%s", b.keys);
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(b.action);
    }
    ImGui::EndTable();
  }
  ImGui::Separator();
  if (ui.config_dir.empty())
    ImGui::TextDisabled("Panels move and resize (the layout is not saved: no user config directory).");
  else
    ImGui::TextDisabled("Panels move and resize; the layout and window size are saved in %s.",
                        ui.config_dir.c_str());
  ImGui::End();
}

}  // namespace snakesim::ui
