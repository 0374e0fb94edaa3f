// Sections: schema (create, check, migrate, roles); open; import (the store
// side); reads (the local copy); secondary data.
#include "motion/library_pg.h"

#include <filesystem>
#include <map>

#include <nlohmann/json.hpp>

#include "motion/bvh.h"
#include "motion/file_io.h"
#include "motion/library_pg_cache.h"
#include "motion/library_pg_conn.h"
#include "motion/library_sqlite.h"
#include "motion/library_store.h"

namespace fs = std::filesystem;

namespace ms {
namespace {

using pg::Param;

// --- schema ----------------------------------------------------------------

// Version 1. Ids are bigserial; content hashes are the FNV-1a of the file as
// int8 (two's complement, as in the SQLite file); channels are the same
// little-endian float64 bytes as the file library's blob. `changed` is the
// content_version of the transaction that wrote the row (local copies pull
// the rows changed since their version).
const char* kCreateSchema = R"sql(
CREATE TABLE meta(key text PRIMARY KEY, value text NOT NULL);
CREATE TABLE library_state(id int PRIMARY KEY CHECK (id = 1), content_version bigint NOT NULL);
CREATE TABLE skeletons(
  id bigserial PRIMARY KEY, hash bigint UNIQUE NOT NULL, joints int NOT NULL, hierarchy text NOT NULL,
  changed bigint NOT NULL);
CREATE TABLE clips(
  id bigserial PRIMARY KEY, name text UNIQUE NOT NULL, source_path text NOT NULL,
  content_hash bigint NOT NULL, skeleton_id bigint NOT NULL REFERENCES skeletons(id),
  frame_time double precision NOT NULL, frames int NOT NULL, labels text NOT NULL, channels bytea NOT NULL,
  hierarchy text, changed bigint NOT NULL);
CREATE TABLE clip_data(
  clip_id bigint NOT NULL REFERENCES clips(id) ON DELETE CASCADE, kind text NOT NULL,
  version int NOT NULL, data bytea NOT NULL, changed bigint NOT NULL, PRIMARY KEY(clip_id, kind));
CREATE INDEX clips_changed ON clips(changed);
CREATE INDEX clip_data_changed ON clip_data(changed);
INSERT INTO library_state VALUES(1, 1);
INSERT INTO meta VALUES('format', 'motionsketch.library'), ('schema_version', '1'),
  ('library_id', md5(random()::text || clock_timestamp()::text));
)sql";

// Group roles: members of motionsketch_reader may read, of motionsketch_writer also import.
const char* kRoles = R"sql(
DO $$ BEGIN
  -- Roles are the cluster's: another database's library may be making them at this moment.
  BEGIN
    IF NOT EXISTS (SELECT 1 FROM pg_roles WHERE rolname = 'motionsketch_reader') THEN
      CREATE ROLE motionsketch_reader NOLOGIN; END IF;
  EXCEPTION WHEN duplicate_object OR unique_violation THEN NULL;
  END;
  BEGIN
    IF NOT EXISTS (SELECT 1 FROM pg_roles WHERE rolname = 'motionsketch_writer') THEN
      CREATE ROLE motionsketch_writer NOLOGIN; END IF;
  EXCEPTION WHEN duplicate_object OR unique_violation THEN NULL;
  END;
  BEGIN
    GRANT motionsketch_reader TO motionsketch_writer;
  EXCEPTION WHEN duplicate_object OR unique_violation THEN NULL;
  END;
END $$;
GRANT SELECT ON meta, library_state, skeletons, clips, clip_data TO motionsketch_reader;
GRANT UPDATE ON library_state TO motionsketch_writer;
GRANT INSERT, UPDATE, DELETE ON skeletons, clips, clip_data TO motionsketch_writer;
GRANT USAGE ON SEQUENCE skeletons_id_seq, clips_id_seq TO motionsketch_writer;
)sql";

