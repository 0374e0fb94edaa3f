#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "../test_util.h"
#include "motion/bvh.h"
#include "motion/forward_kinematics.h"
#include "motion/library.h"
#include "testsupport/fixture_clips.h"

using namespace ms;
namespace fs = std::filesystem;

TEST(Library, ImportIsIncrementalAndReportsFailures) {
  auto dir = ms::test::tempDir("lib");
  fs::create_directories(dir / "in" / "sub");
  const char* names[] = {"walk", "bow", "kick"};
  for (int i = 0; i < 3; ++i)
    fs::copy_file(fixture::fixturePath(names[i]),
                  dir / "in" / (i == 2 ? "sub" : "") / (std::string(names[i]) + ".bvh"));
  { std::ofstream(dir / "in" / "broken.bvh") << "HIERARCHY\nROOT x\n{\nOFFSET 0 0\n"; }
  auto lib = Library::open((dir / "lib.sqlite").string());
  ASSERT_TRUE(lib.ok()) << lib.error().str();
  auto r = (*lib)->import({(dir / "in").string()});
  EXPECT_EQ(r.imported, 3);
  EXPECT_EQ(r.skipped, 0);
  ASSERT_EQ(r.failed.size(), 1u);
  EXPECT_NE(r.failed[0].error.find("broken.bvh:"), std::string::npos) << r.failed[0].error;
  auto again = (*lib)->import({(dir / "in").string()});
  EXPECT_EQ(again.imported, 0);
  EXPECT_EQ(again.skipped, 3);
  auto info = (*lib)->info();
  EXPECT_EQ(info.clips, 3);
  EXPECT_EQ(info.skeletons, 1);

  // Stored motion decodes to the same poses as the file.
  auto fromFile = loadBvhClip(fixture::fixturePath("kick"));
  auto fromLib = (*lib)->loadClip("kick");
  ASSERT_TRUE(fromLib.ok());
  EXPECT_EQ(fromLib->frameCount, fromFile->frameCount);
  auto a = clipPositions(*fromFile), b = clipPositions(*fromLib);
  EXPECT_EQ(a, b);
  EXPECT_FALSE((*lib)->loadClip("nope").ok());
  auto all = (*lib)->loadAllClips();
  ASSERT_EQ(all.size(), 3u);
  EXPECT_EQ(all[0].skeleton.get(), all[1].skeleton.get());

  // A changed file is re-imported and its secondary data dropped.
  auto rec = (*lib)->findClip("bow");
  ASSERT_TRUE(rec);
  (*lib)->putData(rec->id, "test", 1, "abc");
  EXPECT_EQ((*lib)->getData(rec->id, "test", 1).value_or(""), "abc");
  EXPECT_FALSE((*lib)->getData(rec->id, "test", 2));
  { std::ofstream(dir / "in" / "bow.bvh", std::ios::app) << "\n"; }
  auto changed = (*lib)->import({(dir / "in").string()});
  EXPECT_EQ(changed.imported, 1);
  EXPECT_EQ(changed.skipped, 2);
  auto rec2 = (*lib)->findClip("bow");
  EXPECT_FALSE((*lib)->getData(rec2->id, "test", 1));
  fs::remove_all(dir);
}

TEST(Library, RejectsForeignFiles) {
  auto dir = ms::test::tempDir("foreign");
  { std::ofstream(dir / "x.sqlite") << "this is not a database at all, just text that is long enough........"; }
  auto lib = Library::open((dir / "x.sqlite").string());
  EXPECT_FALSE(lib.ok());
  fs::remove_all(dir);
}
