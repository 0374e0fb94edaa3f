// Script speed (paper 002 pipeline): the dictionaries and the motion-frame
// database loaded once, then a 100-sentence script parsed, searched and
// scheduled. Prints JSON. Usage: bench_script [--db LIB] [--repeats N]
// (without --db the Bandai Namco clips under MS_SHARED_DIR are imported into
// a temporary library first).
#include <unistd.h>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "motion/library.h"
#include "nl/motion_store.h"
#include "nl/script.h"
#include "nl/synthesis.h"

namespace {
using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

const char* kScene = R"({"format": "motionsketch.scene", "version": 1,
  "characters": [{"name": "Jack", "type": "human", "position": [0, 0, 0]},
                 {"name": "Neo", "type": "man", "position": [4, 0, 0], "facing_deg": -90},
                 {"name": "Trinity", "type": "woman", "position": [0, 0, 5], "facing_deg": 180, "gender": "female"}],
  "objects": [{"name": "red bottle", "position": [1.5, 0.9, 0.3], "size": 0.25, "weight": 0.5},
              {"name": "door", "position": [0, 1, -6], "size": 2, "weight": 30},
              {"name": "knife", "position": [2, 0.9, 2], "size": 0.25, "weight": 0.2},
              {"name": "table", "position": [-1, 0.75, 1], "size": 1.2, "weight": 20},
              {"name": "cup", "position": [-1, 0.8, 1], "size": 0.1, "weight": 0.2}]})";

const char* kSentences[] = {"Neo waves to Jack.",
                            "At the same time, Jack takes the red bottle.",
                            "Jack hits Neo with it.",
                            "Neo falls.",
                            "Trinity walks to the door.",
                            "Jack sadly bows to Trinity.",
                            "Neo runs to the table.",
                            "Trinity kicks Neo in the stomach.",
                            "Jack picks up the cup and drinks.",
                            "Neo punches Jack angrily.",
                            "While Jack walks to the door, Neo dances.",
                            "Trinity gives Neo the knife.",
                            "Neo slashes Jack with the knife.",
                            "Jack walks back.",
                            "Trinity proudly points at the door.",
                            "Jack calls Neo.",
                            "Neo thinks about Trinity.",
                            "They wave to each other.",
                            "Jack puts the cup on the table.",
                            "Neo walks to the door after Trinity bows.",
                            "Trinity happily dances.",
                            "Jack tries to stand up.",
                            "Neo kicks the red bottle twice.",
                            "Trinity walks tiredly to Jack and hugs him.",
                            "Jack knows Neo."};
}  // namespace

int main(int argc, char** argv) {
  std::string dbPath;
  int repeats = 5;
  for (int i = 1; i + 1 < argc; ++i) {
    if (!std::strcmp(argv[i], "--db"))
      dbPath = argv[++i];
    else if (!std::strcmp(argv[i], "--repeats"))
      repeats = std::atoi(argv[++i]);
  }
  std::string tmp;
  if (dbPath.empty()) {
    tmp = (std::filesystem::temp_directory_path() / ("bench-script-" + std::to_string(getpid()) + ".sqlite")).string();
    dbPath = tmp;
  }
  auto lib = ms::Library::open(dbPath);
  if (!lib) {
    std::fprintf(stderr, "%s\n", lib.error().str().c_str());
    return 2;
  }
  if (!tmp.empty()) (*lib)->import({std::string(MS_SHARED_DIR) + "/data/bandai-namco-1/data"});
  auto t0 = Clock::now();
  auto engine = ms::nl::ScriptEngine::create();
  if (!engine) {
    std::fprintf(stderr, "%s\n", engine.error().str().c_str());
    return 2;
  }
  double loadDictMs = msSince(t0);
  auto t1 = Clock::now();
  ms::nl::MotionStoreReport rep;
  auto db = ms::nl::loadMotionDatabase(**lib, &rep);
  double loadDbFirstMs = msSince(t1);
  auto t2 = Clock::now();
  db = ms::nl::loadMotionDatabase(**lib, &rep);
  double loadDbMs = msSince(t2);
  if (!db) return 2;
  auto scene = ms::nl::parseScene(kScene, "bench.scene.json");
  std::string text;
  for (int i = 0; i < 100; ++i) text += std::string(kSentences[i % std::size(kSentences)]) + " ";
  std::vector<double> runs;
  ms::nl::ScriptResult last;
  for (int r = 0; r < repeats; ++r) {
    auto t = Clock::now();
    auto res = (*engine)->run(text, *scene, *db, "bench.scene.json");
    runs.push_back(msSince(t));
    if (!res) {
      std::fprintf(stderr, "%s\n", res.error().str().c_str());
      return 2;
    }
    last = *res;
  }
  std::sort(runs.begin(), runs.end());
  auto t3 = Clock::now();
  auto anim = ms::nl::synthesizeScript(last, **lib, *db);
  double synthMs = msSince(t3);
  int handled = 0;
  for (int i = 0; i < int(last.understanding.frames.size()); ++i)
    if (last.schedule.mainEntry[size_t(i)] >= 0) ++handled;
  nlohmann::json out = {{"machine", {{"cores", std::thread::hardware_concurrency()}}},
                        {"data", "Bandai Namco dataset-1 (174 clips)"},
                        {"sentences", 100},
                        {"query_frames", last.understanding.frames.size()},
                        {"frames_with_motion", handled},
                        {"unhandled", last.understanding.unhandled.size() + last.schedule.unhandled.size()},
                        {"timetable_entries", last.schedule.entries.size()},
                        {"load_dictionaries_ms", loadDictMs},
                        {"load_motion_frames_first_ms", loadDbFirstMs},
                        {"load_motion_frames_ms", loadDbMs},
                        {"motion_frames", db->frames.size()},
                        {"script_ms", {{"median", runs[runs.size() / 2]}, {"min", runs.front()}, {"max", runs.back()}}},
                        {"parse_ms_last", last.parseMs},
                        {"schedule_ms_last", last.scheduleMs},
                        {"synthesis_ms", synthMs},
                        {"animation_seconds", anim ? double(anim->front().clip.frameCount) / 30.0 : 0.0}};
  std::cout << out.dump(2) << "\n";
  if (!tmp.empty()) std::filesystem::remove(tmp);
  return 0;
}
