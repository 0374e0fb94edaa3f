// Marionette limbs under gravity with Bullet (Debian's libbullet): each arm
// and leg is two capsules, hung from the kinematic torso by a ball joint,
// elbow and knee hinges with limits, damping; the floor is a plane at y = 0.
// The strings pull only: a spring from an anchor above the shoulder (hip)
// to the hand (knee) acts while it is longer than its rest length, which the
// finger's curl shortens. Internally metres and kilograms; the interface is
// the body model's centimetres.
#pragma once

#include <memory>
#include <vector>

#include "puppet/body_model.h"
#include "puppet/input.h"

namespace ms::puppet {

struct EngineOptions;

class BulletLimbs {
 public:
  explicit BulletLimbs(const BodyModel& model);
  ~BulletLimbs();
  // Places the bodies at the pose (the torso's G and the limbs' joints).
  void reset(const Pose& pose, const std::vector<Vec3>& positions);
  // The torso of `pose` is where the tracker put it (positions current for it); steps the limbs
  // by dt seconds (fixed 1/240 s sub-steps) and writes the limbs' G into `pose`.
  // Moves limb 0..3 (left arm, right arm, left leg, right leg) to the positions, at rest
  // (after ground contact placed it).
  void sync(int limb, const std::vector<Vec3>& positions);
  void step(const PuppetInput& in, const EngineOptions& options, Pose& pose, std::vector<Vec3>& positions, double dt);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ms::puppet