// Migrations from version N to N + 1, each saying what it does. None yet:
// version 1 is the first server schema.
struct Migration {
  int from;
  const char* what;
  const char* sql;
};
const std::vector<Migration> kMigrations = {};

std::string noLibraryMessage(const std::string& where) {
  return std::string(kLibraryMissingMessage) + " in this database (create one with: motionsketch library init --db " +
         where + ")";
}

// The schema version, 0 for a database without motionsketch's tables, or an Error.
Expected<int> serverSchemaVersion(pg::Connection& c) {
  auto meta = c.value("SELECT to_regclass('meta') IS NOT NULL");
  if (!meta) return c.error("cannot read the library");
  if (*meta != "t") return 0;
  auto format = c.value("SELECT value FROM meta WHERE key = 'format'");
  if (c.failure() == pg::Failure::other)
    format.reset();  // a 'meta' without motionsketch's columns
  else if (c.failure() != pg::Failure::none)
    return c.error("cannot read the library");
  if (format.value_or("") != "motionsketch.library")
    return Error{c.where(), 0, "", "not a motionsketch library (a database with a table 'meta' of another program)"};
  auto v = c.value("SELECT value FROM meta WHERE key = 'schema_version'");
  const int version = std::atoi(v.value_or("0").c_str());
  if (version > kPgLibrarySchemaVersion)
    return Error{c.where(), 0, "",
                 "made by a newer motionsketch (library schema version " + std::to_string(version) +
                     "; this program reads versions up to " + std::to_string(kPgLibrarySchemaVersion) + ")"};
  if (version < 1) return Error{c.where(), 0, "meta.schema_version", "damaged motionsketch library: no schema version"};
  for (const char* t : {"library_state", "skeletons", "clips", "clip_data"})
    if (c.value(std::string("SELECT to_regclass('") + t + "') IS NOT NULL").value_or("f") != "t")
      return Error{c.where(), 0, t, std::string("damaged motionsketch library: table '") + t + "' is missing"};
  return version;
}

// Creates the schema (from 0) or migrates it, in one transaction under an
// advisory lock, checking the version again under the lock.
std::optional<Error> createOrMigrate(pg::Connection& c, int from) {
  if (from >= kPgLibrarySchemaVersion) return std::nullopt;
  auto fail = [&](const std::string& what) {
    Error e = c.error(what);
    c.exec("ROLLBACK");
    return e;
  };
  if (!c.exec("BEGIN") || !c.exec("SELECT pg_advisory_xact_lock(7207551163)")) return fail("cannot lock the schema");
  auto now = serverSchemaVersion(c);
  if (!now) {
    c.exec("ROLLBACK");
    return now.error();
  }
  if (*now == 0) {
    if (!c.exec(kCreateSchema)) return fail("cannot create the library");
    if (c.value("SELECT rolsuper OR rolcreaterole FROM pg_roles WHERE rolname = current_user").value_or("f") == "t" &&
        !c.exec(kRoles))
      return fail("cannot create the roles motionsketch_reader and motionsketch_writer");
  }
  for (const auto& m : kMigrations)
    if (m.from >= *now && m.from < kPgLibrarySchemaVersion && !c.exec(m.sql)) return fail(m.what);
  if (!c.exec("UPDATE meta SET value = $1 WHERE key = 'schema_version'", {Param::integer(kPgLibrarySchemaVersion)}) ||
      !c.exec("COMMIT"))
    return fail("cannot write the library");
  return std::nullopt;
}

// --- the store -------------------------------------------------------------

class PgLibrary final : public Library {
 public:
  PgLibrary(std::unique_ptr<pg::Connection> c, std::string where, int version, bool readOnly, std::string role,
            std::string libraryId)
      : Library(std::move(where), version, readOnly),
        c_(std::move(c)),
        role_(std::move(role)),
        cache_(libraryId, path_) {}

