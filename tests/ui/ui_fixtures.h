// Shared set-ups of the UI tests: a library of shared or fixture clips opened in the
// window's state, waiting for a refinement and the range it shows, a recovery file,
// named empty clips, a drawn straight stroke.
#pragma once

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "../test_util.h"
#include "motion/library.h"
#include "testsupport/fixture_clips.h"
#include "ui/commands.h"
#include "ui/motion_edit.h"

namespace ms::test {

// Imports BVH files into a library file in a fresh temp folder `name` and
// opens it in `s` (ui::openLibrary; nothing stored but the clips: no search
// data). Returns the library's path.
inline std::string openClipLibrary(ui::AppState& s, const std::string& name, const std::vector<std::string>& paths) {
  const std::string db = (tempDir(name) / "lib.sqlite").string();
  {
    auto lib = Library::open(db);
    EXPECT_TRUE(lib.ok()) << db;
    if (!lib.ok()) return db;
    (*lib)->import(paths);
  }
  ui::openLibrary(s, db);
  return db;
}
// The shared data's clips (file stems, e.g. "dataset-1_walk_normal_001").
// Call after MS_REQUIRE_SHARED_DATA().
inline std::string openSharedClipLibrary(ui::AppState& s, const std::string& name,
                                         const std::vector<std::string>& clips) {
  std::vector<std::string> paths;
  for (const auto& c : clips) paths.push_back(sharedDataDir() + "/" + c + ".bvh");
  return openClipLibrary(s, name, paths);
}
// Our fixture clips (testsupport/fixture_clips.h: "walk", "bow", ...).
inline std::string openFixtureClipLibrary(ui::AppState& s, const std::string& name,
                                          const std::vector<std::string>& clips) {
  std::vector<std::string> paths;
  for (const auto& c : clips) paths.push_back(fixture::fixturePath(c));
  return openClipLibrary(s, name, paths);
}

// Waits (calling the per-frame update) until no refinement runs; false after `seconds`.
inline bool waitForRefinement(ui::AppState& s, double seconds = 60) {
  const auto t0 = std::chrono::steady_clock::now();
  do {
    ui::updateMotionEdit(s);
    if (!ui::motionRefining(s)) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  } while (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < seconds);
  return false;
}
// The 3D view's positions of the shown range (s.rangeStart..s.rangeEnd of the previewed clip).
inline std::vector<float> shownRange(const ui::AppState& s) {
  const size_t F = size_t(s.clips[s.previewClip].jointCount()) * 3;
  return {s.previewPositions.begin() + long(s.rangeStart * F), s.previewPositions.begin() + long((s.rangeEnd + 1) * F)};
}

// A window state whose library has n clips named clip0, clip1, ... (no frames).
inline ui::AppState withClips(int n) {
  ui::AppState s;
  for (int i = 0; i < n; ++i) {
    Clip c;
    c.name = "clip" + std::to_string(i);
    s.clips.push_back(c);
  }
  return s;
}

// A window state autosaving every `autosaveSeconds` to recovery.msketch.json
// in a fresh temp folder `name` (the folder: recoveryFolder(s)).
inline ui::AppState withRecoveryFile(const std::string& name, double autosaveSeconds) {
  ui::AppState s;
  s.recoveryPath = (tempDir(name) / "recovery.msketch.json").string();
  s.autosaveSeconds = autosaveSeconds;
  return s;
}
inline std::filesystem::path recoveryFolder(const ui::AppState& s) {
  return std::filesystem::path(s.recoveryPath).parent_path();
}
// A new session on `crashed`'s recovery file, after its check (recoveryOffer
// is what it found; acceptRecovery takes it).
inline ui::AppState newSessionOn(const ui::AppState& crashed) {
  ui::AppState t;
  t.recoveryPath = crashed.recoveryPath;
  ui::checkRecovery(t);
  return t;
}

// A straight pen stroke from a to b in n steps, 10 ms apart, on the current layer.
inline void drawLine(ui::AppState& s, Vec2 a, Vec2 b, int n) {
  ui::beginStroke(s, a, 0, 1, 0, 0);
  for (int i = 1; i <= n; ++i) ui::extendStroke(s, a + (b - a) * (double(i) / n), i * 0.01, 0.5, 0, 0);
  ui::endStroke(s);
}

}  // namespace ms::test
