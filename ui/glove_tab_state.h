// The Glove tab's state (ui/glove_tab.cpp): the puppet solver driven by the
// virtual glove (ten finger sliders, tracker sliders / drag) or a device, the
// mapping tables being edited and the demonstrated pairs (ui/glove_tab_tables.cpp),
// the device and its calibration (ui/glove_tab_device.cpp), the take being
// recorded, and what the tab shows. Centimetres, Y up, degrees
// (puppet/puppet_engine.h).
#pragma once

#include <cstdint>
#include <future>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "puppet/calibration_store.h"
#include "puppet/demo_pairs.h"
#include "puppet/device.h"
#include "puppet/gesture.h"
#include "puppet/live_input.h"
#include "puppet/puppet_engine.h"
#include "puppet/table_editor.h"
#include "puppet/take.h"

namespace ms::ui {

enum class GlovePage { perform, tables, learn, device };

struct GloveTabState {
  std::shared_ptr<puppet::BodyModel> model;  // built on first use (the library's skeleton, else built in)
  std::unique_ptr<puppet::PuppetEngine> engine;
  puppet::EngineOptions options;  // mode, limbs, calibration
  puppet::VirtualGlove glove;     // the sliders' state (a device writes into it too)
  puppet::PuppetInput input;      // what the solver got last (calibrated fingers)
  GlovePage page = GlovePage::perform;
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
  // Saving a take runs on a worker (BVH written, imported on its own library connection, clips
  // reloaded); the UI thread swaps the clips in when it is done.
  struct SaveResult {
    std::string path, name, error, warning;
    int frames = 0;
    bool imported = false;
    std::vector<Clip> clips;
  };
  std::future<SaveResult> saving;
  bool searchAfterSave = false;  // "Search with this take" pressed before the save finished

  // Tables (puppet mode): the editor's set is pushed into the engine when its revision changes.
  puppet::TableEditor tables;
  std::uint64_t pushedRevision = ~std::uint64_t(0);
  int editJoint = 6, editAxis = 0;  // UpperArm_L, x
  std::string tablePath = "glove_tables.mapping.json";
  std::string renameBuffer;
  bool gestureSwitch = true;  // the thumbs-up shape held 0.4 s advances the table
  puppet::GestureDetector gesture;

  // Learning from demonstrated pairs.
  puppet::PairSet pairs;
  int targetSource = 0;  // 0 a library clip frame, 1 the pose frozen from the figure
  int targetClip = 0, targetFrame = 0;
  std::optional<puppet::PuppetAngles> frozenTarget;
  std::optional<puppet::PuppetAngles> target;  // the target now (drawn beside the figure)
  std::vector<Vec3> targetPositions;           // #joints, empty when none
  float lambda = 10;
  std::string fitReport;

  // Device and calibration (flat hand, fist), saved per device key.
  puppet::LiveInput device;
  std::vector<puppet::DeviceChoice> choices;
  int choice = 0;
  std::string replayPath;
  std::optional<puppet::SensorCalibration> calibration;  // the open device's, applied to its fingers
  std::vector<double> flatCapture;                       // "flat hand" pressed, waiting for "fist"

  // The tracker dragged in the 3D view (position on a plane through the waist facing the camera).
  bool dragging = false;
  double dragDepth = 0;     // the plane's depth in front of the camera
  Vec3 dragGrab, dragFrom;  // the grabbed point (world, cm) and the tracker position then
};

}  // namespace ms::ui
