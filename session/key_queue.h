#pragma once
// The key events one window frame may see (app/window_input.h KeyRelay). ImGui 1.86 samples the keys'
// state once a frame, so the window queues every key event and hands a frame the longest prefix of the
// queue that keeps two rules:
//   1. a key changes at most once a frame: a press and its release reach different frames, so a quick tap
//      (or n taps of one key between two frames) is seen as n presses;
//   2. a modifier (Shift, Ctrl, Alt, Super) released after another key's press waits for the next frame, so
//      the frame sees the chord: xdotool's `key ctrl+e`, and a fast hand, release Ctrl before E.
// Repeats change nothing a frame can see twice (ImGui makes its own from the held state) and never end a
// frame. The codes and actions are GLFW's (session/keys.h says why).
#include <cstddef>
#include <deque>

namespace snakesim {

struct KeyEvent {
  int key = 0, scancode = 0;
  int action = 0;  // 0 released, 1 pressed, 2 repeated (GLFW_RELEASE, GLFW_PRESS, GLFW_REPEAT)
  int mods = 0;
};

bool IsModifierKey(int key);  // Shift, Ctrl, Alt, Super, left and right

// How many events at the front of `queue` the next frame takes (rules 1 and 2 above).
std::size_t KeyEventsForFrame(const std::deque<KeyEvent>& queue);

}  // namespace snakesim
