#include "nl/words.h"

#include <set>
#include <string_view>
#include <unordered_map>

namespace ms::nl::words {

namespace {
using Set = std::set<std::string, std::less<>>;
bool in(const Set& s, const std::string& w) { return s.count(w) > 0; }
}  // namespace

bool isDeterminer(const std::string& w) {
  static const Set s{"the", "a",    "an",  "this", "that", "these", "those",   "his", "her", "their", "its",
                     "my",  "your", "our", "some", "each", "every", "another", "one", "two", "both",  "all"};
  return in(s, w);
}
bool isPreposition(const std::string& w) {
  static const Set s{"to",     "toward",  "towards", "at",      "into",    "onto",  "on",     "upon",   "in",
                     "inside", "with",    "from",    "off",     "over",    "under", "behind", "beside", "near",
                     "past",   "through", "across",  "around",  "against", "by",    "of",     "for",    "about",
                     "along",  "beneath", "between", "without", "out",     "up",    "down",   "next",   "beyond"};
  return in(s, w);
}
bool isParticle(const std::string& w) {
  static const Set s{"up", "down", "away", "back", "around", "round", "over", "off", "out", "on", "in", "forward"};
  return in(s, w);
}
bool isPronoun(const std::string& w) {
  static const Set s{"he",      "she",    "it",         "they", "him",  "her",      "them",     "himself",
                     "herself", "itself", "themselves", "this", "that", "everyone", "everybody"};
  return in(s, w);
}
bool isSubjectPronoun(const std::string& w) {
  static const Set s{"he", "she", "it", "they", "everyone", "everybody"};
  return in(s, w);
}
bool isPossessive(const std::string& w) {
  static const Set s{"his", "her", "its", "their"};
  return in(s, w);
}
bool isBeForm(const std::string& w) {
  static const Set s{"be", "is", "are", "was", "were", "been", "being", "am"};
  return in(s, w);
}
bool isDoForm(const std::string& w) {
  static const Set s{"do", "does", "did", "done", "doing"};
  return in(s, w);
}
bool isHaveForm(const std::string& w) {
  static const Set s{"have", "has", "had", "having"};
  return in(s, w);
}
bool isModal(const std::string& w) {
  static const Set s{"can", "could", "will", "would", "shall", "should", "may", "might", "must", "cannot"};
  return in(s, w);
}
bool isSubordinator(const std::string& w) {
  static const Set s{"after", "before", "while", "as", "when", "whenever", "once", "until", "till", "whilst"};
  return in(s, w);
}
bool isBodyPart(const std::string& w) {
  static const Set s{"head",     "face",  "chest", "stomach", "belly",    "back",   "arm",    "arms", "leg",   "legs",
                     "shoulder", "knee",  "foot",  "feet",    "hand",     "hands",  "neck",   "nose", "jaw",   "shin",
                     "groin",    "side",  "ribs",  "gut",     "cheek",    "chin",   "ear",    "eye",  "mouth", "hip",
                     "thigh",    "elbow", "wrist", "ankle",   "forehead", "temple", "throat", "body"};
  return in(s, w);
}
bool isTemporalAdverb(const std::string& w) {
  static const Set s{
      "then",      "again",          "now",  "soon",  "later",  "finally",     "first",      "next",   "afterwards",
      "afterward", "meanwhile",      "also", "too",   "just",   "still",       "already",    "once",   "twice",
      "together",  "simultaneously", "not",  "never", "very",   "immediately", "eventually", "here",   "there",
      "instead",   "only",           "even", "ever",  "always", "thrice",      "so",         "really", "almost"};
  return in(s, w);
}
bool isDirection(const std::string& w) {
  static const Set s{"back",  "backward", "backwards", "forward", "forwards", "left",
                     "right", "away",     "sideways",  "around",  "aside"};
  return in(s, w);
}
const char* nonActionReason(const std::string& lemma) {
  static const std::unordered_map<std::string, const char*> m = {{"be", "a state, not an action"},
                                                                 {"have", "a state (possession), not an action"},
                                                                 {"exist", "a state, not an action"},
                                                                 {"seem", "a state, not an action"},
                                                                 {"remain", "a state, not an action"},
                                                                 {"belong", "a state, not an action"},
                                                                 {"contain", "a state, not an action"},
                                                                 {"own", "a state, not an action"},
                                                                 {"possess", "a state, not an action"},
                                                                 {"consist", "a state, not an action"},
                                                                 {"weigh", "a state, not an action"},
                                                                 {"resemble", "a state, not an action"},
                                                                 {"lack", "a state, not an action"},
                                                                 {"deserve", "a state, not an action"},
                                                                 {"matter", "a state, not an action"},
                                                                 {"become", "a change of state, not a motion"},
                                                                 {"think", "a mental act, not a motion"},
                                                                 {"believe", "a mental act, not a motion"},
                                                                 {"know", "a mental state, not a motion"},
                                                                 {"understand", "a mental act, not a motion"},
                                                                 {"remember", "a mental act, not a motion"},
                                                                 {"forget", "a mental act, not a motion"},
                                                                 {"realize", "a mental act, not a motion"},
                                                                 {"realise", "a mental act, not a motion"},
                                                                 {"wonder", "a mental act, not a motion"},
                                                                 {"want", "a wish, not a motion"},
                                                                 {"wish", "a wish, not a motion"},
                                                                 {"hope", "a wish, not a motion"},
                                                                 {"like", "a feeling, not a motion"},
                                                                 {"love", "a feeling, not a motion"},
                                                                 {"hate", "a feeling, not a motion"},
                                                                 {"prefer", "a feeling, not a motion"},
                                                                 {"need", "a state, not an action"},
                                                                 {"mean", "a mental act, not a motion"},
                                                                 {"doubt", "a mental act, not a motion"},
                                                                 {"suppose", "a mental act, not a motion"},
                                                                 {"imagine", "a mental act, not a motion"},
                                                                 {"decide", "a mental act, not a motion"},
                                                                 {"consider", "a mental act, not a motion"},
                                                                 {"recognize", "a mental act, not a motion"},
                                                                 {"recognise", "a mental act, not a motion"},
                                                                 {"dream", "a mental act, not a motion"},
                                                                 {"fear", "a feeling, not a motion"},
                                                                 {"expect", "a mental act, not a motion"},
                                                                 {"plan", "a mental act, not a motion"},
                                                                 {"notice", "a perception, not a motion"},
                                                                 {"see", "a perception, not a motion"},
                                                                 {"hear", "a perception, not a motion"},
                                                                 {"feel", "a perception, not a motion"},
                                                                 {"smell", "a perception, not a motion"},
                                                                 {"sense", "a perception, not a motion"},
                                                                 {"guess", "a mental act, not a motion"},
                                                                 {"agree", "a mental act, not a motion"},
                                                                 {"care", "a feeling, not a motion"},
                                                                 {"mind", "a feeling, not a motion"},
                                                                 {"intend", "a mental act, not a motion"},
                                                                 {"suspect", "a mental act, not a motion"},
                                                                 {"trust", "a feeling, not a motion"},
                                                                 {"worry", "a feeling, not a motion"},
                                                                 {"learn", "a mental act, not a motion"},
                                                                 {"recall", "a mental act, not a motion"},
                                                                 {"miss", "an outcome, not a motion"},
                                                                 {"ignore", "a mental act, not a motion"},
                                                                 {"enjoy", "a feeling, not a motion"},
                                                                 {"succeed", "an outcome, not a motion"},
                                                                 {"happen", "an event, not a motion"},
                                                                 {"try", "frames another action"},
                                                                 {"start", "frames another action"},
                                                                 {"begin", "frames another action"},
                                                                 {"continue", "frames another action"},
                                                                 {"keep", "frames another action"},
                                                                 {"attempt", "frames another action"},
                                                                 {"manage", "frames another action"},
                                                                 {"fail", "an outcome, not a motion"},
                                                                 {"appear", "a state, not an action"}};
  auto it = m.find(lemma);
  return it == m.end() ? nullptr : it->second;
}
bool isAspectual(const std::string& l) {
  static const Set s{"try", "start", "begin", "continue", "attempt", "manage", "proceed", "keep"};
  return in(s, l);
}
bool isIntention(const std::string& l) {
  static const Set s{"want", "need", "decide", "plan",   "hope",    "wish", "refuse",   "forget", "intend", "expect",
                     "like", "love", "hate",   "prefer", "promise", "fail", "threaten", "offer",  "seem",   "pretend"};
  return in(s, l);
}
bool isTransfer(const std::string& l) {
  static const Set s{"give",    "hand",   "pass", "throw", "toss",  "hurl",     "put",      "place",
                     "set",     "lay",    "drop", "pour",  "show",  "offer",    "bring",    "deliver",
                     "slide",   "return", "lend", "send",  "serve", "put down", "set down", "hand over",
                     "pass on", "lean",   "hang", "push",  "roll",  "kick"};
  return in(s, l);
}
bool isTaking(const std::string& l) {
  static const Set s{"take",   "pick up", "grab", "seize", "lift",    "catch",   "collect", "pick",  "get",
                     "snatch", "grasp",   "hold", "raise", "take up", "lift up", "receive", "fetch", "take hold"};
  return in(s, l);
}
bool isReleasing(const std::string& l) {
  static const Set s{"put",     "place", "set",  "lay",  "drop", "throw", "toss", "hurl",      "put down", "set down",
                     "release", "leave", "give", "hand", "pass", "offer", "lend", "hand over", "let go"};
  return in(s, l);
}
bool usesHeldObject(const std::string& l) {
  static const Set s{"hit",       "strike", "smack", "bash",   "whack", "beat",     "club", "slash",    "stab",
                     "cut",       "slice",  "chop",  "hack",   "swing", "throw",    "toss", "hurl",     "give",
                     "hand",      "pass",   "offer", "show",   "drink", "pour",     "put",  "place",    "set",
                     "lay",       "drop",   "shoot", "poke",   "fire",  "brandish", "aim",  "put down", "set down",
                     "hand over", "thrust", "jab",   "attack", "smash", "knock",    "eat",  "lend"};
  return in(s, l);
}
bool isReaction(const std::string& l) {
  static const Set s{"fall",    "fall down", "stagger", "react",  "flinch", "collapse",  "recoil",
                     "stumble", "reel",      "crumple", "fly",    "tumble", "fall back", "double over",
                     "respond", "answer",    "reply",   "scream", "groan",  "cry"};
  return in(s, l);
}
bool isLocomotion(const std::string& l) {
  static const Set s{"walk",    "run",          "dash",      "go",        "move",      "step",      "stroll",  "jog",
                     "sprint",  "rush",         "hurry",     "race",      "approach",  "come",      "return",  "head",
                     "march",   "wander",       "walk back", "back away", "step back", "retreat",   "charge",  "dart",
                     "advance", "back up",      "stride",    "limp",      "creep",     "sneak",     "tiptoe",  "amble",
                     "saunter", "stagger over", "walk over", "go back",   "run back",  "come back", "walk up", "run up",
                     "enter",   "leave",        "cross",     "follow",    "chase"};
  return in(s, l);
}
int repetitionWord(const std::string& w) {
  static const std::unordered_map<std::string, int> m = {{"twice", 2}, {"thrice", 3}, {"two", 2},    {"three", 3},
                                                         {"four", 4},  {"five", 5},   {"2", 2},      {"3", 3},
                                                         {"4", 4},     {"5", 5},      {"several", 3}};
  auto it = m.find(w);
  return it == m.end() ? 0 : it->second;
}

}  // namespace ms::nl::words
