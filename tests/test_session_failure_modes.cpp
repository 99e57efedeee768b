// Failure modes in the live session: the requests carry the mode (session/requests.h), the scene gives each
// failed joint its mode's code (session/scene.h), the timeline's resume rebuilds a run with locked, weak,
// intermittent and sensor failures bit for bit from its input log, File → Save scenario writes the modes
// (session/scenario_snapshot.h), and the scripts' `fail K MODE KEY=V…` verb (session/script.h).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "io/scenario_file.h"
#include "io/trace_csv.h"
#include "session/registry.h"
#include "session/requests.h"
#include "session/scenario_snapshot.h"
#include "session/scene.h"
#include "session/script.h"
#include "session/session.h"
#include "session/timeline.h"
#include "tests/test_support.h"

namespace snakesim {
namespace {

FailureSpec SfMode(FailureMode m) {
  FailureSpec f;
  f.mode = m;
  return f;
}

struct SfEvent {
  double at;
  Request request;
};

void SfDrive(Session& s, const std::vector<SfEvent>& ev, std::size_t* next, long steps) {
  RequestQueue q;
  while (s.sim().steps() < steps) {
    for (; *next < ev.size() && ev[*next].at <= s.sim().time() + 1e-12; ++*next) q.post(ev[*next].request);
    if (!q.empty()) ApplyRequests(s, q);
    ASSERT_TRUE(s.step()) << s.sim().divergence_message();
  }
}

long SfSteps(const Session& s, double t) { return std::lround(t / s.control_dt()); }

void SfExpectIdentical(const Session& a, const Session& b) {
  ASSERT_EQ(a.sim().steps(), b.sim().steps());
  const auto same = [](const Eigen::VectorXd& x, const Eigen::VectorXd& y) {
    return x.size() == y.size() && std::memcmp(x.data(), y.data(), sizeof(double) * x.size()) == 0;
  };
  EXPECT_TRUE(same(a.sim().true_state().q, b.sim().true_state().q));
  EXPECT_TRUE(same(a.sim().true_state().qd, b.sim().true_state().qd));
  ASSERT_EQ(a.rows(), b.rows());
  const int w = TraceWidth(a.scenario().robot.n);
  std::vector<double> ra(w), rb(w);
  long differing = 0;
  for (long k = 0; k < a.rows(); ++k) {
    ASSERT_TRUE(a.read_record(k, ra.data()) && b.read_record(k, rb.data()));
    differing += std::memcmp(ra.data(), rb.data(), sizeof(double) * ra.size()) != 0;
  }
  EXPECT_EQ(differing, 0) << "rows of the record differ";
}

// Every mode through every failing request, then back to t0 and on: a fresh Session fed the same inputs up
// to the same step and the same inputs after is the same to the last bit.
void SfCheckResume(const Scenario& sc) {
  FailureSpec weak = SfMode(FailureMode::kWeak);
  weak.torque_scale = 0.4;
  FailureSpec flicker = SfMode(FailureMode::kIntermittent);
  flicker.on = 0.2, flicker.off = 0.3;
  FailureSpec bias = SfMode(FailureMode::kSensorBias);
  bias.bias = 0.1;
  const std::vector<SfEvent> before = {
      {0.3, ToggleJoint{3, SfMode(FailureMode::kLocked)}},
      {0.6, SetJointFailed{5, true, weak}},
      {0.9, ScheduleFailure{1, 1.4, true, flicker}},
      {1.1, SetJointFailed{7, true, SfMode(FailureMode::kSensorFrozen)}},
      {1.6, SetJointFailed{2, true, bias}},
      {1.9, ToggleJoint{3}},  // the lock repaired
  };
  const std::vector<SfEvent> after = {{0., SetJointFailed{4, true, SfMode(FailureMode::kLocked)}}};
  Session a(sc, RegisteredReferences());
  std::size_t next = 0;
  SfDrive(a, before, &next, SfSteps(a, 2.4));
  EXPECT_EQ(a.joint_fault(5), FailureMode::kWeak);
  EXPECT_EQ(a.joint_fault(1), FailureMode::kIntermittent);
  EXPECT_FALSE(a.joint_fault(3));
  // The record's row j0 nearest 1.25 s is the state after k0 control steps (the record keeps a row every
  // record_period, not every step).
  const long j0 = RecordRowAtTime(a, 1.25);
  const std::optional<TraceRow> shown = RecordedRow(a, j0);
  ASSERT_TRUE(shown);
  EXPECT_EQ(shown->fault[3], FaultCode(FailureMode::kLocked)) << "the record keeps the mode";
  EXPECT_EQ(shown->fault[5], FaultCode(FailureMode::kWeak));
  std::vector<double> values(TraceWidth(sc.robot.n));
  long k0 = -1;
  ASSERT_TRUE(a.read_record(j0, values.data(), &k0));
  RequestQueue q;
  q.post(ResumeFrom{j0});
  ApplyRequests(a, q);
  ASSERT_EQ(a.sim().steps(), k0);
  Session b(sc, RegisteredReferences());
  std::size_t nb = 0;
  SfDrive(b, before, &nb, k0);
  SfExpectIdentical(a, b);
  std::size_t na = 0;
  nb = 0;
  SfDrive(a, after, &na, SfSteps(a, 2.6));
  SfDrive(b, after, &nb, SfSteps(b, 2.6));
  SfExpectIdentical(a, b);
  EXPECT_EQ(a.joint_fault(4), FailureMode::kLocked);
}

TEST(SessionFailureModes, ResumeReproducesEveryModeBitForBit) {
  SfCheckResume(test::Default());                                        // Box2D, the truth
  Scenario ekf = LoadScenario(ResolveScenarioPath("case1_right_turn"));  // the EKF, seeded noise
  SfCheckResume(ekf);
}

TEST(SessionFailureModes, SceneAndSaveScenarioCarryTheModes) {
  Scenario sc = test::Default();
  FailureSpec own = SfMode(FailureMode::kSensorBias);
  own.joint = 0, own.at = 0.05, own.bias = -0.05;
  sc.failures = {own};
  Session s(sc, RegisteredReferences());
  RequestQueue q;
  FailureSpec weak = SfMode(FailureMode::kWeak);
  weak.torque_scale = 0.6;
  q.post(ToggleJoint{2, SfMode(FailureMode::kLocked)});
  q.post(SetJointFailed{4, true, weak});
  ApplyRequests(s, q);
  // Pending requests already show, as a click's effect does.
  Scene scene = DescribeScene(s, SceneOptions{});
  EXPECT_EQ(scene.fault[2], FaultCode(FailureMode::kLocked));
  EXPECT_EQ(scene.fault[4], FaultCode(FailureMode::kWeak));
  for (int k = 0; k < 200; ++k) ASSERT_TRUE(s.step());
  scene = DescribeScene(s, SceneOptions{});
  EXPECT_EQ(scene.fault[0], FaultCode(FailureMode::kSensorBias));
  EXPECT_EQ(scene.fault[1], 0);
  const std::vector<FailureSpec> saved = SessionFailures(s);
  ASSERT_EQ(saved.size(), 3u);
  EXPECT_EQ(saved[0].mode, FailureMode::kSensorBias);
  EXPECT_EQ(saved[0].bias, -0.05);
  EXPECT_EQ(saved[1].joint, 2);
  EXPECT_EQ(saved[1].mode, FailureMode::kLocked);
  EXPECT_EQ(saved[1].at, 0.);
  EXPECT_TRUE(std::isnan(saved[1].angle)) << "a live lock jams where the joint is";
  EXPECT_EQ(saved[2].mode, FailureMode::kWeak);
  EXPECT_EQ(saved[2].torque_scale, 0.6);
  // File → Save scenario: the file has the modes and reads back to the same failures.
  const std::string dir = test::TempDir("save_modes");
  const std::string msg = SaveSessionScenario(s, dir);
  ASSERT_EQ(msg.rfind("saved the scenario as ", 0), 0u) << msg;
  std::string path = msg.substr(std::string("saved the scenario as ").size());
  path = path.substr(0, path.find(".json") + 5);
  const nlohmann::json doc = nlohmann::json::parse(test::Slurp(path));
  ASSERT_EQ(doc["failures"].size(), 3u) << doc.dump();
  EXPECT_EQ(doc["failures"][1]["mode"], "locked");
  EXPECT_EQ(doc["failures"][2]["mode"], "weak");
  EXPECT_EQ(doc["failures"][2]["torque_scale"], 0.6);
  const Scenario reread = LoadScenario(path);
  ASSERT_EQ(reread.failures.size(), 3u);
  EXPECT_EQ(reread.failures[0].mode, FailureMode::kSensorBias);
  // The saved failures rerun the session's run: the scenario with them and no live input is the same run.
  Scenario again = sc;
  again.failures = saved;
  Session b(again, RegisteredReferences());
  for (int k = 0; k < 200; ++k) ASSERT_TRUE(b.step());
  EXPECT_EQ(std::memcmp(b.sim().true_state().q.data(), s.sim().true_state().q.data(),
                        sizeof(double) * s.sim().true_state().q.size()),
            0);
}

TEST(SessionFailureModes, ScriptFailVerbTakesTheModeAndItsParameters) {
  const Script sc = ParseScript(
      "0.5 fail 5 locked\n"
      "0.6 fail 3 weak torque_scale=0.5 torque_limit=0.2\n"
      "0.7 fail 2 intermittent on=0.5 off=1\n"
      "0.8 fail 4 sensor_bias bias=-0.1\n"
      "0.9 fail 6 locked release_after=2\n"
      "1.0 fail 7\n",
      "s.txt");
  ASSERT_EQ(sc.actions.size(), 6u);
  const FailureSpec locked = ScriptFailure(sc.actions[0], "s.txt");
  EXPECT_EQ(locked.mode, FailureMode::kLocked);
  EXPECT_FALSE(locked.release);
  const FailureSpec weak = ScriptFailure(sc.actions[1], "s.txt");
  EXPECT_EQ(weak.mode, FailureMode::kWeak);
  EXPECT_EQ(weak.torque_scale, 0.5);
  EXPECT_EQ(weak.torque_limit, 0.2);
  const FailureSpec inter = ScriptFailure(sc.actions[2], "s.txt");
  EXPECT_EQ(inter.on, 0.5);
  EXPECT_EQ(inter.off, 1.);
  EXPECT_EQ(ScriptFailure(sc.actions[3], "s.txt").bias, -0.1);
  const FailureSpec rel = ScriptFailure(sc.actions[4], "s.txt");
  EXPECT_TRUE(rel.release);
  EXPECT_EQ(rel.release_after, 2.);
  EXPECT_EQ(ScriptFailure(sc.actions[5], "s.txt").mode, FailureMode::kFree);

  const auto error = [](const std::string& line) {
    try {
      ParseScript(line, "s.txt");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  std::string e = error("1 fail 5 lokced\n");
  EXPECT_NE(e.find("s.txt:1"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'locked'"), std::string::npos) << e;
  e = error("1 fail 5 locked bias=0.1\n");
  EXPECT_NE(e.find("'bias=0.1'"), std::string::npos) << e;
  EXPECT_NE(e.find("release=V"), std::string::npos) << e;
  e = error("1 fail 5 weak torque_scale=2\n");
  EXPECT_NE(e.find("torque_scale = 2"), std::string::npos) << e;
  e = error("1 fail 5 locked angle=0.3\n");
  EXPECT_NE(e.find("jams the joint where it is"), std::string::npos) << e;
  e = error("1 fail 5 sensor_frozen on=1\n");
  EXPECT_NE(e.find("takes no parameters"), std::string::npos) << e;
}

}  // namespace
}  // namespace snakesim
