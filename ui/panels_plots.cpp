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

PlotSeries Series(const History& h, const std::vector<double>& y, const char* label, ImU32 color,
                  bool dashed = false) {
  PlotSeries s;
  s.label = label;
  s.x = h.t.data();
  s.y = y.data();
  s.count = static_cast<int>(std::min(h.t.size(), y.size()));
  s.color = color;
  s.dashed = dashed;
  return s;
}

PlotOptions TimeAxes(const UiState& ui, const Session& s, const char* title, const char* unit) {
  PlotOptions o;
  o.title = title;
  o.y_label = unit;
  o.x_label = "t [s]";
  const double t = s.sim().time();
  o.x_max = std::max(t, ui.plot_window);
  o.x_min = o.x_max - ui.plot_window;
  return o;
}

// k plots side by side in a row of the given height, then the path plot on the right.
void Row(const UiState& ui, const Session& s, float height,
         const std::vector<std::pair<PlotOptions, std::vector<PlotSeries>>>& plots) {
  const History& h = s.history();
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
  // The path of the plots' window only (the last ui.plot_window seconds): after half an hour the whole
  // history would be a thin line, and drawing it all would cost more every minute.
  const auto first = std::lower_bound(h.t.begin(), h.t.end(), s.sim().time() - ui.plot_window);
  const std::size_t i0 = std::min<std::size_t>(static_cast<std::size_t>(first - h.t.begin()), h.size());
  PlotSeries head;
  head.x = h.x_h.data() + i0, head.y = h.y_h.data() + i0, head.count = static_cast<int>(h.size() - i0);
  head.color = SeriesColor(0);
  PlotSeries ref = head;
  ref.x = h.xr.data() + i0, ref.y = h.yr.data() + i0, ref.color = kRefColor, ref.dashed = true;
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
  const History& h = s.history();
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
      Row(ui, s, height(),
          {{TimeAxes(ui, s, "x_h", "[m]"),
            {Series(h, h.xr, "x_h^r", kRefColor, true), Series(h, h.x_h, "x_h", SeriesColor(0))}},
           {TimeAxes(ui, s, "y_h", "[m]"),
            {Series(h, h.yr, "y_h^r", kRefColor, true), Series(h, h.y_h, "y_h", SeriesColor(0))}},
           {TimeAxes(ui, s, "θ_h", "[rad]"),
            {Series(h, h.thetar, "θ_h^r", kRefColor, true), Series(h, h.theta_h, "θ_h", SeriesColor(0))}}});
      ImGui::EndTabItem();
    }
    if (ImGui::BeginTabItem("errors", nullptr, Selected(ui, "errors"))) {
      window_slider();
      Row(ui, s, height(),
          {{TimeAxes(ui, s, "position error", "‖p^r − p_h‖ [m]"), {Series(h, h.e_pos, "", SeriesColor(2))}},
           {TimeAxes(ui, s, "heading error", "θ^r − θ_h [rad]"),
            {Series(h, h.e_theta, "", SeriesColor(4))}}});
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
        tau.push_back(Series(h, h.tau[j], labels[j].c_str(), SeriesColor(j), false));
        tau.back().thickness = 1.2f;
        if (s.joint_failed(j)) tau.back().dashed = true;
      }
      PlotOptions to = TimeAxes(ui, s, "joint torques", "[N m]");
      to.legend = tau.size() <= 5;
      PlotOptions vo = TimeAxes(ui, s, "cost V (eq. 9)", "");
      Row(ui, s, height(),
          {{vo, {Series(h, h.V, "", SeriesColor(3))}},
           {TimeAxes(ui, s, "‖τ‖", "[N m]"), {Series(h, h.tau_norm, "", SeriesColor(5))}},
           {to, tau}});
      ImGui::EndTabItem();
    }
    ImGui::EndTabBar();
  }
  ui.select_plot_tab.clear();
  ImGui::End();
}

}  // namespace snakesim::ui
