// Puppet angles (eq. 3.2's P, puppet/mapping_table.h) <-> body poses
// (puppet/body_model.h). Degrees; a puppet joint's angles (x, y, z) are
// applied as R = Ry Rx Rz on top of its parent's G (the Hips' on top of the
// tracker's rotation); joints outside the 17 follow their parent.
#pragma once

#include <string>
#include <vector>

#include "motion/clip.h"
#include "motion/error.h"
#include "puppet/body_model.h"
#include "puppet/mapping_table.h"

namespace ms::puppet {

// For each skeleton joint, its puppet joint (0..16) by the mapping's joint names, else -1.
std::vector<int> puppetRowsOfJoints(const BodyModel& m, const std::vector<std::string>& puppetJointNames);

// The pose eq. 3.2's angles give: `r` the tracker's rotation, `hips` the Hips' world position (cm).
// `out.world` is resized once and reused (no allocation after the first call).
void applyPuppetAngles(const BodyModel& m, const std::vector<int>& rowOfJoint, const PuppetAngles& a, Quat r, Vec3 hips,
                       Pose& out);

// The puppet angles that reproduce one frame of a clip on this body (the inverse of
// applyPuppetAngles with r = identity), its heading removed (the figure faces +Z).
// Joints are matched by name; an Error names the first puppet joint the clip lacks.
Expected<PuppetAngles> puppetAnglesFromFrame(const BodyModel& m, const std::vector<std::string>& puppetJointNames,
                                             const Clip& clip, int frame);

}  // namespace ms::puppet
