// Key-pose extraction (paper 000, section 2.4, MotionToKeyBox): the fewest
// frames whose interpolation (motion/key_poses.h, the same curves and held
// feet that buildKeyPoseClip makes) puts every joint of every frame within a
// tolerance of the clip's own world position. The paper names no method; it
// cites Lim & Thalmann's key postures by curve simplification (its ref. [18]).
//
// Methods (KeyExtractionMethod):
// - shortestPath: with tangents that depend on a segment's own two keys
//   (KeyTangents::fitted, the default, or captured*), the fewest keys are a
//   shortest path over frames, pairs within tolerance the edges (dynamic
//   programme; Perez & Vidal, Pattern Recognition Letters 1994).
// - greedyPrune: top-down greedy insertion at the worst frame (Lim &
//   Thalmann, "Key-posture extraction out of human motion data", IEEE EMBS
//   2001), run with the real interpolation instead of chords, then a pass
//   that drops every key whose removal keeps all frames within tolerance.
//   greedy skips that pass.
// - bottomUp: merging (Keogh et al., "An online algorithm for segmenting time
//   series", ICDM 2001): every frame a key, then the cheapest removal while
//   within tolerance. fewest: greedyPrune and bottomUp, the smaller set kept.
// - automatic (default): greedyPrune, then shortestPath where its cost (about
//   frames x (mean gap + 3)^2 / 2 segment frames evaluated, from greedy's
//   keys) is within kShortestPathBudget, its reach capped so that it stays
//   within twice that; the fewer keys kept. A 1,000-frame walk, or a still
//   gesture whose keys lie far apart, is left to greedyPrune.
#pragma once

#include <cstdint>
#include <vector>

#include "motion/clip.h"
#include "motion/key_poses.h"

namespace ms {

constexpr double kShortestPathBudget = 10000;  // frames evaluated (a few microseconds each)

enum class KeyExtractionMethod { greedy, greedyPrune, bottomUp, fewest, automatic, shortestPath };

struct KeyExtractionOptions {
  double maxError = 2.0;  // cm (file units): largest joint distance allowed at any frame
  KeyExtractionMethod method = KeyExtractionMethod::automatic;
  KeyInterpolationOptions interpolation;
  int tangentHalfWindow = kTangentHalfWindow;  // as keyPoseTrack's (captured tangents)
  int maxReach = 0;                            // shortestPath: longest segment tried (frames); 0 = any
};

struct KeyExtraction {
  std::vector<int> keys;  // sorted key frames; first and last frame always
  double maxError = 0;    // largest joint distance over all frames with these keys (file units)
  int worstFrame = 0;     // where it is
};

// rig (may be null) and planted (frames x 2, or empty) as for keyPoseTrack.
KeyExtraction extractKeyPoses(const Clip& clip, const FootRig* rig, const std::vector<std::uint8_t>& planted,
                              const KeyExtractionOptions& options = {});

// Largest distance of any joint at any frame between two clips of the same
// skeleton and frame count (file units), and the frame where it is.
double maxJointDistance(const Clip& a, const Clip& b, int* worstFrame = nullptr);

}  // namespace ms
