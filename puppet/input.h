// The devices' current state, as the solvers read it.
#pragma once

#include "motion/math.h"
#include "puppet/mapping_table.h"

namespace ms::puppet {

struct PuppetInput {
  GloveAngles fingersDeg{};      // ten bend angles, thumb first, proximal then middle joint
  Vec3 trackerPosCm{0, 150, 0};  // tracker position, cm, Y up
  Vec3 trackerEulerDeg{};        // x pitch, y heading, z roll; applied Z, then X, then Y (R = Ry Rx Rz)
  int table = 0;                 // puppet mapping table
};

}  // namespace ms::puppet
