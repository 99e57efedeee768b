// The timeline (session/timeline.h, session/input_log.h): the record shows any past instant exactly, and
// "resume from here" rebuilds the run at that instant by resimulating its inputs, identical to the last bit
// to a fresh Session given the same inputs; and the head path's decimated polyline (session/history_path.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "io/scenario_file.h"
#include "io/trace_csv.h"
#include "session/history_path.h"
#include "session/record_history.h"
#include "session/registry.h"
#include "session/requests.h"
#include "session/scene.h"
#include "session/session.h"
#include "session/timeline.h"
#include "tests/test_support.h"

namespace snakesim {
namespace {

struct TimelineEvent {
  double at;  // [s]: applied before the first step at or after it
  Request request;
};

// Steps s until `steps` control steps are taken, applying each due event (from *next on) before a step.
void TimelineDrive(Session& s, const std::vector<TimelineEvent>& ev, std::size_t* next, long steps) {
  RequestQueue q;
  while (s.sim().steps() < steps) {
    for (; *next < ev.size() && ev[*next].at <= s.sim().time() + 1e-12; ++*next) q.post(ev[*next].request);
    if (!q.empty()) ApplyRequests(s, q);
    ASSERT_TRUE(s.step()) << s.sim().divergence_message();
  }
}

long TimelineStepsTo(const Session& s, double t) {
  return s.sim().steps() + std::lround((t - s.sim().time()) / s.control_dt());
}

bool TimelineSameBits(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0;
}

// A and B agree bit for bit: the state, the time, the last row and every row of the record.
void TimelineExpectIdentical(const Session& a, const Session& b) {
  EXPECT_EQ(a.sim().steps(), b.sim().steps());
  EXPECT_EQ(a.sim().time(), b.sim().time());
  EXPECT_TRUE(TimelineSameBits(a.sim().true_state().q, b.sim().true_state().q));
  EXPECT_TRUE(TimelineSameBits(a.sim().true_state().qd, b.sim().true_state().qd));
  EXPECT_TRUE(TimelineSameBits(a.sim().last_row().estimate.q, b.sim().last_row().estimate.q));
  EXPECT_TRUE(TimelineSameBits(a.sim().last_row().tau, b.sim().last_row().tau));
  ASSERT_EQ(a.rows(), b.rows());
  const int w = TraceWidth(a.scenario().robot.n);
  std::vector<double> ra(w), rb(w);
  long differing = 0;
  for (long k = 0; k < a.rows(); ++k) {
    ASSERT_TRUE(a.read_record(k, ra.data()) && b.read_record(k, rb.data()));
    differing += std::memcmp(ra.data(), rb.data(), sizeof(double) * ra.size()) != 0;
  }
  EXPECT_EQ(differing, 0) << "rows of the record differ";
  EXPECT_EQ(a.metrics().get("max_err_pos"), b.metrics().get("max_err_pos"));
}

ControllerGains TimelineScaled(const Session& s, double f) {
  ControllerGains g = s.gains();
  g.K_w1 *= f;
  g.K_w2 *= f;
  return g;
}

// Runs to t_end with `before`, goes back to t0, resumes, and runs to t1 with `after`; a fresh Session fed
// `before` up to the same step and then `after` must be the same to the last bit.
void TimelineCheckResume(const Scenario& sc, const std::vector<TimelineEvent>& before, double t_end,
                         double t0, const std::vector<TimelineEvent>& after, double t1) {
  Session a(sc, RegisteredReferences());
  std::size_t next = 0;
  TimelineDrive(a, before, &next, TimelineStepsTo(a, t_end));
  // The instant t0 from the record: its row j0 is the state after k0 steps.
  const long j0 = RecordRowAtTime(a, t0);
  const std::optional<TraceRow> shown = RecordedRow(a, j0);
  ASSERT_TRUE(shown);
  EXPECT_LE(shown->t, t0 + 1e-12);
  EXPECT_GT(shown->t, t0 - 0.011);
  std::vector<double> values(TraceWidth(sc.robot.n));
  long k0 = -1;
  ASSERT_TRUE(a.read_record(j0, values.data(), &k0));
  RequestQueue q;
  q.post(ResumeFrom{j0});
  const std::vector<std::string> m = ApplyRequests(a, q);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_NE(m[0].find("resumed from"), std::string::npos) << m[0];
  EXPECT_EQ(a.sim().steps(), k0);
  EXPECT_EQ(a.sim().time(), shown->t);
  EXPECT_TRUE(TimelineSameBits(a.sim().true_state().q, shown->x.q)) << "the resumed state is the record's";
  EXPECT_TRUE(TimelineSameBits(a.sim().true_state().qd, shown->x.qd));
  EXPECT_EQ(a.rows(), j0) << "the record keeps the rows before the instant resumed";

  Session b(sc, RegisteredReferences());
  std::size_t next_b = 0;
  TimelineDrive(b, before, &next_b, k0);
  TimelineExpectIdentical(a, b);
  // Then the same inputs after the resume, on both.
  std::size_t na = 0, nb = 0;
  TimelineDrive(a, after, &na, TimelineStepsTo(a, t1));
  TimelineDrive(b, after, &nb, TimelineStepsTo(b, t1));
  TimelineExpectIdentical(a, b);
}

TEST(SessionTimeline, ResumeAfterGainsFailuresAndSteeringEqualsAFreshRunBitForBit) {
  const Scenario sc = test::Default();  // Box2D, operator reference
  Session probe(sc);
  const ControllerGains g = TimelineScaled(probe, 1.5);
  const std::vector<TimelineEvent> before = {
      {0.5, SetGains{g}},
      {1.0, ToggleJoint{3}},
      {1.5, SetOperatorCommand{{0.05, 0.3}}},
      {2.0, SetTarget{Eigen::Vector2d(1.0, 0.6)}},
      {2.5, ScheduleFailure{5, 4.0, true}},
      {3.0, SetControlPeriod{0.002}},
      {3.5, ToggleJoint{3}},
      {4.5, ClearTarget{}},
  };
  const std::vector<TimelineEvent> after = {
      {0., SetJointFailed{1, true}},
      {0., SetOperatorCommand{{0.08, -0.1}}},
  };
  // Back to before most of the inputs, and to after all of them (a schedule that fired, a new period).
  TimelineCheckResume(sc, before, 5.0, 2.2, after, 3.0);
  TimelineCheckResume(sc, before, 5.0, 4.6, after, 5.5);
}

// Issue 22's failure modes through a resume (issue 25's keyframes): a scenario's frozen sensor (the entry a
// keyframe points at), a weak joint toggled live, a lock that releases, an intermittent joint; on both plants
// (a Box2D world with a weld resumes from the keyframe before the lock).
TEST(SessionTimeline, ResumeWithFailureModesEqualsAFreshRunBitForBit) {
  for (const PlantType plant : {PlantType::kBox2d, PlantType::kModel}) {
    Scenario sc = test::Default();
    sc.plant.type = plant;
    FailureSpec frozen;
    frozen.joint = 2, frozen.at = 0.8, frozen.mode = FailureMode::kSensorFrozen;
    sc.failures.push_back(frozen);
    FailureSpec weak, lock, flicker;
    weak.mode = FailureMode::kWeak, weak.torque_scale = 0.4;
    lock.mode = FailureMode::kLocked, lock.release = true, lock.release_after = 0.7;
    flicker.mode = FailureMode::kIntermittent, flicker.on = 0.3, flicker.off = 0.4;
    const std::vector<TimelineEvent> before = {
        {0.5, ToggleJoint{4, weak}},
        {1.2, ScheduleFailure{6, 1.6, true, lock}},
        {2.1, SetJointFailed{1, true, flicker}},
    };
    const std::vector<TimelineEvent> after = {{0., ToggleJoint{4, weak}}};
    TimelineCheckResume(sc, before, 3.0, 1.9, after, 2.6);  // the lock on: no keyframe since 1.6 s on Box2D
    TimelineCheckResume(sc, before, 3.0, 2.7, after, 3.2);  // after its release
  }
}

TEST(SessionTimeline, ResumeWithTheEkfAndItsNoiseEqualsAFreshRun) {
  // The EKF and the seeded measurement noise: the resimulation draws the same numbers.
  Scenario sc = LoadScenario(ResolveScenarioPath("case1_right_turn"));
  const std::vector<TimelineEvent> before = {
      {0.3, ToggleJoint{4}},
      {0.8, UseOperator{{0.05, 0.2}}},
      {1.2, UseScripted{0}},
  };
  const std::vector<TimelineEvent> after = {{0., ToggleJoint{2}}};
  TimelineCheckResume(sc, before, 1.6, 1.0, after, 1.5);
}

TEST(SessionTimeline, ResumeAfterAResetReplaysWhatTheResetCarriedOver) {
  // Gains set live and a schedule survive R; the log's prologue gives them to the resimulation.
  const Scenario sc = test::Default();
  Session a(sc, RegisteredReferences());
  RequestQueue q;
  q.post(SetGains{TimelineScaled(a, 0.7)});
  q.post(ScheduleFailure{2, 0.4, true});
  ApplyRequests(a, q);
  for (int k = 0; k < 300; ++k) a.step();
  q.post(ResetRun{});
  ApplyRequests(a, q);
  EXPECT_EQ(a.input_log().prologue.size(), 2u);
  for (int k = 0; k < 600; ++k) a.step();
  q.post(ToggleJoint{6});
  ApplyRequests(a, q);
  for (int k = 0; k < 600; ++k) a.step();
  q.post(ResumeFrom{RecordRowAtTime(a, 0.9)});  // the row of step 900 (t = 0.9 s)
  ApplyRequests(a, q);
  ASSERT_EQ(a.sim().steps(), 900);

  Session b(sc, RegisteredReferences());
  q.post(SetGains{TimelineScaled(b, 0.7)});
  q.post(ScheduleFailure{2, 0.4, true});
  ApplyRequests(b, q);
  for (int k = 0; k < 600; ++k) b.step();
  q.post(ToggleJoint{6});
  ApplyRequests(b, q);
  for (int k = 0; k < 300; ++k) b.step();
  TimelineExpectIdentical(a, b);
  EXPECT_TRUE(a.joint_failed(2));
  EXPECT_TRUE(a.joint_failed(6));
}

TEST(SessionTimeline, ScrubbingMovesTheCursorOverTheRecordAndBackToLive) {
  Session s(test::Default());
  for (int k = 0; k < 2000; ++k) s.step();  // t = 2 s
  TimelineCursor c;
  SyncTimeline(c, s);
  EXPECT_TRUE(c.live());
  ScrubBy(c, s, -0.5);
  ASSERT_FALSE(c.live());
  EXPECT_NEAR(c.shown->t, 1.5, 1e-9);
  EXPECT_EQ(c.row, 150);  // a row every 10 ms (SessionOptions::record_period)
  ScrubBy(c, s, -10.);
  EXPECT_EQ(c.row, 0);
  EXPECT_EQ(c.shown->t, 0.);
  ScrubBy(c, s, 0.25);
  EXPECT_EQ(c.row, 25);
  // The row read back is the one the step wrote.
  std::vector<double> v(TraceWidth(s.scenario().robot.n));
  long step = -1;
  ASSERT_TRUE(s.read_record(25, v.data(), &step));
  EXPECT_EQ(v[1], c.shown->x.q(0));
  EXPECT_EQ(step, 250);
  ScrubBy(c, s, 100.);
  EXPECT_TRUE(c.live());
  // A reset under a scrubbed cursor goes back to live.
  ScrubBy(c, s, -1.);
  ASSERT_FALSE(c.live());
  s.reset();
  SyncTimeline(c, s);
  EXPECT_TRUE(c.live());
}

TEST(DecimatedPath, KeepsAFewPointsWithinTheToleranceAndFollowsTheHistoryIncrementally) {
  History h;
  h.sample_period = 0.;
  h.capacity = 20000;
  h.clear(1);
  TraceRow row;
  row.x.q = Eigen::VectorXd::Zero(4);
  row.ref.w.setZero();
  row.tau = Eigen::VectorXd::Zero(1);
  DecimatedPath p;
  const double tol = 0.01;
  long looked = 0;
  for (int k = 0; k < 50000; ++k) {  // a slow circle of radius 1 m; the history drops its oldest half twice
    row.t = 0.01 * k;
    row.x.q(0) = std::cos(0.002 * k);
    row.x.q(1) = std::sin(0.002 * k);
    h.add(row);
    if (k % 50 == 0) {
      p.update(h, &History::x_h, &History::y_h, row.t - 30., row.t, tol);
      ++looked;
    }
  }
  p.update(h, &History::x_h, &History::y_h, row.t - 30., row.t, tol);
  EXPECT_LE(p.rebuilds(), 4) << "appended incrementally, not rebuilt per frame";
  // 30 s of the circle (3000 samples 2 mm apart: 6 m of arc) at 1 cm: about 6 m / (1 cm + 2 mm) = 500 points.
  EXPECT_LT(p.xs().size(), 600u);
  EXPECT_GT(p.xs().size(), 400u);
  // Every sample of the window is within tol of a kept point (the decimation's promise).
  const std::size_t i0 = h.first_at_or_after(row.t - 30.);
  double worst = 0.;
  for (std::size_t i = i0; i < h.size(); ++i) {
    double best = 1e9;
    for (std::size_t j = 0; j < p.xs().size(); ++j)
      best = std::min(best, std::hypot(h.x_h[i] - p.xs()[j], h.y_h[i] - p.ys()[j]));
    worst = std::max(worst, best);
  }
  EXPECT_LE(worst, tol + 1e-12);
  // The newest sample closes it; a scrub back shows the path up to then only.
  EXPECT_EQ(p.xs().back(), h.x_h.back());
  p.update(h, &History::x_h, &History::y_h, row.t - 40., row.t - 10., tol);
  const std::size_t last =
      static_cast<std::size_t>(std::upper_bound(h.t.begin(), h.t.end(), row.t - 10.) - h.t.begin()) - 1;
  EXPECT_EQ(p.xs().back(), h.x_h[last]);
  // A zoom 4× out rebuilds once, with fewer points.
  const long r = p.rebuilds();
  const std::size_t before = p.xs().size();
  p.update(h, &History::x_h, &History::y_h, row.t - 40., row.t - 10., 4. * tol);
  EXPECT_EQ(p.rebuilds(), r + 1);
  EXPECT_LT(p.xs().size(), before);
}

// Scrubbed back beyond what the live history keeps, the plots and the trail come from the record (the
// spool): a history of 1000 samples (10 s) over a 40 s run keeps only the last 5-10 s.
TEST(RecordHistory, AnInstantOlderThanTheLiveHistoryIsReadFromTheRecord) {
  Session s(test::Default());
  s.set_history_capacity(1000);
  for (int k = 0; k < 40000; ++k) ASSERT_TRUE(s.step());  // t = 40 s
  ASSERT_GT(s.history().dropped, 0u);
  ASSERT_GT(s.history().t.front(), 25.);
  TimelineCursor c;
  ScrubBy(c, s, -28.);  // t = 12 s: long gone from the live history
  ASSERT_FALSE(c.live());
  ASSERT_NEAR(c.shown->t, 12., 1e-9);
  EXPECT_EQ(s.history().first_at_or_after(c.shown->t - 30.), 0u);
  EXPECT_EQ(s.history().t.front() > c.shown->t, true) << "the live history has nothing to draw there";

  ShownHistory shown;
  shown.update(c, s, 5., 2.);
  ASSERT_TRUE(shown.from_record());
  const History& h = shown.get(s);
  // The window [7, 14] s at the history's 10 ms: about 700 samples, each the record's row at its time.
  ASSERT_GT(h.size(), 690u);
  ASSERT_LT(h.size(), 710u);
  EXPECT_GE(h.t.front(), 7. - 1e-9);
  EXPECT_LT(h.t.front(), 7. + 0.01);
  EXPECT_LE(h.t.back(), 14. + 1e-9);
  EXPECT_GT(h.t.back(), 14. - 0.011);
  EXPECT_EQ(h.tau.size(), static_cast<std::size_t>(s.scenario().robot.n - 1));
  for (std::size_t i = 0; i < h.size(); i += 97) {
    const long k = RecordRowAtTime(s, h.t[i]);
    const std::optional<TraceRow> r = RecordedRow(s, k);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->t, h.t[i]);
    EXPECT_EQ(r->x.q(0), h.x_h[i]);
    EXPECT_EQ(r->x.q(1), h.y_h[i]);
    EXPECT_EQ(r->ref.w(0), h.xr[i]);
    EXPECT_EQ(r->V, h.V[i]);
    EXPECT_EQ(r->tau(3), h.tau[3][i]);
    if (i > 0) {
      EXPECT_NEAR(h.t[i] - h.t[i - 1], 0.01, 1e-9);
    }
  }
  // The viewport's trail from it: the last 5 s up to the instant shown, not after it.
  SceneOptions so;
  so.trail_seconds = 5.;
  so.at = &*c.shown;
  so.history = &h;
  const Scene scene = DescribeScene(s, so);
  ASSERT_GT(scene.trail.size(), 400u);
  const std::size_t end = h.first_at_or_after(c.shown->t + 1e-9);
  EXPECT_EQ(scene.trail.back().x(), h.x_h[end - 1]);
  EXPECT_LE(h.t[end - 1], c.shown->t);
  EXPECT_FALSE(scene.reference_ahead.empty());  // the reference after the instant, as recorded
  so.history = nullptr;
  EXPECT_TRUE(DescribeScene(s, so).trail.empty()) << "without the record the trail was empty";

