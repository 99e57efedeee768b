#pragma once
// An OSMesa context (no display, no GPU): OpenGL 3.3 core on llvmpipe, or the compatibility profile if
// the core one cannot be created (docs/architecture.md, "The graphics stack on Debian 12"). Made current on
// construction, with the imgl3w loader filled from OSMesaGetProcAddress.
#include <string>
#include <vector>

namespace snakesim::ui {

class OffscreenContext {
 public:
  OffscreenContext(int width, int height);
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }
  bool make_current();
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  void* ctx_ = nullptr;  // OSMesaContext
  std::vector<unsigned char> buffer_;
  int width_, height_;
  std::string error_;
};

}  // namespace snakesim::ui
