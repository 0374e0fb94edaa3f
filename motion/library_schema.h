// Opening a library file: access modes, the schema version check and the
// migrations (motion/library.h uses these; a PostgreSQL store would have its
// own). Internal to ms_motion; the fuzz target of stored blobs uses
// decodeStoredChannels.
//
// Versions (PRAGMA user_version):
//   0 with no tables       an empty file / a new library (created only in LibraryMode::create)
//   0 with meta.format     version 1, before user_version was set (meta.version '1'):
//                          no per-clip hierarchy
//   2                      adds clips.hierarchy: each clip's own BVH hierarchy (its OFFSETs, End
//                          Sites, channel order), so exports write the clip as it was imported
//   > kLibrarySchemaVersion  made by a newer motionsketch: refused, untouched
#pragma once

#include <sqlite3.h>

#include <string>
#include <vector>

#include "motion/error.h"

namespace ms {

constexpr int kLibrarySchemaVersion = 2;

// Message prefixes the CLI maps to exit statuses (app/cli_library.cpp).
inline constexpr const char* kLibraryBusyMessage = "the library is busy";
inline constexpr const char* kLibraryMissingMessage = "no motionsketch library";
// A server library that cannot be reached, or stopped answering (exit 2).
inline constexpr const char* kLibraryUnreachableMessage = "the library server is unreachable";

enum class LibraryMode {
  readOnly,   // never writes; a read-only file can be read
  readWrite,  // an existing library; migrates an older schema
  create,     // as readWrite, and an absent or empty file becomes a new library
};

struct OpenedDatabase {
  sqlite3* db = nullptr;
  int version = 0;  // schema version after any migration
  bool readOnly = false;
};

// Opens, validates (validateLibrarySchema) and, when writable, migrates
// (migrateLibrarySchema). A foreign or newer file is left byte for byte as it was.
Expected<OpenedDatabase> openLibraryDatabase(const std::string& path, LibraryMode mode);

// The schema version of an open database, or an Error: not an SQLite file,
// not a motionsketch library, a newer one, a table lacking a column. 0 = empty.
Expected<int> validateLibrarySchema(sqlite3* db, const std::string& path);
// Brings an older schema to kLibrarySchemaVersion in one transaction; creates
// the schema when `from` is 0.
std::optional<Error> migrateLibrarySchema(sqlite3* db, const std::string& path, int from);

}  // namespace ms
