// One validator for gains (sim/controller_gains.h CheckGains), called by every front end: the file reader,
// Session::set_gains (so the window's SetGains request and Python), scripts' `gain` verb. And gain schedules
// (sim/gain_schedule.h): the controller switches gains exactly when the failed set matches an entry.
#include <gtest/gtest.h>

#include <limits>

#include "batch/run.h"
#include "io/input_error.h"
#include "io/scenario_file.h"
#include "io/scenario_json.h"
#include "session/front_end.h"
#include "session/requests.h"
#include "session/script.h"
#include "session/session.h"
#include "sim/gain_schedule.h"
#include "sim/simulation.h"
#include "tests/test_support.h"

namespace snakesim {
namespace {

using test::Default;

const char* kBadK_w1 = "controller.gains.K_w1[0] = -1: must be a finite number >= 0";

TEST(GainsRules, CheckGainsNamesTheFirstBadEntryByItsScenarioKey) {
  ControllerGains g;
  EXPECT_EQ(CheckGains(g, 10), "");
  g.K_w1(0) = -1.;
  EXPECT_EQ(CheckGains(g, 10), kBadK_w1);
  g = ControllerGains{};
  g.K_phi = Eigen::VectorXd::Constant(9, 20.);
  g.K_phi(4) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(CheckGains(g, 10), "controller.gains.K_phi[4] = nan: must be a finite number >= 0");
  g.K_phi = Eigen::VectorXd::Constant(4, 20.);
  EXPECT_EQ(CheckGains(g, 10), "controller.gains.K_phi has 4 entries: need n - 1 = 9");
  g = ControllerGains{};
  g.torque_limit = 0.;
  EXPECT_NE(CheckGains(g, 10).find("controller.gains.torque_limit = 0: must be > 0"), std::string::npos);
  g = ControllerGains{};
  g.serpenoid.alpha = 4.;
  EXPECT_EQ(CheckGains(g, 10), "controller.serpenoid.alpha = 4: must be a number from 0 to 3.14159");
}

TEST(GainsRules, TheFileReaderTheSessionAndScriptsGiveTheValidatorsMessage) {
  // The file reader.
  nlohmann::json doc = LoadScenarioJson(ResolveScenarioPath("default"));
  doc["controller"]["gains"]["K_w1"] = {-1., 2., 3.};
  try {
    ParseScenario(doc, "x.json");
    ADD_FAILURE() << "accepted K_w1 = -1";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), std::string("x.json: ") + kBadK_w1);
  }
  // The window's request: refused, the gains in force stay, the message is an error.
  Session s(Default());
  const ControllerGains before = s.gains();
  ControllerGains g = before;
  g.K_w1(0) = -1.;
  RequestQueue q;
  q.post(SetGains{g});
  const std::vector<std::string> m = ApplyRequests(s, q);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0], GainsRefused(kBadK_w1));
  EXPECT_TRUE(IsErrorMessage(m[0]));
  EXPECT_EQ(s.gains().K_w1, before.K_w1);
  // A script stops at its line with the same message.
  const Script sc = ParseScript("0.1 gain K_w1 -1 2 3\n", "bad.script");
  FrontEnd fe;
  try {
    PlaySessionAction(sc.actions.at(0), "bad.script", s, fe, q);
    ADD_FAILURE() << "the script's gain was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), std::string("bad.script:1: gain K_w1: ") + kBadK_w1);
  }
  EXPECT_TRUE(q.empty());
}

TEST(GainsRules, TheAdaptiveControllerTakesLiveGainsAndTheGaitSaysWhyNot) {
  nlohmann::json doc = LoadScenarioJson(ResolveScenarioPath("default"));
  doc["controller"]["type"] = "cost_descent_adaptive";
  Session s(ParseScenario(doc, "adaptive"));
  ControllerGains g = s.gains();
  g.K_w2(2) = 30.;
  EXPECT_EQ(s.set_gains(g), "");
  EXPECT_EQ(s.gains().K_w2(2), 30.);
  doc["controller"] = {{"type", "gait"}};
  Session gait(ParseScenario(doc, "gait"));
  EXPECT_NE(gait.set_gains(g).find("controller.type is 'gait', which has no gains"), std::string::npos);
}

// A controller that records the gains it was given last.
class GainsSpy : public Controller {
 public:
  const ControlOutput& compute(double, const State&, const RefSample&, const KnownFaults& known) override {
    seen.push_back(g_.K_w2(0));
    u_.tau = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(known.free.size()));
    return u_;
  }
  std::string name() const override { return "spy"; }
  std::optional<ControllerGains> gains() const override { return g_; }
  void set_gains(const ControllerGains& g) override { g_ = g, ++sets; }
  ControllerGains g_;
  std::vector<double> seen;
  int sets = 0;
  ControlOutput u_;
};

