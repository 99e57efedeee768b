// View options, export, and the help overlay.
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cstdio>
#include <vector>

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
  const double st0 = 1e-4, st1 = 10.;
  ImGui::SliderScalar("N step [s]", ImGuiDataType_Double, &ui.step_seconds, &st0, &st1, "%.4f",
                      ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_AlwaysClamp);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "how far N and Step advance a paused run (whole control steps, at least one; "
        "Shift+N: 100 ms)");
  if (ImGui::Button("Reset layout (L)")) ui.layout.reset_requested = true;
  RememberWidget(ui, "view.reset_layout");
}

namespace {

// A line in the disabled colour that wraps at the panel's edge (TextDisabled does not).
void HelpLine(const char* text) {
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  ImGui::TextWrapped("%s", text);
  ImGui::PopStyleColor();
}

// The record on disk (session/record.h): where, how big, its cap, and where the timeline starts.
void RecordLines(UiState& ui, const Session& s, RequestQueue& q) {
  const Record* r = s.record();
  if (!r) return;
  char buf[512];
  if (!r->ok()) {
    std::snprintf(buf, sizeof buf, "record: %s", r->error().c_str());
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.f, 0.4f, 0.4f, 1.f));
    ImGui::TextWrapped("%s", buf);
    ImGui::PopStyleColor();
    return;
  }
  std::vector<double> v(static_cast<std::size_t>(r->width()));
  double start = 0.;
  if (s.rows() > 0 && s.read_record(s.first_row(), v.data())) start = v[0];
  std::snprintf(buf, sizeof buf, "record: %.1f MB on disk in %s (a row every %d control steps); %s",
                1e-6 * r->bytes(), r->dir().c_str(), s.record_stride(),
                s.first_row() > 0 ? "the cap dropped its oldest rows" : "from t = 0");
  ImGui::TextWrapped("%s", buf);
  if (s.first_row() > 0) {
    std::snprintf(buf, sizeof buf, "the timeline and exports start at t = %.2f s", start);
    ImGui::TextWrapped("%s", buf);
  }
  double cap = s.options().record_cap_mb;
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 7.f);
  if (ImGui::InputDouble("cap [MB]", &cap, 0., 0., "%.0f", ImGuiInputTextFlags_EnterReturnsTrue))
    q.post(SetRecordCap{std::max(1., cap)});
  RememberWidget(ui, "export.record_cap");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("beyond it the oldest rows are dropped (Enter applies)");
}

}  // namespace

