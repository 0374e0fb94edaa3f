// `motionsketch refine` end to end: library import, a sketch file drawn from
// another clip, --clip/--start/--end, JSON metrics, the BVH it writes.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "../test_util.h"
#include "motion/bvh.h"
#include "motion/clip_ops.h"
#include "motion/file_io.h"
#include "motion/forward_kinematics.h"
#include "motion/library.h"
#include "testsupport/refine_sketch.h"

using namespace ms;

namespace {
std::string runCapture(const std::string& cmd, int* status) {
  std::string out;
  FILE* p = popen(cmd.c_str(), "r");
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  int rc = pclose(p);
  *status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  return out;
}
}  // namespace

TEST(CliRefine, RefinesANamedSegmentAndWritesAValidBvh) {
  MS_REQUIRE_SHARED_DATA();
  const std::string exe = std::string(MS_BINARY_DIR) + "/app/motionsketch";
  if (!std::filesystem::exists(exe)) GTEST_SKIP() << "motionsketch not built at " << exe;
  auto dir = ms::test::tempDir("cli-refine");
  const std::string a = "dataset-1_bye_normal_001", b = "dataset-1_bye_happy_001";
  {
    auto lib = Library::open((dir / "lib.sqlite").string());
    ASSERT_TRUE(lib.ok());
    auto rep = (*lib)->import({ms::test::sharedDataDir() + "/" + a + ".bvh"});
    ASSERT_EQ(rep.imported, 1);
  }
  auto ca = loadBvhClip(ms::test::sharedDataDir() + "/" + a + ".bvh");
  auto cb = loadBvhClip(ms::test::sharedDataDir() + "/" + b + ".bvh");
  ASSERT_TRUE(ca.ok() && cb.ok());
  JointRoles roles = *mapJointRoles(*ca->skeleton);
  Clip segA = subClip(*ca, 37, 96), segB = subClip(*cb, 36, 95);
  alignClipTo(segB, segA, roles);
  SketchCamera cam = cameraForClip(segA, 0, -20, 5, 1000);
  SketchDocument doc = sketchFromClip(segB, roles, cam, {SketchJoint::r_wrist, SketchJoint::l_wrist});
  const std::string sketch = (dir / "s.msketch.json").string(), out = (dir / "out.bvh").string();
  ASSERT_FALSE(saveSketch(doc, sketch).has_value());

  int status = 0;
  std::string json = runCapture(exe + " refine " + sketch + " --db " + (dir / "lib.sqlite").string() + " --clip " + a +
                                    " --start 37 --end 96 --out " + out + " --json",
                                &status);
  ASSERT_EQ(status, 0) << json;
  auto j = nlohmann::json::parse(json);
  EXPECT_EQ(j["clip"], a);
  EXPECT_EQ(j["start_frame"], 37);
  EXPECT_EQ(j["end_frame"], 96);
  EXPECT_LT(j["metrics"]["initial_error_px"].get<double>(), 3.0);
  EXPECT_LT(j["metrics"]["closing_error_px"].get<double>(), 3.0);
  for (const char* k : {"trajectory_error_px", "jitter"}) EXPECT_TRUE(j["metrics"].contains(k));

  auto written = loadBvhClip(out);
  ASSERT_TRUE(written.ok()) << written.error().str();
  ASSERT_EQ(written->frameCount, 60);
  // Bone lengths (below the moving root) are the source's.
  int root = roles[SketchJoint::root];
  for (int f : {0, 30, 59}) {
    auto p = framePositions(*written, f), q = framePositions(segA, f);
    for (int k = 0; k < written->jointCount(); ++k) {
      int par = written->skeleton->joints[k].parent;
      if (par < 0 || k == root || par < root) continue;
      EXPECT_NEAR(length(p[k] - p[par]), length(q[k] - q[par]), 1e-3);
    }
  }
  std::string check = runCapture(exe + " bvh check " + out + " --json", &status);
  EXPECT_EQ(status, 0) << check;

  // One thread: the same motion (the second thread only runs the closing
  // posture beside the initial one).
  const std::string out1 = (dir / "out1.bvh").string();
  std::string j1 = runCapture(exe + " refine " + sketch + " --db " + (dir / "lib.sqlite").string() + " --clip " + a +
                                  " --start 37 --end 96 --threads 1 --out " + out1 + " --json",
                              &status);
  ASSERT_EQ(status, 0) << j1;
  EXPECT_EQ(nlohmann::json::parse(j1)["metrics"], j["metrics"]);
  EXPECT_EQ(*readWholeFile(out1), *readWholeFile(out));

  // The previous blend on request: the same end poses, another motion between.
  EXPECT_EQ(j["blend"], "character");
  const std::string outLocal = (dir / "out_local.bvh").string();
  std::string jl = runCapture(exe + " refine " + sketch + " --db " + (dir / "lib.sqlite").string() + " --clip " + a +
                                  " --start 37 --end 96 --blend local --out " + outLocal + " --json",
                              &status);
  ASSERT_EQ(status, 0) << jl;
  EXPECT_EQ(nlohmann::json::parse(jl)["blend"], "local");
  EXPECT_LT(nlohmann::json::parse(jl)["metrics"]["closing_error_px"].get<double>(), 3.0);
  EXPECT_NE(*readWholeFile(outLocal), *readWholeFile(out));

  // The capture as it is on request (--low-pass 0): the source's jitter is
  // the same (it is the segment as given), the motion another.
  EXPECT_EQ(j["low_pass_hz"].get<double>(), 6.0);
  const std::string outRaw = (dir / "out_raw.bvh").string();
  std::string jr = runCapture(exe + " refine " + sketch + " --db " + (dir / "lib.sqlite").string() + " --clip " + a +
                                  " --start 37 --end 96 --low-pass 0 --out " + outRaw + " --json",
                              &status);
  ASSERT_EQ(status, 0) << jr;
  EXPECT_EQ(nlohmann::json::parse(jr)["low_pass_hz"].get<double>(), 0.0);
  EXPECT_EQ(nlohmann::json::parse(jr)["metrics"]["source_jitter"], j["metrics"]["source_jitter"]);
  EXPECT_LT(nlohmann::json::parse(jr)["metrics"]["closing_error_px"].get<double>(), 3.0);
  EXPECT_NE(*readWholeFile(outRaw), *readWholeFile(out));

  // glTF by extension (binary .glb: the "glTF" magic), with the previous all-frames method.
  const std::string glb = (dir / "out.glb").string();
  std::string gj = runCapture(exe + " refine " + sketch + " --db " + (dir / "lib.sqlite").string() + " --clip " + a +
                                  " --start 37 --end 96 --method continuity-frames --out " + glb + " --json",
                              &status);
  ASSERT_EQ(status, 0) << gj;
  EXPECT_EQ(nlohmann::json::parse(gj)["method"], "continuity-frames");
  {
    auto bytes = readWholeFile(glb);
    ASSERT_TRUE(bytes.ok());
    ASSERT_GT(bytes->size(), 12u);
    EXPECT_EQ(bytes->substr(0, 4), "glTF");
  }

  // Usage errors exit 2: a segment beyond the clip, an unknown method.
  runCapture(exe + " refine " + sketch + " --db " + (dir / "lib.sqlite").string() + " --clip " + a +
                 " --start 37 --end 9999 --out " + out + " 2>/dev/null",
             &status);
  EXPECT_EQ(status, 2);
  runCapture(exe + " refine " + sketch + " --db " + (dir / "lib.sqlite").string() + " --clip " + a +
                 " --start 37 --end 96 --method magic --out " + out + " 2>/dev/null",
             &status);
  EXPECT_EQ(status, 2);
  std::string err = runCapture(exe + " refine " + sketch + " --db " + (dir / "lib.sqlite").string() + " --clip " + a +
                                   " --start 37 --end 96 --threads 0 --out " + out + " 2>&1",
                               &status);
  EXPECT_EQ(status, 2);
  EXPECT_NE(err.find("--threads"), std::string::npos) << err;
  err = runCapture(exe + " refine " + sketch + " --db " + (dir / "lib.sqlite").string() + " --clip " + a +
                       " --start 37 --end 96 --blend world --out " + out + " 2>&1",
                   &status);
  EXPECT_EQ(status, 2);
  EXPECT_NE(err.find("--blend"), std::string::npos) << err;
  err = runCapture(exe + " refine " + sketch + " --db " + (dir / "lib.sqlite").string() + " --clip " + a +
                       " --start 37 --end 96 --low-pass -1 --out " + out + " 2>&1",
                   &status);
  EXPECT_EQ(status, 2);
  EXPECT_NE(err.find("--low-pass"), std::string::npos) << err;
}
