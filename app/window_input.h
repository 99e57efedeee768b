#pragma once
// Keyboard input for ImGui 1.86, which has no input queue: its GLFW backend sets io.KeysDown[key] on press
// and clears it on release, so a key pressed and released between two frames (a quick tap, xdotool, a
// slow llvmpipe frame) is never seen. KeyRelay forwards presses at once and holds back the releases that
// follow a press in the same batch of events until the next frame has seen the keys down. (Mouse clicks need
// no help: the backend already latches presses.)
#include <vector>

struct GLFWwindow;

namespace snakesim::app {

class KeyRelay {
 public:
  // Replaces the key callback that ImGui_ImplGlfw_InitForOpenGL(window, true) installed; uses the window's
  // user pointer.
  void install(GLFWwindow* window);
  // Call before each glfwPollEvents(): delivers the releases held back since the last one (the frame in
  // between has seen those keys down).
  void before_events(GLFWwindow* window);

 private:
  struct Event {
    int key, scancode, mods;
  };
  static void OnKey(GLFWwindow* window, int key, int scancode, int action, int mods);
  bool pressed_since_poll_ = false;
  std::vector<Event> held_;  // releases to deliver after the next frame
};

}  // namespace snakesim::app
