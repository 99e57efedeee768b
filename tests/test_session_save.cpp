// File -> Save scenario (session/scenario_snapshot.h): the failures a session applied (the scenario's, the
// schedule's, live ones) as intervals at the times they acted, and a saved session — a scripted reference, a
// live failure at t = 2 s, an obstacle added live — replayed from its file by a fresh Simulation gives the
// session's trace to the last bit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "io/scenario_file.h"
#include "io/trace_csv.h"
#include "session/requests.h"
#include "session/scenario_snapshot.h"
#include "session/session.h"
#include "sim/simulation.h"
#include "tests/test_support.h"

namespace snakesim {
namespace {

void SaveApply(Session& s, Request r) {
  RequestQueue q;
  q.post(std::move(r));
  ApplyRequests(s, q);
}

void SaveStepTo(Session& s, double t) {
  while (s.sim().time() < t - 1e-9) ASSERT_TRUE(s.step()) << s.sim().divergence_message();
}

TEST(SessionSave, FailuresAreTheIntervalsTheSessionApplied) {
  Scenario sc = LoadScenario(ResolveScenarioPath("peg_field"));
  sc.failures = {{5, 0.5, std::numeric_limits<double>::infinity()}};  // the scenario's own
  Session s(sc);
  SaveApply(s, ScheduleFailure{2, 1.0, true});
  SaveStepTo(s, 1.5);
  SaveApply(s, SetJointFailed{5, false});  // repairs the scenario's failure at 1.5 s
  SaveStepTo(s, 2.0);
  SaveApply(s, ToggleJoint{2});  // repairs the scheduled one at 2.0 s
  SaveStepTo(s, 2.5);
  SaveApply(s, ToggleJoint{7});  // fails joint 8 from 2.5 s on
  SaveStepTo(s, 3.0);
  const std::vector<FailureSpec> f = SessionFailures(s);
  ASSERT_EQ(f.size(), 3u);
  EXPECT_EQ(f[0].joint, 2);
  EXPECT_NEAR(f[0].at, 1.0, 1e-12);
  EXPECT_NEAR(f[0].until, 2.0, 1e-12);
  EXPECT_EQ(f[1].joint, 5);
  EXPECT_EQ(f[1].at, 0.5);
  EXPECT_NEAR(f[1].until, 1.5, 1e-12);
  EXPECT_EQ(f[2].joint, 7);
  EXPECT_NEAR(f[2].at, 2.5, 1e-12);
  EXPECT_TRUE(std::isinf(f[2].until));
}

// Saves s, loads the file and runs it with a fresh Simulation for s's steps; every row must equal s's record.
void SaveExpectReplay(const Session& s, const std::string& dir) {
  const std::string m = SaveSessionScenario(s, dir);
  ASSERT_EQ(m.rfind("saved the scenario as ", 0), 0u) << m;
  std::string path = m.substr(std::strlen("saved the scenario as "));
  path = path.substr(0, path.find(';'));
  ASSERT_TRUE(std::filesystem::path(path).is_absolute()) << path;
  ASSERT_TRUE(std::filesystem::exists(path)) << path;
  const Scenario loaded = LoadScenario(path);
  EXPECT_EQ(loaded.plant.world.obstacles.size(), s.scenario().plant.world.obstacles.size());
  Simulation sim(loaded);
  const int w = TraceWidth(s.scenario().robot.n);
  std::vector<double> a(w), b(w);
  long differing = 0, first = -1, compared = 0;
  for (long j = s.first_row(); j < s.rows(); ++j) {  // row j of the record is of control step `step`
    long step = -1;
    ASSERT_TRUE(s.read_record(j, a.data(), &step));
    while (sim.steps() <= step) ASSERT_TRUE(sim.step()) << sim.divergence_message();
    TraceValues(sim.last_row(), b.data());
    ++compared;
    if (std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) != 0) {
      ++differing;
      if (first < 0) first = j;
    }
  }
  EXPECT_GT(compared, 0);
  EXPECT_EQ(differing, 0) << "rows differ from row " << first << " of " << s.rows();
}

TEST(SessionSave, ASavedSessionReplaysItsTraceBitForBit) {
  // The peg field (a scripted straight reference through eight pegs, self-collision on), a circle added
  // live before the start where the body sweeps, and joint 4 failed live at t = 2 s.
  const Scenario sc = LoadScenario(ResolveScenarioPath("peg_field"));
  Session s(sc);
  Obstacle o;
  o.type = Obstacle::Type::kCircle;
  o.x = 0.25;
  o.y = -0.1;
  o.r = 0.04;
  SaveApply(s, AddObstacle{o});
  SaveStepTo(s, 2.0);
  SaveApply(s, SetJointFailed{3, true});
  SaveStepTo(s, 8.0);
  EXPECT_GT(s.metrics().get("contact_time"), 0.5) << "the run touched the obstacles";
  const std::vector<FailureSpec> f = SessionFailures(s);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].joint, 3);
  EXPECT_EQ(f[0].at, 2.0);
  SaveExpectReplay(s, test::TempDir("session_save"));
}

// An obstacle added at t = 1 s on the path the body reaches later: saved as present from t = 0, the same
// run, since nothing was at its place before it came (the file cannot say when it appeared).
TEST(SessionSave, AnObstacleAddedMidRunBeforeTheBodyGetsThereReplaysToo) {
  const Scenario sc = LoadScenario(ResolveScenarioPath("peg_field"));
  Session s(sc);
  SaveStepTo(s, 1.0);
  Obstacle o;
  o.type = Obstacle::Type::kCircle;
  o.x = 0.7;
  o.y = 0.0;
  o.r = 0.04;
  SaveApply(s, AddObstacle{o});
  SaveStepTo(s, 10.0);
  // The body reaches the peg after it was added (else the test would say nothing about obstacles).
  EXPECT_GT(s.metrics().get("contact_time"), 0.1);
  SaveExpectReplay(s, test::TempDir("session_save_mid"));
}

}  // namespace
}  // namespace snakesim
