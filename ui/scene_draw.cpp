// DrawScene (ui/viewport.h): the engine's scene description (session/scene.h) drawn back to front, with the
// view's own parts (ground, grid, scale bar, the hovered joint).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "session/commands.h"
#include "session/scene.h"
#include "ui/draw_util.h"
#include "ui/fault_marks.h"
#include "ui/view_update.h"
#include "ui/viewport.h"

namespace snakesim::ui {

namespace {

namespace col {
constexpr ImU32 kGridMinor = IM_COL32(38, 42, 48, 255);
constexpr ImU32 kGridMajor = IM_COL32(52, 57, 65, 255);
constexpr ImU32 kAxis = IM_COL32(78, 84, 96, 255);
constexpr ImU32 kTrail = IM_COL32(120, 200, 255, 110);
constexpr ImU32 kRefAhead = IM_COL32(255, 170, 60, 230);
constexpr ImU32 kRefBehind = IM_COL32(255, 170, 60, 110);
constexpr ImU32 kLink = IM_COL32(90, 160, 210, 255);
constexpr ImU32 kHeadLink = IM_COL32(70, 200, 170, 255);
constexpr ImU32 kLinkOutline = IM_COL32(15, 25, 35, 255);
constexpr ImU32 kJoint = IM_COL32(225, 232, 240, 255);
constexpr ImU32 kFailed = IM_COL32(235, 50, 50, 255);       // a false alarm's ring (healthy, switched off)
constexpr ImU32 kUndetected = IM_COL32(255, 170, 20, 255);  // failed, the controller not yet told
constexpr ImU32 kHover = IM_COL32(255, 255, 120, 255);
constexpr ImU32 kGhost = IM_COL32(255, 255, 255, 70);
constexpr ImU32 kFriction = IM_COL32(130, 230, 120, 220);
constexpr ImU32 kTarget = IM_COL32(240, 90, 220, 255);
constexpr ImU32 kText = IM_COL32(220, 225, 232, 255);
constexpr ImU32 kObstacle = IM_COL32(120, 110, 100, 255);
constexpr ImU32 kObstacleEdge = IM_COL32(190, 180, 165, 255);
constexpr ImU32 kContact = IM_COL32(255, 140, 40, 255);
constexpr ImU32 kDrag = IM_COL32(255, 230, 90, 255);
}  // namespace col

// Grid lines as 1-pixel rectangles: axis-aligned lines need no anti-aliasing, and llvmpipe fills two
// triangles per line much faster than the anti-aliased strips.
void DrawGrid(ImDrawList* dl, const ViewTransform& v) {
  const double minor = NiceStep(28. / v.pixels_per_meter);
  const double major = NiceStep(minor * 4.5);
  const Eigen::Vector2d w0 = v.to_world(v.origin + Eigen::Vector2d(0, v.size.y()));
  const Eigen::Vector2d w1 = v.to_world(v.origin + Eigen::Vector2d(v.size.x(), 0));
  const float x0 = static_cast<float>(v.origin.x()), y0 = static_cast<float>(v.origin.y());
  const float x1 = static_cast<float>(v.origin.x() + v.size.x()),
              y1 = static_cast<float>(v.origin.y() + v.size.y());
  auto vline = [&](double wx, float w, ImU32 c) {
    const float sx = std::floor(static_cast<float>(v.to_screen({wx, 0.}).x()));
    dl->AddRectFilled(ImVec2(sx, y0), ImVec2(sx + w, y1), c);
  };
  auto hline = [&](double wy, float w, ImU32 c) {
    const float sy = std::floor(static_cast<float>(v.to_screen({0., wy}).y()));
    dl->AddRectFilled(ImVec2(x0, sy), ImVec2(x1, sy + w), c);
  };
  for (int pass = 0; pass < 2; ++pass) {
    const double step = pass == 0 ? minor : major;
    const ImU32 c = pass == 0 ? col::kGridMinor : col::kGridMajor;
    for (double x = std::floor(w0.x() / step) * step; x <= w1.x(); x += step) vline(x, 1.f, c);
    for (double y = std::floor(w0.y() / step) * step; y <= w1.y(); y += step) hline(y, 1.f, c);
  }
  vline(0., 2.f, col::kAxis);
  hline(0., 2.f, col::kAxis);
}

void DrawScaleBar(ImDrawList* dl, const ViewTransform& v, ImVec2 at, float scale) {
  const double len = NiceStep(110. * scale / v.pixels_per_meter);
  const float px = static_cast<float>(v.to_pixels(len));
  char label[32];
  if (len >= 1.)
    std::snprintf(label, sizeof label, "%g m", len);
  else if (len >= 0.01)
    std::snprintf(label, sizeof label, "%g cm", len * 100.);
  else
    std::snprintf(label, sizeof label, "%g mm", len * 1000.);
  const float h = 5.f * scale;
  dl->AddRectFilled(ImVec2(at.x - 6, at.y - 22 * scale), ImVec2(at.x + px + 6, at.y + h + 4),
                    IM_COL32(0, 0, 0, 110), 3.f);
  dl->AddLine(ImVec2(at.x, at.y + h), ImVec2(at.x + px, at.y + h), col::kText, 2.f);
  dl->AddLine(ImVec2(at.x, at.y), ImVec2(at.x, at.y + h), col::kText, 2.f);
  dl->AddLine(ImVec2(at.x + px, at.y), ImVec2(at.x + px, at.y + h), col::kText, 2.f);
  const float tw = ImGui::CalcTextSize(label).x;
  dl->AddText(ImVec2(at.x + 0.5f * (px - tw), at.y - 18 * scale), col::kText, label);
}

std::vector<ImVec2> ToScreen(const ViewTransform& v, const std::vector<Eigen::Vector2d>& world) {
  std::vector<ImVec2> pts;
  pts.reserve(world.size());
  for (const Eigen::Vector2d& w : world) pts.push_back(ToIm(v.to_screen(w)));
  return pts;
}

// One obstacle: filled (fill != 0) and outlined.
void DrawObstacle(ImDrawList* dl, const ViewTransform& v, const Obstacle& o, ImU32 fill, ImU32 edge,
                  float width) {
  const Eigen::Vector2d c(o.x, o.y);
  if (o.type == Obstacle::Type::kCircle) {
    const ImVec2 p = ToIm(v.to_screen(c));
    const float r = static_cast<float>(v.to_pixels(o.r));
    if (fill) dl->AddCircleFilled(p, r, fill, 0);
    dl->AddCircle(p, r, edge, 0, width);
    return;
  }
  const Eigen::Vector2d e(std::cos(o.angle), std::sin(o.angle)), n(-e.y(), e.x());
  const Eigen::Vector2d a = 0.5 * o.w * e, b = 0.5 * o.h * n;
  const ImVec2 q[4] = {ToIm(v.to_screen(c - a - b)), ToIm(v.to_screen(c + a - b)),
                       ToIm(v.to_screen(c + a + b)), ToIm(v.to_screen(c - a + b))};
  if (fill) dl->AddConvexPolyFilled(q, 4, fill);
  dl->AddPolyline(q, 4, edge, ImDrawFlags_Closed, width);
}

void DrawObstacles(ImDrawList* dl, const ViewTransform& v, const std::vector<Obstacle>& obstacles,
                   const std::vector<char>& present) {
  for (std::size_t k = 0; k < obstacles.size(); ++k)
    if (k >= present.size() || present[k])
      DrawObstacle(dl, v, obstacles[k], col::kObstacle, col::kObstacleEdge, 1.5f);
}

void DrawSnake(ImDrawList* dl, const ViewTransform& v, const SnakeGeometry& g, const std::vector<int>& fault,
               int hovered_joint, bool ghost, const std::vector<bool>& in_contact = {},
               const std::vector<bool>& known = {}) {
  const float r = std::max(3.f, static_cast<float>(v.to_pixels(0.014)));
  for (std::size_t i = g.links.size(); i-- > 0;) {
    const LinkSegment& L = g.links[i];
    if (ghost)
      AddCapsule(dl, ToIm(v.to_screen(L.tail)), ToIm(v.to_screen(L.head)), r, IM_COL32(255, 255, 255, 40),
                 col::kGhost, 1.5f);
    else
      AddCapsule(dl, ToIm(v.to_screen(L.tail)), ToIm(v.to_screen(L.head)), r,
                 i == 0 ? col::kHeadLink : col::kLink,
                 i < in_contact.size() && in_contact[i] ? col::kContact : col::kLinkOutline,
                 i < in_contact.size() && in_contact[i] ? 2.5f : 1.5f);
  }
  if (ghost) return;
  // The head: a nose at p_h and two eyes, facing θ_1.
  const Eigen::Vector2d e(std::cos(g.heading), std::sin(g.heading)), n(-e.y(), e.x());
  const double rw = r / v.pixels_per_meter;
  for (int side : {-1, 1})
    dl->AddCircleFilled(ToIm(v.to_screen(g.head - 1.6 * rw * e + side * 0.5 * rw * n)),
                        std::max(1.5f, 0.28f * r), IM_COL32(10, 20, 25, 255));
  const float jr = std::max(2.5f, 0.55f * r);
  for (std::size_t j = 0; j < g.joints.size(); ++j) {
    const ImVec2 p = ToIm(v.to_screen(g.joints[j]));
    const bool hovered = static_cast<int>(j) == hovered_joint;
    // known empty: every failure is known (the oracle).
    const bool is_known = known.empty() || (j < known.size() && known[j]);
    const bool is_failed = j < fault.size() && fault[j] > 0;
    if (is_failed) {
      // Each mode its own mark (ui/fault_marks.h), oriented along link j (screen y points down).
      const double th = j < g.links.size() ? g.links[j].theta : g.heading;
      DrawFaultMark(dl, p, r, fault[j], Eigen::Vector2d(std::cos(th), -std::sin(th)));
      if (!is_known) {  // not yet detected: an amber double ring around the mode's mark
        const float fr = std::max(6.f, 1.25f * r) + 4.f;
        dl->AddCircle(p, fr, col::kUndetected, 0, 3.f);
        dl->AddCircle(p, fr + 3.f, col::kUndetected, 0, 1.5f);
      }
    } else if (is_known && !known.empty()) {  // a false alarm: healthy, its power cut
      const float fr = std::max(6.f, 1.25f * r);
      dl->AddCircleFilled(p, jr, col::kJoint);
      dl->AddCircle(p, fr, col::kFailed, 0, 2.f);
    } else {
      dl->AddCircleFilled(p, jr, col::kJoint);
      dl->AddCircle(p, jr, col::kLinkOutline, 0, 1.f);
    }
    if (hovered) {
      dl->AddCircle(p, std::max(jr, 1.25f * r) + 4.f, col::kHover, 0, 2.f);
      char label[24];
      std::snprintf(label, sizeof label, "%zu", j + 1);
      AddTextShadowed(dl, ImVec2(p.x + r + 6.f, p.y - r - 14.f), col::kHover, label);
    }
  }
}

}  // namespace

void DrawScene(ImDrawList* dl, const UiState& ui, const Session& s, bool fill_background) {
  const ViewTransform& v = ui.view;
  const ViewOptions& o = ui.view_options;
  const float sc = static_cast<float>(ui.content_scale);
  const ImVec2 d0 = ToIm(v.origin), d1 = ToIm(v.origin + v.size);
  if (fill_background) dl->AddRectFilled(d0, d1, kGroundColor);
  if (o.show_grid) DrawGrid(dl, v);
  SceneOptions so;
  so.trail = o.show_trail;
  so.reference = o.show_reference;
  so.ghost = o.show_ghost;
  so.friction = o.show_friction;
  so.trail_seconds = o.trail_seconds;
  so.ahead_seconds = o.ahead_seconds;
  so.friction_scale = o.friction_scale;
  if (!ui.timeline.live()) so.at = &*ui.timeline.shown;  // a past instant (the toolbar's timeline)
  so.history = &ui.shown_history.get(s);
  const Scene scene = DescribeScene(s, so);
  if (!scene.trail.empty()) {
    auto pts = ThinPolyline(ToScreen(v, scene.trail), 1.f);
    SimplifyPolyline(&pts, 0.5f);
    if (pts.size() > 1)
      dl->AddPolyline(pts.data(), static_cast<int>(pts.size()), col::kTrail, 0, WholePixels(2.f * sc));
  }
  if (o.show_reference) {
    if (!scene.reference_behind.empty()) {
      auto pts = ThinPolyline(ToScreen(v, scene.reference_behind), 1.f);
      SimplifyPolyline(&pts, 0.5f);
      AddDashedPolyline(dl, pts.data(), static_cast<int>(pts.size()), col::kRefBehind, WholePixels(1.5f * sc),
                        6.f * sc, 5.f * sc);
    }
    const auto ahead = ToScreen(v, scene.reference_ahead);
    AddDashedPolyline(dl, ahead.data(), static_cast<int>(ahead.size()), col::kRefAhead, WholePixels(2.f * sc),
                      8.f * sc, 5.f * sc);
  }
  DrawObstacles(dl, v, scene.obstacles, scene.obstacle_present);
  // The obstacle tool: the selected obstacle, and the one being drawn.
  if (ui.obstacle_tool != ObstacleTool::kNone && ui.selected_obstacle >= 0 &&
      ui.selected_obstacle < static_cast<int>(scene.obstacles.size()))
    DrawObstacle(dl, v, scene.obstacles[ui.selected_obstacle], 0, col::kHover, 2.5f * sc);
  if (ui.drag == DragKind::kNewObstacle)
    DrawObstacle(dl, v,
                 ObstacleFromDrag(
                     ui.obstacle_tool == ObstacleTool::kBox ? Obstacle::Type::kBox : Obstacle::Type::kCircle,
                     ui.obstacle_anchor, ui.obstacle_cursor),
                 IM_COL32(120, 110, 100, 120), col::kHover, 2.f * sc);
  if (scene.target) {
    const ImVec2 p = ToIm(v.to_screen(*scene.target));
    const float r = 9.f * sc;
    // Off screen (or under a panel): a marker on the view's edge pointing at it, with its distance.
    Eigen::Vector2d alo, ahi;
    ViewArea(ui, &alo, &ahi);
    const Eigen::Vector2d ps = v.to_screen(*scene.target);
    if (const auto m = EdgeMarker(ps, alo, ahi, 18. * sc)) {
      const Eigen::Vector2d dir = (ps - *m).normalized(), nrm(-dir.y(), dir.x());
      const Eigen::Vector2d tip = *m + 10. * sc * dir, b0 = *m - 6. * sc * dir + 7. * sc * nrm,
                            b1 = *m - 6. * sc * dir - 7. * sc * nrm;
      dl->AddTriangleFilled(ToIm(tip), ToIm(b0), ToIm(b1), col::kTarget);
      const double dist = (*scene.target - s.head_pose().head<2>()).norm();
      char label[32];
      std::snprintf(label, sizeof label, "target %.1f m", dist);
      const ImVec2 ts = ImGui::CalcTextSize(label);
      const Eigen::Vector2d at = *m - (14. * sc + 0.5 * ts.x) * dir;
      dl->AddText(ImVec2(static_cast<float>(at.x()) - 0.5f * ts.x, static_cast<float>(at.y()) - 0.5f * ts.y),
                  col::kTarget, label);
    }
    dl->AddCircle(p, r, col::kTarget, 0, 2.f);
    dl->AddLine(ImVec2(p.x - 1.6f * r, p.y), ImVec2(p.x + 1.6f * r, p.y), col::kTarget, 1.5f);
    dl->AddLine(ImVec2(p.x, p.y - 1.6f * r), ImVec2(p.x, p.y + 1.6f * r), col::kTarget, 1.5f);
  }
  DrawSnake(dl, v, scene.body, scene.fault, ui.hovered_joint, false, scene.in_contact, scene.known);
  // The estimate over the truth, translucent: where they differ the ghost stands out.
  if (scene.ghost) DrawSnake(dl, v, *scene.ghost, scene.fault, ui.hovered_joint, true);
  if (scene.drag) {  // the drag's spring: grabbed point → cursor
    const ImVec2 a = ToIm(v.to_screen(scene.drag->first)), b = ToIm(v.to_screen(scene.drag->second));
    dl->AddLine(a, b, col::kDrag, 2.f * sc);
    dl->AddCircleFilled(a, 4.f * sc, col::kDrag);
    dl->AddCircle(b, 6.f * sc, col::kDrag, 0, 2.f * sc);
  }
  for (const auto& [from, to] : scene.friction)
    AddArrow(dl, ToIm(v.to_screen(from)), ToIm(v.to_screen(to)), col::kFriction, 2.f, 8.f * sc);
  if (scene.reference_pose) {
    const Eigen::Vector3d& w = *scene.reference_pose;
    const Eigen::Vector2d e(std::cos(w(2)), std::sin(w(2)));
    const ImVec2 p = ToIm(v.to_screen(w.head<2>()));
    const ImVec2 q = ToIm(v.to_screen(w.head<2>()) + 34. * sc * Eigen::Vector2d(e.x(), -e.y()));
    dl->AddCircleFilled(p, 4.f * sc, col::kRefAhead);
    AddArrow(dl, p, q, col::kRefAhead, 2.5f * sc, 11.f * sc);
  }
  Eigen::Vector2d lo, hi;
  ViewArea(ui, &lo, &hi);
  // The legend of the failure marks, once a mode beyond the paper's free joint is in view (the free joint's
  // red cross is the one every earlier picture shows).
  if (std::any_of(scene.fault.begin(), scene.fault.end(), [](int c) { return c > 1; }))
    DrawFaultLegend(dl,
                    ImVec2(static_cast<float>(lo.x()) + 12.f * sc, static_cast<float>(lo.y()) + 12.f * sc),
                    scene.fault, sc);
  DrawScaleBar(dl, v, ImVec2(static_cast<float>(lo.x()) + 20.f * sc, static_cast<float>(hi.y()) - 22.f * sc),
               sc);
}

}  // namespace snakesim::ui
