// The Glove tab: the virtual glove's sliders or a device drive the puppet
// solver live (puppet/puppet_engine.h); the 3D view shows the figure while
// the tab is open. Pages: Perform (here), Tables and Learn
// (glove_tab_tables.cpp), Device (glove_tab_device.cpp). Index: commands
// (no ImGui) first, then the widgets.
#include "ui/glove_tab.h"

#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>

#include "motion/bvh.h"
#include "motion/file_io.h"
#include "puppet/puppet_skeleton.h"
#include "ui/commands.h"
#include "ui/flow_layout.h"

namespace ms::ui {

namespace {
constexpr double kTakeFps = 30;

void ensureEngine(AppState& s) {
  GloveTabState& g = s.glove;
  if (g.engine) return;
  std::shared_ptr<const Skeleton> sk;
  for (const Clip& c : s.clips)
    if (puppet::makeBodyModel(c.skeleton)) {
      sk = c.skeleton;
      break;
    }
  if (!sk) sk = puppet::findPuppetSkeleton("", puppet::defaultSharedDataDir()).skeleton;
  auto m = puppet::makeBodyModel(sk);
  if (!m) {
    g.status = "No puppet skeleton: " + m.error().str();
    return;
  }
  g.model = std::make_shared<puppet::BodyModel>(std::move(*m));
  g.engine = std::make_unique<puppet::PuppetEngine>(*g.model, puppet::defaultMapping(), g.options);
  g.parents.clear();
  for (const auto& j : g.model->skeleton->joints) g.parents.push_back(j.parent);
  g.parents[g.model->j.hips] = -1;  // joint_Root sits on the Hips: no bone
  g.glove.state.trackerPosCm = {0, 110, 0};
  gloveLoadCalibration(s);
}
}  // namespace

void gloveUpdate(AppState& s, double now) {
  ensureEngine(s);
  GloveTabState& g = s.glove;
  if (!g.engine) return;
  if (g.tables.revision() != g.pushedRevision) {  // an edit, a learnt or loaded table
    g.engine->setMapping(g.tables.mapping());
    g.pushedRevision = g.tables.revision();
    g.glove.state.table = std::clamp(g.glove.state.table, 0, g.tables.tableCount() - 1);
  }
  if (g.device.poll(now, g.glove.state)) {
    g.status = g.device.message();
    postMessage(s, g.device.status().connected ? Message::info : Message::warning, g.status);
  }
  puppet::PuppetInput in = g.glove.state;
  if (g.device.isVirtual() && g.calibration) in.fingersDeg = puppet::calibratedAngles(*g.calibration, in.fingersDeg);
  if (g.gestureSwitch && g.options.mode == puppet::Mode::puppet && g.page != GlovePage::learn &&
      g.gesture.update(now, in.fingersDeg)) {
    gloveNextTable(s);
    in.table = g.glove.state.table;
  }
  g.input = in;
  glovePollSave(s, false);
  double dt = g.lastUpdate < 0 ? 1.0 / 60 : std::clamp(now - g.lastUpdate, 1.0 / 240, 0.1);
  g.lastUpdate = now;
  g.engine->update(in, dt);
  g.livePositions = g.engine->positions();
  if (g.recording && g.take) {
    g.recordClock += dt;
    while (g.recordClock >= g.nextRecordFrame) {
      g.take->add(g.engine->pose(), g.nextRecordFrame, in);
      g.nextRecordFrame += 1 / kTakeFps;
    }
  }
  if (g.page == GlovePage::learn)
    gloveUpdateTarget(s);
  else
    g.targetPositions.clear();
  Vec3 hips = g.livePositions[g.model->j.hips];
  if (s.followRoot && !g.dragging) s.camera.target.x = hips.x, s.camera.target.z = hips.z;
}

bool gloveBeginTrackerDrag(AppState& s, double x, double y, double w, double h) {
  GloveTabState& g = s.glove;
  if (!g.model || g.livePositions.empty()) return false;
  // The joint nearest the press, within 30 px, gives the plane's depth (any part of the figure grabs it).
  double best = 30;
  std::optional<ProjectedPoint> grab;
  for (const Vec3& q : g.livePositions) {
    ProjectedPoint p = s.camera.project(q, w, h);
    if (p.visible && std::hypot(p.x - x, p.y - y) <= best) best = std::hypot(p.x - x, p.y - y), grab = p;
  }
  if (!grab) return false;
  g.dragging = true;
  g.dragDepth = grab->depth;
  g.dragGrab = s.camera.unproject(x, y, grab->depth, w, h);
  g.dragFrom = g.glove.state.trackerPosCm;
  g.status = "Dragging the tracker";
  return true;
}

void gloveDragTracker(AppState& s, double x, double y, double w, double h) {
  GloveTabState& g = s.glove;
  if (!g.dragging) return;
  Vec3 d = s.camera.unproject(x, y, g.dragDepth, w, h) - g.dragGrab;
  Vec3 t = g.dragFrom + d;
  t.x = std::clamp(t.x, -150.0, 150.0), t.y = std::clamp(t.y, 0.0, 200.0), t.z = std::clamp(t.z, -150.0, 150.0);
  g.glove.state.trackerPosCm = t;  // the sliders' range
}

void gloveEndTrackerDrag(AppState& s) {
  GloveTabState& g = s.glove;
  if (!g.dragging) return;
  g.dragging = false;
  char buf[96];
  const Vec3& t = g.glove.state.trackerPosCm;
  std::snprintf(buf, sizeof buf, "Tracker dragged to %.0f, %.0f, %.0f cm", t.x, t.y, t.z);
  g.status = buf;
  postMessage(s, Message::info, buf);
}

void gloveSetMode(AppState& s, puppet::Mode mode, puppet::LimbModel limbs) {
  GloveTabState& g = s.glove;
  g.options.mode = mode;
  g.options.limbs = limbs;
  if (g.engine) g.engine->setOptions(g.options);
}

void gloveCalibrateNeutral(AppState& s) {
  GloveTabState& g = s.glove;
  // Neutral: the tracker here holds the waist at its standing height.
  Vec3 p = g.glove.state.trackerPosCm;
  double standing = g.model ? g.model->standingHipsHeight + g.options.ankleHeightCm : 95;
  g.options.calibration.positionOffsetCm = {p.x, p.y - standing, p.z};
  g.options.calibration.eulerOffsetDeg = g.glove.state.trackerEulerDeg;
  if (g.engine) g.engine->setOptions(g.options);
  g.status = "Calibrated: this tracker place and angle are neutral";
}

void gloveStartRecording(AppState& s) {
  ensureEngine(s);
  GloveTabState& g = s.glove;
  if (!g.engine) return;
  g.take = std::make_unique<puppet::TakeRecorder>(*g.model, 1 / kTakeFps);
  std::error_code ec;
  auto dir = std::filesystem::temp_directory_path(ec) / "motionsketch-takes";
  std::filesystem::create_directories(dir, ec);
  if (auto err = g.take->startJournal((dir / (g.takeName + ".glove.jsonl")).string()))
    postMessage(s, Message::warning, err->str());
  g.recording = true;
  g.recordClock = g.nextRecordFrame = 0;
  g.trimStart = 0, g.trimEnd = -1;
  g.status = "Recording";
}

void gloveStopRecording(AppState& s) {
  GloveTabState& g = s.glove;
  g.recording = false;
  if (g.take) g.take->flushJournal();
  g.trimEnd = g.take ? g.take->frames() - 1 : -1;
  char buf[128];
  std::snprintf(buf, sizeof buf, "Take stopped: %d frames (%.1f s)", g.take ? g.take->frames() : 0,
                g.take ? g.take->frames() / kTakeFps : 0.0);
  g.status = buf;
}

namespace {
// The worker's half of a save: no AppState here, only what it was given.
GloveTabState::SaveResult saveTakeWork(Clip clip, std::string path, std::string libraryPath, bool import) {
  GloveTabState::SaveResult r;
  r.path = path, r.name = clip.name, r.frames = clip.frameCount;
  if (auto err = saveBvhFile(clip, path)) {
    r.error = err->str();
    return r;
  }
  if (!import) return r;
  auto lib = Library::open(libraryPath);
  if (!lib) {
    r.warning = "Saved " + path + " but the library did not open: " + lib.error().str();
    return r;
  }
  ImportReport rep = (*lib)->import({path});
  if (!rep.failed.empty()) {
    r.warning = "Saved " + path + " but the library refused it: " + rep.failed[0].error;
    return r;
  }
  r.imported = true;
  r.clips = (*lib)->loadAllClips();
  return r;
}

// The UI thread's half: the clips swapped in, the messages posted.
void finishTakeSave(AppState& s) {
  GloveTabState& g = s.glove;
  GloveTabState::SaveResult r = g.saving.get();
  if (!r.error.empty()) {
    g.status = r.error;
    postMessage(s, Message::error, r.error);
    g.searchAfterSave = false;
    return;
  }
  g.savedTakePath = r.path;
  if (!r.warning.empty()) postMessage(s, Message::error, r.warning);
  if (r.imported) {
    finishRetrievalBeforeClipsChange(s);
    s.clips = std::move(r.clips);
    if (!s.roles && !s.clips.empty())
      if (auto roles = mapJointRoles(*s.clips.front().skeleton)) s.roles = *roles;
  }
  char buf[256];
  std::snprintf(buf, sizeof buf, "Saved the take \"%s\" (%d frames) into the library", r.name.c_str(), r.frames);
  g.status = buf;
  postMessage(s, Message::info, buf + std::string(": ") + r.path);
  if (g.searchAfterSave) {
    g.searchAfterSave = false;
    gloveSearchWithTake(s);
  }
}
}  // namespace

bool gloveTakeSaving(const AppState& s) { return s.glove.saving.valid(); }

void glovePollSave(AppState& s, bool wait) {
  GloveTabState& g = s.glove;
  if (!g.saving.valid()) return;
  if (!wait && g.saving.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return;
  finishTakeSave(s);
}

bool gloveSaveTake(AppState& s) {
  GloveTabState& g = s.glove;
  if (g.saving.valid()) {
    g.status = "Still saving the last take";
    return false;
  }
  if (!g.take || g.take->frames() == 0) {
    postMessage(s, Message::warning, "Record a take first");
    return false;
  }
  if (g.recording) gloveStopRecording(s);
  std::string name = g.takeName.empty() ? "glove_take" : g.takeName;
  for (char& c : name)
    if (c == '/' || c == '\\' || c == ' ') c = '_';
  Clip clip = g.take->clip(name, g.trimStart, g.trimEnd);
  std::filesystem::path dir = s.libraryPath.empty() ? std::filesystem::temp_directory_path()
                                                    : std::filesystem::path(s.libraryPath).parent_path();
  dir /= "takes";
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  std::string path = (dir / (name + ".bvh")).string();
  g.savedTakePath.clear();
  g.saving = std::async(std::launch::async, saveTakeWork, std::move(clip), path, s.libraryPath,
                        s.library != nullptr && !s.libraryPath.empty());
  g.status = "Saving the take \"" + name + "\"...";
  return true;
}

void gloveSearchWithTake(AppState& s) {
  GloveTabState& g = s.glove;
  if (g.saving.valid() || g.savedTakePath.empty()) {  // search once the save is done
    if (!g.saving.valid() && !gloveSaveTake(s)) return;
    g.searchAfterSave = true;
    return;
  }
  s.search.queryFromTake = true;
  s.search.queryFromResult = false;
  s.search.takePath = g.savedTakePath;
  g.openSearchTab = true;
  startHistogramSearch(s);
}

// ---------------------------------------------------------------- widgets
void drawGloveFingerSliders(GloveTabState& g) {
  static const char* names[5] = {"Thumb", "Index", "Third", "Ring", "Little"};
  ImGui::PushTextWrapPos(0);
  ImGui::TextDisabled("Fingers: base and tip joint, degrees of bend");
  ImGui::PopTextWrapPos();
  float w = (ImGui::GetContentRegionAvail().x - 60) * 0.5f;
  for (int f = 0; f < 5; ++f) {
    for (int k = 0; k < 2; ++k) {
      float v = float(g.glove.state.fingersDeg[2 * f + k]);
      char id[16];
      std::snprintf(id, sizeof id, "##finger%d", 2 * f + k);
      ImGui::SetNextItemWidth(w);
      if (ImGui::SliderFloat(id, &v, 0, 90, "%.0f")) g.glove.state.fingersDeg[2 * f + k] = v;
      ImGui::SameLine();
    }
    ImGui::TextUnformatted(names[f]);
  }
  if (ImGui::Button("Open hand")) g.glove.state.fingersDeg.fill(0);
  ImGui::SameLine();
  if (ImGui::Button("Fist")) g.glove.state.fingersDeg.fill(90);
}

namespace {

void drawTrackerSliders(AppState& s) {
  GloveTabState& g = s.glove;
  ImGui::TextDisabled("Tracker (cm, degrees)");
  Vec3& p = g.glove.state.trackerPosCm;
  Vec3& e = g.glove.state.trackerEulerDeg;
  float pos[3] = {float(p.x), float(p.y), float(p.z)};
  ImGui::SetNextItemWidth(-90);
  if (ImGui::SliderFloat("Left/right", &pos[0], -150, 150, "%.0f cm")) p.x = pos[0];
  ImGui::SetNextItemWidth(-90);
  if (ImGui::SliderFloat("Height", &pos[1], 0, 200, "%.0f cm")) p.y = pos[1];
  ImGui::SetNextItemWidth(-90);
  if (ImGui::SliderFloat("Forward", &pos[2], -150, 150, "%.0f cm")) p.z = pos[2];
  float ang[3] = {float(e.x), float(e.y), float(e.z)};
  ImGui::SetNextItemWidth(-90);
  if (ImGui::SliderFloat("Pitch", &ang[0], -90, 90, "%.0f deg")) e.x = ang[0];
  ImGui::SetNextItemWidth(-90);
  if (ImGui::SliderFloat(g.options.mode == puppet::Mode::walk ? "Turn rate" : "Heading", &ang[1], -180, 180,
                         "%.0f deg"))
    e.y = ang[1];
  ImGui::SetNextItemWidth(-90);
  if (ImGui::SliderFloat("Roll", &ang[2], -90, 90, "%.0f deg")) e.z = ang[2];
  if (ImGui::Button("This is neutral")) gloveCalibrateNeutral(s);
  ImGui::SameLine();
  if (ImGui::Button("Clear calibration")) {
    g.options.calibration = {};
    if (g.engine) g.engine->setOptions(g.options);
  }
}

void drawTakeControls(AppState& s) {
  GloveTabState& g = s.glove;
  ImGui::TextDisabled("Take");
  char name[128];
  std::snprintf(name, sizeof name, "%s", g.takeName.c_str());
  ImGui::SetNextItemWidth(-90);
  if (ImGui::InputText("Name", name, sizeof name)) g.takeName = name;
  if (!g.recording) {
    if (ImGui::Button("Record")) gloveStartRecording(s);
  } else if (ImGui::Button("Stop")) {
    gloveStopRecording(s);
  }
  int frames = g.take ? g.take->frames() : 0;
  ImGui::SameLine();
  ImGui::Text("%d frames, %.1f s%s", frames, frames / kTakeFps, g.recording ? "  (recording)" : "");
  if (!g.recording && frames > 1) {
    if (g.trimEnd < 0 || g.trimEnd >= frames) g.trimEnd = frames - 1;
    ImGui::SetNextItemWidth(-90);
    ImGui::SliderInt("Trim from", &g.trimStart, 0, frames - 1);
    ImGui::SetNextItemWidth(-90);
    ImGui::SliderInt("Trim to", &g.trimEnd, 0, frames - 1);
    g.trimStart = std::min(g.trimStart, g.trimEnd);
    if (ImGui::Button("Save take to library")) gloveSaveTake(s);
    ImGui::SameLine();
    if (ImGui::Button("Search with this take")) gloveSearchWithTake(s);
  }
}

void drawPerformPage(AppState& s) {
  GloveTabState& g = s.glove;
  int mode = int(g.options.mode);
  bool changed = ImGui::RadioButton("Puppet", &mode, 0);
  flow(checkboxWidth("Marionette"));
  changed |= ImGui::RadioButton("Marionette", &mode, 1);
  flow(checkboxWidth("Walk"));
  changed |= ImGui::RadioButton("Walk", &mode, 2);
  int limbs = int(g.options.limbs);
  if (mode != 0) {
    changed |= ImGui::RadioButton("Physics (Bullet)", &limbs, 0);
    flow(checkboxWidth("Kinematic (paper)"));
    changed |= ImGui::RadioButton("Kinematic (paper)", &limbs, 1);
  } else {
    for (int t = 0; t < g.tables.tableCount(); ++t) {
      std::string label = "Table: " + g.tables.table(t).name;
      if (t > 0) flow(checkboxWidth(label.c_str()));
      ImGui::PushID(t);
      ImGui::RadioButton(label.c_str(), &g.glove.state.table, t);
      ImGui::PopID();
    }
  }
  if (changed) gloveSetMode(s, puppet::Mode(mode), puppet::LimbModel(limbs));
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  ImGui::TextWrapped("%s", mode == 0   ? "Each finger bends joints by the mapping table (eq. 3.1). T or a held "
                                         "thumbs-up switches the table."
                           : mode == 1 ? "Index lifts the left hand, third finger the right; thumb and little "
                                         "finger lift the knees. Lower the tracker to stand or squat."
                                       : "Push the tracker forward to walk; the turn rate turns the way.");
  ImGui::PopStyleColor();
  ImGui::Separator();
  drawTakeControls(s);
  ImGui::Separator();
  drawGloveFingerSliders(g);
  ImGui::Spacing();
  drawTrackerSliders(s);
  if (g.engine) {
    const auto& st = g.engine->stats();
    ImGui::TextDisabled("Feet on the floor: %d, hands: %d", st.feetOnFloor, st.handsOnFloor);
  }
}

}  // namespace

void drawGloveTab(AppState& s) {
  gloveUpdate(s, s.now);
  GloveTabState& g = s.glove;
  ImGui::Spacing();
  ImGui::TextColored(ImVec4(0.95f, 0.8f, 0.45f, 1), "Glove puppeteering");
  ImGui::SameLine();
  ImGui::TextDisabled("%s", g.device.current().label.c_str());
  ImGui::Separator();
  if (ImGui::BeginTabBar("glove_pages")) {
    struct Page {
      GlovePage page;
      const char* label;
      void (*draw)(AppState&);
    } pages[] = {{GlovePage::perform, "Perform", drawPerformPage},
                 {GlovePage::tables, "Tables", drawGloveTablesPage},
                 {GlovePage::learn, "Learn", drawGloveLearnPage},
                 {GlovePage::device, "Device", drawGloveDevicePage}};
    for (const Page& p : pages) {
      if (!ImGui::BeginTabItem(p.label)) continue;
      if (g.page != p.page && (p.page == GlovePage::tables || p.page == GlovePage::learn) &&
          g.options.mode != puppet::Mode::puppet) {
        gloveSetMode(s, puppet::Mode::puppet, g.options.limbs);  // the tables drive puppet mode
        g.status = "Puppet mode: the mapping tables drive the figure";
      }
      g.page = p.page;
      p.draw(s);
      ImGui::EndTabItem();
    }
    ImGui::EndTabBar();
  }
  if (!g.status.empty()) ImGui::TextWrapped("%s", g.status.c_str());
}

}  // namespace ms::ui
