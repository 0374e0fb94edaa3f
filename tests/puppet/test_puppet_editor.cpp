// The table editor (edits, undo, files), learning from demonstrated pairs,
// clip frames as puppet angles, and glove calibrations saved per device.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>

#include "motion/bvh.h"
#include "motion/file_io.h"
#include "motion/forward_kinematics.h"
#include "puppet/calibration_store.h"
#include "puppet/demo_pairs.h"
#include "puppet/puppet_pose.h"
#include "puppet/puppet_skeleton.h"
#include "puppet/table_editor.h"

namespace ms::puppet {
namespace {

namespace fs = std::filesystem;

struct TempDir {
  fs::path p;
  TempDir() {
    p = fs::temp_directory_path() /
        ("ms_puppet_editor_" + std::to_string(::getpid()) + "_" + std::to_string(std::random_device{}()));
    fs::create_directories(p);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(p, ec);
  }
};

TEST(PuppetTableEditor, EditsUndoAndADragIsOneStep) {
  TableEditor e;
  const MappingSet before = e.mapping();
  const int row = 6 * 3 + 0;  // UpperArm_L x
  ASSERT_TRUE(e.setCoefficient(0, row, 2, -0.5));
  ASSERT_TRUE(e.setCoefficient(0, row, 2, -0.7));  // the same drag
  ASSERT_TRUE(e.setCoefficient(0, row, 2, -0.9));
  EXPECT_DOUBLE_EQ(e.table(0).pi[row][2], -0.9);
  ASSERT_TRUE(e.setCoefficient(0, row, 10, 15));  // another cell: a new step
  EXPECT_FALSE(e.setCoefficient(0, row, 11, 1));  // out of range
  EXPECT_FALSE(e.setCoefficient(0, row, 1, NAN));
  EXPECT_FALSE(e.setCoefficient(7, row, 1, 1));
  ASSERT_TRUE(e.undo());
  EXPECT_DOUBLE_EQ(e.table(0).pi[row][10], before.tables[0].pi[row][10]);
  EXPECT_DOUBLE_EQ(e.table(0).pi[row][2], -0.9);
  ASSERT_TRUE(e.undo());
  EXPECT_EQ(e.table(0).pi, before.tables[0].pi);
  EXPECT_FALSE(e.undo());
  ASSERT_TRUE(e.redo());
  EXPECT_DOUBLE_EQ(e.table(0).pi[row][2], -0.9);
  // An edit after undo drops the redo.
  ASSERT_TRUE(e.setCoefficient(0, row, 3, 0.25));
  EXPECT_FALSE(e.canRedo());
}

TEST(PuppetTableEditor, NewDuplicateRenameDelete) {
  TableEditor e;
  ASSERT_EQ(e.tableCount(), 2);
  int n = e.newTable("mine");
  ASSERT_EQ(n, 2);
  EXPECT_EQ(e.table(n).name, "mine");
  for (const auto& row : e.table(n).pi)
    for (double v : row) EXPECT_EQ(v, 0);
  int d = e.duplicateTable(0);
  ASSERT_EQ(d, 3);
  EXPECT_EQ(e.table(d).name, "limbs copy");
  EXPECT_EQ(e.table(d).pi, e.table(0).pi);
  EXPECT_EQ(e.table(e.duplicateTable(0)).name, "limbs copy 2");
  auto err = e.renameTable(d, "spread");
  ASSERT_TRUE(err);
  EXPECT_EQ(err->field, "name");
  EXPECT_TRUE(e.renameTable(d, ""));
  EXPECT_FALSE(e.renameTable(d, "arms"));
  EXPECT_EQ(e.table(d).name, "arms");
  EXPECT_FALSE(e.deleteTable(0));
  EXPECT_EQ(e.table(0).name, "spread");
  while (e.tableCount() > 1) ASSERT_FALSE(e.deleteTable(0));
  EXPECT_TRUE(e.deleteTable(0));  // the last one stays
  EXPECT_EQ(e.tableCount(), 1);
  while (e.undo()) {
  }
  EXPECT_EQ(e.tableCount(), 2);
  EXPECT_EQ(e.table(0).name, "limbs");
}

TEST(PuppetTableEditor, SavesAtomicallyAndLoadsBackOrNamesTheBadField) {
  TempDir dir;
  TableEditor e;
  e.setCoefficient(1, 3, 4, 0.125);
  e.setLimits(1, -60, 70);
  std::string path = (dir.p / "tables.mapping.json").string();
  ASSERT_FALSE(e.save(path));
  TableEditor f(MappingSet{});
  ASSERT_FALSE(f.load(path));
  ASSERT_EQ(f.tableCount(), 2);
  EXPECT_EQ(f.table(1).pi, e.table(1).pi);
  EXPECT_EQ(f.table(1).minDeg, -60);
  EXPECT_EQ(f.table(1).maxDeg, 70);
  // A bad file: the error names the file and field, and the tables are untouched.
  std::string bad = (dir.p / "bad.mapping.json").string();
  std::ofstream(bad) << R"({"format":"motionsketch.puppet_mapping","version":1,)"
                     << R"("tables":[{"rows":{"Hips":{"x":[1,2,3]}}}]})";
  auto err = f.load(bad);
  ASSERT_TRUE(err);
  EXPECT_EQ(err->file, bad);
  EXPECT_EQ(err->field, "tables[0].rows.Hips.x");
  EXPECT_EQ(f.tableCount(), 2);
  auto missing = f.load((dir.p / "none.json").string());
  ASSERT_TRUE(missing);
  EXPECT_NE(missing->str().find("none.json"), std::string::npos);
  // Saving into a folder path is refused and names it.
  auto onDir = e.save(dir.p.string());
  ASSERT_TRUE(onDir);
  EXPECT_NE(onDir->str().find(dir.p.string()), std::string::npos);
}

TEST(PuppetPose, PuppetAnglesRoundTripThroughAClipFrame) {
  auto model = makeBodyModel(builtinBandaiSkeleton());
  ASSERT_TRUE(model) << model.error().str();
  const auto names = defaultMapping().joints;
  auto rows = puppetRowsOfJoints(*model, names);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-60, 60);
  Clip clip;
  clip.name = "roundtrip";
  clip.skeleton = model->skeleton;
  clip.frameCount = 1;
  const int n = model->skeleton->jointCount();
  clip.translations.resize(size_t(n));
  clip.rotations.resize(size_t(n));
  for (int trial = 0; trial < 10; ++trial) {
    PuppetAngles a;
    for (double& v : a) v = u(rng);
    a[1] = 0;  // the Hips' heading is removed by puppetAnglesFromFrame
    Pose p;
    applyPuppetAngles(*model, rows, a, Quat{}, {0, 100, 0}, p);
    poseToFrame(*model, p, clip.translations.data(), clip.rotations.data());
    auto back = puppetAnglesFromFrame(*model, names, clip, 0);
    ASSERT_TRUE(back) << back.error().str();
    for (int r = 0; r < kPiRows; ++r) ASSERT_NEAR((*back)[r], a[r], 1e-6) << "row " << r;
  }
  EXPECT_FALSE(puppetAnglesFromFrame(*model, names, clip, 1));
}

TEST(PuppetPose, ALibraryFrameIsReproducedByItsPuppetAngles) {
  fs::path file = fs::path(defaultSharedDataDir()) / "bandai-namco-1/data/dataset-1_walk_normal_001.bvh";
  if (!fs::exists(file)) GTEST_SKIP() << "shared motion data absent (" << file << "); set MS_SHARED_DIR";
  auto clip = loadBvhClip(file.string());
  ASSERT_TRUE(clip) << clip.error().str();
  auto model = makeBodyModel(clip->skeleton);
  ASSERT_TRUE(model) << model.error().str();
  const auto names = defaultMapping().joints;
  auto rows = puppetRowsOfJoints(*model, names);
  for (int f : {0, clip->frameCount / 2, clip->frameCount - 1}) {
    auto a = puppetAnglesFromFrame(*model, names, *clip, f);
    ASSERT_TRUE(a) << a.error().str();
    Pose p;
    applyPuppetAngles(*model, rows, *a, Quat{}, {0, 0, 0}, p);
    std::vector<Vec3> got;
    posePositions(*model, p, got);
    std::vector<Vec3> want = framePositions(*clip, f);
    // The clip relative to its Hips, its heading turned away.
    const int hips = model->j.hips;
    std::vector<Quat> wr = frameRotations(*clip, f);
    Vec3 fw = rotate(normalized(wr[size_t(hips)] * conjugate(model->standingRot[size_t(hips)])), {0, 0, 1});
    Quat unturn = axisAngle({0, 1, 0}, -std::atan2(fw.x, fw.z));
    for (int j = 0; j < model->skeleton->jointCount(); ++j) {
      if (j == model->j.root) continue;
      Vec3 w = rotate(unturn, want[size_t(j)] - want[size_t(hips)]);
      EXPECT_LT(length(w - got[size_t(j)]), 1e-3) << model->skeleton->joints[j].name << " frame " << f;
    }
  }
}

TEST(PuppetPairs, ThreePairsLearnATableThatFitsThemAndIsReported) {
  auto model = makeBodyModel(builtinBandaiSkeleton());
  ASSERT_TRUE(model);
  PairSet pairs;
  MappingTable prior = defaultMapping().tables[0];
  EXPECT_FALSE(pairs.learn(prior, 100));  // no pairs yet
  // Three targets: index curled -> the arm forward 80 deg; fist -> a bow; open hand -> standing.
  GloveAngles index{}, fist{}, open{};
  index[2] = index[3] = 90;
  fist.fill(90);
  PuppetAngles armUp{}, bow{}, stand{};
  armUp[6 * 3] = -80;
  bow[1 * 3] = 30, bow[2 * 3] = 20;
  pairs.add(index, armUp, "arm up");
  pairs.add(fist, bow, "bow");
  pairs.add(open, stand, "stand");
  EXPECT_EQ(pairs.size(), 3);
  auto l = pairs.learn(prior, 1.0);
  ASSERT_TRUE(l) << l.error().str();
  EXPECT_EQ(l->table.name, "limbs");
  EXPECT_EQ(l->report.pairs, 3);
  EXPECT_LT(l->report.rmsDeg, 0.5);
  EXPECT_LT(l->report.maxDeg, 2.0);
  EXPECT_GT(l->report.conditionNumber, 1);
  PuppetAngles got = applyTable(l->table, index);
  EXPECT_NEAR(got[6 * 3], -80, 2);
  EXPECT_NEAR(applyTable(l->table, fist)[3], 30, 2);
  // A strong prior fits worse, and says so.
  auto stiff = pairs.learn(prior, 1e7);
  ASSERT_TRUE(stiff);
  EXPECT_GT(stiff->report.rmsDeg, l->report.rmsDeg + 1);
  std::string text = fitReportText(stiff->report, defaultMapping().joints);
  EXPECT_NE(text.find("3 pairs: RMS"), std::string::npos) << text;
  EXPECT_FALSE(pairs.learn(prior, -1));
  EXPECT_TRUE(pairs.remove(0));
  EXPECT_EQ(pairs.label(0), "bow");
  EXPECT_FALSE(pairs.remove(5));
}

struct ScopedEnv {
  std::string name;
  std::optional<std::string> old;
  ScopedEnv(const char* n, const std::string& v) : name(n) {
    if (const char* o = std::getenv(n)) old = o;
    ::setenv(n, v.c_str(), 1);
  }
  ~ScopedEnv() {
    if (old)
      ::setenv(name.c_str(), old->c_str(), 1);
    else
      ::unsetenv(name.c_str());
  }
};

TEST(PuppetCalibration, SavedPerDeviceInTheConfigFolder) {
  TempDir dir;
  {
    ScopedEnv xdg("XDG_CONFIG_HOME", (dir.p / "xdg").string());
    EXPECT_EQ(calibrationStorePath(), (dir.p / "xdg/motionsketch/glove_calibration.json").string());
  }
  ScopedEnv xdg("XDG_CONFIG_HOME", "");
  ScopedEnv home("HOME", (dir.p / "home").string());
  const std::string path = calibrationStorePath();
  ASSERT_EQ(path, (dir.p / "home/.config/motionsketch/glove_calibration.json").string());
  EXPECT_FALSE(loadDeviceCalibration(path, "virtual"));  // no file yet: nothing, no error
  std::string glove = deviceKey(0x5d70, 0x11, "SN42");
  EXPECT_EQ(glove, "5d70:0011:SN42");
  SensorCalibration a{{0.1, 0.2, 0.3}, {1.1, 1.2, 1.3}}, v{{0, 0}, {80, 85}};
  ASSERT_FALSE(saveDeviceCalibration(path, glove, a));
  ASSERT_FALSE(saveDeviceCalibration(path, "virtual", v));
  auto back = loadDeviceCalibration(path, glove);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->flat, a.flat);
  EXPECT_EQ(back->fist, a.fist);
  EXPECT_EQ(loadDeviceCalibration(path, "virtual")->fist, v.fist);
  EXPECT_FALSE(loadDeviceCalibration(path, "5d70:0011:other"));
  // Saving one device again keeps the others.
  a.fist[0] = 2;
  ASSERT_FALSE(saveDeviceCalibration(path, glove, a));
  EXPECT_EQ(loadDeviceCalibration(path, glove)->fist[0], 2);
  EXPECT_TRUE(loadDeviceCalibration(path, "virtual"));
  // A bad file is reported with its name and field, and not overwritten.
  std::ofstream(path)
      << R"({"format":"motionsketch.glove_calibration","version":1,"devices":{"x":{"flat":[1],"fist":["a"]}}})";
  std::string err;
  EXPECT_FALSE(loadDeviceCalibration(path, "x", &err));
  EXPECT_NE(err.find(path), std::string::npos) << err;
  EXPECT_NE(err.find("devices.x.fist[0]"), std::string::npos) << err;
  auto refused = saveDeviceCalibration(path, "virtual", v);
  ASSERT_TRUE(refused);
  EXPECT_NE(readWholeFile(path)->find("\"a\""), std::string::npos);
  for (const char* text :
       {"", "[]", R"({"format":"x","version":1})", R"({"format":"motionsketch.glove_calibration"})",
        R"({"format":"motionsketch.glove_calibration","version":1,"devices":{"k":{"flat":[1]}}})",
        R"({"format":"motionsketch.glove_calibration","version":1,"devices":{"k":{"flat":[1],"fist":[]}}})"})
    EXPECT_FALSE(parseCalibrationStore(text, "c.json")) << text;
}

}  // namespace
}  // namespace ms::puppet
