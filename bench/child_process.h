#pragma once
// Child processes of `snakesim bench` (reproduce_s, py_step_us): this executable's path, a spawned child
// with its output in a log file, and the log's last line for messages.
#include <string>
#include <vector>

namespace snakesim::bench {

// /proc/self/exe, or "" if unreadable.
std::string SelfExe();
// Runs exe with args, stdout and stderr to log; env: extra NAME=VALUE entries before the inherited
// environment. Returns the exit status, 128 + signal, or −1 if it could not start.
int Spawn(const std::string& exe, const std::vector<std::string>& args, const std::string& log,
          const std::vector<std::string>& env = {});
// The last non-empty line of a file ("" if none).
std::string LastLine(const std::string& path);

}  // namespace snakesim::bench
