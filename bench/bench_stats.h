// Benchmark support: the median the benchmarks report. Header-only: each
// bench_*.cpp is one program (bench/CMakeLists.txt).
#pragma once

#include <algorithm>
#include <vector>

namespace ms::bench {

// The upper median (element n / 2 after sorting); 0 for none.
inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

}  // namespace ms::bench
