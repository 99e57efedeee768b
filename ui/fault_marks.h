#pragma once
// How the viewport marks a failed joint, one look per failure mode (sim/failures.h), and the legend of the
// marks in view:
//   free           a red disc with a white cross (the paper's failure)
//   locked         a steel bar across the joint, perpendicular to the body
//   weak           a half-filled amber dot
//   intermittent   a dashed red ring around the joint
//   sensor_frozen  a dashed cyan outline and an eye with its pupil struck through
//   sensor_bias    a dashed cyan outline and an eye looking aside
#include <imgui.h>

#include <Eigen/Core>
#include <vector>

namespace snakesim::ui {

// The mark of fault code `code` (FaultCode, sim/simulation.h; 0 draws nothing) at screen point p, for a body
// of half-width r px running along the screen direction `along` (unit).
void DrawFaultMark(ImDrawList* dl, ImVec2 p, float r, int code, const Eigen::Vector2d& along);
// The legend of the codes present in `codes` (each once), from the top-left corner `at` downwards; returns
// its height [px] (0 when there is nothing to explain).
float DrawFaultLegend(ImDrawList* dl, ImVec2 at, const std::vector<int>& codes, float scale);

}  // namespace snakesim::ui
