// Motion search (paper 002, V.B, eq. 1) on hand-made motion frames.
#include <gtest/gtest.h>

#include "nl/motion_search.h"

namespace ms::nl {
namespace {

MotionFrame frame(const std::string& id, const std::string& agent, std::vector<std::string> verbs,
                  std::vector<std::string> adverbs = {}) {
  MotionFrame f;
  f.id = f.clip = id;
  f.agent = agent;
  f.verbs = std::move(verbs);
  f.adverbs = std::move(adverbs);
  f.duration = 1;
  return f;
}

MotionDatabase database() {
  MotionDatabase db;
  db.characters = {{"human", "", {}}, {"child", "human", {}}, {"robot", "human", {"walk"}}};
  db.frames.push_back(frame("walk_normal", "human", {"walk"}));
  db.frames.push_back(frame("walk_sad", "human", {"walk"}, {"sadly"}));
  db.frames.push_back(frame("walk_child", "child", {"walk"}));
  MotionFrame punch = frame("punch", "human", {"punch", "hit"});
  punch.target = {true, "any", "", {true, 0.05, 2.5}, {}};
  punch.contact = Contact{"hit", 0.5, "r_wrist", 1.4, 0.6, {true, 0.8, 2.0}};
  db.frames.push_back(punch);
  MotionFrame kick = frame("kick", "human", {"kick"});
  kick.target = {true, "any", "", {}, {}};
  kick.contact = Contact{"hit", 0.5, "r_ankle", 0.7, 0.8, {true, 0.0, 1.3}};
  db.frames.push_back(kick);
  MotionFrame slash = frame("slash", "human", {"slash", "hit"});
  slash.target = {true, "any", "", {}, {}};
  slash.instrument = {true, "object", "", {true, 0.1, 1.5}, {true, 0, 5}};
  db.frames.push_back(slash);
  return db;
}

std::string best(const MotionDatabase& db, const SearchQuery& q) {
  auto r = searchMotion(db, q, nullptr);
  return r.ranked.empty() ? "none: " + r.reason : db.frames[r.ranked[0].frame].id;
}

TEST(NlMotionSearch, InvalidInputs) {
  MotionDatabase db = database();
  SearchQuery q;
  q.verb = "walk";
  q.agentType = "alien";  // not in the hierarchy
  EXPECT_NE(best(db, q).find("not in the hierarchy"), std::string::npos);
  q.agentType = "human";
  q.verb = "fly";
  EXPECT_NE(best(db, q).find("no motion named"), std::string::npos);
  q.verb = "walk";
  q.targetKind = "object";
  q.targetName = "door";  // walk frames here take no target: excluded (step 2)
  EXPECT_NE(best(db, q).find("take no target"), std::string::npos);
}

TEST(NlMotionSearch, AdverbsAndHierarchyChoose) {
  MotionDatabase db = database();
  SearchQuery q;
  q.verb = "walk";
  q.agentType = "human";
  EXPECT_EQ(best(db, q), "walk_normal");  // A = 0 for the frame without adverbs
  q.adverbs = {"sadly"};
  EXPECT_EQ(best(db, q), "walk_sad");
  q.adverbs.clear();
  q.agentType = "child";
  EXPECT_EQ(best(db, q), "walk_child");  // H = 0 beats the base's H = 1
  auto r = searchMotion(db, q, nullptr);
  ASSERT_EQ(r.ranked.size(), 3u);  // the base's motions are candidates too
  EXPECT_DOUBLE_EQ(r.ranked[1].terms[6], 1.0);
  // An override hides the base's motion of that verb.
  q.agentType = "robot";
  EXPECT_NE(best(db, q).find("no motion"), std::string::npos);
}

TEST(NlMotionSearch, RolesRangesAndContactHeight) {
  MotionDatabase db = database();
  SearchQuery q;
  q.verb = "hit";
  q.agentType = "human";
  q.targetKind = "character";
  q.targetName = "Neo";
  EXPECT_EQ(best(db, q), "punch");  // slash wants an instrument the query does not have (R = 1)
  q.instrumentName = "bottle";
  q.instrumentSize = 0.25;
  q.instrumentWeight = 0.5;
  EXPECT_EQ(best(db, q), "slash");  // punch has no instrument: excluded
  q.instrumentSize = 3.0;           // beyond slash's size range
  EXPECT_NE(best(db, q).find("size"), std::string::npos);
  SearchQuery k;
  k.verb = "kick";
  k.agentType = "human";
  k.targetKind = "character";
  k.contactHeight = 1.6;  // a head: out of the kick's reach
  EXPECT_NE(best(db, k).find("contact height"), std::string::npos);
  k.contactHeight = 0.6;
  EXPECT_EQ(best(db, k), "kick");
  // R is 0 at the range's centre, 1 at its edge.
  SearchQuery p;
  p.verb = "punch";
  p.agentType = "human";
  p.targetKind = "object";
  p.targetSize = 1.275;
  auto r = searchMotion(db, p, nullptr);
  ASSERT_FALSE(r.ranked.empty());
  EXPECT_NEAR(r.ranked[0].terms[0], 0.0, 1e-9);
  p.targetSize = 2.5;
  r = searchMotion(db, p, nullptr);
  EXPECT_NEAR(r.ranked[0].terms[0], 1.0, 1e-9);
}

TEST(NlMotionSearch, WordNetFindsRelatedVerbs) {
  auto lex = Lexicon::open();
  if (!lex) GTEST_SKIP() << "WordNet missing (scripts/deps.sh installs wordnet-dev)";
  MotionDatabase db;
  db.characters = {{"human", "", {}}};
  db.frames.push_back(frame("walk", "human", {"walk"}));
  db.frames.push_back(frame("punch", "human", {"punch"}));
  SearchQuery q;
  q.agentType = "human";
  q.verb = "stroll";  // a kind of walk: hypernym
  auto r = searchMotion(db, q, lex->get());
  ASSERT_FALSE(r.ranked.empty()) << r.reason;
  EXPECT_EQ(db.frames[r.ranked[0].frame].id, "walk");
  EXPECT_EQ(r.ranked[0].via, "hypernym");
  q.verb = "hit";  // punch is a kind of hit: hyponym
  r = searchMotion(db, q, lex->get());
  ASSERT_FALSE(r.ranked.empty()) << r.reason;
  EXPECT_EQ(db.frames[r.ranked[0].frame].id, "punch");
  q.verb = "think";
  EXPECT_TRUE(searchMotion(db, q, lex->get()).ranked.empty());
}

}  // namespace
}  // namespace ms::nl
