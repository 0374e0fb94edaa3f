// Internal to ms_motion: the PostgreSQL store's local copy of the library,
// an SQLite library file (same ids as the server) pulled in bulk and keyed by
// the server's content version (library_state.content_version): a second
// program reading an unchanged library does not read the server again.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "motion/library.h"
#include "motion/library_pg_conn.h"
#include "motion/library_sqlite.h"

namespace ms::pg {

class LocalCopy {
 public:
  // `libraryId` (meta.library_id) and the printable URI name the file.
  LocalCopy(std::string libraryId, std::string where);
  // Up to the server's content version, in one repeatable-read snapshot:
  // nothing when current; the rows changed since (`changed` > the copy's
  // version) when the file holds an older version; else one bulk pull.
  std::optional<Error> sync(Connection& c);
  // The copy; null before sync() and after invalidate().
  SqliteLibrary* current() const { return stale_ ? nullptr : lib_.get(); }
  // This program changed clips on the server: the next read syncs again.
  void invalidate() { stale_ = true; }
  // This program's own write of secondary data committed as server version
  // `version`: applied to the copy when it was at version - 1, else invalidated.
  void applied(long long version, const std::vector<ClipDataRow>& rows);

  // The local file ("" when kept in memory), and what the last sync did.
  const std::string& file() const { return file_; }
  bool lastSyncPulled() const { return pulled_; }

 private:
  std::optional<Error> pull(Connection& c);    // the whole library into a new file
  std::optional<Error> update(Connection& c);  // the rows changed since the copy's version, in place
  std::string id_, where_, file_;
  std::unique_ptr<SqliteLibrary> lib_;
  long long version_ = -1;
  bool stale_ = true, pulled_ = false;
};

// The folder of local copies: $MOTIONSKETCH_CACHE_DIR, else
// $XDG_CACHE_HOME/motionsketch, else ~/.cache/motionsketch ("" if none).
std::string localCopyFolder();

}  // namespace ms::pg
