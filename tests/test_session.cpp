// The session (session/session.h, session/requests.h): a scheduled failure fires at its time, exports match
// `snakesim run`, edits of the plant, friction or scenario reset the run, the scripted references follow a
// switch of scenario, and a rebuild with a new n resizes everything.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "io/scenario_file.h"
#include "io/trace_csv.h"
#include "session/commands.h"
#include "session/registry.h"
#include "session/requests.h"
#include "session/session.h"
#include "tests/test_support.h"

namespace snakesim {
namespace {

using test::Default;

TEST(Session, ScheduledFailureFiresAtItsTime) {
  Session s(Default());
  RequestQueue q;
  q.post(ScheduleFailure{6, 0.05, true});
  ApplyRequests(s, q);
  while (s.sim().time() < 0.049) ASSERT_TRUE(s.step());
  EXPECT_FALSE(s.sim().failed()[6]);
  ASSERT_TRUE(s.step());
  ASSERT_TRUE(s.step());
  EXPECT_TRUE(s.sim().failed()[6]);
  EXPECT_TRUE(s.schedule()[0].done);
}

TEST(Session, ExportWritesTheRunFormats) {
  SessionOptions every_step;
  every_step.record_period = 0.;  // the record keeps every control step (by default one per 10 ms)
  Session s(Default(), {}, every_step);
  for (int k = 0; k < 50; ++k) ASSERT_TRUE(s.step());
  const std::string dir = std::string(SNAKESIM_BINARY_DIR) + "/test_ui_export";
  std::filesystem::remove_all(dir);
  RequestQueue q;
  q.post(ExportSession{dir});
  const std::vector<std::string> msg = ApplyRequests(s, q);
  ASSERT_EQ(msg.size(), 1u);
  EXPECT_NE(msg[0].find("exported"), std::string::npos) << msg[0];
  std::ifstream in(dir + "/trace.csv");
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  EXPECT_EQ(line + "\n", TraceHeader(s.scenario().robot.n));
  int rows = 0;
  while (std::getline(in, line)) ++rows;
  EXPECT_EQ(rows, 50);
  std::ifstream m(dir + "/metrics.json");
  const std::string json((std::istreambuf_iterator<char>(m)), std::istreambuf_iterator<char>());
  EXPECT_NE(json.find("\"control_steps\": 50"), std::string::npos) << json;
  // The session goes on after an export, and the next export has the new rows.
  for (int k = 0; k < 10; ++k) ASSERT_TRUE(s.step());
  q.post(ExportSession{dir});
  ApplyRequests(s, q);
  std::ifstream in2(dir + "/trace.csv");
  rows = -1;
  while (std::getline(in2, line)) ++rows;
  EXPECT_EQ(rows, 60);
}

TEST(Session, PlantFrictionAndScenarioChangesResetTheRun) {
  Session s(Default());
  RequestQueue q;
  ControllerGains g = s.gains();
  g.K_w1(0) = 1.25;
  q.post(SetGains{g});
  ApplyRequests(s, q);
  for (int k = 0; k < 100; ++k) ASSERT_TRUE(s.step());
  // Friction (Table II) and the plant (the analytic model), as the scenario section's apply posts them.
  Scenario sc = s.scenario();
  sc.plant_friction = FrictionParams::TableII();
  sc.controller_friction = sc.plant_friction;
  sc.plant.type = PlantType::kModel;
  q.post(RebuildRun{sc});
  std::vector<std::string> msg = ApplyRequests(s, q);
  ASSERT_EQ(msg.size(), 1u);
  EXPECT_NE(msg[0].find("run reset"), std::string::npos) << msg[0];
  EXPECT_EQ(s.sim().time(), 0.);
  EXPECT_EQ(s.rows(), 0);
  EXPECT_TRUE(s.history().empty());
  EXPECT_EQ(s.sim().scenario().plant.type, PlantType::kModel);
  EXPECT_EQ(s.sim().scenario().plant_friction.mu_n, FrictionParams::TableII().mu_n);
  EXPECT_EQ(s.gains().K_w1(0), 1.25);  // the same scenario: live gains stay
  ASSERT_TRUE(s.step());
  // Another scenario: its own gains, reference and robot.
  q.post(RebuildRun{LoadScenario(ResolveScenarioPath("case1_sine"))});
  msg = ApplyRequests(s, q);
  EXPECT_EQ(s.scenario().name, "case1_sine");
  EXPECT_EQ(s.sim().time(), 0.);
  EXPECT_EQ(s.gains().K_w1, s.built_gains().K_w1);
  EXPECT_EQ(s.reference_mode(), ReferenceMode::kScripted);
  // An invalid edit is refused with a message and the run goes on untouched.
  ASSERT_TRUE(s.step());
  Scenario bad = s.scenario();
  bad.robot.m = -1.;
  q.post(RebuildRun{bad});
  msg = ApplyRequests(s, q);
  ASSERT_EQ(msg.size(), 1u);
  EXPECT_EQ(msg[0].rfind("not applied", 0), 0u) << msg[0];
  EXPECT_GT(s.sim().time(), 0.);
}

// The scripted references offer every registered file but the current scenario's, and follow a switch of
// scenario: the file left behind comes back, the new one goes.
TEST(Session, ScriptedReferencesLeaveOutTheCurrentScenarioAndFollowASwitch) {
  const std::vector<ScriptedSource> all = RegisteredReferences();
  ASSERT_GT(all.size(), 3u);
  Session s(LoadScenario(ResolveScenarioPath("paper/case1_right_turn")), all);
  const auto offered = [&s](const std::string& name) {
    for (std::size_t i = 1; i < s.sources().size(); ++i)
      if (s.sources()[i].label == "reference of " + name) return true;
    return false;
  };
  EXPECT_EQ(s.sources().size(), all.size());  // its own first, then all but the one from its file
  EXPECT_FALSE(offered("paper/case1_right_turn"));
  EXPECT_TRUE(offered("default"));
  RequestQueue q;
  q.post(RebuildRun{Default()});
  ApplyRequests(s, q);
  EXPECT_EQ(s.sources().size(), all.size());
  EXPECT_TRUE(offered("paper/case1_right_turn"));
  EXPECT_FALSE(offered("default"));
  EXPECT_EQ(s.sources()[0].scenario.name, "default");
  // An edit of the same scenario keeps the list and the chosen entry.
  const int last = static_cast<int>(s.sources().size()) - 1;
  s.use_scripted(last);
  Scenario edited = s.scenario();
  edited.robot.m *= 1.1;
  q.post(RebuildRun{edited});
  ApplyRequests(s, q);
  EXPECT_EQ(s.sources().size(), all.size());
  EXPECT_EQ(s.scripted_source(), last);
}

TEST(Session, RebuildWithNewNResizesEverything) {
  Session s(Default());
  Scenario sc = s.scenario();
  sc.robot.n = 6;
  RequestQueue q;
  q.post(RebuildRun{sc});
  ApplyRequests(s, q);
  EXPECT_EQ(s.sim().time(), 0.);
  ASSERT_TRUE(s.step());
  EXPECT_EQ(s.sim().true_state().links(), 6);
  EXPECT_EQ(s.history().tau.size(), 5u);
  EXPECT_EQ(JointScreenPositions(ViewTransform{}, s).size(), 5u);
}

}  // namespace
}  // namespace snakesim
