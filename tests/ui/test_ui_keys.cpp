// The Keys tab's commands (ui/keys_tab.h), headless: open a library walk as
// key poses, drag a hand, undo and redo, add, remove and move keys, save the
// result into the library and export it.
#include <gtest/gtest.h>

#include <filesystem>

#include "../test_util.h"
#include "motion/bvh.h"
#include "motion/forward_kinematics.h"
#include "motion/key_edit.h"
#include "ui/commands.h"
#include "ui/keys_tab.h"

using namespace ms;
using namespace ms::ui;

namespace {
struct Opened {
  std::filesystem::path dir;
  AppState s;
};
void openWalk(Opened& o, const std::string& name) {
  o.dir = ms::test::tempDir(name);
  const std::string db = (o.dir / "lib.sqlite").string();
  {
    auto lib = Library::open(db);
    ASSERT_TRUE(lib.ok());
    (*lib)->import({ms::test::sharedDataDir() + "/dataset-1_walk_normal_001.bvh"});
  }
  openLibrary(o.s, db);
  ASSERT_EQ(o.s.clips.size(), 1u);
  o.s.tab = SideTab::keys;
  ASSERT_TRUE(keysOpenClip(o.s, 0));
}
Vec3 shownJoint(const KeysTabState& t, int frame, int joint) {
  const float* p = &t.positions[(size_t(frame) * t.motion.jointCount() + joint) * 3];
  return {p[0], p[1], p[2]};
}
}  // namespace

TEST(UiKeys, NothingOpenOrOutOfRangeChangesNothing) {
  AppState s;
  EXPECT_FALSE(keysOpen(s));
  EXPECT_FALSE(keysOpenClip(s, 0));  // no library
  EXPECT_FALSE(keysAddKey(s));
  EXPECT_FALSE(keysRemoveKey(s));
  EXPECT_FALSE(keysSaveToLibrary(s));
  keysUndo(s);
  keysDragTo(s, {});
  Clip tooShort;
  EXPECT_FALSE(keysOpenMotion(s, tooShort, "empty"));
  EXPECT_FALSE(keysOpen(s));
}

TEST(UiKeys, OpenDragUndoRedo) {
  MS_REQUIRE_SHARED_DATA();
  Opened o;
  openWalk(o, "ui-keys-drag");
  KeysTabState& t = *o.s.keysTab;
  ASSERT_TRUE(t.roles && t.rig);
  EXPECT_LE(t.track.keyCount() * 4, t.source.frameCount);  // a walk at 2 cm: at most a quarter of its frames
  EXPECT_LE(t.extractionError, 2.0);
  EXPECT_EQ(t.positions.size(), size_t(t.motion.frameCount) * t.motion.jointCount() * 3);
  keysSelect(o.s, 3);
  EXPECT_EQ(t.frame, t.track.frames[3]);
  const int wrist = (*t.roles)[SketchJoint::r_wrist], frame = t.track.frames[3];
  const Vec3 before = shownJoint(t, frame, wrist);
  keysBeginDrag(o.s, (*t.roles)[SketchJoint::head]);  // not draggable: no drag, no undo step
  EXPECT_EQ(t.dragJoint, -1);
  EXPECT_TRUE(t.undoStack.empty());
  keysBeginDrag(o.s, wrist);
  for (int i = 1; i <= 5; ++i) keysDragTo(o.s, before + Vec3{0, 3.0 * i, 0});
  keysEndDrag(o.s);
  ASSERT_EQ(t.undoStack.size(), 1u);  // the whole drag is one step
  EXPECT_EQ(t.undoStack.back().label, "Drag right wrist");
  EXPECT_LT(length(shownJoint(t, frame, wrist) - (before + Vec3{0, 15, 0})), 0.1);
  EXPECT_LT(length(t.keyPoses[3][size_t(wrist)] - (before + Vec3{0, 15, 0})), 0.1);
  EXPECT_TRUE(t.edited);
  keysUndo(o.s);
  EXPECT_LT(length(shownJoint(t, frame, wrist) - before), 1e-4);
  keysRedo(o.s);
  EXPECT_LT(length(shownJoint(t, frame, wrist) - (before + Vec3{0, 15, 0})), 0.1);
}

