// Text that does not fit its room, cut with "..." (the whole text goes in a
// tooltip on hover). No ImGui: the caller passes how text is measured.
#pragma once

#include <functional>
#include <string>

namespace ms::ui {

// The longest prefix of `text` (whole UTF-8 characters) that with "..."
// measures at most `width`; `text` itself when it fits. measure: pixels.
std::string elideToWidth(const std::string& text, float width, const std::function<float(const std::string&)>& measure);

}  // namespace ms::ui
