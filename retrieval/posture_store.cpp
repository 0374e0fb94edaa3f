#include "retrieval/posture_store.h"

#include <algorithm>
#include <cmath>
#include <thread>

#include "motion/forward_kinematics.h"

namespace ms {

std::size_t PostureStore::featureBytes() const {
  std::size_t b = root.size() * sizeof(float) + (alpha.size() + beta.size()) * sizeof(float);
  for (const auto& row : canonical) b += row.size() * sizeof(std::int16_t);
  return b;
}

int PostureStore::clipOfFrame(int frame) const {
  auto it = std::upper_bound(clips.begin(), clips.end(), frame,
                             [](int f, const StoredClip& c) { return f < c.firstFrame; });
  return int(it - clips.begin()) - 1;
}

Quat PostureStore::fromCanonical(int frame) const { return rotationY(-beta[frame]); }

Vec3 PostureStore::pelvisNormal(int frame) const {
  return rotate(rotationY(-beta[frame]) * rotationX(alpha[frame]), {0, 0, 1});
}

Vec3 PostureStore::worldJoint(int frame, int joint) const {
  if (joint == 0) return rootPosition(frame);
  return rootPosition(frame) + rotate(fromCanonical(frame), canonicalJoint(frame, joint));
}

bool appendPostureStore(PostureStore& into, const PostureStore& part) {
  if (into.frames == 0 && into.clips.empty()) {
    into = part;
    return true;
  }
  if (into.quantum != part.quantum || into.pivot != part.pivot) return false;
  const size_t old = size_t(into.frames);
  for (int r = 0; r < kCanonicalRows; ++r) {
    auto& row = into.canonical[r];
    row.resize(old);
    row.insert(row.end(), part.canonical[r].begin(), part.canonical[r].end());  // keeps the padding at the end
  }
  into.root.insert(into.root.end(), part.root.begin(), part.root.end());
  into.alpha.insert(into.alpha.end(), part.alpha.begin(), part.alpha.end());
  into.beta.insert(into.beta.end(), part.beta.begin(), part.beta.end());
  for (StoredClip c : part.clips) {
    c.firstFrame += into.frames;
    into.clips.push_back(std::move(c));
  }
  into.skipped.insert(into.skipped.end(), part.skipped.begin(), part.skipped.end());
  into.frames += part.frames;
  return true;
}

namespace {

struct ClipWork {
  const Clip* clip;
  JointRoles roles;
  int firstFrame;
};

bool hasBothToes(const JointRoles& roles) { return roles.has(SketchJoint::l_toe) && roles.has(SketchJoint::r_toe); }

// World positions of the 16 posture joints and the two toes of every frame
// of a clip (kSketchJointCount a frame); without both toes, the ankles in
// their place.
std::vector<Vec3> postureJointPositions(const Clip& clip, const JointRoles& roles) {
  std::vector<float> all = clipPositions(clip);
  const int J = clip.jointCount();
  std::array<int, kSketchJointCount> source = roles.joint;
  if (!hasBothToes(roles)) {
    source[int(SketchJoint::l_toe)] = roles[SketchJoint::l_ankle];
    source[int(SketchJoint::r_toe)] = roles[SketchJoint::r_ankle];
  }
  std::vector<Vec3> out(size_t(clip.frameCount) * kSketchJointCount);
  for (int f = 0; f < clip.frameCount; ++f)
    for (int j = 0; j < kSketchJointCount; ++j) {
      const float* p = &all[(size_t(f) * J + source[j]) * 3];
      out[size_t(f) * kSketchJointCount + j] = {p[0], p[1], p[2]};
    }
  return out;
}

}  // namespace

PostureStore buildPostureStore(std::span<const Clip> clips, const PostureStoreOptions& options) {
  PostureStore s;
  s.pivot = options.pivot;
  std::vector<ClipWork> work;
  int frames = 0;
  for (const Clip& c : clips) {
    if (!c.skeleton || c.frameCount <= 0) continue;
    auto roles = mapJointRoles(*c.skeleton);
    if (!roles) {
      s.skipped.push_back(c.name + ": " + roles.error().message);
      continue;
    }
    work.push_back({&c, *roles, frames});
    StoredClip sc;
    sc.name = c.name, sc.firstFrame = frames, sc.frameCount = c.frameCount, sc.frameTime = c.frameTime;
    sc.hasToes = hasBothToes(*roles);
    s.clips.push_back(sc);
    frames += c.frameCount;
  }
  s.frames = frames;
  if (options.progressTotal) options.progressTotal->fetch_add(frames, std::memory_order_relaxed);
  s.canonical.assign(kCanonicalRows, std::vector<std::int16_t>(size_t(frames) + kStorePadding));
  s.root.assign(size_t(frames) * 3, 0.f);
  s.alpha.assign(size_t(frames), 0.f);
  s.beta.assign(size_t(frames), 0.f);

  // Quantum from the longest chain a joint can reach from the root (the sum
  // of every posture bone of the skeleton, with a margin): no pose overflows.
  double reach = 1;
  for (const ClipWork& cw : work) {
    double sum = 0;
    for (double l : restBoneLengths(*cw.clip->skeleton, cw.roles)) sum += l;
    reach = std::max(reach, 1.5 * sum);
  }
  s.quantum = float(reach / 32000.0);
  const double inv = 1.0 / s.quantum;
  const SketchJoint pivotJoint = options.pivot == PelvisPivot::root ? SketchJoint::root : SketchJoint::spine;
  auto runClip = [&](size_t w) {
    const ClipWork& cw = work[w];
    std::vector<Vec3> pos = postureJointPositions(*cw.clip, cw.roles);
    StoredClip& sc = s.clips[w];
    std::array<double, 15> lengthSum{};
    const auto& bones = sketchBones();
    for (int f = 0; f < cw.clip->frameCount; ++f) {
      const Vec3* p = &pos[size_t(f) * kSketchJointCount];
      Vec3 n = pelvisNormal(p[int(pivotJoint)], p[int(SketchJoint::l_hip)], p[int(SketchJoint::r_hip)]);
      if (length(n) == 0) n = {0, 0, 1};
      NormalAngles a = normalAngles(n);
      Quat toHeading = rotationY(a.beta);  // heading only: the normal's horizontal direction onto +Z
      const int g = cw.firstFrame + f;
      s.alpha[g] = float(a.alpha), s.beta[g] = float(a.beta);
      for (int k = 0; k < 3; ++k) s.root[size_t(g) * 3 + k] = float(p[0][k]);
      for (int j = 1; j < kSketchJointCount; ++j) {
        Vec3 c = rotate(toHeading, p[j] - p[0]);
        for (int k = 0; k < 3; ++k)
          s.canonical[(j - 1) * 3 + k][g] = std::int16_t(std::clamp<long>(std::lround(c[k] * inv), -32767, 32767));
      }
      for (int b = 0; b < 15; ++b) lengthSum[b] += length(p[int(bones[b].second)] - p[int(bones[b].first)]);
    }
    for (int b = 0; b < 15; ++b) sc.boneLengths[b] = float(lengthSum[b] / cw.clip->frameCount);
    if (options.progressDone) options.progressDone->fetch_add(cw.clip->frameCount, std::memory_order_relaxed);
  };
  const int threads = std::max(1, options.threads);
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t)
    pool.emplace_back([&, t] {
      for (size_t w = t; w < work.size(); w += threads) runClip(w);
    });
  for (auto& th : pool) th.join();
  return s;
}

}  // namespace ms
