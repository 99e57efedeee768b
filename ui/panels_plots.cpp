// The live plots: scrolling time series of the head, its reference, the errors, V and the torques, and
// the head path in the plane (ui/plot.h draws them).
#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include "ui/panels.h"
#include "ui/plot.h"

namespace snakesim::ui {

namespace {

constexpr ImU32 kRefColor = IM_COL32(255, 170, 60, 255);

// end: samples [0, end) (those up to the instant shown; a scrubbed timeline or a replay has later ones).
PlotSeries Series(const History& h, std::size_t end, const std::vector<double>& y, const char* label,
                  ImU32 color, bool dashed = false) {
  PlotSeries s;
  s.label = label;
  s.x = h.t.data();
  s.y = y.data();
  s.count = static_cast<int>(std::min({h.t.size(), y.size(), end}));
  s.color = color;
  s.dashed = dashed;
  return s;
}

PlotOptions TimeAxes(const UiState& ui, const Session& s, const char* title, const char* unit) {
  PlotOptions o;
  o.title = title;
  o.y_label = unit;
  o.x_label = "t [s]";
  const double t = ShownTime(ui.timeline, s);  // a past instant while the timeline is scrubbed
  o.x_max = std::max(t, ui.plot_window);
  o.x_min = o.x_max - ui.plot_window;
  // The fault detector's declarations (session/diagnosis_events.h): red, a false alarm amber.
  for (const DiagnosisEvent& e : s.diagnosis_events()) {
    o.x_markers.push_back(e.t);
    o.marker_colors.push_back(e.false_alarm ? IM_COL32(255, 170, 20, 200) : IM_COL32(235, 50, 50, 200));
  }
  return o;
}

// k plots side by side in a row of the given height, then the path plot on the right.
void Row(UiState& ui, const Session& s, float height,
         const std::vector<std::pair<PlotOptions, std::vector<PlotSeries>>>& plots) {
  const History& h = ui.shown_history.get(s);
  const float gap = ImGui::GetStyle().ItemSpacing.x;
  const float avail = ImGui::GetContentRegionAvail().x;
  const float path_w = std::min(avail * 0.3f, height * 1.25f);
  const float w =
      (avail - path_w - gap * static_cast<float>(plots.size())) / static_cast<float>(plots.size());
  for (std::size_t i = 0; i < plots.size(); ++i) {
    ImGui::PushID(static_cast<int>(i));
    Plot("##plot", ImVec2(w, height), plots[i].first, plots[i].second);
    ImGui::PopID();
    ImGui::SameLine();
  }
  PlotOptions o;
  o.title = "head path";
  o.y_label = "y [m]";
  o.x_label = "x [m]";
  o.x_sorted = false;
  o.equal_aspect = true;
  o.legend = false;
  // The path of the plots' window only (the last ui.plot_window seconds), from polylines decimated to about
  // half a pixel and kept between frames (session/history_path.h): a frame draws a few hundred points
  // whatever the session's length, instead of every stored sample.
  const double t_to = ShownTime(ui.timeline, s), t_from = t_to - ui.plot_window;
  const DecimatedPath& hp = ui.head_path;
  double tol = 0.;
  if (hp.xs().size() >= 2) {
    const auto [x0, x1] = std::minmax_element(hp.xs().begin(), hp.xs().end());
    const auto [y0, y1] = std::minmax_element(hp.ys().begin(), hp.ys().end());
    tol = 0.5 * std::max((*x1 - *x0) / std::max(1.f, path_w), (*y1 - *y0) / std::max(1.f, height));
  }
  ui.head_path.update(h, &History::x_h, &History::y_h, t_from, t_to, tol);
  ui.reference_path.update(h, &History::xr, &History::yr, t_from, t_to, tol);
  PlotSeries head;
  head.x = hp.xs().data(), head.y = hp.ys().data(), head.count = static_cast<int>(hp.xs().size());
  head.color = SeriesColor(0);
  PlotSeries ref = head;
  const DecimatedPath& rp = ui.reference_path;
  ref.x = rp.xs().data(), ref.y = rp.ys().data(), ref.count = static_cast<int>(rp.xs().size());
  ref.color = kRefColor, ref.dashed = true;
  Plot("##path", ImVec2(path_w, height), o, {ref, head});
}

ImGuiTabItemFlags Selected(const UiState& ui, const char* key) {
  return ui.select_plot_tab == key ? ImGuiTabItemFlags_SetSelected : 0;
}

}  // namespace

void DrawPlots(UiState& ui, const Session& s) {
  if (!ui.show_plots) {
    ui.plots_rect = {};
    return;
  }
  ui.plots_rect = BeginPanel("Plots", &ui.show_plots, Panel::kPlots, &ui.layout.plots, ui,
                             ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse);
  const History& h = ui.shown_history.get(s);  // from the record beyond the live history
  const std::size_t end = ui.timeline.live() ? h.size() : h.first_at_or_after(ui.timeline.shown->t + 1e-9);
  if (ImGui::BeginTabBar("plots")) {
    const float fs = ImGui::GetFontSize();
    auto height = [&]() { return std::max(60.f, ImGui::GetContentRegionAvail().y - 2.f); };
    auto window_slider = [&]() {
      ImGui::SetNextItemWidth(fs * 10.f);
      const double lo = 2., hi = 600.;
      ImGui::SliderScalar("window", ImGuiDataType_Double, &ui.plot_window, &lo, &hi, "%.0f s",
                          ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_AlwaysClamp);
    };
    if (ImGui::BeginTabItem("tracking", nullptr, Selected(ui, "tracking"))) {
      window_slider();
      ImGui::SameLine();
      ImGui::Checkbox("θ unwrapped", &ui.plot_theta_unwrapped);
      RememberWidget(ui, "plots.theta_unwrapped");
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("θ_h as it winds (off: wrapped to (−π, π])");
      Row(ui, s, height(),
          {{TimeAxes(ui, s, "x_h", "[m]"),
            {Series(h, end, h.xr, "x_h^r", kRefColor, true), Series(h, end, h.x_h, "x_h", SeriesColor(0))}},
           {TimeAxes(ui, s, "y_h", "[m]"),
            {Series(h, end, h.yr, "y_h^r", kRefColor, true), Series(h, end, h.y_h, "y_h", SeriesColor(0))}},
           {TimeAxes(ui, s, "θ_h", ui.plot_theta_unwrapped ? "[rad]" : "[rad], wrapped"),
            {Series(h, end, ui.plot_theta_unwrapped ? h.thetar : h.thetarw, "θ_h^r", kRefColor, true),
             Series(h, end, ui.plot_theta_unwrapped ? h.theta_h : h.theta_hw, "θ_h", SeriesColor(0))}}});
      ImGui::EndTabItem();
    }
    if (ImGui::BeginTabItem("errors", nullptr, Selected(ui, "errors"))) {
      window_slider();
      Row(ui, s, height(),
          {{TimeAxes(ui, s, "position error", "‖p^r − p_h‖ [m]"),
            {Series(h, end, h.e_pos, "", SeriesColor(2))}},
           {TimeAxes(ui, s, "heading error", "θ^r − θ_h [rad]"),
            {Series(h, end, h.e_theta, "", SeriesColor(4))}}});
      ImGui::EndTabItem();
    }
    if (ImGui::BeginTabItem("cost, torque", nullptr, Selected(ui, "cost"))) {
      window_slider();
      const int joints = static_cast<int>(h.tau.size());
      ImGui::SameLine();
      ImGui::SetNextItemWidth(fs * 7.f);
      const std::string cur = ui.plot_joint < 0 ? "all joints" : "joint " + std::to_string(ui.plot_joint + 1);
      if (ImGui::BeginCombo("##joint", cur.c_str())) {
        if (ImGui::Selectable("all joints", ui.plot_joint < 0)) ui.plot_joint = -1;
        for (int j = 0; j < joints; ++j)
          if (ImGui::Selectable(("joint " + std::to_string(j + 1)).c_str(), ui.plot_joint == j))
            ui.plot_joint = j;
        ImGui::EndCombo();
      }
      std::vector<std::string> labels(joints);
      std::vector<PlotSeries> tau;
      for (int j = 0; j < joints; ++j) {
        if (ui.plot_joint >= 0 && j != ui.plot_joint) continue;
        labels[j] = "τ_" + std::to_string(j + 1);
        tau.push_back(Series(h, end, h.tau[j], labels[j].c_str(), SeriesColor(j), false));
        tau.back().thickness = 1.2f;
        if (s.joint_failed(j)) tau.back().dashed = true;
      }
      PlotOptions to = TimeAxes(ui, s, "joint torques", "[N m]");
      to.legend = tau.size() <= 5;
      PlotOptions vo = TimeAxes(ui, s, "cost V (eq. 9)", "");
      Row(ui, s, height(),
          {{vo, {Series(h, end, h.V, "", SeriesColor(3))}},
           {TimeAxes(ui, s, "‖τ‖", "[N m]"), {Series(h, end, h.tau_norm, "", SeriesColor(5))}},
           {to, tau}});
      ImGui::EndTabItem();
    }
    ImGui::EndTabBar();
  }
  ui.select_plot_tab.clear();
  ImGui::End();
}

}  // namespace snakesim::ui
