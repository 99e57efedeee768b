#pragma once
// The UI rendered without a window: an OSMesa context, its own ImGui context with the OpenGL 3 backend,
// and the same frame function as the window (ui/frame.h). Input is ImGui's own state (io().MousePos,
// io().MouseDown[], io().KeysDown[] with ui/keys.h codes), set before each frame.
#include <imgui.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "ui/frame.h"
#include "ui/headless/offscreen.h"

namespace snakesim::ui {

class HeadlessRenderer {
 public:
  HeadlessRenderer(int width, int height, float scale = 1.f);
  ~HeadlessRenderer();
  HeadlessRenderer(const HeadlessRenderer&) = delete;
  HeadlessRenderer& operator=(const HeadlessRenderer&) = delete;

  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }
  int width() const { return width_; }
  int height() const { return height_; }
  float scale() const { return scale_; }

  // Draws and renders one frame of the UI (DrawFrame between NewFrame and Render). Requests are posted to
  // q, as in the window: the caller applies them (AdvanceFrame). rasterize = false builds the frame
  // (input, layout, requests) without drawing pixels: scripts only pay llvmpipe for their screenshots.
  void frame(UiState& ui, const Session& s, RequestQueue& q, const FrameInput& in, bool rasterize = true);
  // A frame of custom drawing (figures): fn draws on the full-image background draw list.
  void draw(const std::function<void(ImDrawList*)>& fn, ImU32 clear = IM_COL32(255, 255, 255, 255));
  // The last frame, RGBA, top row first.
  std::vector<unsigned char> pixels();
  ImGuiIO& io();

 private:
  int width_, height_;
  float scale_;
  std::unique_ptr<OffscreenContext> gl_;
  ImGuiContext* imgui_ = nullptr;
  std::string error_;
};

}  // namespace snakesim::ui
