// The same library cases on both stores: an SQLite file and a PostgreSQL
// database of the throwaway test cluster (skipped when no server runs).
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <thread>

#include "../test_util.h"
#include "motion/bvh.h"
#include "motion/forward_kinematics.h"
#include "motion/library.h"
#include "testsupport/fixture_clips.h"
#include "tests/motion/pg_test_server.h"

using namespace ms;
namespace fs = std::filesystem;

namespace {

// Our fixture clips (testsupport/fixture_clips.h); [3] has another frame count than [0].
const char* kClips[] = {"walk", "bow", "kick", "wave"};

std::string shared(const std::string& n) { return fixture::fixturePath(n); }

class Store : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    if (pg()) {
      MS_REQUIRE_PG_SERVER();
    }
    const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    std::string safe;
    for (char c : test) safe += std::isalnum(static_cast<unsigned char>(c)) ? char(std::tolower(c)) : '_';
    dir_ = ms::test::tempDir("stores-" + GetParam() + "-" + safe.substr(safe.rfind('/') + 1));
    // The server store's local copies go to this test's folder.
    setenv("MOTIONSKETCH_CACHE_DIR", (dir_ / "cache").c_str(), 1);
    dbName_ = "t_" + safe.substr(safe.rfind('/') + 1).substr(0, 40);
    location_ = pg() ? ms::test::freshPgDatabase(dbName_) : (dir_ / "lib.sqlite").string();
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  bool pg() const { return GetParam() == "postgresql"; }
  fs::path input(std::initializer_list<const char*> names) {
    fs::path in = dir_ / "in";
    fs::create_directories(in);
    for (const char* n : names)
      fs::copy_file(shared(n), in / (std::string(n) + ".bvh"), fs::copy_options::skip_existing);
    return in;
  }
  fs::path dir_;
  std::string dbName_, location_;
};

}  // namespace

TEST_P(Store, ImportIsIncrementalReadsBackAndDropsStaleData) {
  fs::path in = input({kClips[0], kClips[1], kClips[2]});
  { std::ofstream(in / "broken.bvh") << "HIERARCHY\nROOT x\n{\nOFFSET 0 0\n"; }
  auto lib = Library::open(location_);
  ASSERT_TRUE(lib.ok()) << lib.error().str();
  auto r = (*lib)->import({in.string()});
  EXPECT_EQ(r.imported, 3);
  ASSERT_EQ(r.failed.size(), 1u);
  EXPECT_NE(r.failed[0].error.find("broken.bvh:"), std::string::npos) << r.failed[0].error;
  auto again = (*lib)->import({in.string()});
  EXPECT_EQ(again.imported, 0);
  EXPECT_EQ(again.skipped, 3);
  EXPECT_EQ((*lib)->info().clips, 3);
  EXPECT_EQ((*lib)->info().skeletons, 1);

  // Stored motion decodes to the same poses as the file, from a fresh open too.
  auto fromFile = loadBvhClip(shared(kClips[2]));
  auto ro = Library::open(location_, LibraryMode::readOnly);
  ASSERT_TRUE(ro.ok()) << ro.error().str();
  for (Library* l : {lib->get(), ro->get()}) {
    auto fromLib = l->loadClip(kClips[2]);
    ASSERT_TRUE(fromLib.ok()) << fromLib.error().str();
    EXPECT_EQ(clipPositions(*fromFile), clipPositions(*fromLib));
    EXPECT_FALSE(l->loadClip("nope").ok());
    auto all = l->loadAllClips();
    ASSERT_EQ(all.size(), 3u);
    EXPECT_EQ(all[0].skeleton.get(), all[1].skeleton.get());
    auto own = l->clipSkeleton(kClips[2]);
    ASSERT_TRUE(own.ok());
    EXPECT_EQ((*own)->jointCount(), fromFile->skeleton->jointCount());
  }
  EXPECT_EQ((*ro)->info().frames, (*lib)->info().frames);

  // Secondary data round-trips, and a changed file drops it.
  auto rec = (*lib)->findClip(kClips[1]);
  ASSERT_TRUE(rec);
  (*lib)->putData(rec->id, "test", 1, std::string("a\0bc", 4));
  EXPECT_EQ((*lib)->getData(rec->id, "test", 1).value_or(""), std::string("a\0bc", 4));
  EXPECT_FALSE((*lib)->getData(rec->id, "test", 2));
  {
    auto other = Library::open(location_, LibraryMode::readOnly);  // another program sees it stored
    ASSERT_TRUE(other.ok());
    EXPECT_EQ((*other)->getData(rec->id, "test", 1).value_or(""), std::string("a\0bc", 4));
  }
  if (pg()) {
    EXPECT_EQ(*ms::test::psql("SELECT count(*) FROM clip_data WHERE kind = 'test'", dbName_), "1");
  }
  { std::ofstream(in / (std::string(kClips[1]) + ".bvh"), std::ios::app) << "\n"; }
  auto changed = (*lib)->import({in.string()});
  EXPECT_EQ(changed.imported, 1);
  EXPECT_EQ(changed.skipped, 2);
  auto rec2 = (*lib)->findClip(kClips[1]);
  ASSERT_TRUE(rec2);
  EXPECT_FALSE((*lib)->getData(rec2->id, "test", 1));
  EXPECT_EQ((*lib)->clips().size(), 3u) << "the replaced clip is still there";
  auto ro2 = Library::open(location_, LibraryMode::readOnly);
  ASSERT_TRUE(ro2.ok());
  EXPECT_EQ((*ro2)->clips().size(), 3u);
  EXPECT_EQ((*ro2)->findClip(kClips[1])->id, rec2->id);
  EXPECT_EQ((*ro2)->loadAllClips().size(), 3u);
  EXPECT_FALSE((*lib)->failure());
}

