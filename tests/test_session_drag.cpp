// Dragging the robot (sim/perturbation.h, session/requests.h SetDrag / ReleaseDrag): the dragged link moves
// towards the target, the run recovers after the release (the controller keeps working), the energy check
// counts the drag's work, the model plant refuses it, the timeline's resimulation reproduces drags to the
// last bit, the scripts' `drag K X Y [for S]` verb, and the Ctrl + drag pick (session/commands.h).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "io/input_error.h"
#include "io/scenario_file.h"
#include "io/trace_csv.h"
#include "session/commands.h"
#include "session/registry.h"
#include "session/requests.h"
#include "session/scene.h"
#include "session/script.h"
#include "session/session.h"
#include "sim/box2d_plant.h"
#include "tests/test_support.h"

namespace snakesim {
namespace {

// The centre of link i (0-based) now [m].
Eigen::Vector2d DragLinkCentre(const Session& s, int i) {
  const SnakeGeometry g = SnakeGeometryOf(s.scenario().robot, s.sim().true_state());
  return 0.5 * (g.links[i].tail + g.links[i].head);
}

// ‖p_h − p_h^r‖ of the last step [m].
double DragHeadError(const Session& s) {
  const TraceRow& r = s.sim().last_row();
  return (r.x.q.head<2>() - r.ref.w.head<2>()).norm();
}

std::vector<std::string> DragApply(Session& s, Request r) {
  RequestQueue q;
  q.post(std::move(r));
  return ApplyRequests(s, q);
}

void DragSteps(Session& s, int steps) {
  for (int k = 0; k < steps; ++k) ASSERT_TRUE(s.step()) << s.sim().divergence_message();
}

Perturbation DragAt(int link, const Eigen::Vector2d& target) {
  Perturbation p;
  p.link = link;
  p.target = target;
  return p;
}

TEST(SessionDrag, TheDraggedLinkMovesTowardsTheTargetAndTheRunRecovers) {
  const Scenario sc = test::Default();  // Box2D, operator reference at 0.1 m/s
  Session free_run(sc), dragged(sc);
  DragSteps(free_run, 2000);
  DragSteps(dragged, 2000);
  const double free_error = DragHeadError(free_run);
  // Pull link 2 0.3 m sideways (across the reference's direction) and hold the target still.
  const int link = 1;
  const Eigen::Vector2d start = DragLinkCentre(dragged, link), target = start + Eigen::Vector2d(0., 0.3);
  const std::vector<std::string> m = DragApply(dragged, SetDrag{DragAt(link, target)});
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0], "dragging link 2");
  ASSERT_TRUE(dragged.drag());
  DragSteps(dragged, 3000);  // 3 s of pulling
  DragSteps(free_run, 3000);
  const double before = (target - start).norm(), after = (target - DragLinkCentre(dragged, link)).norm();
  EXPECT_LT(after, 0.5 * before) << "the link did not move towards the target";
  EXPECT_GT((DragLinkCentre(dragged, link) - DragLinkCentre(free_run, link)).norm(), 0.1);
  const double dragged_error = DragHeadError(dragged);
  std::printf("[ drag       ] head error: %.4f m at t = 2 s; at t = 5 s %.4f m free, %.4f m dragged\n",
              free_error, DragHeadError(free_run), dragged_error);
  EXPECT_GT(dragged_error, DragHeadError(free_run) + 0.1) << "the drag did not disturb the tracking";
  // The scene draws the spring from the grabbed point to the target.
  const Scene scene = DescribeScene(dragged, SceneOptions{});
  ASSERT_TRUE(scene.drag);
  EXPECT_NEAR((scene.drag->first - DragLinkCentre(dragged, link)).norm(), 0., 1e-9);
  EXPECT_EQ(scene.drag->second, target);

  const std::vector<std::string> r = DragApply(dragged, ReleaseDrag{});
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0], "drag released");
  EXPECT_FALSE(dragged.drag());
  EXPECT_FALSE(DescribeScene(dragged, SceneOptions{}).drag);
  // 20 s after the release the controller has brought the head back to the reference.
  DragSteps(dragged, 20000);
  DragSteps(free_run, 20000);
  EXPECT_FALSE(dragged.sim().diverged());
  std::printf("[ drag       ] 20 s after the release: %.4f m free, %.4f m dragged\n", DragHeadError(free_run),
              DragHeadError(dragged));
  EXPECT_LT(DragHeadError(dragged), 0.3 * dragged_error);
  EXPECT_LT(DragHeadError(dragged), DragHeadError(free_run) + 0.03)
      << "free " << DragHeadError(free_run) << " m, after the drag " << DragHeadError(dragged) << " m";
}

