// Spatial quantisation: octants and the 32 Gray-coded subspaces.
#include <gtest/gtest.h>

#include <bit>
#include <set>

#include "retrieval/histogram_quantise.h"

using namespace ms;

TEST(HistogramQuantise, GrayCodeOfTwoBits) {
  EXPECT_EQ(grayCode(0), 0);
  EXPECT_EQ(grayCode(1), 1);
  EXPECT_EQ(grayCode(2), 3);
  EXPECT_EQ(grayCode(3), 2);
}

TEST(HistogramQuantise, EverySubspaceAdjacencyDiffersInOneBit) {
  std::set<int> symbols;
  int adjacencies = 0;
  for (int x = 0; x < 4; ++x)
    for (int y = 0; y < 4; ++y)
      for (int z = 0; z < 2; ++z) {
        int s = subspaceSymbol(SubspaceCell{x, y, z});
        ASSERT_GE(s, 0);
        ASSERT_LT(s, kSubspaceCount);
        symbols.insert(s);
        // Face neighbours: one axis index one step up.
        const SubspaceCell next[3] = {{x + 1, y, z}, {x, y + 1, z}, {x, y, z + 1}};
        const int limit[3] = {4, 4, 2};
        const int index[3] = {x, y, z};
        for (int a = 0; a < 3; ++a) {
          if (index[a] + 1 >= limit[a]) continue;
          int t = subspaceSymbol(next[a]);
          EXPECT_EQ(std::popcount(unsigned(s ^ t)), 1) << "cells (" << x << "," << y << "," << z << ") axis " << a;
          ++adjacencies;
        }
      }
  EXPECT_EQ(symbols.size(), 32u);  // a bijection onto 0..31
  EXPECT_EQ(adjacencies, 3 * 4 * 2 + 4 * 3 * 2 + 4 * 4 * 1);
}

TEST(HistogramQuantise, EveryOctantAdjacencyDiffersInOneBit) {
  std::set<int> symbols;
  const float v[2] = {-1.f, 1.f};
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b)
      for (int c = 0; c < 2; ++c) {
        int s = octantSymbol(v[a], v[b], v[c]);
        symbols.insert(s);
        EXPECT_EQ(std::popcount(unsigned(s ^ octantSymbol(-v[a], v[b], v[c]))), 1);
        EXPECT_EQ(std::popcount(unsigned(s ^ octantSymbol(v[a], -v[b], v[c]))), 1);
        EXPECT_EQ(std::popcount(unsigned(s ^ octantSymbol(v[a], v[b], -v[c]))), 1);
      }
  EXPECT_EQ(symbols.size(), 8u);
}

TEST(HistogramQuantise, CellsSplitAtTheDivisionPoints) {
  DivisionPoints d{20, -18, 30, -60};
  EXPECT_EQ(subspaceCell(-19, 0, 0, d).x, 0);
  EXPECT_EQ(subspaceCell(-17, 0, 0, d).x, 1);
  EXPECT_EQ(subspaceCell(-0.1f, 0, 0, d).x, 1);
  EXPECT_EQ(subspaceCell(0, 0, 0, d).x, 2);
  EXPECT_EQ(subspaceCell(19.9f, 0, 0, d).x, 2);
  EXPECT_EQ(subspaceCell(20, 0, 0, d).x, 3);
  EXPECT_EQ(subspaceCell(0, -61, 0, d).y, 0);
  EXPECT_EQ(subspaceCell(0, -59, 0, d).y, 1);
  EXPECT_EQ(subspaceCell(0, 29, 0, d).y, 2);
  EXPECT_EQ(subspaceCell(0, 31, 0, d).y, 3);
  EXPECT_EQ(subspaceCell(0, 0, -1, d).z, 0);
  EXPECT_EQ(subspaceCell(0, 0, 1, d).z, 1);
}
