// The scenario document of what a run used (io/scenario_json.h), and where it goes: trace.h5's "scenario"
// attribute from the app's export (Session) and from `reproduce`'s plan, which were empty before.
#include <gtest/gtest.h>

#include <filesystem>

#include "batch/reproduce_plan.h"
#include "io/assets.h"
#include "io/scenario_file.h"
#include "io/scenario_json.h"
#include "io/trace_csv.h"
#include "io/trace_h5.h"
#include "session/requests.h"
#include "session/session.h"
#include "tests/test_support.h"

namespace snakesim {
namespace {

TEST(ScenarioJson, EveryRegisteredScenarioRoundTrips) {
  int checked = 0;
  for (const std::string& name : ListScenarios()) {
    const Scenario s = LoadScenario(ResolveScenarioPath(name));
    const nlohmann::json j = ScenarioToJson(s);
    const Scenario back = ParseScenario(j, s.source);  // throws on an unknown or invalid key
    EXPECT_EQ(ScenarioToJson(back), j) << name;
    EXPECT_EQ(back.robot.J, s.robot.J) << name;
    EXPECT_EQ(back.plant.type, s.plant.type) << name;
    EXPECT_EQ(back.failures.size(), s.failures.size()) << name;
    EXPECT_EQ(back.estimator, s.estimator) << name;
    EXPECT_EQ(back.control_dt(), s.control_dt()) << name;
    EXPECT_EQ(back.controller, s.controller) << name;
    EXPECT_EQ(back.plant.box2d.self_collision, s.plant.box2d.self_collision) << name;
    EXPECT_EQ(back.plant.box2d.link_width, s.plant.box2d.link_width) << name;
    EXPECT_EQ(back.plant.world.contact_friction, s.plant.world.contact_friction) << name;
    ASSERT_EQ(back.plant.world.obstacles.size(), s.plant.world.obstacles.size()) << name;
    for (size_t k = 0; k < s.plant.world.obstacles.size(); ++k) {
      const Obstacle &a = back.plant.world.obstacles[k], &b = s.plant.world.obstacles[k];
      EXPECT_TRUE(a.type == b.type && a.x == b.x && a.y == b.y && a.r == b.r && a.w == b.w && a.h == b.h &&
                  a.angle == b.angle)
          << name << " obstacle " << k;
    }
    ++checked;
  }
  EXPECT_GT(checked, 10);
}

// The new controller types and their own keys survive the round trip too.
TEST(ScenarioJson, ControllerTypesRoundTrip) {
  for (const char* type : {"gait", "cost_descent", "los_path_following", "cost_descent_adaptive"}) {
    nlohmann::json doc = {{"robot", {{"n", 6}}}, {"controller", {{"type", type}}}};
    if (std::string(type) == "los_path_following")
      doc["controller"]["los"] = {{"kp", 3.5}, {"point", "head"}};
    if (std::string(type) == "cost_descent_adaptive")
      doc["controller"]["adaptive"] = {{"failed_phi_weight", 0.25}};
    const Scenario s = ParseScenario(doc, "c.json");
    const Scenario back = ParseScenario(ScenarioToJson(s), "c.json");
    EXPECT_EQ(back.controller, s.controller) << type;
    EXPECT_EQ(back.los.kp, s.los.kp) << type;
    EXPECT_EQ(back.los.point, s.los.point) << type;
    EXPECT_EQ(back.adaptive.failed_phi_weight, s.adaptive.failed_phi_weight) << type;
  }
}

TEST(ScenarioJson, SessionExportPutsTheScenarioIntoTraceH5) {
  Scenario sc = test::Default();
  sc.robot.J = 3e-4;  // an edit in the app's robot panel: the document says what ran, not the file
  Session s(sc, {}, SessionOptions::EveryStep());
  for (int k = 0; k < 20; ++k) ASSERT_TRUE(s.step());
  const std::string dir = test::TempDir("export_scenario_h5");
  RequestQueue q;
  TraceExportOptions o;
  o.format = TraceFormat::kH5;
  q.post(ExportSession{dir, /*timestamped=*/false, "session", o});
  ApplyRequests(s, q);
  const TraceH5Info t = ReadTraceH5Info(dir + "/trace.h5");  // the attributes, with the HDF5 C API
  ASSERT_FALSE(t.scenario_json.empty());
  const Scenario back = ParseScenario(nlohmann::json::parse(t.scenario_json), "trace.h5");
  EXPECT_EQ(back.robot.J, 3e-4);
  // The session as run is a scenario of its own (session/scenario_snapshot.h SessionScenario): its name says
  // so, and its description is generated.
  EXPECT_EQ(back.name, sc.name + "-session");
  EXPECT_NE(back.description, sc.description);
  // The attribute names the scenario the session started from (with scenario_source, its file).
  EXPECT_EQ(t.scenario_name, sc.name);
}

TEST(ScenarioJson, ReproduceTracesCarryTheirScenario) {
  const ReproducePlan plan = MakeReproducePlan(test::TempDir("repro_plan_json"), /*quick=*/true);
  int traced = 0;
  for (const ReproJob& j : plan.jobs) {
    if (!j.options.write_trace) continue;
    ++traced;
    ASSERT_FALSE(j.options.scenario_json.empty()) << j.dir;
    const Scenario back = ParseScenario(nlohmann::json::parse(j.options.scenario_json), j.scenario.source);
    EXPECT_EQ(back.plant.type, j.scenario.plant.type) << j.dir;
    EXPECT_EQ(back.robot.J, j.scenario.robot.J) << j.dir;
    EXPECT_EQ(back.duration, j.scenario.duration) << j.dir;
    EXPECT_EQ(back.name, j.scenario.name) << j.dir;
  }
  EXPECT_GT(traced, 10);
}

}  // namespace
}  // namespace snakesim