TEST(SessionDrag, AHardPullIsNotTakenForADivergence) {
  // The drag's work enters the energy check: a stiff spring yanking the head 0.5 m does not trip it.
  Session s(test::Default());
  DragSteps(s, 500);
  Perturbation p = DragAt(0, DragLinkCentre(s, 0) + Eigen::Vector2d(0.5, 0.5));
  p.stiffness = 200.;
  p.damping = 1.;
  DragApply(s, SetDrag{p});
  DragSteps(s, 2000);
  EXPECT_FALSE(s.sim().diverged()) << s.sim().divergence_message();
  EXPECT_LT((DragLinkCentre(s, 0) - p.target).norm(), 0.2);
}

TEST(SessionDrag, TheModelPlantRefusesADragWithAMessage) {
  Scenario sc = test::Default();
  sc.plant.type = PlantType::kModel;
  Session s(sc);
  const std::vector<std::string> m = DragApply(s, SetDrag{DragAt(3, Eigen::Vector2d(0., 1.))});
  ASSERT_EQ(m.size(), 1u);
  EXPECT_TRUE(IsErrorMessage(m[0])) << m[0];
  EXPECT_NE(m[0].find("Box2D plant"), std::string::npos) << m[0];
  EXPECT_FALSE(s.drag());
  // And on Box2D a link out of range is refused too.
  Session b(test::Default());
  const std::vector<std::string> bad = DragApply(b, SetDrag{DragAt(10, Eigen::Vector2d(0., 1.))});
  ASSERT_EQ(bad.size(), 1u);
  EXPECT_NE(bad[0].find("link 11"), std::string::npos) << bad[0];
  EXPECT_FALSE(b.drag());
}

bool DragSameBits(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0;
}

struct DragEvent {
  long step;
  Request request;
};

void DragDrive(Session& s, const std::vector<DragEvent>& ev, long steps) {
  RequestQueue q;
  std::size_t next = 0;
  while (next < ev.size() && ev[next].step < s.sim().steps()) ++next;
  while (s.sim().steps() < steps) {
    for (; next < ev.size() && ev[next].step == s.sim().steps(); ++next) q.post(ev[next].request);
    if (!q.empty()) ApplyRequests(s, q);
    ASSERT_TRUE(s.step()) << s.sim().divergence_message();
  }
}

TEST(SessionDrag, TheTimelineResimulatesDragsBitForBit) {
  const Scenario sc = test::Default();
  Session probe(sc);
  // A drag whose target moves (as the cursor does), released, then another link grabbed.
  std::vector<DragEvent> ev;
  for (int k = 0; k < 20; ++k)
    ev.push_back({300 + 25L * k, SetDrag{DragAt(2, Eigen::Vector2d(0.2 + 0.01 * k, 0.25 - 0.005 * k))}});
  ev.push_back({900, ReleaseDrag{}});
  ev.push_back({1200, SetDrag{DragAt(7, Eigen::Vector2d(-0.6, -0.3))}});
  ev.push_back({1700, ReleaseDrag{}});
  Session a(sc, RegisteredReferences());
  DragDrive(a, ev, 2500);
  const long k0 = 1400;  // mid-way through the second drag
  const std::vector<std::string> m = DragApply(a, ResumeFrom{test::RowOfStep(a, k0)});
  ASSERT_EQ(a.sim().steps(), k0) << (m.empty() ? "" : m[0]);
  EXPECT_TRUE(a.drag()) << "the resimulated run is being dragged at that instant";
  Session b(sc, RegisteredReferences());
  DragDrive(b, ev, k0);
  EXPECT_TRUE(DragSameBits(a.sim().true_state().q, b.sim().true_state().q));
  EXPECT_TRUE(DragSameBits(a.sim().true_state().qd, b.sim().true_state().qd));
  DragDrive(a, ev, 2500);
  DragDrive(b, ev, 2500);
  EXPECT_TRUE(DragSameBits(a.sim().true_state().q, b.sim().true_state().q));
  ASSERT_EQ(a.rows(), b.rows());
  const int w = TraceWidth(sc.robot.n);
  std::vector<double> ra(w), rb(w);
  long differing = 0;
  for (long k = 0; k < a.rows(); ++k) {
    ASSERT_TRUE(a.read_record(k, ra.data()) && b.read_record(k, rb.data()));
    differing += std::memcmp(ra.data(), rb.data(), sizeof(double) * ra.size()) != 0;
  }
  EXPECT_EQ(differing, 0);
  // And the drag changed the run (against one without it).
  Session c(sc);
  DragDrive(c, {}, 2500);
  EXPECT_FALSE(DragSameBits(a.sim().true_state().q, c.sim().true_state().q));
}

