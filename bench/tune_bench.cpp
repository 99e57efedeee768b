#include "bench/tune_bench.h"

#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "bench/child_process.h"

namespace snakesim::bench {

std::vector<Figure> TuneBenchFigures(int budget) {
  constexpr int kBudget = 200;
  Figure total = MakeFigure("tune_s", 0., "s", 1800.), per = MakeFigure("tune_eval_s", 0., "s");
  const std::string exe = SelfExe();
  std::string tmpl = (std::filesystem::temp_directory_path() / "snakesim_bench_tune_XXXXXX").string();
  if (exe.empty() || !mkdtemp(tmpl.data())) {
    total.missing = per.missing = "cannot read /proc/self/exe or create a temporary directory";
    return {total, per};
  }
  const std::string dir = tmpl, log = dir + "/log.txt";
  const double t0 = WallSeconds();
  const int rc = Spawn(exe,
                       {"tune",
                        "case3_right_turn",
                        "--param",
                        "controller.gains.K_w2.0",
                        "--range",
                        "50:2000",
                        "--log",
                        "--param",
                        "controller.gains.K_w1.0",
                        "--range",
                        "0.5:8",
                        "--log",
                        "--param",
                        "controller.gains.K_phi",
                        "--tie",
                        "--range",
                        "1:100",
                        "--log",
                        "--joints",
                        "all",
                        "--times",
                        "0,25,50",
                        "--tune-seeds",
                        "1",
                        "--objective",
                        "recovery_ratio",
                        "--budget",
                        std::to_string(budget),
                        "--jobs",
                        "2",
                        "--out",
                        dir + "/out"},
                       log);
  const double wall = WallSeconds() - t0;
  if (rc != 0) {
    total.missing = per.missing =
        fmt::format("`snakesim tune` exited with {} after {:.0f} s ({}: {})", rc, wall, log, LastLine(log));
    return {total, per};  // the log stays for a person to read
  }
  std::filesystem::remove_all(dir);
  per.value = wall / budget;  // the evaluation on no evaluation seeds costs nothing
  if (budget >= kBudget)
    total.value = wall;
  else
    total.missing = fmt::format(
        "--tune-budget {}: {} evaluations measured, {:.0f} s; 200 x tune_eval_s = {:.0f} s "
        "projected, not measured",
        budget, budget, wall, kBudget * per.value);
  return {total, per};
}

}  // namespace snakesim::bench
