#include "retrieval/histogram_quantise.h"

namespace ms {

int octantSymbol(float x, float y, float z) { return (x >= 0 ? 4 : 0) | (y >= 0 ? 2 : 0) | (z >= 0 ? 1 : 0); }

SubspaceCell subspaceCell(float x, float y, float z, const DivisionPoints& d) {
  SubspaceCell c;
  c.x = x < d.xRight ? 0 : (x < 0 ? 1 : (x < d.xLeft ? 2 : 3));
  c.y = y < d.yLower ? 0 : (y < 0 ? 1 : (y < d.yUpper ? 2 : 3));
  c.z = z >= 0 ? 1 : 0;
  return c;
}

int subspaceSymbol(const SubspaceCell& c) { return (grayCode(c.x) << 3) | (grayCode(c.y) << 1) | c.z; }

int subspaceSymbol(float x, float y, float z, const DivisionPoints& d) {
  return subspaceSymbol(subspaceCell(x, y, z, d));
}

int featureSymbol(const BodyLocalMotion& m, int frame, int featureJoint, int division) {
  const float* p = m.joint(frame, featureJoint);
  return division == 8 ? octantSymbol(p[0], p[1], p[2]) : subspaceSymbol(p[0], p[1], p[2], m.division);
}

std::vector<std::uint8_t> symbolSequence(const BodyLocalMotion& m, int division) {
  std::vector<std::uint8_t> s(size_t(m.frameCount) * kFeatureJointCount);
  for (int f = 0; f < m.frameCount; ++f)
    for (int i = 0; i < kFeatureJointCount; ++i)
      s[size_t(f) * kFeatureJointCount + i] = std::uint8_t(featureSymbol(m, f, i, division));
  return s;
}

}  // namespace ms
