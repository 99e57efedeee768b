// The Diagnosis section of the control panel (issue 23): who tells the controller that a joint failed, the
// residual detector's hypothesis probabilities as live bars (sim/diagnosis.h, eq. D6), and the joints the
// controller treats as failed against those that have failed.
#include <imgui.h>

#include <algorithm>
#include <cstdio>

#include "ui/panels.h"

namespace snakesim::ui {

namespace {
const char* StateName(DiagnosisState s) {
  return s == DiagnosisState::kSuspect    ? "suspect"
         : s == DiagnosisState::kDeclared ? "fault declared"
                                          : "nominal";
}
}  // namespace

void DiagnosisSection(UiState& ui, const Session& s) {
  const DiagnosisOptions& d = s.scenario().diagnosis;
  const Simulation& sim = s.sim();
  ImGui::Text("detector: %s", DetectorName(d.detector));
  if (d.detector == DetectorKind::kResidual) {
    ImGui::SameLine();
    ImGui::TextDisabled("(on detect: %s%s)", OnDetectName(d.on_detect),
                        d.status_words ? ", status words" : "");
  }
  const TraceRow& row = sim.last_row();
  ImGui::Text("state: %s", StateName(row.diagnosis_state));
  RememberWidget(ui, "diagnosis.state");
  // Failed (the truth) against known (what the controller is told): an undetected failure, a detected one, a
  // false alarm.
  const int joints = s.scenario().robot.n - 1;
  for (int j = 0; j < joints; ++j) {
    const bool failed = j < static_cast<int>(sim.failed().size()) && sim.failed()[j];
    const bool known = j < static_cast<int>(sim.last_row().known.size()) && sim.last_row().known[j];
    if (failed && !known)
      ImGui::TextColored(ImVec4(1.f, 0.7f, 0.1f, 1.f), "joint %d failed, not detected", j + 1);
    else if (failed && known)
      ImGui::TextColored(ImVec4(1.f, 0.35f, 0.35f, 1.f), "joint %d failed, detected", j + 1);
    else if (known)
      ImGui::TextColored(ImVec4(1.f, 0.35f, 0.35f, 1.f), "joint %d declared failed (healthy: a false alarm)",
                         j + 1);
  }
  const ResidualDetector* det = sim.detector();
  if (!det) {
    ImGui::TextDisabled(d.detector == DetectorKind::kOracle ? "the controller is told at the failure time"
                                                            : "the controller is never told");
    return;
  }
  // D6: the posterior of "no further fault" and of each joint's free hypothesis; ½ at the threshold.
  const Eigen::VectorXd& p = det->probabilities();
  const std::vector<std::string> names = HypothesisColumns(s.scenario().robot.n);
  const float w = ImGui::GetContentRegionAvail().x;
  char overlay[48];
  for (Eigen::Index k = 0; k < p.size() && k < static_cast<Eigen::Index>(names.size()); ++k) {
    const bool declared = k > 0 && k - 1 < static_cast<Eigen::Index>(sim.last_row().known.size()) &&
                          sim.last_row().known[k - 1];
    std::snprintf(overlay, sizeof overlay, "%s %.3f%s", names[static_cast<size_t>(k)].c_str() + 2, p(k),
                  declared ? " (declared)" : "");
    const ImVec4 c = k == 0     ? ImVec4(0.25f, 0.65f, 0.35f, 1.f)
                     : declared ? ImVec4(0.85f, 0.2f, 0.2f, 1.f)
                                : ImVec4(0.9f, 0.6f, 0.1f, 1.f);
    ImGui::PushStyleColor(ImGuiCol_PlotHistogram, c);
    ImGui::ProgressBar(static_cast<float>(std::clamp(p(k), 0., 1.)), ImVec2(w, 0.f), overlay);
    ImGui::PopStyleColor();
  }
  RememberWidget(ui, "diagnosis.bars");
  ImGui::TextDisabled("max g %.1f / threshold %.0f nats, kappa %.2f",
                      det->statistics().size() ? det->statistics().maxCoeff() : 0., d.threshold,
                      det->innovation_scale());
}

}  // namespace snakesim::ui
