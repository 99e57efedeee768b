#include "ui/fault_marks.h"

#include <algorithm>
#include <cmath>

#include "sim/failures.h"
#include "sim/simulation.h"
#include "ui/draw_util.h"

namespace snakesim::ui {

namespace {

constexpr ImU32 kFree = IM_COL32(235, 50, 50, 255);
constexpr ImU32 kFreeEdge = IM_COL32(120, 0, 0, 255);
constexpr ImU32 kWhite = IM_COL32(255, 255, 255, 255);
constexpr ImU32 kSteel = IM_COL32(200, 205, 215, 255);
constexpr ImU32 kSteelEdge = IM_COL32(20, 24, 30, 255);
constexpr ImU32 kWeak = IM_COL32(245, 170, 40, 255);
constexpr ImU32 kSensor = IM_COL32(80, 220, 240, 255);
constexpr ImU32 kDark = IM_COL32(10, 20, 25, 255);

void DashedCircle(ImDrawList* dl, ImVec2 p, float radius, ImU32 c, float width, int dashes) {
  const float step = 2.f * kPi / static_cast<float>(dashes);
  for (int k = 0; k < dashes; ++k) {
    dl->PathArcTo(p, radius, k * step, k * step + 0.55f * step, 6);
    dl->PathStroke(c, 0, width);
  }
}

// An eye of width w centred at c: an almond outline and a pupil, displaced sideways by `gaze` (× w).
void Eye(ImDrawList* dl, ImVec2 c, float w, float gaze, bool struck) {
  const float h = 0.36f * w;
  std::vector<ImVec2> pts;
  for (int k = 0; k <= 12; ++k) {  // upper lid, left to right, then the lower lid back
    const float u = -1.f + k / 6.f;
    pts.push_back(ImVec2(c.x + 0.5f * w * u, c.y - h * (1.f - u * u)));
  }
  for (int k = 11; k > 0; --k) {
    const float u = -1.f + k / 6.f;
    pts.push_back(ImVec2(c.x + 0.5f * w * u, c.y + h * (1.f - u * u)));
  }
  dl->AddConvexPolyFilled(pts.data(), static_cast<int>(pts.size()), kWhite);
  dl->AddPolyline(pts.data(), static_cast<int>(pts.size()), kDark, ImDrawFlags_Closed, 1.5f);
  const ImVec2 pupil(c.x + gaze * w, c.y);
  dl->AddCircleFilled(pupil, 0.42f * h + 1.f, kSensor);
  dl->AddCircleFilled(pupil, 0.2f * h + 0.5f, kDark);
  if (struck) dl->AddLine(ImVec2(c.x - 0.5f * w, c.y + h), ImVec2(c.x + 0.5f * w, c.y - h), kDark, 2.f);
}

}  // namespace

void DrawFaultMark(ImDrawList* dl, ImVec2 p, float r, int code, const Eigen::Vector2d& along) {
  if (code <= 0) return;
  const FailureMode m = static_cast<FailureMode>(code - 1);
  const float fr = std::max(6.f, 1.25f * r), jr = std::max(2.5f, 0.55f * r);
  switch (m) {
    case FailureMode::kFree: {
      const float c = 0.75f * fr;
      dl->AddCircleFilled(p, fr, kFree);
      dl->AddLine(ImVec2(p.x - c, p.y - c), ImVec2(p.x + c, p.y + c), kWhite, 2.5f);
      dl->AddLine(ImVec2(p.x - c, p.y + c), ImVec2(p.x + c, p.y - c), kWhite, 2.5f);
      dl->AddCircle(p, fr + 2.f, kFreeEdge, 0, 1.5f);
      break;
    }
    case FailureMode::kLocked: {
      // A bar across the joint (perpendicular to the body), over a joint dot.
      const Eigen::Vector2d n(-along.y(), along.x());
      const float len = 1.9f * fr, half = std::max(2.5f, 0.38f * fr);
      const ImVec2 a(p.x + static_cast<float>(n.x()) * len, p.y + static_cast<float>(n.y()) * len);
      const ImVec2 b(p.x - static_cast<float>(n.x()) * len, p.y - static_cast<float>(n.y()) * len);
      dl->AddLine(a, b, kSteelEdge, 2.f * half + 3.f);
      dl->AddLine(a, b, kSteel, 2.f * half);
      dl->AddCircleFilled(p, 0.8f * jr, kSteelEdge);
      break;
    }
    case FailureMode::kWeak:
      dl->AddCircleFilled(p, fr, kDark);
      dl->PathArcTo(p, fr - 1.f, 0.f, kPi, 16);  // the lower half (screen y grows downwards)
      dl->PathFillConvex(kWeak);
      dl->AddCircle(p, fr, kWeak, 0, 2.f);
      break;
    case FailureMode::kIntermittent:
      dl->AddCircleFilled(p, jr, kFree);
      DashedCircle(dl, p, fr + 1.f, kFree, 3.f, 8);
      break;
    case FailureMode::kSensorFrozen:
    case FailureMode::kSensorBias: {
      DashedCircle(dl, p, fr, kSensor, 2.f, 10);
      const Eigen::Vector2d n(-along.y(), along.x());
      const float off = 2.4f * fr;
      const ImVec2 c(p.x + static_cast<float>(n.x()) * off, p.y + static_cast<float>(n.y()) * off);
      Eye(dl, c, 2.4f * fr, m == FailureMode::kSensorBias ? 0.22f : 0.f, m == FailureMode::kSensorFrozen);
      break;
    }
  }
}

float DrawFaultLegend(ImDrawList* dl, ImVec2 at, const std::vector<int>& codes, float scale) {
  std::vector<int> shown;
  for (int c : codes)
    if (c > 0 && std::find(shown.begin(), shown.end(), c) == shown.end()) shown.push_back(c);
  if (shown.empty()) return 0.f;
  std::sort(shown.begin(), shown.end());
  const float row = 26.f * scale, pad = 6.f * scale;
  float width = 0.f;
  for (int c : shown)
    width = std::max(width, ImGui::CalcTextSize(LabelOf(static_cast<FailureMode>(c - 1))).x);
  const float h = pad * 2.f + row * static_cast<float>(shown.size());
  dl->AddRectFilled(at, ImVec2(at.x + 2.4f * row + width + 2.f * pad, at.y + h), IM_COL32(0, 0, 0, 130), 4.f);
  for (std::size_t k = 0; k < shown.size(); ++k) {
    const float y = at.y + pad + row * (static_cast<float>(k) + 0.5f);
    // Along −y on screen, so that a sensor mark's eye sits to the right of its ring, in the icon column.
    DrawFaultMark(dl, ImVec2(at.x + pad + 0.6f * row, y), 5.f * scale, shown[k], Eigen::Vector2d(0., -1.));
    const char* label = LabelOf(static_cast<FailureMode>(shown[k] - 1));
    AddTextShadowed(dl, ImVec2(at.x + 2.4f * row, y - 0.5f * ImGui::GetTextLineHeight()),
                    IM_COL32(220, 225, 232, 255), label);
  }
  return h;
}

}  // namespace snakesim::ui
