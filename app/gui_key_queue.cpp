#include "app/gui_key_queue.h"

#include <GLFW/glfw3.h>

#include <algorithm>

namespace ms::app {

namespace {
bool modifierKey(int key) { return key >= GLFW_KEY_LEFT_SHIFT && key <= GLFW_KEY_RIGHT_SUPER; }
// A key that only types text: ImGui reads its character, not its state.
bool textKey(const KeyEvent& e) {
  return e.key >= GLFW_KEY_SPACE && e.key <= GLFW_KEY_GRAVE_ACCENT &&
         !(e.mods & (GLFW_MOD_CONTROL | GLFW_MOD_ALT | GLFW_MOD_SUPER));
}
}  // namespace

size_t KeyQueue::deliverFrame(const std::function<void(const KeyEvent&)>& deliver) {
  std::vector<int> changed;  // keys whose state this frame reads, changed this frame
  bool typed = false, edited = false;
  size_t n = 0;
  while (!pending_.empty()) {
    const KeyEvent& e = pending_.front();
    if (e.character) {
      if (edited) break;  // ImGui applies a frame's text before its keys: the key first
      typed = true;
    } else if (e.action != GLFW_REPEAT && !textKey(e)) {
      bool again = std::find(changed.begin(), changed.end(), e.key) != changed.end();
      if (modifierKey(e.key) ? !changed.empty() : again || typed) break;
      changed.push_back(e.key);
      if (!modifierKey(e.key)) edited = true;
    }
    KeyEvent out = e;
    pending_.pop_front();
    deliver(out);
    ++n;
  }
  return n;
}

}  // namespace ms::app
