// The Glove tab (paper section 3): puppet, marionette and walking motion from
// a data glove and a 6-DOF tracker, or the virtual glove; takes recorded,
// trimmed, named, saved into the library and searched with; mapping tables
// edited and learnt from demonstrated pairs (ui/glove_tab_tables.cpp); the
// device picked and calibrated (ui/glove_tab_device.cpp).
#pragma once

#include "ui/app_state.h"

namespace ms::ui {

void drawGloveTab(AppState& s);
// Commands (no ImGui): a test drives the tab's logic through these.
void gloveUpdate(AppState& s, double now);  // poll the device, one solver update
void gloveSetMode(AppState& s, puppet::Mode mode, puppet::LimbModel limbs);
void gloveCalibrateNeutral(AppState& s);  // the tracker's current place and angles become neutral
void gloveStartRecording(AppState& s);
void gloveStopRecording(AppState& s);
// Starts writing the take (trimmed) as BVH beside the library and importing it, on a worker; true
// when started. glovePollSave (called by gloveUpdate) swaps the reloaded clips in when it is done
// (after finishRetrievalBeforeClipsChange); wait = true blocks until then.
bool gloveSaveTake(AppState& s);
bool gloveTakeSaving(const AppState& s);
void glovePollSave(AppState& s, bool wait);
// Opens the Search tab with the saved take as the query (after the save, if one is running).
void gloveSearchWithTake(AppState& s);

// The tracker dragged in the 3D view (viewport pixels x, y of a w x h view): a press within 30 px of a
// joint of the figure grabs it; the tracker then moves with the pointer on the plane through that joint
// facing the camera (the camera stops following the body while dragging). Begin returns false when the
// press is not on the figure (the view then orbits as usual).
bool gloveBeginTrackerDrag(AppState& s, double x, double y, double w, double h);
void gloveDragTracker(AppState& s, double x, double y, double w, double h);
void gloveEndTrackerDrag(AppState& s);

// Tables and learning (ui/glove_tab_tables.cpp).
void gloveNextTable(AppState& s);     // the next mapping table (cross-faded), wrapping
void gloveUpdateTarget(AppState& s);  // the learning target's angles and positions from its source
bool gloveAddPair(AppState& s);       // the hand held now + the target shown
bool gloveLearnTable(AppState& s);    // learnTable on the pairs, into the current table (undoable)
bool gloveSaveTables(AppState& s);
bool gloveLoadTables(AppState& s);

// Device and calibration (ui/glove_tab_device.cpp).
void gloveRefreshDevices(AppState& s);
void gloveLoadCalibration(AppState& s);  // the open device's saved calibration, if any
bool gloveOpenDevice(AppState& s, const puppet::DeviceChoice& c);
void gloveCaptureFlat(AppState& s);  // "flat hand": remembers the sensors
bool gloveCaptureFist(AppState& s);  // "fist": the range, saved for this device

// Widgets shared by the pages.
void drawGloveFingerSliders(GloveTabState& g);
void drawGloveTablesPage(AppState& s);
void drawGloveLearnPage(AppState& s);
void drawGloveDevicePage(AppState& s);

}  // namespace ms::ui
