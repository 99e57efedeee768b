// The window's key queue (session/key_queue.h): the frames a sequence of key events is split into, as the
// window's KeyRelay hands them to ImGui, and what each frame sees of the keys' state.
#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

#include "session/key_queue.h"
#include "session/keys.h"

namespace snakesim {
namespace {

constexpr int kRelease = 0, kPress = 1, kRepeat = 2;

// The key state after each frame (keys held, as a string of codes) and the presses each frame saw, when the
// whole sequence is queued between two frames (a slow frame).
struct Frames {
  std::vector<std::vector<int>> pressed;  // per frame: the keys pressed in it
  std::vector<std::map<int, bool>> down;  // per frame: the state ImGui samples
};

Frames Split(std::deque<KeyEvent> q) {
  Frames f;
  std::map<int, bool> down;
  while (!q.empty()) {
    const std::size_t k = KeyEventsForFrame(q);
    EXPECT_GT(k, 0u) << "a frame takes at least one event";
    if (k == 0) break;
    std::vector<int> pressed;
    for (std::size_t i = 0; i < k; ++i) {
      const KeyEvent e = q.front();
      q.pop_front();
      if (e.action == kPress) pressed.push_back(e.key), down[e.key] = true;
      if (e.action == kRelease) down[e.key] = false;
    }
    f.pressed.push_back(pressed);
    f.down.push_back(down);
  }
  return f;
}

KeyEvent Ev(int key, int action) { return {key, 0, action, 0}; }

TEST(KeyQueue, XdotoolsCtrlEKeepsCtrlDownInTheFrameThatSeesE) {
  // xdotool `key ctrl+e` as the window received it (tests/e2e_gui.sh): Ctrl is released before E.
  const Frames f = Split({Ev(key::kLeftControl, kPress), Ev(key::kE, kPress), Ev(key::kLeftControl, kRelease),
                          Ev(key::kE, kRelease)});
  ASSERT_GE(f.down.size(), 2u);
  EXPECT_EQ(f.pressed[0], (std::vector<int>{key::kLeftControl, key::kE}));
  EXPECT_TRUE(f.down[0].at(key::kLeftControl)) << "the frame that sees E must see Ctrl held";
  EXPECT_TRUE(f.down[0].at(key::kE));
  EXPECT_FALSE(f.down.back().at(key::kLeftControl));
  EXPECT_FALSE(f.down.back().at(key::kE));
}

TEST(KeyQueue, ACtrlPressedInTheLastFrameStillHoldsForE) {
  // The same events as they reached the window under load (tests/e2e_gui.sh, logged): Ctrl's press came
  // alone in one poll, then E's press, Ctrl's release and E's release in the next. Rule 1 alone took E's
  // press and Ctrl's release into one frame, which then saw E without Ctrl (the export was lost).
  const std::deque<KeyEvent> next = {Ev(key::kE, kPress), Ev(key::kLeftControl, kRelease),
                                     Ev(key::kE, kRelease)};
  EXPECT_EQ(KeyEventsForFrame(next), 1u);
}

TEST(KeyQueue, QuickTapsOfOneKeyEachReachAFrame) {
  std::deque<KeyEvent> q;
  for (int k = 0; k < 3; ++k) q.push_back(Ev(key::kLeft, kPress)), q.push_back(Ev(key::kLeft, kRelease));
  const Frames f = Split(q);
  int presses = 0;
  for (const std::vector<int>& p : f.pressed) presses += static_cast<int>(p.size());
  EXPECT_EQ(presses, 3);
  EXPECT_EQ(f.down.size(), 6u) << "a press and its release never share a frame";
}

TEST(KeyQueue, DifferentKeysShareAFrameAndRepeatsNeverEndOne) {
  const Frames f = Split({Ev(key::kA, kPress), Ev(key::kW, kPress), Ev(key::kA, kRepeat),
                          Ev(key::kW, kRepeat), Ev(key::kF12, kPress)});
  ASSERT_EQ(f.down.size(), 1u);
  EXPECT_EQ(f.pressed[0], (std::vector<int>{key::kA, key::kW, key::kF12}));
}

TEST(KeyQueue, AModifierReleasedBeforeAnyOtherPressGoesAtOnce) {
  // Shift tapped alone, then N: the Shift release need not wait (no key was pressed under it this frame).
  const Frames f = Split({Ev(key::kLeftShift, kPress), Ev(key::kLeftShift, kRelease), Ev(key::kN, kPress)});
  // Rule 1 splits the Shift press from its release; the release then shares a frame with N's press.
  ASSERT_EQ(f.down.size(), 2u);
  EXPECT_FALSE(f.down[1].at(key::kLeftShift));
  EXPECT_TRUE(f.down[1].at(key::kN));
}

}  // namespace
}  // namespace snakesim
