#include "puppet/marionette_bullet.h"

#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>

#include "puppet/puppet_engine.h"

namespace ms::puppet {

namespace {
constexpr double kCm = 0.01;  // metres per centimetre
constexpr double kSubStep = 1.0 / 240;
struct JointLimits {
  double axisForwardDeg;   // the cone's axis: straight down turned this far forward
  double sagittalSpanDeg;  // swing about the side axis either way from the axis (forward / back)
  double lateralSpanDeg;   // swing sideways either way
  double twistSpanDeg;     // twist about the limb
};
// Shoulders: the axis forward and a little down, so the arm reaches from 30 degrees behind the body to
// overhead (the strings lift the hands above the shoulders) and 85 degrees out to the side.
constexpr JointLimits kShoulderLimits{80, 110, 85, 80};
// Hips: the thigh from 45 degrees behind straight down to 115 forward (a knee pulled up), 40 sideways.
constexpr JointLimits kHipLimits{35, 80, 40, 30};
const Vec3 kUp{0, 1, 0};

btVector3 bt(Vec3 v) { return btVector3(btScalar(v.x * kCm), btScalar(v.y * kCm), btScalar(v.z * kCm)); }
Vec3 cm(const btVector3& v) { return {v.x() / kCm, v.y() / kCm, v.z() / kCm}; }
btQuaternion bt(Quat q) { return btQuaternion(btScalar(q.x), btScalar(q.y), btScalar(q.z), btScalar(q.w)); }
btTransform segmentTransform(Vec3 a, Vec3 b) {
  Quat q = swingBetween({0, 1, 0}, b - a);
  return btTransform(bt(q), bt((a + b) * 0.5));
}
}  // namespace

struct BulletLimbs::Impl {
  const BodyModel& m;
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btDefaultMotionState>> states;
  std::vector<std::unique_ptr<btRigidBody>> bodies;
  std::vector<std::unique_ptr<btTypedConstraint>> constraints;
  btRigidBody* floor = nullptr;
  btRigidBody* torso = nullptr;
  struct Limb {
    int a, b, c;  // upper, middle, end joints
    btRigidBody* upper = nullptr;
    btRigidBody* lower = nullptr;
    double l1 = 0, l2 = 0;  // cm
    bool arm = true;
    int side = 0;  // 0 left, 1 right
  };
  Limb limbs[4];
  btTransform torsoFrom, torsoTo;

  ~Impl() {
    clear();
    for (auto& b : bodies) world.removeRigidBody(b.get());
  }
  explicit Impl(const BodyModel& model) : m(model) {
    world.setGravity(btVector3(0, -9.81f, 0));
    auto plane = std::make_unique<btStaticPlaneShape>(btVector3(0, 1, 0), 0);
    floor = addBody(plane.get(), 0, btTransform::getIdentity(), 1, 2);
    floor->setFriction(0.9f);
    shapes.push_back(std::move(plane));
    auto ball = std::make_unique<btSphereShape>(0.05f);
    states.push_back(std::make_unique<btDefaultMotionState>(btTransform::getIdentity()));
    bodies.push_back(
        std::make_unique<btRigidBody>(btRigidBody::btRigidBodyConstructionInfo(0, states.back().get(), ball.get())));
    torso = bodies.back().get();
    torso->setCollisionFlags(torso->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT |
                             btCollisionObject::CF_NO_CONTACT_RESPONSE);
    torso->setActivationState(DISABLE_DEACTIVATION);
    world.addRigidBody(torso, 4, 0);
    shapes.push_back(std::move(ball));
    const auto& J = m.j;
    for (int k = 0; k < 2; ++k) {
      limbs[k] = {J.shoulder[k], J.elbow[k], J.wrist[k], nullptr, nullptr, m.upperArm, m.foreArm, true, k};
      limbs[2 + k] = {J.hip[k], J.knee[k], J.ankle[k], nullptr, nullptr, m.thigh, m.shin, false, k};
    }
  }

