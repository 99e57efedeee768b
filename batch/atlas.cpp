#include "batch/atlas.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "batch/parallel.h"
#include "io/input_error.h"
#include "io/json_reader.h"
#include "io/scenario_file.h"

namespace snakesim {

namespace {

// Splits one CSV line: plain fields, the last one possibly quoted with "" for a quote.
std::vector<std::string> AtlasSplitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char ch = line[i];
    if (quoted) {
      if (ch == '"' && i + 1 < line.size() && line[i + 1] == '"')
        cur += '"', ++i;
      else if (ch == '"')
        quoted = false;
      else
        cur += ch;
    } else if (ch == '"') {
      quoted = true;
    } else if (ch == ',') {
      out.push_back(cur), cur.clear();
    } else {
      cur += ch;
    }
  }
  out.push_back(cur);
  return out;
}

double AtlasNumber(const std::string& s, const std::string& where) {
  try {
    size_t used = 0;
    const double v = std::stod(s, &used);
    if (used == s.size()) return v;
  } catch (const std::exception&) {
  }
  if (s == "nan" || s == "-nan") return std::nan("");
  if (s == "inf") return std::numeric_limits<double>::infinity();
  throw InputError(where + ": '" + s + "' is not a number");
}

// --detectors: each a diagnosis.detector name (sim/diagnosis_options.h), none twice.
void CheckDetectors(const std::vector<std::string>& detectors) {
  static const std::vector<std::string> names = {"oracle", "none", "residual"};
  for (size_t i = 0; i < detectors.size(); ++i) {
    const std::string& d = detectors[i];
    if (std::find(detectors.begin(), detectors.begin() + static_cast<long>(i), d) !=
        detectors.begin() + static_cast<long>(i))
      throw InputError("--detectors: '" + d + "' is given twice");
    if (std::find(names.begin(), names.end(), d) != names.end()) continue;
    std::string best;
    int best_d = 1 << 30;
    for (const std::string& k : names)
      if (const int e = EditDistance(d, k); e < best_d) best_d = e, best = k;
    throw InputError("--detectors: '" + d + "' is not a detector (one of oracle, none, residual)" +
                     (best_d <= 3 ? " (did you mean '" + best + "'?)" : ""));
  }
}

}  // namespace

AtlasPlan MakeAtlasPlan(const nlohmann::json& doc, const std::string& file, const AtlasOptions& o) {
  AtlasPlan p;
  p.file = file;
  nlohmann::json base_doc = doc;
  base_doc["failures"] = nlohmann::json::array();
  const Scenario base = ParseScenario(base_doc, file);
  p.name = base.name;
  p.duration = base.duration;
  p.n = base.robot.n;
  p.tracked_below = o.tracked_below;
  p.recovered_within = o.recovered_within;
  if (!(o.tracked_below >= 0.) || !std::isfinite(o.tracked_below))
    throw InputError(fmt::format("--tracked-below {}: must be a finite number >= 0 [m]", o.tracked_below));
  if (!(o.recovered_within >= 1.) || !std::isfinite(o.recovered_within))
    throw InputError(fmt::format("--recovered-within {}: must be a finite number >= 1", o.recovered_within));
  FailureSetOptions fo;
  fo.joints = o.joints, fo.times = o.times, fo.modes = o.modes, fo.pairs = o.pairs;
  const FailureSet set = MakeFailureSet(fo, p.n, p.duration, file);
  p.joints = set.joints, p.times = set.times, p.modes = set.modes, p.pairs = set.pairs;
  p.seeds = o.seeds;
  if (p.seeds.empty()) p.seeds.push_back(base.seed);
  p.controllers = o.controllers;
  const bool set_controller = !p.controllers.empty();
  if (!set_controller) {
    const auto c = doc.find("controller");
    p.controllers.push_back(c != doc.end() && c->is_object() && c->contains("type") &&
                                    (*c)["type"].is_string()
                                ? (*c)["type"].get<std::string>()
                                : "gait");
  }
  CheckDetectors(o.detectors);
  p.detectors = o.detectors;
  const std::vector<std::string> passes = p.detectors.empty() ? std::vector<std::string>{""} : p.detectors;
  const auto set_key = [](nlohmann::json& d, const char* block, const char* key, const std::string& value) {
    if (!d.contains(block) || !d[block].is_object()) d[block] = nlohmann::json::object();
    d[block][key] = value;
  };
  for (const std::string& controller : p.controllers)
    for (const std::string& detector : passes)
      for (unsigned seed : p.seeds)
        for (const FailureCase& fc : set.cases) {
          nlohmann::json d = doc;
          d["failures"] = FailureEntries(fc);
          d["seed"] = seed;
          if (set_controller) set_key(d, "controller", "type", controller);
          if (!detector.empty()) set_key(d, "diagnosis", "detector", detector);
          Scenario s;
          try {
            s = ParseScenario(d, file);
          } catch (const InputError& e) {
            throw InputError(std::string(e.what()) + " (atlas: controller " + controller + ", mode " +
                             fc.mode + (detector.empty() ? "" : ", detector " + detector) + ")");
          }
          if (const std::string err = ValidateScenario(s); !err.empty()) throw InputError(file + ": " + err);
          p.cases.push_back(AtlasCase{fc.joints, fc.time, seed, controller, fc.mode, detector});
          p.scenarios.push_back(std::move(s));
          p.docs.push_back(d.dump());
        }
  return p;
}