TEST(SessionDrag, ScriptVerbDragsALinkForSomeSecondsThenReleases) {
  const Script sc = ParseScript("1 drag 3 0.4 0.2 for 1.5\n2 drag 100 200 300 400\n", "t.txt");
  ASSERT_EQ(sc.actions.size(), 3u);
  EXPECT_TRUE(IsLinkDrag(sc.actions[0]));
  EXPECT_FALSE(IsLinkDrag(sc.actions[1])) << "the mouse's drag X0 Y0 X1 Y1 keeps its meaning";
  EXPECT_EQ(sc.actions[2].verb, "release");
  EXPECT_DOUBLE_EQ(sc.actions[2].at, 2.5);
  EXPECT_THROW(ParseScript("1 drag 3 0.4 0.2 for\n", "t.txt"), InputError);
  EXPECT_THROW(ParseScript("1 drag 3 0.4 0.2 for -1\n", "t.txt"), InputError);
  EXPECT_THROW(ParseScript("1 drag 3 x 0.2\n", "t.txt"), InputError);

  Session s(test::Default());
  FrontEnd fe;
  RequestQueue q;
  ASSERT_TRUE(PlaySessionAction(sc.actions[0], sc.file, s, fe, q));
  ASSERT_EQ(q.items.size(), 1u);
  const SetDrag* d = std::get_if<SetDrag>(&q.items[0]);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->perturbation.link, 2);
  EXPECT_EQ(d->perturbation.target, Eigen::Vector2d(0.4, 0.2));
  ApplyRequests(s, q);
  EXPECT_TRUE(s.drag());
  ASSERT_TRUE(PlaySessionAction(sc.actions[2], sc.file, s, fe, q));
  ApplyRequests(s, q);
  EXPECT_FALSE(s.drag());
  const Script bad = ParseScript("1 drag 11 0 0\n", "t.txt");
  EXPECT_THROW(PlaySessionAction(bad.actions[0], bad.file, s, fe, q), InputError);
}

TEST(SessionDrag, CtrlDragGrabsTheLinkUnderTheCursorAtThatPoint) {
  Session s(test::Default());
  ViewTransform v;
  v.center = DragLinkCentre(s, 5);
  const SnakeGeometry g = SnakeGeometryOf(s.scenario().robot, s.sim().true_state());
  // A quarter of the way from link 6's tail to its head.
  const Eigen::Vector2d p = g.links[5].tail + 0.25 * (g.links[5].head - g.links[5].tail);
  RequestQueue q;
  ASSERT_TRUE(GrabLinkAt(v, s, v.to_screen(p), 10., q));
  ASSERT_EQ(q.items.size(), 1u);
  const Perturbation got = std::get<SetDrag>(q.items[0]).perturbation;
  EXPECT_EQ(got.link, 5);
  EXPECT_NEAR(got.local.x(), -0.5 * s.scenario().robot.l, 1e-9);
  ApplyRequests(s, q);
  ASSERT_TRUE(s.drag_point());
  EXPECT_NEAR((*s.drag_point() - p).norm(), 0., 1e-9);
  // Moving the cursor moves the target; away from the body nothing is grabbed.
  DragTo(v, s, v.to_screen(p + Eigen::Vector2d(0.1, 0.)), q);
  ApplyRequests(s, q);
  EXPECT_NEAR((s.drag()->target - p - Eigen::Vector2d(0.1, 0.)).norm(), 0., 1e-9);
  ReleaseDragAt(q);
  ApplyRequests(s, q);
  EXPECT_FALSE(s.drag());
  EXPECT_FALSE(GrabLinkAt(v, s, v.to_screen(p + Eigen::Vector2d(0., 1.)), 10., q));
  EXPECT_TRUE(q.empty());
}

}  // namespace
}  // namespace snakesim
