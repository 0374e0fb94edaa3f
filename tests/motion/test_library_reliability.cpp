// Library reliability (issue 21): name clashes, schema version and foreign
// files, read-only opening, migration of schema 1, each clip's own hierarchy.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <thread>

#include "../test_util.h"
#include "motion/bvh.h"
#include "motion/bvh_layout.h"
#include "motion/file_io.h"
#include "motion/forward_kinematics.h"
#include "motion/library.h"
#include "motion/library_sqlite.h"
#include "testsupport/fixture_clips.h"

using namespace ms;
namespace fs = std::filesystem;

namespace {
const char* kBowActive = "bow-ends-0";  // the fixture bow with End Sites at 0 0 0 and another Hips OFFSET
const char* kBowNormal = "bow";         // the fixture bow (End Sites 6 to 16 cm): the same motion space

// The file of a fixture clip (testsupport/fixture_clips.h) or of kBowActive, made from the bow.
std::string shared(const std::string& stem) {
  static const std::string dir = [] {
    const fs::path d = ms::test::tempDir("reliability-clips");
    for (const auto& n : fixture::names()) fs::copy_file(fixture::fixturePath(n), d / (n + ".bvh"));
    Clip bow = fixture::clip("bow");
    auto s = std::make_shared<Skeleton>(*bow.skeleton);
    for (Joint& j : s->joints) j.endSite = {0, 0, 0};
    s->joints[0].offset = {0, 90, 3};  // replaced by the position channels: not part of the motion space
    bow.skeleton = s;
    EXPECT_FALSE(saveBvhFile(bow, (d / (std::string(kBowActive) + ".bvh")).string()));
    return d.string();
  }();
  return dir + "/" + stem + ".bvh";
}

std::string bytesOf(const fs::path& p) {
  auto t = readWholeFile(p.string());
  return t ? *t : std::string("<unreadable>");
}

void sql(const fs::path& db, const std::string& text) {
  sqlite3* h = nullptr;
  ASSERT_EQ(sqlite3_open(db.string().c_str(), &h), SQLITE_OK);
  char* err = nullptr;
  EXPECT_EQ(sqlite3_exec(h, text.c_str(), nullptr, nullptr, &err), SQLITE_OK) << (err ? err : "");
  sqlite3_free(err);
  sqlite3_close(h);
}

void expectSameHierarchy(const Skeleton& a, const Skeleton& b) {
  ASSERT_EQ(a.jointCount(), b.jointCount());
  for (int j = 0; j < a.jointCount(); ++j) {
    const Joint &x = a.joints[j], &y = b.joints[j];
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.parent, y.parent);
    EXPECT_EQ(x.channels, y.channels) << x.name;
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(x.offset[k], y.offset[k], 1e-6) << x.name;
    EXPECT_EQ(x.hasEndSite, y.hasEndSite) << x.name;
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(x.endSite[k], y.endSite[k], 1e-6) << x.name << " End Site";
  }
}
}  // namespace

TEST(LibraryReliability, AClipOfAnotherFileWithTheSameNameIsRefusedUnlessReplaceIsAsked) {
  auto dir = ms::test::tempDir("lib-clash");
  fs::create_directories(dir / "a");
  fs::create_directories(dir / "b");
  fs::copy_file(shared(kBowActive), dir / "a" / "c.bvh");
  fs::copy_file(shared("walk"), dir / "b" / "c.bvh");
  auto lib = Library::open((dir / "lib.sqlite").string());
  ASSERT_TRUE(lib.ok()) << lib.error().str();
  ASSERT_EQ((*lib)->import({(dir / "a").string()}).imported, 1);
  const int framesBefore = (*lib)->findClip("c")->frameCount;

  auto r = (*lib)->import({(dir / "b").string()});
  EXPECT_EQ(r.imported, 0);
  ASSERT_EQ(r.failed.size(), 1u);
  EXPECT_TRUE(r.failed[0].nameClash);
  EXPECT_NE(r.failed[0].error.find("already in the library"), std::string::npos) << r.failed[0].error;
  EXPECT_EQ((*lib)->findClip("c")->frameCount, framesBefore) << "the library clip was replaced silently";

  ImportOptions replace;
  replace.replace = true;
  auto r2 = (*lib)->import({(dir / "b").string()}, replace);
  EXPECT_EQ(r2.imported, 1);
  EXPECT_EQ(r2.replaced, 1);
  EXPECT_NE((*lib)->findClip("c")->frameCount, framesBefore);
  // The same file, changed, is an update and no clash.
  { std::ofstream(dir / "b" / "c.bvh", std::ios::app) << "\n"; }
  auto r3 = (*lib)->import({(dir / "b").string()});
  EXPECT_EQ(r3.imported, 1);
  EXPECT_TRUE(r3.failed.empty());
  fs::remove_all(dir);
}

