// Puppet mapping tables (paper section 3.1, eq. 3.1-3.3): each of the 17
// puppet joints' three angles is a linear combination of the ten glove
// angles plus an initial angle, P = Pi H, H = [h_0 .. h_9, 1]^T.
// Angles in degrees, in body axes (X = the character's left, Y = up,
// Z = forward), applied to a joint as R = Ry * Rx * Rz on top of its
// standing pose; negative X raises a limb forward.
//
// File format (`*.mapping.json`):
//   {"format": "motionsketch.puppet_mapping", "version": 1,
//    "joints": [17 joint names, optional; default kPuppetJointNames],
//    "cross_fade_s": 0.3,
//    "tables": [{"name": "...", "limits_deg": [lo, hi] (optional),
//                "rows": {"UpperArm_L": {"x": [11 numbers], "y": [...], "z": [...]}, ...}}]}
// Joints and axes left out of "rows" are all zeros.
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "motion/error.h"

namespace ms::puppet {

constexpr int kPuppetJoints = 17;
constexpr int kGloveAngles = 10;            // thumb first, proximal then middle joint per finger
constexpr int kPiRows = kPuppetJoints * 3;  // joint * 3 + axis (0 = x, 1 = y, 2 = z)
constexpr int kPiCols = kGloveAngles + 1;   // ten coefficients a_{i,k} and b_i
extern const std::array<const char*, kPuppetJoints> kPuppetJointNames;

using GloveAngles = std::array<double, kGloveAngles>;  // degrees
using PuppetAngles = std::array<double, kPiRows>;      // degrees

struct MappingTable {
  std::string name;
  std::array<std::array<double, kPiCols>, kPiRows> pi{};  // eq. 3.3, row = joint * 3 + axis
  double minDeg = -180, maxDeg = 180;                     // every angle is clamped to this range
};

struct MappingSet {
  std::vector<std::string> joints;   // kPuppetJoints names of the skeleton's joints
  std::vector<MappingTable> tables;  // at least one
  double crossFadeSeconds = 0.3;     // a table switch blends the two tables' outputs over this time
};

// Two built-in tables: "limbs" (index -> left arm, third finger -> right
// arm, thumb -> left leg, little -> right leg, ring -> nod) and "spread"
// (arms out sideways, thumb bows the spine, little finger turns the hips).
MappingSet defaultMapping();

// eq. 3.2 for one table, clamped to the table's limits.
PuppetAngles applyTable(const MappingTable& t, const GloveAngles& h);

Expected<MappingSet> parseMapping(std::string_view text, const std::string& fileName);
Expected<MappingSet> readMappingFile(const std::string& path);
std::string mappingToJson(const MappingSet& m);

// Learning a table from demonstrated pairs (a held hand pose and the puppet
// angles it should give), by ridge regression toward a prior table:
//   min_Pi sum_k |Pi H_k - P_k|^2 + lambda |A - A_prior|^2   (b_i unregularised)
struct DemoPair {
  GloveAngles hand{};
  PuppetAngles pose{};
};
struct FitReport {
  int pairs = 0;
  double rmsDeg = 0;           // over every angle of every pair
  double maxDeg = 0;           // the largest single residual
  int worstRow = -1;           // row (joint * 3 + axis) of maxDeg
  double conditionNumber = 0;  // of the regularised normal matrix
};
MappingTable learnTable(const std::vector<DemoPair>& pairs, double lambda, const MappingTable& prior,
                        FitReport* report = nullptr);

}  // namespace ms::puppet
