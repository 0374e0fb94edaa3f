#include "refine/saved_motion.h"

#include "motion/clip_ops.h"

namespace ms {

namespace {
SavedCamera savedCameraOf(const SketchCamera& c) { return {c.rotation, c.scale, c.offset}; }
}  // namespace

SketchCamera sketchCameraOf(const SavedCamera& c) {
  SketchCamera s;
  s.rotation = c.rotation, s.scale = c.scale, s.offset = c.offset;
  return s;
}

SavedMotion savedMotionOf(const std::string& clipName, int startFrame, int endFrame, const SketchCamera& camera,
                          double lowPassHz, std::uint64_t sketchKey, const RefineResult& r,
                          const SketchDocument* refinedFor, const Clip* source, bool mirrored) {
  SavedMotion m;
  m.clip = clipName;
  m.startFrame = startFrame;
  m.endFrame = endFrame;
  m.mirrored = mirrored;
  m.closingLaidOut = r.laidOutBy.has_value();
  if (r.clip.frameCount != m.segmentFrames()) m.retimedFrames = r.clip.frameCount;  // played over the duration
  const Skeleton& s = *r.clip.skeleton;
  m.skeletonHash = s.hash();
  m.joints = s.jointCount();
  m.lowPassHz = lowPassHz;
  m.sketchKey = sketchKey;
  m.camera = savedCameraOf(camera);
  m.refinedCamera = savedCameraOf(r.camera);
  const bool sameSource = source && source->skeleton == r.clip.skeleton && source->frameCount == r.clip.frameCount;
  auto moved = [&](int j) {
    if (!sameSource) return true;
    for (int f = 0; f < r.clip.frameCount; ++f) {
      const Vec3 &a = r.clip.translation(f, j), &b = source->translation(f, j);
      if (a.x != b.x || a.y != b.y || a.z != b.z) return true;
    }
    return false;
  };
  std::vector<int> pj;
  for (int j = 0; j < s.jointCount(); ++j)
    if (s.hasPositionChannels(j) && moved(j)) pj.push_back(j), m.positionJoints.push_back(s.joints[j].name);
  m.rotations = r.clip.rotations;
  for (int f = 0; f < r.clip.frameCount; ++f)
    for (int j : pj) m.positions.push_back(r.clip.translation(f, j));
  for (const LineTime& t : r.lineTimes) m.lineTimes.push_back({t.fromLast, t.arc});
  if (refinedFor) m.refinedFor = *refinedFor;
  return m;
}

Clip savedMotionSegment(const SavedMotion& m, const Clip& segment) {
  if (m.retimedFrames <= 0 || m.retimedFrames == segment.frameCount) return segment;
  // retime() gives round(seconds / frameTime) + 1 frames: exactly m.retimedFrames, as at Apply (retimeSegment).
  return retime(segment, (m.retimedFrames - 1) * segment.frameTime);
}

Expected<RefineResult> restoreSavedMotion(const SavedMotion& m, const Clip& segment, const JointRoles& roles,
                                          const SketchDocument& sketch, const RefineOptions& options) {
  const Skeleton& s = *segment.skeleton;
  if (s.hash() != m.skeletonHash || s.jointCount() != m.joints)
    return Error{"", 0, "motion.skeleton_hash", "the saved motion is on another skeleton than clip '" + m.clip + "'"};
  if (segment.frameCount != m.segmentFrames())
    return Error{"", 0, "motion.end_frame",
                 "the saved motion's segment has " + std::to_string(m.segmentFrames()) + " frames, the clip's " +
                     std::to_string(segment.frameCount)};
  const Clip source = savedMotionSegment(m, segment);  // retimed first, as it was refined
  if (source.frameCount != m.frameCount())
    return Error{"", 0, "motion.retimed_frames",
                 "the saved motion has " + std::to_string(m.frameCount()) + " frames, the segment retimed " +
                     std::to_string(source.frameCount)};
  if (m.rotations.size() != size_t(m.frameCount()) * m.joints ||
      m.positions.size() != size_t(m.frameCount()) * m.positionJoints.size())
    return Error{"", 0, "motion.frames",
                 "expected one rotation per joint and one position per position joint per frame"};
  std::vector<int> pj;
  for (const std::string& name : m.positionJoints) {
    int j = s.find(name);
    if (j < 0) return Error{"", 0, "motion.position_joints", "no joint '" + name + "' in clip '" + m.clip + "'"};
    pj.push_back(j);
  }
  RefineResult r;
  r.clip = source;
  r.clip.rotations = m.rotations;
  for (int f = 0; f < source.frameCount; ++f)
    for (size_t k = 0; k < pj.size(); ++k) r.clip.translation(f, pj[k]) = m.positions[f * pj.size() + k];
  r.camera = sketchCameraOf(m.refinedCamera);
  for (const SavedLineTime& t : m.lineTimes) r.lineTimes.push_back({t.arc, t.fromLast});
  // Measured along the timing it was shown with, the closing figure read as it was refined.
  RefineOptions read = options;
  read.closingLaidOut = m.closingLaidOut;
  const SketchDocument& refinedFor = m.refinedFor ? *m.refinedFor : sketch;
  r.metrics = measureRefinement(source, r.clip, roles, refinedFor, r.camera, read, r.lineTimes);
  r.laidOutBy = closingLayoutOffset(source, roles, refinedFor, r.camera, read);
  return r;
}

}  // namespace ms
