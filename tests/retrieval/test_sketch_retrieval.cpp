// Sketch retrieval on the real Bandai Namco clips (skips without the shared data).
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "motion/forward_kinematics.h"
#include "recon/sketch_view.h"
#include "retrieval/sketch_retrieval.h"
#include "testsupport/synthetic_sketch.h"
#include "tests/retrieval/shared_library.h"
#include "tests/test_util.h"

using namespace ms;

namespace {

bool overlapsHalf(const RetrievalResult& r, const std::string& clip, int s, int e) {
  if (r.clip != clip || r.mirrored) return false;
  int ov = std::min(r.endFrame, e) - std::max(r.startFrame, s) + 1;
  return 2 * ov >= e - s + 1;
}

SketchDocument cleanSketch(const test::SharedLibrary& sh, int clip, int start, int end, double yaw,
                           std::uint32_t seed) {
  SketchNoise noise;  // no noise
  auto doc = syntheticSketch(sh.clips[clip], sh.roles, start, end, yaw, 10, noise, seed);
  EXPECT_TRUE(doc.ok());
  return *doc;
}

}  // namespace

// Bad sketches: each error names the joint at fault.
TEST(SketchRetrieval, BadSketchesNameTheJoint) {
  MS_REQUIRE_SHARED_DATA();
  const test::SharedLibrary& sh = test::sharedLibrary();
  SketchDocument good = cleanSketch(sh, 0, 10, 60, 30, 1);
  RetrievalOptions o;
  {
    SketchDocument d = good;
    d.initial.joints[int(SketchJoint::l_knee)].reset();
    auto r = sh.retriever().retrieve(d, o, nullptr, "s.msketch.json");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().field, "initial.joints.l_knee");
  }
  {
    SketchDocument d = good;
    d.closing.set(SketchJoint::r_wrist, {1e6, 10});
    auto r = sh.retriever().retrieve(d, o);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().field, "closing.joints.r_wrist");
    EXPECT_NE(r.error().message.find("outside"), std::string::npos);
  }
  {
    SketchDocument d = good;
    d.tpose.set(SketchJoint::r_elbow, d.tpose.at(SketchJoint::r_shoulder));
    auto r = sh.retriever().retrieve(d, o);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().field, "tpose.joints.r_elbow");
    EXPECT_NE(r.error().message.find("zero length"), std::string::npos);
  }
  EXPECT_TRUE(sh.retriever().retrieve(good, o).ok());
}

// A drawing that leaves the canvas (a dash drawn from its start pose's place
// ends thousands of pixels beyond the edge) is retrieved as it would be on
// the canvas: the features are relative, so moving the whole drawing changes
// nothing.
TEST(SketchRetrieval, ADrawingOffTheCanvasIsRetrievedAsOnIt) {
  MS_REQUIRE_SHARED_DATA();
  const test::SharedLibrary& sh = test::sharedLibrary();
  const SketchDocument good = cleanSketch(sh, 0, 10, 60, 30, 1);
  SketchDocument moved = good;
  const double dx = 3 * good.canvasWidth, dy = -2 * good.canvasHeight;
  for (Figure* f : {&moved.tpose, &moved.initial, &moved.closing})
    for (auto& j : f->joints)
      if (j) j->x += dx, j->y += dy;
  for (auto& line : moved.trajectories)
    for (InkPoint& p : line.points) p.x += dx, p.y += dy;
  RetrievalOptions o;
  auto a = sh.retriever().retrieve(good, o), b = sh.retriever().retrieve(moved, o);
  ASSERT_TRUE(a.ok());
  ASSERT_TRUE(b.ok()) << b.error().str();
  ASSERT_FALSE(a->empty());
  ASSERT_EQ(a->size(), b->size());
  for (size_t k = 0; k < std::min<size_t>(a->size(), 5); ++k) {
    EXPECT_EQ((*a)[k].clip, (*b)[k].clip);
    EXPECT_EQ((*a)[k].startFrame, (*b)[k].startFrame);
    EXPECT_EQ((*a)[k].endFrame, (*b)[k].endFrame);
    EXPECT_NEAR((*a)[k].score, (*b)[k].score, 1e-3 * std::abs((*a)[k].score) + 1e-6);
  }
}

