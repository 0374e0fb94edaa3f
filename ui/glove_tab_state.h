// The Glove tab's state (ui/glove_tab.cpp): the puppet solver driven by the
// virtual glove (ten finger sliders, tracker sliders / drag) or a replay,
// the take being recorded, and what the tab shows. Centimetres, Y up,
// degrees (puppet/puppet_engine.h).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "puppet/device.h"
#include "puppet/puppet_engine.h"
#include "puppet/take.h"

namespace ms::ui {

struct GloveTabState {
  std::shared_ptr<puppet::BodyModel> model;  // built on first use (the library's skeleton, else built in)
  std::unique_ptr<puppet::PuppetEngine> engine;
  puppet::EngineOptions options;               // mode, limbs, calibration
  puppet::VirtualGlove glove;                  // the sliders' state
  std::unique_ptr<puppet::TakeRecorder> take;  // frames at 30 fps while recording
  bool recording = false;
  double lastUpdate = -1;           // s.now of the last solver update
  double recordClock = 0;           // seconds recorded
  double nextRecordFrame = 0;       // when the next take frame is due
  int trimStart = 0, trimEnd = -1;  // frames of the take kept on save (inclusive; -1 = last)
  std::string takeName = "glove_take";
  std::string savedTakePath;        // the last take saved (BVH), for "search with this take"
  std::vector<Vec3> livePositions;  // the puppet now, #joints (drawn in the 3D view while the tab is open)
  std::vector<int> parents;
  std::string status;          // what happened last (device, take), shown in the tab
  bool openSearchTab = false;  // the tab bar selects the Search tab on the next frame
};

}  // namespace ms::ui