void ExportSection(UiState& ui, const Session& s, RequestQueue& q) {
  ImGui::TextWrapped(
      "The session so far (%ld rows of the record, %.2f s) as a trace (trace.csv or trace.h5) and "
      "metrics.json, the formats of snakesim run, in a new timestamped folder; screenshots as timestamped "
      "PNGs. Both go to:",
      s.rows() - s.first_row(), s.sim().time());
  // The trace's format and every-k, as snakesim run's --trace-format and --trace-every.
  ImGui::TextUnformatted("trace");
  ImGui::SameLine();
  if (ImGui::RadioButton("csv", ui.export_trace.format == TraceFormat::kCsv))
    ui.export_trace.format = TraceFormat::kCsv;
  RememberWidget(ui, "export.format_csv");
  ImGui::SameLine();
  if (ImGui::RadioButton("h5", ui.export_trace.format == TraceFormat::kH5))
    ui.export_trace.format = TraceFormat::kH5;
  RememberWidget(ui, "export.format_h5");
  // On the same line where it fits (a narrow panel at 800×500 puts it on the next).
  const float every_w = ImGui::GetFontSize() * 6.f + ImGui::GetStyle().ItemInnerSpacing.x +
                        ImGui::CalcTextSize("every k-th step").x;
  ImGui::SameLine();
  if (ImGui::GetContentRegionAvail().x < every_w) ImGui::NewLine();
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 6.f);
  if (ImGui::InputInt("every k-th step", &ui.export_trace.trace_every))
    ui.export_trace.trace_every = std::clamp(ui.export_trace.trace_every, 1, 1000000);
  RememberWidget(ui, "export.trace_every");
  ImGui::SetNextItemWidth(-ImGui::GetFontSize() * 6.f);
  ImGui::InputText("##dir", &ui.export_dir);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("the output folder (default $XDG_DATA_HOME/snakesim or ~/.local/share/snakesim)");
  ImGui::SameLine();
  if (ImGui::Button("export")) q.post(ExportSession{ui.export_dir, true, "session", ui.export_trace});
  RememberWidget(ui, "export.export");
  if (ImGui::Button("screenshot")) ui.screenshot_requested = true;
  ImGui::SameLine();
  // File -> Save scenario (session/scenario_snapshot.h): robot, world, failures, gains and reference as a
  // scenario JSON that snakesim run replays.
  if (ImGui::Button("save scenario")) q.post(SaveScenario{ui.export_dir});
  RememberWidget(ui, "export.save_scenario");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "the session (robot, obstacles, failures and their times, gains, reference) as a "
        "scenario JSON for snakesim run, in the folder above (Ctrl+S)");
  if (!ui.rendered) {
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 7.f);
    const double lo = 0.1, hi = 20.;
    ImGui::BeginDisabled(ui.recording);
    ImGui::SliderScalar("video speed", ImGuiDataType_Double, &ui.video_speed, &lo, &hi, "%.2fx",
                        ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_AlwaysClamp);
    ImGui::EndDisabled();
    RememberWidget(ui, "export.video_speed");
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
      ImGui::SetTooltip("V records a video of %g fps whose length is the simulated span / this speed",
                        ui.video_fps);
  }
  RecordLines(ui, s, q);
  HelpLine("Ctrl+E exports, Ctrl+S saves the scenario, F12 saves a screenshot, V records a video");
  char keep[160];
  std::snprintf(keep, sizeof keep,
                "A reset or another scenario after %.0f s keeps the old session as before-reset-*.",
                ui.keep_after_s);
  HelpLine(keep);
  if (ImGui::TreeNodeEx("log", ImGuiTreeNodeFlags_DefaultOpen)) {
    for (auto it = ui.messages.rbegin(); it != ui.messages.rend(); ++it) {
      const std::string line = FrontEnd::Stamped(*it);
      if (it->error) ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.f, 0.4f, 0.4f, 1.f));
      ImGui::TextWrapped("%s", line.c_str());
      if (it->error) ImGui::PopStyleColor();
    }
    ImGui::TreePop();
  }
}

void DrawQuitDialog(UiState& ui, const Session& s) {
  if (!ui.quit_dialog) return;
  if (!ImGui::IsPopupOpen("Quit snakesim?")) ImGui::OpenPopup("Quit snakesim?");
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(0.5f * io.DisplaySize.x, 0.5f * io.DisplaySize.y), ImGuiCond_Always,
                          ImVec2(0.5f, 0.5f));
  if (ImGui::BeginPopupModal("Quit snakesim?", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::Text("The session has run %.0f s of simulated time since it was last exported.",
                s.unsaved_seconds());
    ImGui::Text("Export it (trace and metrics, into %s) before quitting?", ui.export_dir.c_str());
    auto choose = [&](UiState::QuitChoice c) {
      ui.quit_choice = c;
      ui.quit_dialog = false;
      ImGui::CloseCurrentPopup();
    };
    if (ImGui::Button("Export and quit (E)") || ImGui::IsKeyPressed(key::kE, false))
      choose(UiState::QuitChoice::kExportAndQuit);
    RememberWidget(ui, "quit.export");
    ImGui::SameLine();
    if (ImGui::Button("Quit (Q)") || ImGui::IsKeyPressed(key::kQ, false)) choose(UiState::QuitChoice::kQuit);
    RememberWidget(ui, "quit.quit");
    ImGui::SameLine();
    if (ImGui::Button("Cancel (Esc)") || ImGui::IsKeyPressed(key::kEscape, false))
      choose(UiState::QuitChoice::kCancel);
    RememberWidget(ui, "quit.cancel");
    ImGui::EndPopup();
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
    ImGui::TextDisabled(
        "Panels move and resize, L restores them (the layout is not saved: no config directory).");
  else
    ImGui::TextDisabled(
        "Panels move and resize, L restores them; the layout and window size are saved in %s.",
        ui.config_dir.c_str());
  ImGui::End();
}

}  // namespace snakesim::ui