TEST(UiKeys, AddRemoveMoveAreUndoable) {
  MS_REQUIRE_SHARED_DATA();
  Opened o;
  openWalk(o, "ui-keys-edit");
  KeysTabState& t = *o.s.keysTab;
  const std::vector<int> frames = t.track.frames;
  // A frame that is no key.
  int free = -1;
  for (int f = 1; f < t.motion.frameCount && free < 0; ++f)
    if (keyAtFrame(t.track, f) < 0) free = f;
  ASSERT_GE(free, 0);
  keysSetFrame(o.s, free);
  ASSERT_TRUE(keysAddKey(o.s));
  EXPECT_EQ(t.track.keyCount(), int(frames.size()) + 1);
  EXPECT_EQ(t.track.frames[size_t(t.selected)], free);
  EXPECT_EQ(int(t.keyPoses.size()), t.track.keyCount());
  EXPECT_FALSE(keysAddKey(o.s));  // a key there already
  ASSERT_TRUE(keysRemoveKey(o.s));
  EXPECT_EQ(t.track.frames, frames);
  keysSelect(o.s, 0);
  EXPECT_FALSE(keysRemoveKey(o.s));  // the first key stays
  // Move key 2 one frame later when there is room.
  int k = 1;
  while (k + 1 < t.track.keyCount() && t.track.frames[size_t(k + 1)] - t.track.frames[size_t(k)] < 3) ++k;
  keysSelect(o.s, k);
  ASSERT_TRUE(keysMoveKey(o.s, frames[size_t(k)] + 1));
  EXPECT_EQ(t.track.frames[size_t(k)], frames[size_t(k)] + 1);
  EXPECT_FALSE(keysMoveKey(o.s, frames[size_t(k - 1)]));  // onto its neighbour
  ASSERT_EQ(t.undoStack.size(), 3u);                      // add, remove, move
  keysUndo(o.s);
  EXPECT_EQ(t.track.frames, frames);
  keysUndo(o.s);
  keysUndo(o.s);
  EXPECT_EQ(t.track.frames, frames);
  EXPECT_TRUE(t.undoStack.empty());
  EXPECT_EQ(t.redoStack.size(), 3u);
}

TEST(UiKeys, SavedClipIsInTheLibraryAndExportReadsBack) {
  MS_REQUIRE_SHARED_DATA();
  Opened o;
  openWalk(o, "ui-keys-save");
  KeysTabState& t = *o.s.keysTab;
  const int wrist = (*t.roles)[SketchJoint::l_wrist];
  keysSelect(o.s, 2);
  keysBeginDrag(o.s, wrist);
  keysDragTo(o.s, t.keyPoses[2][size_t(wrist)] + Vec3{0, 20, 0});
  keysEndDrag(o.s);
  t.saveName = "dataset-1_walk_normal_001";  // taken
  EXPECT_FALSE(keysSaveToLibrary(o.s));
  EXPECT_EQ(o.s.clips.size(), 1u);
  t.saveName = "walk raised";
  ASSERT_TRUE(keysSaveToLibrary(o.s)) << t.status;
  ASSERT_EQ(o.s.clips.size(), 2u);
  EXPECT_EQ(o.s.clips[1].name, "walk_raised");
  EXPECT_TRUE(o.s.library->findClip("walk_raised"));
  EXPECT_EQ(o.s.library->info().skeletons, 1);  // saved on the walk's own hierarchy
  const Clip& saved = o.s.clips[1];
  ASSERT_EQ(saved.frameCount, t.source.frameCount);
  const int f = t.track.frames[2];
  EXPECT_GT(length(framePositions(saved, f)[size_t(wrist)] - framePositions(t.source, f)[size_t(wrist)]), 15.0);
  const std::string bvh = (o.dir / "out.bvh").string();
  ASSERT_TRUE(keysExport(o.s, bvh));
  auto back = loadBvhClip(bvh);
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(back->frameCount, t.motion.frameCount);
  EXPECT_LT(length(framePositions(*back, f)[size_t(wrist)] - framePositions(t.motion, f)[size_t(wrist)]), 0.01);
}

