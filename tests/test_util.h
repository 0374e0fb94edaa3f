// Shared helpers for the tests: where the shared data is, temp folders.
#pragma once

#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace ms::test {

// The shared folder is MS_SHARED_DIR from the build, or the MS_SHARED_DIR
// environment variable when set (MS_SHARED_DIR=/tmp/empty runs what needs no shared data).
inline std::string sharedDir() {
  const char* env = std::getenv("MS_SHARED_DIR");
  return env && *env ? std::string(env) : std::string(MS_SHARED_DIR);
}
inline std::string sharedDataDir() { return sharedDir() + "/data/bandai-namco-1/data"; }
inline bool haveSharedData() { return std::filesystem::is_directory(sharedDataDir()); }

#define MS_REQUIRE_SHARED_DATA()                                                    \
  if (!::ms::test::haveSharedData())                                                \
  GTEST_SKIP() << "shared motion data not found at " << ::ms::test::sharedDataDir() \
               << " (the ../shared folder beside the checkout); skipping a test that needs real clips"

inline std::filesystem::path tempDir(const std::string& name) {
  auto p = std::filesystem::temp_directory_path() / ("motionsketch-test-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p;
}

}  // namespace ms::test
