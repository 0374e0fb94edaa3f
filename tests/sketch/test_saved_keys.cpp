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
  // Version 1's fields and then the optional ones (sources, tangents, planted flags).
  const std::string base = R"({"keys": {"clip": "a", "joints": 1, "max_error": 2, "selected": 0, "frames": [0, 1], )";
  const std::string pose = R"({"rotations": [1, 0, 0, 0], "translations": [0, 0, 0])";
  const std::string tangents =
      R"(, "rotation_out": [0, 0, 0], "rotation_in": [0, 0, 0], "translation_out": [0, 0, 0], "translation_in": [0, 0, 0])";
  const std::string two = R"("poses": [)" + pose + "}, " + pose + "}]";
  const std::string extra[][2] = {
      {two + R"(, "tangents": "linear"}})", "keys.tangents"},
      {two + R"(, "name": 4}})", "keys.name"},
      {two + R"(, "range": [5]}})", "keys.range"},
      {two + R"(, "range": [5, 3]}})", "keys.range"},
      {two + R"(, "range": [5, 5]}})", "keys.range"},  // two keys do not fit in one frame
      {two + R"(, "mirrored": 1}})", "keys.mirrored"},
      {two + R"(, "source": {"frames": []}}})", "keys.source.frame_time"},
      {two + R"(, "source": {"frame_time": 0, "frames": []}}})", "keys.source.frame_time"},
      {two + R"(, "source": {"frame_time": 0.03, "frames": [1]}}})", "keys.source.frames"},
      {two + R"(, "source": {"frame_time": 0.03, "frames": [)" + pose + "}, " + pose +
           R"(, "rotations": [0, 0, 0, 0]}]}}})",
       "keys.source.frames[1].rotations"},
      {two + R"(, "mirrored": true, "source": {"frame_time": 0.03, "frames": []}}})", "keys.source"},
      {R"("poses": [)" + pose + R"(, "planted": [0, 2]}, )" + pose + "}]}}", "keys.poses[0].planted"},
      {R"("poses": [)" + pose + R"(, "planted": [0, 1]}, )" + pose + "}]}}", "keys.poses[1].planted"},
      {R"("poses": [)" + pose + tangents + "}, " + pose + "}]}}", "keys.poses[1].rotation_out"},
      {R"("poses": [)" + pose + R"(, "rotation_out": [0, 0, 0]}, )" + pose + "}]}}", "keys.poses[0].rotation_in"},
      {R"("poses": [)" + pose + tangents + "}, " + pose +
           R"(, "rotation_out": [0, 0, 0], "rotation_in": [0, 0, 0], "translation_out": [0, 0], "translation_in": [0, 0, 0]}]}})",
       "keys.poses[1].translation_out"},
  };
  for (const auto& [tail, field] : extra) {
    std::string extras = base + tail;
    auto k = takeSavedKeys(extras, "b.msketch.json");
    ASSERT_TRUE(k) << extras;
    ASSERT_FALSE(k->ok()) << extras;
    EXPECT_EQ(k->error().field, field) << extras;
  }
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

TEST(SavedKeys, SourcesTangentsAndPlantedFlagsRoundTripExactly) {
  // Version 1 (a whole clip) reads with none of them.
  std::string v1 = extrasWithSavedKeys("", &static_cast<const SavedKeys&>(twoKeys()));
  auto plain = takeSavedKeys(v1);
  ASSERT_TRUE(plain && plain->ok());
  EXPECT_FALSE((*plain)->hasTangents());
  EXPECT_FALSE((*plain)->carriesSource());
  EXPECT_EQ((*plain)->rangeFirst, -1);
  EXPECT_TRUE((*plain)->tangents.empty());
  // A mirrored range, the tangents and planted flags of every key.
  SavedKeys k = twoKeys();
  k.name = "walk_f20-150_mirrored";
  k.tangents = "fitted";
  k.planted = {1, 0, 0, 1};
  k.rotationOut = {Vec3{0.1, 0.2, 0.3}, Vec3{}, Vec3{1e-17, 0, 0}, Vec3{0, 0, -0.5}};
  k.rotationIn = {Vec3{}, Vec3{0.01, 0, 0}, Vec3{}, Vec3{0, 2, 0}};
  k.translationOut = {Vec3{1, 1, 1}, Vec3{}, Vec3{}, Vec3{0, 0, 3}};
  k.translationIn = {Vec3{}, Vec3{}, Vec3{-1, 0, 0}, Vec3{}};
  k.rangeFirst = 20;
  k.rangeLast = 150;
  k.mirrored = true;
  std::string e = extrasWithSavedKeys("", &k);
  auto back = takeSavedKeys(e);
  ASSERT_TRUE(back && back->ok()) << (back ? back->error().str() : "");
  EXPECT_EQ((*back)->name, k.name);
  EXPECT_EQ((*back)->tangents, "fitted");
  EXPECT_EQ((*back)->planted, k.planted);
  EXPECT_EQ((*back)->rotationOut[2].x, 1e-17);
  EXPECT_EQ((*back)->rotationIn[3].y, 2.0);
  EXPECT_EQ((*back)->translationOut[3].z, 3.0);
  EXPECT_EQ((*back)->translationIn[2].x, -1.0);
  EXPECT_EQ((*back)->rangeFirst, 20);
  EXPECT_EQ((*back)->rangeLast, 150);
  EXPECT_TRUE((*back)->mirrored);
  EXPECT_EQ(extrasWithSavedKeys("", &**back), extrasWithSavedKeys("", &k));
  // A motion carried with the keys (no range then).
  k.rangeFirst = k.rangeLast = -1;
  k.mirrored = false;
  k.sourceFrameTime = 1.0 / 30;
  for (int f = 0; f < 9; ++f)
    for (int j = 0; j < 2; ++j) {
      k.sourceRotations.push_back(normalized(Quat{1, 0.01 * f, 0, 0.02 * j}));
      k.sourceTranslations.push_back(Vec3{double(f), 1.0 / 3, double(j)});
    }
  e = extrasWithSavedKeys("", &k);
  back = takeSavedKeys(e);
  ASSERT_TRUE(back && back->ok()) << (back ? back->error().str() : "");
  EXPECT_TRUE((*back)->carriesSource());
  EXPECT_EQ((*back)->sourceFrames(), 9);
  EXPECT_EQ((*back)->sourceFrameTime, 1.0 / 30);
  EXPECT_EQ((*back)->sourceTranslations[5].y, 1.0 / 3);
  EXPECT_EQ((*back)->sourceRotations[17].z, k.sourceRotations[17].z);
  // Key frames beyond the carried motion are refused.
  k.frames = {0, 9};
  e = extrasWithSavedKeys("", &k);
  back = takeSavedKeys(e);
  ASSERT_TRUE(back && !back->ok());
  EXPECT_EQ(back->error().field, "keys.frames");
}
