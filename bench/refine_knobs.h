// The RefineOptions knobs both refinement benchmarks (bench_refine,
// bench_refine_heldout) take as flags, one parser for both. Diagnostics, not
// a user interface: a value is read with atof/atoi as given.
//   --trajectory-weight W  w1            --velocity W          w4
//   --posture-weight W     w2            --torso-velocity X    w4 factor of spine, chest, clavicle
//   --torso-prior X        w2 factor of the torso freed for arm lines (--free-torso 0|1)
//   --torso-lines 0|1      a line on the torso frees the joints that move it (freeTorsoForTorsoLines)
//   --low-pass HZ          the segment's cleanup low-pass before refining (0 = off; sourceLowPassHz)
//   --foot-plant W         plant weight of both continuity solves
//   --spacing F, --adaptive-knots S, --iterations N   the spline's spacing, knot placement, iteration cap
//   --frames-iterations N  the continuity-frames cap
//   --line-timing minimum-jerk|arc-fraction, --source-pace W   refine/line_timing.h
//   --line-tolerance PX, --line-rounds N   lines left off get more weight (RefineOptions)
//   --figures proportions|positions|paper   how the end figures are read (refine/posture.h)
//   --joint-limit DEG, --grow-camera 0|1, --blend character|local (refine/blend.h)
//   --plant-feet 0|1, --movable-plants 0|1, --foot-intent 0|1, --end-plant-gap CM
//   --foot-rule noise|constant, --foot-stationary CM (constant), --foot-floor CM and
//     --foot-noise-factor X (noise)   the foot stillness rule
//   --posture-iterations N, --posture-fused 0|1, --posture-tolerance T, --foot-height W,
//   --adaptive-limit DEG (0 = the fixed box), --hinge-side W (0 = free)   the end posture solve
//   --reference-solver 0|1  the spline solve's previous linear algebra (autodiff, sparse LDLT), to time the fast path
#pragma once

#include <cstdlib>
#include <cstring>

#include "refine/refine.h"

namespace ms::bench {

// If argv[i] is one of the knobs above, reads its value (argv[i + 1]),
// advances i past it and returns true.
inline bool parseRefineKnob(char** argv, int& i, RefineOptions& o) {
  const char* flag = argv[i];
  auto is = [&](const char* name) { return !std::strcmp(flag, name); };
  auto real = [&] { return std::atof(argv[++i]); };
  auto integer = [&] { return std::atoi(argv[++i]); };
  if (is("--trajectory-weight")) o.weights.trajectory = real();
  else if (is("--velocity")) o.weights.velocity = real();
  else if (is("--posture-weight")) o.weights.posture = real();
  else if (is("--torso-velocity")) o.weights.torsoVelocityScale = real();
  else if (is("--torso-prior")) o.weights.torsoPostureScale = real();
  else if (is("--foot-plant")) o.weights.footPlant = o.weights.footPlantSpline = real();
  else if (is("--free-torso")) o.freeTorsoForArmLines = integer() != 0;
  else if (is("--torso-lines")) o.freeTorsoForTorsoLines = integer() != 0;
  else if (is("--low-pass")) o.sourceLowPassHz = real();
  else if (is("--spacing")) o.splineSpacingFrames = real();
  else if (is("--adaptive-knots")) o.splineAdaptiveKnots = real();
  else if (is("--iterations")) o.splineMaxIterations = integer();
  else if (is("--spline-tolerance")) o.splineTolerance = real();
  else if (is("--step-length")) o.splineStepLength = integer() != 0;
  else if (is("--frames-iterations")) o.maxIterations = integer();
  else if (is("--line-timing"))
    o.lineTiming.mode = !std::strcmp(argv[++i], "arc-fraction") ? LineTiming::ArcFraction : LineTiming::MinimumJerk;
  else if (is("--source-pace")) o.lineTiming.sourcePace = real();
  else if (is("--line-tolerance")) o.splineLineTolerancePx = real();
  else if (is("--line-rounds")) o.splineLineRounds = integer();
  else if (is("--joint-limit")) o.jointLimitDegrees = real();
  else if (is("--blend")) {
    auto b = blendSpaceFromName(argv[++i]);  // refine/blend.h; anything else: the default
    o.blendSpace = b ? *b : BlendSpace::Character;
  } else if (is("--grow-camera")) o.growCameraToReach = integer() != 0;
  else if (is("--figures")) o.posture.reading = figureReadingFromName(argv[++i]).value_or(FigureReading::Proportions);
  else if (is("--plant-feet")) o.plantFeet = integer() != 0;
  else if (is("--movable-plants")) o.movablePlants = integer() != 0;
  else if (is("--foot-intent")) o.drawnFeetOverridePlants = integer() != 0;
  else if (is("--end-plant-gap")) o.endPlantGapCm = real();
  else if (is("--foot-rule"))
    o.drawnFootStillness =
        !std::strcmp(argv[++i], "constant") ? FootStillnessRule::ConstantCm : FootStillnessRule::LineNoise;
  else if (is("--foot-stationary")) o.drawnFootStationaryCm = real();
  else if (is("--foot-floor")) o.drawnFootFloorCm = real();
  else if (is("--foot-noise-factor")) o.drawnFootNoiseFactor = real();
  else if (is("--posture-iterations")) o.posture.maxIterations = integer();
  else if (is("--posture-fused")) o.posture.fusedChains = integer() != 0;
  else if (is("--posture-tolerance")) o.posture.functionTolerance = real();
  else if (is("--foot-height")) o.posture.footHeight = real();
  else if (is("--adaptive-limit")) o.posture.adaptiveLimitMaxDegrees = real();
  else if (is("--hinge-side")) o.posture.hingeSide = real();
  else if (is("--reference-solver")) o.splineReferenceSolver = integer() != 0;
  else return false;
  return true;
}

}  // namespace ms::bench
