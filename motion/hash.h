// FNV-1a, 64 bit: content hashes for incremental import (not cryptographic).
#pragma once

#include <cstddef>
#include <cstdint>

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

}  // namespace ms
