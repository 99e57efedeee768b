#include "io/assets.h"

#include <algorithm>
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
    for (const fs::path& c : {exe.parent_path() / "assets", exe.parent_path().parent_path() / "assets",
                              exe.parent_path().parent_path().parent_path() / "assets"})
      if (fs::is_directory(c / "scenarios")) return c.string();
  }
#ifdef SNAKESIM_SOURCE_DIR
  return std::string(SNAKESIM_SOURCE_DIR) + "/assets";
#else
  return "assets";
#endif
}

std::string ResolveScenarioPath(const std::string& name) {
  if (fs::is_regular_file(name)) return name;
  const fs::path dir = fs::path(AssetsDir()) / "scenarios";
  for (const fs::path& c : {dir / name, dir / (name + ".json"), dir / "paper" / (name + ".json")})
    if (fs::is_regular_file(c)) return c.string();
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
