#include "app/window_input.h"

#include <GLFW/glfw3.h>

#include "imgui_impl_glfw.h"

namespace snakesim::app {

void KeyRelay::install(GLFWwindow* window) {
  glfwSetWindowUserPointer(window, this);
  glfwSetKeyCallback(window, &KeyRelay::OnKey);
}

void KeyRelay::OnKey(GLFWwindow* window, int key, int scancode, int action, int mods) {
  auto* self = static_cast<KeyRelay*>(glfwGetWindowUserPointer(window));
  if (self && action == GLFW_PRESS) self->pressed_since_poll_ = true;
  // Once a key went down in this batch of events, every later release waits (in order) for the frame,
  // so that Ctrl still holds when a quick Ctrl+E's E is seen.
  if (self && action == GLFW_RELEASE && self->pressed_since_poll_) {
    self->held_.push_back({key, scancode, mods});
    return;
  }
  ImGui_ImplGlfw_KeyCallback(window, key, scancode, action, mods);
}

void KeyRelay::before_events(GLFWwindow* window) {
  for (const Event& e : held_) ImGui_ImplGlfw_KeyCallback(window, e.key, e.scancode, GLFW_RELEASE, e.mods);
  held_.clear();
  pressed_since_poll_ = false;
}

}  // namespace snakesim::app
