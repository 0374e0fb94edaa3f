// End-to-end: the real `motionsketch retrieve` executable on sketch files
// (skips without the shared data).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "motion/bvh.h"
#include "motion/library.h"
#include "motion/mirror.h"
#include "testsupport/synthetic_sketch.h"
#include "testsupport/fixture_clips.h"
#include "tests/test_util.h"

using namespace ms;

namespace {
std::string exe() { return std::string(MS_BINARY_DIR) + "/app/motionsketch"; }

struct CliRun {
  int status = -1;
  std::string out, err;
};
CliRun run(const std::string& args, const std::filesystem::path& dir) {
  std::string cmd = exe() + " " + args + " >" + (dir / "out.txt").string() + " 2>" + (dir / "err.txt").string();
  int rc = std::system(cmd.c_str());
  CliRun r;
  r.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  auto slurp = [](const std::filesystem::path& p) {
    std::ifstream f(p);
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
  };
  r.out = slurp(dir / "out.txt"), r.err = slurp(dir / "err.txt");
  return r;
}
}  // namespace

TEST(SketchCli, RetrieveGoodAndBadSketches) {
  if (!std::filesystem::exists(exe())) GTEST_SKIP() << "no executable at " << exe();
  auto dir = test::tempDir("sketch-cli");
  const std::string db = (dir / "lib.sqlite").string();
  {
    auto lib = Library::open(db);
    ASSERT_TRUE(lib.ok());
    (*lib)->import({fixture::dir()});  // our five fixture clips (testsupport/fixture_clips.h)
  }
  auto lib = Library::open(db);
  auto clip = (*lib)->loadClip("walk");
  ASSERT_TRUE(clip.ok());
  auto roles = mapJointRoles(*clip->skeleton);
  SketchNoise noise;
  noise.jointJitterPx = 2, noise.boneLengthError = 0.05, noise.trajectoryJitterPx = 2;
  auto doc = syntheticSketch(*clip, *roles, 20, 70, 120, 10, noise, 5);
  ASSERT_TRUE(doc.ok());

  const std::string good = (dir / "good.msketch.json").string();
  ASSERT_FALSE(saveSketch(*doc, good));
  CliRun ok = run("retrieve " + good + " --db " + db + " --top 5 --json", dir);
  ASSERT_EQ(ok.status, 0) << ok.err;
  auto j = nlohmann::json::parse(ok.out);
  ASSERT_FALSE(j["results"].empty());
  EXPECT_EQ(j["results"][0]["clip"], "walk");
  EXPECT_EQ(j["results"][0]["mirrored"], false);
  for (const char* k : {"start_frame", "end_frame", "mirrored", "score", "initial_distance", "closing_distance",
                        "trajectory_similarity", "pelvis_normal"})
    EXPECT_TRUE(j["results"][0].contains(k)) << k;
  EXPECT_TRUE(j["timing_ms"].contains("total"));
  CliRun paper = run("retrieve " + good + " --db " + db + " --method paper --json", dir);
  EXPECT_TRUE(paper.status == 0 || paper.status == 1) << paper.err;

  // Bad sketches exit 2 naming the joint.
  struct Bad {
    const char* name;
    std::function<void(SketchDocument&)> spoil;
    const char* field;
  };
  std::vector<Bad> bad = {
      {"missing", [](SketchDocument& d) { d.closing.joints[int(SketchJoint::l_ankle)].reset(); },
       "closing.joints.l_ankle"},
      {"far",
       [](SketchDocument& d) {
         d.initial.set(SketchJoint::head, {50000, 20});
       },
       "initial.joints.head"},
      {"zero", [](SketchDocument& d) { d.tpose.set(SketchJoint::l_knee, d.tpose.at(SketchJoint::l_hip)); },
       "tpose.joints.l_knee"},
  };
  for (const Bad& b : bad) {
    SketchDocument d = *doc;
    b.spoil(d);
    const std::string path = (dir / (std::string(b.name) + ".msketch.json")).string();
    ASSERT_FALSE(saveSketch(d, path));
    CliRun r = run("retrieve " + path + " --db " + db + " --json", dir);
    EXPECT_EQ(r.status, 2) << b.name;
    EXPECT_NE(r.err.find(b.field), std::string::npos) << b.name << ": " << r.err;
    EXPECT_NE(r.err.find(path), std::string::npos) << b.name << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << b.name;
  }
  std::filesystem::remove_all(dir);
}

// A drawing of a wave with the other hand: `retrieve --json` says the best
// result is the clip's mirror image, `--no-mirrored` finds no mirrored
// result, and `refine` refines and writes that mirror image (its JSON says
// mirrored; the BVH is on the clip's skeleton).
TEST(SketchCli, RetrieveAndRefineSayMirrored) {
  if (!std::filesystem::exists(exe())) GTEST_SKIP() << "no executable at " << exe();
  auto dir = test::tempDir("sketch-cli-mirrored");
  const std::string db = (dir / "lib.sqlite").string();
  {
    auto lib = Library::open(db);
    ASSERT_TRUE(lib.ok());
    (*lib)->import({fixture::dir()});  // our five fixture clips (testsupport/fixture_clips.h)
  }
  auto lib = Library::open(db);
  auto clip = (*lib)->loadClip("wave");
  ASSERT_TRUE(clip.ok());
  auto roles = mapJointRoles(*clip->skeleton);
  SketchNoise noise;
  noise.jointJitterPx = 2, noise.boneLengthError = 0.05, noise.trajectoryJitterPx = 2;
  const int start = clip->frameCount / 3, end = start + 45;
  auto doc = syntheticSketch(mirrorClip(*clip), *roles, start, end, 20, 8, noise, 3);
  ASSERT_TRUE(doc.ok());
  const std::string path = (dir / "left-handed.msketch.json").string();
  ASSERT_FALSE(saveSketch(*doc, path));
  CliRun r = run("retrieve " + path + " --db " + db + " --top 5 --json", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  ASSERT_FALSE(j["results"].empty());
  EXPECT_EQ(j["results"][0]["clip"], clip->name);
  EXPECT_EQ(j["results"][0]["mirrored"], true);
  CliRun plain = run("retrieve " + path + " --db " + db + " --top 5 --no-mirrored --json", dir);
  ASSERT_EQ(plain.status, 0) << plain.err;
  const nlohmann::json plainJson = nlohmann::json::parse(plain.out);  // alive through the loop
  for (const auto& x : plainJson["results"]) EXPECT_EQ(x["mirrored"], false);
  const std::string out = (dir / "refined.bvh").string();
  CliRun ref = run("refine " + path + " --db " + db + " --out " + out + " --json", dir);
  ASSERT_EQ(ref.status, 0) << ref.err;
  auto rj = nlohmann::json::parse(ref.out);
  EXPECT_EQ(rj["clip"], clip->name);
  EXPECT_EQ(rj["mirrored"], true);
  EXPECT_LT(rj["metrics"]["initial_error_px"].get<double>(), 15.0);
  auto written = loadBvhClip(out);
  ASSERT_TRUE(written.ok()) << written.error().str();
  EXPECT_EQ(written->skeleton->hash(), clip->skeleton->hash());
  std::filesystem::remove_all(dir);
}