  btRigidBody* addBody(btCollisionShape* shape, double mass, const btTransform& t, int group, int mask) {
    btVector3 inertia(0, 0, 0);
    if (mass > 0) shape->calculateLocalInertia(btScalar(mass), inertia);
    states.push_back(std::make_unique<btDefaultMotionState>(t));
    btRigidBody::btRigidBodyConstructionInfo info(btScalar(mass), states.back().get(), shape, inertia);
    bodies.push_back(std::make_unique<btRigidBody>(info));
    world.addRigidBody(bodies.back().get(), group, mask);
    return bodies.back().get();
  }

  btTransform torsoTransform(const Pose& p) const { return btTransform(bt(p.world[m.j.hips]), bt(p.hips)); }

  void build(const Pose& pose, const std::vector<Vec3>& pos) {
    btTransform tt = torsoTransform(pose);
    // A kinematic body's velocity comes from its last interpolation transform: set both, or the
    // first step sees the torso fly from the origin and throws the limbs.
    torso->setWorldTransform(tt);
    torso->setInterpolationWorldTransform(tt);
    torso->getMotionState()->setWorldTransform(tt);
    torsoFrom = torsoTo = tt;
    Vec3 side = rotate(pose.world[m.j.hips], {1, 0, 0});
    for (Limb& L : limbs) {
      double r1 = L.arm ? 0.03 : 0.05, r2 = L.arm ? 0.02 : 0.01;  // metres; the shin's end sphere = ankle height
      double m1 = L.arm ? 2.0 : 7.0, m2 = L.arm ? 1.6 : 4.0;      // kg
      auto s1 = std::make_unique<btCapsuleShape>(btScalar(r1), btScalar(L.l1 * kCm));
      auto s2 = std::make_unique<btCapsuleShape>(btScalar(r2), btScalar(L.l2 * kCm));
      L.upper = addBody(s1.get(), m1, segmentTransform(pos[L.a], pos[L.b]), 2, 1);
      L.lower = addBody(s2.get(), m2, segmentTransform(pos[L.b], pos[L.c]), 2, 1);
      shapes.push_back(std::move(s1));
      shapes.push_back(std::move(s2));
      for (btRigidBody* b : {L.upper, L.lower}) {
        b->setDamping(0.2f, 0.6f);
        b->setFriction(0.9f);
        b->setActivationState(DISABLE_DEACTIVATION);
      }
      btVector3 h1(0, btScalar(L.l1 * kCm / 2), 0), h2(0, btScalar(L.l2 * kCm / 2), 0);
      constraints.push_back(shoulderOrHip(L, tt, pose, pos, h1));
      // Hinge about the body's side axis (the frames' Z), angle 0 as built, a few degrees of bend
      // kept: elbows bend forward, knees point forward (the shin swings back).
      btVector3 z(btScalar(side.x), btScalar(side.y), btScalar(side.z));
      btVector3 x = (bt(pos[L.c]) - bt(pos[L.b])).normalized();
      x = (x - z * x.dot(z)).normalized();
      btMatrix3x3 basis(x.x(), z.cross(x).x(), z.x(), x.y(), z.cross(x).y(), z.y(), x.z(), z.cross(x).z(), z.z());
      btTransform frame(basis, bt(pos[L.b]));
      btTransform inA = L.upper->getWorldTransform().inverse() * frame;
      btTransform inB = L.lower->getWorldTransform().inverse() * frame;
      auto hinge = std::make_unique<btHingeConstraint>(*L.upper, *L.lower, inA, inB);
      if (L.arm)
        hinge->setLimit(btScalar(-150 * M_PI / 180), btScalar(-3 * M_PI / 180));
      else
        hinge->setLimit(btScalar(-150 * M_PI / 180), btScalar(-5 * M_PI / 180));
      constraints.push_back(std::move(hinge));
    }
    for (auto& c : constraints) world.addConstraint(c.get(), true);
  }

