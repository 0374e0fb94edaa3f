// Tangents of one key-pose segment fitted to the capture (KeyTangents::fitted,
// motion/key_poses.h): between keys a < b of a clip, the out-tangent of a and
// the in-tangent of b that bring the segment's cubic Hermite curve (the one
// interpolateSegment draws) closest, in least squares, to the clip's own
// frames strictly between them, per joint: rotations in a's tangent space
// (log(q_a^-1 q_f)), translations on the vectors. A ridge term pulls the two
// tangents toward the capture's one-sided velocities (`prior*`), so a
// segment with one frame inside, or none, is still determined. The fit
// depends on a and b only, so a segment's error is its own (extraction can
// choose keys by shortest path: motion/key_extract.h).
// Hermite curve fitting with free end tangents: e.g. Plass & Stone, "Curve-
// fitting with piecewise parametric cubics", SIGGRAPH 1983.
#pragma once

#include <vector>

#include "motion/clip.h"

namespace ms {

// Ridge weight, relative to the basis' own sum of squares over the segment.
constexpr double kTangentRidge = 0.05;

// priorRotOut / priorTraOut: a's capture velocities after it; priorRotIn /
// priorTraIn: b's before it (#joints each; rad/frame in the joint's frame,
// file units/frame). Writes a's out-tangents and b's in-tangents (#joints
// each, same units). 0 <= a < b < clip.frameCount.
void fitSegmentTangents(const Clip& clip, int a, int b, const Vec3* priorRotOut, const Vec3* priorTraOut,
                        const Vec3* priorRotIn, const Vec3* priorTraIn, Vec3* rotOut, Vec3* traOut, Vec3* rotIn,
                        Vec3* traIn, double ridge = kTangentRidge);

// The same with the rotations' logs given: logs[(i - 1) * #joints + j] = log(q_a^-1 q_(a+i)) of
// joint j for i = 1 .. b - a (row b - a is a's log of b's), e.g. from segmentLogs, so that
// several segments starting at a share them.
void fitSegmentTangentsFromLogs(const Clip& clip, int a, int b, const Vec3* logs, const Vec3* priorRotOut,
                                const Vec3* priorTraOut, const Vec3* priorRotIn, const Vec3* priorTraIn, Vec3* rotOut,
                                Vec3* traOut, Vec3* rotIn, Vec3* traIn, double ridge = kTangentRidge);
// Appends to `logs` the rows of frames a+1 .. b that it lacks (rows of #joints; rows of frame a+i at i-1).
void segmentLogs(const Clip& clip, int a, int b, std::vector<Vec3>& logs);

}  // namespace ms
