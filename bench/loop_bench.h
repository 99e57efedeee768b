#pragma once
// Figures of the simulation loop for `snakesim bench` (bench/bench_parts.h has how they are measured).
#include <vector>

#include "bench/bench_parts.h"

namespace snakesim::bench {

// step_us.<part>.n<N> for part = plant_box2d, plant_model, controller, ekf, loop_truth, loop_ekf,
// loop_ekf_diagnosis, plus exponent.<part>, and rtf_case1_truth / rtf_case3_ekf / rtf_case3_diagnosis
// (real-time factors of whole scenarios, Box2D plant).
//   plant_*:    one plant step (1 ms) under a held torque, from a state the closed loop visits;
//   controller: one CostDescentController::compute at that state;
//   ekf:        one SnakeEkf::update (predict over 1 ms + correct with every angle measured);
//   loop_*:     one control step of Simulation (reference, estimate, control, Box2D plant, measure) with
//               the true state, or with the EKF and the paper's noise (σ_τ = 1e-3 N m, σ_y = 1e-2);
//               loop_ekf_diagnosis with the residual fault detector too (diagnosis.detector,
//               sim/diagnosis.h).
// Targets: loop_ekf at n = 20 at least 2x real time (≤ half the 1 ms control period), loop_truth at
// n = 100 at least real time (≤ 1 ms); rtf_case1_truth ≥ 150, rtf_case3_ekf ≥ 40 (issue 7);
// loop_ekf at n = 10 ≤ 15 µs (issue 15), loop_ekf_diagnosis at n = 10 ≤ 120 µs, rtf_case3_diagnosis ≥ 20
// (issue 23).
std::vector<Figure> LoopFigures(const BenchOptions& o);

}  // namespace snakesim::bench
