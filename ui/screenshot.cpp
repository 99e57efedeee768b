#include "ui/screenshot.h"

#include <stb_image_write.h>

#include <ctime>
#include <filesystem>

#include "imgui_impl_opengl3_loader.h"
#include "session/output_dir.h"

namespace snakesim::ui {

std::vector<unsigned char> ReadFramebuffer(int w, int h) {
  std::vector<unsigned char> px(static_cast<std::size_t>(w) * h * 4);
  if (w <= 0 || h <= 0 || !glReadPixels) return {};
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  const std::size_t row = static_cast<std::size_t>(w) * 4;
  std::vector<unsigned char> tmp(row);
  for (int y = 0; y < h / 2; ++y) {
    unsigned char* a = px.data() + y * row;
    unsigned char* b = px.data() + (h - 1 - y) * row;
    std::copy(a, a + row, tmp.data());
    std::copy(b, b + row, a);
    std::copy(tmp.data(), tmp.data() + row, b);
  }
  for (std::size_t i = 3; i < px.size(); i += 4) px[i] = 255;  // the window's alpha is not the image's
  return px;
}

std::string WritePng(const std::string& path, const std::vector<unsigned char>& rgba, int w, int h) {
  if (rgba.size() != static_cast<std::size_t>(w) * h * 4) return "no pixels to write";
  std::error_code ec;
  const auto dir = std::filesystem::path(path).parent_path();
  if (!dir.empty()) std::filesystem::create_directories(dir, ec);
  if (!stbi_write_png(path.c_str(), w, h, 4, rgba.data(), w * 4)) return path + ": cannot write the PNG";
  return "";
}

std::string ScreenshotPath(const std::string& dir) {
  return UniqueOutputPath(dir, "snakesim", ".png", std::time(nullptr));
}

}  // namespace snakesim::ui
