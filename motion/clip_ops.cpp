// Sections: root and heading helpers; resample/subClip/transform;
// concatenate; key-pose interpolation; key-frame extraction.
#include "motion/clip_ops.h"

#include <algorithm>
#include <cmath>

#include "motion/forward_kinematics.h"

namespace ms {

// --- root and heading ------------------------------------------------------

int motionRootJoint(const Clip& clip, const JointRoles* roles) {
  if (roles && roles->has(SketchJoint::root)) return (*roles)[SketchJoint::root];
  const int J = clip.jointCount();
  for (int j = 0; j < J; ++j) {
    if (!clip.skeleton->hasPositionChannels(j)) continue;
    for (int f = 1; f < clip.frameCount; ++f)
      if (length(clip.translation(f, j) - clip.translation(0, j)) > 1e-6) return j;
  }
  return 0;
}

double headingYaw(const Clip& clip, int frame, const JointRoles& roles) {
  auto p = framePositions(clip, frame);
  Vec3 across = p[roles[SketchJoint::l_hip]] - p[roles[SketchJoint::r_hip]];
  // Character's left is +X when it faces +Z: forward = across x up.
  Vec3 fwd = cross(across, Vec3{0, 1, 0});
  return std::atan2(fwd.x, fwd.z);
}

// --- resample, subClip, transform ------------------------------------------

namespace {
void samplePose(const Clip& c, double fr, Vec3* T, Quat* R) {
  const int J = c.jointCount();
  fr = std::clamp(fr, 0.0, double(c.frameCount - 1));
  int f0 = int(std::floor(fr));
  int f1 = std::min(f0 + 1, c.frameCount - 1);
  double t = fr - f0;
  for (int j = 0; j < J; ++j) {
    T[j] = lerp(c.translation(f0, j), c.translation(f1, j), t);
    R[j] = slerp(c.rotation(f0, j), c.rotation(f1, j), t);
  }
}
}  // namespace

Clip resample(const Clip& clip, double fps) {
  Clip out = clip;
  if (clip.frameCount == 0 || fps <= 0) return out;
  const int J = clip.jointCount();
  int n = int(std::lround((clip.frameCount - 1) * fps * clip.frameTime)) + 1;
  out.frameTime = 1.0 / fps;
  out.frameCount = n;
  out.translations.resize(size_t(n) * J);
  out.rotations.resize(size_t(n) * J);
  for (int f = 0; f < n; ++f)
    samplePose(clip, f * out.frameTime / clip.frameTime, &out.translation(f, 0), &out.rotation(f, 0));
  return out;
}

Clip retime(const Clip& clip, double seconds) {
  if (clip.frameCount < 2 || !(seconds > 0) || !(clip.frameTime > 0)) return clip;
  const int n = std::max(2, int(std::lround(seconds / clip.frameTime)) + 1);
  // resample() keeps the duration; at the rate that gives n frames, then played at the clip's own rate.
  Clip out = resample(clip, (n - 1) / ((clip.frameCount - 1) * clip.frameTime));
  out.frameTime = clip.frameTime;
  return out;
}

Clip subClip(const Clip& clip, int first, int last) {
  Clip out = clip;
  first = std::clamp(first, 0, std::max(0, clip.frameCount - 1));
  last = std::clamp(last, first, std::max(0, clip.frameCount - 1));
  const size_t J = clip.jointCount();
  out.frameCount = clip.frameCount ? last - first + 1 : 0;
  out.translations.assign(clip.translations.begin() + first * J,
                          clip.translations.begin() + (first + out.frameCount) * J);
  out.rotations.assign(clip.rotations.begin() + first * J, clip.rotations.begin() + (first + out.frameCount) * J);
  return out;
}

void lowPassClip(Clip& clip, double cutoffHz) {
  const int n = clip.frameCount, J = clip.jointCount();
  if (cutoffHz <= 0 || n < 3 || J == 0) return;
  const double sigma = std::sqrt(std::log(2.0)) / (2 * M_PI * cutoffHz) / clip.frameTime;  // frames
  const int radius = std::min(int(std::ceil(3 * sigma)), n - 1);
  if (radius < 1) return;
  std::vector<double> w(radius + 1);
  for (int k = 0; k <= radius; ++k) w[k] = std::exp(-0.5 * k * k / (sigma * sigma));
  const Clip in = clip;
  // Frame g of the motion continued beyond [0, n-1] by odd reflection.
  auto rotationAt = [&](int g, int j) {
    if (g < 0) return in.rotation(0, j) * conjugate(in.rotation(-g, j)) * in.rotation(0, j);
    if (g >= n) return in.rotation(n - 1, j) * conjugate(in.rotation(2 * (n - 1) - g, j)) * in.rotation(n - 1, j);
    return in.rotation(g, j);
  };
  auto translationAt = [&](int g, int j) {
    if (g < 0) return in.translation(0, j) * 2.0 - in.translation(-g, j);
    if (g >= n) return in.translation(n - 1, j) * 2.0 - in.translation(2 * (n - 1) - g, j);
    return in.translation(g, j);
  };
  // A joint whose translation never changes (a bone's offset) keeps it
  // exactly: bone lengths stay the capture's to the last bit.
  std::vector<char> moves(J, 0);
  for (int j = 0; j < J; ++j)
    for (int f = 1; f < n && !moves[j]; ++f) {
      const Vec3 a = in.translation(f, j), b = in.translation(0, j);
      moves[j] = a.x != b.x || a.y != b.y || a.z != b.z;
    }
  for (int f = 0; f < n; ++f)
    for (int j = 0; j < J; ++j) {
      const Quat c = in.rotation(f, j);
      Quat sum{0, 0, 0, 0};
      Vec3 t{0, 0, 0};
      double total = 0;
      for (int k = -radius; k <= radius; ++k) {
        const double wk = w[std::abs(k)];
        Quat q = rotationAt(f + k, j);
        if (q.w * c.w + q.x * c.x + q.y * c.y + q.z * c.z < 0) q = Quat{-q.w, -q.x, -q.y, -q.z};
        sum = Quat{sum.w + wk * q.w, sum.x + wk * q.x, sum.y + wk * q.y, sum.z + wk * q.z};
        if (moves[j]) t = t + translationAt(f + k, j) * wk;
        total += wk;
      }
      clip.rotation(f, j) = normalized(sum);
      if (moves[j]) clip.translation(f, j) = t * (1.0 / total);
    }
}

void transformClip(Clip& clip, double yaw, Vec3 offset) {
  // Joint 0 is a root (parents come first): changing every root's local
  // transform moves the whole body rigidly.
  Quat q = axisAngle({0, 1, 0}, yaw);
  for (int f = 0; f < clip.frameCount; ++f)
    for (int j = 0; j < clip.jointCount(); ++j) {
      if (clip.skeleton->joints[j].parent >= 0) continue;
      clip.translation(f, j) = rotate(q, clip.translation(f, j)) + offset;
      clip.rotation(f, j) = q * clip.rotation(f, j);
    }
}

// --- concatenate -----------------------------------------------------------

Expected<Clip> concatenate(const Clip& a, const Clip& bIn, int blend, const JointRoles* roles) {
  if (!a.skeleton || !bIn.skeleton || a.skeleton->hash() != bIn.skeleton->hash())
    return Error{"", 0, "", "cannot concatenate clips of different skeletons ('" + a.name + "', '" + bIn.name + "')"};
  if (a.frameCount == 0) return bIn;
  if (bIn.frameCount == 0) return a;
  Clip b = std::abs(bIn.frameTime - a.frameTime) > 1e-9 ? resample(bIn, a.fps()) : bIn;
  blend = std::clamp(blend, 0, std::min(a.frameCount, b.frameCount));
  const int J = a.jointCount();
  const int start = a.frameCount - blend;  // first frame of the overlap in a
  const int joinA = blend > 0 ? start : a.frameCount - 1;

  // Move (and turn) b so its root continues from a's at the join.
  double yaw = 0;
  if (roles) yaw = headingYaw(a, joinA, *roles) - headingYaw(b, 0, *roles);
  transformClip(b, yaw, {});
  int rootJ = motionRootJoint(a, roles);
  Vec3 pa = framePositions(a, joinA)[rootJ];
  Vec3 pb = framePositions(b, 0)[rootJ];
  Vec3 d = pa - pb;
  d.y = 0;
  if (blend == 0) {
    // Continue one frame's worth of a's last velocity beyond the join.
    if (a.frameCount >= 2) {
      Vec3 v = pa - framePositions(a, a.frameCount - 2)[rootJ];
      v.y = 0;
      d = d + v;
    }
  }
  transformClip(b, 0, d);

  Clip out = a;
  out.name = a.name + "+" + b.name;
  out.frameCount = a.frameCount + b.frameCount - blend;
  out.translations.resize(size_t(out.frameCount) * J);
  out.rotations.resize(size_t(out.frameCount) * J);
  for (int k = 0; k < b.frameCount; ++k) {
    int f = start + k;
    for (int j = 0; j < J; ++j) {
      if (k < blend) {
        double w = double(k + 1) / double(blend + 1);
        w = w * w * (3 - 2 * w);  // smoothstep: no velocity jump at either end
        out.translation(f, j) = lerp(a.translation(f, j), b.translation(k, j), w);
        out.rotation(f, j) = slerp(a.rotation(f, j), b.rotation(k, j), w);
      } else {
        out.translation(f, j) = b.translation(k, j);
        out.rotation(f, j) = b.rotation(k, j);
      }
    }
  }
  return out;
}

// --- key-pose interpolation ------------------------------------------------

KeyPose keyPoseAt(const Clip& clip, int f) {
  KeyPose k;
  k.time = f * clip.frameTime;
  const int J = clip.jointCount();
  k.translations.assign(&clip.translation(f, 0), &clip.translation(f, 0) + J);
  k.rotations.assign(&clip.rotation(f, 0), &clip.rotation(f, 0) + J);
  return k;
}

namespace {
// Interpolation parameter of t between knots a and b, allowing extrapolation.
double param(double t, double a, double b) { return b > a ? (t - a) / (b - a) : 0.0; }
Quat qlerp(Quat a, Quat b, double t) { return slerp(a, b, t); }
Vec3 vlerp(Vec3 a, Vec3 b, double t) { return lerp(a, b, t); }

// Barry-Goldman pyramid for a Catmull-Rom segment between p1 and p2
// (knot times t0 < t1 < t2 < t3), any type with an interpolation function.
template <class T, class L>
T barryGoldman(const T& p0, const T& p1, const T& p2, const T& p3, double t0, double t1, double t2, double t3, double t,
               L interp) {
  T a1 = interp(p0, p1, param(t, t0, t1));
  T a2 = interp(p1, p2, param(t, t1, t2));
  T a3 = interp(p2, p3, param(t, t2, t3));
  T b1 = interp(a1, a2, param(t, t0, t2));
  T b2 = interp(a2, a3, param(t, t1, t3));
  return interp(b1, b2, param(t, t1, t2));
}
}  // namespace

Clip interpolateKeyPoses(std::shared_ptr<const Skeleton> skeleton, const std::vector<KeyPose>& keys, double frameTime) {
  Clip out;
  out.skeleton = skeleton;
  out.frameTime = frameTime;
  if (keys.empty()) return out;
  const int J = skeleton->jointCount();
  const double T = keys.back().time - keys.front().time;
  const int n = int(std::lround(T / frameTime)) + 1;
  out.frameCount = n;
  out.translations.resize(size_t(n) * J);
  out.rotations.resize(size_t(n) * J);
  const int K = int(keys.size());
  int seg = 0;
  for (int f = 0; f < n; ++f) {
    double t = keys.front().time + f * frameTime;
    while (seg + 1 < K - 1 && t > keys[seg + 1].time) ++seg;
    int i1 = seg, i2 = std::min(seg + 1, K - 1);
    int i0 = std::max(i1 - 1, 0), i3 = std::min(i2 + 1, K - 1);
    // Phantom knots at the ends mirror the neighbouring interval.
    double t1 = keys[i1].time, t2 = keys[i2].time;
    double t0 = i0 == i1 ? t1 - (t2 - t1) : keys[i0].time;
    double t3 = i3 == i2 ? t2 + (t2 - t1) : keys[i3].time;
    for (int j = 0; j < J; ++j) {
      if (i1 == i2) {
        out.translation(f, j) = keys[i1].translations[j];
        out.rotation(f, j) = keys[i1].rotations[j];
        continue;
      }
      out.translation(f, j) = barryGoldman(keys[i0].translations[j], keys[i1].translations[j], keys[i2].translations[j],
                                           keys[i3].translations[j], t0, t1, t2, t3, t, vlerp);
      out.rotation(f, j) = normalized(barryGoldman(keys[i0].rotations[j], keys[i1].rotations[j], keys[i2].rotations[j],
                                                   keys[i3].rotations[j], t0, t1, t2, t3, t, qlerp));
    }
  }
  return out;
}

// --- key-frame extraction --------------------------------------------------

std::vector<int> extractKeyFrames(const Clip& clip, double tolerance) {
  const int n = clip.frameCount, J = clip.jointCount();
  if (n == 0) return {};
  if (n == 1) return {0};
  std::vector<float> P = clipPositions(clip);
  auto at = [&](int f, int j) {
    const float* p = &P[(size_t(f) * J + j) * 3];
    return Vec3{p[0], p[1], p[2]};
  };
  std::vector<char> keep(n, 0);
  keep[0] = keep[n - 1] = 1;
  // Iterative Douglas-Peucker over frame ranges.
  std::vector<std::pair<int, int>> stack = {{0, n - 1}};
  while (!stack.empty()) {
    auto [a, b] = stack.back();
    stack.pop_back();
    if (b - a < 2) continue;
    double worst = -1;
    int worstF = -1;
    for (int f = a + 1; f < b; ++f) {
      double t = double(f - a) / double(b - a);
      double e = 0;
      for (int j = 0; j < J; ++j) e = std::max(e, length(at(f, j) - lerp(at(a, j), at(b, j), t)));
      if (e > worst) {
        worst = e;
        worstF = f;
      }
    }
    if (worst > tolerance) {
      keep[worstF] = 1;
      stack.push_back({a, worstF});
      stack.push_back({worstF, b});
    }
  }
  std::vector<int> out;
  for (int f = 0; f < n; ++f)
    if (keep[f]) out.push_back(f);
  return out;
}

}  // namespace ms