// Feature memory stays under 200 bytes a frame; every clip is in the store.
TEST(SketchRetrieval, StoreIsCompact) {
  MS_REQUIRE_SHARED_DATA();
  const PostureStore& st = test::sharedLibrary().retriever().store();
  EXPECT_EQ(st.frames, 31914);
  EXPECT_EQ(st.clips.size(), 174u);
  EXPECT_LT(double(st.featureBytes()) / st.frames, 200.0);
  // Reconstructed world joints agree with forward kinematics to the quantum.
  const Clip& c = test::sharedLibrary().clips[3];
  auto p = framePositions(c, 17);
  int g = st.clips[3].firstFrame + 17;
  for (int j = 0; j < kPostureJoints; ++j)
    EXPECT_LT(length(st.worldJoint(g, j) - p[test::sharedLibrary().roles.joint[j]]), 0.02) << j;
}

// Noise-free sketches of library segments: the default method ranks the
// true segment first, the paper's method finds it in its top 5; the result's
// camera lays the start frame onto the drawn initial figure.
TEST(SketchRetrieval, FindsCleanSegments) {
  MS_REQUIRE_SHARED_DATA();
  const test::SharedLibrary& sh = test::sharedLibrary();
  std::mt19937 rng(21);
  int firstDefault = 0, top5Paper = 0, n = 8;
  for (int i = 0; i < n; ++i) {
    int c = std::uniform_int_distribution<int>(0, int(sh.clips.size()) - 1)(rng);
    int len = 45, start = std::uniform_int_distribution<int>(0, sh.clips[c].frameCount - len - 1)(rng);
    double yaw = std::uniform_real_distribution<double>(0, 360)(rng);
    SketchDocument d = cleanSketch(sh, c, start, start + len, yaw, rng());
    RetrievalOptions o;
    o.top = 5;
    auto def = sh.retriever().retrieve(d, o);
    ASSERT_TRUE(def.ok());
    ASSERT_FALSE(def->empty());
    if (overlapsHalf(def->front(), sh.clips[c].name, start, start + len)) {
      ++firstDefault;
      // The camera of the result projects its start frame onto the drawing.
      const RetrievalResult& r = def->front();
      auto p = framePositions(sh.clips[c], r.startFrame);
      double err = 0;
      for (int j = 0; j < kPostureJoints; ++j)
        err += length(r.camera.project(p[sh.roles.joint[j]]) - d.initial.at(SketchJoint(j)));
      EXPECT_LT(err / kPostureJoints, 15.0) << "mean pixel error of the result camera";
      EXPECT_LE(r.score, (*def)[def->size() - 1].score);
    }
    o.method = RetrievalMethod::paper;
    auto pap = sh.retriever().retrieve(d, o);
    ASSERT_TRUE(pap.ok());
    for (const auto& r : *pap)
      if (overlapsHalf(r, sh.clips[c].name, start, start + len)) {
        ++top5Paper;
        break;
      }
  }
  EXPECT_GE(firstDefault, n - 1);
  EXPECT_GE(top5Paper, n / 2);
}

// Sketches drawn like the evaluation's high noise level (every bone off by
// up to 15%, 10 px joint jitter, jittered unevenly sampled motion line,
// random yaw and elevation): the default method still puts the true segment
// in its top 5 for most of them and ranks it at least as well as the paper's
// method (which, with its threshold, mostly finds nothing at this noise).
TEST(SketchRetrieval, FindsNoisySegments) {
  MS_REQUIRE_SHARED_DATA();
  const test::SharedLibrary& sh = test::sharedLibrary();
  std::mt19937 rng(33);
  int top5Default = 0, top5Paper = 0, n = 12;
  for (int i = 0; i < n; ++i) {
    int c = std::uniform_int_distribution<int>(0, int(sh.clips.size()) - 1)(rng);
    int len = std::min(60, sh.clips[c].frameCount - 2);
    int start = std::uniform_int_distribution<int>(0, sh.clips[c].frameCount - len - 1)(rng);
    SketchNoise noise;
    noise.jointJitterPx = 10, noise.boneLengthError = 0.15, noise.trajectoryJitterPx = 10;
    double yaw = std::uniform_real_distribution<double>(0, 360)(rng);
    double elevation = std::uniform_real_distribution<double>(-7, 25)(rng);
    auto d = syntheticSketch(sh.clips[c], sh.roles, start, start + len, yaw, elevation, noise, rng());
    ASSERT_TRUE(d.ok());
    for (int m = 0; m < 2; ++m) {
      RetrievalOptions o;
      o.top = 5;
      o.method = m == 0 ? RetrievalMethod::improved : RetrievalMethod::paper;
      auto res = sh.retriever().retrieve(*d, o);
      ASSERT_TRUE(res.ok());
      for (const auto& r : *res)
        if (overlapsHalf(r, sh.clips[c].name, start, start + len)) {
          ++(m == 0 ? top5Default : top5Paper);
          break;
        }
    }
  }
  EXPECT_GE(top5Default, 9) << "of " << n;
  EXPECT_GE(top5Default, top5Paper);
}

