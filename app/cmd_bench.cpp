// `snakesim bench [--json FILE] [--quick] [--no-reproduce] [--cpu N]`: prints every benchmark figure with its
// target and whether it is met, and writes them as one JSON object keyed by figure (null for a figure that
// could not be measured).
#include <fmt/format.h>
#include <sched.h>

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "bench/atlas_bench.h"
#include "bench/frame_bench.h"
#include "bench/loop_bench.h"
#include "bench/python_bench.h"
#include "bench/reproduce_bench.h"
#include "bench/trace_bench.h"
#include "bench/tune_bench.h"
#include "io/atomic_file.h"
#include "io/json_reader.h"

namespace snakesim::app {

namespace {
struct BenchArgs {
  std::string json;
  bool quick = false;
  bool no_reproduce = false;
  bool no_atlas = false;
  bool tune = false;
  int tune_budget = 200;
  int cpu = -1;  // pin the one-core figures to this CPU (−1: wherever the scheduler puts them)
};

// On the development machine (a 2-vCPU VM) the same binary ran ~30% slower for minutes at a time on one
// vCPU than on the other, with no steal time reported: the table says where its one-core figures ran, and
// --cpu pins them for runs that are to be compared.
std::string CpuNote(int pinned) {
  return pinned >= 0 ? fmt::format("pinned to CPU {}", pinned)
                     : fmt::format("not pinned, started on CPU {}", sched_getcpu());
}

// The figures of a table and their JSON; returns the number of missed targets.
int PrintFigures(const std::vector<bench::Figure>& figs, const std::string& json);

int DoBench(const BenchArgs& a) {
  if (a.tune) {
    std::cout << fmt::format(
        "snakesim bench --tune: a {}-evaluation BOBYQA tuning on both cores; load average "
        "{:.2f} at the start\n",
        a.tune_budget, bench::LoadAverage());
    return PrintFigures(bench::TuneBenchFigures(a.tune_budget), a.json), 0;
  }
  bench::BenchOptions o;
  if (a.quick) {
    o.repeats = 3;
    o.batch_seconds = 0.03;
    o.sizes = {5, 10, 20};
    o.rtf_seconds = 2.;
    o.trace_seconds = 20.;  // 5 s: 2 chunks of 4096 rows for 5000, and the fixed costs, overstate both
    o.frames = 3;
    o.long_session_seconds = 600.;
    o.reproduce = false;
    o.atlas = false;
  }
  if (a.no_reproduce) o.reproduce = false;
  if (a.no_atlas) o.atlas = false;
  cpu_set_t all;
  CPU_ZERO(&all);
  sched_getaffinity(0, sizeof(all), &all);
  if (a.cpu >= 0) {
    cpu_set_t one;
    CPU_ZERO(&one);
    CPU_SET(a.cpu, &one);
    if (sched_setaffinity(0, sizeof(one), &one) != 0)
      throw InputError(fmt::format("--cpu {}: no such CPU", a.cpu));
  }
  std::cout << fmt::format(
      "snakesim bench: medians of {} batches of >= {} s of thread CPU time (one core, {}); frames and "
      "reproduce in wall time on every core; load average {:.2f} at the start\n",
      o.repeats, o.batch_seconds, CpuNote(a.cpu), bench::LoadAverage());
  std::vector<bench::Figure> figs = bench::LoopFigures(o);
  double loop_truth_n10 = 0.;
  for (const bench::Figure& f : figs)
    if (f.key == "step_us.loop_truth.n10" && f.missing.empty()) loop_truth_n10 = f.value;
  figs.push_back(bench::PythonStepFigure(o, loop_truth_n10));  // still pinned: the same core as the C++ step
  for (bench::Figure& f : bench::TraceFigures(o)) figs.push_back(std::move(f));  // wall time, one core
  sched_setaffinity(0, sizeof(all), &all);  // llvmpipe's threads and `reproduce --jobs 2` use both cores
  for (bench::Figure& f : bench::FrameFigures(o)) figs.push_back(std::move(f));
  figs.push_back(bench::ReproduceFigure(o));
  figs.push_back(bench::AtlasBenchFigure(o));

  PrintFigures(figs, a.json);
  return 0;
}
int PrintFigures(const std::vector<bench::Figure>& figs, const std::string& json) {
  nlohmann::ordered_json j;
  int missed = 0, missing = 0;
  std::cout << fmt::format("{:<32} {:>12}        {:<12} {}\n", "figure", "measured", "target", "met?");
  for (const bench::Figure& f : figs) {
    const std::string target =
        f.target > 0. ? fmt::format("{} {:g}", f.higher_is_better ? ">=" : "<=", f.target) : "";
    if (!f.missing.empty()) {
      std::cout << fmt::format("{:<32} {:>12}        {:<12} {}\n", f.key, "missing", target, f.missing);
      j[f.key] = nullptr;
      ++missing;
      continue;
    }
    std::string verdict;
    if (f.target > 0.) {
      const bool ok = f.higher_is_better ? f.value >= f.target : f.value <= f.target;
      verdict = ok ? "met" : "MISSED";
      missed += ok ? 0 : 1;
    }
    std::cout << fmt::format("{:<32} {:>12.4g} {:<6} {:<12} {}\n", f.key, f.value, f.unit, target, verdict);
    j[f.key] = f.value;
  }
  std::cout << fmt::format("load average {:.2f} at the end\n", bench::LoadAverage());
  if (!json.empty()) {
    WriteFileAtomically(json, j.dump(2) + "\n");
    std::cout << "wrote " << json << "\n";
  }
  std::cout << (missed ? fmt::format("{} target(s) missed", missed) : std::string("all measured targets met"))
            << (missing ? fmt::format(", {} figure(s) not measured\n", missing) : std::string("\n"));
  return missed;
}

}  // namespace

Action AddBenchCommand(CLI::App& app) {
  auto args = std::make_shared<BenchArgs>();
  CLI::App* c = app.add_subcommand("bench", "Measure per-step costs, real-time factors and frame times");
  c->add_option("--json", args->json, "Also write the figures to this JSON file");
  c->add_flag("--quick", args->quick, "Fewer sizes, shorter batches, no `reproduce` run (a smoke run)");
  c->add_flag("--no-reproduce", args->no_reproduce,
              "Do not time `snakesim reproduce` (minutes on both cores)");
  c->add_flag("--no-atlas", args->no_atlas,
              "Do not time `snakesim atlas` of case2_right_turn (atlas_s, minutes on both cores)");
  c->add_flag("--tune", args->tune,
              "Only the tuning benchmark: tune_s, a 200-evaluation BOBYQA tuning of 3 gains over 27 runs of "
              "case3_right_turn (tens of minutes on both cores), and tune_eval_s");
  c->add_option("--tune-budget", args->tune_budget,
                "Evaluations of the --tune benchmark (below 200: tune_eval_s measured, tune_s not)")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  c->add_option("--cpu", args->cpu, "Run the one-core figures on this CPU (sched_setaffinity)")
      ->check(CLI::Range(0, 1023));
  return [c, args]() -> int { return c->parsed() ? DoBench(*args) : -1; };
}

}  // namespace snakesim::app