  // A cone-twist joint at the shoulder / hip (was a free ball joint): the cone about a rest axis in
  // the torso's frame (body axes: X left, Y up, Z forward), swing spans in the sagittal plane (about
  // the side axis) and sideways, and a twist span; see kShoulderLimits / kHipLimits.
  std::unique_ptr<btTypedConstraint> shoulderOrHip(const Limb& L, const btTransform& tt, const Pose& pose,
                                                   const std::vector<Vec3>& pos, const btVector3& h1) {
    const JointLimits& lim = L.arm ? kShoulderLimits : kHipLimits;
    const double a = lim.axisForwardDeg * M_PI / 180;
    // Torso frame: X' = the cone's axis (down, turned forward), Z' = the body's side axis.
    btVector3 axis(0, btScalar(-std::cos(a)), btScalar(std::sin(a))), zA(1, 0, 0);
    btVector3 yA = zA.cross(axis);
    btMatrix3x3 basisA(axis.x(), yA.x(), zA.x(), axis.y(), yA.y(), zA.y(), axis.z(), yA.z(), zA.z());
    btTransform inA(basisA, tt.inverse() * bt(pos[L.a]));
    // Limb frame: X' = the limb itself (the capsule's +Y, toward the elbow / knee), Z' = the body's
    // side axis as the limb is built, so the swing measured is the limb's from the cone's axis.
    btVector3 xB(0, 1, 0);
    Vec3 sideW = rotate(pose.world[m.j.hips], {1, 0, 0});
    btVector3 zB = L.upper->getWorldTransform().getBasis().transpose() * btVector3(btScalar(sideW.x), btScalar(sideW.y),
                                                                                   btScalar(sideW.z));
    zB = (zB - xB * zB.dot(xB)).normalized();
    btVector3 yB = zB.cross(xB);
    btMatrix3x3 basisB(xB.x(), yB.x(), zB.x(), xB.y(), yB.y(), zB.y(), xB.z(), yB.z(), zB.z());
    btTransform inB(basisB, -h1);
    auto c = std::make_unique<btConeTwistConstraint>(*torso, *L.upper, inA, inB);
    c->setLimit(btScalar(lim.sagittalSpanDeg * M_PI / 180), btScalar(lim.lateralSpanDeg * M_PI / 180),
                btScalar(lim.twistSpanDeg * M_PI / 180), 0.9f, 0.3f, 1.0f);
    return c;
  }

  void clear() {
    for (auto& c : constraints) world.removeConstraint(c.get());
    constraints.clear();
    for (auto it = bodies.begin(); it != bodies.end();) {
      if (it->get() == floor || it->get() == torso) {
        ++it;
        continue;
      }
      world.removeRigidBody(it->get());
      it = bodies.erase(it);
    }
    shapes.resize(2);
  }

  // A string's anchor and rest length (cm) for the curl c of its finger(s).
  void string(const Limb& L, const std::vector<Vec3>& pos, Vec3 fwd, Vec3 left, double c, Vec3& anchor,
              double& rest) const {
    double side = L.side == 0 ? 1 : -1;
    if (L.arm) {
      double arm = L.l1 + L.l2;
      anchor = pos[L.a] + kUp * (0.75 * arm) + fwd * (0.15 * arm) + left * (0.05 * arm * side);
      double slack = length(anchor - (pos[L.a] - kUp * arm)) + 5;
      rest = slack + (0.05 * arm - slack) * c;
    } else {
      anchor = pos[L.a] + fwd * (0.98 * L.l1) + kUp * L.l1;
      double slack = length(anchor - (pos[L.a] - kUp * L.l1)) + 5;
      rest = slack + (0.83 * L.l1 - slack) * c;
    }
  }

