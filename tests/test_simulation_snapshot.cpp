// Simulation snapshots (sim/simulation.h snapshot/restore, the keyframes of issue 25): a Simulation restored
// from a snapshot steps to the same bits as the run it was taken from, here with the residual detector
// (issue 23), whose CUSUM statistics, declared joints and status words are part of the state: a snapshot
// taken before a failure and restored in another Simulation detects it at the same step and drives the same
// torques afterwards.
#include <gtest/gtest.h>

#include <cstring>

#include "io/assets.h"
#include "io/scenario_file.h"
#include "sim/diagnosis.h"
#include "sim/simulation.h"

namespace snakesim {
namespace {

bool SnapshotSameBits(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0;
}

TEST(SimulationSnapshot, TheResidualDetectorsStateIsRestoredBitForBit) {
  for (PlantType plant : {PlantType::kModel, PlantType::kBox2d}) {
    Scenario s = LoadScenario(ResolveScenarioPath("case3_right_turn"));
    s.plant.type = plant;
    s.duration = 4.;
    s.diagnosis.detector = DetectorKind::kResidual;
    s.diagnosis.status_words = true;  // the words' state is in the snapshot too
    FailureSpec f;                    // joint 5 free at t = 2 s, after the snapshot
    f.joint = 4;
    f.at = 2.;
    s.failures = {f};
    Simulation a(s);
    while (a.time() < 1. - 1e-9) ASSERT_TRUE(a.step());
    const std::shared_ptr<const SimulationSnapshot> snap = a.snapshot();
    ASSERT_TRUE(snap) << (plant == PlantType::kModel ? "model" : "box2d");
    Simulation b(s);  // a fresh run, made the snapshot's
    b.restore(*snap);
    long differing = 0, steps = 0;
    while (a.time() < s.duration - 1e-9) {
      ASSERT_TRUE(a.step());
      ASSERT_TRUE(b.step());
      ++steps;
      differing += !(SnapshotSameBits(a.last_row().tau, b.last_row().tau) &&
                     SnapshotSameBits(a.last_row().x.q, b.last_row().x.q) &&
                     SnapshotSameBits(a.detector()->statistics(), b.detector()->statistics()));
    }
    EXPECT_EQ(differing, 0) << (plant == PlantType::kModel ? "model" : "box2d") << ": of " << steps
                            << " steps";
    EXPECT_TRUE(a.declared()[4]) << (plant == PlantType::kModel ? "model" : "box2d")
                                 << ": the failure was declared after the snapshot";
    EXPECT_EQ(a.declared(), b.declared()) << (plant == PlantType::kModel ? "model" : "box2d");
  }
}

}  // namespace
}  // namespace snakesim
