#include "io/assets.h"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <filesystem>

#include "io/input_error.h"

namespace snakesim {
namespace fs = std::filesystem;

std::string AssetsDir() {
  if (const char* env = std::getenv("SNAKESIM_ASSETS")) return env;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    // Installed: PREFIX/bin/snakesim reads PREFIX/share/snakesim/assets (the .deb, cmake --install); then a
    // build tree inside the checkout (build/app/snakesim, build/tests/...) reads the checkout's assets/.
    const fs::path bin = exe.parent_path();
    for (const fs::path& c : {bin.parent_path() / "share" / "snakesim" / "assets", bin / "assets",
                              bin.parent_path() / "assets", bin.parent_path().parent_path() / "assets"})
      if (fs::is_directory(c / "scenarios")) return c.string();
  }
#ifdef SNAKESIM_SOURCE_DIR
  return std::string(SNAKESIM_SOURCE_DIR) + "/assets";
#else
  return "assets";
#endif
}

std::string DescribeNonRegularFile(const std::string& path) {
  std::error_code ec;
  const fs::file_status link = fs::symlink_status(path, ec);
  if (ec || link.type() == fs::file_type::not_found) return "";
  const fs::file_status st = fs::status(path, ec);
  if (ec && ec.value() == ELOOP) return "is a symbolic link loop (it resolves to itself), not a file";
  if (ec && ec != std::errc::no_such_file_or_directory) return "cannot be examined (" + ec.message() + ")";
  switch (st.type()) {
    case fs::file_type::regular:
      return "";
    case fs::file_type::not_found:
      return "is a dangling symbolic link (its target does not exist)";
    case fs::file_type::directory:
      return "is a directory, not a scenario file";
    case fs::file_type::fifo:
      return "is a named pipe (FIFO), not a scenario file (use - to read a scenario from standard input)";
    case fs::file_type::character:
    case fs::file_type::block:
      return "is a device, not a scenario file";
    case fs::file_type::socket:
      return "is a socket, not a scenario file";
    default:
      return "is not a regular file";
  }
}

std::string ResolveScenarioPath(const std::string& name) {
  std::error_code ec;
  if (fs::is_regular_file(name, ec)) return name;
  if (const std::string what = DescribeNonRegularFile(name); !what.empty())
    throw InputError(name + ": " + what);
  const fs::path dir = fs::path(AssetsDir()) / "scenarios";
  for (const fs::path& c : {dir / name, dir / (name + ".json"), dir / "paper" / (name + ".json"),
                            dir / "world" / (name + ".json"), dir / "failures" / (name + ".json")})
    if (fs::is_regular_file(c, ec)) return c.string();
  std::string known;
  for (const std::string& k : ListScenarios()) known += (known.empty() ? "" : ", ") + k;
  throw InputError(name + ": no such scenario file or registered scenario (known: " + known + ")");
}

std::vector<std::string> ListScenarios() {
  std::vector<std::string> out;
  const fs::path dir = fs::path(AssetsDir()) / "scenarios";
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec)) {
    if (it->path().extension() != ".json") continue;
    fs::path rel = fs::relative(it->path(), dir, ec);
    rel.replace_extension();
    out.push_back(rel.string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace snakesim
