#include "app/user_config.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace snakesim::app {

namespace fs = std::filesystem;

UserConfig LoadUserConfig() {
  UserConfig c;
  fs::path dir;
  if (const char* x = std::getenv("XDG_CONFIG_HOME"); x && *x)
    dir = fs::path(x) / "snakesim";
  else if (const char* h = std::getenv("HOME"); h && *h)
    dir = fs::path(h) / ".config" / "snakesim";
  else
    return c;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return c;
  c.dir = dir.string();
  c.imgui_ini = (dir / "imgui.ini").string();
  std::ifstream in(dir / "window.ini");
  std::string key;
  int v;
  while (in >> key >> v) {
    if (key == "width") c.width = std::clamp(v, 320, 16384);
    if (key == "height") c.height = std::clamp(v, 240, 16384);
  }
  return c;
}

void SaveWindowSize(const UserConfig& c, int width, int height) {
  if (c.dir.empty() || width <= 0 || height <= 0) return;
  std::ofstream out(fs::path(c.dir) / "window.ini");
  out << "width " << width << "\nheight " << height << "\n";
}

void UnscaledWindowSize(int window_w, int window_h, int framebuffer_w, int framebuffer_h,
                        double content_scale, int* w, int* h) {
  const bool pixels = framebuffer_w <= window_w && framebuffer_h <= window_h;
  const double k = pixels && content_scale > 1. ? content_scale : 1.;
  *w = static_cast<int>(std::lround(window_w / k));
  *h = static_cast<int>(std::lround(window_h / k));
}

}  // namespace snakesim::app
