// FNV-1a, 64 bit: content hashes for incremental import and in-memory keys (not cryptographic).
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace ms {

class Fnv1a {
 public:
  void add(const void* data, std::size_t n) {
    auto p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) {
      h_ ^= p[i];
      h_ *= 0x100000001b3ull;
    }
  }
  std::uint64_t value() const { return h_; }

 private:
  std::uint64_t h_ = 0xcbf29ce484222325ull;
};

// FNV-1a's step over 64-bit words instead of bytes (one multiply per value):
// the program's keys (the canvas cache, a sketch's refinement key). Sketch
// files store the refinement key (saved motion "sketch_key"), so neither the
// scheme nor its start may change: the start is 1469598103934665603, FNV's
// offset basis short of its last digit, as these keys have always begun.
class Fnv1aWords {
 public:
  void add(std::uint64_t word) { h_ = (h_ ^ word) * 0x100000001b3ull; }
  void add(double v) {  // its bits (0.0 and -0.0 differ)
    std::uint64_t b;
    std::memcpy(&b, &v, sizeof b);
    add(b);
  }
  std::uint64_t value() const { return h_; }

 private:
  std::uint64_t h_ = 1469598103934665603ull;
};

}  // namespace ms
