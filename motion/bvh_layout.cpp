// Sections: names; own hierarchy; common layout (fold roots, then channels
// and offsets); save.
#include "motion/bvh_layout.h"

#include <algorithm>
#include <cmath>

#include "motion/bvh.h"
#include "motion/file_io.h"

namespace ms {

Expected<BvhLayout> bvhLayoutFromName(const std::string& name) {
  if (name == "source") return BvhLayout::source;
  if (name == "common") return BvhLayout::common;
  return Error{"", 0, "--bvh-layout", "unknown '" + name + "' (source or common)"};
}

Clip withOwnHierarchy(const Clip& clip, std::shared_ptr<const Skeleton> own) {
  if (!own || !clip.skeleton || own->jointCount() != clip.skeleton->jointCount() ||
      own->hash() != clip.skeleton->hash())
    return clip;
  Clip out = clip;
  // Joints without position channels use their rest offset as translation:
  // the own hierarchy's (equal by the hash); those with them keep theirs.
  out.skeleton = std::move(own);
  return out;
}

namespace {

bool translationMoves(const Clip& c, int j) {
  const Vec3 t0 = c.translation(0, j);
  for (int f = 1; f < c.frameCount; ++f)
    if (length(c.translation(f, j) - t0) > 1e-6) return true;
  return false;
}

// Drops root r, its single child taking its world transform in every frame.
Clip foldRoot(const Clip& c, int r, int child) {
  const Skeleton& s = *c.skeleton;
  const int J = s.jointCount();
  auto sk = std::make_shared<Skeleton>();
  std::vector<int> newIndex(J, -1);
  for (int j = 0; j < J; ++j) {
    if (j == r) continue;
    newIndex[j] = sk->jointCount();
    Joint jt = s.joints[j];
    jt.parent = jt.parent == r ? -1 : jt.parent >= 0 ? newIndex[jt.parent] : -1;
    if (j == child) {
      // Its channels become a root's: positions first.
      std::vector<Channel> ch = {Channel::Xposition, Channel::Yposition, Channel::Zposition};
      for (Channel k : jt.channels)
        if (isRotation(k)) ch.push_back(k);
      jt.channels = ch;
    }
    sk->joints.push_back(std::move(jt));
  }
  Clip out;
  out.name = c.name;
  out.labels = c.labels;
  out.frameTime = c.frameTime;
  out.frameCount = c.frameCount;
  out.skeleton = sk;
  const int N = J - 1;
  out.translations.resize(size_t(c.frameCount) * N);
  out.rotations.resize(size_t(c.frameCount) * N);
  for (int f = 0; f < c.frameCount; ++f) {
    for (int j = 0; j < J; ++j) {
      if (j == r) continue;
      Vec3 t = c.translation(f, j);
      Quat q = c.rotation(f, j);
      if (j == child) {
        t = c.translation(f, r) + rotate(c.rotation(f, r), t);
        q = normalized(c.rotation(f, r) * q);
      }
      out.translations[size_t(f) * N + newIndex[j]] = t;
      out.rotations[size_t(f) * N + newIndex[j]] = q;
    }
  }
  return out;
}

std::vector<Channel> rotationOrder(const Joint& j) {
  std::vector<Channel> rot;
  for (Channel k : j.channels)
    if (isRotation(k)) rot.push_back(k);
  if (rot.size() == 3) return rot;
  return {Channel::Zrotation, Channel::Xrotation, Channel::Yrotation};
}

}  // namespace

CommonLayoutResult commonLayoutClip(const Clip& clip) {
  CommonLayoutResult res;
  Clip c = clip;
  for (bool folded = true; folded && c.frameCount > 0;) {
    folded = false;
    const Skeleton& s = *c.skeleton;
    for (int r = 0; r < s.jointCount() && !folded; ++r) {
      if (s.joints[r].parent >= 0) continue;
      int child = -1, children = 0;
      for (int j = 0; j < s.jointCount(); ++j)
        if (s.joints[j].parent == r) child = j, ++children;
      if (children == 1 && translationMoves(c, child)) {
        res.foldedRoots.push_back(s.joints[r].name);
        c = foldRoot(c, r, child);
        folded = true;
      }
    }
  }
  const Skeleton& s = *c.skeleton;
  const int J = s.jointCount();
  auto sk = std::make_shared<Skeleton>(s);
  for (int j = 0; j < J; ++j) {
    Joint& jt = sk->joints[j];
    std::vector<Channel> rot = rotationOrder(s.joints[j]);
    if (jt.parent < 0) {
      jt.channels = {Channel::Xposition, Channel::Yposition, Channel::Zposition};
      jt.channels.insert(jt.channels.end(), rot.begin(), rot.end());
      jt.offset = {0, 0, 0};
    } else {
      jt.channels = rot;
      Vec3 mean{0, 0, 0};
      for (int f = 0; f < c.frameCount; ++f) mean = mean + c.translation(f, j);
      if (c.frameCount > 0) jt.offset = mean * (1.0 / c.frameCount);
      for (int f = 0; f < c.frameCount; ++f)
        res.maxTranslationMiss = std::max(res.maxTranslationMiss, length(c.translation(f, j) - jt.offset));
    }
  }
  Clip out = c;
  out.skeleton = sk;
  for (int f = 0; f < c.frameCount; ++f)
    for (int j = 0; j < J; ++j)
      if (sk->joints[j].parent >= 0) out.translation(f, j) = sk->joints[j].offset;
  res.clip = std::move(out);
  return res;
}

std::optional<Error> saveBvhFileAs(const Clip& clip, const std::string& path, BvhLayout layout) {
  if (layout == BvhLayout::common) return writeFileAtomic(path, writeBvh(commonLayoutClip(clip).clip));
  return writeFileAtomic(path, writeBvh(clip));
}

}  // namespace ms