  void pullStrings(const PuppetInput& in, const EngineOptions& o, const std::vector<Vec3>& pos, Vec3 fwd) {
    Vec3 left = cross(kUp, fwd);
    const int finger[4][2] = {{2, 3}, {4, 5}, {0, 1}, {8, 9}};
    for (int i = 0; i < 4; ++i) {
      const Limb& L = limbs[i];
      double c =
          std::clamp((in.fingersDeg[finger[i][0]] + in.fingersDeg[finger[i][1]]) / (2 * o.fullCurlDeg), 0.0, 1.0);
      Vec3 anchor;
      double rest;
      string(L, pos, fwd, left, c, anchor, rest);
      btRigidBody* body = L.arm ? L.lower : L.upper;
      double half = (L.arm ? L.l2 : L.l1) * kCm / 2;
      btVector3 rel = body->getWorldTransform().getBasis() * btVector3(0, btScalar(half), 0);
      btVector3 point = body->getCenterOfMassPosition() + rel;
      btVector3 d = bt(anchor) - point;
      double dist = d.length();
      double stretch = dist - rest * kCm;
      if (stretch <= 0 || dist < 1e-9) continue;  // slack: a string cannot push
      btVector3 u = d / btScalar(dist);
      double k = L.arm ? 2000 : 6000;  // N/m
      double vel = body->getVelocityInLocalPoint(rel).dot(u);
      double damp = 2 * std::sqrt(k * (L.arm ? 1.6 : 7.0)) * 0.7;
      double f = std::max(0.0, k * stretch - damp * vel);
      body->applyForce(u * btScalar(f), rel);
    }
  }
};

void BulletLimbs::sync(int limb, const std::vector<Vec3>& pos) {
  Impl::Limb& L = impl_->limbs[limb];
  for (auto [body, a, b] : {std::tuple{L.upper, L.a, L.b}, std::tuple{L.lower, L.b, L.c}}) {
    btTransform t = segmentTransform(pos[a], pos[b]);
    body->setWorldTransform(t);
    body->setInterpolationWorldTransform(t);
    body->getMotionState()->setWorldTransform(t);
    body->setLinearVelocity(btVector3(0, 0, 0));
    body->setAngularVelocity(btVector3(0, 0, 0));
  }
}

BulletLimbs::BulletLimbs(const BodyModel& model) : impl_(std::make_unique<Impl>(model)) {}
BulletLimbs::~BulletLimbs() = default;

void BulletLimbs::reset(const Pose& pose, const std::vector<Vec3>& positions) {
  impl_->clear();
  impl_->build(pose, positions);
}

void BulletLimbs::step(const PuppetInput& in, const EngineOptions& options, Pose& pose, std::vector<Vec3>& pos,
                       double dt) {
  Impl& I = *impl_;
  I.torsoFrom = I.torsoTo;
  I.torsoTo = I.torsoTransform(pose);
  Vec3 fwd = rotate(pose.world[I.m.j.hips], {0, 0, 1});
  fwd.y = 0;
  fwd = length(fwd) > 1e-6 ? normalized(fwd) : Vec3{0, 0, 1};
  int n = std::max(1, int(std::ceil(dt / kSubStep - 1e-9)));
  double h = dt / n;
  for (int s = 1; s <= n; ++s) {
    double t = double(s) / n;
    btTransform tr;
    tr.setOrigin(I.torsoFrom.getOrigin().lerp(I.torsoTo.getOrigin(), btScalar(t)));
    tr.setRotation(I.torsoFrom.getRotation().slerp(I.torsoTo.getRotation(), btScalar(t)));
    I.torso->getMotionState()->setWorldTransform(tr);
    I.pullStrings(in, options, pos, fwd);
    I.world.stepSimulation(btScalar(h), 0, btScalar(h));
  }
  for (const auto& L : I.limbs) {
    btTransform t1 = L.upper->getWorldTransform(), t2 = L.lower->getWorldTransform();
    Vec3 b = cm(t1 * btVector3(0, btScalar(L.l1 * kCm / 2), 0));
    Vec3 c = cm(t2 * btVector3(0, btScalar(L.l2 * kCm / 2), 0));
    Vec3 a = pos[L.a];
    pose.world[L.a] = pose.world[I.m.j.hips];
    aimBone(pose, L.a, I.m.boneVector[L.b], b - a);
    pose.world[L.b] = pose.world[L.a];
    aimBone(pose, L.b, I.m.boneVector[L.c], c - b);
    int toe = L.arm ? -1 : I.m.j.toe[L.side];
    Quat yaw = swingBetween({0, 0, 1}, fwd);
    pose.world[L.c] = L.arm ? pose.world[L.b] : yaw;
    if (toe >= 0) pose.world[toe] = yaw;
  }
  posePositions(I.m, pose, pos);
}

}  // namespace ms::puppet