TEST(LibraryReliability, NewerAndForeignFilesAreRefusedAndLeftByteForByte) {
  auto dir = ms::test::tempDir("lib-version");
  const fs::path newer = dir / "newer.sqlite", foreign = dir / "foreign.sqlite";
  { ASSERT_TRUE(Library::open(newer.string()).ok()); }
  sql(newer, "PRAGMA user_version = 99;");
  sql(foreign, "CREATE TABLE t(x); INSERT INTO t VALUES(1);");
  for (const auto& [file, words] :
       {std::pair{newer, "made by a newer motionsketch"}, std::pair{foreign, "not a motionsketch library"}}) {
    const std::string before = bytesOf(file);
    for (LibraryMode m : {LibraryMode::readOnly, LibraryMode::readWrite, LibraryMode::create}) {
      auto lib = Library::open(file.string(), m);
      ASSERT_FALSE(lib.ok()) << file;
      EXPECT_NE(lib.error().message.find(words), std::string::npos) << lib.error().str();
    }
    EXPECT_EQ(bytesOf(file), before) << file << " was changed";
  }
  fs::remove_all(dir);
}

TEST(LibraryReliability, OnlyCreateMakesALibraryOfAMissingOrEmptyFile) {
  auto dir = ms::test::tempDir("lib-create");
  const fs::path missing = dir / "typo.sqlite", empty = dir / "empty.sqlite";
  { std::ofstream(empty.string()); }
  for (LibraryMode m : {LibraryMode::readOnly, LibraryMode::readWrite}) {
    auto a = Library::open(missing.string(), m);
    ASSERT_FALSE(a.ok());
    EXPECT_EQ(a.error().message.rfind(kLibraryMissingMessage, 0), 0u) << a.error().str();
    EXPECT_FALSE(fs::exists(missing));
    auto b = Library::open(empty.string(), m);
    ASSERT_FALSE(b.ok());
    EXPECT_EQ(fs::file_size(empty), 0u);
  }
  EXPECT_FALSE(Library::open("", LibraryMode::create).ok());
  auto c = Library::open(empty.string(), LibraryMode::create);
  ASSERT_TRUE(c.ok()) << c.error().str();
  EXPECT_EQ((*c)->schemaVersion(), kLibrarySchemaVersion);
  fs::remove_all(dir);
}

TEST(LibraryReliability, ATableLackingAColumnIsAnErrorNamingIt) {
  auto dir = ms::test::tempDir("lib-column");
  const fs::path db = dir / "lib.sqlite";
  { ASSERT_TRUE(Library::open(db.string()).ok()); }
  sql(db, "ALTER TABLE clips DROP COLUMN labels;");
  for (LibraryMode m : {LibraryMode::readOnly, LibraryMode::readWrite, LibraryMode::create}) {
    auto lib = Library::open(db.string(), m);
    ASSERT_FALSE(lib.ok());
    EXPECT_NE(lib.error().message.find("lacks column 'labels'"), std::string::npos) << lib.error().str();
  }
  fs::remove_all(dir);
}

TEST(LibraryReliability, AReadOnlyOpenChangesNothingAndReadsWhileAnotherWrites) {
  auto dir = ms::test::tempDir("lib-readonly");
  const fs::path db = dir / "lib.sqlite";
  {
    auto lib = Library::open(db.string());
    ASSERT_TRUE(lib.ok());
    ASSERT_EQ((*lib)->import({shared(kBowActive)}).imported, 1);
  }
  const std::string before = bytesOf(db);
  {
    auto ro = Library::open(db.string(), LibraryMode::readOnly);
    ASSERT_TRUE(ro.ok()) << ro.error().str();
    EXPECT_TRUE((*ro)->readOnly());
    EXPECT_EQ((*ro)->info().clips, 1);
    EXPECT_EQ((*ro)->import({shared(kBowNormal)}).imported, 0);
  }
  EXPECT_EQ(bytesOf(db), before);
  // A writer holding the write lock (WAL): readers still open and read.
  sqlite3* w = nullptr;
  ASSERT_EQ(sqlite3_open(db.string().c_str(), &w), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(w, "BEGIN IMMEDIATE; INSERT INTO meta VALUES('writer', 'busy');", nullptr, nullptr, nullptr),
            SQLITE_OK);
  for (LibraryMode m : {LibraryMode::readOnly, LibraryMode::readWrite}) {
    auto r = Library::open(db.string(), m);
    ASSERT_TRUE(r.ok()) << r.error().str();
    EXPECT_EQ((*r)->info().clips, 1);
    EXPECT_TRUE((*r)->loadClip(kBowActive).ok());
  }
  sqlite3_exec(w, "ROLLBACK", nullptr, nullptr, nullptr);
  sqlite3_close(w);
  fs::remove_all(dir);
}

