#include "retrieval/histogram_search.h"

#include <algorithm>
#include <cstring>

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

Expected<ClipHistogramData> computeClipHistograms(const Clip& clip, const HistogramSearchOptions& o) {
  if (o.division != 8 && o.division != 32) return badDivision();
  if (clip.frameCount <= 0) return Error{clip.name, 0, "frames", "clip has no frames"};
  auto m = bodyLocalMotion(clip);
  if (!m) return m.error();
  ClipHistogramData d;
  d.frames = m->frameCount;
  d.symbols = symbolSequence(*m, o.division);
  d.occurrence = occurrenceHistograms(d.symbols.data(), d.frames, o.division);
  d.descriptor = o.method == HistogramMethod::paper ? d.occurrence : improvedDescriptor(*m, o.division, o.settings);
  if (o.method == HistogramMethod::improved && o.settings.mirrorInvariant)
    d.mirrored = improvedDescriptor(mirrored(*m), o.division, o.settings);
  return d;
}

void HistogramIndex::finish() {
  flat_.resize(size_t(size()) * layout_.size);
  for (int i = 0; i < size(); ++i)
    std::copy(data_[i].descriptor.begin(), data_[i].descriptor.end(), flat_.begin() + size_t(i) * layout_.size);
}

static DescriptorLayout layoutFor(const HistogramSearchOptions& o) {
  return o.method == HistogramMethod::paper ? paperLayout(o.division) : improvedLayout(o.division, o.settings);
}

Expected<HistogramIndex> HistogramIndex::build(Library& library, const HistogramSearchOptions& o) {
  if (o.division != 8 && o.division != 32) return badDivision();
  HistogramIndex ix;
  ix.options_ = o;
  ix.layout_ = layoutFor(o);
  const bool storeImproved = o.method == HistogramMethod::improved && o.settings == ImprovedSettings{};
  auto records = library.clips();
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
      if (!clip) return clip.error();
      auto c = computeClipHistograms(*clip, o);
      if (!c) {
        Error e = c.error();
        if (e.file.empty()) e.file = r.name;
        return e;
      }
      d = std::move(*c);
      library.putData(r.id, symbolsKind(o.division), kHistogramDataVersion, encodeSymbols(d));
      if (storeImproved) library.putData(r.id, improvedKind(o.division), kImprovedDataVersion, encodeFloats(d.descriptor));
      ++ix.computed_;
    }
    ix.names_.push_back(r.name);
    ix.data_.push_back(std::move(d));
    if (o.progress) o.progress(++done, int(records.size()));
  }
  ix.finish();
  return ix;
}

Expected<HistogramIndex> HistogramIndex::fromClips(const std::vector<Clip>& clips, const HistogramSearchOptions& o) {
  if (o.division != 8 && o.division != 32) return badDivision();
  HistogramIndex ix;
  ix.options_ = o;
  ix.layout_ = layoutFor(o);
  for (const auto& c : clips) {
    auto d = computeClipHistograms(c, o);
    if (!d) return d.error();
    ix.names_.push_back(c.name);
    ix.data_.push_back(std::move(*d));
    ++ix.computed_;
    if (o.progress) o.progress(ix.size(), int(clips.size()));
  }
  ix.finish();
  return ix;
}

std::optional<int> HistogramIndex::find(const std::string& name) const {
  for (int i = 0; i < size(); ++i)
    if (names_[i] == name) return i;
  return std::nullopt;
}

float HistogramIndex::dissimilarity(int a, int b) const {
  float e = ms::dissimilarity(&flat_[size_t(a) * layout_.size], &flat_[size_t(b) * layout_.size], layout_);
  if (!data_[a].mirrored.empty())
    e = std::min(e, ms::dissimilarity(data_[a].mirrored.data(), &flat_[size_t(b) * layout_.size], layout_));
  return e;
}

std::vector<HistogramHit> HistogramIndex::queryByDescriptor(const float* q, int top, int exclude,
                                                            const float* qMirrored) const {
  std::vector<HistogramHit> hits;
  hits.reserve(size());
  for (int i = 0; i < size(); ++i) {
    if (i == exclude) continue;
    const float* t = &flat_[size_t(i) * layout_.size];
    float e = ms::dissimilarity(q, t, layout_);
    if (qMirrored) e = std::min(e, ms::dissimilarity(qMirrored, t, layout_));
    hits.push_back({i, {}, e});
  }
  auto less = [](const HistogramHit& a, const HistogramHit& b) {
    return a.dissimilarity < b.dissimilarity || (a.dissimilarity == b.dissimilarity && a.index < b.index);
  };
  size_t k = top <= 0 ? hits.size() : std::min(hits.size(), size_t(top));
  std::partial_sort(hits.begin(), hits.begin() + k, hits.end(), less);
  hits.resize(k);
  for (auto& h : hits) h.clip = names_[h.index];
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
