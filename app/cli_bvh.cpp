// `motionsketch bvh check FILE...`.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/cli.h"
#include "motion/bvh.h"

namespace ms::cli {

namespace {
void addBvhCommands(CLI::App& app, Registry& reg) {
  auto* bvh = app.add_subcommand("bvh", "BVH file tools");
  bvh->require_subcommand(1);
  struct Args {
    std::vector<std::string> files;
    bool json = false;
  };
  auto args = std::make_shared<Args>();
  auto* check = bvh->add_subcommand("check", "Parse and validate BVH files");
  check->add_option("files", args->files, "BVH files")->required();
  check->add_flag("--json", args->json, "Print one JSON object on stdout");
  reg.add(check, [args] {
    nlohmann::json out = {{"files", nlohmann::json::array()}};
    int bad = 0;
    long long frames = 0;
    for (const auto& f : args->files) {
      auto d = readBvhFile(f);
      nlohmann::json e = {{"file", f}, {"ok", d.ok()}};
      if (d) {
        int ends = 0;
        for (const auto& j : d->skeleton->joints) ends += j.hasEndSite;
        e["joints"] = d->skeleton->jointCount();
        e["end_sites"] = ends;
        e["frames"] = d->frameCount;
        e["fps"] = 1.0 / d->frameTime;
        e["channels"] = d->skeleton->channelCount();
        e["error"] = nullptr;
        frames += d->frameCount;
        if (!args->json)
          std::printf("%s: ok, %d joints (+%d end sites), %d frames at %.3g fps\n", f.c_str(),
                      d->skeleton->jointCount(), ends, d->frameCount, 1.0 / d->frameTime);
      } else {
        ++bad;
        e["error"] = d.error().str();
        std::fprintf(stderr, "%s\n", d.error().str().c_str());
      }
      out["files"].push_back(std::move(e));
    }
    out["ok"] = int(args->files.size()) - bad;
    out["failed"] = bad;
    out["frames"] = frames;
    if (args->json) std::cout << out.dump() << "\n";
    return bad ? kBadInput : kOk;
  });
}

}  // namespace

static const CommandFamily kFamily("bvh", &addBvhCommands);

}  // namespace ms::cli