TEST(GainSchedule, SwitchesExactlyWhenTheFailedSetMatchesAnEntry) {
  GainSchedule sched(2);
  sched[0].failed = {4}, sched[0].gains.K_w2(0) = 100.;
  sched[1].failed = {2, 4}, sched[1].gains.K_w2(0) = 200.;
  auto spy = std::make_unique<GainsSpy>();
  GainsSpy* p = spy.get();
  ScheduledController c(std::move(spy), sched);
  State x;
  RefSample ref;
  const JointMask none(9, false);
  JointMask j5 = none, j35 = none, j3 = none;
  j5[4] = true, j35[2] = true, j35[4] = true, j3[2] = true;
  for (const JointMask* m : std::vector<const JointMask*>{&none, &j5, &j5, &j35, &j3, &none})
    c.compute(0., x, ref, KnownFaults::FreeJoints(*m));
  EXPECT_EQ(p->seen, (std::vector<double>{400., 100., 100., 200., 400., 400.}));
  EXPECT_EQ(p->sets, 3);  // only at the switches
  // Whatever the mode: joint 5 locked, or weakened, is the failed set {5} too; joint 5 free with joint 3
  // weakened is {3, 5}.
  KnownFaults locked = KnownFaults::FreeJoints(none), weak = locked, free_weak = KnownFaults::FreeJoints(j5);
  locked.locked[4] = true;
  weak.torque_scale(4) = 0.3;
  free_weak.torque_scale(2) = 0.5;
  c.compute(0., x, ref, locked);
  c.compute(0., x, ref, weak);
  c.compute(0., x, ref, free_weak);
  c.compute(0., x, ref, KnownFaults::FreeJoints(none));
  EXPECT_EQ(std::vector<double>(p->seen.begin() + 6, p->seen.end()),
            (std::vector<double>{100., 100., 200., 400.}));
  p->seen.resize(6);
  EXPECT_EQ(MatchGainSchedule(sched, j35), 1);
  EXPECT_EQ(MatchGainSchedule(sched, j3), -1);
  // Live gains set the base; the entries keep theirs.
  ControllerGains live;
  live.K_w2(0) = 50.;
  c.set_gains(live);
  c.compute(0., x, ref, KnownFaults::FreeJoints(none));
  c.compute(0., x, ref, KnownFaults::FreeJoints(j5));
  EXPECT_EQ(p->seen[6], 50.);
  EXPECT_EQ(p->seen[7], 100.);
  EXPECT_EQ(c.gains()->K_w2(0), 50.);
}

nlohmann::json ScheduledDoc() {
  nlohmann::json doc = LoadScenarioJson(ResolveScenarioPath("case2_right_turn_truth"));
  doc["duration"] = 6.;
  doc["plant"]["type"] = "model";
  doc["failures"] = {{{"joint", 5}, {"at", 3.}}};
  return doc;
}

TEST(GainSchedule, ParsedWrittenBackAndRunUntilTheFailureBitForBit) {
  nlohmann::json doc = ScheduledDoc();
  doc["controller"]["schedule"] = {{{"failed", {5}}, {"gains", {{"K_w2", {800., 800., 45.}}}}}};
  const Scenario s = ParseScenario(doc, "sched");
  ASSERT_EQ(s.schedule.size(), 1u);
  EXPECT_EQ(s.schedule[0].failed, std::vector<int>{4});
  EXPECT_EQ(s.schedule[0].gains.K_w2(0), 800.);
  EXPECT_EQ(s.schedule[0].gains.K_w1, s.gains.K_w1);  // the keys not given are the controller's
  const Scenario back = ParseScenario(ScenarioToJson(s), "back");
  ASSERT_EQ(back.schedule.size(), 1u);
  EXPECT_EQ(back.schedule[0].failed, s.schedule[0].failed);
  EXPECT_EQ(back.schedule[0].gains.K_w2, s.schedule[0].gains.K_w2);
  // Until t = 3 s the scheduled run is the plain one bit for bit; after, the entry's gains act.
  Simulation a(ParseScenario(ScheduledDoc(), "plain")), b(s);
  bool differed_after = false;
  while (a.time() < 6. - 1e-9) {
    ASSERT_TRUE(a.step() && b.step());
    if (a.last_row().t < 3.)
      ASSERT_EQ(a.last_row().tau_cmd, b.last_row().tau_cmd) << a.last_row().t;
    else
      differed_after |= a.last_row().tau_cmd != b.last_row().tau_cmd;
  }
  EXPECT_TRUE(differed_after);
}

TEST(GainSchedule, BadEntriesAreTheFileReadersErrors) {
  auto message = [](const nlohmann::json& sched, const std::string& type = "cost_descent") {
    nlohmann::json doc = ScheduledDoc();
    doc["controller"]["type"] = type;
    doc["controller"]["schedule"] = sched;
    try {
      ParseScenario(doc, "s.json");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const nlohmann::json g = {{"K_phi", std::vector<double>(9, 5.)}};
  EXPECT_NE(message({{{"failed", {12}}, {"gains", g}}}).find("controller.schedule[0].failed"),
            std::string::npos);
  EXPECT_NE(message({{{"failed", {5}}}}).find("controller.schedule[0].gains: is required"),
            std::string::npos);
  EXPECT_NE(message({{{"failed", {5, 5}}, {"gains", g}}}).find("lists a joint twice"), std::string::npos);
  EXPECT_NE(
      message({{{"failed", {5}}, {"gains", g}}, {{"failed", {5}}, {"gains", g}}}).find("an earlier entry"),
      std::string::npos);
  EXPECT_NE(message({{{"failed", {5}}, {"gains", {{"K_w1", {-1., 1., 1.}}}}}}).find(kBadK_w1),
            std::string::npos);
  EXPECT_NE(message({{{"failed", {5}}, {"gains", g}, {"gainz", g}}}).find("did you mean"), std::string::npos);
  EXPECT_NE(message({{{"failed", {5}}, {"gains", g}}}, "gait").find("only read with type"),
            std::string::npos);
  EXPECT_EQ(message({{{"failed", {5}}, {"gains", g}}}, "cost_descent_adaptive"), "accepted");
}

}  // namespace
}  // namespace snakesim
