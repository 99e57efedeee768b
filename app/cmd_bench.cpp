// `snakesim bench [--json FILE] [--quick]`: prints every benchmark figure with its target, and writes them
// as one JSON object keyed by figure.
#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "bench/loop_bench.h"
#include "io/atomic_file.h"

namespace snakesim::app {

namespace {
struct BenchArgs {
  std::string json;
  bool quick = false;
};

int DoBench(const BenchArgs& a) {
  bench::BenchOptions o;
  if (a.quick) {
    o.repeats = 3;
    o.batch_seconds = 0.05;
    o.sizes = {5, 10, 20};
  }
  std::cout << fmt::format("snakesim bench: medians of {} batches of >= {} s, one core\n", o.repeats,
                           o.batch_seconds);
  std::vector<bench::Figure> figs = bench::LoopFigures(o);
  nlohmann::ordered_json j;
  int missed = 0;
  for (const bench::Figure& f : figs) {
    std::string verdict;
    if (f.target > 0.) {
      const bool ok = f.higher_is_better ? f.value >= f.target : f.value <= f.target;
      verdict = fmt::format("  (target {} {}: {})", f.higher_is_better ? ">=" : "<=", f.target, ok ? "met" : "MISSED");
      missed += ok ? 0 : 1;
    }
    std::cout << fmt::format("{:<32} {:>12.4g} {}{}\n", f.key, f.value, f.unit, verdict);
    j[f.key] = f.value;
  }
  if (!a.json.empty()) {
    WriteFileAtomically(a.json, j.dump(2) + "\n");
    std::cout << "wrote " << a.json << "\n";
  }
  std::cout << (missed ? fmt::format("{} target(s) missed\n", missed) : std::string("all targets met\n"));
  return 0;
}
}  // namespace

Action AddBenchCommand(CLI::App& app) {
  auto args = std::make_shared<BenchArgs>();
  CLI::App* c = app.add_subcommand("bench", "Measure per-step costs, real-time factors and frame times");
  c->add_option("--json", args->json, "Also write the figures to this JSON file");
  c->add_flag("--quick", args->quick, "Fewer sizes and shorter batches (a smoke run)");
  return [c, args]() -> int { return c->parsed() ? DoBench(*args) : -1; };
}

}  // namespace snakesim::app
