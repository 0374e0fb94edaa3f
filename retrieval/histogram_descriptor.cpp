#include "retrieval/histogram_descriptor.h"

#include <cmath>

#include "retrieval/histogram_quantise.h"

namespace ms {

namespace {
constexpr int kComVelocityBins = 1 + 8 * 3;   // still, then 3 speeds x 8 headings
constexpr int kComVerticalBins = 6;           // down/still/up, turning right/none/left
constexpr int kJointVelocityBins = 1 + 6 * 2;  // still, then 2 speeds x 6 axis directions
constexpr int kTransitionBins = 7;            // unchanged, then -x +x -y +y -z +z
constexpr int kTrunkBins = 5 * 3;             // pitch (back, upright, 3 forward) x roll (right, none, left)
constexpr int kReachBins = 5 * 2;             // height (5) x horizontal reach (near, far)

void addBlock(DescriptorLayout& l, std::string name, int size, float weight) {
  if (weight <= 0) return;
  l.blocks.push_back({std::move(name), l.size, size, weight});
  l.size += size;
  l.weightSum += weight;
}

const DescriptorBlock* findBlock(const DescriptorLayout& l, const std::string& name) {
  for (const auto& b : l.blocks)
    if (b.name == name) return &b;
  return nullptr;
}

// Adds the symbols of frames [first, last) to 4 histograms at out (4 x division), normalised.
void spatialHistograms(const std::vector<std::uint8_t>& sym, int first, int last, int division, float* out) {
  int n = std::max(1, last - first);
  for (int f = first; f < last; ++f)
    for (int i = 0; i < kFeatureJointCount; ++i) out[i * division + sym[size_t(f) * kFeatureJointCount + i]] += 1.f / n;
}

int headingSector(float x, float z) {
  double a = std::atan2(double(x), double(z));  // 0 = forward, +pi/2 = to the left
  int s = int(std::floor((a + M_PI / 8) / (M_PI / 4)));
  return ((s % 8) + 8) % 8;
}

void normaliseSqrt(float* h, int n) {
  double sum = 0;
  for (int i = 0; i < n; ++i) sum += h[i];
  if (sum <= 0) return;
  for (int i = 0; i < n; ++i) h[i] = float(std::sqrt(h[i] / sum));
}

SubspaceCell cellOf(const BodyLocalMotion& m, int f, int i, int division) {
  const float* p = m.joint(f, i);
  if (division == 8) return {p[0] >= 0 ? 1 : 0, p[1] >= 0 ? 1 : 0, p[2] >= 0 ? 1 : 0};
  return subspaceCell(p[0], p[1], p[2], m.division);
}
}  // namespace

const DescriptorLayout& paperLayout(int division) {
  static const DescriptorLayout l8 = [] {
    DescriptorLayout l;
    for (int i = 0; i < kFeatureJointCount; ++i) addBlock(l, featureJointName(i), 8, 1);
    return l;
  }();
  static const DescriptorLayout l32 = [] {
    DescriptorLayout l;
    for (int i = 0; i < kFeatureJointCount; ++i) addBlock(l, featureJointName(i), 32, 1);
    return l;
  }();
  return division == 8 ? l8 : l32;
}

DescriptorLayout improvedLayout(int division, const ImprovedSettings& s) {
  DescriptorLayout l;
  for (int i = 0; i < kFeatureJointCount; ++i) addBlock(l, featureJointName(i), division, s.spatialWeight);
  for (int h = 0; h < 2; ++h)
    for (int i = 0; i < kFeatureJointCount; ++i)
      addBlock(l, std::string(featureJointName(i)) + "@" + std::to_string(h + 1) + "/2", division, s.pyramidWeight / 2);
  addBlock(l, "com_velocity", kComVelocityBins, s.comVelocityWeight);
  addBlock(l, "com_vertical_turning", kComVerticalBins, s.comVerticalWeight);
  for (int i = 0; i < kFeatureJointCount; ++i)
    addBlock(l, std::string(featureJointName(i)) + "_velocity", kJointVelocityBins, s.jointVelocityWeight);
  for (int i = 0; i < kFeatureJointCount; ++i)
    addBlock(l, std::string(featureJointName(i)) + "_transitions", kTransitionBins, s.transitionWeight);
  addBlock(l, "trunk_lean", kTrunkBins, s.trunkWeight);
  addBlock(l, "l_wrist_reach", kReachBins, s.reachWeight / 2);
  addBlock(l, "r_wrist_reach", kReachBins, s.reachWeight / 2);
  return l;
}

std::vector<float> occurrenceHistograms(const std::uint8_t* symbols, int frames, int division) {
  std::vector<float> h(size_t(kFeatureJointCount) * division, 0.f);
  if (frames <= 0) return h;
  for (int f = 0; f < frames; ++f)  // eq. 4.1: count(i, j)
    for (int i = 0; i < kFeatureJointCount; ++i) h[i * division + symbols[size_t(f) * kFeatureJointCount + i]] += 1.f;
  for (float& v : h) v /= float(frames);  // ... / N
  return h;
}

std::vector<float> paperDescriptor(const BodyLocalMotion& m, int division) {
  auto sym = symbolSequence(m, division);
  return occurrenceHistograms(sym.data(), m.frameCount, division);
}

std::vector<float> improvedDescriptor(const BodyLocalMotion& m, int division, const ImprovedSettings& s) {
  return improvedDescriptor(m, symbolSequence(m, division), division, s);
}

std::vector<float> improvedDescriptor(const BodyLocalMotion& m, const std::vector<std::uint8_t>& sym, int division,
                                      const ImprovedSettings& s) {
  DescriptorLayout l = improvedLayout(division, s);
  std::vector<float> d(l.size, 0.f);
  const int n = m.frameCount;
  if (n == 0) return d;
  if (auto* b = findBlock(l, featureJointName(0))) spatialHistograms(sym, 0, n, division, &d[b->offset]);
  if (auto* b = findBlock(l, std::string(featureJointName(0)) + "@1/2")) {
    spatialHistograms(sym, 0, (n + 1) / 2, division, &d[b->offset]);
    auto* b2 = findBlock(l, std::string(featureJointName(0)) + "@2/2");
    spatialHistograms(sym, n / 2, n, division, &d[b2->offset]);
  }
  const float leg = float(m.legLength);
  if (auto* b = findBlock(l, "com_velocity")) {
    for (int f = 0; f < n; ++f) {
      float vx = m.comVelocity[f * 3] / leg, vz = m.comVelocity[f * 3 + 2] / leg;
      float speed = std::sqrt(vx * vx + vz * vz);  // leg lengths per second
      int bin = speed < 0.25f ? 0 : 1 + (speed < 2.f ? 0 : (speed < 4.f ? 1 : 2)) * 8 + headingSector(vx, vz);
      d[b->offset + bin] += 1;
    }
  }
  if (auto* b = findBlock(l, "com_vertical_turning")) {
    for (int f = 0; f < n; ++f) {
      float vy = m.comVelocity[f * 3 + 1] / leg, w = m.turnRate[f];
      d[b->offset + (vy < -0.3f ? 0 : (vy > 0.3f ? 2 : 1))] += 1;
      d[b->offset + 3 + (w < -0.5f ? 0 : (w > 0.5f ? 2 : 1))] += 1;
    }
  }
  for (int i = 0; i < kFeatureJointCount; ++i) {
    auto* b = findBlock(l, std::string(featureJointName(i)) + "_velocity");
    if (!b) break;
    for (int f = 0; f < n; ++f) {
      int a = std::max(0, f - 1), c = std::min(n - 1, f + 1);
      if (a == c) {
        d[b->offset] += 1;
        continue;
      }
      const float *pa = m.joint(a, i), *pc = m.joint(c, i);
      float k = float(m.fps) / float(c - a) / leg;
      float v[3] = {(pc[0] - pa[0]) * k, (pc[1] - pa[1]) * k, (pc[2] - pa[2]) * k};
      float speed = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
      if (speed < 0.5f) {
        d[b->offset] += 1;
        continue;
      }
      int axis = 0;
      for (int q = 1; q < 3; ++q)
        if (std::fabs(v[q]) > std::fabs(v[axis])) axis = q;
      int dir = axis * 2 + (v[axis] > 0 ? 1 : 0);
      d[b->offset + 1 + (speed < 2.f ? 0 : 1) * 6 + dir] += 1;
    }
  }
  for (int i = 0; i < kFeatureJointCount; ++i) {
    auto* b = findBlock(l, std::string(featureJointName(i)) + "_transitions");
    if (!b) break;
    for (int f = 1; f < n; ++f) {
      SubspaceCell p = cellOf(m, f - 1, i, division), q = cellOf(m, f, i, division);
      bool moved = false;
      int dp[3] = {q.x - p.x, q.y - p.y, q.z - p.z};
      for (int a = 0; a < 3; ++a)
        if (dp[a] != 0) {
          d[b->offset + 1 + a * 2 + (dp[a] > 0 ? 1 : 0)] += 1;
          moved = true;
        }
      if (!moved) d[b->offset] += 1;
    }
  }
  if (auto* b = findBlock(l, "trunk_lean")) {
    constexpr float deg = float(M_PI / 180);
    for (int f = 0; f < n; ++f) {
      float p = m.trunkPitch[f], r = m.trunkRoll[f];
      int pb = p < -10 * deg ? 0 : (p < 10 * deg ? 1 : (p < 30 * deg ? 2 : (p < 55 * deg ? 3 : 4)));
      int rb = r < -10 * deg ? 0 : (r < 10 * deg ? 1 : 2);
      d[b->offset + pb * 3 + rb] += 1;
    }
  }
  for (int side = 0; side < 2; ++side) {
    auto* b = findBlock(l, side == 0 ? "l_wrist_reach" : "r_wrist_reach");
    if (!b) break;
    const float arm = float(m.armLength);
    for (int f = 0; f < n; ++f) {
      const float *w = m.joint(f, side), *sh = m.joint(f, kTrackedShoulderL + side);
      float h = (w[1] - sh[1]) / arm, dx = w[0] - sh[0], dz = w[2] - sh[2];
      float reach = std::sqrt(dx * dx + dz * dz) / arm;
      int hb = h < -0.8f ? 0 : (h < -0.4f ? 1 : (h < 0.f ? 2 : (h < 0.4f ? 3 : 4)));
      d[b->offset + hb * 2 + (reach < 0.5f ? 0 : 1)] += 1;
    }
  }
  for (const auto& b : l.blocks) normaliseSqrt(&d[b.offset], b.size);
  return d;
}

float dissimilarity(const float* q, const float* t, const DescriptorLayout& layout) {
  float total = 0;
  for (const auto& b : layout.blocks) {
    float s = 0;
    for (int j = 0; j < b.size; ++j) {
      float e = q[b.offset + j] - t[b.offset + j];
      s += e * e;
    }
    total += b.weight * std::sqrt(s);
  }
  return total / layout.weightSum;  // eq. 4.2 when every weight is 1: (1/M) sum_i ||Q(i) - T(i)||
}

}  // namespace ms
