// The real Bandai Namco clips loaded once per test process, shared by the
// retrieval tests that need the library (call after MS_REQUIRE_SHARED_DATA).
#pragma once

#include <optional>
#include <vector>

#include "motion/library.h"
#include "retrieval/sketch_retrieval.h"
#include "tests/test_util.h"

namespace ms::test {

struct SharedLibrary {
  std::vector<Clip> clips;
  JointRoles roles;
  // The retriever over every clip, built on first use.
  const SketchRetriever& retriever() const {
    if (!retriever_) retriever_ = SketchRetriever::build(clips);
    return *retriever_;
  }
  mutable std::optional<SketchRetriever> retriever_;
};

inline const SharedLibrary& sharedLibrary() {
  static SharedLibrary* s = [] {
    auto* out = new SharedLibrary;
    auto lib = Library::open(":memory:");
    (*lib)->import({sharedDataDir()});
    out->clips = (*lib)->loadAllClips();
    out->roles = *mapJointRoles(*out->clips[0].skeleton);
    return out;
  }();
  return *s;
}

}  // namespace ms::test
