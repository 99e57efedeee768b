// The per-user settings (app/user_config.h): imgui.ini and window.ini live in $XDG_CONFIG_HOME/snakesim,
// not in the repository or the working directory, and the saved window size is unscaled on HiDPI screens.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "app/user_config.h"

namespace snakesim::app {
namespace {

namespace fs = std::filesystem;

// Points XDG_CONFIG_HOME at a fresh directory for one test, and restores it after.
class ConfigHome {
 public:
  ConfigHome() : dir_(fs::path(SNAKESIM_BINARY_DIR) / "test_user_config") {
    if (const char* old = std::getenv("XDG_CONFIG_HOME")) old_ = old, had_ = true;
    fs::remove_all(dir_);
    setenv("XDG_CONFIG_HOME", dir_.c_str(), 1);
  }
  ~ConfigHome() {
    if (had_)
      setenv("XDG_CONFIG_HOME", old_.c_str(), 1);
    else
      unsetenv("XDG_CONFIG_HOME");
  }
  const fs::path& dir() const { return dir_; }

 private:
  fs::path dir_;
  std::string old_;
  bool had_ = false;
};

TEST(UiUserConfig, LayoutAndWindowSizeLiveInTheUserConfigDirectory) {
  ConfigHome home;
  UserConfig c = LoadUserConfig();
  EXPECT_EQ(fs::path(c.dir), home.dir() / "snakesim");
  EXPECT_TRUE(fs::is_directory(c.dir));
  EXPECT_EQ(fs::path(c.imgui_ini), home.dir() / "snakesim" / "imgui.ini");
  EXPECT_EQ(c.width, 1280);
  EXPECT_EQ(c.height, 800);
  SaveWindowSize(c, 900, 640);
  c = LoadUserConfig();
  EXPECT_EQ(c.width, 900);
  EXPECT_EQ(c.height, 640);
  // Nonsense in window.ini is clamped, not trusted.
  SaveWindowSize(c, 100000, 10);
  c = LoadUserConfig();
  EXPECT_EQ(c.width, 16384);
  EXPECT_EQ(c.height, 240);
}

TEST(UiUserConfig, TheSavedSizeIsUnscaled) {
  int w = 0, h = 0;
  // X11 at content scale 2: the window (and its framebuffer) is twice the 1280×800 asked for.
  UnscaledWindowSize(2560, 1600, 2560, 1600, 2., &w, &h);
  EXPECT_EQ(w, 1280);
  EXPECT_EQ(h, 800);
  // macOS / Wayland at scale 2: the window is in points already, the framebuffer in pixels.
  UnscaledWindowSize(1280, 800, 2560, 1600, 2., &w, &h);
  EXPECT_EQ(w, 1280);
  EXPECT_EQ(h, 800);
  // A normal screen.
  UnscaledWindowSize(1000, 700, 1000, 700, 1., &w, &h);
  EXPECT_EQ(w, 1000);
  EXPECT_EQ(h, 700);
}

}  // namespace
}  // namespace snakesim::app
