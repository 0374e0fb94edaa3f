// The Glove tab's Device page: the device picker (virtual glove, hidapi
// gloves, libusb trackers, a replay file; puppet/live_input.h) and the glove
// calibration (flat hand, then fist), saved per device in the user's config
// folder (puppet/calibration_store.h) and loaded when the device is opened.
#include <imgui.h>

#include <algorithm>
#include <cstdio>

#include "motion/file_io.h"
#include "ui/commands.h"
#include "ui/glove_tab.h"

namespace ms::ui {

namespace {
std::vector<double> currentSensors(const GloveTabState& g) {
  if (g.device.isVirtual()) return {g.glove.state.fingersDeg.begin(), g.glove.state.fingersDeg.end()};
  return g.device.lastSensors();
}
}  // namespace

void gloveLoadCalibration(AppState& s) {
  GloveTabState& g = s.glove;
  g.calibration.reset();
  g.flatCapture.clear();
  std::string err;
  auto c = puppet::loadDeviceCalibration(puppet::calibrationStorePath(), g.device.current().key(), &err);
  if (!err.empty()) postMessage(s, Message::warning, "Glove calibration not read: " + err);
  if (!c) return;
  if (!g.device.isVirtual() && !g.device.setGloveCalibration(*c)) return;  // another sensor count: not this glove's
  g.calibration = c;
}

void gloveRefreshDevices(AppState& s) {
  GloveTabState& g = s.glove;
  g.choices = puppet::listDevices();
  g.choice = std::clamp(g.choice, 0, int(g.choices.size()) - 1);
}

bool gloveOpenDevice(AppState& s, const puppet::DeviceChoice& c) {
  GloveTabState& g = s.glove;
  if (auto err = g.device.open(c, s.now)) {
    g.status = err->str();
    postMessage(s, Message::error, g.status);
    return false;
  }
  gloveLoadCalibration(s);
  g.status = g.device.isVirtual() ? "Virtual glove: the sliders drive the figure" : g.device.message();
  if (g.calibration) g.status += " (saved calibration loaded)";
  postMessage(s, Message::info, g.status);
  return true;
}

void gloveCaptureFlat(AppState& s) {
  GloveTabState& g = s.glove;
  g.flatCapture = currentSensors(g);
  g.status = g.flatCapture.empty() ? "No glove report yet: move the glove" : "Flat hand noted: now make a fist";
}

bool gloveCaptureFist(AppState& s) {
  GloveTabState& g = s.glove;
  std::vector<double> fist = currentSensors(g);
  if (g.flatCapture.empty() || fist.size() != g.flatCapture.size()) {
    g.status = "Press \"Flat hand\" first, with the hand flat";
    return false;
  }
  puppet::SensorCalibration c{g.flatCapture, fist};
  if (!g.device.isVirtual() && !g.device.setGloveCalibration(c)) {
    g.status = "The glove's sensors changed: calibrate again";
    return false;
  }
  g.calibration = c;
  g.flatCapture.clear();
  const std::string key = g.device.current().key();
  if (auto err = puppet::saveDeviceCalibration(puppet::calibrationStorePath(), key, c)) {
    g.status = "Calibrated, but not saved: " + err->str();
    postMessage(s, Message::warning, g.status);
  } else {
    g.status = "Calibrated and saved for " + key;
    postMessage(s, Message::info, g.status + " in " + puppet::calibrationStorePath());
  }
  return true;
}

void drawGloveDevicePage(AppState& s) {
  GloveTabState& g = s.glove;
  if (g.choices.empty()) gloveRefreshDevices(s);
  ImGui::SetNextItemWidth(-90);
  const char* shown = g.choices.empty() ? "" : g.choices[size_t(g.choice)].label.c_str();
  if (ImGui::BeginCombo("Device", shown)) {
    for (int i = 0; i < int(g.choices.size()); ++i) {
      ImGui::PushID(i);
      if (ImGui::Selectable(g.choices[size_t(i)].label.c_str(), i == g.choice)) g.choice = i;
      ImGui::PopID();
    }
    ImGui::EndCombo();
  }
  if (ImGui::Button("Open") && !g.choices.empty()) gloveOpenDevice(s, g.choices[size_t(g.choice)]);
  ImGui::SameLine();
  if (ImGui::Button("Look again")) gloveRefreshDevices(s);
  ImGui::TextDisabled("%d glove(s) or tracker(s) found", int(g.choices.size()) - 1);
  char buf[512];
  std::snprintf(buf, sizeof buf, "%s", g.replayPath.c_str());
  ImGui::SetNextItemWidth(-90);
  if (ImGui::InputText("Replay file", buf, sizeof buf)) g.replayPath = buf;
  if (ImGui::Button("Play the replay")) {
    puppet::DeviceChoice c;
    c.kind = puppet::DeviceChoice::Kind::replay;
    c.path = g.replayPath;
    c.label = "Replay " + fileStem(g.replayPath);
    gloveOpenDevice(s, c);
  }
  ImGui::Separator();
  puppet::DeviceStatus st = g.device.status();
  ImGui::Text("Listening to: %s", g.device.current().label.c_str());
  ImGui::TextColored(st.connected ? ImVec4(0.5f, 0.85f, 0.55f, 1) : ImVec4(1, 0.6f, 0.4f, 1), "%s, %lld events",
                     st.connected ? "connected" : "not connected", g.device.events());
  if (!g.device.message().empty()) ImGui::TextWrapped("%s", g.device.message().c_str());
  ImGui::Separator();
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  ImGui::TextWrapped("Calibration: hold the hand flat, press Flat hand; make a fist, press Fist.");
  ImGui::PopStyleColor();
  if (ImGui::Button("Flat hand")) gloveCaptureFlat(s);
  ImGui::SameLine();
  if (ImGui::Button("Fist")) gloveCaptureFist(s);
  ImGui::SameLine();
  if (ImGui::Button("Forget")) g.calibration.reset(), g.flatCapture.clear();
  ImGui::TextDisabled("%s", g.calibration ? "calibrated (saved for this device)" : "not calibrated");
  if (g.device.isVirtual()) drawGloveFingerSliders(g);
}

}  // namespace ms::ui
