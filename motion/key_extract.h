// Key-pose extraction (paper 000, section 2.4, MotionToKeyBox): the fewest
// frames whose interpolation (motion/key_poses.h, the same curves and held
// feet that buildKeyPoseClip makes) puts every joint of every frame within a
// tolerance of the clip's own world position.
//
// Method (KeyExtractionMethod::greedyPrune, default): top-down greedy
// insertion at the worst frame, the refinement step of curve simplification
// used for key postures by Lim & Thalmann ("Key-posture extraction out of
// human motion data", IEEE EMBS 2001; the paper's ref. [18]), run with the
// real interpolation instead of straight chords, then a bottom-up pass that
// drops every key whose removal keeps all frames within tolerance. Greedy
// insertion alone puts keys where the worst error is, not where the fewest
// keys go; the pruning pass takes out those later keys made redundant.
// (An exact dynamic programme over frames does not apply: a Catmull-Rom
// segment's error depends on the keys beyond its ends, not on its ends
// alone.) KeyExtractionMethod::greedy skips the pruning pass.
// KeyExtractionMethod::bottomUp merges instead (Keogh et al., "An online
// algorithm for segmenting time series", ICDM 2001): every frame a key,
// then the cheapest removal while it stays within tolerance. Neither wins on
// every clip; fewest runs both and keeps the smaller key set (twice the
// time). automatic (default): fewest up to kFewestMaxFrames frames, where
// both together stay well within 50 ms, else greedyPrune.
#pragma once

#include <cstdint>
#include <vector>

#include "motion/clip.h"
#include "motion/key_poses.h"

namespace ms {

constexpr int kFewestMaxFrames = 500;

enum class KeyExtractionMethod { greedy, greedyPrune, bottomUp, fewest, automatic };

struct KeyExtractionOptions {
  double maxError = 2.0;  // cm (file units): largest joint distance allowed at any frame
  KeyExtractionMethod method = KeyExtractionMethod::automatic;
  KeyInterpolationOptions interpolation;
  int tangentHalfWindow = kTangentHalfWindow;  // as keyPoseTrack's (captured tangents)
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
