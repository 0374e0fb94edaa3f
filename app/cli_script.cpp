// `motionsketch script (--text T | --file F) [--scene S] [--db F] [--out-dir D]`.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/cli.h"
#include "motion/bvh.h"
#include "motion/file_io.h"
#include "motion/library.h"
#include "nl/motion_store.h"
#include "nl/script.h"
#include "nl/synthesis.h"

namespace ms::cli {

namespace {
struct ScriptArgs {
  std::string text, file, scene, db, outDir;
  bool json = false;
};

int runScript(const ScriptArgs& a) {
  if (a.text.empty() == a.file.empty()) {
    std::fprintf(stderr, "motionsketch script: give exactly one of --text and --file\n");
    return kBadInput;
  }
  std::string text = a.text;
  if (!a.file.empty()) {
    auto t = readWholeFile(a.file);
    if (!t) {
      std::fprintf(stderr, "motionsketch script: %s\n", t.error().str().c_str());
      return kBadInput;
    }
    text = *t;
  }
  nl::Scene scene;
  if (!a.scene.empty()) {
    auto s = nl::readSceneFile(a.scene);
    if (!s) {
      std::fprintf(stderr, "motionsketch script: %s\n", s.error().str().c_str());
      return kBadInput;
    }
    scene = *s;
  } else {
    scene.implicit = true;
  }
  auto lib = Library::open(resolveDb(a.db));
  if (!lib) {
    std::fprintf(stderr, "motionsketch script: %s\n", lib.error().str().c_str());
    return kBadInput;
  }
  auto db = nl::loadMotionDatabase(**lib);
  if (!db) {
    std::fprintf(stderr, "motionsketch script: %s\n", db.error().str().c_str());
    return kBadInput;
  }
  auto engine = nl::ScriptEngine::create();
  if (!engine) {
    std::fprintf(stderr, "motionsketch script: %s\n", engine.error().str().c_str());
    return kBadInput;
  }
  auto r = (*engine)->run(text, scene, *db, a.scene.empty() ? "(scene made from the text)" : a.scene);
  if (!r) {
    std::fprintf(stderr, "motionsketch script: %s\n", r.error().str().c_str());
    return kBadInput;
  }
  for (const auto& w : r->warnings) std::fprintf(stderr, "motionsketch script: warning: %s\n", w.c_str());
  nlohmann::json out = nl::scriptResultToJson(*r, *db);
  if (!a.outDir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(a.outDir, ec);
    auto anim = nl::synthesizeScript(*r, **lib, *db);
    if (!anim) {
      std::fprintf(stderr, "motionsketch script: %s\n", anim.error().str().c_str());
      return kBadInput;
    }
    out["files"] = nlohmann::json::array();
    for (const auto& c : *anim) {
      std::string path = (std::filesystem::path(a.outDir) / (c.character + ".bvh")).string();
      if (auto err = saveBvhFile(c.clip, path)) {
        std::fprintf(stderr, "motionsketch script: %s\n", err->str().c_str());
        return kBadInput;
      }
      out["files"].push_back({{"character", c.character}, {"file", path}, {"frames", c.clip.frameCount}});
    }
  }
  if (a.json) {
    std::cout << out.dump() << "\n";
  } else {
    for (const auto& q : r->understanding.frames)
      std::printf("frame %d: %s %s%s%s\n", q.id, q.agent.c_str(), q.verb.c_str(),
                  q.target.empty() ? "" : (" -> " + q.target).c_str(),
                  q.instrument.empty() ? "" : (" with " + q.instrument).c_str());
    for (const auto& e : r->schedule.entries)
      std::printf("%7.2f-%7.2f s  %-10s %-12s %s%s\n", e.start, e.end, e.character.c_str(), e.verb.c_str(),
                  e.clip.empty() ? "(procedural)" : e.clip.c_str(), e.automatic ? "  [automatic]" : "");
    for (const auto& j : out["unhandled"])
      std::printf("unhandled: %s (%s)\n", j["sentence"].get<std::string>().c_str(),
                  j["reason"].get<std::string>().c_str());
  }
  return r->schedule.entries.empty() ? kNothing : kOk;
}

void addScriptCommands(CLI::App& app, Registry& reg) {
  auto* cmd = app.add_subcommand("script", "Text script to a motion timetable (query frames, constraints, timetable)");
  auto a = std::make_shared<ScriptArgs>();
  cmd->add_option("--text", a->text, "The script text");
  cmd->add_option("--file", a->file, "A file holding the script text");
  cmd->add_option("--scene", a->scene, "Scene file (*.scene.json): characters and objects with positions");
  cmd->add_option("--db", a->db, "Library file (default $MOTIONSKETCH_DB or the user data folder)");
  cmd->add_option("--out-dir", a->outDir, "Write one BVH per character there (the synthesised animation)");
  cmd->add_flag("--json", a->json, "Print one JSON object on stdout");
  reg.add(cmd, [a] { return runScript(*a); });
}
}  // namespace

static const CommandFamily kFamily("script", &addScriptCommands);

}  // namespace ms::cli
