#pragma once
// Per-user settings outside the repository: $XDG_CONFIG_HOME/snakesim (or ~/.config/snakesim) holds
// imgui.ini (panel layout) and window.ini (window size).
#include <string>

namespace snakesim::app {

struct UserConfig {
  std::string dir;        // "" when there is no home directory: nothing persists
  std::string imgui_ini;  // dir/imgui.ini
  int width = 1280, height = 800;
};

UserConfig LoadUserConfig();
void SaveWindowSize(const UserConfig& c, int width, int height);

}  // namespace snakesim::app