TEST(UiKeys, SequenceOfPartsOpensWithItsSeams) {
  MS_REQUIRE_SHARED_DATA();
  Opened o;
  openWalk(o, "ui-keys-seq");
  KeysTabState& t = *o.s.keysTab;
  const int walkFrames = t.motion.frameCount;
  EXPECT_FALSE(keysBuildSequence(o.s));  // no parts yet
  ASSERT_TRUE(keysAddPart(o.s, 0));      // 0: the library walk
  ASSERT_TRUE(keysAddPart(o.s, -1));     // 1: the open motion
  EXPECT_FALSE(keysAddPart(o.s, 5));     // no such clip
  t.sequenceText = "0,2";
  EXPECT_FALSE(keysBuildSequence(o.s));  // no part 2
  EXPECT_NE(t.status.find("no part 2"), std::string::npos) << t.status;
  t.sequenceText = "0,x";
  EXPECT_FALSE(keysBuildSequence(o.s));
  EXPECT_NE(t.status.find("'x'"), std::string::npos) << t.status;
  t.sequenceText = "0, 1, 0";
  t.blendFrames = 10;
  ASSERT_TRUE(keysBuildSequence(o.s)) << t.status;
  EXPECT_EQ(t.sourceName, "sequence_0_1_0");
  EXPECT_EQ(t.motion.frameCount, 3 * walkFrames - 2 * 10);
  ASSERT_EQ(t.seams.size(), 2u);
  EXPECT_LT(t.seams[0], t.seams[1]);
  EXPECT_GT(t.track.keyCount(), 2);
  // The second walk carries on from where the first ended: the root is far along, not back at the start.
  const int root = (*t.roles)[SketchJoint::root];
  const float* first = &t.positions[size_t(root) * 3];
  const float* last = &t.positions[(size_t(t.motion.frameCount - 1) * t.motion.jointCount() + root) * 3];
  EXPECT_GT(std::hypot(last[0] - first[0], last[2] - first[2]), 300.0);
}

TEST(UiKeys, EditedKeysAreSavedWithTheSketchAndOpenAgain) {
  MS_REQUIRE_SHARED_DATA();
  Opened o;
  openWalk(o, "ui-keys-doc");
  KeysTabState& t = *o.s.keysTab;
  EXPECT_FALSE(hasUnsavedChanges(o.s));  // opened, not edited: nothing to save
  const int wrist = (*t.roles)[SketchJoint::l_wrist];
  keysSelect(o.s, 5);
  keysBeginDrag(o.s, wrist);
  keysDragTo(o.s, t.keyPoses[5][size_t(wrist)] + Vec3{5, 18, 0});
  keysEndDrag(o.s);
  keysSetFrame(o.s, t.track.frames[7] + 1);
  ASSERT_TRUE(keysAddKey(o.s));
  EXPECT_TRUE(hasUnsavedChanges(o.s));
  EXPECT_TRUE(o.s.dirty);
  const std::string path = (o.dir / "keys.msketch.json").string();
  ASSERT_TRUE(saveDocument(o.s, path));
  EXPECT_FALSE(hasUnsavedChanges(o.s));

  AppState again;
  openLibrary(again, (o.dir / "lib.sqlite").string());
  ASSERT_TRUE(openDocument(again, path));
  ASSERT_TRUE(keysOpen(again));
  const KeysTabState& r = *again.keysTab;
  EXPECT_EQ(r.track.frames, t.track.frames);
  EXPECT_EQ(r.selected, t.selected);
  EXPECT_TRUE(r.edited);
  ASSERT_EQ(r.motion.frameCount, t.motion.frameCount);
  const int f = t.track.frames[5];
  EXPECT_LT(length(framePositions(r.motion, f)[size_t(wrist)] - framePositions(t.motion, f)[size_t(wrist)]), 1e-6);
  EXPECT_FALSE(hasUnsavedChanges(again));
  EXPECT_TRUE(again.doc.extras.find("\"keys\"") == std::string::npos);  // taken out of the sketch's extras
  keysRemoveKey(again);
  EXPECT_TRUE(hasUnsavedChanges(again));
  // A new sketch leaves the keys behind.
  newDocument(again);
  EXPECT_FALSE(keysOpen(again));
}

