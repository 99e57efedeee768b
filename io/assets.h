#pragma once
// The asset registry: where assets/ is, and scenario names. A name ("default", "paper/case1_right_turn")
// or a path resolves to a scenario file under assets/scenarios/ (NAME, NAME.json or paper/NAME.json).
#include <string>
#include <vector>

namespace snakesim {

// The directory holding the assets (scenarios/, report/, fonts/): $SNAKESIM_ASSETS; else, from the
// executable's directory, PREFIX/share/snakesim/assets when installed, or the checkout's assets/ above a
// build tree; else the compiled-in source dir. The scenario registry: a name ("default",
// "paper/case1_right_turn") or a path resolves to a file.
std::string AssetsDir();
// A path that exists but is not a regular file (a directory, FIFO, device, socket, a symbolic link loop or
// a dangling link) throws InputError saying what it is.
std::string ResolveScenarioPath(const std::string& name_or_path);
// "is a directory, not a scenario file", … for such a path; "" for a regular file or a path that is not
// there.
std::string DescribeNonRegularFile(const std::string& path);
std::vector<std::string> ListScenarios();  // registry names, sorted

}  // namespace snakesim