TEST_P(Store, AClipOfAnotherFileWithTheSameNameIsRefusedUnlessReplaceIsAsked) {
  fs::create_directories(dir_ / "a");
  fs::create_directories(dir_ / "b");
  fs::copy_file(shared(kClips[3]), dir_ / "a" / "c.bvh");
  fs::copy_file(shared(kClips[0]), dir_ / "b" / "c.bvh");
  auto lib = Library::open(location_);
  ASSERT_TRUE(lib.ok()) << lib.error().str();
  ASSERT_EQ((*lib)->import({(dir_ / "a").string()}).imported, 1);
  const int framesBefore = (*lib)->findClip("c")->frameCount;
  auto r = (*lib)->import({(dir_ / "b").string()});
  EXPECT_EQ(r.imported, 0);
  ASSERT_EQ(r.failed.size(), 1u);
  EXPECT_TRUE(r.failed[0].nameClash);
  EXPECT_NE(r.failed[0].error.find("already in the library"), std::string::npos) << r.failed[0].error;
  EXPECT_EQ((*lib)->findClip("c")->frameCount, framesBefore) << "the library clip was replaced silently";
  ImportOptions replace;
  replace.replace = true;
  auto r2 = (*lib)->import({(dir_ / "b").string()}, replace);
  EXPECT_EQ(r2.imported, 1);
  EXPECT_EQ(r2.replaced, 1);
  EXPECT_NE((*lib)->findClip("c")->frameCount, framesBefore);
}

TEST_P(Store, TwoImportsAtOnceStoreEachClipOnceAndCountHonestly) {
  fs::path in = input({kClips[0], kClips[1], kClips[2], kClips[3]});
  { ASSERT_TRUE(Library::open(location_).ok()); }
  ImportReport a, b;
  auto importer = [&](ImportReport& out) {
    auto l = Library::open(location_, LibraryMode::readWrite);
    if (!l) return out.failed.push_back({"open", l.error().str()});
    out = (*l)->import({in.string()});
  };
  std::thread ta(importer, std::ref(a));
  std::thread tb(importer, std::ref(b));
  ta.join();
  tb.join();
  EXPECT_TRUE(a.failed.empty() && b.failed.empty()) << (a.failed.empty() ? b : a).failed[0].error;
  EXPECT_EQ(a.imported + b.imported, 4) << "a clip stored twice, or lost";
  EXPECT_EQ(a.imported + a.skipped, 4);
  EXPECT_EQ(b.imported + b.skipped, 4);
  auto ro = Library::open(location_, LibraryMode::readOnly);
  ASSERT_TRUE(ro.ok()) << ro.error().str();
  EXPECT_EQ((*ro)->info().clips, 4);
  EXPECT_EQ((*ro)->clips().size(), 4u);
}

