#include "batch/failure_set.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "io/input_error.h"
#include "io/json_reader.h"
#include "sim/failures.h"

namespace snakesim {

namespace {

// The mode's name must be one of sim/failures.h's table (the one table of failure modes).
void CheckMode(const std::string& m, const std::string& what) {
  if (ValueOf(FailureModes(), m)) return;
  std::string best;
  int best_d = 1 << 30;
  for (const std::string& k : NamesOf(FailureModes())) {
    const int d = EditDistance(m, k);
    if (d < best_d) best_d = d, best = k;
  }
  throw InputError(fmt::format("{}modes: '{}' is not a failure mode (one of {}){}", what, m,
                               NameList(FailureModes()),
                               best_d <= 3 ? " (did you mean '" + best + "'?)" : ""));
}

void CheckJoints(const std::vector<int>& joints, int n, const std::string& file, const std::string& what) {
  for (int j : joints)
    if (j < 1 || j > n - 1)
      throw InputError(fmt::format("{}joints: joint {} does not exist: {} has n = {} links, joints 1 … {}",
                                   what, j, file, n, n - 1));
  for (size_t i = 0; i < joints.size(); ++i)
    for (size_t k = 0; k < i; ++k)
      if (joints[i] == joints[k])
        throw InputError(fmt::format("{}joints: joint {} is given twice", what, joints[i]));
}

}  // namespace

FailureSet MakeFailureSet(const FailureSetOptions& o, int n, double duration, const std::string& file,
                          const std::string& what) {
  FailureSet s;
  s.joints = o.joints;
  if (s.joints.empty())
    for (int j = 1; j < n; ++j) s.joints.push_back(j);
  CheckJoints(s.joints, n, file, what);
  if (o.times.empty()) throw InputError(what + "times: give at least one failure time");
  s.times = o.times;
  for (double t : s.times)
    if (!std::isfinite(t) || t < 0. || t >= duration)
      throw InputError(fmt::format(
          "{}times: {} s is outside the run: failure times must lie in [0, {}) s (the duration of {})", what,
          t, duration, file));
  if (o.modes.empty()) throw InputError(what + "modes: give at least one failure mode");
  s.modes = o.modes;
  for (const std::string& m : s.modes) CheckMode(m, what);
  for (size_t i = 0; i < s.modes.size(); ++i)
    for (size_t k = 0; k < i; ++k)
      if (s.modes[i] == s.modes[k])
        throw InputError(fmt::format("{}modes: '{}' is given twice", what, s.modes[i]));
  if (o.pairs && s.joints.size() < 2)
    throw InputError(what + "pairs needs at least two joints (" + what + "joints)");
  s.pairs = o.pairs;
  if (o.baseline) s.cases.push_back(FailureCase{});
  for (const std::string& m : s.modes)
    for (int j : s.joints)
      for (double t : s.times) s.cases.push_back(FailureCase{{j}, t, m});
  if (s.pairs)
    for (const std::string& m : s.modes)
      for (size_t a = 0; a < s.joints.size(); ++a)
        for (size_t b = a + 1; b < s.joints.size(); ++b)
          for (double t : s.times)
            s.cases.push_back(
                FailureCase{{std::min(s.joints[a], s.joints[b]), std::max(s.joints[a], s.joints[b])}, t, m});
  return s;
}

nlohmann::json FailureEntries(const FailureCase& c) {
  nlohmann::json f = nlohmann::json::array();
  for (int j : c.joints) {
    nlohmann::json e = {{"joint", j}, {"at", c.time}};
    if (c.mode != "free") e["mode"] = c.mode;
    f.push_back(std::move(e));
  }
  return f;
}

std::string FailureJointsText(const FailureCase& c) {
  std::string s;
  for (int x : c.joints) s += (s.empty() ? "" : ";") + std::to_string(x);
  return s;
}

std::string FailureTimesText(const FailureCase& c) {
  std::string s;
  for (size_t i = 0; i < c.joints.size(); ++i) s += (i ? ";" : "") + fmt::format("{}", c.time);
  return s;
}

}  // namespace snakesim