// The re-ranking by a joint camera fit (segment_fit.h) puts the drawn
// segment first more often than the score it refines, on high-noise sketches
// of short segments (where other cycles of the same clip compete).
TEST(SketchRetrieval, CameraFitReRankingFindsMoreFirst) {
  MS_REQUIRE_SHARED_DATA();
  const test::SharedLibrary& sh = test::sharedLibrary();
  std::mt19937 rng(21);
  int first[2] = {0, 0}, refused = 0;
  const int n = 100;
  for (int i = 0; i < n; ++i) {
    int c = std::uniform_int_distribution<int>(0, int(sh.clips.size()) - 1)(rng);
    int len = std::min(std::uniform_int_distribution<int>(20, 90)(rng), sh.clips[c].frameCount - 2);
    int start = std::uniform_int_distribution<int>(0, sh.clips[c].frameCount - len - 1)(rng);
    SketchNoise noise;
    noise.jointJitterPx = 10, noise.boneLengthError = 0.15, noise.trajectoryJitterPx = 10;
    noise.scalePxPerUnit = std::uniform_real_distribution<double>(1.8, 3.0)(rng);
    double yaw = std::uniform_real_distribution<double>(0, 360)(rng);
    double elevation = std::uniform_real_distribution<double>(-7, 25)(rng);
    auto d = syntheticSketch(sh.clips[c], sh.roles, start, start + len, yaw, elevation, noise, rng());
    ASSERT_TRUE(d.ok());
    for (int m = 0; m < 2; ++m) {
      RetrievalOptions o;
      o.top = 5;
      // The fit's own effect, on the score it was measured against (the
      // travel costs, which lift the score before the fit, off in both).
      o.prior.unlinedTravelWeight = 0, o.prior.lineOverrunWeight = 0;
      if (m == 0) o.fit.candidates = 0;
      auto res = sh.retriever().retrieve(*d, o);
      if (!res.ok()) {  // a noisy pelvis can have no plane (exit 2 in the CLI); both methods refuse it alike
        ++refused;
        break;
      }
      if (!res->empty() && overlapsHalf(res->front(), sh.clips[c].name, start, start + len)) ++first[m];
    }
  }
  std::printf("first without the fit %d, with %d of %d (%d refused)\n", first[0], first[1], n, refused);
  EXPECT_LE(refused, 4);
  EXPECT_GE(first[1], first[0] + 5) << "of " << n;  // measured 68 -> 76 of 100
}

// No result is shorter than `minDurationSeconds` (a drawing of two postures
// and motion lines is a motion; refinement needs at least 3 frames), whatever
// the setting, on sketches of 20-90 frame segments.
TEST(SketchRetrieval, ResultsSpanTheMinimumDuration) {
  MS_REQUIRE_SHARED_DATA();
  const test::SharedLibrary& sh = test::sharedLibrary();
  std::mt19937 rng(5);
  int shortWithout = 0;
  for (int i = 0; i < 12; ++i) {
    int c = std::uniform_int_distribution<int>(0, int(sh.clips.size()) - 1)(rng);
    int len = std::min(std::uniform_int_distribution<int>(20, 90)(rng), sh.clips[c].frameCount - 2);
    int start = std::uniform_int_distribution<int>(0, sh.clips[c].frameCount - len - 1)(rng);
    SketchNoise noise;
    noise.jointJitterPx = 6, noise.boneLengthError = 0.1, noise.trajectoryJitterPx = 6;
    auto d = syntheticSketch(sh.clips[c], sh.roles, start, start + len,
                             std::uniform_real_distribution<double>(0, 360)(rng), 10, noise, rng());
    ASSERT_TRUE(d.ok());
    for (double minSeconds : {0.0, 0.2, 0.5}) {
      RetrievalOptions o;
      o.top = 10;
      o.minDurationSeconds = minSeconds;
      auto res = sh.retriever().retrieve(*d, o);
      ASSERT_TRUE(res.ok());
      const int minFrames = std::max(1, int(std::lround(minSeconds * 30)));
      for (const auto& r : *res) {
        EXPECT_GE(r.endFrame - r.startFrame, minFrames) << r.clip << " " << r.startFrame << "-" << r.endFrame;
        if (minSeconds == 0 && r.endFrame - r.startFrame < 6) ++shortWithout;
      }
    }
  }
  std::printf("results under 0.2 s without the minimum: %d of 120\n", shortWithout);
}
