#include "bench/reproduce_bench.h"

#include <fmt/format.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "bench/child_process.h"

namespace snakesim::bench {

namespace {

bool HasSubcommand(const std::string& help_log, const std::string& name) {
  std::FILE* f = std::fopen(help_log.c_str(), "r");
  if (!f) return false;
  std::array<char, 1024> line{};
  bool found = false;
  const std::string prefix = "  " + name + " ";
  while (!found && std::fgets(line.data(), static_cast<int>(line.size()), f))
    found = std::string(line.data()).rfind(prefix, 0) == 0;
  std::fclose(f);
  return found;
}

}  // namespace

Figure ReproduceFigure(const BenchOptions& o) {
  Figure f = MakeFigure("reproduce_s", 0., "s", 180.);
  if (!o.reproduce) {
    f.missing = "not run (--quick or --no-reproduce)";
    return f;
  }
  const std::string exe = SelfExe();
  if (exe.empty()) {
    f.missing = "cannot read /proc/self/exe";
    return f;
  }
  std::string tmpl = (std::filesystem::temp_directory_path() / "snakesim_bench_reproduce_XXXXXX").string();
  if (!mkdtemp(tmpl.data())) {
    f.missing = "cannot create a temporary directory";
    return f;
  }
  const std::string dir = tmpl, log = dir + "/log.txt";
  // Does this executable have the command? Its --help lists the subcommands, one a line ("  reproduce  …").
  // (`snakesim reproduce --help` would not tell: CLI11 answers --help before it rejects an unknown word.)
  if (Spawn(exe, {"--help"}, log) != 0 || !HasSubcommand(log, "reproduce")) {
    f.missing = "this snakesim has no `reproduce` command (issue 4): nothing to time";
    std::filesystem::remove_all(dir);
    return f;
  }
  const double t0 = WallSeconds();
  const int rc = Spawn(exe, {"reproduce", "--out", dir + "/out", "--jobs", "2"}, log);
  f.value = WallSeconds() - t0;
  if (rc != 0) {
    f.missing = fmt::format("`snakesim reproduce` exited with {} after {:.0f} s ({}: {})", rc, f.value, log,
                            LastLine(log));
    return f;  // the log stays for a person to read
  }
  std::filesystem::remove_all(dir);
  return f;
}

}  // namespace snakesim::bench
