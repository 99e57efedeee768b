#pragma once
// The figures of a trace, as data (figure/figure.h), for `snakesim plot`, the reproduction report and the
// screenshot test:
//   TraceFigure: the paper's panels of one run: the head path in the plane, x_h, y_h, θ_h against their
//     references (dashed), the position error ‖p_h^r − p_h‖ and the heading error wrap(θ_h^r − θ_h) (the
//     errors of paper eqs. 19-20), ‖τ‖ and the cost V (eq. 9).
//   SerpenoidDifferenceFigure (Fig. 3): φ_i − φ_i^r for some joints, φ_i^r(t) = φ_i(0) + ∫₀ᵗ φ̇_i^r dt with
//     φ̇^r of paper eq. 14.
//   SweepFigure (Fig. 11): e_p and e_o (paper eqs. 19-20) against the swept v_x, outliers left out.
//   TorqueComparisonFigure (Fig. 14): the torque of eq. 7 (tau_cmd_i) and the applied one (tau_i).
// The figures point into the TraceData (and the vectors) they are built from: keep those alive.
#include <string>
#include <vector>

#include "figure/figure.h"
#include "io/trace_csv.h"
#include "sim/serpenoid.h"

namespace snakesim::figure {

Figure TraceFigure(const TraceData& trace, const std::string& title);

// max_diff: max_t |φ_j − φ_j^r| for each joint in `joints` (1-based); NaN where the trace lacks it.
Figure SerpenoidDifferenceFigure(const TraceData& d, const SerpenoidParams& serpenoid,
                                 const std::vector<int>& joints, const std::string& title,
                                 std::vector<double>* max_diff);

// outlier[k]: row k is left out of the lines (and counted in the panel titles).
Figure SweepFigure(const std::vector<double>& vx, const std::vector<double>& e_p,
                   const std::vector<double>& e_o, const std::vector<bool>& outlier,
                   const std::string& title);

struct TorqueComparison {
  double mean_abs_diff = 0.;  // mean_t |τ^cmd − τ| over t ≤ t_max
  double max_abs_cmd = 0.;    // max_t |τ^cmd|
};
// One panel per joint (1-based), t ≤ t_max. Needs the tau_cmd_i columns (NaN statistics without them).
Figure TorqueComparisonFigure(const TraceData& d, const std::vector<int>& joints, double t_max,
                              const std::string& title, std::vector<TorqueComparison>* stats);

}  // namespace snakesim::figure
