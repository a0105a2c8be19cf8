// Where the 3D view puts each dancer, without VTK or Qt: the take's points in
// the z-up scene, the bounds of a take, whether two takes share one floor
// (side by side: the target then steps aside), the lab placement (with the
// display mirror) and the overlay placement in the waist frame. SceneView
// draws what this computes; tests check the geometry without a GL context.
#pragma once

#include "body/BodyModel.h"
#include "body/WaistFrame.h"
#include "io/Take.h"

#include <Eigen/Core>

#include <array>
#include <limits>
#include <optional>

namespace md::ui::placement {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

struct Bounds {
  double lo[3] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                  std::numeric_limits<double>::infinity()};
  double hi[3] = {-std::numeric_limits<double>::infinity(),
                  -std::numeric_limits<double>::infinity(),
                  -std::numeric_limits<double>::infinity()};
  bool empty() const { return !(lo[0] <= hi[0]); }
  void addPoint(const std::array<double, 3>& p);
  void add(const Bounds& b);
  std::array<double, 6> vtk() const { return {lo[0], hi[0], lo[1], hi[1], lo[2], hi[2]}; }
};

// The scene is z-up; a take stored y-up or x-up is rotated into it, keeping
// the frame right-handed.
Vec3 toZUp(const Take& take, Eigen::Index frame, int marker);
std::array<double, 3> arr(const Vec3& v);
// A marker drawn at a frame: valid and finite.
bool shown(const Take& take, Eigen::Index frame, int marker);
int markersIn(const Take& take);
// Where a take's markers go over the whole take (for the floor grid).
Bounds takeBounds(const Take& take);

// Scene point = M * (z-up lab point) + t.
struct Placement {
  Mat3 M = Mat3::Identity();
  Vec3 t = Vec3::Zero();
  Vec3 apply(const Vec3& p) const { return M * p + t; }
};
Bounds transformed(const Bounds& b, const Placement& pl);

// "The same space": the floor rectangles overlap by more than half of the
// smaller one (two takes of one lab, not partners a metre apart).
bool shareFloor(const Bounds& a, const Bounds& b);

// Where side by side puts the target, from the two takes' lab bounds:
//  - SteppedAside: they share a floor (one lab): `gap` to the side;
//  - BroughtBeside: recorded far apart (their floors more than 5 m apart or
//    their lowest points more than 0.3 m apart in height: other labs, other
//    origins): moved next to the reference, `gap` to the side, on its floor;
//  - AsRecorded: partners a metre or two apart stay where they danced.
enum class SideBySide { AsRecorded, SteppedAside, BroughtBeside };
struct SideBySidePlacement {
  SideBySide how = SideBySide::AsRecorded;
  Vec3 offset = Vec3::Zero();  // added to the target's scene points
  double apart_mm = 0.0;       // BroughtBeside: the floors' centres were this far apart
  double floor_mm = 0.0;       // and the reference's lowest point this much above the target's
  bool other_floor = false;    // |floor_mm| beyond what one floor explains
};
// BroughtBeside puts the target's `target_start` (where it stands first, on the
// floor) `gap` beside `reference_start`; without them, the floors' centres.
SideBySidePlacement sideBySide(const Bounds& reference, const Bounds& target, const Vec3& right,
                               double gap_mm, const std::optional<Vec3>& reference_start = {},
                               const std::optional<Vec3>& target_start = {});
// The centroid of the first frame with a marker shown, on the floor (z = 0).
std::optional<Vec3> startPoint(const Take& take);

// Whole-take facts of a dancer with a waist: core's levelling T0 at the first
// valid waist frame (as body::toWaistFrame), the mean pelvis, the mean heading.
struct DancerGeometry {
  bool waistOk = false;
  Mat3 T0 = Mat3::Identity();
  double pelvisHeight = 0.0;
  Vec3 centre = Vec3::Zero();   // mean pelvis (or bounds centre) on the floor
  std::optional<Vec3> heading;  // mean forward direction in the lab, horizontal unit
};
DancerGeometry dancerGeometry(const Take& take, const body::WaistPoints& waist,
                              const Bounds& labBounds);

// In the lab: the display mirror reflects through the vertical plane along the
// mean heading through the mean position (the dancer stays where it danced),
// then `offset` (the side-by-side shift).
Placement labPlacement(const DancerGeometry& g, bool mirrored, const Vec3& offset);
// In the waist frame: core's p'' = T0 R^T (p - G), mirrored about the
// pelvis' sagittal plane when asked, stood at height `height`.
Placement overlayPlacement(const body::WaistPose& pose, const Mat3& T0, bool mirrored,
                           double height);

}  // namespace md::ui::placement