TEST_P(Store, OnlyCreateMakesALibraryAndAReadOnlyOpenCannotImport) {
  for (LibraryMode m : {LibraryMode::readOnly, LibraryMode::readWrite}) {
    auto l = Library::open(location_, m);
    ASSERT_FALSE(l.ok());
    EXPECT_EQ(l.error().message.rfind("no motionsketch library", 0), 0u) << l.error().str();
  }
  { ASSERT_TRUE(Library::open(location_, LibraryMode::create).ok()); }
  auto ro = Library::open(location_, LibraryMode::readOnly);
  ASSERT_TRUE(ro.ok()) << ro.error().str();
  EXPECT_TRUE((*ro)->readOnly());
  EXPECT_EQ((*ro)->info().clips, 0);
  auto r = (*ro)->import({input({kClips[0]}).string()});
  EXPECT_EQ(r.imported, 0);
  ASSERT_EQ(r.failed.size(), 1u);
  EXPECT_EQ((*Library::open(location_, LibraryMode::readOnly))->info().clips, 0);
}

INSTANTIATE_TEST_SUITE_P(Both, Store, ::testing::Values("sqlite", "postgresql"), [](const auto& i) { return i.param; });

// --- the server store only -------------------------------------------------

using ServerStore = Store;

TEST_P(ServerStore, AReaderRoleCannotImportAndNoPasswordIsEverShown) {
  fs::path in = input({kClips[0], kClips[1]});
  {
    auto lib = Library::open(location_);
    ASSERT_TRUE(lib.ok()) << lib.error().str();
    ASSERT_EQ((*lib)->import({in.string()}).imported, 2);
  }
  ms::test::psql(
      "DROP ROLE IF EXISTS ms_test_reader; DROP ROLE IF EXISTS ms_test_writer; "
      "CREATE ROLE ms_test_reader LOGIN PASSWORD 'r3ader-Secret' IN ROLE motionsketch_reader; "
      "CREATE ROLE ms_test_writer LOGIN PASSWORD 'wr1ter-Secret' IN ROLE motionsketch_writer",
      dbName_);
  const std::string readerUri = ms::test::pgTcpUri(dbName_, "ms_test_reader", "r3ader-Secret");
  auto reader = Library::open(readerUri, LibraryMode::create);  // what `library import` asks for
  ASSERT_TRUE(reader.ok()) << reader.error().str();
  EXPECT_TRUE((*reader)->readOnly());
  EXPECT_EQ((*reader)->path().find("r3ader-Secret"), std::string::npos) << (*reader)->path();
  EXPECT_NE((*reader)->path().find("ms_test_reader@127.0.0.1"), std::string::npos) << (*reader)->path();
  EXPECT_EQ((*reader)->loadAllClips().size(), 2u) << "a reader reads";
  fs::path more = dir_ / "more";
  fs::create_directories(more);
  fs::copy_file(shared(kClips[2]), more / (std::string(kClips[2]) + ".bvh"));
  auto r = (*reader)->import({more.string()});
  EXPECT_EQ(r.imported, 0);
  ASSERT_EQ(r.failed.size(), 1u);
  EXPECT_NE(r.failed[0].error.find("may only read"), std::string::npos) << r.failed[0].error;
  EXPECT_EQ(*ms::test::psql("SELECT count(*) FROM clips", dbName_), "2");

  auto writer = Library::open(ms::test::pgTcpUri(dbName_, "ms_test_writer", "wr1ter-Secret"), LibraryMode::create);
  ASSERT_TRUE(writer.ok()) << writer.error().str();
  EXPECT_FALSE((*writer)->readOnly());
  EXPECT_EQ((*writer)->import({more.string()}).imported, 1);
  EXPECT_EQ(*ms::test::psql("SELECT count(*) FROM clips", dbName_), "3");

  // A wrong password, in the URI or as a query parameter: refused, and not repeated.
  for (const std::string& bad : {ms::test::pgTcpUri(dbName_, "ms_test_reader", "Wrong-Pass"),
                                 ms::test::pgTcpUri(dbName_, "ms_test_reader", "") + "?password=Wrong-Pass"}) {
    auto denied = Library::open(bad, LibraryMode::readOnly);
    ASSERT_FALSE(denied.ok());
    EXPECT_EQ(denied.error().str().find("Wrong-Pass"), std::string::npos) << denied.error().str();
    EXPECT_NE(denied.error().str().find("password authentication failed"), std::string::npos) << denied.error().str();
  }
}

