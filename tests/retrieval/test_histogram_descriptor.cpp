// Occurrence histograms (eq. 4.1), dissimilarity (eq. 4.2), the byte scan,
// and the tier measures of section 4.4.2 on hand-made data.
#include <gtest/gtest.h>

#include <cmath>

#include "retrieval/histogram_descriptor.h"
#include "retrieval/histogram_eval.h"
#include "retrieval/histogram_scan.h"

using namespace ms;

TEST(HistogramDescriptor, OccurrenceIsCountOverFrames) {
  // 4 frames x 4 joints.
  std::vector<std::uint8_t> s = {0, 1, 2, 3,  //
                                 0, 1, 2, 7,  //
                                 0, 5, 2, 7,  //
                                 6, 5, 2, 7};
  auto h = occurrenceHistograms(s.data(), 4, 8);
  ASSERT_EQ(h.size(), 32u);
  EXPECT_FLOAT_EQ(h[0 * 8 + 0], 0.75f);
  EXPECT_FLOAT_EQ(h[0 * 8 + 6], 0.25f);
  EXPECT_FLOAT_EQ(h[1 * 8 + 1], 0.5f);
  EXPECT_FLOAT_EQ(h[1 * 8 + 5], 0.5f);
  EXPECT_FLOAT_EQ(h[2 * 8 + 2], 1.0f);
  EXPECT_FLOAT_EQ(h[3 * 8 + 3], 0.25f);
  EXPECT_FLOAT_EQ(h[3 * 8 + 7], 0.75f);
  for (int i = 0; i < 4; ++i) {
    float sum = 0;
    for (int j = 0; j < 8; ++j) sum += h[i * 8 + j];
    EXPECT_FLOAT_EQ(sum, 1.f);
  }
}

TEST(HistogramDescriptor, PaperDissimilarityIsMeanOfJointNorms) {
  const auto& l = paperLayout(8);
  ASSERT_EQ(l.size, 32);
  std::vector<float> q(32, 0.f), t(32, 0.f);
  for (int i = 0; i < 4; ++i) q[i * 8] = t[i * 8] = 1.f;
  EXPECT_FLOAT_EQ(dissimilarity(q.data(), t.data(), l), 0.f);
  // Joint 0 moved wholly to another region, joint 3 half-way.
  t[0] = 0, t[1] = 1;
  t[24] = 0.5f, t[25] = 0.5f;
  float expected = (std::sqrt(2.f) + std::sqrt(0.5f * 0.5f + 0.5f * 0.5f)) / 4.f;  // eq. 4.2, M = 4
  EXPECT_NEAR(dissimilarity(q.data(), t.data(), l), expected, 1e-6);
  EXPECT_NEAR(dissimilarity(t.data(), q.data(), l), expected, 1e-6);
}

TEST(HistogramDescriptor, ByteScanAgreesWithFloatDissimilarityAndPrunes) {
  DescriptorLayout l = improvedLayout(32);
  ScanLayout s = scanLayout(l);
  ASSERT_EQ(s.stride % 16, 0);
  std::vector<float> a(l.size), b(l.size);
  for (int i = 0; i < l.size; ++i) {
    a[i] = float((i * 37) % 101) / 100.f;
    b[i] = float((i * 53 + 7) % 97) / 96.f;
  }
  std::vector<std::uint8_t> qa(s.stride), qb(s.stride);
  quantiseDescriptor(a.data(), l, s, qa.data());
  quantiseDescriptor(b.data(), l, s, qb.data());
  float exact = dissimilarity(a.data(), b.data(), l);
  float scanned = scanDissimilarity(qa.data(), qb.data(), s);
  EXPECT_GT(exact, 0.1f);
  EXPECT_NEAR(scanned, exact, 0.01f);
  EXPECT_FLOAT_EQ(scanDissimilarity(qa.data(), qa.data(), s), 0.f);
  // A bound below the true value: the result still exceeds the bound.
  EXPECT_GT(scanDissimilarity(qa.data(), qb.data(), s, scanned * 0.3f), scanned * 0.3f);
  EXPECT_FLOAT_EQ(scanDissimilarity(qa.data(), qb.data(), s, scanned * 2.f), scanned);
}

TEST(HistogramEval, TiersOnAHandMadeRanking) {
  // Items on a line: class a at 0, 1, 10; class b at 2, 3; class c (single) at 20.
  std::vector<std::string> labels = {"a", "a", "a", "b", "b", "c"};
  std::vector<float> x = {0, 1, 10, 2, 3, 20};
  auto ev = evaluateTiers(labels, [&](int q, int t) { return std::fabs(x[q] - x[t]); });
  ASSERT_EQ(ev.excludedClasses, std::vector<std::string>{"c"});
  ASSERT_EQ(ev.classes.count("c"), 0u);
  // a: k = 3, top 2 / top 4.
  //  q=0: order 1,3,4,2 -> first 1/2, second 2/2, nn yes
  //  q=1: order 0,3,4,2 -> 1/2, 2/2, yes
  //  q=2: order 4,3,1,0 -> 0/2, 2/2, no
  const auto& a = ev.classes.at("a");
  EXPECT_EQ(a.count, 3);
  EXPECT_NEAR(a.firstTier, (0.5 + 0.5 + 0) / 3, 1e-12);
  EXPECT_NEAR(a.secondTier, 1.0, 1e-12);
  EXPECT_NEAR(a.nearestNeighbor, 2.0 / 3, 1e-12);
  // b: k = 2, top 1 / top 2. q=3 (x=2): order 1(1),4(1) tie -> stable: index 1 first -> 0; second: 1.
  //  q=4 (x=3): order 3 -> 1, 1, yes.
  const auto& b = ev.classes.at("b");
  EXPECT_NEAR(b.firstTier, 0.5, 1e-12);
  EXPECT_NEAR(b.secondTier, 1.0, 1e-12);
  EXPECT_NEAR(b.nearestNeighbor, 0.5, 1e-12);
  EXPECT_EQ(ev.all.count, 5);
  EXPECT_NEAR(ev.all.firstTier, (0.5 + 0.5 + 0 + 0 + 1) / 5, 1e-12);
}
