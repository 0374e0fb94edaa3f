// Motion frames (paper 002, section IV.B-D): what each library clip can be
// used for, and the character hierarchy whose motions are inherited.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "motion/error.h"
#include "nl/scene.h"

namespace ms::nl {

// A closed interval; `set` false means no condition.
struct Range {
  bool set = false;
  double lo = 0, hi = 0;
  bool contains(double v) const { return !set || (v >= lo && v <= hi); }
};

// Instrument or target of a motion (M_{*_ref} or M_{*_params}).
struct RoleSpec {
  bool present = false;  // the motion has this role
  std::string kind;      // "character", "object" or "any"
  std::string ref;       // a specific scene object or character name; "" any
  Range size;            // metres
  Range weight;          // kilograms
};

struct Contact {
  std::string type;         // "hold", "release" or "hit"
  double time = 0;          // seconds from the clip's start
  std::string endEffector;  // canonical joint: "r_wrist", "l_ankle", ...
  double vertical = 0;      // end-effector height at contact, metres above the ground
  double horizontal = 0;    // its distance ahead of the body at the clip's start, metres
  Range verticalRange;      // heights the motion can reach (filter of V.B, step 2)
};

struct MotionFrame {
  std::string id;                  // unique: clip name, or clip name + "@" + agent
  std::string clip;                // library clip (BVH stem)
  std::string agent = "human";     // character type (M_agent_ref)
  std::vector<std::string> verbs;  // M_motion_strings, the first the motion's own name
  RoleSpec instrument, target;
  std::optional<Contact> contact;
  Posture initialPosture = Posture::standing, finalPosture = Posture::standing;
  std::vector<std::string> adverbs;           // M_adverb_strings
  std::vector<std::string> cooperative;       // verbs of the other character's reaction ("fall")
  std::string cooperativeDefault;             // the reaction made when the text gives none ("respond"), "" none
  double weights[7] = {1, 1, 1, 1, 1, 1, 1};  // w0..w6 of eq. 1
  // From the clip (over the segment used): seconds; root travel over the clip in the body's frame at
  // its start (metres forward, to its left); heading change (degrees, + = to the left).
  double duration = 0;
  double clipStart = 0;  // seconds into the clip where the motion starts (a long take holds several)
  double travelForward = 0, travelLeft = 0, turnDeg = 0;
  bool locomotion = false;   // a walk/run cycle: may be looped along a path
  bool userDefined = false;  // written by a person: kept when clips are re-described
};

struct CharacterType {
  std::string name;
  std::string base;                    // "" for a root of the hierarchy
  std::vector<std::string> overrides;  // verbs whose base motions this character does not use
};

class MotionDatabase {
 public:
  std::vector<MotionFrame> frames;
  std::vector<CharacterType> characters;

  const CharacterType* character(const std::string& name) const;
  // The type and its bases, nearest first ("child", "human").
  std::vector<std::string> lineage(const std::string& type) const;
  std::vector<std::string> typeNames() const;
  bool hasVerb(const std::string& verb) const;
  int indexOf(const std::string& id) const;
};

// JSON form of one frame (the rows of the library's nl_motion_frames table).
nlohmann::json motionFrameToJson(const MotionFrame& f);
Expected<MotionFrame> motionFrameFromJson(const nlohmann::json& j, const std::string& where);

// The hierarchy shipped: human, and man, woman, child, elder, giant, thug derived from it.
std::vector<CharacterType> defaultCharacters();

}  // namespace ms::nl
