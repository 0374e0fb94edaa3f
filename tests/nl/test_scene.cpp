// Scene files (docs/CONTRACTS.md "Scene file"): what is accepted, and that
// every malformed one is refused naming the field.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "motion/file_io.h"
#include "nl/scene.h"
#include "nl_test_scene.h"

namespace ms::nl {
namespace {

TEST(NlScene, InvalidInputs) {
  struct Bad {
    const char* json;
    const char* field;  // expected in the error
  };
  const Bad bad[] = {
      {"", ""},
      {"[1, 2]", ""},
      {R"({"format": "x", "version": 1})", "format"},
      {R"({"format": "motionsketch.scene", "version": 2, "characters": []})", "version"},
      {R"({"format": "motionsketch.scene", "version": 1, "characters": []})", "characters"},
      {R"({"format": "motionsketch.scene", "version": 1, "characters": {}})", "characters"},
      {R"({"format": "motionsketch.scene", "version": 1, "characters": [{"type": "human"}]})", "characters[0].name"},
      {R"({"format": "motionsketch.scene", "version": 1, "characters": [{"name": ""}]})", "characters[0].name"},
      {R"({"format": "motionsketch.scene", "version": 1, "characters": [{"name": "A", "position": [0, 0]}]})",
       "characters[0].position"},
      {R"({"format": "motionsketch.scene", "version": 1, "characters": [{"name": "A", "position": [0, "x", 0]}]})",
       "characters[0].position[1]"},
      {R"({"format": "motionsketch.scene", "version": 1, "characters": [{"name": "A", "facing_deg": "n"}]})",
       "characters[0].facing_deg"},
      {R"({"format": "motionsketch.scene", "version": 1, "characters": [{"name": "A", "posture": "flying"}]})",
       "characters[0].posture"},
      {R"({"format": "motionsketch.scene", "version": 1, "characters": [{"name": "A"}, {"name": "a"}]})",
       "characters[1].name"},
      {R"({"format": "motionsketch.scene", "version": 1, "characters": [{"name": "A", "holding": "cup"}]})",
       "characters[0].holding"},
      {R"({"format": "motionsketch.scene", "version": 1, "characters": [{"name": "A"}], "objects": [{"name": "cup"}]})",
       "objects[0].position"},
      {R"({"format": "motionsketch.scene", "version": 1, "characters": [{"name": "A"}],
           "objects": [{"name": "cup", "position": [0, 0, 0], "size": -1}]})",
       "objects[0].size"},
      {R"({"format": "motionsketch.scene", "version": 1, "characters": [{"name": "A"}],
           "objects": [{"name": "cup", "position": [0, 0, 1e9]}]})",
       "objects[0].position"},
      {R"({"format": "motionsketch.scene", "version": 1, "characters": [{"name": "A"}], "objects": [{"name": "A", "position": [0,0,0]}]})",
       "objects[0].name"},
  };
  for (const auto& b : bad) {
    auto s = parseScene(b.json, "bad.scene.json");
    ASSERT_FALSE(s.ok()) << b.json;
    EXPECT_EQ(s.error().file, "bad.scene.json");
    EXPECT_NE(s.error().str().find(b.field), std::string::npos) << b.json << " -> " << s.error().str();
  }
  // A syntax error names its line.
  auto s = parseScene("{\n \"format\": \"motionsketch.scene\",\n \"version\": 1,\n oops\n}", "f.json");
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().line, 4) << s.error().str();
}

// A number too large for any type threw nlohmann's out_of_range past the
// parse_error handler (found by fuzz_scene); deep nesting is refused before parsing.
TEST(NlScene, HugeNumbersAndDeepNestingAreErrorsNamingTheFile) {
  auto huge = parseScene(R"({"format": "motionsketch.scene", "version": 1, "characters": [{"name": 5e670491}]})",
                         "huge.scene.json");
  ASSERT_FALSE(huge.ok());
  EXPECT_EQ(huge.error().file, "huge.scene.json");
  EXPECT_NE(huge.error().message.find("not JSON"), std::string::npos) << huge.error().str();
  auto deep = parseScene(std::string(100000, '[') + std::string(100000, ']'), "deep.scene.json");
  ASSERT_FALSE(deep.ok());
  EXPECT_EQ(deep.error().file, "deep.scene.json");
  EXPECT_NE(deep.error().message.find("deeper"), std::string::npos) << deep.error().str();
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(MS_FUZZ_REGRESSIONS)) {
    const std::string name = e.path().filename().string();
    if (name.size() < 11 || name.substr(name.size() - 11) != ".scene.json") continue;
    auto text = ms::readWholeFile(e.path().string());
    ASSERT_TRUE(text.ok()) << name;
    auto s = parseScene(*text, name);
    ASSERT_FALSE(s.ok()) << name;
    EXPECT_EQ(s.error().file, name);
    ++n;
  }
  EXPECT_GE(n, 1) << "the fuzz regressions of fuzz_scene";
}

TEST(NlScene, ReadsCharactersAndObjects) {
  Scene s = test::testScene();
  ASSERT_EQ(s.characters.size(), 3u);
  EXPECT_EQ(s.characters[1].name, "Neo");
  EXPECT_DOUBLE_EQ(s.characters[1].position.x, 4);
  EXPECT_DOUBLE_EQ(s.characters[1].facingDeg, -90);
  EXPECT_EQ(s.characters[2].type, "woman");
  EXPECT_EQ(s.characters[2].gender, "female");
  ASSERT_NE(s.object("Red Bottle"), nullptr);
  EXPECT_DOUBLE_EQ(s.object("red bottle")->weight, 0.5);
  EXPECT_EQ(s.character("trinity"), &s.characters[2]);
  EXPECT_EQ(s.object("spoon"), nullptr);
}

TEST(NlScene, UnknownCharacterTypesAreNamed) {
  Scene s = test::testScene();
  s.characters[1].type = "robot";
  auto err = checkCharacterTypes(s, {"human", "woman"}, "x.scene.json");
  ASSERT_TRUE(err.has_value());
  EXPECT_NE(err->str().find("Neo"), std::string::npos);
  EXPECT_NE(err->str().find("robot"), std::string::npos);
  EXPECT_NE(err->str().find("characters[1].type"), std::string::npos);
  s.characters[1].type = "human";
  EXPECT_FALSE(checkCharacterTypes(s, {"human", "woman"}, "x").has_value());
}

}  // namespace
}  // namespace ms::nl