TEST_P(ServerStore, TheLocalCopyIsPulledOnlyWhenTheLibraryChanged) {
  fs::path in = input({kClips[0], kClips[1]});
  {
    auto lib = Library::open(location_);
    ASSERT_TRUE(lib.ok()) << lib.error().str();
    ASSERT_EQ((*lib)->import({in.string()}).imported, 2);
  }
  auto copyInode = [&] {
    for (auto& e : fs::directory_iterator(dir_ / "cache"))
      if (e.path().extension() == ".sqlite") {
        struct stat st {};
        ::stat(e.path().c_str(), &st);
        return (long long)st.st_ino;
      }
    return -1LL;
  };
  long long first = -1;
  {
    auto ro = Library::open(location_, LibraryMode::readOnly);
    ASSERT_TRUE(ro.ok()) << ro.error().str();
    EXPECT_EQ((*ro)->clips().size(), 2u);
    first = copyInode();
    ASSERT_NE(first, -1) << "no local copy in the cache folder";
  }
  {
    auto ro = Library::open(location_, LibraryMode::readOnly);
    ASSERT_TRUE(ro.ok());
    EXPECT_EQ((*ro)->clips().size(), 2u);
    EXPECT_EQ(copyInode(), first) << "an unchanged library was pulled again";
  }
  input({kClips[2]});
  { ASSERT_EQ((*Library::open(location_))->import({(dir_ / "in").string()}).imported, 1); }
  auto ro = Library::open(location_, LibraryMode::readOnly);
  ASSERT_TRUE(ro.ok());
  EXPECT_EQ((*ro)->clips().size(), 3u) << "a changed library was read from a stale copy";
  EXPECT_EQ(copyInode(), first) << "the copy was pulled whole again instead of the changed rows only";
  auto c = (*ro)->loadClip(kClips[2]);
  ASSERT_TRUE(c.ok()) << c.error().str();
  EXPECT_EQ(clipPositions(*c), clipPositions(*loadBvhClip(shared(kClips[2]))));
}

