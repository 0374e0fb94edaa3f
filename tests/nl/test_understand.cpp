// Semantic analysis of script sentences: a table of varied sentences and the
// query frames a reader expects of them (tests/nl/nl_test_scene.h).
#include <gtest/gtest.h>

#include <memory>

#include "nl/understand.h"
#include "nl_test_scene.h"

namespace ms::nl {
namespace {

struct Dictionaries {
  std::shared_ptr<LinkParser> parser;
  std::shared_ptr<Lexicon> lexicon;
};

const Dictionaries& dictionaries() {
  static Dictionaries d = [] {
    Dictionaries x;
    auto p = LinkParser::open();
    auto l = Lexicon::open();
    if (p) x.parser = *p;
    if (l) x.lexicon = *l;
    return x;
  }();
  return d;
}

#define REQUIRE_DICTIONARIES()                                                                         \
  if (!dictionaries().parser || !dictionaries().lexicon)                                               \
  GTEST_SKIP() << "Link Grammar's English dictionary or WordNet is missing (scripts/deps.sh installs " \
                  "liblink-grammar-dev and wordnet-dev)"

// "agent verb [> target] [with instrument] [in part] [+adverb...]"
std::string describe(const QueryFrame& q) {
  std::string s = q.agent + " " + q.verb;
  if (!q.target.empty()) s += " > " + q.target;
  if (!q.instrument.empty()) s += " with " + q.instrument;
  if (!q.bodyPart.empty()) s += " in " + q.bodyPart;
  for (const auto& a : q.adverbs) s += " +" + a;
  return s;
}

Understanding understand(const std::string& text) {
  Scene scene = test::testScene();
  auto u = understandScript(text, scene, *dictionaries().parser, *dictionaries().lexicon);
  EXPECT_TRUE(u.ok()) << (u.ok() ? "" : u.error().str());
  return u.ok() ? *u : Understanding{};
}

struct Case {
  const char* text;
  std::vector<std::string> frames;     // describe() of each frame, in order
  std::vector<std::string> unhandled;  // verbs reported unhandled
};

const std::vector<Case>& cases() {
  static const std::vector<Case> c = {
      {"Neo waves to Jack.", {"Neo wave > Jack"}, {}},
      {"Jack takes the red bottle.", {"Jack take > red bottle"}, {}},
      {"Jack takes the red bottle. Jack hits Neo with it.",
       {"Jack take > red bottle", "Jack hit > Neo with red bottle"},
       {}},
      {"Jack takes the red bottle. Jack hits Neo.", {"Jack take > red bottle", "Jack hit > Neo with red bottle"}, {}},
      {"Jack takes the cup and the book.", {"Jack take > cup", "Jack take > book"}, {}},
      {"Neo waves and smiles.", {"Neo wave", "Neo smile"}, {}},
      {"Neo waves. Trinity hits him in the head.", {"Neo wave", "Trinity hit > Neo in head"}, {}},
      {"Jack gives Neo the red bottle.", {"Jack give > Neo with red bottle"}, {}},
      {"Jack gives the book to Trinity.", {"Jack give > Trinity with book"}, {}},
      {"Jack walks to the door.", {"Jack walk > door"}, {}},
      {"Jack walks slowly to the table.", {"Jack walk > table +slowly"}, {}},
      {"Neo runs to the window.", {"Neo run > window"}, {}},
      {"Trinity quickly kicks Neo.", {"Trinity kick > Neo +quickly"}, {}},
      {"Neo punches Jack angrily.", {"Neo punch > Jack +angrily"}, {}},
      {"Neo bows to Trinity.", {"Neo bow > Trinity"}, {}},
      {"Then Neo bows to Jack.", {"Neo bow > Jack"}, {}},
      {"Jack picks up the cup.", {"Jack pick up > cup"}, {}},
      {"Jack picks up the cup and drinks.", {"Jack pick up > cup", "Jack drink with cup"}, {}},
      {"Jack puts the cup on the table.", {"Jack put > table with cup"}, {}},
      {"Neo stands up.", {"Neo stand up"}, {}},
      {"Jack sits down.", {"Jack sit down"}, {}},
      {"Jack and Neo dance.", {"Jack dance", "Neo dance"}, {}},
      {"Neo is hit by Jack.", {"Jack hit > Neo"}, {}},
      {"Neo tries to stand up.", {"Neo stand up"}, {"try"}},
      {"Jack thinks about the door.", {}, {"think"}},
      {"Jack knows Neo.", {}, {"know"}},
      {"They are dead.", {}, {"be"}},
      {"Jack kicks the ball twice.", {"Jack kick > ball", "Jack kick > ball"}, {}},
      {"Jack waves to Neo. He does it twice.", {"Jack wave > Neo", "Jack wave > Neo", "Jack wave > Neo"}, {}},
      {"Jack slashes Neo with the sword.", {"Jack slash > Neo with sword"}, {}},
      {"Jack hits Neo. Neo falls.", {"Jack hit > Neo", "Neo fall"}, {}},
      {"Jack hits Neo. He falls down.", {"Jack hit > Neo", "Neo fall down"}, {}},
      {"Jack walks to Neo and punches him.", {"Jack walk > Neo", "Jack punch > Neo"}, {}},
      {"Trinity walks to the table and takes the knife.", {"Trinity walk > table", "Trinity take > knife"}, {}},
      {"Jack calls Neo.", {"Jack call > Neo"}, {}},
      {"Neo points at the door.", {"Neo point > door"}, {}},
      {"Trinity walks back.", {"Trinity walk +back"}, {}},
      {"Jack walks happily.", {"Jack walk +happily"}, {}},
      {"Neo sadly bows.", {"Neo bow +sadly"}, {}},
      {"Jack dances happily with Trinity.", {"Jack dance > Trinity +happily"}, {}},
      {"While Jack walks to the door, Neo waves.", {"Jack walk > door", "Neo wave"}, {}},
      {"Jack walks to the door after Neo stands up.", {"Jack walk > door", "Neo stand up"}, {}},
      {"After Neo stands up, Jack walks to the door.", {"Neo stand up", "Jack walk > door"}, {}},
      {"Neo waves to Jack. At the same time, Jack takes the red bottle.",
       {"Neo wave > Jack", "Jack take > red bottle"},
       {}},
      {"Trinity touches the window.", {"Trinity touch > window"}, {}},
      {"Jack throws the ball to Neo.", {"Jack throw > Neo with ball"}, {}},
      {"Jack wants to dance.", {}, {"want", "dance"}},
      {"Neo looks at Trinity.", {"Neo look > Trinity"}, {}},
      {"The door opens.", {}, {"open"}},
      {"Jack grabs the knife and stabs Neo.", {"Jack grab > knife", "Jack stab > Neo with knife"}, {}},
      {"Jack and Trinity look at each other.", {"Jack look > Trinity", "Trinity look > Jack"}, {}},
      {"Trinity kicks Jack in the stomach.", {"Trinity kick > Jack in stomach"}, {}},
      {"Neo pushes Jack against the door.", {"Neo push > Jack"}, {}},
      {"Neo bows to Trinity and Jack.", {"Neo bow > Trinity", "Neo bow > Jack"}, {}},
      {"Jack is walking to the door.", {"Jack walk > door"}, {}},
      {"Trinity picks the book up.", {"Trinity pick up > book"}, {}},
      {"Jack hands the cup to Neo.", {"Jack hand > Neo with cup"}, {}},
      {"Jack, Neo and Trinity bow.", {"Jack bow", "Neo bow", "Trinity bow"}, {}},
  };
  return c;
}

TEST(NlUnderstand, InvalidInputs) {
  REQUIRE_DICTIONARIES();
  // An agent not in the scene is an error naming it; empty text gives nothing.
  Scene scene = test::testScene();
  auto bad = understandScript("Morpheus waves to Jack.", scene, *dictionaries().parser, *dictionaries().lexicon);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("Morpheus"), std::string::npos) << bad.error().str();
  auto target = understandScript("Jack waves to Morpheus.", scene, *dictionaries().parser, *dictionaries().lexicon);
  ASSERT_FALSE(target.ok());
  EXPECT_NE(target.error().message.find("Morpheus"), std::string::npos) << target.error().str();
  auto guard = understandScript("The guard waves.", scene, *dictionaries().parser, *dictionaries().lexicon);
  ASSERT_FALSE(guard.ok());
  EXPECT_NE(guard.error().message.find("guard"), std::string::npos);
  auto empty = understandScript("", scene, *dictionaries().parser, *dictionaries().lexicon);
  ASSERT_TRUE(empty.ok());
  EXPECT_TRUE(empty->frames.empty());
  auto noise = understandScript("... ,,, ;;", scene, *dictionaries().parser, *dictionaries().lexicon);
  ASSERT_TRUE(noise.ok());
  EXPECT_TRUE(noise->frames.empty());
}

TEST(NlUnderstand, SentenceTable) {
  REQUIRE_DICTIONARIES();
  int good = 0;
  for (const auto& c : cases()) {
    Understanding u = understand(c.text);
    std::vector<std::string> got;
    for (const auto& q : u.frames) got.push_back(describe(q));
    std::vector<std::string> un;
    for (const auto& x : u.unhandled) un.push_back(x.verb);
    bool ok = got == c.frames && un == c.unhandled;
    good += ok;
    std::string want, have;
    for (const auto& s : c.frames) want += "[" + s + "] ";
    for (const auto& s : got) have += "[" + s + "] ";
    for (const auto& s : un) have += "{" + s + "} ";
    EXPECT_TRUE(ok) << c.text << "\n  expected " << want << "\n  got      " << have;
  }
  std::printf("sentence table: %d of %zu as expected\n", good, cases().size());
}

TEST(NlUnderstand, FramesPointAtTheVerbInTheText) {
  REQUIRE_DICTIONARIES();
  std::string text = "Neo waves to Jack. Jack picks up the cup.";
  Understanding u = understand(text);
  ASSERT_EQ(u.frames.size(), 2u);
  EXPECT_EQ(text.substr(size_t(u.frames[0].charBegin), size_t(u.frames[0].charEnd - u.frames[0].charBegin)), "waves");
  EXPECT_EQ(text.substr(size_t(u.frames[1].charBegin), size_t(u.frames[1].charEnd - u.frames[1].charBegin)),
            "picks up");
  ASSERT_EQ(u.sentences.size(), 2u);
  EXPECT_EQ(u.sentences[1].text, "Jack picks up the cup.");
}

TEST(NlUnderstand, PronounsFollowTheLastCompatibleEntity) {
  REQUIRE_DICTIONARIES();
  // "her" can only be Trinity; "it" the last object named.
  Understanding u = understand("Jack takes the knife. Neo looks at Trinity. Jack gives it to her.");
  ASSERT_EQ(u.frames.size(), 3u);
  EXPECT_EQ(describe(u.frames[2]), "Jack give > Trinity with knife");
  Understanding v = understand("Jack and Neo walk to the door. They bow.");
  ASSERT_EQ(v.frames.size(), 4u);
  EXPECT_EQ(v.frames[2].agent, "Jack");
  EXPECT_EQ(v.frames[3].agent, "Neo");
}

}  // namespace
}  // namespace ms::nl
