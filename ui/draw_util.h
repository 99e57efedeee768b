#pragma once
// Drawing helpers on ImGui draw lists (so that the window and the headless renderer draw the same pixels).
#include <imgui.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <vector>

namespace snakesim::ui {

// π as the float ImGui's path arcs take.
inline constexpr float kPi = 3.14159265358979f;

inline ImVec2 ToIm(const Eigen::Vector2d& v) {
  return ImVec2(static_cast<float>(v.x()), static_cast<float>(v.y()));
}
inline Eigen::Vector2d FromIm(const ImVec2& v) { return Eigen::Vector2d(v.x, v.y); }

// A polyline drawn as dashes of `dash` pixels separated by `gap` pixels, continuous across vertices.
void AddDashedPolyline(ImDrawList* dl, const ImVec2* pts, int count, ImU32 col, float thickness, float dash,
                       float gap);
// The polyline without the points closer than min_px to the last one kept (the first and the last stay):
// a path of thousands of samples a fraction of a pixel apart then costs its length in pixels, not its
// sample count (the viewport's trail and the reference behind it, 30 s at 10 ms).
std::vector<ImVec2> ThinPolyline(const std::vector<ImVec2>& pts, float min_px);
// The polyline with every point dropped that lies within tol pixels of the chord between its kept
// neighbours (greedy, each dropped point checked against the chord that replaces it; the first and the last
// stay): a smooth curve sampled per pixel column keeps its bends and spikes and loses the straight runs.
void SimplifyPolyline(std::vector<ImVec2>* pts, float tol);
// A line width rounded to whole pixels (at least 1): ImGui draws those from its baked line texture, 2
// triangles per segment where a fractional width takes 6 (llvmpipe's cost per triangle dominates a plot).
inline float WholePixels(float width) { return std::max(1.f, std::round(width)); }
// An arrow from `from` to `to` with a filled head of size `head` pixels.
void AddArrow(ImDrawList* dl, ImVec2 from, ImVec2 to, ImU32 col, float thickness, float head);
// A capsule (stadium) between a and b of radius r, with an outline.
void AddCapsule(ImDrawList* dl, ImVec2 a, ImVec2 b, float r, ImU32 fill, ImU32 outline, float outline_w);
// Text with a dark halo, readable over any background.
void AddTextShadowed(ImDrawList* dl, ImVec2 p, ImU32 col, const char* text);

// Shortest "nice" step (1, 2 or 5 × 10^k) of at least `raw`.
double NiceStep(double raw);

}  // namespace snakesim::ui
