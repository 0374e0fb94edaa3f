// Sections: quaternion log/exp; tangents; one segment (rotations,
// translations, held feet); whole track; rebuild around a key.
#include "motion/key_poses.h"

#include <algorithm>
#include <cmath>

#include "motion/forward_kinematics.h"
#include "motion/key_fit.h"

namespace ms {

namespace {

// --- quaternion log / exp (rotation vectors, radians) -----------------------

// Below 30 degrees (|v|^2 < 1/4; exp: theta^2 < 1/4) by their series, which
// stay within 3e-5 relative of the exact functions there at a fraction of
// the cost (extraction evaluates them per joint per frame many times).
Vec3 logQuat(Quat q) {
  if (q.w < 0) q = Quat{-q.w, -q.x, -q.y, -q.z};
  const Vec3 v{q.x, q.y, q.z};
  const double s2 = dot(v, v);
  if (s2 < 0.25)  // 2 asin(s) / s
    return v * (2.0 * (1 + s2 * (1.0 / 6 + s2 * (3.0 / 40 + s2 * (15.0 / 336 + s2 * (105.0 / 3456))))));
  const double s = std::sqrt(s2);
  return v * (2.0 * std::atan2(s, q.w) / s);
}

Quat expVec(Vec3 v) {
  const double t2 = dot(v, v);
  if (t2 < 0.25) {  // cos(t/2), sin(t/2)/t by their series in t^2
    const double x = t2 * 0.25;
    const double c = 1 - x * (1.0 / 2 - x * (1.0 / 24 - x * (1.0 / 720 - x * (1.0 / 40320))));
    const double s = 0.5 * (1 - x * (1.0 / 6 - x * (1.0 / 120 - x * (1.0 / 5040 - x * (1.0 / 362880)))));
    return normalized(Quat{c, v.x * s, v.y * s, v.z * s});
  }
  const double th = std::sqrt(t2);
  const double s = std::sin(th * 0.5) / th;
  return Quat{std::cos(th * 0.5), v.x * s, v.y * s, v.z * s};
}

}  // namespace

Vec3 detail::relativeLog(Quat a, Quat b) { return logQuat(conjugate(a) * b); }

namespace {
using detail::relativeLog;

// --- tangents: non-uniform Catmull-Rom (Bessel) -----------------------------

// Weights w[m] such that sum_m w[m] p(x[m]) is the derivative at x[c] of
// the polynomial through the n points (n <= 5, x increasing): the
// Lagrange basis differentiated. With n = 3 this is the non-uniform
// Catmull-Rom (Bessel) tangent; n = 2 the chord's slope.
void derivativeWeights(const double* x, int n, int c, double* w) {
  for (int m = 0; m < n; ++m) {
    if (m == c) {
      double sum = 0;
      for (int k = 0; k < n; ++k)
        if (k != c) sum += 1.0 / (x[c] - x[k]);
      w[m] = sum;
      continue;
    }
    double num = 1, den = 1;
    for (int k = 0; k < n; ++k) {
      if (k == m) continue;
      den *= x[m] - x[k];
      if (k != c) num *= x[c] - x[k];
    }
    w[m] = num / den;
  }
}

struct Hermite {
  double h00, h10, h01, h11;
};
Hermite hermite(double u) {
  const double u2 = u * u, u3 = u2 * u;
  return {2 * u3 - 3 * u2 + 1, u3 - 2 * u2 + u, -2 * u3 + 3 * u2, u3 - u2};
}

double smoothstep(double u) { return u * u * (3 - 2 * u); }

}  // namespace

// --- one segment -----------------------------------------------------------

namespace detail {

namespace {
// The limbs' ends between keys a = keys[s] and b = keys[s + 1]: a foot
// planted at both keys within the radius is held (its position lerped, its
// rotation slerped, both eased); every other limb end follows a Hermite
// curve of its own world position and world rotation through the keys,
// tangents from the keys' limb tangents (captured) or the same polynomial
// rule as the joints, reached by two-bone IK.
void followLimbPaths(const Skeleton& sk, std::span<const KeyRef> keys, int s, const int* win, int nwin,
                     const double* weightsA, const double* weightsB, int nA, int offB, int nB, bool captured,
                     const FootRig& rig, const KeyInterpolationOptions& o, int frames, Vec3* T, Quat* R) {
  const int J = sk.jointCount();
  const KeyRef& a = keys[s];
  const KeyRef& b = keys[s + 1];
  const bool anyHeld =
      o.holdPlantedFeet && a.planted && b.planted && ((a.planted[0] && b.planted[0]) || (a.planted[1] && b.planted[1]));
  if (!o.limbPaths && !anyHeld) return;
  // FK of the keys of the union window (at most 6; only a and b when no
  // limb follows its own path).
  if (!o.limbPaths) {
    win += s - win[0];
    nwin = 2;
  }
  std::vector<Vec3> P(size_t(nwin) * J);
  std::vector<Quat> W(size_t(nwin) * J);
  for (int m = 0; m < nwin; ++m)
    poseWorldPositions(sk, keys[win[m]].translations, keys[win[m]].rotations, &P[size_t(m) * J], &W[size_t(m) * J]);
  const int ma = s - win[0], mb = s + 1 - win[0];
  const double dt = b.frame - a.frame;
  for (int limb = 0; limb < kLimbCount; ++limb) {
    const TwoBoneChain& c = rig.limb(limb);
    if (!c.valid()) continue;
    const int e = c.end;
    const Vec3 pa = P[size_t(ma) * J + e], pb = P[size_t(mb) * J + e];
    const Quat wa = W[size_t(ma) * J + e], wb = W[size_t(mb) * J + e];
    const bool held = limb < 2 && a.planted && b.planted && a.planted[limb] && b.planted[limb] &&
                      std::hypot(pb.x - pa.x, pb.z - pa.z) <= o.plantRadius;
    if (held && o.holdPlantedFeet) {
      for (int i = 1; i < frames - 1; ++i) {
        const double w = smoothstep(i / dt);
        const Quat footW = slerp(wa, wb, w);
        solveTwoBoneIk(sk, c, T + size_t(i) * J, R + size_t(i) * J, lerp(pa, pb, w), &footW);
      }
      continue;
    }
    if (!o.limbPaths) continue;
    Vec3 va{}, vb{}, ra{}, rb{};
    for (int m = 0; m < nA; ++m) {
      const int u = m;  // index into the union window (it starts with a's)
      va = va + P[size_t(u) * J + e] * weightsA[m];
      if (u != ma) ra = ra + relativeLog(wa, W[size_t(u) * J + e]) * weightsA[m];
    }
    for (int m = 0; m < nB; ++m) {
      const int u = offB + m;
      vb = vb + P[size_t(u) * J + e] * weightsB[m];
      if (u != mb) rb = rb + relativeLog(wb, W[size_t(u) * J + e]) * weightsB[m];
    }
    if (captured && a.limbTangents) {
      va = a.limbTangents[2 * limb];
      ra = a.limbTangents[2 * limb + 1];
    }
    if (captured && b.limbTangents) {
      vb = b.limbTangents[2 * limb];
      rb = b.limbTangents[2 * limb + 1];
    }
    const Vec3 r = relativeLog(wa, wb);
    for (int i = 1; i < frames - 1; ++i) {
      const Hermite h = hermite(i / dt);
      const Vec3 target = pa * h.h00 + va * (dt * h.h10) + pb * h.h01 + vb * (dt * h.h11);
      const Quat endW = wa * expVec(ra * (dt * h.h10) + r * h.h01 + rb * (dt * h.h11));
      solveTwoBoneIk(sk, c, T + size_t(i) * J, R + size_t(i) * J, target, &endW);
    }
  }
}
}  // namespace

void interpolateSegment(const Skeleton& sk, std::span<const KeyRef> keys, int s, const FootRig* rig,
                        const KeyInterpolationOptions& o, Vec3* T, Quat* R) {
  const int K = int(keys.size()), J = sk.jointCount();
  const KeyRef& a = keys[s];
  const KeyRef& b = keys[s + 1];
  const double dt = b.frame - a.frame;
  const int frames = b.frame - a.frame + 1;
  // Neighbourhoods of keys a and b for their tangents.
  const int wide = tangentReach(o);
  const bool captured = carriesTangents(o.tangents);
  auto window = [&](int i, int* idx, double* x) {
    const int lo = std::max(0, i - wide), hi = std::min(K - 1, i + wide);
    int m = 0;
    for (int k = lo; k <= hi; ++k, ++m) {
      idx[m] = k;
      x[m] = keys[k].frame;
    }
    return m;
  };
  int ia[5], ib[5];
  double xa[5], xb[5], wa[5], wb[5];
  const int na = window(s, ia, xa), nb = window(s + 1, ib, xb);
  derivativeWeights(xa, na, s - ia[0], wa);
  derivativeWeights(xb, nb, s + 1 - ib[0], wb);
  for (int j = 0; j < J; ++j) {
    // Rotation: h in a's tangent space; tangents as angular velocities, each
    // in its key's own frame.
    const Quat qa = a.rotations[j], qb = b.rotations[j];
    const Vec3 r = relativeLog(qa, qb);
    Vec3 ma{}, mb{};
    for (int m = 0; m < na; ++m)
      if (ia[m] != s) ma = ma + relativeLog(qa, keys[ia[m]].rotations[j]) * wa[m];
    for (int m = 0; m < nb; ++m)
      if (ib[m] != s + 1) mb = mb + relativeLog(qb, keys[ib[m]].rotations[j]) * wb[m];
    if (captured && a.rotationTangents) ma = a.rotationTangents[j];
    if (captured && b.rotationTangents) mb = b.rotationInTangents ? b.rotationInTangents[j] : b.rotationTangents[j];
    ma = ma * dt;
    mb = mb * dt;
    // Translation: the same curve on the vectors (constant offsets stay exact).
    const Vec3 ta = a.translations[j], tb = b.translations[j];
    const bool moves = sk.hasPositionChannels(j);
    Vec3 va{}, vb{};
    if (moves) {
      for (int m = 0; m < na; ++m) va = va + keys[ia[m]].translations[j] * wa[m];
      for (int m = 0; m < nb; ++m) vb = vb + keys[ib[m]].translations[j] * wb[m];
      if (captured && a.translationTangents) va = a.translationTangents[j];
      if (captured && b.translationTangents)
        vb = b.translationInTangents ? b.translationInTangents[j] : b.translationTangents[j];
      va = va * dt;
      vb = vb * dt;
    }
    for (int i = 0; i < frames; ++i) {
      const Hermite h = hermite(dt > 0 ? i / dt : 0.0);
      const size_t at = size_t(i) * J + j;
      R[at] = i == 0 ? qa : (i == frames - 1 ? qb : qa * expVec(ma * h.h10 + r * h.h01 + mb * h.h11));
      T[at] = moves ? ta * h.h00 + va * h.h10 + tb * h.h01 + vb * h.h11 : (i == frames - 1 ? tb : ta);
    }
  }
  if (rig && (o.holdPlantedFeet || o.limbPaths) && frames > 2) {
    // The union of the two tangent windows: keys ia[0] .. ib[nb-1].
    int win[6];
    int nwin = 0;
    for (int k = ia[0]; k <= ib[nb - 1]; ++k) win[nwin++] = k;
    followLimbPaths(sk, keys, s, win, nwin, wa, wb, na, ib[0] - ia[0], nb, captured, *rig, o, frames, T, R);
  }
}

}  // namespace detail

// --- whole track -----------------------------------------------------------

// Velocity of a sampled curve at frame f, as the slope of the least-squares
// line through frames f-m .. f+m (clamped to the clip): the first-derivative
// Savitzky-Golay filter, so the capture's frame-to-frame jitter (about 1 cm
// at the knees of the Bandai Namco walks) does not tilt the tangents.
// `delta(g)` is frame g's value relative to frame f's.
template <class Delta>
Vec3 fittedSlope(int f, int n, int m, Delta delta) {
  Vec3 num{};
  double den = 0;
  for (int k = -m; k <= m; ++k) {
    const int g = f + k;
    if (g < 0 || g >= n || k == 0) continue;
    num = num + delta(g) * double(k);
    den += double(k) * k;
  }
  // Mean offset of the used frames (one-sided windows at the ends).
  return den > 0 ? num * (1.0 / den) : Vec3{};
}

void clipTangents(const Clip& c, std::vector<Vec3>& rot, std::vector<Vec3>& tra, int halfWindow) {
  const int n = c.frameCount, J = c.jointCount();
  rot.assign(size_t(n) * J, Vec3{});
  tra.assign(size_t(n) * J, Vec3{});
  if (n < 2) return;
  for (int f = 0; f < n; ++f)
    for (int j = 0; j < J; ++j) {
      const Quat q = c.rotation(f, j);
      const Vec3 t = c.translation(f, j);
      rot[size_t(f) * J + j] = fittedSlope(f, n, halfWindow, [&](int g) { return relativeLog(q, c.rotation(g, j)); });
      tra[size_t(f) * J + j] = fittedSlope(f, n, halfWindow, [&](int g) { return c.translation(g, j) - t; });
    }
}

void clipSideTangents(const Clip& c, std::vector<Vec3>& rotOut, std::vector<Vec3>& traOut, std::vector<Vec3>& rotIn,
                      std::vector<Vec3>& traIn) {
  const int n = c.frameCount, J = c.jointCount();
  rotOut.assign(size_t(n) * J, Vec3{});
  traOut.assign(size_t(n) * J, Vec3{});
  rotIn.assign(size_t(n) * J, Vec3{});
  traIn.assign(size_t(n) * J, Vec3{});
  if (n < 2) return;
  for (int f = 0; f < n; ++f)
    for (int j = 0; j < J; ++j) {
      const Quat q = c.rotation(f, j);
      const Vec3 t = c.translation(f, j);
      const size_t at = size_t(f) * J + j;
      // x'(f) ~ (-3 x(f) + 4 x(f+1) - x(f+2)) / 2, with x(f) = 0 in f's frame.
      if (f + 2 < n) {
        rotOut[at] = relativeLog(q, c.rotation(f + 1, j)) * 2.0 - relativeLog(q, c.rotation(f + 2, j)) * 0.5;
        traOut[at] = (c.translation(f + 1, j) - t) * 2.0 - (c.translation(f + 2, j) - t) * 0.5;
      } else if (f + 1 < n) {
        rotOut[at] = relativeLog(q, c.rotation(f + 1, j));
        traOut[at] = c.translation(f + 1, j) - t;
      }
      if (f >= 2) {
        rotIn[at] = relativeLog(c.rotation(f - 1, j), q) * 2.0 - relativeLog(c.rotation(f - 2, j), q) * 0.5;
        traIn[at] = (t - c.translation(f - 1, j)) * 2.0 - (t - c.translation(f - 2, j)) * 0.5;
      } else if (f >= 1) {
        rotIn[at] = relativeLog(c.rotation(f - 1, j), q);
        traIn[at] = t - c.translation(f - 1, j);
      }
    }
}

std::vector<Vec3> clipLimbTangents(const Clip& c, const FootRig& rig, int halfWindow) {
  const int n = c.frameCount, J = c.jointCount();
  std::vector<Vec3> out(size_t(n) * kLimbCount * 2);
  if (n < 2) return out;
  std::vector<Vec3> P(size_t(n) * J);
  std::vector<Quat> W(size_t(n) * J);
  for (int f = 0; f < n; ++f)
    poseWorldPositions(*c.skeleton, &c.translation(f, 0), &c.rotation(f, 0), &P[size_t(f) * J], &W[size_t(f) * J]);
  for (int f = 0; f < n; ++f)
    for (int limb = 0; limb < kLimbCount; ++limb) {
      const int e = rig.limb(limb).end;
      if (e < 0) continue;
      const Quat q = W[size_t(f) * J + e];
      const Vec3 p = P[size_t(f) * J + e];
      out[(size_t(f) * kLimbCount + limb) * 2] =
          fittedSlope(f, n, halfWindow, [&](int g) { return P[size_t(g) * J + e] - p; });
      out[(size_t(f) * kLimbCount + limb) * 2 + 1] =
          fittedSlope(f, n, halfWindow, [&](int g) { return relativeLog(q, W[size_t(g) * J + e]); });
    }
  return out;
}

KeyPoseTrack keyPoseTrack(const Clip& clip, std::span<const int> frames, std::span<const std::uint8_t> planted,
                          KeyTangents tangents, const FootRig* rig, int tangentHalfWindow) {
  KeyPoseTrack t;
  t.skeleton = clip.skeleton;
  t.frameTime = clip.frameTime;
  t.frameCount = clip.frameCount;
  const int J = clip.jointCount();
  for (int f : frames) {
    t.frames.push_back(f);
    t.translations.insert(t.translations.end(), &clip.translation(f, 0), &clip.translation(f, 0) + J);
    t.rotations.insert(t.rotations.end(), &clip.rotation(f, 0), &clip.rotation(f, 0) + J);
    const bool have = planted.size() >= size_t(f) * 2 + 2;
    t.planted.push_back(have ? planted[size_t(f) * 2] : 0);
    t.planted.push_back(have ? planted[size_t(f) * 2 + 1] : 0);
  }
  if (carriesTangents(tangents)) {
    std::vector<Vec3> rot, tra, rotIn, traIn;
    if (tangents != KeyTangents::captured)
      clipSideTangents(clip, rot, tra, rotIn, traIn);
    else
      clipTangents(clip, rot, tra, tangentHalfWindow);
    auto take = [&](std::vector<Vec3>& to, const std::vector<Vec3>& from, int f) {
      to.insert(to.end(), &from[size_t(f) * J], &from[size_t(f) * J] + J);
    };
    for (int f : frames) {
      take(t.rotationTangents, rot, f);
      take(t.translationTangents, tra, f);
      if (!rotIn.empty()) {
        take(t.rotationInTangents, rotIn, f);
        take(t.translationInTangents, traIn, f);
      }
    }
    if (tangents == KeyTangents::fitted) {
      // Each segment's pair fitted to the capture between its keys; the ends keep the capture's.
      for (size_t k = 0; k + 1 < frames.size(); ++k) {
        const size_t a = size_t(frames[k]) * J, b = size_t(frames[k + 1]) * J;
        fitSegmentTangents(clip, frames[k], frames[k + 1], &rot[a], &tra[a], &rotIn[b], &traIn[b],
                           &t.rotationTangents[k * J], &t.translationTangents[k * J],
                           &t.rotationInTangents[(k + 1) * J], &t.translationInTangents[(k + 1) * J]);
      }
    }
    if (rig) {
      const std::vector<Vec3> limbs = clipLimbTangents(clip, *rig, tangentHalfWindow);
      const size_t L = kLimbCount * 2;
      for (int f : frames) t.limbTangents.insert(t.limbTangents.end(), &limbs[f * L], &limbs[f * L] + L);
    }
  }
  return t;
}

namespace {
std::vector<detail::KeyRef> keyRefs(const KeyPoseTrack& t) {
  std::vector<detail::KeyRef> refs(t.keyCount());
  for (int k = 0; k < t.keyCount(); ++k)
    refs[k] = {t.frames[k],
               t.keyTranslations(k),
               t.keyRotations(k),
               &t.planted[size_t(k) * 2],
               t.rotationTangents.empty() ? nullptr : &t.rotationTangents[size_t(k) * t.jointCount()],
               t.translationTangents.empty() ? nullptr : &t.translationTangents[size_t(k) * t.jointCount()],
               t.limbTangents.empty() ? nullptr : &t.limbTangents[size_t(k) * kLimbCount * 2],
               t.rotationInTangents.empty() ? nullptr : &t.rotationInTangents[size_t(k) * t.jointCount()],
               t.translationInTangents.empty() ? nullptr : &t.translationInTangents[size_t(k) * t.jointCount()]};
  return refs;
}

// Segments [s0, s1] of the track into clip (frames already sized).
void buildSegments(const KeyPoseTrack& t, const std::vector<detail::KeyRef>& refs, int s0, int s1, const FootRig* rig,
                   const KeyInterpolationOptions& o, Clip& c) {
  for (int s = std::max(0, s0); s <= std::min(s1, t.keyCount() - 2); ++s)
    detail::interpolateSegment(*t.skeleton, refs, s, rig, o, &c.translation(t.frames[s], 0),
                               &c.rotation(t.frames[s], 0));
}

void holdEnds(const KeyPoseTrack& t, Clip& c) {
  const int J = t.jointCount(), K = t.keyCount();
  for (int f = 0; f < t.frames[0]; ++f)
    for (int j = 0; j < J; ++j) {
      c.translation(f, j) = t.keyTranslations(0)[j];
      c.rotation(f, j) = t.keyRotations(0)[j];
    }
  for (int f = t.frames[K - 1]; f < t.frameCount; ++f)
    for (int j = 0; j < J; ++j) {
      c.translation(f, j) = t.keyTranslations(K - 1)[j];
      c.rotation(f, j) = t.keyRotations(K - 1)[j];
    }
}
}  // namespace

Clip buildKeyPoseClip(const KeyPoseTrack& t, const FootRig* rig, const KeyInterpolationOptions& o) {
  Clip c;
  c.skeleton = t.skeleton;
  c.frameTime = t.frameTime;
  c.frameCount = t.frameCount;
  const int J = t.jointCount();
  c.translations.resize(size_t(t.frameCount) * J);
  c.rotations.resize(size_t(t.frameCount) * J);
  if (t.keyCount() == 0 || t.frameCount == 0) return c;
  holdEnds(t, c);
  buildSegments(t, keyRefs(t), 0, t.keyCount() - 2, rig, o, c);
  return c;
}

void rebuildAroundKey(const KeyPoseTrack& t, int key, const FootRig* rig, const KeyInterpolationOptions& o, Clip& c) {
  if (t.keyCount() == 0 || c.frameCount != t.frameCount) return;
  if (key == 0 || key == t.keyCount() - 1) holdEnds(t, c);
  const int wide = tangentReach(o);
  buildSegments(t, keyRefs(t), key - 1 - wide, key + wide, rig, o, c);
}

}  // namespace ms