// "Unsaved" is the keys' content against the saved file's, not an edit count, as for the strokes.
TEST(UiKeys, UndoingAKeyEditBackToTheSavedFileIsNotUnsaved) {
  MS_REQUIRE_SHARED_DATA();
  Opened o;
  openWalk(o, "ui-keys-unsaved");
  KeysTabState& t = *o.s.keysTab;
  ASSERT_FALSE(hasUnsavedChanges(o.s));
  const int wrist = (*t.roles)[SketchJoint::r_wrist];
  keysSelect(o.s, 3);
  keysBeginDrag(o.s, wrist);
  keysDragTo(o.s, t.keyPoses[3][size_t(wrist)] + Vec3{0, 12, 0});
  keysEndDrag(o.s);
  EXPECT_TRUE(hasUnsavedChanges(o.s));
  keysUndo(o.s);
  EXPECT_FALSE(t.edited) << "back to the extraction";
  EXPECT_FALSE(hasUnsavedChanges(o.s)) << "the drag undone: the (empty) sketch's content again";
  keysRedo(o.s);
  EXPECT_TRUE(hasUnsavedChanges(o.s));

  const std::string path = (o.dir / "keys.msketch.json").string();
  ASSERT_TRUE(saveDocument(o.s, path));
  ASSERT_FALSE(hasUnsavedChanges(o.s));
  int free = t.track.frames[5] + 1;
  while (keyAtFrame(t.track, free) >= 0) ++free;
  keysSetFrame(o.s, free);
  ASSERT_TRUE(keysAddKey(o.s));
  EXPECT_TRUE(hasUnsavedChanges(o.s));
  keysUndo(o.s);
  EXPECT_FALSE(hasUnsavedChanges(o.s)) << "the added key undone: the saved keys again";
  keysSelect(o.s, 1);
  EXPECT_FALSE(hasUnsavedChanges(o.s)) << "selecting a key is no edit";
  keysUndo(o.s);
  EXPECT_TRUE(hasUnsavedChanges(o.s)) << "undo past the save differs from the file";
  keysRedo(o.s);
  EXPECT_FALSE(hasUnsavedChanges(o.s));

  // Reopened from the file: an edit and its undo leave it saved too.
  AppState again;
  openLibrary(again, (o.dir / "lib.sqlite").string());
  ASSERT_TRUE(openDocument(again, path));
  ASSERT_TRUE(keysOpen(again));
  ASSERT_FALSE(hasUnsavedChanges(again));
  keysSelect(again, 2);
  ASSERT_TRUE(keysRemoveKey(again));
  EXPECT_TRUE(hasUnsavedChanges(again));
  keysUndo(again);
  EXPECT_TRUE(again.keysTab->edited) << "the file's keys are edited ones";
  EXPECT_FALSE(hasUnsavedChanges(again));
}

namespace {
// Every joint of every frame of two motions, largest distance.
double largestDistance(const Clip& a, const Clip& b) {
  double m = 0;
  for (int f = 0; f < std::min(a.frameCount, b.frameCount); ++f) {
    const auto pa = framePositions(a, f), pb = framePositions(b, f);
    for (size_t j = 0; j < pa.size(); ++j) m = std::max(m, length(pa[j] - pb[j]));
  }
  return m;
}
// A wrist dragged in key 3 and a key added (its tangents from the motion shown, not the source).
void editKeys(AppState& s) {
  KeysTabState& t = *s.keysTab;
  const int wrist = (*t.roles)[SketchJoint::r_wrist];
  keysSelect(s, 3);
  keysBeginDrag(s, wrist);
  keysDragTo(s, t.keyPoses[3][size_t(wrist)] + Vec3{4, 12, 0});
  keysEndDrag(s);
  int free = t.track.frames[5] + 1;
  while (keyAtFrame(t.track, free) >= 0) ++free;
  keysSetFrame(s, free);
  ASSERT_TRUE(keysAddKey(s));
}
// The reopened Keys tab is exactly the one left.
void expectSameKeys(const KeysTabState& r, const KeysTabState& t) {
  EXPECT_EQ(r.sourceName, t.sourceName);
  EXPECT_EQ(r.track.frames, t.track.frames);
  EXPECT_EQ(r.selected, t.selected);
  EXPECT_EQ(r.source.frameCount, t.source.frameCount);
  EXPECT_LT(largestDistance(r.source, t.source), 1e-9);
  ASSERT_EQ(r.motion.frameCount, t.motion.frameCount);
  EXPECT_EQ(largestDistance(r.motion, t.motion), 0.0);  // tangents saved too: not rebuilt from the source
  EXPECT_TRUE(r.edited);
}
}  // namespace

