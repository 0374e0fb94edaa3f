// Script text to sentences and tokens, and scene entities found in them.
#pragma once

#include <string>
#include <vector>

#include "nl/scene.h"

namespace ms::nl {

struct Token {
  std::string text;   // as written ("Jack's" keeps its 's)
  std::string lower;  // lower case, possessive 's removed
  int charBegin = 0, charEnd = 0;
  bool punctuation = false;  // , ; :
  int entity = -1;           // index into EntityList when part of an entity's name
  bool entityHead = false;   // the last word of the entity's name (the noun the parser links)
};

struct Sentence {
  std::string text;
  int charBegin = 0, charEnd = 0;
  std::vector<Token> tokens;
};

struct Entity {
  std::string name;
  bool character = false;
  std::string gender;  // characters: "male", "female" or ""
};

// Splits at . ! ? and line breaks; tokens are words (letters, digits, ' -)
// and , ; : marks.
std::vector<Sentence> splitSentences(const std::string& text);

// The scene's characters (first) and objects, as entities.
std::vector<Entity> sceneEntities(const Scene& scene);

// Marks each token that belongs to an entity's name (longest names first,
// case-insensitive); an object named by its last word alone ("the bottle"
// for "red bottle") matches when one object has that last word.
void markEntities(Sentence& s, const std::vector<Entity>& entities);

}  // namespace ms::nl
