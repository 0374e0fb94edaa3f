// Switching mapping tables by a glove gesture (issue 19: "switched by a key or
// by a glove gesture, cross-faded"): a hand shape held for holdSeconds fires
// once; it fires again only after the hand has clearly left the shape
// (hysteresis: some finger the shape constrains past its threshold by
// releaseMarginDeg). Pure: fed samples, no clock of its own.
#pragma once

#include <array>

#include "puppet/mapping_table.h"

namespace ms::puppet {

struct HandShape {
  // Per glove angle (thumb first, proximal then middle): the shape needs the angle >= curledDeg
  // (curled), <= openDeg (open), or either (don't care).
  enum class Finger { curled, open, any };
  std::array<Finger, kGloveAngles> want{};
  double curledDeg = 70, openDeg = 30;  // inside the shape
  double releaseMarginDeg = 20;         // leaving it needs this much beyond the threshold
  double holdSeconds = 0.4;
};
// The default: every finger fully curled except the thumb, which is open (a "thumbs up").
HandShape thumbsUpShape();

class GestureDetector {
 public:
  explicit GestureDetector(HandShape shape = thumbsUpShape()) : shape_(shape) {}
  // One sample at time t (seconds, not decreasing). True exactly once per held gesture.
  bool update(double t, const GloveAngles& h);
  bool inShape(const GloveAngles& h) const;   // the tight test
  bool released(const GloveAngles& h) const;  // clearly out of it (the loose test)
  bool armed() const { return armed_; }
  const HandShape& shape() const { return shape_; }
  void reset();

 private:
  HandShape shape_;
  bool armed_ = true;
  bool holding_ = false;
  double since_ = 0;
};

}  // namespace ms::puppet
