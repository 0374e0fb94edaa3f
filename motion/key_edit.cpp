#include "motion/key_edit.h"

#include <algorithm>

#include "motion/forward_kinematics.h"

namespace ms {

namespace {
// Every per-key array of a track with its row length, for inserting and
// erasing a key's rows together.
template <typename F>
void forEachKeyArray(KeyPoseTrack& t, F&& f) {
  const size_t J = size_t(t.jointCount());
  f(t.translations, J);
  f(t.rotations, J);
  f(t.planted, size_t(2));
  f(t.rotationTangents, J);
  f(t.translationTangents, J);
  f(t.rotationInTangents, J);
  f(t.translationInTangents, J);
  f(t.limbTangents, size_t(kLimbCount * 2));
}

template <typename T>
void eraseRow(std::vector<T>& v, size_t row, size_t width) {
  if (v.size() < (row + 1) * width) return;  // an optional array the track does not carry
  v.erase(v.begin() + std::ptrdiff_t(row * width), v.begin() + std::ptrdiff_t((row + 1) * width));
}
template <typename T>
void insertRow(std::vector<T>& v, size_t row, const T* values, size_t width) {
  v.insert(v.begin() + std::ptrdiff_t(row * width), values, values + width);
}
}  // namespace

std::vector<Vec3> keyWorldPositions(const KeyPoseTrack& t, int key) {
  std::vector<Vec3> out(size_t(t.jointCount()));
  if (key < 0 || key >= t.keyCount()) return {};
  poseWorldPositions(*t.skeleton, t.keyTranslations(key), t.keyRotations(key), out.data());
  return out;
}

int limbEndingAt(const FootRig& rig, int joint) {
  for (int l = 0; l < kLimbCount; ++l)
    if (rig.limb(l).valid() && rig.limb(l).end == joint) return l;
  return -1;
}

bool isDraggableJoint(const FootRig* rig, int bodyRoot, int joint) {
  if (joint < 0) return false;
  return joint == bodyRoot || (rig && limbEndingAt(*rig, joint) >= 0);
}

std::optional<double> dragKeyJoint(KeyPoseTrack& t, int key, int joint, Vec3 target, const FootRig* rig, int bodyRoot) {
  if (key < 0 || key >= t.keyCount() || joint < 0 || joint >= t.jointCount()) return std::nullopt;
  if (!isDraggableJoint(rig, bodyRoot, joint)) return std::nullopt;
  const Skeleton& sk = *t.skeleton;
  Vec3* T = t.keyTranslations(key);
  Quat* R = t.keyRotations(key);
  std::vector<Vec3> world(size_t(t.jointCount()));
  std::vector<Quat> worldR(size_t(t.jointCount()));
  poseWorldPositions(sk, T, R, world.data(), worldR.data());
  if (joint == bodyRoot) {
    const int parent = sk.joints[joint].parent;
    const Quat parentR = parent >= 0 ? worldR[size_t(parent)] : Quat{};
    T[joint] = T[joint] + rotate(conjugate(parentR), target - world[size_t(joint)]);
    return 0.0;
  }
  const TwoBoneChain& chain = rig->limb(limbEndingAt(*rig, joint));
  if (sk.joints[chain.middle].parent != chain.upper || sk.joints[chain.end].parent != chain.middle)
    return std::nullopt;  // not a plain two-bone chain in this skeleton
  const Quat endWorld = worldR[size_t(joint)];
  return solveTwoBoneIk(sk, chain, T, R, target, &endWorld);
}

int insertKey(KeyPoseTrack& t, const Clip& motion, int frame, std::span<const std::uint8_t> planted,
              const FootRig* rig) {
  if (frame < 0 || frame >= t.frameCount || frame >= motion.frameCount || keyAtFrame(t, frame) >= 0) return -1;
  if (motion.jointCount() != t.jointCount()) return -1;
  const size_t J = size_t(t.jointCount());
  const size_t at = size_t(std::lower_bound(t.frames.begin(), t.frames.end(), frame) - t.frames.begin());
  // The new key's values, row by row, in forEachKeyArray's order.
  std::vector<Vec3> rotOut, traOut, rotIn, traIn, limbs;
  if (!t.rotationInTangents.empty())
    clipSideTangents(motion, rotOut, traOut, rotIn, traIn);
  else if (!t.rotationTangents.empty())
    clipTangents(motion, rotOut, traOut);
  if (!t.limbTangents.empty() && rig) limbs = clipLimbTangents(motion, *rig);
  const std::uint8_t flags[2] = {
      planted.size() >= size_t(frame) * 2 + 2 ? planted[size_t(frame) * 2] : std::uint8_t(0),
      planted.size() >= size_t(frame) * 2 + 2 ? planted[size_t(frame) * 2 + 1] : std::uint8_t(0)};
  const std::vector<Vec3> zeroLimbs(size_t(kLimbCount * 2));
  const size_t f = size_t(frame);
  t.frames.insert(t.frames.begin() + std::ptrdiff_t(at), frame);
  insertRow(t.translations, at, &motion.translation(frame, 0), J);
  insertRow(t.rotations, at, &motion.rotation(frame, 0), J);
  insertRow(t.planted, at, flags, 2);
  if (!t.rotationTangents.empty()) insertRow(t.rotationTangents, at, &rotOut[f * J], J);
  if (!t.translationTangents.empty()) insertRow(t.translationTangents, at, &traOut[f * J], J);
  if (!t.rotationInTangents.empty()) insertRow(t.rotationInTangents, at, &rotIn[f * J], J);
  if (!t.translationInTangents.empty()) insertRow(t.translationInTangents, at, &traIn[f * J], J);
  if (!t.limbTangents.empty())
    insertRow(t.limbTangents, at, limbs.empty() ? zeroLimbs.data() : &limbs[f * kLimbCount * 2],
              size_t(kLimbCount * 2));
  return int(at);
}

bool removeKey(KeyPoseTrack& t, int key) {
  if (key <= 0 || key >= t.keyCount() - 1) return false;
  t.frames.erase(t.frames.begin() + key);
  forEachKeyArray(t, [&](auto& v, size_t width) { eraseRow(v, size_t(key), width); });
  return true;
}

bool moveKey(KeyPoseTrack& t, int key, int frame) {
  if (key < 0 || key >= t.keyCount()) return false;
  const int lo = key > 0 ? t.frames[key - 1] + 1 : 0;
  const int hi = key + 1 < t.keyCount() ? t.frames[key + 1] - 1 : t.frameCount - 1;
  if (frame < lo || frame > hi) return false;
  t.frames[key] = frame;
  return true;
}

int keyAtFrame(const KeyPoseTrack& t, int frame) {
  auto it = std::lower_bound(t.frames.begin(), t.frames.end(), frame);
  return it != t.frames.end() && *it == frame ? int(it - t.frames.begin()) : -1;
}

}  // namespace ms
