// The key queue in front of Dear ImGui: every key change reaches a frame, and
// keys and text keep their order, however many events one slow frame holds.
#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "app/gui_key_queue.h"

namespace ms::app {
namespace {

KeyEvent press(int k) { return {false, k, 0, GLFW_PRESS, 0, 0}; }
KeyEvent release(int k) { return {false, k, 0, GLFW_RELEASE, 0, 0}; }
KeyEvent text(char c) { return {true, 0, 0, 0, 0, unsigned(c)}; }

// Frames as ImGui 1.86 sees them: the keys down at NewFrame, and the text.
struct Frames {
  std::vector<std::vector<int>> down;  // keys down in each frame
  std::string typed;
  std::vector<int> held;
  void run(KeyQueue& q) {
    while (q.pending()) {
      q.deliverFrame([&](const KeyEvent& e) {
        if (e.character)
          typed += char(e.codepoint);
        else if (e.action == GLFW_PRESS)
          held.push_back(e.key);
        else if (e.action == GLFW_RELEASE)
          std::erase(held, e.key);
      });
      down.push_back(held);
    }
  }
};

TEST(KeyQueue, ATapBetweenTwoFramesIsSeenByOne) {
  KeyQueue q;
  for (int i = 0; i < 5; ++i) q.push(press(GLFW_KEY_BACKSPACE)), q.push(release(GLFW_KEY_BACKSPACE));
  Frames f;
  f.run(q);
  int seen = 0;
  for (size_t i = 0; i < f.down.size(); ++i)
    if (!f.down[i].empty() && (i == 0 || f.down[i - 1].empty())) ++seen;
  EXPECT_EQ(seen, 5) << "each of five taps is down in a frame of its own";
}

TEST(KeyQueue, ShortcutsKeepTheirModifier) {
  KeyQueue q;
  q.push(press(GLFW_KEY_LEFT_CONTROL));
  q.push({false, GLFW_KEY_A, 0, GLFW_PRESS, GLFW_MOD_CONTROL, 0});
  q.push({false, GLFW_KEY_A, 0, GLFW_RELEASE, GLFW_MOD_CONTROL, 0});
  q.push(release(GLFW_KEY_LEFT_CONTROL));
  Frames f;
  f.run(q);
  ASSERT_FALSE(f.down.empty());
  EXPECT_EQ(f.down[0], (std::vector<int>{GLFW_KEY_LEFT_CONTROL, GLFW_KEY_A})) << "ctrl and A down together";
  EXPECT_TRUE(f.down.back().empty());
}

TEST(KeyQueue, KeysAndTextKeepTheirOrder) {
  // "ab", backspace, "c": the backspace is applied after "ab" and before "c".
  KeyQueue q;
  for (char c : std::string("ab"))
    q.push(press(GLFW_KEY_A + (c - 'a'))), q.push(text(c)), q.push(release(GLFW_KEY_A + (c - 'a')));
  q.push(press(GLFW_KEY_BACKSPACE));
  q.push(release(GLFW_KEY_BACKSPACE));
  q.push(press(GLFW_KEY_C)), q.push(text('c')), q.push(release(GLFW_KEY_C));
  std::string shown;  // what a text box would hold, applying each frame's text then its new key presses
  std::vector<int> before;
  while (q.pending()) {
    std::vector<int> pressed;
    std::string typed;
    q.deliverFrame([&](const KeyEvent& e) {
      if (e.character)
        typed += char(e.codepoint);
      else if (e.action == GLFW_PRESS)
        pressed.push_back(e.key);
    });
    shown += typed;
    for (int k : pressed)
      if (k == GLFW_KEY_BACKSPACE && !shown.empty()) shown.pop_back();
  }
  EXPECT_EQ(shown, "ac");
}

TEST(KeyQueue, PlainTypingPassesAtOnce) {
  KeyQueue q;
  for (char c : std::string("hello"))
    q.push(press(GLFW_KEY_A + (c - 'a'))), q.push(text(c)), q.push(release(GLFW_KEY_A + (c - 'a')));
  std::string typed;
  EXPECT_EQ(q.deliverFrame([&](const KeyEvent& e) {
    if (e.character) typed += char(e.codepoint);
  }),
            15u);
  EXPECT_EQ(typed, "hello");
}

TEST(KeyQueue, AModifierReleasedFirstStillMakesTheShortcut) {
  KeyQueue q;
  q.push(press(GLFW_KEY_LEFT_CONTROL));
  q.push({false, GLFW_KEY_Z, 0, GLFW_PRESS, GLFW_MOD_CONTROL, 0});
  q.push(release(GLFW_KEY_LEFT_CONTROL));
  q.push(release(GLFW_KEY_Z));
  Frames f;
  f.run(q);
  ASSERT_FALSE(f.down.empty());
  EXPECT_EQ(f.down[0], (std::vector<int>{GLFW_KEY_LEFT_CONTROL, GLFW_KEY_Z}));
}

TEST(KeyQueue, RepeatsPassWithoutWaiting) {
  KeyQueue q;
  q.push(press(GLFW_KEY_LEFT));
  for (int i = 0; i < 4; ++i) q.push({false, GLFW_KEY_LEFT, 0, GLFW_REPEAT, 0, 0});
  EXPECT_EQ(q.deliverFrame([](const KeyEvent&) {}), 5u);
}

}  // namespace
}  // namespace ms::app
