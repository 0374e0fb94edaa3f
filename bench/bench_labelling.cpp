// Labelling a figure from its strokes (sketch/stroke_labelling.h), the Suggest click's cost: a figure of 66
// long overlapping strokes (each limb gone over 13 times) read on the standard raster; arms hanging close
// beside the legs (read on a finer raster after the standard one loses their ends); and a scribble of rings,
// never read (no line ends: no finer raster is tried). Prints one JSON object: median ms over --repeat runs.
// Usage: bench_labelling [--repeat N]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "sketch/stroke_labelling.h"

using namespace ms;
using Clock = std::chrono::steady_clock;

namespace {
Stroke line(const std::vector<Vec2>& pts, std::mt19937& rng, double offset) {
  std::normal_distribution<double> n(0, offset);
  const Vec2 d{n(rng), n(rng)};
  Stroke s;
  double t = 0;
  for (size_t i = 1; i < pts.size(); ++i) {
    const int k = std::max(1, int(length(pts[i] - pts[i - 1]) / 3));
    for (int j = 0; j < k; ++j) {
      const Vec2 p = pts[i - 1] + (pts[i] - pts[i - 1]) * (double(j) / k) + d;
      s.points.push_back({p.x, p.y, t += 0.01, 1});
    }
  }
  s.points.push_back({pts.back().x + d.x, pts.back().y + d.y, t + 0.01, 1});
  return s;
}
std::vector<Vec2> ring(Vec2 c, double r) {
  std::vector<Vec2> p;
  for (int i = 0; i <= 40; ++i) p.push_back(c + Vec2{r * std::cos(2 * M_PI * i / 40), r * std::sin(2 * M_PI * i / 40)});
  return p;
}
// A stick figure, root at (400, 500); handX: how far out the hanging hands are (0: a T-pose).
Figure figure(int goes, double handX, std::mt19937& rng) {
  const Vec2 root{400, 500}, neck{400, 370}, head{400, 335};
  std::vector<std::vector<Vec2>> limbs = {{neck, root}, {root, {380, 600}, {380, 690}}, {root, {420, 600}, {420, 690}}};
  for (double s : {-1.0, 1.0})
    limbs.push_back(
        handX > 0 ? std::vector<Vec2>{{400, 385}, {400 + s * 24, 390}, {400 + s * handX, 470}, {400 + s * handX, 550}}
                  : std::vector<Vec2>{{400, 385}, {400 + s * 80, 385}, {400 + s * 160, 385}});
  Figure f;
  f.strokes.push_back(line(ring(head, 35), rng, 0));
  for (int g = 0; g < goes; ++g)
    for (const auto& l : limbs) f.strokes.push_back(line(l, rng, goes > 1 ? 1.5 : 0));
  return f;
}
double medianMs(const Figure& f, int repeat, bool* ok) {
  std::vector<double> ms;
  for (int i = 0; i < repeat; ++i) {
    const auto t0 = Clock::now();
    *ok = labelStrokes(f, nullptr).ok;
    ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  }
  std::sort(ms.begin(), ms.end());
  return ms[ms.size() / 2];
}
}  // namespace

int main(int argc, char** argv) {
  int repeat = 7;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--repeat") && i + 1 < argc) {
      repeat = std::max(1, std::atoi(argv[++i]));
    } else if (!std::strcmp(argv[i], "--help")) {
      std::printf("usage: bench_labelling [--repeat N]\n");
      return 0;
    } else {
      std::fprintf(stderr, "usage: bench_labelling [--repeat N]\n");
      return 2;
    }
  }
  std::mt19937 rng(5);
  const Figure overlapping = figure(13, 0, rng), close = figure(1, 23, rng);
  Figure scribble;
  for (int k = 0; k < 12; ++k) scribble.strokes.push_back(line(ring({400, 400}, 40 + 3 * k), rng, 2));
  bool ok[3];
  const double t0 = medianMs(overlapping, repeat, &ok[0]), t1 = medianMs(close, repeat, &ok[1]),
               t2 = medianMs(scribble, repeat, &ok[2]);
  std::printf(
      "{\"repeat\": %d, \"overlapping_strokes\": %zu, \"overlapping_ms\": %.1f, \"overlapping_read\": %s, "
      "\"hands_close_ms\": %.1f, \"hands_close_read\": %s, \"scribble_ms\": %.1f, \"scribble_read\": %s}\n",
      repeat, overlapping.strokes.size(), t0, ok[0] ? "true" : "false", t1, ok[1] ? "true" : "false", t2,
      ok[2] ? "true" : "false");
  return 0;
}