  // Brings the local copy up to the server's content version.
  std::optional<Error> sync() const {
    if (auto e = cache_.sync(*c_)) {
      failure_ = e;
      return e;
    }
    return std::nullopt;
  }

  LibraryInfo info() const override {
    LibraryInfo i;
    std::vector<std::vector<std::string>> rows;
    if (!c_->exec("SELECT count(*), COALESCE(sum(frames), 0), (SELECT count(*) FROM skeletons WHERE id IN "
                  "(SELECT skeleton_id FROM clips)) FROM clips",
                  {}, &rows) ||
        rows.empty()) {
      failure_ = c_->error("cannot read the library");
      return i;
    }
    i.clips = std::atoi(rows[0][0].c_str());
    i.frames = std::atoll(rows[0][1].c_str());
    i.skeletons = std::atoi(rows[0][2].c_str());
    return i;
  }
  std::vector<ClipRecord> clips() const override { return copy() ? copy()->clips() : std::vector<ClipRecord>{}; }
  std::optional<ClipRecord> findClip(const std::string& name) const override {
    return copy() ? copy()->findClip(name) : std::nullopt;
  }
  Expected<Clip> loadClip(const std::string& name) const override {
    if (!copy()) return *failure_;
    auto c = copy()->loadClip(name);
    if (!c) return Error{path_, 0, c.error().field, c.error().message};
    return c;
  }
  std::vector<Clip> loadAllClips() const override { return copy() ? copy()->loadAllClips() : std::vector<Clip>{}; }
  Expected<std::shared_ptr<const Skeleton>> clipSkeleton(const std::string& name) const override {
    if (!copy()) return *failure_;
    auto s = copy()->clipSkeleton(name);
    if (!s) return Error{path_, 0, s.error().field, s.error().message};
    return s;
  }
  std::map<std::int64_t, std::shared_ptr<const Skeleton>> skeletons() const override {
    return copy() ? copy()->skeletons() : std::map<std::int64_t, std::shared_ptr<const Skeleton>>{};
  }
  std::optional<std::string> getData(std::int64_t clipId, const std::string& kind, int version) const override {
    return copy() ? copy()->getData(clipId, kind, version) : std::nullopt;
  }
  void putData(std::int64_t clipId, const std::string& kind, int version, const std::string& bytes) override {
    putDataMany({{clipId, kind, version, bytes}});
  }
  std::optional<Error> putDataMany(const std::vector<ClipDataRow>& rows) override;
  std::optional<Error> failure() const override { return failure_; }

 protected:
  std::optional<std::string> storeClip(const ParsedFile& r, bool replace, Stored& outcome) override;
  std::map<std::string, KnownClip> knownClips() const override;
  std::string readOnlyReason() const override {
    return "role '" + role_ +
           "' may only read this library: nothing imported (import as a role with write rights, e.g. a member of "
           "motionsketch_writer)";
  }

 private:
  // The local copy, synced on first use and after this program's own imports.
  SqliteLibrary* copy() const {
    if (!cache_.current() && sync()) return nullptr;
    return cache_.current();
  }
  std::unique_ptr<pg::Connection> c_;
  std::string role_;
  mutable pg::LocalCopy cache_;
  mutable std::optional<Error> failure_;
};

// --- import ----------------------------------------------------------------

std::map<std::string, KnownClip> PgLibrary::knownClips() const {
  std::map<std::string, KnownClip> known;
  std::vector<std::vector<std::string>> rows;
  if (!c_->exec("SELECT name, content_hash, source_path, hierarchy IS NOT NULL FROM clips", {}, &rows))
    failure_ = c_->error("cannot read the library");
  for (auto& r : rows) known[r[0]] = {std::uint64_t(std::stoll(r[1])), r[2], r[3] == "t"};
  return known;
}

