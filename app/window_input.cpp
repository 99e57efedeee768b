#include "app/window_input.h"

#include <GLFW/glfw3.h>

#include <algorithm>

#include "imgui_impl_glfw.h"

namespace snakesim::app {

void KeyRelay::install(GLFWwindow* window) {
  glfwSetWindowUserPointer(window, this);
  glfwSetKeyCallback(window, &KeyRelay::OnKey);
}

void KeyRelay::OnKey(GLFWwindow* window, int key, int scancode, int action, int mods) {
  auto* self = static_cast<KeyRelay*>(glfwGetWindowUserPointer(window));
  if (!self) {
    ImGui_ImplGlfw_KeyCallback(window, key, scancode, action, mods);
    return;
  }
  self->queue_.push_back({key, scancode, action, mods});
}

void KeyRelay::deliver(GLFWwindow* window) {
  changed_.clear();
  while (!queue_.empty()) {
    const Event e = queue_.front();
    // A repeat changes nothing a frame can see twice (ImGui makes its own repeats from the held state).
    const bool change = e.action != GLFW_REPEAT;
    if (change && std::find(changed_.begin(), changed_.end(), e.key) != changed_.end()) break;
    if (change) changed_.push_back(e.key);
    queue_.pop_front();
    ImGui_ImplGlfw_KeyCallback(window, e.key, e.scancode, e.action, e.mods);
  }
}

}  // namespace snakesim::app
