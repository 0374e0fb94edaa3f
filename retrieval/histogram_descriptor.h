// Occurrence histograms and their dissimilarity (paper 000, sections 4.2.3
// and 4.2.4), and the improved histogram descriptor that is the default.
//
// A descriptor is a flat float vector made of blocks (one histogram each);
// the dissimilarity of two descriptors is the weighted mean over blocks of
// the Euclidean norm of their difference. With the paper's layout (four
// occurrence histograms of N = 8 or 32 bins, weight 1) that is exactly
// eq. 4.2: E(Q, T) = (1/M) sum_i ||Q(i) - T(i)||, M = 4.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "retrieval/histogram_features.h"

namespace ms {

enum class HistogramMethod { paper, improved };  // command line: "paper" | "default"

struct DescriptorBlock {
  std::string name;  // e.g. "l_wrist", "com_velocity", "l_wrist@1/2"
  int offset = 0, size = 0;
  float weight = 1;
};
struct DescriptorLayout {
  std::vector<DescriptorBlock> blocks;
  int size = 0;  // floats
  float weightSum = 0;
};

// Settings of the improved descriptor (defaults = the shipped default method).
// Every block is a histogram that sums to 1, stored as its square root
// (so block distances are Hellinger distances).
struct ImprovedSettings {
  // Weights of the block families (0 leaves a family out of the layout). The
  // defaults were chosen on half of the Bandai Namco styles and checked on the
  // other half (docs/search.md).
  float spatialWeight = 0.5f;      // the four whole-clip occurrence histograms (eq. 4.1), per joint
  float pyramidWeight = 0;         // the same over the first and second half of the clip (measured: no gain)
  float comVelocityWeight = 6;     // centre-of-mass ground velocity: 8 headings x 3 speeds + still
  float comVerticalWeight = 0.5f;  // centre-of-mass vertical velocity (down / still / up) and turning
  float jointVelocityWeight = 0.5f;  // each feature joint's velocity relative to the centre of mass, per joint
  float transitionWeight = 0;      // which axis each feature joint's symbol changes along (measured: no gain)
  float trunkWeight = 1;           // trunk lean: 5 pitch x 3 roll bins
  float reachWeight = 2;           // both wrists' height and reach relative to their shoulder
  bool mirrorInvariant = false;    // query also compared mirrored; the smaller dissimilarity wins
  bool operator==(const ImprovedSettings&) const = default;
};

const DescriptorLayout& paperLayout(int division);
DescriptorLayout improvedLayout(int division, const ImprovedSettings& s = {});

// Eq. 4.1: p(i, j) = count(i, j) / N for each feature joint i and region j,
// from a symbolised motion (frames x 4 symbols); 4 x division floats.
std::vector<float> occurrenceHistograms(const std::uint8_t* symbols, int frames, int division);

// Descriptor of a motion for a layout from paperLayout / improvedLayout.
std::vector<float> paperDescriptor(const BodyLocalMotion& m, int division);
std::vector<float> improvedDescriptor(const BodyLocalMotion& m, int division, const ImprovedSettings& s = {});
// Same, reusing the motion's symbol sequence (symbolSequence(m, division)).
std::vector<float> improvedDescriptor(const BodyLocalMotion& m, const std::vector<std::uint8_t>& symbols, int division,
                                      const ImprovedSettings& s = {});

// Weighted mean over blocks of ||q_b - t_b||, both of layout.size floats.
float dissimilarity(const float* q, const float* t, const DescriptorLayout& layout);

}  // namespace ms
