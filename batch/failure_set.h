#pragma once
// A failure set: the cases that the failure atlas runs (`snakesim atlas`, batch/atlas.h) and that a tuning's
// objective averages over (`snakesim tune`, batch/tune.h), written once for both:
//   the healthy baseline (no failure); every joint j of `joints` failing in each mode of `modes` from each
//   time t of `times` to the end; with `pairs`, every pair i < j of them failing together at t, in that mode.
// Order, stable (shards and tune's history rely on it): the baseline, then for each mode the singles
// (joint-major, then time), then for each mode the pairs (i, j lexicographic, then time). A new dimension of
// the cases (e.g. a detector) is a field here and a loop in MakeFailureSet.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace snakesim {

struct FailureSetOptions {
  std::vector<int> joints;                    // 1-based; empty: every joint 1 … n − 1
  std::vector<double> times = {0.};           // failure times [s], 0 ≤ t < duration
  std::vector<std::string> modes = {"free"};  // failures[].mode names (sim/failures.h FailureModes())
  bool pairs = false;                         // also every pair of joints
  bool baseline = true;                       // the healthy case first
};

struct FailureCase {
  std::vector<int> joints;  // 1-based; empty: the baseline
  double time = 0.;         // when they fail [s] (baseline: 0, unused)
  std::string mode = "free";
  bool healthy() const { return joints.empty(); }
};

struct FailureSet {
  std::vector<int> joints;
  std::vector<double> times;
  std::vector<std::string> modes;
  bool pairs = false;
  std::vector<FailureCase> cases;  // in order
};

// Checks and lists the cases for a scenario of n links and `duration` s (`file` names it in messages):
// InputError for a joint that does not exist or is given twice, a time outside [0, duration), an empty list,
// an unknown mode ("did you mean"), or pairs with fewer than two joints. `what` prefixes the option names
// ("--" for the commands, "" for Python).
FailureSet MakeFailureSet(const FailureSetOptions& o, int n, double duration, const std::string& file,
                          const std::string& what = "--");

// The case's "failures" array for a scenario document: [{"joint": j, "at": t}], with "mode": m unless it is
// "free" (the file's default).
nlohmann::json FailureEntries(const FailureCase& c);

// "3", "3;5", "" (the baseline); and its times, one per joint.
std::string FailureJointsText(const FailureCase& c);
std::string FailureTimesText(const FailureCase& c);

}  // namespace snakesim
