#pragma once
// Reading back what was rendered (window or OSMesa), through the imgl3w loader: no direct libGL calls.
#include <string>
#include <vector>

namespace snakesim::ui {

// RGBA rows of the current framebuffer, top row first (glReadPixels gives them bottom-up).
std::vector<unsigned char> ReadFramebuffer(int width, int height);
// Writes the RGBA image as PNG; returns "" or an error message.
std::string WritePng(const std::string& path, const std::vector<unsigned char>& rgba, int width, int height);
// "DIR/snakesim-YYYYmmdd-HHMMSS[-k].png", not overwriting an existing file.
std::string ScreenshotPath(const std::string& dir);

}  // namespace snakesim::ui
