// Internal to ms_motion: the PostgreSQL store of motion/library.h (a studio's
// shared library on a server, through libpq). Server schema (version
// kPgLibrarySchemaVersion, meta.schema_version; docs/formats.md):
//   meta(key, value)                  format, schema_version, library_id (random, names the local cache)
//   library_state(id = 1, content_version)   bumped by every write transaction
//   skeletons, clips (channels bytea), clip_data   as in the SQLite file
// Writers serialise on the library_state row (one transaction per clip).
// Reads come from a local SQLite copy ($MOTIONSKETCH_CACHE_DIR, else
// $XDG_CACHE_HOME/motionsketch, else ~/.cache/motionsketch), pulled in bulk
// when the server's content_version differs from the copy's. Roles
// motionsketch_reader / motionsketch_writer are made with the schema when
// the creating role may; a role that cannot write opens read-only.
// Timeouts: connect 5 s, statements 60 s, lock waits 30 s (where the URI,
// PGCONNECT_TIMEOUT or PGOPTIONS do not set their own).
#pragma once

#include <memory>
#include <string>

#include "motion/library.h"

namespace ms {

constexpr int kPgLibrarySchemaVersion = 1;

// Library::open for a postgresql:// URI; "built without PostgreSQL" when
// libpq was not found at build time.
Expected<std::unique_ptr<Library>> openPgLibrary(const std::string& uri, LibraryMode mode);

}  // namespace ms
