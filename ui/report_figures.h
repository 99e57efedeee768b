#pragma once
// Figures of the reproduction report (`snakesim reproduce`) that are not the per-case panels of
// ui/trace_figure.h, drawn with the same plot widget (ui/plot.h), dark on white:
//   Fig. 3:  φ_i − φ_i^r for two joints, with φ_i^r(t) = φ_i(0) + ∫₀ᵗ φ̇_i^r dt, φ̇^r of paper eq. 14;
//   Fig. 11: e_p and e_o (paper eqs. 19-20) against the swept v_x, outliers left out of the lines;
//   Fig. 14: the torque of eq. 7 (tau_cmd_i) and the applied one (tau_i) for two joints, t ≤ t_max.
#include <imgui.h>

#include <string>
#include <vector>

#include "sim/serpenoid.h"
#include "ui/trace_figure.h"

namespace snakesim::ui {

// Fig. 3. Returns max_t |φ_j − φ_j^r| for each joint in `joints` (1-based); NaN where the trace lacks it.
std::vector<double> DrawSerpenoidDifference(ImDrawList* dl, ImVec2 p0, ImVec2 p1, const TraceData& d,
                                            const SerpenoidParams& serpenoid, const std::vector<int>& joints,
                                            const std::string& title);

// Fig. 11. outlier[k]: row k is left out of the lines (and listed in the legend's count).
void DrawSweepFigure(ImDrawList* dl, ImVec2 p0, ImVec2 p1, const std::vector<double>& vx,
                     const std::vector<double>& e_p, const std::vector<double>& e_o,
                     const std::vector<bool>& outlier, const std::string& title);

struct TorqueComparison {
  double mean_abs_diff = 0.;  // mean_t |τ^cmd − τ| over t ≤ t_max
  double max_abs_cmd = 0.;    // max_t |τ^cmd|
};
// Fig. 14, one panel per joint (1-based). Needs the tau_cmd_i columns.
std::vector<TorqueComparison> DrawTorqueComparison(ImDrawList* dl, ImVec2 p0, ImVec2 p1, const TraceData& d,
                                                   const std::vector<int>& joints, double t_max,
                                                   const std::string& title);

}  // namespace snakesim::ui
