#include "app/window_input.h"

#include <GLFW/glfw3.h>

#include "imgui_impl_glfw.h"

namespace snakesim::app {

static_assert(GLFW_RELEASE == 0 && GLFW_PRESS == 1 && GLFW_REPEAT == 2, "session/key_queue.h's actions");
static_assert(GLFW_KEY_LEFT_SHIFT == 340 && GLFW_KEY_RIGHT_SUPER == 347, "session/key_queue.h's modifiers");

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
  for (std::size_t k = KeyEventsForFrame(queue_); k > 0; --k) {
    const KeyEvent e = queue_.front();
    queue_.pop_front();
    ImGui_ImplGlfw_KeyCallback(window, e.key, e.scancode, e.action, e.mods);
  }
}

}  // namespace snakesim::app
