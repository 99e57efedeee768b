#include "session/output_dir.h"

#include <cstdlib>
#include <filesystem>

namespace snakesim {

namespace fs = std::filesystem;

std::string DefaultOutputDir() {
  const char* xdg = std::getenv("XDG_DATA_HOME");
  if (xdg && *xdg && fs::path(xdg).is_absolute()) return (fs::path(xdg) / "snakesim").string();
  const char* home = std::getenv("HOME");
  if (home && *home) return (fs::absolute(home) / ".local" / "share" / "snakesim").string();
  return "";
}

std::string TimeStamp(std::time_t t) {
  std::tm tm{};
  localtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y%m%d-%H%M%S", &tm);
  return buf;
}

std::string UniqueOutputPath(const std::string& dir, const std::string& prefix, const std::string& ext,
                             std::time_t now) {
  std::error_code ec;
  const fs::path base = fs::absolute(dir.empty() ? fs::path(".") : fs::path(dir), ec).lexically_normal();
  const std::string stem = prefix + "-" + TimeStamp(now);
  for (int k = 1;; ++k) {
    const fs::path p = base / (k == 1 ? stem + ext : stem + "-" + std::to_string(k) + ext);
    if (!fs::exists(p, ec)) return p.string();
  }
}

}  // namespace snakesim
