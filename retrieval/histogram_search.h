// Histogram search over a motion library (paper 000, section 4): the public
// API the command line and the GUI's Search tab call.
//
//   auto index = HistogramIndex::build(library, {.division = 32});  // computes and stores missing histograms
//   auto hits = index->queryByName("dataset-1_walk_normal_001", 5);   // the query clip itself left out
//   auto hits2 = index->queryByClip(takeClip, 5);                     // a clip not in the library
//   auto h = index->histograms(hits[0].clip);                         // 4 x division, for plotting
//   auto m = index->matchKeyPoses(keyPoseSymbols(posesClip, 32));     // exact key-pose match
//
// Stored secondary data (Library::putData), per clip:
//   kind "histogram8" / "histogram32", version kHistogramDataVersion: the
//   symbol sequence and the paper's occurrence histograms;
//   kind "histogram8-default" / "histogram32-default", version
//   kImprovedDataVersion: the default method's descriptor.
// Clips imported before (or by a library that does not know about them) get
// them computed on the first build() and stored.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "motion/clip.h"
#include "motion/error.h"
#include "retrieval/histogram_descriptor.h"
#include "retrieval/histogram_features.h"
#include "retrieval/histogram_scan.h"
#include "retrieval/keypose_match.h"

namespace ms {

class Library;

constexpr int kHistogramDataVersion = 2;  // 2: division points from the clip's standing pose (not the rest pose)
constexpr int kImprovedDataVersion = 2;  // bump whenever the default ImprovedSettings or layout change

struct HistogramSearchOptions {
  int division = 32;                               // 8 or 32
  HistogramMethod method = HistogramMethod::improved;
  ImprovedSettings settings;                       // only for the improved method
  // Called as clips are processed: (done, total).
  std::function<void(int, int)> progress;
};

struct HistogramHit {
  int index = 0;        // into HistogramIndex::names()
  std::string clip;
  float dissimilarity = 0;
};

// Secondary data of one clip under one division.
struct ClipHistogramData {
  int frames = 0;
  std::vector<std::uint8_t> symbols;  // frames x 4 (l_wrist, r_wrist, l_ankle, r_ankle)
  std::vector<float> occurrence;      // 4 x division, eq. 4.1
  std::vector<float> descriptor;      // the method's descriptor (layout().size floats)
  std::vector<float> mirrored;        // descriptor of the left/right mirrored motion (mirror-invariant option only)
};

// Computes the data of a clip (FK, body-local frame, symbols, histograms).
Expected<ClipHistogramData> computeClipHistograms(const Clip& clip, const HistogramSearchOptions& options);
// Same, from the clip's body-local motion (histogram_features.h) computed once
// and shared by several divisions and methods.
Expected<ClipHistogramData> computeClipHistograms(const BodyLocalMotion& motion, const HistogramSearchOptions& options);

struct SearchDataReport {
  int computed = 0;           // clips whose data was computed and stored now
  long long frames = 0;       // their frames
  std::vector<Error> skipped; // clips that cannot be symbolised (unmappable skeleton, no frames)
};

// What `library import` runs: stores the data every search reads (both
// divisions; the paper's symbols and occurrence histograms and the default
// method's descriptor) for each clip that lacks some of it. Each clip's
// body-local motion is computed once, from the world positions the import
// stored ("positions_f32", so no forward kinematics is redone), on `threads`
// threads (0 = all cores); everything is written in one transaction.
SearchDataReport storeSearchData(Library& library, int threads = 0,
                                 const std::function<void(int, int)>& progress = {});

class HistogramIndex {
 public:
  // Reads the stored histograms of every clip, computing and storing those
  // missing. Clips that cannot be symbolised are left out (see skipped());
  // only a bad option or an unreadable library is an error.
  static Expected<HistogramIndex> build(Library& library, const HistogramSearchOptions& options = {});
  // An index over clips in memory (nothing stored).
  static Expected<HistogramIndex> fromClips(const std::vector<Clip>& clips, const HistogramSearchOptions& options = {});

  // An empty index to fill with add() (e.g. from data computed elsewhere).
  explicit HistogramIndex(const HistogramSearchOptions& options = {});
  // Appends one clip; its descriptor must have layout().size floats.
  void add(std::string clipName, ClipHistogramData data);

  int size() const { return int(names_.size()); }
  const std::vector<std::string>& names() const { return names_; }
  std::optional<int> find(const std::string& clipName) const;
  const HistogramSearchOptions& options() const { return options_; }
  const DescriptorLayout& layout() const { return layout_; }
  // Clips whose histograms had to be computed (not found in the library).
  int computedCount() const { return computed_; }
  // Library clips left out of the index because their histograms could not be
  // computed (e.g. a skeleton whose wrists and ankles cannot be mapped).
  const std::vector<Error>& skipped() const { return skipped_; }

  // Ranked by dissimilarity, lowest first; `top` <= 0 = all.
  std::vector<HistogramHit> queryByIndex(int clip, int top) const;  // the clip itself left out
  Expected<std::vector<HistogramHit>> queryByName(const std::string& clipName, int top) const;
  Expected<std::vector<HistogramHit>> queryByClip(const Clip& clip, int top) const;
  // With `mirroredDescriptor` (mirror-invariant option) each target scores the
  // smaller dissimilarity of the two.
  std::vector<HistogramHit> queryByDescriptor(const float* descriptor, int top, int exclude = -1,
                                              const float* mirroredDescriptor = nullptr) const;
  float dissimilarity(int a, int b) const;

  // The four occurrence histograms (4 x division, eq. 4.1) and symbols of a clip.
  const ClipHistogramData& data(int clip) const { return data_[clip]; }
  std::optional<ClipHistogramData> histograms(const std::string& clipName) const;

  // Exact key-pose match over every clip (keypose_match.h).
  std::vector<KeyPoseMatch> matchKeyPoses(const std::vector<KeyPoseSymbols>& poses) const;

 private:
  HistogramSearchOptions options_;
  DescriptorLayout layout_;
  std::vector<std::string> names_;
  std::vector<ClipHistogramData> data_;
  std::vector<float> flat_;           // size() x layout_.size (paper method: scanned as is, eq. 4.2)
  ScanLayout scan_;                   // improved method: descriptors as bytes (histogram_scan.h)
  std::vector<std::uint8_t> bytes_;   // size() x scan_.stride
  bool quantised() const { return options_.method == HistogramMethod::improved; }
  float score(const float* q, const std::uint8_t* qb, int target) const;
  int computed_ = 0;
  std::vector<Error> skipped_;
};

}  // namespace ms
