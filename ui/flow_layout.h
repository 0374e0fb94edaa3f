// Rows of buttons that wrap in a narrow panel (ImGui; ui/ panels only).
#pragma once

#include <imgui.h>

namespace ms::ui {

// Before an item `width` wide that follows another: on the same line when it
// fits the window, else on the next.
inline void flow(float width) {
  const float right = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
  if (ImGui::GetItemRectMax().x + ImGui::GetStyle().ItemSpacing.x + width <= right) ImGui::SameLine();
}
inline float buttonWidth(const char* label) {
  return ImGui::CalcTextSize(label, nullptr, true).x + 2 * ImGui::GetStyle().FramePadding.x;
}
inline float checkboxWidth(const char* label) {  // also a radio button's
  return ImGui::GetFrameHeight() + ImGui::GetStyle().ItemInnerSpacing.x + ImGui::CalcTextSize(label, nullptr, true).x;
}

// A field `itemWidth` wide with its label after it (the part before "##").
inline float fieldWidth(float itemWidth, const char* label) {
  const float text = ImGui::CalcTextSize(label, nullptr, true).x;
  return itemWidth + (text > 0 ? ImGui::GetStyle().ItemInnerSpacing.x + text : 0);
}

// A tooltip whose text wraps at about 28 characters' width (a long one
// stays on the screen of a small window).
inline void wrappedTooltip(const char* text) {
  ImGui::BeginTooltip();
  ImGui::PushTextWrapPos(ImGui::GetFontSize() * 28);
  ImGui::TextUnformatted(text);
  ImGui::PopTextWrapPos();
  ImGui::EndTooltip();
}

}  // namespace ms::ui