TEST_P(ServerStore, NewerForeignAndUnreachableServersAreClearErrors) {
  { ASSERT_TRUE(Library::open(location_).ok()); }
  ms::test::psql("UPDATE meta SET value = '99' WHERE key = 'schema_version'", dbName_);
  auto newer = Library::open(location_, LibraryMode::readWrite);
  ASSERT_FALSE(newer.ok());
  EXPECT_NE(newer.error().message.find("made by a newer motionsketch"), std::string::npos) << newer.error().str();
  EXPECT_EQ(*ms::test::psql("SELECT value FROM meta WHERE key = 'schema_version'", dbName_), "99") << "left as it was";

  ms::test::psql("DROP TABLE meta CASCADE; CREATE TABLE meta(k text)", dbName_);
  auto foreign = Library::open(location_, LibraryMode::create);
  ASSERT_FALSE(foreign.ok());
  EXPECT_NE(foreign.error().message.find("not a motionsketch library"), std::string::npos) << foreign.error().str();

  // Nobody listens on this port (the test cluster's port + 1 is not its own).
  std::string closed = ms::test::pgTcpUri(dbName_, "ms_test_reader", "pw");
  const std::string port = ms::test::pgFile("port");
  closed.replace(closed.find(":" + port + "/"), port.size() + 1, ":" + std::to_string(std::stoi(port) + 1));
  auto gone = Library::open(closed, LibraryMode::readOnly);
  ASSERT_FALSE(gone.ok());
  EXPECT_EQ(gone.error().message.rfind("the library server is unreachable", 0), 0u) << gone.error().str();
  EXPECT_EQ(gone.error().str().find(":pw@"), std::string::npos) << gone.error().str();

  auto malformed = Library::open("postgresql://[::1/db", LibraryMode::readOnly);
  ASSERT_FALSE(malformed.ok());
  EXPECT_NE(malformed.error().message.find("not a valid PostgreSQL connection URI"), std::string::npos)
      << malformed.error().str();
}

TEST_P(ServerStore, AServerThatGoesAwayMidSessionStopsTheImportWithAClearError) {
  auto lib = Library::open(location_);
  ASSERT_TRUE(lib.ok()) << lib.error().str();
  ASSERT_EQ((*lib)->import({input({kClips[0]}).string()}).imported, 1);
  // The server ends this program's session (as a restart or a failover would).
  ms::test::psql("SELECT pg_terminate_backend(pid) FROM pg_stat_activity WHERE datname = '" + dbName_ +
                     "' AND application_name = 'motionsketch'",
                 "postgres");
  fs::path more = dir_ / "more";
  fs::create_directories(more);
  fs::copy_file(shared(kClips[1]), more / (std::string(kClips[1]) + ".bvh"));
  fs::copy_file(shared(kClips[2]), more / (std::string(kClips[2]) + ".bvh"));
  auto r = (*lib)->import({more.string()});
  EXPECT_TRUE(r.unreachable);
  EXPECT_EQ(r.imported, 0);
  ASSERT_FALSE(r.failed.empty());
  EXPECT_NE(r.failed.back().error.find("the library server is unreachable"), std::string::npos)
      << r.failed.back().error;
  EXPECT_EQ(r.failed.size(), 2u) << "the import went on after the server had gone";
  (*lib)->info();
  ASSERT_TRUE((*lib)->failure());
  EXPECT_EQ((*lib)->failure()->message.rfind("the library server is unreachable", 0), 0u) << (*lib)->failure()->str();
  EXPECT_EQ(*ms::test::psql("SELECT count(*) FROM clips", dbName_), "1");
}

INSTANTIATE_TEST_SUITE_P(Server, ServerStore, ::testing::Values("postgresql"), [](const auto& i) { return i.param; });

TEST(LibraryLocation, ServerURIsArePrintedWithoutTheirPassword) {
  EXPECT_TRUE(isServerLocation("postgresql://h/db"));
  EXPECT_TRUE(isServerLocation("postgres://h/db"));
  EXPECT_FALSE(isServerLocation("/home/a/postgresql://x"));
  EXPECT_EQ(printableLocation("postgresql://ann:s3cret@db.studio:5432/motion"),
            "postgresql://ann@db.studio:5432/motion");
  EXPECT_EQ(printableLocation("postgresql://ann:p%40ss@h/m?sslmode=require&password=x&application_name=a"),
            "postgresql://ann@h/m?sslmode=require&application_name=a");
  EXPECT_EQ(printableLocation("postgresql:///m?host=%2Ftmp%2Fs&Password=x"), "postgresql:///m?host=%2Ftmp%2Fs");
  EXPECT_EQ(printableLocation("postgresql://ann@h"), "postgresql://ann@h");
  EXPECT_EQ(printableLocation("lib.sqlite"), "lib.sqlite");
}
