#pragma once
// Figures of the simulation loop for `snakesim bench` (bench/bench_parts.h has how they are measured).
#include <vector>

#include "bench/bench_parts.h"

namespace snakesim::bench {

// step_us.<part>.n<N> for part = plant_box2d, plant_model, controller, ekf, loop_truth, loop_ekf, plus
// exponent.<part>, and rtf_case1_truth / rtf_case3_ekf (real-time factors of whole scenarios, Box2D plant).
//   plant_*:    one plant step (1 ms) under a held torque, from a state the closed loop visits;
//   controller: one CostDescentController::compute at that state;
//   ekf:        one SnakeEkf::update (predict over 1 ms + correct with every angle measured);
//   loop_*:     one control step of Simulation (reference, estimate, control, Box2D plant, measure) with
//               the true state, or with the EKF and the paper's noise (σ_τ = 1e-3 N m, σ_y = 1e-2).
// Targets: loop_ekf at n = 20 at least 2x real time (≤ half the 1 ms control period), loop_truth at
// n = 100 at least real time (≤ 1 ms); rtf_case1_truth ≥ 150, rtf_case3_ekf ≥ 40 (issue 7).
std::vector<Figure> LoopFigures(const BenchOptions& o);

}  // namespace snakesim::bench
