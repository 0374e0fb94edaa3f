// The fixture clips: a pose per frame from a few sines and smooth bumps, then
// (walk, run) the root moved so the lower ankle stays where it was.
#include "testsupport/fixture_clips.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <numbers>
#include <stdexcept>

#include "motion/bvh.h"
#include "motion/forward_kinematics.h"

namespace ms::fixture {
namespace {

enum J : int {
  Hips,
  Spine,
  Chest,
  Neck,
  Head,
  ShoulderL,
  UpperArmL,
  LowerArmL,
  HandL,
  ShoulderR,
  UpperArmR,
  LowerArmR,
  HandR,
  UpperLegL,
  LowerLegL,
  FootL,
  ToesL,
  UpperLegR,
  LowerLegR,
  FootR,
  ToesR,
  kJoints
};

constexpr double kFps = 30;
constexpr double kHipsHeight = 95;  // cm, rest pose
constexpr double kAnkleHeight = 7;  // cm, rest pose: the ankle over a flat foot on the floor
constexpr double kPi = std::numbers::pi;

std::shared_ptr<const Skeleton> skeleton() {
  static const auto s = [] {
    auto sk = std::make_shared<Skeleton>();
    using C = Channel;
    const std::vector<C> rot{C::Zrotation, C::Xrotation, C::Yrotation};
    auto add = [&](const char* name, int parent, Vec3 offset, Vec3 end = {}, bool hasEnd = false) {
      Joint j;
      j.name = name, j.parent = parent, j.offset = offset, j.channels = rot;
      j.hasEndSite = hasEnd, j.endSite = end;
      sk->joints.push_back(j);
    };
    add("Hips", -1, {0, kHipsHeight, 0});
    sk->joints[0].channels = {C::Xposition, C::Yposition, C::Zposition, C::Zrotation, C::Xrotation, C::Yrotation};
    add("Spine", Hips, {0, 10, 0});
    add("Chest", Spine, {0, 15, 0});
    add("Neck", Chest, {0, 20, 0});
    add("Head", Neck, {0, 10, 0}, {0, 14, 0}, true);
    for (double side : {1.0, -1.0}) {
      const bool l = side > 0;
      const int shoulder = sk->jointCount();
      add(l ? "Shoulder_L" : "Shoulder_R", Chest, {4 * side, 17, 0});
      add(l ? "UpperArm_L" : "UpperArm_R", shoulder, {13 * side, 0, 0});
      add(l ? "LowerArm_L" : "LowerArm_R", shoulder + 1, {28 * side, 0, 0});
      add(l ? "Hand_L" : "Hand_R", shoulder + 2, {25 * side, 0, 0}, {16 * side, 0, 0}, true);
    }
    for (double side : {1.0, -1.0}) {
      const bool l = side > 0;
      const int hip = sk->jointCount();
      add(l ? "UpperLeg_L" : "UpperLeg_R", Hips, {9 * side, -3, 0});
      add(l ? "LowerLeg_L" : "LowerLeg_R", hip, {0, -42, 0});
      add(l ? "Foot_L" : "Foot_R", hip + 1, {0, -43, 0});
      add(l ? "Toes_L" : "Toes_R", hip + 2, {0, -7, 12}, {0, 0, 6}, true);
    }
    return std::shared_ptr<const Skeleton>(sk);
  }();
  return s;
}

Quat rx(double deg) { return axisAngle({1, 0, 0}, deg * kPi / 180); }
Quat ry(double deg) { return axisAngle({0, 1, 0}, deg * kPi / 180); }
Quat rz(double deg) { return axisAngle({0, 0, 1}, deg * kPi / 180); }
// 0 before a, 1 after b, a smooth step between.
double ramp(double t, double a, double b) {
  const double u = std::clamp((t - a) / (b - a), 0.0, 1.0);
  return u * u * (3 - 2 * u);
}
// Up from a to b, held, down from c to d.
double bump(double t, double a, double b, double c, double d) { return ramp(t, a, b) * (1 - ramp(t, c, d)); }

struct Pose {
  Vec3 root{0, kHipsHeight, 0};
  Quat r[kJoints];
};

// Arms hanging a little out from the sides; `swingL/R` degrees forward, elbows bent `elbow` degrees.
void hangArms(Pose& p, double swingL, double swingR, double elbow) {
  p.r[UpperArmL] = rx(-swingL) * rz(-75);
  p.r[UpperArmR] = rx(-swingR) * rz(75);
  p.r[LowerArmL] = ry(-elbow);
  p.r[LowerArmR] = ry(elbow);
}
// A leg: hip flexed `hip` degrees forward, knee bent `knee` degrees, ankle `ankle` degrees toes-down.
void setLeg(Pose& p, bool left, double hip, double knee, double ankle) {
  p.r[left ? UpperLegL : UpperLegR] = rx(-hip);
  p.r[left ? LowerLegL : LowerLegR] = rx(knee);
  p.r[left ? FootL : FootR] = rx(ankle);
}

struct Gait {
  double cycle, hipMean, hip, knee, arm, elbow;  // s; degrees: the hip swings hipMean +- hip
};
// A leg's phase ph (radians): the hip swings forward while cos(ph) > 0, the
// knee bending from toe-off and straight again at the heel strike (ph = pi/2).
Pose gaitPose(double t, const Gait& g) {
  Pose p;
  const double phi = 2 * kPi * t / g.cycle;
  for (bool left : {true, false}) {
    const double ph = left ? phi : phi + kPi;
    const double hip = g.hipMean + g.hip * std::sin(ph);
    const double c = std::cos(ph);
    double knee = 5;
    if (c > 0) {
      const double u = std::clamp((std::asin(std::sin(ph)) + kPi / 2) / kPi, 0.0, 1.0);  // 0 toe-off, 1 heel strike
      const double lift = std::sin(kPi * std::pow(u, 0.7));
      knee += g.knee * lift * lift;
    }
    setLeg(p, left, hip, knee, 0.8 * (knee - hip));
  }
  p.r[Hips] = ry(5 * std::sin(phi)) * rz(2 * std::sin(2 * phi));
  p.r[Chest] = ry(-4 * std::sin(phi)) * rx(g.hip / 6);
  hangArms(p, -g.arm * std::sin(phi), g.arm * std::sin(phi), g.elbow);
  return p;
}

Pose wavePose(double t) {
  Pose p;
  hangArms(p, 0, 0, 8);
  const double up = bump(t, 0.2, 0.7, 2.4, 2.9);
  // The right upper arm raised out to the side, the forearm upright, rocking at 2 Hz.
  p.r[UpperArmR] = slerp(p.r[UpperArmR], rz(-45), up);
  const double rock = 25 * std::sin(2 * kPi * 2 * (t - 0.7)) * bump(t, 0.6, 0.9, 2.2, 2.5);
  p.r[LowerArmR] = slerp(p.r[LowerArmR], rz(-50 + rock) * ry(15), up);
  p.r[HandR] = rz(0.4 * rock * up);
  p.r[Head] = rz(-6 * up) * ry(-10 * up);
  return p;
}

Pose bowPose(double t) {
  Pose p;
  const double b = bump(t, 0.4, 1.2, 1.9, 2.7);
  p.r[Hips] = rx(20 * b);  // the pelvis tips forward over upright legs
  p.r[Spine] = rx(25 * b);
  p.r[Chest] = rx(20 * b);
  p.r[Neck] = rx(10 * b);
  p.root.z = -8 * b;  // the hips go back as the chest goes forward
  setLeg(p, true, 20 * b, 0, 0);
  setLeg(p, false, 20 * b, 0, 0);
  hangArms(p, 10 * b, 10 * b, 10);
  return p;
}

Pose kickPose(double t) {
  Pose p;
  const double chamber = bump(t, 0.3, 0.7, 0.8, 1.0), kick = bump(t, 0.6, 0.9, 1.1, 1.6);
  setLeg(p, false, 25 * chamber + 50 * kick, 70 * chamber * (1 - kick) + 5, -20 * kick);
  p.r[Spine] = rx(-10 * kick);
  p.r[Hips] = ry(-10 * kick);
  hangArms(p, 0, 0, 30);
  p.r[UpperArmL] = rz(-45 * (1 - 0.3 * kick));
  p.r[UpperArmR] = rz(45 * (1 - 0.3 * kick));
  return p;
}

Clip makeClip(const std::string& name, double seconds, const std::function<Pose(double)>& pose) {
  Clip c = restClip(skeleton(), int(std::lround(seconds * kFps)) + 1, 1 / kFps);
  c.name = name;
  for (int f = 0; f < c.frameCount; ++f) {
    const Pose p = pose(f / kFps);
    c.translation(f, Hips) = p.root;
    for (int j = 0; j < kJoints; ++j) c.rotation(f, j) = p.r[j];
  }
  return c;
}

// Moves the root so the lower ankle (the stance foot's) stays where it was the
// frame before, on the floor: the travel of a walk with planted feet.
void plantFeet(Clip& c) {
  Vec3 prevAnkle[2], offset{0, 0, 0};
  for (int f = 0; f < c.frameCount; ++f) {
    const std::vector<Vec3> w = framePositions(c, f);
    const Vec3 a[2] = {w[FootL], w[FootR]};
    const int s = a[0].y <= a[1].y ? 0 : 1;
    if (f > 0) offset = offset - Vec3{a[s].x - prevAnkle[s].x, 0, a[s].z - prevAnkle[s].z};
    prevAnkle[0] = a[0], prevAnkle[1] = a[1];
    Vec3& root = c.translation(f, Hips);
    root = root + offset;
    root.y -= a[s].y - kAnkleHeight;
  }
}

}  // namespace

const std::vector<std::string>& names() {
  static const std::vector<std::string> n{"walk", "run", "wave", "bow", "kick"};
  return n;
}

Clip clip(const std::string& name) {
  if (name == "walk" || name == "run") {
    const Gait g = name == "walk" ? Gait{1.1, 8, 18, 55, 15, 15} : Gait{0.7, 12, 28, 90, 35, 80};
    Clip c = makeClip(name, name == "walk" ? 4 : 2, [&](double t) { return gaitPose(t, g); });
    plantFeet(c);
    return c;
  }
  if (name == "wave") return makeClip(name, 3, wavePose);
  if (name == "bow") return makeClip(name, 3, bowPose);
  if (name == "kick") return makeClip(name, 2, kickPose);
  throw std::invalid_argument("no fixture clip named " + name);
}

std::string bvhText(const std::string& name) { return writeBvh(clip(name)); }

namespace {
struct FixtureDir {
  std::string path;
  FixtureDir() {
    const auto p = std::filesystem::temp_directory_path() / ("motionsketch-fixtures-" + std::to_string(::getpid()));
    std::filesystem::remove_all(p);
    std::filesystem::create_directories(p);
    for (const auto& n : names()) std::ofstream(p / (n + ".bvh")) << bvhText(n);
    path = p.string();
  }
  ~FixtureDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};
}  // namespace

const std::string& dir() {
  static const FixtureDir d;
  return d.path;
}

std::string fixturePath(const std::string& name) { return dir() + "/" + name + ".bvh"; }

Clip loaded(const std::string& name) {
  auto c = loadBvhClip(fixturePath(name));
  if (!c.ok()) throw std::runtime_error("fixture " + name + ": " + c.error().str());
  return *c;
}

}  // namespace ms::fixture