TEST(LibraryReliability, ASchemaOneLibraryIsReadAndMigrated) {
  auto dir = ms::test::tempDir("lib-migrate");
  const fs::path db = dir / "lib.sqlite";
  {
    auto lib = Library::open(db.string());
    ASSERT_TRUE(lib.ok());
    ASSERT_EQ((*lib)->import({shared(kBowNormal)}).imported, 1);
  }
  // As the program before schema 2 left it.
  sql(db,
      "ALTER TABLE clips DROP COLUMN hierarchy; UPDATE meta SET value='1' WHERE key='version';"
      " PRAGMA user_version = 0;");
  const std::string before = bytesOf(db);
  {
    auto ro = Library::open(db.string(), LibraryMode::readOnly);
    ASSERT_TRUE(ro.ok()) << ro.error().str();
    EXPECT_EQ((*ro)->schemaVersion(), 1);
    EXPECT_TRUE((*ro)->loadClip(kBowNormal).ok());
    EXPECT_TRUE((*ro)->clipSkeleton(kBowNormal).ok());
  }
  EXPECT_EQ(bytesOf(db), before) << "a read-only open migrated";
  auto lib = Library::open(db.string(), LibraryMode::readWrite);
  ASSERT_TRUE(lib.ok()) << lib.error().str();
  EXPECT_EQ((*lib)->schemaVersion(), 2);
  EXPECT_TRUE((*lib)->loadClip(kBowNormal).ok());
  // The unchanged file is read again once, to keep its own hierarchy.
  auto r = (*lib)->import({shared(kBowNormal)});
  EXPECT_EQ(r.imported, 1);
  auto own = (*lib)->clipSkeleton(kBowNormal);
  ASSERT_TRUE(own.ok());
  auto file = readBvhFile(shared(kBowNormal));
  ASSERT_TRUE(file.ok());
  expectSameHierarchy(**own, *file->skeleton);
  EXPECT_EQ((*lib)->import({shared(kBowNormal)}).skipped, 1);
  fs::remove_all(dir);
}

TEST(LibraryReliability, EachClipKeepsItsOwnHierarchyThroughImportExportAndReimport) {
  auto dir = ms::test::tempDir("lib-roundtrip");
  auto lib = Library::open((dir / "lib.sqlite").string());
  ASSERT_TRUE(lib.ok());
  // Imported after a clip of the same motion space with End Sites at 0 (the
  // library skeleton), the second clip's own End Sites and Hips OFFSET survive.
  ASSERT_EQ((*lib)->import({shared(kBowActive), shared(kBowNormal)}).imported, 2);
  EXPECT_EQ((*lib)->info().skeletons, 1);
  for (const char* name : {kBowActive, kBowNormal}) {
    auto file = readBvhFile(shared(name));
    ASSERT_TRUE(file.ok());
    auto loaded = (*lib)->loadClip(name);
    ASSERT_TRUE(loaded.ok());
    expectSameHierarchy(*loaded->skeleton, *file->skeleton);
    // Export and re-import: every value within the writer's 6 decimals.
    fs::create_directories(dir / "out");
    const fs::path out = dir / "out" / (std::string(name) + ".bvh");
    ASSERT_FALSE(saveBvhFile(*loaded, out.string()));
    auto back = readBvhFile(out.string());
    ASSERT_TRUE(back.ok()) << back.error().str();
    expectSameHierarchy(*back->skeleton, *file->skeleton);
    ASSERT_EQ(back->channels.size(), file->channels.size());
    Clip a = clipFromChannels(file->skeleton, file->frameTime, file->frameCount, file->channels);
    Clip b = clipFromChannels(back->skeleton, back->frameTime, back->frameCount, back->channels);
    auto pa = clipPositions(a), pb = clipPositions(b);
    ASSERT_EQ(pa.size(), pb.size());
    double worst = 0;
    for (size_t i = 0; i < pa.size(); ++i) worst = std::max(worst, double(std::abs(pa[i] - pb[i])));
    EXPECT_LT(worst, 1e-3) << name << ": joints moved (cm)";
    auto lib2 = Library::open((dir / "again.sqlite").string());
    ASSERT_TRUE(lib2.ok());
    ASSERT_EQ((*lib2)->import({out.string()}).imported, 1);
    auto again = (*lib2)->loadClip(name);
    ASSERT_TRUE(again.ok());
    expectSameHierarchy(*again->skeleton, *file->skeleton);
    EXPECT_EQ(again->frameCount, file->frameCount);
  }
  // A clip from loadAllClips (the shared skeleton) exports on its own hierarchy.
  for (const Clip& c : (*lib)->loadAllClips()) {
    auto own = (*lib)->clipSkeleton(c.name);
    ASSERT_TRUE(own.ok());
    auto file = readBvhFile(shared(c.name));
    expectSameHierarchy(*withOwnHierarchy(c, *own).skeleton, *file->skeleton);
  }
  fs::remove_all(dir);
}

