#include "bench/reproduce_bench.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

extern char** environ;

namespace snakesim::bench {

namespace {

std::string SelfExe() {
  std::array<char, 4096> buf{};
  const ssize_t len = readlink("/proc/self/exe", buf.data(), buf.size() - 1);
  return len > 0 ? std::string(buf.data(), static_cast<size_t>(len)) : std::string();
}

// Runs exe with args, stdout and stderr to log. Returns the exit status, or −1 if it could not start.
int Spawn(const std::string& exe, const std::vector<std::string>& args, const std::string& log) {
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(exe.c_str()));
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, exe.c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) return -1;
  int status = 0;
  if (waitpid(pid, &status, 0) != pid) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

std::string LastLine(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "r");
  if (!f) return "";
  std::string last, line;
  for (int c; (c = std::fgetc(f)) != EOF;) {
    if (c == '\n') {
      if (!line.empty()) last = line;
      line.clear();
    } else {
      line += static_cast<char>(c);
    }
  }
  std::fclose(f);
  return line.empty() ? last : line;
}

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
