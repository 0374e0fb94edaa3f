#include "ui/elide.h"

namespace ms::ui {

std::string elideToWidth(const std::string& text, float width,
                         const std::function<float(const std::string&)>& measure) {
  if (measure(text) <= width) return text;
  // Character boundaries (not inside a UTF-8 sequence).
  auto boundary = [&](size_t i) {
    return i == 0 || i >= text.size() || (static_cast<unsigned char>(text[i]) & 0xC0) != 0x80;
  };
  size_t lo = 0, hi = text.size();  // the longest prefix that fits with "..."
  while (lo < hi) {
    const size_t mid = (lo + hi + 1) / 2;
    if (measure(text.substr(0, mid) + "...") <= width)
      lo = mid;
    else
      hi = mid - 1;
  }
  while (lo > 0 && !boundary(lo)) --lo;
  return text.substr(0, lo) + "...";
}

}  // namespace ms::ui