TEST(LibraryReliability, StoredBlobsThatDoNotFitAreRefused) {
  const std::string h =
      "HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n}\nMOTION\n"
      "Frames: 0\nFrame Time: 0.1\n";
  std::string two(2 * 3 * sizeof(double), '\0');
  EXPECT_TRUE(decodeStoredClip(h, 0.1, 2, two, "x").ok());
  EXPECT_FALSE(decodeStoredClip(h, 0.1, 3, two, "x").ok());   // blob too short
  EXPECT_FALSE(decodeStoredClip(h, 0.1, -1, two, "x").ok());  // negative frames
  EXPECT_FALSE(decodeStoredClip(h, 0.0, 2, two, "x").ok());   // no frame time
  EXPECT_FALSE(decodeStoredClip("HIER", 0.1, 2, two, "x").ok());
  double nan = std::nan("");
  std::memcpy(two.data(), &nan, sizeof nan);
  EXPECT_FALSE(decodeStoredClip(h, 0.1, 2, two, "x").ok());
}

TEST(LibraryReliability, TwoImportsAtOnceStoreEachClipOnceAndCountHonestly) {
  auto dir = ms::test::tempDir("lib-concurrent");
  fs::create_directories(dir / "in");
  for (const char* n : {kBowActive, kBowNormal, "walk", "kick"})
    fs::copy_file(shared(n), dir / "in" / (std::string(n) + ".bvh"));
  const std::string db = (dir / "lib.sqlite").string();
  { ASSERT_TRUE(Library::open(db).ok()); }
  ImportReport a, b;
  std::thread ta([&] { a = (*Library::open(db, LibraryMode::readWrite))->import({(dir / "in").string()}); });
  std::thread tb([&] { b = (*Library::open(db, LibraryMode::readWrite))->import({(dir / "in").string()}); });
  ta.join();
  tb.join();
  EXPECT_TRUE(a.failed.empty() && b.failed.empty());
  EXPECT_EQ(a.imported + b.imported, 4) << "a clip stored twice, or lost";
  EXPECT_EQ(a.imported + a.skipped, 4);
  EXPECT_EQ(b.imported + b.skipped, 4);
  EXPECT_EQ((*Library::open(db, LibraryMode::readOnly))->info().clips, 4);
  fs::remove_all(dir);
}

TEST(LibraryReliability, SearchDataThatCannotBeStoredIsAnErrorNamingTheLibrary) {
  auto dir = ms::test::tempDir("lib-datalock");
  const fs::path db = dir / "lib.sqlite";
  auto lib = Library::open(db.string());
  ASSERT_TRUE(lib.ok()) << lib.error().str();
  ASSERT_EQ((*lib)->import({shared("walk")}).imported, 1);
  const std::int64_t id = (*lib)->findClip("walk")->id;
  auto* file = dynamic_cast<SqliteLibrary*>(lib->get());
  ASSERT_NE(file, nullptr);
  sqlite3_busy_timeout(file->handle(), 50);  // ms, not the 30 s a writer waits for another
  // Another connection holds the write lock: nothing is stored, and the error says where and why.
  sqlite3* w = nullptr;
  ASSERT_EQ(sqlite3_open(db.string().c_str(), &w), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(w, "BEGIN IMMEDIATE", nullptr, nullptr, nullptr), SQLITE_OK);
  const std::vector<ClipDataRow> rows = {{id, "test", 1, "abc"}, {id, "other", 1, "def"}};
  auto e = (*lib)->putDataMany(rows);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->file, db.string());
  EXPECT_NE(e->message.find("cannot start writing"), std::string::npos) << e->str();
  EXPECT_NE(e->message.find("locked"), std::string::npos) << e->str();
  ASSERT_TRUE((*lib)->dataWriteFailure());
  EXPECT_EQ((*lib)->dataWriteFailure()->str(), e->str());
  EXPECT_FALSE((*lib)->getData(id, "test", 1));
  sqlite3_exec(w, "ROLLBACK", nullptr, nullptr, nullptr);
  sqlite3_close(w);
  // Once the lock is gone the same rows are stored and the failure is cleared.
  EXPECT_FALSE((*lib)->putDataMany(rows));
  EXPECT_FALSE((*lib)->dataWriteFailure());
  EXPECT_EQ((*lib)->getData(id, "other", 1).value_or(""), "def");
  fs::remove_all(dir);
}