std::optional<std::string> PgLibrary::storeClip(const ParsedFile& r, bool replace, Stored& outcome) {
  auto fail = [&](const std::string& what) {
    Error e = c_->error(what);
    if (c_->failure() == pg::Failure::unreachable || c_->failure() == pg::Failure::timeout)
      outcome = Stored::unreachable;
    else if (c_->failure() == pg::Failure::busy)
      outcome = Stored::busy;
    c_->exec("ROLLBACK");
    return std::optional<std::string>(r.file + ": " + e.message);
  };
  outcome = Stored::written;
  const std::string name = fileStem(r.file);
  // The state row's lock serialises writers: what is read below is what the other imports committed.
  std::optional<std::string> version;
  if (c_->exec("BEGIN"))
    version = c_->value("UPDATE library_state SET content_version = content_version + 1 RETURNING content_version");
  if (!version) return fail("cannot start writing");
  const Param changed = Param::text(*version);
  cache_.invalidate();
  bool replacing = false;
  std::vector<std::vector<std::string>> cur;
  if (!c_->exec("SELECT content_hash, source_path, hierarchy IS NOT NULL FROM clips WHERE name = $1",
                {Param::text(name)}, &cur))
    return fail("cannot read the clip");
  if (!cur.empty()) {
    const std::string& stored = cur[0][1];
    const bool sameHash = std::uint64_t(std::stoll(cur[0][0])) == r.hash;
    if (sameHash && cur[0][2] == "t") {
      c_->exec("ROLLBACK");
      outcome = Stored::unchanged;
      return std::nullopt;
    }
    if (!sameHash && stored != r.sourcePath) {
      if (!replace) {
        c_->exec("ROLLBACK");
        outcome = Stored::clash;
        return clipNameClashMessage(r.file, stored);
      }
      replacing = true;
    }
  }
  const Skeleton& sk = *r.data->skeleton;
  const std::string hierarchy = writeBvh(sk, r.data->frameTime, 0, {});
  const Param skHash = Param::integer(std::int64_t(sk.hash()));
  auto sid = c_->value("SELECT id FROM skeletons WHERE hash = $1", {skHash});
  if (!sid && c_->failure() == pg::Failure::none)
    sid = c_->value("INSERT INTO skeletons(hash, joints, hierarchy, changed) VALUES($1, $2, $3, $4) RETURNING id",
                    {skHash, Param::integer(sk.jointCount()), Param::text(hierarchy), changed});
  if (!sid) return fail("cannot store its skeleton");
  if (!c_->exec("DELETE FROM clips WHERE name = $1", {Param::text(name)}))
    return fail(replacing ? "cannot replace the old clip" : "cannot update the clip");
  const auto& ch = r.data->channels;
  auto cid = c_->value(
      "INSERT INTO clips(name, source_path, content_hash, skeleton_id, frame_time, frames, labels, channels, hierarchy,"
      " changed) VALUES($1, $2, $3, $4, $5, $6, $7, $8, $9, $10) RETURNING id",
      {Param::text(name), Param::text(r.sourcePath), Param::integer(std::int64_t(r.hash)), Param::text(*sid),
       Param::real(r.data->frameTime), Param::integer(r.data->frameCount), Param::text(nlohmann::json(r.labels).dump()),
       Param::bytes(ch.data(), ch.size() * sizeof(double)), Param::text(hierarchy), changed});
  if (!cid) return fail("cannot store");
  if (!c_->exec("INSERT INTO clip_data(clip_id, kind, version, data, changed) VALUES($1, 'positions_f32', 1, $2, $3)",
                {Param::text(*cid), Param::bytes(r.positions.data(), r.positions.size() * sizeof(float)), changed}))
    return fail("cannot store its joint positions");
  if (!c_->exec("COMMIT")) return fail("cannot commit");
  if (replacing) outcome = Stored::replaced;
  return std::nullopt;
}

// --- secondary data --------------------------------------------------------

