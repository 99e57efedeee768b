// The fault detector's declarations as session events (session/diagnosis_events.h, issue 23's "the detection
// appears as an event in the log, a marker on the plots and on the timeline"): one event per declaration with
// its delay after the onset, false alarms told apart, dropped and made again by a resume, logged by the loop.
#include <gtest/gtest.h>

#include <cmath>

#include "io/assets.h"
#include "io/scenario_file.h"
#include "session/diagnosis_events.h"
#include "session/loop.h"
#include "session/requests.h"
#include "session/session.h"
#include "session/timeline.h"

namespace snakesim {
namespace {

TraceRow EventRow(double t, std::vector<int> fault, std::vector<bool> known) {
  TraceRow r;
  r.t = t;
  r.fault = fault;
  r.known = known;
  r.known_mode.assign(fault.size(), 0);
  for (std::size_t j = 0; j < known.size(); ++j)
    if (known[j]) r.known_mode[j] = 1;
  return r;
}

TEST(DiagnosisEvents, ADeclarationIsAnEventWithItsDelayAndAFalseAlarmIsToldApart) {
  DiagnosisEvents ev;
  ev.clear(3);
  ev.add(EventRow(0.0, {0, 0, 0}, {false, false, false}));
  ev.add(EventRow(0.1, {0, 1, 0}, {false, false, false}));  // joint 2 fails
  ev.add(EventRow(0.2, {0, 1, 0}, {false, false, false}));
  ev.add(EventRow(0.3, {0, 1, 0}, {false, true, false}));  // declared 0.2 s later
  ev.add(EventRow(0.4, {0, 1, 0}, {false, true, true}));   // joint 3 declared: it has not failed
  ev.add(EventRow(0.5, {0, 1, 0}, {false, true, true}));   // still declared: no new event
  ASSERT_EQ(ev.events().size(), 2u);
  EXPECT_EQ(ev.events()[0].joint, 1);
  EXPECT_FALSE(ev.events()[0].false_alarm);
  EXPECT_NEAR(ev.events()[0].delay, 0.2, 1e-12);
  EXPECT_EQ(ev.events()[0].mode, 1);
  EXPECT_EQ(ev.events()[1].joint, 2);
  EXPECT_TRUE(ev.events()[1].false_alarm);
  EXPECT_TRUE(std::isnan(ev.events()[1].delay));
  // A resume continuing after t = 0.3: the false alarm at 0.4 is gone; joint 3 is not declared at 0.3, so a
  // declaration at 0.4 in the resumed run is an event again.
  ev.truncate_to(EventRow(0.3, {0, 1, 0}, {false, true, false}));
  ASSERT_EQ(ev.events().size(), 1u);
  ev.add(EventRow(0.4, {0, 1, 0}, {false, true, true}));
  EXPECT_EQ(ev.events().size(), 2u);
}

TEST(DiagnosisEvents, TheResidualDetectorsDeclarationIsLoggedAndSurvivesAResume) {
  Scenario sc = LoadScenario(ResolveScenarioPath("case2_right_turn"));
  sc.plant.type = PlantType::kModel;
  sc.diagnosis.detector = DetectorKind::kResidual;
  FailureSpec f;  // joint 5 free at t = 1 s
  f.joint = 4;
  f.at = 1.;
  sc.failures = {f};
  Session s(sc);
  FrontEnd ui;
  RequestQueue q;
  while (s.sim().time() < 2. - 1e-9) ASSERT_TRUE(s.step());
  ASSERT_EQ(s.diagnosis_events().size(), 1u);
  const DiagnosisEvent e = s.diagnosis_events()[0];
  EXPECT_EQ(e.joint, 4);
  EXPECT_FALSE(e.false_alarm);
  EXPECT_GT(e.delay, 0.);
  EXPECT_LT(e.delay, 1.);
  EXPECT_NEAR(e.t - e.delay, 1., 1e-9) << "the onset is the failure's time";
  ui.run.playing = false;
  AdvanceFrame(ui, s, q, 0.01, 0.05);
  bool logged = false;
  for (const FrontEnd::Message& m : ui.messages)
    logged |= m.text.rfind("detector: joint 5 declared free", 0) == 0;
  EXPECT_TRUE(logged);
  // Resume from before the declaration: the event goes, and the resumed run makes it again, the same.
  q.post(ResumeFrom{RecordRowAtTime(s, 1.0)});
  ApplyRequests(s, q);
  EXPECT_TRUE(s.diagnosis_events().empty());
  while (s.sim().time() < 2. - 1e-9) ASSERT_TRUE(s.step());
  ASSERT_EQ(s.diagnosis_events().size(), 1u);
  EXPECT_EQ(s.diagnosis_events()[0].t, e.t);
  // A run with the oracle has none (it is told at the failure).
  sc.diagnosis.detector = DetectorKind::kOracle;
  Session o(sc);
  while (o.sim().time() < 2. - 1e-9) ASSERT_TRUE(o.step());
  EXPECT_TRUE(o.diagnosis_events().empty());
}

}  // namespace
}  // namespace snakesim
