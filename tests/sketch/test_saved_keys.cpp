// The Keys tab's work saved in a sketch's extras (sketch/saved_keys.h).
#include <gtest/gtest.h>

#include "sketch/saved_keys.h"

using namespace ms;

namespace {
SavedKeys twoKeys() {
  SavedKeys k;
  k.clip = "dataset-1_walk_normal_001";
  k.joints = 2;
  k.maxError = 1.5;
  k.selected = 1;
  k.frames = {0, 7};
  k.rotations = {Quat{}, Quat{0.6, 0.8, 0, 0}, Quat{0, 0, 1, 0}, Quat{}};
  k.translations = {Vec3{1, 2, 3}, Vec3{0.1, 1e-17, -4}, Vec3{}, Vec3{5, 6, 7}};
  return k;
}
}  // namespace

TEST(SavedKeys, MalformedOnesNameTheField) {
  const std::pair<const char*, const char*> cases[] = {
      {R"({"keys": 3})", "keys"},
      {R"({"keys": {"joints": 1, "max_error": 2, "selected": 0, "frames": [0], "poses": []}})", "keys.clip"},
      {R"({"keys": {"clip": "a", "joints": 1, "max_error": -2, "selected": 0, "frames": [0], "poses": []}})",
       "keys.max_error"},
      {R"({"keys": {"clip": "a", "joints": 1, "max_error": 2, "selected": 0, "frames": [3, 3], "poses": []}})",
       "keys.frames[1]"},
      {R"({"keys": {"clip": "a", "joints": 1, "max_error": 2, "selected": 5, "frames": [0], "poses": []}})",
       "keys.selected"},
      {R"({"keys": {"clip": "a", "joints": 1, "max_error": 2, "selected": 0, "frames": [0], "poses": []}})",
       "keys.poses"},
      {R"({"keys": {"clip": "a", "joints": 1, "max_error": 2, "selected": 0, "frames": [0],
           "poses": [{"rotations": [2, 0, 0, 0], "translations": [0, 0, 0]}]}})",
       "keys.poses[0].rotations"},
      {R"({"keys": {"clip": "a", "joints": 1, "max_error": 2, "selected": 0, "frames": [0],
           "poses": [{"rotations": [1, 0, 0, 0], "translations": [0, 0]}]}})",
       "keys.poses[0].translations"},
  };
  for (auto [text, field] : cases) {
    std::string extras = text;
    auto k = takeSavedKeys(extras, "a.msketch.json");
    ASSERT_TRUE(k) << text;
    ASSERT_FALSE(k->ok()) << text;
    EXPECT_EQ(k->error().field, field) << text;
    EXPECT_EQ(k->error().file, "a.msketch.json");
    EXPECT_EQ(extras, "");  // the key is taken out all the same
  }
  std::string none = R"({"other": 1})";
  EXPECT_FALSE(takeSavedKeys(none));
  EXPECT_EQ(none, R"({"other": 1})");
}

TEST(SavedKeys, RoundTripIsExactAndKeepsOtherExtras) {
  const SavedKeys k = twoKeys();
  const std::string extras = extrasWithSavedKeys(R"({"other":[1,2]})", &k);
  std::string e = extras;
  auto back = takeSavedKeys(e);
  ASSERT_TRUE(back && back->ok());
  EXPECT_EQ(e, R"({"other":[1,2]})");
  EXPECT_EQ((*back)->clip, k.clip);
  EXPECT_EQ((*back)->frames, k.frames);
  EXPECT_EQ((*back)->selected, 1);
  ASSERT_EQ((*back)->translations.size(), 4u);
  EXPECT_EQ((*back)->translations[1].y, 1e-17);  // written exactly
  EXPECT_EQ((*back)->rotations[1].x, 0.8);
  EXPECT_EQ(extrasWithSavedKeys(e, &**back), extras);
  EXPECT_EQ(extrasWithSavedKeys(extras, nullptr), R"({"other":[1,2]})");
}
