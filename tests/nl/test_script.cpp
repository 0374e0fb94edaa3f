// The whole pipeline on the Bandai Namco clips: motion frames stored in the
// library, search, scheduling with automatic motions, synthesis.
#include <gtest/gtest.h>

#include <cmath>

#include "motion/clip_ops.h"
#include "motion/joint_roles.h"
#include "nl/motion_store.h"
#include "nl/script.h"
#include "nl/synthesis.h"
#include "nl_test_scene.h"
#include "test_util.h"

namespace ms::nl {
namespace {

struct Fixture {
  std::unique_ptr<Library> library;
  MotionDatabase db;
  std::unique_ptr<ScriptEngine> engine;
  MotionStoreReport first, second;
};

Fixture* fixture() {
  static std::unique_ptr<Fixture> f = [] {
    std::unique_ptr<Fixture> x;
    if (!ms::test::haveSharedData()) return x;
    auto dir = ms::test::tempDir("nl-script");
    auto lib = Library::open((dir / "lib.sqlite").string());
    if (!lib) return x;
    ImportOptions opt;
    opt.threads = 2;
    (*lib)->import({ms::test::sharedDataDir()}, opt);
    auto e = ScriptEngine::create();
    if (!e) return x;
    x = std::make_unique<Fixture>();
    x->library = std::move(*lib);
    auto db = loadMotionDatabase(*x->library, &x->first);
    if (!db) return std::unique_ptr<Fixture>();
    loadMotionDatabase(*x->library, &x->second);
    x->db = *db;
    x->engine = std::move(*e);
    return x;
  }();
  return f.get();
}

#define REQUIRE_FIXTURE()   \
  MS_REQUIRE_SHARED_DATA(); \
  Fixture* fx = fixture();  \
  if (!fx) GTEST_SKIP() << "Link Grammar or WordNet missing (scripts/deps.sh), or the import failed";

ScriptResult run(Fixture* fx, const std::string& text) {
  auto r = fx->engine->run(text, test::testScene(), fx->db, "test.scene.json");
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().str());
  return r.ok() ? *r : ScriptResult{};
}

std::vector<const TimetableEntry*> entriesFor(const ScriptResult& r, int q) {
  std::vector<const TimetableEntry*> out;
  for (const auto& e : r.schedule.entries)
    if (e.forQuery == q) out.push_back(&e);
  return out;
}

TEST(NlScript, InvalidInputs) {
  REQUIRE_FIXTURE();
  auto bad = fx->engine->run("Morpheus waves.", test::testScene(), fx->db, "s.json");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().str().find("Morpheus"), std::string::npos);
  Scene s = test::testScene();
  s.characters[0].type = "dragon";
  // A type the hierarchy lacks: animated as a human, with a warning naming it.
  auto badType = fx->engine->run("Jack waves.", s, fx->db, "s.json");
  ASSERT_TRUE(badType.ok());
  ASSERT_EQ(badType->warnings.size(), 1u);
  EXPECT_NE(badType->warnings[0].find("dragon"), std::string::npos);
  EXPECT_NE(badType->warnings[0].find("Jack"), std::string::npos);
  EXPECT_GE(badType->schedule.mainEntry[0], 0);
}

TEST(NlScript, MotionFramesAreStoredInTheLibrary) {
  REQUIRE_FIXTURE();
  // Every Bandai Namco clip is described (some twice: a style typical of a character type).
  EXPECT_GE(fx->first.described, 174);
  EXPECT_EQ(fx->second.described, 0);
  EXPECT_EQ(fx->second.loaded, fx->first.described);
  int punch = fx->db.indexOf("dataset-1_punch_normal_001");
  ASSERT_GE(punch, 0);
  const MotionFrame& f = fx->db.frames[size_t(punch)];
  ASSERT_TRUE(f.contact.has_value());
  EXPECT_EQ(f.contact->type, "hit");
  EXPECT_TRUE(f.contact->endEffector == "r_wrist" || f.contact->endEffector == "l_wrist");
  EXPECT_GT(f.contact->vertical, 0.9);  // a punch lands at chest or head height
  EXPECT_LT(f.contact->vertical, 1.9);
  EXPECT_GT(f.contact->horizontal, 0.2);
  EXPECT_GT(f.contact->time, 0.2);
  EXPECT_LT(f.duration, 2.5);  // one blow out of the take
  int kick = fx->db.indexOf("dataset-1_kick_normal_001");
  ASSERT_GE(kick, 0);
  EXPECT_LT(fx->db.frames[size_t(kick)].contact->vertical, f.contact->vertical);
  int walk = fx->db.indexOf("dataset-1_walk_normal_001");
  ASSERT_GE(walk, 0);
  EXPECT_GT(fx->db.frames[size_t(walk)].travelForward, 1.0);
  int back = fx->db.indexOf("dataset-1_walk-back_happy_001");
  ASSERT_GE(back, 0);
  EXPECT_LT(fx->db.frames[size_t(back)].travelForward, 0.0);
}

