// Fast scan of many descriptors: each block's values (square roots of
// histogram bins, in [0, 1]) quantised to bytes, blocks padded to 16 bytes,
// squared differences summed in integers (SSE2 where available). Used by the
// improved method's search and evaluation; quantisation moves a block
// distance by at most sqrt(bins) / 510.
#pragma once

#include <cstdint>
#include <vector>

#include "retrieval/histogram_descriptor.h"

namespace ms {

// Blocks are stored heaviest first, so that a partial sum can prune a target
// early (every block adds a non-negative term).
struct ScanLayout {
  std::vector<int> block;           // per position: the DescriptorLayout block stored there
  std::vector<int> offsets, sizes;  // per position, bytes; offsets multiples of 16
  std::vector<int> chunks;          // per position, 16-byte chunks
  std::vector<float> weights;       // per position, block weight / (255 * weight sum)
  std::vector<float> weights4;      // the same, padded with zeros to a multiple of 4 positions
  int stride = 0;                   // bytes per descriptor, multiple of 16
};

ScanLayout scanLayout(const DescriptorLayout& layout);
// Writes layout.stride bytes (padding zeroed).
void quantiseDescriptor(const float* descriptor, const DescriptorLayout& layout, const ScanLayout& scan,
                        std::uint8_t* out);
// Same value as dissimilarity() on the dequantised descriptors. With a
// bound, may stop early and return some value > bound once the partial sum
// exceeds it (exact whenever the result is <= bound).
float scanDissimilarity(const std::uint8_t* q, const std::uint8_t* t, const ScanLayout& scan,
                        float bound = 3.4e38f);

}  // namespace ms
