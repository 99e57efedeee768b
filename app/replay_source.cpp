#include "app/replay_source.h"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "io/json_reader.h"
#include "io/scenario_file.h"
#include "io/trace_csv.h"
#include "session/registry.h"
#include "session/timeline.h"

namespace snakesim::app {

namespace fs = std::filesystem;

namespace {

// The links of a trace: its phi_* columns + 1.
int ReplayLinks(const std::string& trace) {
  const TraceData d = LoadTrace(trace);  // small traces only reach here twice; a long one is read again below
  int phi = 0;
  for (const std::string& c : d.columns) phi += c.rfind("phi_", 0) == 0;
  return phi + 1;
}

}  // namespace

ReplaySource ResolveReplay(const std::string& path, const std::string& scenario_override) {
  ReplaySource r;
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    for (const char* name : {"trace.h5", "trace.csv"})
      if (fs::is_regular_file(fs::path(path) / name, ec)) {
        r.trace = (fs::path(path) / name).string();
        break;
      }
    if (r.trace.empty()) throw InputError(path + ": no trace.h5 or trace.csv in this directory");
  } else if (fs::is_regular_file(path, ec)) {
    r.trace = path;
  } else {
    throw InputError(path + ": no such trace file or directory");
  }
  if (!scenario_override.empty()) {
    r.scenario = LoadScenario(ResolveScenarioPath(scenario_override));
    r.scenario_from = "--scenario " + scenario_override;
    return r;
  }
  // A session's export holds the world as run (obstacles with their times, live gains): scenario.json.
  const fs::path as_run = fs::path(r.trace).parent_path() / "scenario.json";
  if (fs::is_regular_file(as_run, ec)) {
    r.scenario = LoadScenario(as_run.string());
    r.scenario_from = as_run.string() + " (the session as run)";
    return r;
  }
  const fs::path metrics = fs::path(r.trace).parent_path() / "metrics.json";
  if (fs::is_regular_file(metrics, ec)) {
    try {
      std::ifstream in(metrics);
      const nlohmann::json j = nlohmann::json::parse(in);
      const std::string source = j.value("source", std::string());
      const std::string name = j.value("scenario", std::string());
      if (!source.empty() && fs::is_regular_file(source, ec)) {
        r.scenario = LoadScenario(source);
        r.scenario_from = source;
      } else if (!name.empty()) {
        r.scenario = LoadScenario(ResolveScenarioPath(name));
        r.scenario_from = name;
      }
      if (!r.scenario_from.empty() && j.contains("n") && j["n"].is_number_integer() &&
          j["n"].get<int>() != r.scenario.robot.n)
        r.scenario_from.clear();  // the file changed since: fall back to the trace's n below
    } catch (const std::exception&) {
      r.scenario_from.clear();  // unreadable or unknown: the default robot below
    }
  }
  if (r.scenario_from.empty()) {
    nlohmann::json doc = LoadScenarioJson(ResolveScenarioPath("default"));
    const int n = ReplayLinks(r.trace);
    doc["robot"]["n"] = n;
    r.scenario = ParseScenario(doc, "default");
    r.scenario_from = fmt::format("the default robot with n = {} (no metrics.json naming the scenario)", n);
  }
  return r;
}

long LoadReplay(const ReplaySource& r, Session& s) {
  LoadRecord(s, LoadTrace(r.trace));
  return s.rows();
}

}  // namespace snakesim::app
