// The applied motion saved with its sketch (sketch/saved_motion.h, the
// file format) made from a refinement, and restored as one: the motion
// shown, its cameras and its lines' timing, so an edit after the sketch is
// opened again keeps what it would have kept before it was closed.
#pragma once

#include <cstdint>
#include <string>

#include "motion/clip.h"
#include "motion/error.h"
#include "motion/joint_roles.h"
#include "recon/camera.h"
#include "refine/refine.h"
#include "sketch/document.h"
#include "sketch/saved_motion.h"

namespace ms {

// The motion `r` refined from frames start..end of clip `clipName` (its
// mirror image, motion/mirror.h, when `mirrored`; played over r.clip's
// frames, SavedMotion::retimedFrames, when that is not the segment's count), starting
// from `camera` with the cleanup `lowPassHz`, for the sketch state keyed
// `sketchKey`: `refinedFor` when that is not the document it is saved in.
// With the `source` segment, only the positions refinement moved are kept
// (every Bandai Namco joint has position channels, but only the body's
// translation changes): the rest are the source's when restored.
SavedMotion savedMotionOf(const std::string& clipName, int startFrame, int endFrame, const SketchCamera& camera,
                          double lowPassHz, std::uint64_t sketchKey, const RefineResult& r,
                          const SketchDocument* refinedFor = nullptr, const Clip* source = nullptr,
                          bool mirrored = false);

SketchCamera sketchCameraOf(const SavedCamera& c);

// The segment the saved motion was refined from: `segment` (frames
// startFrame..endFrame of the clip it names, mirrorClip of them when
// m.mirrored) played over m.retimedFrames at its own frame rate when the
// motion was retimed (the sketch's duration, refine.h retimeSegment), else
// `segment` itself. An edit after restoring refines from it.
Clip savedMotionSegment(const SavedMotion& m, const Clip& segment);

// The saved motion as a refinement of `segment` (as savedMotionSegment: the
// library's frames, mirrored by the caller when m.mirrored; retimed here when
// the motion was): its clip, refined camera and line timing, and
// metrics measured against the sketch it was refined for (m.refinedFor, else
// `sketch`) as refineSegment measures them. An Error
// when it does not fit `segment` (another skeleton or frame count).
Expected<RefineResult> restoreSavedMotion(const SavedMotion& m, const Clip& segment, const JointRoles& roles,
                                          const SketchDocument& sketch, const RefineOptions& options);

}  // namespace ms
