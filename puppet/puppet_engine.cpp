#include "puppet/puppet_engine.h"

#include <algorithm>
#include <cmath>

#include "puppet/marionette_bullet.h"
#include "puppet/puppet_pose.h"

namespace ms::puppet {

namespace {
constexpr double kDeg = M_PI / 180;
const Vec3 kUp{0, 1, 0};

double curl(const GloveAngles& h, int a, int b, double full) {
  return std::clamp((h[a] + h[b]) / (2 * full), 0.0, 1.0);
}
}  // namespace

const char* modeName(Mode m) {
  switch (m) {
    case Mode::puppet:
      return "puppet";
    case Mode::marionette:
      return "marionette";
    case Mode::walk:
      return "walk";
  }
  return "?";
}
std::optional<Mode> modeFromName(const std::string& s) {
  for (Mode m : {Mode::puppet, Mode::marionette, Mode::walk})
    if (s == modeName(m)) return m;
  return std::nullopt;
}

Quat eulerZXYApplied(Vec3 d) {
  return normalized(axisAngle({0, 1, 0}, d.y * kDeg) * axisAngle({1, 0, 0}, d.x * kDeg) *
                    axisAngle({0, 0, 1}, d.z * kDeg));
}

PuppetEngine::PuppetEngine(BodyModel model, MappingSet mapping, EngineOptions options)
    : model_(std::move(model)), mapping_(std::move(mapping)), options_(options) {
  if (mapping_.tables.empty()) mapping_ = defaultMapping();
  rows_ = puppetRowsOfJoints(model_, mapping_.joints);
  pose_ = standingPose(model_, {0, model_.standingHipsHeight, 0});
  posePositions(model_, pose_, pos_);
}
PuppetEngine::~PuppetEngine() = default;

void PuppetEngine::setOptions(const EngineOptions& o) {
  bool re = o.mode != options_.mode || o.limbs != options_.limbs;
  options_ = o;
  if (re) reset();
}
void PuppetEngine::setMapping(MappingSet m) {
  if (m.tables.empty()) return;
  mapping_ = std::move(m);
  rows_ = puppetRowsOfJoints(model_, mapping_.joints);
  table_ = fromTable_ = std::min(table_, int(mapping_.tables.size()) - 1);
  fade_ = 1;
}
void PuppetEngine::reset() {
  walk_ = Walk{};
  plant_[0].reset(), plant_[1].reset();
  bullet_.reset();
  bulletFresh_ = true;
  fade_ = 1;
}

Vec3 PuppetEngine::forward() const {
  Vec3 f = rotate(pose_.world[model_.j.hips], {0, 0, 1});
  f.y = 0;
  if (length(f) < 1e-6) {  // pitched straight down or up: the body's up gives the heading
    f = rotate(pose_.world[model_.j.hips], {0, 1, 0}) * -1.0;
    f.y = 0;
  }
  return length(f) < 1e-6 ? Vec3{0, 0, 1} : normalized(f);
}

void PuppetEngine::torso(Quat r, Vec3 hips) {
  pose_.hips = hips;
  pose_.world.assign(model_.skeleton->jointCount(), r);
  pose_.world[model_.j.root] = {};
}

PuppetAngles PuppetEngine::puppetAngles(const PuppetInput& in, double dt) {
  int want = std::clamp(in.table, 0, int(mapping_.tables.size()) - 1);
  if (want != table_) {
    fromTable_ = table_, table_ = want;
    fade_ = 0;
  }
  PuppetAngles a = applyTable(mapping_.tables[table_], in.fingersDeg);
  if (fade_ < 1) {
    fade_ = mapping_.crossFadeSeconds > 0 ? std::min(1.0, fade_ + dt / mapping_.crossFadeSeconds) : 1.0;
    PuppetAngles b = applyTable(mapping_.tables[fromTable_], in.fingersDeg);
    double w = fade_ * fade_ * (3 - 2 * fade_);
    for (int r = 0; r < kPiRows; ++r) a[r] = (1 - w) * b[r] + w * a[r];
  }
  return a;
}

void PuppetEngine::puppetMode(const PuppetInput& in, Quat r, Vec3 hips, double dt) {
  lastAngles_ = puppetAngles(in, dt);
  applyPuppetAngles(model_, rows_, lastAngles_, r, hips, pose_);
}

void PuppetEngine::hangingArms(const PuppetInput& in) {
  // The paper's kinematic marionette: an arm hangs straight down; its string (index finger for the
  // left hand, third finger for the right) lifts the hand, 2-link IK places the elbow.
  const auto& J = model_.j;
  Vec3 fwd = forward(), left = cross(kUp, fwd);
  double arm = model_.upperArm + model_.foreArm;
  const int finger[2][2] = {{2, 3}, {4, 5}};
  for (int k = 0; k < 2; ++k) {
    double side = k == 0 ? 1 : -1;
    double c = curl(in.fingersDeg, finger[k][0], finger[k][1], options_.fullCurlDeg);
    Vec3 sh = pos_[J.shoulder[k]];
    Vec3 target = sh + kUp * (-arm * 0.999) + left * (side * 2.0);
    target = target + kUp * (1.7 * arm * c) + fwd * (0.3 * arm * std::sin(M_PI * c));
    Vec3 pole = fwd * -1.0 + left * (0.6 * side) + kUp * -0.3;
    placeLimb(model_, pose_, pos_, J.shoulder[k], J.elbow[k], J.wrist[k], target, pole);
    pose_.world[J.wrist[k]] = pose_.world[J.elbow[k]];
  }
}

void PuppetEngine::hangingLegs(const PuppetInput& in) {
  // A leg hangs straight down; its string (thumb: left knee, little finger: right knee) lifts the
  // knee forward and up, the shin hangs from it.
  const auto& J = model_.j;
  Vec3 fwd = forward();
  const int finger[2][2] = {{0, 1}, {8, 9}};
  Quat yaw = swingBetween({0, 0, 1}, fwd);
  for (int k = 0; k < 2; ++k) {
    double c = curl(in.fingersDeg, finger[k][0], finger[k][1], options_.fullCurlDeg);
    double a = c * 100 * kDeg;
    Vec3 thighDir = kUp * -std::cos(a) + fwd * std::sin(a);
    pose_.world[J.hip[k]] = pose_.world[J.hips];
    aimBone(pose_, J.hip[k], model_.boneVector[J.knee[k]], thighDir);
    pose_.world[J.knee[k]] = pose_.world[J.hip[k]];
    aimBone(pose_, J.knee[k], model_.boneVector[J.ankle[k]], kUp * -1.0);
    pose_.world[J.ankle[k]] = yaw;
    pose_.world[J.toe[k]] = yaw;
  }
}

void PuppetEngine::groundContact() {
  // Feet, then hands, stop on the floor: a limb whose end would go below its contact height is
  // bent by two-link IK to put it there (knees forward, elbows back); the foot lies flat.
  const auto& J = model_.j;
  stats_.feetOnFloor = stats_.handsOnFloor = 0;
  for (bool& t : touched_) t = false;
  stats_.liftedCm = 0;
  Vec3 fwd = forward(), left = cross(kUp, fwd);
  posePositions(model_, pose_, pos_);
  const double reach = (model_.thigh + model_.shin) * 0.999;
  for (int k = 0; k < 2; ++k) {
    Vec3 toe = pos_[J.toe[k]];
    Vec3 ankle = pos_[J.ankle[k]];
    // A foot that reached the floor stays where it landed (no sliding) while the leg can reach it
    // (paper 3.2.3: the knees by 2-link IK); the walk places its own feet.
    bool planted = options_.mode != Mode::walk && plant_[k] && length(*plant_[k] - pos_[J.hip[k]]) < reach;
    if (!planted) plant_[k].reset();
    if (planted || ankle.y < options_.ankleHeightCm + 1e-9) {
      Vec3 target = planted ? *plant_[k] : Vec3{ankle.x, options_.ankleHeightCm, ankle.z};
      placeLimb(model_, pose_, pos_, J.hip[k], J.knee[k], J.ankle[k], target, fwd + kUp * 0.2);
      ++stats_.feetOnFloor;
      if (options_.mode != Mode::walk) plant_[k] = target;
      touched_[2 + k] = true;
      posePositions(model_, pose_, pos_);
    }
    if (pos_[J.ankle[k]].y < options_.ankleHeightCm + 1 || toe.y < 0) {
      Vec3 footFwd = pos_[J.toe[k]] - pos_[J.ankle[k]];
      footFwd.y = 0;
      if (length(footFwd) < 1e-6) footFwd = fwd;
      aimBone(pose_, J.ankle[k], model_.boneVector[J.toe[k]], normalized(footFwd) + kUp * 0.03);
      pose_.world[J.toe[k]] = pose_.world[J.ankle[k]];
    }
  }
  posePositions(model_, pose_, pos_);
  for (int k = 0; k < 2; ++k) {
    Vec3 w = pos_[J.wrist[k]];
    if (w.y >= options_.wristHeightCm) continue;
    double side = k == 0 ? 1 : -1;
    placeLimb(model_, pose_, pos_, J.shoulder[k], J.elbow[k], J.wrist[k], {w.x, options_.wristHeightCm, w.z},
              fwd * -1.0 + left * (0.7 * side));
    ++stats_.handsOnFloor;
    touched_[k] = true;
    posePositions(model_, pose_, pos_);
  }
  double lowest = 0;
  for (const Vec3& p : pos_) lowest = std::min(lowest, p.y);
  if (lowest < 0) {
    stats_.liftedCm = -lowest;
    pose_.hips.y -= lowest;
    for (Vec3& p : pos_) p.y -= lowest;
  }
}

const Pose& PuppetEngine::update(const PuppetInput& in, double dt) {
  const Calibration& cal = options_.calibration;
  Vec3 posCm = in.trackerPosCm - cal.positionOffsetCm;
  Vec3 eul = in.trackerEulerDeg - cal.eulerOffsetDeg;
  Quat r = eulerZXYApplied(eul);
  switch (options_.mode) {
    case Mode::puppet:
      puppetMode(in, r, posCm, dt);
      break;
    case Mode::marionette:
      torso(r, posCm);
      posePositions(model_, pose_, pos_);
      if (options_.limbs == LimbModel::bullet) {
        if (!bullet_) bullet_ = std::make_unique<BulletLimbs>(model_);
        if (bulletFresh_) {  // start from the kinematic hanging pose
          hangingArms(in);
          hangingLegs(in);
          posePositions(model_, pose_, pos_);
          bullet_->reset(pose_, pos_);
          bulletFresh_ = false;
        }
        bullet_->step(in, options_, pose_, pos_, dt);
      } else {
        hangingArms(in);
        hangingLegs(in);
      }
      break;
    case Mode::walk:
      walkMode(in, eul, posCm, dt);
      break;
  }
  groundContact();
  if (bullet_ && options_.mode == Mode::marionette && options_.limbs == LimbModel::bullet)
    for (int i = 0; i < 4; ++i)
      if (touched_[i]) bullet_->sync(i, pos_);
  return pose_;
}

}  // namespace ms::puppet
