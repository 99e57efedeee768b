#pragma once
// Keyboard input for ImGui 1.86, which has no input queue: its GLFW backend sets io.KeysDown[key] on press
// and clears it on release, and a frame sees only the state, so a key pressed and released between two
// frames (a quick tap, xdotool, a slow llvmpipe frame) is never seen, and two presses of one key between two
// frames count once. KeyRelay queues every key event (in order) and hands ImGui, before each frame, the
// events up to the first that would make a key change twice in that frame: every press reaches a frame of
// its own (n quick presses of one key take 2n frames), and the order of all events, modifiers included, is
// kept, so that Ctrl still holds when a quick Ctrl+E's E is seen. (Mouse clicks need no help: the backend
// already latches presses.)
#include <deque>
#include <vector>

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
  struct Event {
    int key, scancode, action, mods;
  };
  static void OnKey(GLFWwindow* window, int key, int scancode, int action, int mods);
  std::deque<Event> queue_;
  std::vector<int> changed_;  // keys changed in the frame being delivered to
};

}  // namespace snakesim::app
