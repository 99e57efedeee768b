#pragma once
// Keyboard input for ImGui 1.86, which has no input queue: its GLFW backend sets io.KeysDown[key] on press
// and clears it on release, and a frame sees only the state, so a key pressed and released between two
// frames (a quick tap, xdotool, a slow llvmpipe frame) is never seen, and two presses of one key between two
// frames count once. KeyRelay queues every key event (in order) and hands ImGui, before each frame, the
// events session/key_queue.h's KeyEventsForFrame allows: every press reaches a frame of its own, and a
// modifier released after a letter's press waits a frame, so that Ctrl still holds when a quick Ctrl+E's E
// is seen. (Mouse clicks need no help: the backend already latches presses.)
#include <deque>

#include "session/key_queue.h"

struct GLFWwindow;

namespace snakesim::app {

class KeyRelay {
 public:
  // Replaces the key callback that ImGui_ImplGlfw_InitForOpenGL(window, true) installed; uses the window's
  // user pointer.
  void install(GLFWwindow* window);
  // Call after glfwPollEvents() and before the frame: delivers the queued events this frame may see.
  void deliver(GLFWwindow* window);
  std::size_t queued() const { return queue_.size(); }

 private:
  static void OnKey(GLFWwindow* window, int key, int scancode, int action, int mods);
  std::deque<KeyEvent> queue_;
};

}  // namespace snakesim::app
