// Scheduling (paper 002, VI.B-C): the process order from the temporal
// constraints, a motion searched for each query frame with the scene as it
// is when the motion starts, start times from durations and contact times,
// and automatic motions: turning and walking to a far target, taking an
// instrument not held, changing posture, the other character's reaction.
#pragma once

#include <string>
#include <vector>

#include "motion/math.h"
#include "nl/lexicon.h"
#include "nl/motion_frame.h"
#include "nl/motion_search.h"
#include "nl/query.h"
#include "nl/scene.h"

namespace ms::nl {

struct TimetableEntry {
  std::string character;
  std::string verb;
  std::string clip;           // library clip; "" when procedural (or a wait)
  double clipStart = 0;       // seconds into the clip where the motion begins
  double start = 0, end = 0;  // seconds
  bool automatic = false;
  bool procedural = false;  // made by the program (turn, reach by IK, posture change)
  int forQuery = -1;        // the query frame it serves
  int motionFrame = -1;     // index into MotionDatabase::frames, -1 none
  double score = 0;         // E of eq. 1 for the chosen frame
  std::string via;          // how the verb found the motion ("verb", "synonym", ...)
  bool loop = false;        // a locomotion cycle repeated along the path
  Vec3 from{}, to{};        // root position at start and end, metres (Y = 0)
  double facingFromDeg = 0, facingToDeg = 0;
  std::string object;       // the object reached for (procedural take/put)
  Vec3 reachPoint{};        // where the hand goes (procedural reach), metres
  std::string contactType;  // "hold", "release", "hit" or ""
  double contactTime = -1;  // seconds from the entry's start
  std::string endEffector;
};

struct ScheduleOptions {
  double reachDistance = 0.55;   // metres from the body an object is reached at (procedural reach)
  double approachSlack = 0.3;    // metres beyond the motion's own reach before walking is needed
  double turnThresholdDeg = 20;  // smaller heading errors are not turned for
  double reachDuration = 1.2;    // seconds of a procedural reach (contact half way)
  double postureDuration = 1.5;  // seconds of a procedural posture change
};

struct Schedule {
  std::vector<TimetableEntry> entries;          // by start time
  std::vector<int> processOrder;                // query frame ids
  std::vector<TemporalConstraint> constraints;  // the text's, rule-4 offsets filled
  std::vector<Unhandled> unhandled;             // frames with no motion
  std::vector<int> mainEntry;                   // per query frame: its entry index, -1 none
};

Schedule scheduleScript(const Understanding& u, const Scene& scene, const MotionDatabase& db, const Lexicon* lexicon,
                        const ScheduleOptions& options = {});

}  // namespace ms::nl
