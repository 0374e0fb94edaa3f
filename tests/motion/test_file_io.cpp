// Output files (issue 21): atomic, refusing what is not a regular file,
// writing through symlinks; reads bounded by a size limit.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "../test_util.h"
#include "motion/file_io.h"

using namespace ms;
namespace fs = std::filesystem;

TEST(FileIo, DevicesFifosAndFoldersAreRefusedAndLeftAlone) {
  auto dir = ms::test::tempDir("fileio-refuse");
  ASSERT_EQ(::mkfifo((dir / "fifo").c_str(), 0644), 0);
  fs::create_directories(dir / "folder");
  for (const std::string p :
       {std::string("/dev/full"), std::string("/dev/null"), (dir / "fifo").string(), (dir / "folder").string()}) {
    struct stat before;
    ASSERT_EQ(::lstat(p.c_str(), &before), 0) << p;
    auto e = writeFileAtomic(p, "data");
    ASSERT_TRUE(e.has_value()) << p << " was replaced";
    EXPECT_NE(e->message.find("not a regular file"), std::string::npos) << e->str();
    struct stat after;
    ASSERT_EQ(::lstat(p.c_str(), &after), 0);
    EXPECT_EQ(before.st_mode, after.st_mode) << p;
    EXPECT_EQ(before.st_ino, after.st_ino) << p;
    EXPECT_TRUE(writeFileAtomicWith(p, [](const std::string&) { return std::optional<Error>(); }).has_value());
  }
  // Nothing left beside them.
  int entries = 0;
  for (auto& e : fs::directory_iterator(dir))
    entries += !e.path().filename().string().starts_with("fifo") && e.path().filename() != "folder";
  EXPECT_EQ(entries, 0);
  fs::remove_all(dir);
}

TEST(FileIo, ASymlinkIsWrittenThroughToItsTarget) {
  auto dir = ms::test::tempDir("fileio-link");
  fs::create_directories(dir / "real");
  { std::ofstream(dir / "real" / "take.bvh") << "old"; }
  ::chmod((dir / "real" / "take.bvh").c_str(), 0600);
  fs::create_symlink("real/take.bvh", dir / "link.bvh");
  ASSERT_FALSE(writeFileAtomic((dir / "link.bvh").string(), "new"));
  EXPECT_TRUE(fs::is_symlink(dir / "link.bvh"));
  EXPECT_EQ(*readWholeFile((dir / "real" / "take.bvh").string()), "new");
  EXPECT_EQ(fs::status(dir / "real" / "take.bvh").permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write);
  // A dangling link creates its target.
  fs::create_symlink("real/new.bvh", dir / "dangling.bvh");
  ASSERT_FALSE(writeFileAtomic((dir / "dangling.bvh").string(), "x"));
  EXPECT_TRUE(fs::is_symlink(dir / "dangling.bvh"));
  EXPECT_EQ(*readWholeFile((dir / "real" / "new.bvh").string()), "x");
  // A link to a device is refused.
  fs::create_symlink("/dev/full", dir / "full.bvh");
  EXPECT_TRUE(writeFileAtomic((dir / "full.bvh").string(), "x").has_value());
  fs::remove_all(dir);
}

TEST(FileIo, ReadsStopAtTheirLimit) {
  auto dir = ms::test::tempDir("fileio-limit");
  { std::ofstream(dir / "big") << std::string(1000, 'x'); }
  EXPECT_TRUE(readWholeFile((dir / "big").string(), 1000).ok());
  auto e = readWholeFile((dir / "big").string(), 999);
  ASSERT_FALSE(e.ok());
  EXPECT_NE(e.error().message.find("limit"), std::string::npos);
  EXPECT_FALSE(readWholeFile(dir.string()).ok());
  fs::remove_all(dir);
}
