#include "session/key_queue.h"

#include <algorithm>
#include <vector>

namespace snakesim {

bool IsModifierKey(int key) { return key >= 340 && key <= 347; }  // GLFW_KEY_LEFT_SHIFT … RIGHT_SUPER

std::size_t KeyEventsForFrame(const std::deque<KeyEvent>& queue) {
  constexpr int kRelease = 0, kRepeat = 2;
  std::vector<int> changed;  // keys pressed or released in this frame
  bool plain_pressed = false;
  std::size_t k = 0;
  for (; k < queue.size(); ++k) {
    const KeyEvent& e = queue[k];
    if (e.action == kRepeat) continue;
    if (std::find(changed.begin(), changed.end(), e.key) != changed.end()) break;  // rule 1
    const bool modifier = IsModifierKey(e.key);
    if (modifier && e.action == kRelease && plain_pressed) break;  // rule 2
    changed.push_back(e.key);
    plain_pressed |= !modifier && e.action != kRelease;
  }
  return k;
}

}  // namespace snakesim
