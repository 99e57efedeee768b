#pragma once
// Figures of the simulation loop for `snakesim bench` (bench/bench_parts.h has how they are measured).
#include <vector>

#include "bench/bench_parts.h"

namespace snakesim::bench {

// step_us.<part>.n<N> for part = plant_box2d, plant_model, controller, ekf, loop_truth, loop_ekf, plus
// exponent.<part>, and rtf_case1_truth / rtf_case3_ekf (real-time factors of whole scenarios, Box2D plant).
std::vector<Figure> LoopFigures(const BenchOptions& o);

}  // namespace snakesim::bench
