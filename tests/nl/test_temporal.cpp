// Temporal constraints (paper 002, VI.A rules 1-3) from sentences.
#include <gtest/gtest.h>

#include "nl/temporal.h"
#include "nl/understand.h"
#include "nl_test_scene.h"

namespace ms::nl {
namespace {

std::vector<std::string> constraintsOf(const std::string& text) {
  static auto parser = LinkParser::open();
  static auto lexicon = Lexicon::open();
  if (!parser || !lexicon) return {"no dictionaries"};
  Scene scene = test::testScene();
  auto u = understandScript(text, scene, **parser, **lexicon);
  if (!u) return {u.error().str()};
  std::vector<std::string> out;
  for (const auto& c : u->constraints)
    out.push_back(c.type == ConstraintType::serial ? std::to_string(c.a) + "<" + std::to_string(c.b)
                                                   : std::to_string(c.a) + "=" + std::to_string(c.b));
  return out;
}

TEST(NlTemporal, InvalidInputs) {
  // No steps, one step: no constraints; a step without frames is not looked at.
  EXPECT_TRUE(temporalConstraints({}).empty());
  StepInfo one;
  one.frames = {0};
  one.agentOf = {0};
  EXPECT_TRUE(temporalConstraints({one}).empty());
}

TEST(NlTemporal, SerialInTextOrder) {  // rule 1
  using V = std::vector<std::string>;
  EXPECT_EQ(constraintsOf("Jack walks to the door. Neo stands up."), (V{"0<1"}));
  EXPECT_EQ(constraintsOf("Jack waves. Neo bows. Trinity dances."), (V{"0<1", "1<2"}));
  EXPECT_EQ(constraintsOf("Neo waves and smiles."), (V{"0<1"}));
}

TEST(NlTemporal, AfterAndBeforeReverse) {  // rule 2
  using V = std::vector<std::string>;
  EXPECT_EQ(constraintsOf("Jack walks to the door after Neo stands up."), (V{"1<0"}));
  EXPECT_EQ(constraintsOf("After Neo stands up, Jack walks to the door."), (V{"0<1"}));
  EXPECT_EQ(constraintsOf("Jack waves before Neo bows."), (V{"0<1"}));
  EXPECT_EQ(constraintsOf("Before Neo bows, Jack waves."), (V{"1<0"}));
  // The next sentence follows the one that happens last.
  EXPECT_EQ(constraintsOf("Jack walks to the door after Neo stands up. Trinity bows."), (V{"1<0", "0<2"}));
}

TEST(NlTemporal, SynchronisingWords) {  // rule 3
  using V = std::vector<std::string>;
  EXPECT_EQ(constraintsOf("Jack walks to the door. At the same time, Neo stands up."), (V{"0=1"}));
  EXPECT_EQ(constraintsOf("Trinity dances while Neo waves."), (V{"0=1"}));
  EXPECT_EQ(constraintsOf("While Jack walks to the door, Neo waves."), (V{"0=1"}));
  EXPECT_EQ(constraintsOf("Jack and Neo dance."), (V{"0=1"}));
  // The paper's example (Fig. 3): the blow follows both synchronised motions.
  EXPECT_EQ(constraintsOf("Neo waves to Jack. At the same time, Jack takes the red bottle. Jack hits Neo with it."),
            (V{"0=1", "0<2", "1<2"}));
}

}  // namespace
}  // namespace ms::nl
