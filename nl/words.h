// Closed word lists the semantic analysis relies on (English).
#pragma once

#include <string>

namespace ms::nl::words {

bool isDeterminer(const std::string& w);   // the, a, this, his, ...
bool isPreposition(const std::string& w);  // to, at, with, from, ...
bool isParticle(const std::string& w);     // up, down, away, back, ...
bool isPronoun(const std::string& w);      // he, him, it, they, ...
bool isSubjectPronoun(const std::string& w);
bool isPossessive(const std::string& w);  // his, her, its, their
bool isBeForm(const std::string& w);
bool isDoForm(const std::string& w);
bool isHaveForm(const std::string& w);
bool isModal(const std::string& w);
bool isSubordinator(const std::string& w);  // after, before, while, as, when, once, until
bool isBodyPart(const std::string& w);      // head, face, chest, ...
// Adverbs that say when or how often, not how (then, again, twice, ...).
bool isTemporalAdverb(const std::string& w);
bool isDirection(const std::string& w);  // back, backward(s), forward, left, right, away, sideways, around
// Verbs that carry no motion: states, cognition, emotion, perception.
const char* nonActionReason(const std::string& lemma);  // nullptr when not listed
// Verbs whose infinitive complement is the action ("tries to stand up").
bool isAspectual(const std::string& lemma);
// Verbs whose infinitive complement is not (yet) done ("wants to dance").
bool isIntention(const std::string& lemma);
// Verbs that hand over or set down the object they act on ("gives Neo the cup", "puts the cup on the table").
bool isTransfer(const std::string& lemma);
bool isTaking(const std::string& lemma);     // take, pick up, grab: the agent holds the object after
bool isReleasing(const std::string& lemma);  // put, drop, throw: the agent holds nothing after
// Verbs done with what the agent holds when no instrument is named ("hits him" holding a bottle).
bool usesHeldObject(const std::string& lemma);
// Reactions to a blow (fall, stagger, ...): "he" in "Jack hits Neo. He falls." is Neo.
bool isReaction(const std::string& lemma);
bool isLocomotion(const std::string& lemma);  // walk, run, go, ...: the motion itself reaches the target
// Number of times from "twice", "three times", "5 times" at tokens[i..]; 0 when none.
int repetitionWord(const std::string& w);

}  // namespace ms::nl::words
