#include "puppet/gesture.h"

namespace ms::puppet {

HandShape thumbsUpShape() {
  HandShape s;
  s.want.fill(HandShape::Finger::curled);
  s.want[0] = s.want[1] = HandShape::Finger::open;
  return s;
}

bool GestureDetector::inShape(const GloveAngles& h) const {
  for (int k = 0; k < kGloveAngles; ++k) {
    auto w = shape_.want[size_t(k)];
    if (w == HandShape::Finger::curled && !(h[size_t(k)] >= shape_.curledDeg)) return false;
    if (w == HandShape::Finger::open && !(h[size_t(k)] <= shape_.openDeg)) return false;
  }
  return true;
}

bool GestureDetector::released(const GloveAngles& h) const {
  // Out of the shape by a margin on at least one constrained angle.
  for (int k = 0; k < kGloveAngles; ++k) {
    auto w = shape_.want[size_t(k)];
    if (w == HandShape::Finger::curled && h[size_t(k)] < shape_.curledDeg - shape_.releaseMarginDeg) return true;
    if (w == HandShape::Finger::open && h[size_t(k)] > shape_.openDeg + shape_.releaseMarginDeg) return true;
  }
  return false;
}

bool GestureDetector::update(double t, const GloveAngles& h) {
  if (!armed_) {
    if (released(h)) armed_ = true, holding_ = false;
    return false;
  }
  if (!inShape(h)) {
    holding_ = false;
    return false;
  }
  if (!holding_) holding_ = true, since_ = t;
  if (t - since_ >= shape_.holdSeconds) {
    armed_ = false, holding_ = false;
    return true;
  }
  return false;
}

void GestureDetector::reset() { armed_ = true, holding_ = false, since_ = 0; }

}  // namespace ms::puppet