std::optional<Error> PgLibrary::putDataMany(const std::vector<ClipDataRow>& rows) {
  if (rows.empty()) return std::nullopt;
  if (readOnly_) {
    // A reader keeps what it computed in its local copy only (the server's version is unchanged).
    dataWriteFailure_ = copy() ? copy()->putDataMany(rows) : std::nullopt;
    return dataWriteFailure_;
  }
  auto fail = [&] {
    failure_ = c_->error("cannot store secondary data");
    c_->exec("ROLLBACK");
    dataWriteFailure_ = failure_;
    return failure_;
  };
  auto version = c_->exec("BEGIN") ? c_->value(
                                         "UPDATE library_state SET content_version = content_version + 1 "
                                         "RETURNING content_version")
                                   : std::nullopt;
  if (!version) return fail();
  std::vector<std::vector<Param>> sets;
  sets.reserve(rows.size());
  for (const auto& r : rows)
    sets.push_back({Param::integer(r.clipId), Param::text(r.kind), Param::integer(r.version),
                    Param::bytes(r.bytes.data(), r.bytes.size()), Param::text(*version)});
  if (!c_->execMany("INSERT INTO clip_data(clip_id, kind, version, data, changed) SELECT $1, $2, $3, $4, $5 WHERE "
                    "EXISTS (SELECT 1 FROM clips WHERE id = $1) ON CONFLICT (clip_id, kind) DO UPDATE SET version = "
                    "EXCLUDED.version, data = EXCLUDED.data, changed = EXCLUDED.changed",
                    sets))
    return fail();
  if (!c_->exec("COMMIT")) return fail();
  // The local copy follows when nobody else wrote since it was pulled.
  cache_.applied(std::atoll(version->c_str()), rows);
  dataWriteFailure_.reset();
  return std::nullopt;
}

}  // namespace

// --- open ------------------------------------------------------------------

Expected<std::unique_ptr<Library>> openPgLibrary(const std::string& uri, LibraryMode mode) {
  const std::string where = printableLocation(uri);
  auto c = pg::Connection::connect(uri, where);
  if (!c) return c.error();
  pg::Connection& conn = **c;
  auto version = serverSchemaVersion(conn);
  if (!version) return version.error();
  if (*version == 0 && mode != LibraryMode::create) return Error{where, 0, "", noLibraryMessage(where)};
  const bool canWrite =
      conn.value(
              "SELECT has_table_privilege('clips', 'INSERT') AND has_table_privilege('clip_data', 'INSERT')"
              " AND has_table_privilege('library_state', 'UPDATE')")
          .value_or("f") == "t";
  if (*version == 0 && !canWrite && conn.failure() == pg::Failure::none) {
    // No tables yet: may this role create them?
    if (conn.value("SELECT has_schema_privilege(current_schema(), 'CREATE')").value_or("f") != "t")
      return Error{where, 0, "",
                   noLibraryMessage(where) + "; role '" + conn.value("SELECT current_user").value_or("?") +
                       "' may not create one"};
  }
  const bool readOnly = mode == LibraryMode::readOnly || (*version != 0 && !canWrite);
  if (!readOnly || *version == 0) {
    if (auto e = createOrMigrate(conn, *version)) return *e;
    version = kPgLibrarySchemaVersion;
  } else if (*version < kPgLibrarySchemaVersion) {
    return Error{where, 0, "",
                 "library schema version " + std::to_string(*version) + " cannot be read without migrating it"};
  }
  auto role = conn.value("SELECT current_user");
  auto id = conn.value("SELECT value FROM meta WHERE key = 'library_id'");
  if (!role || !id) return conn.error("cannot read the library");
  auto lib = std::make_unique<PgLibrary>(std::move(*c), where, *version, readOnly, *role, *id);
  // Commands that read get the whole library now (one bulk pull, or none when the local copy is current).
  if (mode != LibraryMode::create)
    if (auto e = lib->sync()) return *e;
  return std::unique_ptr<Library>(std::move(lib));
}

}  // namespace ms
