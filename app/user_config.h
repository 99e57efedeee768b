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
// width × height in unscaled screen units (what GuiOptions and window.ini mean).
void SaveWindowSize(const UserConfig& c, int width, int height);

// The window's size to save, unscaled. Where window coordinates are pixels (X11, Windows: the framebuffer
// is as large as the window), GLFW_SCALE_TO_MONITOR made the window content_scale times the size asked
// for: saving that would grow the window at every start on a HiDPI screen. Where they are points (macOS,
// Wayland: the framebuffer is larger), the window size is already unscaled.
void UnscaledWindowSize(int window_w, int window_h, int framebuffer_w, int framebuffer_h,
                        double content_scale, int* w, int* h);

}  // namespace snakesim::app
