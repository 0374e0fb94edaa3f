// Mirror images of sketches, for retrieving mirrored clips (motion/mirror.h)
// at query time: a drawing matches mirrorClip(C) under a camera exactly when
// its mirror image (canvas x -> W - x, left and right joints swapped) matches
// C under the mirrored camera. So the library's clips are searched once for
// the drawing and once for its mirror image, and no mirrored features are
// stored.
#pragma once

#include "motion/joint_roles.h"
#include "recon/camera.h"
#include "sketch/document.h"

namespace ms {

// l_x <-> r_x; root, spine, neck, head unchanged.
SketchJoint mirrorPartner(SketchJoint j);

// The sketch reflected about the canvas's vertical centre line (x -> width -
// x, pixels) with every left joint labelled right and vice versa: figures'
// joints and strokes, trajectories (points and joint). Settings and extras kept.
SketchDocument mirrorSketch(const SketchDocument& sketch);

// `camera` projects clip C onto mirrorSketch(S); the result projects
// mirrorClip(C) (world x -> -x, partners swapped) onto S: rotation M R M
// (quaternion (w, x, -y, -z)), the same scale, offset (width - offset.x,
// offset.y). Its own inverse.
SketchCamera mirrorCamera(const SketchCamera& camera, double canvasWidth);

}  // namespace ms