TEST(UiKeys, KeysOfAMirroredRangeAreSavedWithTheSketchAndRecovered) {
  MS_REQUIRE_SHARED_DATA();
  Opened o;
  openWalk(o, "ui-keys-range");
  // What the 3D view shows: frames 20..150 of the walk, mirrored (a retrieval result's way).
  showClip(o.s, 0, 20, 150, true);
  ASSERT_TRUE(keysOpenShown(o.s));
  KeysTabState& t = *o.s.keysTab;
  EXPECT_EQ(t.source.frameCount, 131);
  EXPECT_EQ(t.libraryClip, "dataset-1_walk_normal_001");
  EXPECT_FALSE(t.sourceCarried);
  EXPECT_TRUE(t.sourceMirrored);
  EXPECT_EQ(keysSourceDescription(t),
            "Edits are saved with the sketch (and autosaved) as keys of frames 20-150 of dataset-1_walk_normal_001, "
            "mirrored");
  editKeys(o.s);
  ASSERT_TRUE(keysToSave(o.s));
  EXPECT_EQ(keysToSave(o.s)->rangeFirst, 20);
  EXPECT_TRUE(keysToSave(o.s)->hasTangents());
  EXPECT_FALSE(keysToSave(o.s)->carriesSource());  // a reference to the clip, not the frames
  // Autosave, then a new session recovers it.
  o.s.recoveryPath = (o.dir / "recovery.msketch.json").string();
  o.s.now = 10;
  ASSERT_TRUE(autosaveIfDue(o.s));
  AppState again;
  openLibrary(again, (o.dir / "lib.sqlite").string());
  again.recoveryPath = o.s.recoveryPath;
  checkRecovery(again);
  ASSERT_TRUE(again.recoveryOffer);
  acceptRecovery(again);
  ASSERT_TRUE(keysOpen(again));
  expectSameKeys(*again.keysTab, t);
  EXPECT_TRUE(again.keysTab->sourceMirrored);
  EXPECT_EQ(again.keysTab->sourceFirst, 20);
  EXPECT_EQ(again.keysTab->sourceLast, 150);
}

TEST(UiKeys, KeysOfAMotionOfItsOwnCarryThatMotionIntoTheSketch) {
  MS_REQUIRE_SHARED_DATA();
  Opened o;
  openWalk(o, "ui-keys-carried");
  // A sequence (walk, walk) is no library clip: its frames go into the sketch with the keys.
  ASSERT_TRUE(keysAddPart(o.s, 0));
  ASSERT_TRUE(keysAddPart(o.s, 0));
  o.s.keysTab->sequenceText = "0,1";
  ASSERT_TRUE(keysBuildSequence(o.s)) << o.s.keysTab->status;
  KeysTabState& t = *o.s.keysTab;
  EXPECT_TRUE(t.sourceCarried);
  EXPECT_EQ(t.libraryClip, "dataset-1_walk_normal_001");  // whose skeleton it is on
  EXPECT_NE(keysSourceDescription(t).find("with the motion itself"), std::string::npos);
  editKeys(o.s);
  const std::string path = (o.dir / "carried.msketch.json").string();
  ASSERT_TRUE(saveDocument(o.s, path));
  AppState again;
  openLibrary(again, (o.dir / "lib.sqlite").string());
  ASSERT_TRUE(openDocument(again, path));
  ASSERT_TRUE(keysOpen(again));
  expectSameKeys(*again.keysTab, t);
  EXPECT_TRUE(again.keysTab->sourceCarried);
  EXPECT_FALSE(hasUnsavedChanges(again));
  // Another library without that skeleton keeps the keys in the sketch, unopened, and writes them back.
  AppState other;
  ASSERT_TRUE(openDocument(other, path));
  EXPECT_FALSE(keysOpen(other));
  ASSERT_TRUE(keysToSave(other));
  EXPECT_EQ(keysToSave(other)->sourceFrames(), t.source.frameCount);
}
