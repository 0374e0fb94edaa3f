#include "nl/scene.h"

#include "motion/text_limits.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <nlohmann/json.hpp>
#include <set>

#include "motion/file_io.h"

namespace ms::nl {

namespace {
using nlohmann::json;

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

int lineOfByte(const std::string& text, size_t byte) {
  byte = std::min(byte, text.size());
  return 1 + int(std::count(text.begin(), text.begin() + std::ptrdiff_t(byte), '\n'));
}

struct Reader {
  const std::string& file;
  std::optional<Error> error;
  bool fail(const std::string& field, const std::string& message) {
    if (!error) error = Error{file, 0, field, message};
    return false;
  }
  bool number(const json& o, const char* key, const std::string& where, double& out, bool required, double lo,
              double hi) {
    auto it = o.find(key);
    if (it == o.end()) return required ? fail(where + "." + key, "missing") : true;
    if (!it->is_number()) return fail(where + "." + key, "expected a number");
    double v = it->get<double>();
    if (!std::isfinite(v) || v < lo || v > hi)
      return fail(where + "." + key, "out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    out = v;
    return true;
  }
  bool text(const json& o, const char* key, const std::string& where, std::string& out, bool required) {
    auto it = o.find(key);
    if (it == o.end() || it->is_null()) return required ? fail(where + "." + key, "missing") : true;
    if (!it->is_string()) return fail(where + "." + key, "expected a string");
    out = it->get<std::string>();
    if (required && out.find_first_not_of(" \t") == std::string::npos) return fail(where + "." + key, "empty");
    return true;
  }
  bool position(const json& o, const std::string& where, Vec3& out, bool required) {
    auto it = o.find("position");
    if (it == o.end()) return required ? fail(where + ".position", "missing") : true;
    if (!it->is_array() || it->size() != 3) return fail(where + ".position", "expected [x, y, z] in metres");
    for (int i = 0; i < 3; ++i) {
      if (!(*it)[i].is_number()) return fail(where + ".position[" + std::to_string(i) + "]", "expected a number");
      double v = (*it)[i].get<double>();
      if (!std::isfinite(v) || std::fabs(v) > 1e4) return fail(where + ".position", "out of range (|v| <= 10 km)");
      out[i] = v;
    }
    return true;
  }
};
}  // namespace

const char* postureName(Posture p) {
  switch (p) {
    case Posture::standing:
      return "standing";
    case Posture::sitting:
      return "sitting";
    case Posture::lying:
      return "lying";
  }
  return "standing";
}

std::optional<Posture> postureFromName(const std::string& s) {
  std::string l = lower(s);
  if (l == "standing") return Posture::standing;
  if (l == "sitting") return Posture::sitting;
  if (l == "lying" || l == "laying" || l == "lying down") return Posture::lying;
  return std::nullopt;
}

const SceneCharacter* Scene::character(const std::string& name) const {
  for (const auto& c : characters)
    if (lower(c.name) == lower(name)) return &c;
  return nullptr;
}

const SceneObject* Scene::object(const std::string& name) const {
  for (const auto& o : objects)
    if (lower(o.name) == lower(name)) return &o;
  return nullptr;
}

Expected<Scene> parseScene(const std::string& text, const std::string& fileName) {
  if (auto deep = checkJsonDepth(text, fileName)) return *deep;
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::parse_error& e) {
    return Error{fileName, lineOfByte(text, e.byte ? e.byte - 1 : 0), "", std::string("not JSON: ") + e.what()};
  } catch (const json::exception& e) {  // out_of_range: a number too large for any type ("1e670491")
    return Error{fileName, 0, "", std::string("not JSON: ") + e.what()};
  }
  Reader r{fileName, std::nullopt};
  auto bad = [&]() -> Expected<Scene> { return *r.error; };
  if (!doc.is_object()) return Error{fileName, 1, "", "expected a JSON object"};
  if (doc.value("format", std::string()) != "motionsketch.scene")
    return Error{fileName, 0, "format", "expected \"motionsketch.scene\""};
  if (!doc.contains("version") || !doc["version"].is_number_integer() || doc["version"].get<int>() != 1)
    return Error{fileName, 0, "version", "expected 1"};
  Scene scene;
  std::set<std::string> names;
  if (doc.contains("characters")) {
    const json& cs = doc["characters"];
    if (!cs.is_array()) return Error{fileName, 0, "characters", "expected an array"};
    for (size_t i = 0; i < cs.size(); ++i) {
      std::string where = "characters[" + std::to_string(i) + "]";
      if (!cs[i].is_object()) return Error{fileName, 0, where, "expected an object"};
      SceneCharacter c;
      std::string posture;
      if (!r.text(cs[i], "name", where, c.name, true) || !r.text(cs[i], "type", where, c.type, false) ||
          !r.position(cs[i], where, c.position, false) ||
          !r.number(cs[i], "facing_deg", where, c.facingDeg, false, -3600, 3600) ||
          !r.text(cs[i], "posture", where, posture, false) || !r.text(cs[i], "gender", where, c.gender, false) ||
          !r.text(cs[i], "holding", where, c.holding, false))
        return bad();
      if (c.type.empty()) return Error{fileName, 0, where + ".type", "empty"};
      c.type = lower(c.type);
      if (!posture.empty()) {
        auto p = postureFromName(posture);
        if (!p)
          return Error{fileName, 0, where + ".posture", "expected standing, sitting or lying, got \"" + posture + "\""};
        c.posture = *p;
      }
      c.gender = lower(c.gender);
      if (!c.gender.empty() && c.gender != "male" && c.gender != "female")
        return Error{fileName, 0, where + ".gender", "expected male or female"};
      if (!names.insert(lower(c.name)).second)
        return Error{fileName, 0, where + ".name", "\"" + c.name + "\" named twice"};
      scene.characters.push_back(std::move(c));
    }
  }
  if (doc.contains("objects")) {
    const json& os = doc["objects"];
    if (!os.is_array()) return Error{fileName, 0, "objects", "expected an array"};
    for (size_t i = 0; i < os.size(); ++i) {
      std::string where = "objects[" + std::to_string(i) + "]";
      if (!os[i].is_object()) return Error{fileName, 0, where, "expected an object"};
      SceneObject o;
      if (!r.text(os[i], "name", where, o.name, true) || !r.position(os[i], where, o.position, true) ||
          !r.number(os[i], "size", where, o.size, false, 1e-4, 1e3) ||
          !r.number(os[i], "weight", where, o.weight, false, 0, 1e5))
        return bad();
      if (!names.insert(lower(o.name)).second)
        return Error{fileName, 0, where + ".name", "\"" + o.name + "\" named twice"};
      scene.objects.push_back(std::move(o));
    }
  }
  if (scene.characters.empty()) return Error{fileName, 0, "characters", "no characters"};
  for (size_t i = 0; i < scene.characters.size(); ++i) {
    const auto& h = scene.characters[i].holding;
    if (!h.empty() && !scene.object(h))
      return Error{fileName, 0, "characters[" + std::to_string(i) + "].holding", "no object \"" + h + "\""};
  }
  return scene;
}

Expected<Scene> readSceneFile(const std::string& path) {
  auto text = readWholeFile(path);
  if (!text) return text.error();
  return parseScene(*text, path);
}

std::optional<Error> checkCharacterTypes(const Scene& scene, const std::vector<std::string>& knownTypes,
                                         const std::string& fileName) {
  for (size_t i = 0; i < scene.characters.size(); ++i) {
    const auto& c = scene.characters[i];
    if (std::find(knownTypes.begin(), knownTypes.end(), lower(c.type)) == knownTypes.end()) {
      std::string list;
      for (const auto& t : knownTypes) list += (list.empty() ? "" : ", ") + t;
      return Error{fileName, 0, "characters[" + std::to_string(i) + "].type",
                   "character \"" + c.name + "\" has unknown type \"" + c.type + "\" (known: " + list + ")"};
    }
  }
  return std::nullopt;
}

}  // namespace ms::nl
