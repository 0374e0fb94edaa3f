// The scene a script plays in (docs/CONTRACTS.md, "Scene file"): characters
// and objects with positions. Metres, Y up; facing_deg is the heading about
// +Y, 0 = facing +Z, 90 = facing +X.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "motion/error.h"
#include "motion/math.h"

namespace ms::nl {

enum class Posture { standing, sitting, lying };
const char* postureName(Posture p);
std::optional<Posture> postureFromName(const std::string& s);

struct SceneCharacter {
  std::string name;            // as written in scripts ("Jack"), unique in the scene
  std::string type = "human";  // a character of the motion-frame database's hierarchy
  Vec3 position{0, 0, 0};      // metres
  double facingDeg = 0;        // degrees about +Y, 0 = +Z
  Posture posture = Posture::standing;
  std::string gender;   // optional: "male", "female" or "" (pronoun resolution)
  std::string holding;  // optional: name of an object held at the start
};

struct SceneObject {
  std::string name;        // "red bottle"; matched in the text word by word
  Vec3 position{0, 0, 0};  // metres
  double size = 0.3;       // metres (largest extent), > 0
  double weight = 1.0;     // kilograms, >= 0
};

struct Scene {
  std::vector<SceneCharacter> characters;
  std::vector<SceneObject> objects;
  bool implicit = false;  // made up from the text (no scene file): positions unknown

  const SceneCharacter* character(const std::string& name) const;  // case-insensitive
  const SceneObject* object(const std::string& name) const;
};

// Parses a scene document; errors name the file, line (where known) and field
// ("characters[1].position").
Expected<Scene> parseScene(const std::string& text, const std::string& fileName);
Expected<Scene> readSceneFile(const std::string& path);
// Checks that every character's type is known (names the character and type).
std::optional<Error> checkCharacterTypes(const Scene& scene, const std::vector<std::string>& knownTypes,
                                         const std::string& fileName);

}  // namespace ms::nl
