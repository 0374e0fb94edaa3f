#include "retrieval/histogram_search.h"

#include <algorithm>
#include <atomic>
#include <cstring>
#include <map>
#include <thread>

#include "motion/joint_roles.h"
#include "motion/library.h"
#include "retrieval/histogram_quantise.h"

namespace ms {

namespace {

std::string symbolsKind(int division) { return "histogram" + std::to_string(division); }
std::string improvedKind(int division) { return "histogram" + std::to_string(division) + "-default"; }

// "histogramN" v1 blob: uint32 frames, frames x 4 symbol bytes, 4 x N float32 occurrence histograms.
std::string encodeSymbols(const ClipHistogramData& d) {
  std::string b(4 + d.symbols.size() + d.occurrence.size() * 4, '\0');
  std::uint32_t n = std::uint32_t(d.frames);
  std::memcpy(b.data(), &n, 4);
  std::memcpy(b.data() + 4, d.symbols.data(), d.symbols.size());
  std::memcpy(b.data() + 4 + d.symbols.size(), d.occurrence.data(), d.occurrence.size() * 4);
  return b;
}
bool decodeSymbols(const std::string& b, int division, ClipHistogramData& d) {
  if (b.size() < 4) return false;
  std::uint32_t n;
  std::memcpy(&n, b.data(), 4);
  size_t sym = size_t(n) * 4, occ = size_t(4) * division;
  if (b.size() != 4 + sym + occ * 4) return false;
  d.frames = int(n);
  d.symbols.assign(b.begin() + 4, b.begin() + 4 + sym);
  d.occurrence.resize(occ);
  std::memcpy(d.occurrence.data(), b.data() + 4 + sym, occ * 4);
  return true;
}
// "histogramN-default" blob: float32 descriptor.
std::string encodeFloats(const std::vector<float>& v) {
  return std::string(reinterpret_cast<const char*>(v.data()), v.size() * 4);
}
bool decodeFloats(const std::string& b, int size, std::vector<float>& v) {
  if (b.size() != size_t(size) * 4) return false;
  v.resize(size);
  std::memcpy(v.data(), b.data(), b.size());
  return true;
}

Error badDivision() { return Error{"", 0, "division", "must be 8 or 32"}; }

}  // namespace

Expected<ClipHistogramData> computeClipHistograms(const BodyLocalMotion& m, const HistogramSearchOptions& o) {
  if (o.division != 8 && o.division != 32) return badDivision();
  if (m.frameCount <= 0) return Error{"", 0, "frames", "clip has no frames"};
  ClipHistogramData d;
  d.frames = m.frameCount;
  d.symbols = symbolSequence(m, o.division);
  d.occurrence = occurrenceHistograms(d.symbols.data(), d.frames, o.division);
  d.descriptor =
      o.method == HistogramMethod::paper ? d.occurrence : improvedDescriptor(m, d.symbols, o.division, o.settings);
  if (o.method == HistogramMethod::improved && o.settings.mirrorInvariant)
    d.mirrored = improvedDescriptor(mirrored(m), o.division, o.settings);
  return d;
}

Expected<ClipHistogramData> computeClipHistograms(const Clip& clip, const HistogramSearchOptions& o) {
  if (o.division != 8 && o.division != 32) return badDivision();
  if (clip.frameCount <= 0) return Error{clip.name, 0, "frames", "clip has no frames"};
  auto m = bodyLocalMotion(clip);
  if (!m) return m.error();
  return computeClipHistograms(*m, o);
}

SearchDataReport storeSearchData(Library& library, int threads, const std::function<void(int, int)>& progress) {
  SearchDataReport report;
  constexpr int kDivisions[] = {32, 8};
  auto has = [&](std::int64_t id) {
    for (int division : kDivisions)
      if (!library.getData(id, symbolsKind(division), kHistogramDataVersion) ||
          !library.getData(id, improvedKind(division), kImprovedDataVersion))
        return false;
    return true;
  };
  std::vector<std::int64_t> missingIds;
  for (const auto& r : library.clips())
    if (!has(r.id)) missingIds.push_back(r.id);
  if (missingIds.empty()) return report;

  // The clips' skeletons (parsed once each) and the world positions stored
  // at import; the motion itself is decoded (and FK redone) only for a clip
  // whose stored positions are missing or do not fit.
  struct Job {
    std::int64_t id;
    Clip clip;  // name, skeleton, frame time and count; translations/rotations only if decoded
    std::string positions;
    std::vector<ClipDataRow> rows;
    std::optional<Error> error;
  };
  std::vector<Job> jobs;
  {
    auto skels = library.skeletons();
    std::sort(missingIds.begin(), missingIds.end());
    for (const auto& r : library.clips()) {
      if (!std::binary_search(missingIds.begin(), missingIds.end(), r.id)) continue;
      Job j{r.id, {}, library.getData(r.id, "positions_f32", 1).value_or(std::string()), {}, {}};
      j.clip.name = r.name;
      j.clip.skeleton = skels[r.skeletonId];
      j.clip.frameTime = r.frameTime;
      j.clip.frameCount = r.frameCount;
      size_t expected = size_t(r.frameCount) * j.clip.jointCount() * 3 * sizeof(float);
      if (!j.clip.skeleton || j.positions.size() != expected) {
        auto full = library.loadClip(r.name);
        if (full) j.clip = std::move(*full);
        else j.error = full.error();
        j.positions.clear();
      }
      jobs.push_back(std::move(j));
    }
  }

  std::map<const Skeleton*, Expected<JointRoles>> rolesOf;
  for (const auto& j : jobs)
    if (j.clip.skeleton && !rolesOf.count(j.clip.skeleton.get()))
      rolesOf.emplace(j.clip.skeleton.get(), mapJointRoles(*j.clip.skeleton));

  auto work = [&](Job& j) {
    if (j.error) return;
    if (j.clip.frameCount <= 0 || !j.clip.skeleton) {
      j.error = Error{j.clip.name, 0, "frames", "clip has no frames"};
      return;
    }
    const auto& roles = rolesOf.at(j.clip.skeleton.get());
    if (!roles) {
      Error e = roles.error();
      e.file = j.clip.name;
      j.error = e;
      return;
    }
    std::span<const float> world(reinterpret_cast<const float*>(j.positions.data()), j.positions.size() / 4);
    BodyLocalMotion m = bodyLocalMotion(j.clip, *roles, world);
    for (int division : kDivisions) {
      HistogramSearchOptions o;  // the default method: its descriptor and the paper's symbols and histograms
      o.division = division;
      auto d = computeClipHistograms(m, o);
      if (!d) {
        j.error = d.error();
        j.error->file = j.clip.name;
        return;
      }
      j.rows.push_back({j.id, symbolsKind(division), kHistogramDataVersion, encodeSymbols(*d)});
      j.rows.push_back({j.id, improvedKind(division), kImprovedDataVersion, encodeFloats(d->descriptor)});
    }
    j.positions.clear();
  };
  if (threads <= 0) threads = int(std::max(1u, std::thread::hardware_concurrency()));
  threads = std::min<int>(threads, int(jobs.size()));
  std::atomic<int> next{0}, done{0};
  auto loop = [&] {
    for (int i; (i = next++) < int(jobs.size());) {
      work(jobs[i]);
      int d = ++done;
      if (progress && threads == 1) progress(d, int(jobs.size()));
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(loop);
  loop();
  for (auto& t : pool) t.join();
  if (progress && threads > 1) progress(int(jobs.size()), int(jobs.size()));

  std::vector<ClipDataRow> rows;
  for (auto& j : jobs) {
    if (j.error) {
      report.skipped.push_back(*j.error);
      continue;
    }
    ++report.computed;
    report.frames += j.clip.frameCount;
    for (auto& r : j.rows) rows.push_back(std::move(r));
  }
  library.putDataMany(rows);
  return report;
}

static DescriptorLayout layoutFor(const HistogramSearchOptions& o) {
  return o.method == HistogramMethod::paper ? paperLayout(o.division) : improvedLayout(o.division, o.settings);
}

HistogramIndex::HistogramIndex(const HistogramSearchOptions& o)
    : options_(o), layout_(layoutFor(o)), scan_(scanLayout(layout_)) {}

void HistogramIndex::add(std::string name, ClipHistogramData d) {
  d.descriptor.resize(layout_.size, 0.f);
  flat_.insert(flat_.end(), d.descriptor.begin(), d.descriptor.end());
  if (quantised()) {
    bytes_.resize(bytes_.size() + scan_.stride);
    quantiseDescriptor(d.descriptor.data(), layout_, scan_, &bytes_[bytes_.size() - scan_.stride]);
  }
  names_.push_back(std::move(name));
  data_.push_back(std::move(d));
}

Expected<HistogramIndex> HistogramIndex::build(Library& library, const HistogramSearchOptions& o) {
  if (o.division != 8 && o.division != 32) return badDivision();
  HistogramIndex ix(o);
  const bool storeImproved = o.method == HistogramMethod::improved && o.settings == ImprovedSettings{};
  auto records = library.clips();
  std::vector<ClipDataRow> rows;  // computed now, written in one transaction
  int done = 0;
  for (const auto& r : records) {
    ClipHistogramData d;
    bool haveSymbols = false, haveDescriptor = false;
    if (auto b = library.getData(r.id, symbolsKind(o.division), kHistogramDataVersion))
      haveSymbols = decodeSymbols(*b, o.division, d);
    if (haveSymbols && o.method == HistogramMethod::paper) {
      d.descriptor = d.occurrence;
      haveDescriptor = true;
    } else if (haveSymbols && storeImproved) {
      if (auto b = library.getData(r.id, improvedKind(o.division), kImprovedDataVersion))
        haveDescriptor = decodeFloats(*b, ix.layout_.size, d.descriptor);
    }
    if (!haveSymbols || !haveDescriptor) {
      auto clip = library.loadClip(r.name);
      auto c = clip ? computeClipHistograms(*clip, o) : Expected<ClipHistogramData>(clip.error());
      if (!c) {
        Error e = c.error();
        if (e.file.empty()) e.file = r.name;
        ix.skipped_.push_back(e);
        if (o.progress) o.progress(++done, int(records.size()));
        continue;
      }
      d = std::move(*c);
      rows.push_back({r.id, symbolsKind(o.division), kHistogramDataVersion, encodeSymbols(d)});
      if (storeImproved)
        rows.push_back({r.id, improvedKind(o.division), kImprovedDataVersion, encodeFloats(d.descriptor)});
      ++ix.computed_;
    }
    ix.add(r.name, std::move(d));
    if (o.progress) o.progress(++done, int(records.size()));
  }
  library.putDataMany(rows);
  return ix;
}

Expected<HistogramIndex> HistogramIndex::fromClips(const std::vector<Clip>& clips, const HistogramSearchOptions& o) {
  if (o.division != 8 && o.division != 32) return badDivision();
  HistogramIndex ix(o);
  for (const auto& c : clips) {
    auto d = computeClipHistograms(c, o);
    if (!d) return d.error();
    ix.add(c.name, std::move(*d));
    ++ix.computed_;
    if (o.progress) o.progress(ix.size(), int(clips.size()));
  }
  return ix;
}

std::optional<int> HistogramIndex::find(const std::string& name) const {
  for (int i = 0; i < size(); ++i)
    if (names_[i] == name) return i;
  return std::nullopt;
}

// Dissimilarity of query q (floats; qb = the same as bytes for the improved method) to a target.
float HistogramIndex::score(const float* q, const std::uint8_t* qb, int t) const {
  if (quantised()) return scanDissimilarity(qb, &bytes_[size_t(t) * scan_.stride], scan_);
  return ms::dissimilarity(q, &flat_[size_t(t) * layout_.size], layout_);
}

float HistogramIndex::dissimilarity(int a, int b) const {
  const std::uint8_t* ab = quantised() ? &bytes_[size_t(a) * scan_.stride] : nullptr;
  float e = score(&flat_[size_t(a) * layout_.size], ab, b);
  if (!data_[a].mirrored.empty()) {
    std::vector<std::uint8_t> mb(scan_.stride);
    if (quantised()) quantiseDescriptor(data_[a].mirrored.data(), layout_, scan_, mb.data());
    e = std::min(e, score(data_[a].mirrored.data(), mb.data(), b));
  }
  return e;
}

std::vector<HistogramHit> HistogramIndex::queryByDescriptor(const float* q, int top, int exclude,
                                                            const float* qMirrored) const {
  std::vector<std::uint8_t> qb, mb;
  if (quantised()) {
    qb.resize(scan_.stride);
    quantiseDescriptor(q, layout_, scan_, qb.data());
    if (qMirrored) {
      mb.resize(scan_.stride);
      quantiseDescriptor(qMirrored, layout_, scan_, mb.data());
    }
  }
  // (score, index) pairs; with a top-k the k best so far are kept as a
  // max-heap whose top bounds the scan of the next targets.
  std::vector<std::pair<float, int>> best;
  const size_t k = top <= 0 ? size_t(size()) : size_t(top);
  best.reserve(std::min(k, size_t(size())) + 1);
  for (int i = 0; i < size(); ++i) {
    if (i == exclude) continue;
    float bound = best.size() == k ? best.front().first : 3.4e38f;
    float e = quantised() ? scanDissimilarity(qb.data(), &bytes_[size_t(i) * scan_.stride], scan_, bound)
                          : score(q, qb.data(), i);
    if (qMirrored) e = std::min(e, score(qMirrored, mb.data(), i));
    if (best.size() < k) {
      best.push_back({e, i});
      std::push_heap(best.begin(), best.end());
    } else if (e < best.front().first) {  // equal score: the earlier clip stays
      std::pop_heap(best.begin(), best.end());
      best.back() = {e, i};
      std::push_heap(best.begin(), best.end());
    }
  }
  std::sort_heap(best.begin(), best.end());
  std::vector<HistogramHit> hits;
  hits.reserve(best.size());
  for (const auto& [e, i] : best) hits.push_back({i, names_[i], e});
  return hits;
}

std::vector<HistogramHit> HistogramIndex::queryByIndex(int clip, int top) const {
  const auto& m = data_[clip].mirrored;
  return queryByDescriptor(&flat_[size_t(clip) * layout_.size], top, clip, m.empty() ? nullptr : m.data());
}

Expected<std::vector<HistogramHit>> HistogramIndex::queryByName(const std::string& name, int top) const {
  auto i = find(name);
  if (!i) return Error{"", 0, "query", "no clip named '" + name + "' in the index"};
  return queryByIndex(*i, top);
}

Expected<std::vector<HistogramHit>> HistogramIndex::queryByClip(const Clip& clip, int top) const {
  auto d = computeClipHistograms(clip, options_);
  if (!d) return d.error();
  return queryByDescriptor(d->descriptor.data(), top, find(clip.name).value_or(-1),
                           d->mirrored.empty() ? nullptr : d->mirrored.data());
}

std::optional<ClipHistogramData> HistogramIndex::histograms(const std::string& name) const {
  auto i = find(name);
  if (!i) return std::nullopt;
  return data_[*i];
}

std::vector<KeyPoseMatch> HistogramIndex::matchKeyPoses(const std::vector<KeyPoseSymbols>& poses) const {
  std::vector<KeyPoseMatch> out;
  for (int i = 0; i < size(); ++i) {
    auto frames = matchKeyPoseSequence(data_[i].symbols.data(), data_[i].frames, poses);
    if (!frames.empty()) out.push_back({i, names_[i], std::move(frames)});
  }
  return out;
}

}  // namespace ms
