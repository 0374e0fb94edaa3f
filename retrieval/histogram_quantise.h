// Spatial quantisation of the feature joints into symbols (paper 000,
// section 4.2.2, Fig. 4.2): 8 octants about the centre of mass, or 32
// subspaces (4 along x, 4 along y, 2 along z) at the division points of
// histogram_features.h. Symbols of adjacent subspaces differ in one bit.
#pragma once

#include <cstdint>
#include <vector>

#include "retrieval/histogram_features.h"

namespace ms {

constexpr int kOctantCount = 8;
constexpr int kSubspaceCount = 32;

// Binary-reflected Gray code of v (0..3 -> 0, 1, 3, 2).
constexpr int grayCode(int v) { return v ^ (v >> 1); }

// Octant of a body-local position (x left, y up, z forward):
// bit 2 = (x >= 0), bit 1 = (y >= 0), bit 0 = (z >= 0). Neighbouring octants
// differ in one bit by construction.
int octantSymbol(float x, float y, float z);

// Cell of a body-local position along each axis of the 32-subspace division:
// x: 0 (x < xRight), 1 (xRight <= x < 0), 2 (0 <= x < xLeft), 3 (x >= xLeft);
// y: 0 (y < yLower), 1 (yLower <= y < 0), 2 (0 <= y < yUpper), 3 (y >= yUpper);
// z: 0 (z < 0), 1 (z >= 0).
struct SubspaceCell {
  int x = 0, y = 0, z = 0;
};
SubspaceCell subspaceCell(float x, float y, float z, const DivisionPoints& d);
// Symbol of a cell: (gray(x) << 3) | (gray(y) << 1) | z, in 0..31. Cells that
// share a face (one axis index differs by one) get symbols one bit apart.
int subspaceSymbol(const SubspaceCell& c);
int subspaceSymbol(float x, float y, float z, const DivisionPoints& d);

// Symbol of one feature joint at one frame for `division` 8 or 32.
int featureSymbol(const BodyLocalMotion& m, int frame, int featureJoint, int division);

// The symbolised motion: frames x kFeatureJointCount symbols (row = frame, in
// FeatureJoint order), for division 8 or 32.
std::vector<std::uint8_t> symbolSequence(const BodyLocalMotion& m, int division);

}  // namespace ms
