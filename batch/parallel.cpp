#include "batch/parallel.h"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <exception>
#include <filesystem>
#include <mutex>
#include <thread>

namespace snakesim {

std::vector<RunResult> RunScenariosInParallel(const std::vector<Scenario>& scenarios, int jobs_wanted,
                                              const std::vector<RunOptions>& options,
                                              const std::function<void(int, int)>& progress) {
  const int total = static_cast<int>(scenarios.size());
  std::vector<RunResult> results(total);
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  const int jobs = std::max(1, std::min(total, jobs_wanted > 0 ? jobs_wanted : static_cast<int>(hw)));
  std::atomic<int> next{0};
  int done = 0;
  std::mutex mu;
  std::exception_ptr error;
  auto worker = [&]() {
    for (int k; (k = next++) < total;) {
      try {
        results[k] =
            RunScenario(scenarios[k], k < static_cast<int>(options.size()) ? options[k] : RunOptions{});
      } catch (...) {
        std::lock_guard<std::mutex> lock(mu);
        if (!error) error = std::current_exception();
        next = total;  // stop handing out work
      }
      std::lock_guard<std::mutex> lock(mu);
      ++done;
      if (progress) progress(done, total);
    }
  };
  std::vector<std::thread> threads;
  for (int j = 0; j < jobs; ++j) threads.emplace_back(worker);
  for (std::thread& t : threads) t.join();
  if (error) std::rethrow_exception(error);
  return results;
}

std::vector<RunResult> RunScenariosInParallel(const std::vector<Scenario>& scenarios, int jobs,
                                              const std::string& runs_dir,
                                              const std::function<void(int, int)>& progress) {
  std::vector<RunOptions> options(runs_dir.empty() ? 0 : scenarios.size());
  for (size_t k = 0; k < options.size(); ++k)
    options[k].out_dir = (std::filesystem::path(runs_dir) / fmt::format("{:03d}", k)).string();
  return RunScenariosInParallel(scenarios, jobs, options, progress);
}

}  // namespace snakesim
