// Flat per-frame posture features of a whole library, built once for
// sketch retrieval (paper 001, section 4.1, with every frame re-projected per
// query). Per frame it keeps the 15 non-root posture joints relative to the
// root, turned about +Y so that the frame's pelvis normal faces +Z in the
// horizontal plane ("canonical": p' = R_y(beta') (p - root); the body's tilt
// is kept), quantised to int16; the root's world position; and the pelvis
// normal angles (alpha', beta'); the two toes (optional joints) the same way
// as the posture joints, where the clip has them. 122 bytes a frame. Because every frame is
// canonical, a view yaw relative to the body is one matrix for the whole
// library.
//
// Layout (structure of arrays, for SIMD over frames):
//   canonical[(joint - 1) * 3 + axis][frame]  int16, units of `quantum`;
//                                             joints 1..15, then l_toe, r_toe
//                                             (16, 17; a clip without toes: its ankles)
//   root[frame * 3 + axis]                    float, file units (world)
//   alpha[frame], beta[frame]                 float, radians
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "motion/clip.h"
#include "motion/joint_roles.h"
#include "recon/pelvis_plane.h"
#include "retrieval/posture_distance.h"

namespace ms {

struct StoredClip {
  std::string name;
  int firstFrame = 0;  // index of the clip's frame 0 in the store
  int frameCount = 0;
  double frameTime = 1.0 / 30;              // seconds
  std::array<float, 15> boneLengths{};       // 3D posture bone lengths, file units (mean over the clip)
  bool hasToes = false;                      // both toes mapped (SketchJoint::l_toe, r_toe)
};

// Zero frames after the last one, so SIMD blocks may read past the end.
constexpr int kStorePadding = 64;
// Rows of PostureStore::canonical: 3 per joint 1..15 and per toe.
constexpr int kCanonicalRows = 3 * (kSketchJointCount - 1);

struct PostureStore {
  PelvisPivot pivot = PelvisPivot::spine;
  int frames = 0;
  float quantum = 0.1f;  // file units per int16 step
  std::vector<std::vector<std::int16_t>> canonical;  // kCanonicalRows rows x (frames + kStorePadding)
  std::vector<float> root;                           // frames x 3
  std::vector<float> alpha, beta;                    // frames
  std::vector<StoredClip> clips;
  std::vector<std::string> skipped;  // clips left out (no joint roles), with the reason

  // Bytes of per-frame feature data (all arrays above), for the < 200 B/frame goal.
  std::size_t featureBytes() const;
  // The clip holding a store frame (binary search).
  int clipOfFrame(int frame) const;
  // Canonical (root-relative, heading on +Z) position of posture joint j (1..15) or toe (16, 17), file units.
  Vec3 canonicalJoint(int frame, int joint) const {
    const int r = (joint - 1) * 3;
    return {canonical[r][frame] * double(quantum), canonical[r + 1][frame] * double(quantum),
            canonical[r + 2][frame] * double(quantum)};
  }
  // World rotation taking canonical positions back to the frame's own
  // heading: R_y(-beta').
  Quat fromCanonical(int frame) const;
  // The frame's pelvis normal (world), from (alpha', beta').
  Vec3 pelvisNormal(int frame) const;
  Vec3 rootPosition(int frame) const { return {root[frame * 3], root[frame * 3 + 1], root[frame * 3 + 2]}; }
  // World position of posture joint j (0 = root .. 15) at a store frame.
  Vec3 worldJoint(int frame, int joint) const;
};

struct PostureStoreOptions {
  PelvisPivot pivot = PelvisPivot::spine;
  int threads = 2;
  // Progress, when set (any thread may read them while it builds): *total
  // gets the frames of the clips to store, *done each clip's frames once stored.
  std::atomic<long long>* progressDone = nullptr;
  std::atomic<long long>* progressTotal = nullptr;
};

// Appends `part` (same quantum and pivot) after the frames of `into`.
// Returns false, leaving `into` unchanged, when they differ.
bool appendPostureStore(PostureStore& into, const PostureStore& part);

// FK of every clip, canonicalised and quantised. Clips whose skeleton lacks
// a required joint role are skipped (listed in `skipped`).
PostureStore buildPostureStore(std::span<const Clip> clips, const PostureStoreOptions& options = {});

}  // namespace ms
