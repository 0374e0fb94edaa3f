// The command-line interface (docs/CONTRACTS.md): one executable, subcommands
// that drive the same library code as the GUI.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "motion/library.h"
#include "sketch/document.h"

namespace CLI {
class App;
}

namespace ms::cli {

// Exit statuses of every subcommand.
constexpr int kOk = 0;
constexpr int kNothing = 1;   // ran but found nothing / failed a requested check
constexpr int kBadInput = 2;  // bad input or usage; message on stderr
constexpr int kBusy = 3;      // the library is locked by another program's write; try again

// A subcommand registers its options on `app` and sets `run`, called after parsing.
using Runner = std::function<int()>;
struct Registry {
  std::vector<std::pair<CLI::App*, Runner>> commands;
  void add(CLI::App* sub, Runner run) { commands.emplace_back(sub, std::move(run)); }
};

// A command family registers itself from its own cli_*.cpp with
//   static const ms::cli::CommandFamily kFamily("retrieve", &addRetrieveCommands);
// (app/ builds the CLI as an object library, so every family is linked).
using AddCommands = void (*)(CLI::App& app, Registry& reg);
struct CommandFamily {
  CommandFamily(const char* name, AddCommands add);
};

// Runs the CLI; returns the exit status.
int run(int argc, char** argv);

// --db resolution shared by the commands: the flag, else the default path.
// (An explicit empty --db is refused in run(), before any command.)
std::string resolveDb(const std::string& flag);

// Opens the library of --db `flag` for a command: LibraryMode::readOnly for
// commands that only read, create only for `library import` / `library init`.
// On failure prints "motionsketch: <error>" and sets `status` (kBusy for a
// locked library, else kBadInput).
Expected<std::unique_ptr<Library>> openLibraryForCommand(const std::string& flag, LibraryMode mode, int& status);

// `--duration S` of retrieve and refine: when given, it replaces the sketch's
// "duration" (seconds, > 0, at most kMaxSketchDurationSeconds); an error
// naming --duration otherwise.
std::optional<Error> applyDurationOption(const std::optional<double>& seconds, SketchDocument& doc);

}  // namespace ms::cli
