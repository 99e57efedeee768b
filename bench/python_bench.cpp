#include "bench/python_bench.h"

#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "bench/child_process.h"

namespace snakesim::bench {

Figure PythonStepFigure(const BenchOptions& o, double loop_truth_n10_us) {
  Figure f = MakeFigure("py_step_us", 0., "us", loop_truth_n10_us > 0. ? 1.5 * loop_truth_n10_us + 2. : 0.);
#if defined(SNAKESIM_PYTHON_EXECUTABLE) && defined(SNAKESIM_PYTHON_DIR)
  namespace fs = std::filesystem;
  const std::string python = SNAKESIM_PYTHON_EXECUTABLE, dir = SNAKESIM_PYTHON_DIR;
  if (!fs::exists(python)) {
    f.missing = fmt::format("no Python interpreter at {} (Debian: python3)", python);
    return f;
  }
  if (!fs::exists(fs::path(dir) / "snakesim" / "__init__.py")) {
    f.missing =
        fmt::format("the Python module is not built in {} (cmake --build: target snakesim_python)", dir);
    return f;
  }
  std::string tmpl = (fs::temp_directory_path() / "snakesim_bench_python_XXXXXX").string();
  if (!mkdtemp(tmpl.data())) {
    f.missing = "cannot create a temporary directory";
    return f;
  }
  const std::string log = tmpl + "/log.txt";
  const char* old = std::getenv("PYTHONPATH");
  const std::string path = "PYTHONPATH=" + dir + (old && *old ? ":" + std::string(old) : "");
  const int rc = Spawn(python,
                       {"-m", "snakesim._bench", "--n", "10", "--repeats", std::to_string(o.repeats),
                        "--batch-seconds", fmt::format("{}", o.batch_seconds)},
                       log, {path});
  const std::string last = LastLine(log);
  const std::string tag = "py_step_us ";
  if (rc != 0 || last.rfind(tag, 0) != 0) {
    f.missing = fmt::format("`{} -m snakesim._bench` exited with {} ({}: {})", python, rc, log, last);
    return f;  // the log stays for a person to read
  }
  f.value = std::strtod(last.c_str() + tag.size(), nullptr);
  fs::remove_all(tmpl);
#else
  (void)o;
  f.missing = "built without the Python module (SNAKESIM_PYTHON=OFF)";
#endif
  return f;
}

}  // namespace snakesim::bench