  // Kept between frames: read again only when the instant or the window changes; live again: the live one.
  const long reads = shown.reads();
  shown.update(c, s, 5., 2.);
  EXPECT_EQ(shown.reads(), reads);
  ScrubBy(c, s, 1.);
  shown.update(c, s, 5., 2.);
  EXPECT_EQ(shown.reads(), reads + 1);
  EXPECT_NEAR(shown.get(s).t.back(), 15., 0.011);
  ScrubBy(c, s, s.history().t.front() + 6. - c.shown->t);  // within the live history, 5 s behind included
  ASSERT_FALSE(c.live());
  shown.update(c, s, 5., 2.);
  EXPECT_FALSE(shown.from_record());
  EXPECT_EQ(&shown.get(s), &s.history());
  {  // the live history's trail ends at the instant shown too, not at the live run's head
    SceneOptions live_so;
    live_so.trail_seconds = 5.;
    live_so.at = &*c.shown;
    live_so.history = &shown.get(s);
    const Scene sc = DescribeScene(s, live_so);
    const History& lh = s.history();
    const std::size_t e = lh.first_at_or_after(c.shown->t + 1e-9);
    ASSERT_FALSE(sc.trail.empty());
    ASSERT_GT(e, 0u);
    EXPECT_EQ(sc.trail.back().x(), lh.x_h[e - 1]);
    EXPECT_LT(e, lh.size()) << "the history goes on after the instant shown";
  }
  ScrubBy(c, s, 100.);
  ASSERT_TRUE(c.live());
  shown.update(c, s, 5., 2.);
  EXPECT_FALSE(shown.from_record());
}

}  // namespace
}  // namespace snakesim
