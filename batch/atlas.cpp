#include "batch/atlas.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "batch/parallel.h"
#include "io/input_error.h"
#include "io/scenario_file.h"

namespace snakesim {

namespace {

std::string AtlasJoin(const std::vector<int>& v) {
  std::string s;
  for (int x : v) s += (s.empty() ? "" : ";") + std::to_string(x);
  return s;
}

std::string AtlasTimes(const AtlasCase& c) {
  std::string s;
  for (size_t i = 0; i < c.joints.size(); ++i) s += (i ? ";" : "") + fmt::format("{}", c.time);
  return s;
}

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
  throw InputError(where + ": '" + s + "' is not a number");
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
  p.pairs = o.pairs;
  p.tracked_below = o.tracked_below;
  if (!(o.tracked_below >= 0.) || !std::isfinite(o.tracked_below))
    throw InputError(fmt::format("--tracked-below {}: must be a finite number >= 0 [m]", o.tracked_below));
  p.joints = o.joints;
  if (p.joints.empty())
    for (int j = 1; j < p.n; ++j) p.joints.push_back(j);
  for (int j : p.joints)
    if (j < 1 || j > p.n - 1)
      throw InputError(fmt::format("--joints: joint {} does not exist: {} has n = {} links, joints 1 … {}", j,
                                   file, p.n, p.n - 1));
  for (size_t i = 0; i < p.joints.size(); ++i)
    for (size_t k = 0; k < i; ++k)
      if (p.joints[i] == p.joints[k])
        throw InputError(fmt::format("--joints: joint {} is given twice", p.joints[i]));
  if (o.times.empty()) throw InputError("--times: give at least one failure time");
  p.times = o.times;
  for (double t : p.times)
    if (!std::isfinite(t) || t < 0. || t >= p.duration)
      throw InputError(
          fmt::format("--times: {} s is outside the run: failure times must lie in [0, {}) s "
                      "(the duration of {})",
                      t, p.duration, file));
  if (o.pairs && p.joints.size() < 2) throw InputError("--pairs needs at least two joints (--joints)");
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
  auto add = [&](const std::vector<int>& joints, double time, unsigned seed, const std::string& controller) {
    nlohmann::json d = doc;
    d["failures"] = nlohmann::json::array();
    for (int j : joints) d["failures"].push_back({{"joint", j}, {"at", time}});
    d["seed"] = seed;
    if (set_controller) {
      if (!d.contains("controller") || !d["controller"].is_object())
        d["controller"] = nlohmann::json::object();
      d["controller"]["type"] = controller;
    }
    Scenario s;
    try {
      s = ParseScenario(d, file);
    } catch (const InputError& e) {
      throw InputError(std::string(e.what()) + " (atlas: controller " + controller + ")");
    }
    if (const std::string err = ValidateScenario(s); !err.empty()) throw InputError(file + ": " + err);
    p.cases.push_back(AtlasCase{joints, time, seed, controller});
    p.scenarios.push_back(std::move(s));
    p.docs.push_back(d.dump());
  };
  for (const std::string& c : p.controllers)
    for (unsigned seed : p.seeds) {
      add({}, 0., seed, c);
      for (int j : p.joints)
        for (double t : p.times) add({j}, t, seed, c);
      if (p.pairs)
        for (size_t a = 0; a < p.joints.size(); ++a)
          for (size_t b = a + 1; b < p.joints.size(); ++b)
            for (double t : p.times)
              add({std::min(p.joints[a], p.joints[b]), std::max(p.joints[a], p.joints[b])}, t, seed, c);
    }
  return p;
}

std::vector<AtlasRow> RunAtlas(const AtlasPlan& plan, int jobs, const std::vector<int>& runs_in,
                               const std::function<void(int, int)>& progress) {
  std::vector<int> runs = runs_in;
  if (runs.empty())
    for (size_t k = 0; k < plan.cases.size(); ++k) runs.push_back(static_cast<int>(k));
  std::vector<Scenario> scenarios;
  for (int k : runs) scenarios.push_back(plan.scenarios.at(k));
  const std::vector<RunResult> results = RunScenariosInParallel(scenarios, jobs, "", progress);
  std::vector<AtlasRow> rows;
  for (size_t i = 0; i < runs.size(); ++i) {
    AtlasRow r;
    r.c = plan.cases[runs[i]];
    r.metrics = results[i].metrics;
    r.wall_seconds = results[i].wall_seconds;
    r.tracked = !r.metrics.diverged && r.metrics.get("mean_err_pos") <= plan.tracked_below;
    rows.push_back(std::move(r));
  }
  return rows;
}

std::string AtlasCsv(const std::vector<AtlasRow>& rows) {
  std::string out = "joints,times,seed,controller";
  for (const std::string& k : MetricNames()) out += "," + k;
  out += ",diverged,tracked,wall_seconds,divergence\n";
  for (const AtlasRow& r : rows) {
    out += fmt::format("{},{},{},{}", AtlasJoin(r.c.joints), AtlasTimes(r.c), r.c.seed, r.c.controller);
    for (const std::string& k : MetricNames()) out += fmt::format(",{}", r.metrics.get(k));
    std::string msg = r.metrics.divergence;
    std::replace(msg.begin(), msg.end(), '\n', ' ');
    std::replace(msg.begin(), msg.end(), '\r', ' ');
    for (size_t p = 0; (p = msg.find('"', p)) != std::string::npos; p += 2) msg.insert(p, "\"");
    out += fmt::format(",{},{},{:.3f},\"{}\"\n", r.metrics.diverged ? 1 : 0, r.tracked ? 1 : 0,
                       r.wall_seconds, msg);
  }
  return out;
}

std::vector<AtlasRow> ParseAtlasCsv(const std::string& text, const std::string& file) {
  std::vector<AtlasRow> rows;
  const std::vector<std::string>& names = MetricNames();
  const size_t width = 4 + names.size() + 4;
  size_t start = 0;
  int line_no = 0;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(start, end - start);
    start = end + 1;
    if (++line_no == 1) {
      if (line != AtlasCsv({}).substr(0, AtlasCsv({}).size() - 1))
        throw InputError(file + ": not an atlas.csv of this snakesim (its header differs)");
      continue;
    }
    if (line.empty()) continue;
    const std::vector<std::string> f = AtlasSplitCsv(line);
    const std::string where = fmt::format("{}:{}", file, line_no);
    if (f.size() != width)
      throw InputError(fmt::format("{}: {} fields, expected {}", where, f.size(), width));
    AtlasRow r;
    size_t p = 0;
    const std::string joints = f[0];
    while (p < joints.size()) {
      size_t q = joints.find(';', p);
      if (q == std::string::npos) q = joints.size();
      r.c.joints.push_back(static_cast<int>(AtlasNumber(joints.substr(p, q - p), where)));
      p = q + 1;
    }
    const std::string& times = f[1];
    r.c.time = times.empty() ? 0. : AtlasNumber(times.substr(0, times.find(';')), where);
    r.c.seed = static_cast<unsigned>(AtlasNumber(f[2], where));
    r.c.controller = f[3];
    for (size_t k = 0; k < names.size(); ++k) r.metrics.set(names[k], AtlasNumber(f[4 + k], where));
    r.metrics.diverged = f[4 + names.size()] == "1";
    r.tracked = f[5 + names.size()] == "1";
    r.wall_seconds = AtlasNumber(f[6 + names.size()], where);
    r.metrics.divergence = f[7 + names.size()];
    rows.push_back(std::move(r));
  }
  return rows;
}

std::vector<std::string> AtlasRunKeys(const AtlasPlan& plan) {
  std::vector<std::string> keys;
  for (size_t k = 0; k < plan.cases.size(); ++k) {
    const AtlasCase& c = plan.cases[k];
    keys.push_back(fmt::format("{}|{}|{}|{}|", AtlasJoin(c.joints), c.time, c.seed, c.controller) +
                   plan.docs[k]);
  }
  return keys;
}

}  // namespace snakesim
