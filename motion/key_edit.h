// Edits of a KeyPoseTrack (motion/key_poses.h) as a key-pose view makes
// them: a joint of one key dragged to a place, keys added, removed and moved
// in time. Pure functions over the track; after an edit the caller rebuilds
// the motion (rebuildAroundKey after a drag, buildKeyPoseClip after a change
// of the key frames). World positions in file units (cm), Y up.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "motion/clip.h"
#include "motion/foot_plant.h"
#include "motion/key_poses.h"

namespace ms {

// World positions of key `key`'s joints (#joints).
std::vector<Vec3> keyWorldPositions(const KeyPoseTrack& track, int key);

// The limb (FootRig::limb index: 0, 1 legs, 2, 3 arms) whose end (ankle,
// wrist) is `joint`, or -1.
int limbEndingAt(const FootRig& rig, int joint);

// Whether dragJoint can move `joint`: a wrist or ankle of `rig` (may be
// null), or `bodyRoot` (the joint that carries the body; -1 = none).
bool isDraggableJoint(const FootRig* rig, int bodyRoot, int joint);

// Moves `joint` of key `key` to `target` (world) by changing that key's
// local pose only: a wrist or ankle by two-bone IK of its limb (its world
// rotation kept, the rest of the body unchanged); the body root by moving
// its translation (the whole body follows). Returns the distance left
// between the joint and the target (> 0 when the limb cannot reach), or
// nullopt when the key does not exist or the joint is not draggable.
std::optional<double> dragKeyJoint(KeyPoseTrack& track, int key, int joint, Vec3 target, const FootRig* rig,
                                   int bodyRoot);

// Adds a key at `frame` holding `motion`'s pose there (motion: the track's
// built clip, so the motion barely changes), its tangents the velocities of
// `motion` at that frame (where the track carries tangents), its planted
// flags from `planted` (frames x 2, or empty). Returns the new key's index,
// or -1 when the frame is out of range or already a key.
int insertKey(KeyPoseTrack& track, const Clip& motion, int frame, std::span<const std::uint8_t> planted,
              const FootRig* rig);

// Removes key `key`; the first and the last key stay (false for them, and
// for a key that does not exist).
bool removeKey(KeyPoseTrack& track, int key);

// Moves key `key` to `frame`, strictly between its neighbours' frames
// (within 0..frameCount-1 for the first and last key); false otherwise.
bool moveKey(KeyPoseTrack& track, int key, int frame);

// The key at `frame`, or -1.
int keyAtFrame(const KeyPoseTrack& track, int frame);

}  // namespace ms
