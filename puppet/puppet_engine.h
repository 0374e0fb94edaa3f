// The puppet solvers (paper section 3): one update turns the devices' state
// into a pose of the body model.
//   puppet     -- eq. 3.1-3.3: P = Pi H on top of the standing pose, tables cross-faded;
//   marionette -- 3.2: waist, hips, chest and collars one rigid body on the tracker; arms and legs
//                 hang under gravity (Bullet, or the paper's kinematic variant), strings pull the
//                 hands (index / third finger) and the knees (thumb / little finger);
//   walk       -- eq. 3.4: centre = mid-point of the feet + the tracker's forward offset along the
//                 heading, the heading accumulating the tracker's yaw; the feet step to keep up.
// Every mode ends with ground contact: feet, then hands, meet the floor (y = 0) and never go below
// it (two-link IK bends the knees and elbows); no joint ends below the floor.
// Tracker: cm, Y up, 1:1 onto the Hips after the calibration offset; Euler degrees applied
// Z, then X, then Y (R = Ry Rx Rz): X pitches the torso forward, Y turns the heading.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "puppet/body_model.h"
#include "puppet/input.h"
#include "puppet/mapping_table.h"

namespace ms::puppet {

enum class Mode { puppet, marionette, walk };
enum class LimbModel { bullet, kinematic };  // marionette and walk arms/legs
const char* modeName(Mode m);
std::optional<Mode> modeFromName(const std::string& s);

struct Calibration {
  Vec3 positionOffsetCm;  // subtracted from the tracker position ("this is neutral"); default zero
  Vec3 eulerOffsetDeg;    // subtracted from the tracker angles
};

struct EngineOptions {
  Mode mode = Mode::marionette;
  LimbModel limbs = LimbModel::bullet;
  Calibration calibration;
  double ankleHeightCm = 1.0;   // an ankle on the floor sits this high (the feet are laid flat)
  double wristHeightCm = 1.0;   // likewise a hand
  double fullCurlDeg = 90;      // a finger joint bent this far pulls its string fully
  double stepSeconds = 0.3;     // walk: one step's swing
  double referenceFps = 30;     // walk: eq. 3.4 adds the tracker's yaw once per frame at this rate
  double yawDeadZoneDeg = 1.0;  // walk: smaller yaws do not turn
};

struct EngineStats {
  int feetOnFloor = 0, handsOnFloor = 0;  // in the last update
  double liftedCm = 0;                    // the body raised so no joint went below the floor
  int steps = 0;                          // walk: steps taken so far
};

class BulletLimbs;

class PuppetEngine {
 public:
  PuppetEngine(BodyModel model, MappingSet mapping, EngineOptions options);
  ~PuppetEngine();
  PuppetEngine(const PuppetEngine&) = delete;
  PuppetEngine& operator=(const PuppetEngine&) = delete;

  // Advances by dt seconds (> 0) under the devices' state `in`; returns the pose.
  const Pose& update(const PuppetInput& in, double dt);
  const Pose& pose() const { return pose_; }
  const std::vector<Vec3>& positions() const { return pos_; }  // world positions of the last pose, cm
  const EngineStats& stats() const { return stats_; }
  const BodyModel& model() const { return model_; }
  const EngineOptions& options() const { return options_; }
  void setOptions(const EngineOptions& o);
  const MappingSet& mapping() const { return mapping_; }
  void setMapping(MappingSet m);
  // Puppet-mode angles eq. 3.2 gives now (the cross-fade applied), degrees.
  PuppetAngles puppetAngles(const PuppetInput& in, double dt);
  // The puppet-mode angles of the last update (zeros before the first), degrees.
  const PuppetAngles& lastPuppetAngles() const { return lastAngles_; }
  int table() const { return table_; }  // the mapping table in use (the one being faded to)
  void reset();  // forgets the walk's feet, the physics state and any fade

 private:
  void torso(Quat r, Vec3 hips);
  void puppetMode(const PuppetInput& in, Quat r, Vec3 hips, double dt);
  void hangingArms(const PuppetInput& in);
  void hangingLegs(const PuppetInput& in);
  void walkMode(const PuppetInput& in, Vec3 eul, Vec3 posCm, double dt);
  void groundContact();
  Vec3 forward() const;  // the body's heading, horizontal unit vector

  BodyModel model_;
  MappingSet mapping_;
  EngineOptions options_;
  Pose pose_;
  std::vector<Vec3> pos_;
  EngineStats stats_;
  std::vector<int> rows_;  // puppet joint of each skeleton joint (-1 none)
  PuppetAngles lastAngles_{};
  // table cross-fade
  int table_ = 0, fromTable_ = 0;
  double fade_ = 1;
  // walk state
  struct Walk {
    bool init = false;
    double heading = 0;  // radians
    Vec3 foot[2];        // planted ground positions (y = 0)
    double footHeading[2] = {0, 0};
    int swing = -1;  // foot in the air, -1 none
    double s = 0;    // swing progress 0..1
    Vec3 from, to;
    double toHeading = 0;
  } walk_;
  std::optional<Vec3> plant_[2];                    // where a foot landed (marionette, puppet)
  bool touched_[4] = {false, false, false, false};  // limbs ground contact placed in this update
  std::unique_ptr<BulletLimbs> bullet_;
  bool bulletFresh_ = true;
};

// R = Ry(y) Rx(x) Rz(z), degrees.
Quat eulerZXYApplied(Vec3 deg);

}  // namespace ms::puppet
