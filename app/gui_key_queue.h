// Key and character events held back so that every key change is seen by a
// frame. Dear ImGui 1.86 (Debian 12) reads keys as "down now" at NewFrame: a
// key pressed and released between two frames (a quick tap while a frame is
// slow, or typed by xdotool) would never be seen, and characters would be
// applied before the keys pressed ahead of them. The queue hands over, each
// frame, events up to the first that would change a key ImGui reads (editing
// keys, shortcuts, modifiers) a second time, put text and editing keys out of
// order, or release a modifier under a shortcut; the rest wait for the next
// frame, in order. Plain typing passes at once.
#pragma once

#include <cstddef>
#include <deque>
#include <functional>
#include <vector>

namespace ms::app {

struct KeyEvent {
  bool character = false;  // a text character (codepoint), else a key change
  int key = 0, scancode = 0, action = 0, mods = 0;
  unsigned codepoint = 0;
};

class KeyQueue {
 public:
  void push(const KeyEvent& e) { pending_.push_back(e); }
  // Hands this frame's share of the events to `deliver`, oldest first.
  // Returns how many were handed over.
  size_t deliverFrame(const std::function<void(const KeyEvent&)>& deliver);
  size_t pending() const { return pending_.size(); }

 private:
  std::deque<KeyEvent> pending_;
};

}  // namespace ms::app