TEST(NlScript, AutomaticWalkAndTakeBeforeUse) {
  REQUIRE_FIXTURE();
  // Jack stands at the origin, the sword 3.6 m away, Neo 4 m away.
  ScriptResult r = run(fx, "Jack slashes Neo with the sword.");
  ASSERT_EQ(r.understanding.frames.size(), 1u);
  auto es = entriesFor(r, 0);
  std::vector<std::string> verbs;
  for (auto* e : es) verbs.push_back(e->verb + (e->automatic ? "*" : ""));
  // walk to the sword, take it, walk to Neo, slash (turns where needed).
  auto pos = [&](const std::string& v) { return std::find(verbs.begin(), verbs.end(), v) - verbs.begin(); };
  ASSERT_LT(pos("take*"), long(verbs.size()));
  ASSERT_LT(pos("slash"), long(verbs.size()));
  EXPECT_LT(pos("walk*"), pos("take*"));
  EXPECT_LT(pos("take*"), pos("slash"));
  const TimetableEntry* take = es[size_t(pos("take*"))];
  EXPECT_TRUE(take->procedural);
  EXPECT_TRUE(take->clip.empty());
  const TimetableEntry* slash = es[size_t(pos("slash"))];
  EXPECT_NE(slash->clip.find("slash"), std::string::npos);
  EXPECT_GE(slash->start, take->end - 1e-9);
  // The blow is dealt from the motion's own reach.
  double d = std::hypot(slash->from.x - 4.0, slash->from.z - 0.0);
  EXPECT_LT(d, 1.6) << "slashes from " << d << " m away";
  EXPECT_TRUE(r.schedule.unhandled.empty());
}

TEST(NlScript, ContactSynchronisesTheReaction) {
  REQUIRE_FIXTURE();
  ScriptResult r = run(fx, "Jack walks to Neo. Jack punches Neo. Neo falls.");
  ASSERT_EQ(r.understanding.frames.size(), 3u);
  bool found = false;
  for (const auto& c : r.schedule.constraints)
    if (c.type == ConstraintType::sync && c.a == 1 && c.b == 2) {
      found = true;
      EXPECT_EQ(c.rule, "contact");
      EXPECT_GT(c.offset, 0.2);  // the punch's contact time
    }
  EXPECT_TRUE(found);
  // "fall" has no motion in the library: reported with its frame.
  ASSERT_FALSE(r.schedule.unhandled.empty());
  EXPECT_EQ(r.schedule.unhandled[0].verb, "fall");
  EXPECT_EQ(r.schedule.unhandled[0].queryFrame, 2);
}

TEST(NlScript, StylesCooperationAndSerialTiming) {
  REQUIRE_FIXTURE();
  ScriptResult r = run(fx, "Jack sadly bows to Neo. Neo waves happily. Jack calls Neo.");
  ASSERT_EQ(r.understanding.frames.size(), 3u);
  int bow = r.schedule.mainEntry[0], wave = r.schedule.mainEntry[1], call = r.schedule.mainEntry[2];
  ASSERT_GE(bow, 0);
  ASSERT_GE(wave, 0);
  ASSERT_GE(call, 0);
  EXPECT_NE(r.schedule.entries[size_t(bow)].clip.find("bow_sad"), std::string::npos);
  EXPECT_NE(r.schedule.entries[size_t(wave)].clip.find("_happy"), std::string::npos);
  EXPECT_GE(r.schedule.entries[size_t(wave)].start, r.schedule.entries[size_t(bow)].end - 1e-9);
  // Neo responds to the call though the text does not say so.
  bool responded = false;
  for (const auto& e : r.schedule.entries)
    responded = responded || (e.character == "Neo" && e.verb == "respond" && e.automatic && e.forQuery == 2);
  EXPECT_TRUE(responded);
}

TEST(NlScript, SynthesisCarriesCharactersWhereTheSceneSays) {
  REQUIRE_FIXTURE();
  ScriptResult r = run(fx, "Jack walks to the door. Trinity waves to Jack.");
  auto anim = synthesizeScript(r, *fx->library, fx->db);
  ASSERT_TRUE(anim.ok()) << anim.error().str();
  ASSERT_EQ(anim->size(), 3u);
  const Clip& jack = (*anim)[0].clip;
  auto roles = mapJointRoles(*jack.skeleton);
  ASSERT_TRUE(roles.ok());
  int root = (*roles)[SketchJoint::root];
  int walk = r.schedule.mainEntry[0];
  ASSERT_GE(walk, 0);
  const TimetableEntry& e = r.schedule.entries[size_t(walk)];
  int f = std::min(jack.frameCount - 1, int(std::lround(e.end * 30)) - 1);
  Vec3 p = jack.translation(f, root) * 0.01;
  EXPECT_NEAR(p.x, e.to.x, 0.25);
  EXPECT_NEAR(p.z, e.to.z, 0.25);
  // The door is at z = -6: Jack ends within a metre of it.
  EXPECT_NEAR(p.z, -6 + 0.5, 0.3);
  const Clip& neo = (*anim)[1].clip;  // holds still at x = 4
  EXPECT_NEAR(neo.translation(neo.frameCount - 1, root).x * 0.01, 4.0, 0.05);
}

}  // namespace
}  // namespace ms::nl
