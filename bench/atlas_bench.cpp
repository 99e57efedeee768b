#include "bench/atlas_bench.h"

#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "bench/child_process.h"

namespace snakesim::bench {

Figure AtlasBenchFigure(const BenchOptions& o) {
  Figure f = MakeFigure("atlas_s", 0., "s", 240.);
  if (!o.atlas) {
    f.missing = "not run (--quick or --no-atlas)";
    return f;
  }
  const std::string exe = SelfExe();
  if (exe.empty()) {
    f.missing = "cannot read /proc/self/exe";
    return f;
  }
  std::string tmpl = (std::filesystem::temp_directory_path() / "snakesim_bench_atlas_XXXXXX").string();
  if (!mkdtemp(tmpl.data())) {
    f.missing = "cannot create a temporary directory";
    return f;
  }
  const std::string dir = tmpl, log = dir + "/log.txt";
  const double t0 = WallSeconds();
  const int rc = Spawn(exe,
                       {"atlas", "case2_right_turn", "--joints", "all", "--times", "0,25,50", "--seeds",
                        "1,2,3", "--jobs", "2", "--out", dir + "/out"},
                       log);
  f.value = WallSeconds() - t0;
  if (rc != 0) {
    f.missing = fmt::format("`snakesim atlas` exited with {} after {:.0f} s ({}: {})", rc, f.value, log,
                            LastLine(log));
    return f;  // the log stays for a person to read
  }
  std::filesystem::remove_all(dir);
  return f;
}

}  // namespace snakesim::bench
