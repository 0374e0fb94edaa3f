#include "motion/clip.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace ms {

namespace {
constexpr double kDeg = M_PI / 180.0;
const Vec3 kAxes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
}  // namespace

Quat eulerToQuat(const Channel* ch, const double* deg, int count) {
  Quat q;
  for (int i = 0; i < count; ++i) q = q * axisAngle(kAxes[channelAxis(ch[i])], deg[i] * kDeg);
  return q;
}

void quatToEuler(Quat q, const Channel* ch, double* deg) {
  // R = R_a(t0) R_b(t1) R_c(t2) with axes a, b, c distinct. With the
  // permutation sign s = +1 for cyclic (XYZ, YZX, ZXY) and -1 otherwise:
  //   t1 = asin(s * R[a][c]), t0 = atan2(-s R[b][c], R[c][c]),
  //   t2 = atan2(-s R[a][b], R[a][a]).
  int a = channelAxis(ch[0]), b = channelAxis(ch[1]), c = channelAxis(ch[2]);
  double s = ((b - a + 3) % 3 == 1) ? 1.0 : -1.0;
  Mat3 r = toMatrix(q);
  const auto& m = r.m;
  double sy = std::clamp(s * m[a][c], -1.0, 1.0);
  double t0, t1 = std::asin(sy), t2;
  if (std::abs(sy) < 0.9999999) {
    t0 = std::atan2(-s * m[b][c], m[c][c]);
    t2 = std::atan2(-s * m[a][b], m[a][a]);
  } else {
    // Gimbal lock: only t0 +- t2 is defined; put it all in t0.
    t2 = 0;
    t0 = std::atan2(s * m[c][b], m[b][b]);
  }
  deg[0] = t0 / kDeg;
  deg[1] = t1 / kDeg;
  deg[2] = t2 / kDeg;
}

Clip clipFromChannels(std::shared_ptr<const Skeleton> skeleton, double frameTime, int frameCount,
                      const std::vector<double>& values) {
  Clip clip;
  clip.skeleton = skeleton;
  clip.frameTime = frameTime;
  clip.frameCount = frameCount;
  const Skeleton& s = *skeleton;
  const int J = s.jointCount(), C = s.channelCount();
  assert(values.size() == size_t(frameCount) * C);
  clip.translations.resize(size_t(frameCount) * J);
  clip.rotations.resize(size_t(frameCount) * J);
  // Per joint: which channels are rotations, which positions.
  struct Layout {
    Channel rot[8];
    int rotIndex[8];
    int nrot = 0;
    int pos[3] = {-1, -1, -1};
  };
  std::vector<Layout> lay(J);
  auto offsets = s.channelOffsets();
  for (int j = 0; j < J; ++j) {
    const auto& chs = s.joints[j].channels;
    for (int k = 0; k < int(chs.size()); ++k) {
      if (isRotation(chs[k])) {
        if (lay[j].nrot < 8) {
          lay[j].rot[lay[j].nrot] = chs[k];
          lay[j].rotIndex[lay[j].nrot++] = offsets[j] + k;
        }
      } else {
        lay[j].pos[channelAxis(chs[k])] = offsets[j] + k;
      }
    }
  }
  for (int f = 0; f < frameCount; ++f) {
    const double* v = values.data() + size_t(f) * C;
    for (int j = 0; j < J; ++j) {
      const Layout& L = lay[j];
      Vec3 t = s.joints[j].offset;
      if (L.pos[0] >= 0 || L.pos[1] >= 0 || L.pos[2] >= 0) {
        // Position channels replace the offset on the axes they name.
        for (int a = 0; a < 3; ++a)
          if (L.pos[a] >= 0) t[a] = v[L.pos[a]];
      }
      double deg[8];
      for (int k = 0; k < L.nrot; ++k) deg[k] = v[L.rotIndex[k]];
      clip.translations[size_t(f) * J + j] = t;
      clip.rotations[size_t(f) * J + j] = eulerToQuat(L.rot, deg, L.nrot);
    }
  }
  return clip;
}

std::vector<double> channelsFromClip(const Clip& clip) {
  const Skeleton& s = *clip.skeleton;
  const int J = s.jointCount(), C = s.channelCount();
  std::vector<double> out(size_t(clip.frameCount) * C);
  auto offsets = s.channelOffsets();
  for (int f = 0; f < clip.frameCount; ++f) {
    double* v = out.data() + size_t(f) * C;
    for (int j = 0; j < J; ++j) {
      const auto& chs = s.joints[j].channels;
      Channel rot[3];
      int rotIndex[3], nrot = 0;
      const Vec3& t = clip.translation(f, j);
      for (int k = 0; k < int(chs.size()); ++k) {
        if (isRotation(chs[k])) {
          if (nrot < 3) {
            rot[nrot] = chs[k];
            rotIndex[nrot++] = offsets[j] + k;
          }
        } else {
          v[offsets[j] + k] = t[channelAxis(chs[k])];
        }
      }
      if (nrot > 0) {
        // Fewer than three axes: complete the order with the missing axes
        // (their angles are zero for a rotation read from these channels).
        Channel order[3];
        bool used[3] = {false, false, false};
        for (int k = 0; k < nrot; ++k) {
          order[k] = rot[k];
          used[channelAxis(rot[k])] = true;
        }
        for (int a = 0, k = nrot; a < 3 && k < 3; ++a)
          if (!used[a]) order[k++] = static_cast<Channel>(int(Channel::Xrotation) + a);
        double deg[3];
        quatToEuler(clip.rotation(f, j), order, deg);
        for (int k = 0; k < nrot; ++k) v[rotIndex[k]] = deg[k];
      }
    }
  }
  return out;
}

Clip restClip(std::shared_ptr<const Skeleton> skeleton, int frames, double frameTime) {
  Clip c;
  c.skeleton = skeleton;
  c.frameTime = frameTime;
  c.frameCount = frames;
  const int J = skeleton->jointCount();
  c.translations.resize(size_t(frames) * J);
  c.rotations.assign(size_t(frames) * J, Quat{});
  for (int f = 0; f < frames; ++f)
    for (int j = 0; j < J; ++j) c.translations[size_t(f) * J + j] = skeleton->joints[j].offset;
  return c;
}

}  // namespace ms
