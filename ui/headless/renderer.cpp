#include "ui/headless/renderer.h"

#include "imgui_impl_opengl3.h"
#include "imgui_impl_opengl3_loader.h"
#include "ui/screenshot.h"
#include "ui/style.h"
#include "ui/viewport.h"

namespace snakesim::ui {

HeadlessRenderer::HeadlessRenderer(int width, int height, float scale)
    : width_(width), height_(height), scale_(scale) {
  gl_ = std::make_unique<OffscreenContext>(width, height);
  if (!gl_->ok()) {
    error_ = gl_->error();
    return;
  }
  ImGuiContext* previous = ImGui::GetCurrentContext();
  imgui_ = ImGui::CreateContext();
  ImGui::SetCurrentContext(imgui_);
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // a rendered frame never depends on a user's saved layout
  io.DisplaySize = ImVec2(static_cast<float>(width), static_cast<float>(height));
  SetupStyle(scale);
  if (!ImGui_ImplOpenGL3_Init("#version 330")) error_ = "the ImGui OpenGL 3 backend failed to start";
  if (previous) ImGui::SetCurrentContext(previous);
}

HeadlessRenderer::~HeadlessRenderer() {
  if (!imgui_) return;
  gl_->make_current();
  ImGuiContext* previous = ImGui::GetCurrentContext();
  ImGui::SetCurrentContext(imgui_);
  if (ImGui::GetIO().BackendRendererUserData) ImGui_ImplOpenGL3_Shutdown();
  ImGui::DestroyContext(imgui_);
  ImGui::SetCurrentContext(previous == imgui_ ? nullptr : previous);
}

ImGuiIO& HeadlessRenderer::io() {
  ImGui::SetCurrentContext(imgui_);
  return ImGui::GetIO();
}

void HeadlessRenderer::frame(UiState& ui, const Session& s, RequestQueue& q, const FrameInput& in,
                             bool rasterize) {
  if (!ok()) return;
  gl_->make_current();
  ImGui::SetCurrentContext(imgui_);
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(static_cast<float>(width_), static_cast<float>(height_));
  io.DeltaTime = static_cast<float>(in.dt > 0. ? in.dt : 1. / 60.);
  ui.content_scale = scale_;
  ImGui_ImplOpenGL3_NewFrame();
  ImGui::NewFrame();
  DrawFrame(ui, s, q, in);
  ImGui::Render();
  if (!rasterize) return;
  glViewport(0, 0, width_, height_);
  const ImVec4 bg = ImGui::ColorConvertU32ToFloat4(kGroundColor);
  glClearColor(bg.x, bg.y, bg.z, 1.f);
  glClear(GL_COLOR_BUFFER_BIT);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

void HeadlessRenderer::draw(const std::function<void(ImDrawList*)>& fn, ImU32 clear) {
  if (!ok()) return;
  gl_->make_current();
  ImGui::SetCurrentContext(imgui_);
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(static_cast<float>(width_), static_cast<float>(height_));
  io.DeltaTime = 1.f / 60.f;
  ImGui_ImplOpenGL3_NewFrame();
  ImGui::NewFrame();
  fn(ImGui::GetBackgroundDrawList());
  ImGui::Render();
  glViewport(0, 0, width_, height_);
  const ImVec4 bg = ImGui::ColorConvertU32ToFloat4(clear);
  glClearColor(bg.x, bg.y, bg.z, 1.f);
  glClear(GL_COLOR_BUFFER_BIT);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

std::vector<unsigned char> HeadlessRenderer::pixels() {
  if (!ok()) return {};
  gl_->make_current();
  return ReadFramebuffer(width_, height_);
}

}  // namespace snakesim::ui