std::vector<AtlasRow> RunAtlas(const AtlasPlan& plan, int jobs, const std::vector<int>& runs_in,
                               const std::function<void(int, int)>& progress) {
  std::vector<int> runs = runs_in;
  if (runs.empty())
    for (size_t k = 0; k < plan.cases.size(); ++k) runs.push_back(static_cast<int>(k));
  std::vector<Scenario> scenarios;
  std::vector<RunOptions> options;
  for (int k : runs) {
    scenarios.push_back(plan.scenarios.at(k));
    RunOptions o;
    if (plan.cases[k].joints.empty()) o.err_pos_windows = plan.times;  // the baseline's healthy windows
    options.push_back(std::move(o));
  }
  const std::vector<RunResult> results = RunScenariosInParallel(scenarios, jobs, options, progress);
  std::vector<AtlasRow> rows;
  for (size_t i = 0; i < runs.size(); ++i) {
    AtlasRow r;
    r.c = plan.cases[runs[i]];
    r.metrics = results[i].metrics;
    r.wall_seconds = results[i].wall_seconds;
    r.tracked = !r.metrics.diverged && r.metrics.get("mean_err_pos") <= plan.tracked_below;
    if (r.c.joints.empty())
      for (size_t k = 0; k < plan.times.size(); ++k)
        r.healthy_windows.emplace_back(plan.times[k], results[i].window_err_pos.at(k));
    rows.push_back(std::move(r));
  }
  MarkRecovered(rows, plan.recovered_within);
  return rows;
}

void MarkRecovered(std::vector<AtlasRow>& rows, double within) {
  for (AtlasRow& r : rows) {
    if (r.c.joints.empty()) {
      r.recovered = !r.metrics.diverged;
      r.recovery_ratio = r.metrics.diverged ? std::numeric_limits<double>::infinity() : 1.;
      continue;
    }
    r.recovered = false;
    r.recovery_ratio = std::nan("");
    for (const AtlasRow& b : rows) {
      if (!b.c.joints.empty() || b.c.seed != r.c.seed || b.c.controller != r.c.controller ||
          b.c.detector != r.c.detector)
        continue;
      for (const auto& [t, healthy] : b.healthy_windows)
        if (t == r.c.time) {
          r.recovery_ratio = RecoveryRatio(r.metrics, healthy);
          r.recovered = RunRecovers(r.recovery_ratio, within);
        }
    }
  }
}

namespace {

std::string AtlasWindowsText(const std::vector<std::pair<double, double>>& w) {
  std::string s;
  for (const auto& [t, e] : w) s += fmt::format("{}{}:{}", s.empty() ? "" : ";", t, e);
  return s;
}

std::vector<std::pair<double, double>> AtlasParseWindows(const std::string& text, const std::string& where) {
  std::vector<std::pair<double, double>> w;
  size_t p = 0;
  while (p < text.size()) {
    size_t q = text.find(';', p);
    if (q == std::string::npos) q = text.size();
    const std::string item = text.substr(p, q - p);
    const size_t colon = item.find(':');
    if (colon == std::string::npos)
      throw InputError(where + ": healthy_windows '" + text + "': expected T:E;…");
    w.emplace_back(AtlasNumber(item.substr(0, colon), where), AtlasNumber(item.substr(colon + 1), where));
    p = q + 1;
  }
  return w;
}

std::vector<int> AtlasParseJointList(const std::string& joints, const std::string& where) {
  std::vector<int> out;
  size_t p = 0;
  while (p < joints.size()) {
    size_t q = joints.find(';', p);
    if (q == std::string::npos) q = joints.size();
    out.push_back(static_cast<int>(AtlasNumber(joints.substr(p, q - p), where)));
    p = q + 1;
  }
  return out;
}

}  // namespace

