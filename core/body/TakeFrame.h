// A body frame made from the take itself, for takes without a pelvis (an
// upper-limb study, a wheelchair athlete, markers named NewMarker1...), so that
// such a take is still drawn in Overlay and compared (WaistKind::Cloud):
//  - template: at the reference frame (the first frame where the most of the
//    markers are tracked) the markers about their centroid, with x along the
//    principal horizontal direction of the cloud (eigenvector of the larger
//    eigenvalue of the covariance of the horizontal coordinates), signed to
//    point from the markers whose labels name the left side to those naming
//    the right (Label.h: labelSide) or, when no label names a side, towards
//    the lab's +x; z is the lab's up and y = z x x (forward when x is right);
//  - frame i: the rotation about the vertical that best maps the template onto
//    the markers tracked at i (2-D Procrustes about the centroids of the
//    markers tracked in both) and, as origin, where the template's origin
//    lands. Fewer than two such markers: no frame at i (a gap).
// The frame is level (the waist frame's levelling T0 is the identity), follows
// the body's position and heading, and turning or moving the take leaves p''
// unchanged when labels give the sides (without sides the sign rule refers to
// the lab, so turning the take may turn p'' by 180 degrees). A take with a
// single marker gets the lab's axes at that marker.
#pragma once

#include "body/WaistFrame.h"

#include <optional>
#include <vector>

namespace md::body {

// The Cloud waist over the given take markers. Throws std::runtime_error when
// none of them is tracked in any frame.
WaistPoints takeFrame(const Take& take, const std::vector<int>& markers);

// The frame at stored frame f (waistPose calls this for WaistKind::Cloud).
std::optional<WaistPose> takeFramePose(const Take& take, const WaistPoints& w, int64_t f);

}  // namespace md::body
