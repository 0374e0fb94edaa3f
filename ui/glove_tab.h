// The Glove tab (paper section 3): puppet, marionette and walking motion from
// a data glove and a 6-DOF tracker, here the virtual glove; takes recorded,
// trimmed, named, saved into the library and searched with.
#pragma once

#include "ui/app_state.h"

namespace ms::ui {

void drawGloveTab(AppState& s);
// Commands (no ImGui): a test drives the tab's logic through these.
void gloveUpdate(AppState& s, double now);  // one solver update from the virtual glove
void gloveSetMode(AppState& s, puppet::Mode mode, puppet::LimbModel limbs);
void gloveCalibrateNeutral(AppState& s);  // the tracker's current place and angles become neutral
void gloveStartRecording(AppState& s);
void gloveStopRecording(AppState& s);
// Writes the take (trimmed) as BVH beside the library, imports it; true on success.
bool gloveSaveTake(AppState& s);
void gloveSearchWithTake(AppState& s);  // opens the Search tab with the saved take as the query

}  // namespace ms::ui
