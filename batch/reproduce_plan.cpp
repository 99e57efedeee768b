#include "batch/reproduce_plan.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <thread>
#include <utility>

#include "batch/parallel.h"
#include "batch/sweep.h"
#include "io/assets.h"
#include "io/input_error.h"
#include "io/json_reader.h"
#include "io/scenario_edit.h"
#include "io/scenario_file.h"

namespace snakesim {

namespace {

namespace fs = std::filesystem;

Scenario LoadPaperScenario(const std::string& name) {
  const std::string path = ResolveScenarioPath("paper/" + name);
  return ParseScenario(LoadScenarioJson(path), path);
}

Scenario Checked(Scenario s, const std::string& what) {
  const std::string err = ValidateScenario(s);
  if (!err.empty()) throw InputError(s.source + " (" + what + "): " + err);
  return s;
}

// Adds the run of s (checked, shortened in quick mode) under plan.out_dir / dir. doc: the scenario document
// s was parsed from, with the edits that made s, for trace.h5's "scenario" attribute (traced runs only).
ReproJob& Add(ReproducePlan& plan, ReproGroup group, Scenario s, const std::string& what,
              const std::string& dir, bool trace, nlohmann::json doc = {}) {
  s = Checked(std::move(s), what);
  if (plan.quick) s.duration = std::min(s.duration, kQuickDuration);
  std::string scenario_json;
  if (trace && doc.is_object()) {
    SetNumberAtPath(doc, "duration", s.duration, s.source);
    scenario_json = doc.dump(2);
  }
  ReproJob j;
  j.group = group;
  j.dir = dir;
  j.options.out_dir = (fs::path(plan.out_dir) / dir).string();
  j.options.write_trace = trace;
  j.options.scenario_json = std::move(scenario_json);
  j.options.trace_every = std::max(1, static_cast<int>(std::lround(kTracePeriod / s.control_dt())));
  j.scenario = std::move(s);
  plan.jobs.push_back(std::move(j));
  return plan.jobs.back();
}

}  // namespace

ReproducePlan MakeReproducePlan(const std::string& out_dir, bool quick) {
  ReproducePlan plan;
  plan.out_dir = out_dir;
  plan.quick = quick;

  // 1. Every paper scenario on both plants (servo actuation exists only in Box2D).
  for (const std::string& name : ListScenarios()) {
    if (name.rfind("paper/", 0) != 0) continue;
    const std::string path = ResolveScenarioPath(name);
    const nlohmann::json base_doc = LoadScenarioJson(path);
    const Scenario base = ParseScenario(base_doc, path);
    for (PlantType p : {PlantType::kBox2d, PlantType::kModel}) {
      if (p == PlantType::kModel && base.plant.actuation == Actuation::kServo) continue;
      Scenario s = base;
      s.plant.type = p;
      nlohmann::json doc = base_doc;
      SetValueAtPath(doc, "plant.type", ToString(p), path);
      Add(plan, ReproGroup::kCase, std::move(s), ToString(p), "runs/" + base.name + "." + ToString(p), true,
          std::move(doc));
    }
  }
  // 2. Case 1 with Table I's J = 0.22 kg m².
  for (const std::string name : {"case1_right_turn", "case1_sine"}) {
    const std::string path = ResolveScenarioPath("paper/" + name);
    nlohmann::json doc = LoadScenarioJson(path);
    Scenario s = ParseScenario(doc, path);
    s.robot.J = RobotParams::TableILiteral().J;
    s.name = name + "_J0.22";
    SetNumberAtPath(doc, "robot.inertia", s.robot.J, path);
    SetValueAtPath(doc, "name", s.name, path);
    Add(plan, ReproGroup::kLiteralJ, std::move(s), "J = 0.22", "runs/J0.22/" + name, true, std::move(doc))
        .variant_of = name;
  }
  // 3. The seed spread (the noise is the only difference).
  for (const std::string name : {"case1_right_turn", "case2_sine"}) {
    const Scenario base = LoadPaperScenario(name);
    for (unsigned seed = 2; seed <= (quick ? 3u : 5u); ++seed) {
      Scenario s = base;
      s.seed = seed;
      s.name = fmt::format("{}_seed{}", name, seed);
      Add(plan, ReproGroup::kSeed, std::move(s), "seed", fmt::format("runs/seed/{}.{}", name, seed), false)
          .variant_of = name;
    }
  }
  // 4. Case 2 from the other initial shapes (the paper does not give its initial joint angles).
  for (const std::string name : {"case2_right_turn", "case2_sine"}) {
    const Scenario base = LoadPaperScenario(name);
    for (const auto& [shape, label] : {std::pair{InitialShape::kSerpenoidPlain, "serpenoid_plain"},
                                       std::pair{InitialShape::kStraight, "straight"}}) {
      Scenario s = base;
      s.initial.shape = shape;
      s.name = fmt::format("{}_shape_{}", name, label);
      ReproJob& j = Add(plan, ReproGroup::kShape, std::move(s), label,
                        fmt::format("runs/shape/{}.{}", name, label), false);
      j.variant_of = name;
      j.label = label;
    }
  }
  // 5. Fig. 11: case1_sine with v_x swept over [0.01, 0.15] (paper Sec. V-E), Box2D plant.
  plan.sweep_scenario = "case1_sine";
  plan.sweep_param = "reference.vx";
  const std::string sweep_path = ResolveScenarioPath("paper/" + plan.sweep_scenario);
  const nlohmann::json sweep_doc = LoadScenarioJson(sweep_path);
  const std::vector<double> values =
      quick ? std::vector<double>{0.01, 0.08, 0.15} : SweepValues(0.01, 0.15, 0.005);
  for (double v : values) {
    nlohmann::json doc = sweep_doc;
    SetNumberAtPath(doc, plan.sweep_param, v, sweep_path);
    Scenario s = ParseScenario(doc, sweep_path);
    s.name = fmt::format("{}_vx{:g}", plan.sweep_scenario, v);
    Add(plan, ReproGroup::kSweep, std::move(s), fmt::format("{} = {:g}", plan.sweep_param, v),
        fmt::format("runs/fig11/vx_{:.3f}", v), false)
        .sweep_value = v;
  }
  return plan;
}

ReproduceData AssembleReproduceData(const ReproducePlan& plan, const std::vector<RunResult>& results) {
  if (results.size() != plan.jobs.size())
    throw std::invalid_argument(
        fmt::format("AssembleReproduceData: {} results for {} runs", results.size(), plan.jobs.size()));
  ReproduceData d;
  d.quick = plan.quick;
  d.sweep_scenario = plan.sweep_scenario;
  for (size_t k = 0; k < plan.jobs.size(); ++k) {
    const ReproJob& j = plan.jobs[k];
    const RunResult& r = results[k];
    if (j.group == ReproGroup::kSweep) {
      d.sweep.push_back(SweepRow{j.sweep_value, r.metrics, r.wall_seconds});
      continue;
    }
    std::vector<ReproRun>& into = j.group == ReproGroup::kCase       ? d.cases
                                  : j.group == ReproGroup::kLiteralJ ? d.literal_j
                                  : j.group == ReproGroup::kSeed     ? d.seed_runs
                                                                     : d.shape_runs;
    into.push_back(ReproRun{j.scenario, j.variant_of, j.label, r.metrics, r.wall_seconds, j.dir});
  }
  return d;
}

ReproduceData RunReproducePlan(const ReproducePlan& plan, int jobs,
                               const std::function<void(int done, int total)>& progress) {
  std::vector<Scenario> scenarios;
  std::vector<RunOptions> options;
  for (const ReproJob& j : plan.jobs) scenarios.push_back(j.scenario), options.push_back(j.options);
  ReproduceData d = AssembleReproduceData(plan, RunScenariosInParallel(scenarios, jobs, options, progress));
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  d.jobs = std::min<int>(static_cast<int>(plan.jobs.size()), jobs > 0 ? jobs : static_cast<int>(hw));
  return d;
}

}  // namespace snakesim
