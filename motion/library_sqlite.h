// Internal to ms_motion: the SQLite file store of motion/library.h (the
// embedded default). The PostgreSQL store keeps its local cache in one.
#pragma once

#include <sqlite3.h>

#include "motion/library.h"

namespace ms {

// Library::open for a file path.
Expected<std::unique_ptr<Library>> openSqliteLibrary(const std::string& path, LibraryMode mode);

class SqliteLibrary final : public Library {
 public:
  SqliteLibrary(sqlite3* db, std::string path, int version, bool readOnly)
      : Library(std::move(path), version, readOnly), db_(db) {}
  ~SqliteLibrary() override;

  LibraryInfo info() const override;
  std::vector<ClipRecord> clips() const override;
  std::optional<ClipRecord> findClip(const std::string& name) const override;
  Expected<Clip> loadClip(const std::string& name) const override;
  std::vector<Clip> loadAllClips() const override;
  Expected<std::shared_ptr<const Skeleton>> clipSkeleton(const std::string& name) const override;
  std::map<std::int64_t, std::shared_ptr<const Skeleton>> skeletons() const override;
  void putData(std::int64_t clipId, const std::string& kind, int version, const std::string& bytes) override;
  std::optional<std::string> getData(std::int64_t clipId, const std::string& kind, int version) const override;
  std::optional<Error> putDataMany(const std::vector<ClipDataRow>& rows) override;

  sqlite3* handle() const { return db_; }

 protected:
  std::optional<std::string> storeClip(const ParsedFile& r, bool replace, Stored& outcome) override;
  std::map<std::string, KnownClip> knownClips() const override;

 private:
  sqlite3* db_;
};

}  // namespace ms
