// A scene shared by the nl tests: three characters and a few objects.
#pragma once

#include <string>

#include "nl/scene.h"

namespace ms::nl::test {

inline const char* kTestSceneJson = R"({
  "format": "motionsketch.scene", "version": 1,
  "characters": [
    {"name": "Jack", "type": "human", "position": [0, 0, 0], "facing_deg": 0, "gender": "male"},
    {"name": "Neo", "type": "human", "position": [4, 0, 0], "facing_deg": -90, "gender": "male"},
    {"name": "Trinity", "type": "woman", "position": [0, 0, 5], "facing_deg": 180, "gender": "female"}
  ],
  "objects": [
    {"name": "red bottle", "position": [1.5, 0.9, 0.3], "size": 0.25, "weight": 0.5},
    {"name": "cup", "position": [-1, 0.8, 1], "size": 0.1, "weight": 0.2},
    {"name": "book", "position": [-1.2, 0.8, 1.1], "size": 0.25, "weight": 0.6},
    {"name": "door", "position": [0, 1.0, -6], "size": 2.0, "weight": 30},
    {"name": "table", "position": [-1, 0.75, 1], "size": 1.2, "weight": 20},
    {"name": "knife", "position": [2, 0.9, 2], "size": 0.25, "weight": 0.2},
    {"name": "ball", "position": [1, 0.1, 3], "size": 0.22, "weight": 0.4},
    {"name": "window", "position": [6, 1.2, 6], "size": 1.5, "weight": 20},
    {"name": "sword", "position": [-3, 0.9, -2], "size": 1.0, "weight": 1.5}
  ]
})";

inline Scene testScene() { return *parseScene(kTestSceneJson, "test.scene.json"); }

}  // namespace ms::nl::test