namespace {

std::string AtlasHeader(bool detector) {
  std::string out = std::string("joints,times,mode,seed,controller") + (detector ? ",detector" : "");
  for (const std::string& k : MetricNames()) out += "," + k;
  return out + ",diverged,tracked,recovered,recovery_ratio,healthy_windows,wall_seconds,divergence";
}

}  // namespace

std::string AtlasCsv(const std::vector<AtlasRow>& rows) {
  const bool detector =
      std::any_of(rows.begin(), rows.end(), [](const AtlasRow& r) { return !r.c.detector.empty(); });
  std::string out = AtlasHeader(detector) + "\n";
  for (const AtlasRow& r : rows) {
    const FailureCase fc{r.c.joints, r.c.time, r.c.mode};
    out += fmt::format("{},{},{},{},{}", FailureJointsText(fc), FailureTimesText(fc), r.c.mode, r.c.seed,
                       r.c.controller);
    if (detector) out += "," + r.c.detector;
    for (const std::string& k : MetricNames()) out += fmt::format(",{}", r.metrics.get(k));
    std::string msg = r.metrics.divergence;
    std::replace(msg.begin(), msg.end(), '\n', ' ');
    std::replace(msg.begin(), msg.end(), '\r', ' ');
    for (size_t p = 0; (p = msg.find('"', p)) != std::string::npos; p += 2) msg.insert(p, "\"");
    out += fmt::format(",{},{},{},{},{},{:.3f},\"{}\"\n", r.metrics.diverged ? 1 : 0, r.tracked ? 1 : 0,
                       r.recovered ? 1 : 0, r.recovery_ratio, AtlasWindowsText(r.healthy_windows),
                       r.wall_seconds, msg);
  }
  return out;
}

std::vector<AtlasRow> ParseAtlasCsv(const std::string& text, const std::string& file) {
  std::vector<AtlasRow> rows;
  const std::vector<std::string>& names = MetricNames();
  size_t head = 5;  // joints, times, mode, seed, controller[, detector]
  size_t start = 0;
  int line_no = 0;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(start, end - start);
    start = end + 1;
    if (++line_no == 1) {
      if (line == AtlasHeader(true))
        head = 6;
      else if (line != AtlasHeader(false))
        throw InputError(file + ": not an atlas.csv of this snakesim (its header differs)");
      continue;
    }
    const size_t width = head + names.size() + 7;
    if (line.empty()) continue;
    const std::vector<std::string> f = AtlasSplitCsv(line);
    const std::string where = fmt::format("{}:{}", file, line_no);
    if (f.size() != width)
      throw InputError(fmt::format("{}: {} fields, expected {}", where, f.size(), width));
    AtlasRow r;
    r.c.joints = AtlasParseJointList(f[0], where);
    const std::string& times = f[1];
    r.c.time = times.empty() ? 0. : AtlasNumber(times.substr(0, times.find(';')), where);
    r.c.mode = f[2];
    r.c.seed = static_cast<unsigned>(AtlasNumber(f[3], where));
    r.c.controller = f[4];
    if (head == 6) r.c.detector = f[5];
    for (size_t k = 0; k < names.size(); ++k) r.metrics.set(names[k], AtlasNumber(f[head + k], where));
    const size_t m = head + names.size();
    r.metrics.diverged = f[m] == "1";
    r.tracked = f[m + 1] == "1";
    r.recovered = f[m + 2] == "1";
    r.recovery_ratio = AtlasNumber(f[m + 3], where);
    r.healthy_windows = AtlasParseWindows(f[m + 4], where);
    r.wall_seconds = AtlasNumber(f[m + 5], where);
    r.metrics.divergence = f[m + 6];
    rows.push_back(std::move(r));
  }
  return rows;
}

std::vector<std::string> AtlasRunKeys(const AtlasPlan& plan) {
  std::vector<std::string> keys;
  for (size_t k = 0; k < plan.cases.size(); ++k) {
    const AtlasCase& c = plan.cases[k];
    keys.push_back(fmt::format("{}|{}|{}|{}|{}|", FailureJointsText(FailureCase{c.joints, c.time, c.mode}),
                               c.time, c.mode, c.seed, c.controller) +
                   (c.detector.empty() ? "" : c.detector + "|") + plan.docs[k]);
  }
  return keys;
}

}  // namespace snakesim
