// A body from a skeleton's hierarchy alone (Take::joint_parent, BVH), so any
// valid BVH draws a skeleton and can be matched whatever its joints are called:
//  - placement root: a root with a single child (Bandai's joint_Root, an
//    armature or world node) is not a body joint; the body root is its child;
//  - bones: every joint to its parent, placement roots left out;
//  - pelvis: from the body root, the first joint whose children include two
//    legs: the two child chains reaching lowest below it (median over frames),
//    each at least 60 % as low as the lowest; with a single such chain its
//    first joint is taken as the pelvis and the test repeated;
//  - hip: in each leg, the first joint farther than 5 % of the legs' reach from
//    the pelvis (CMU's zero-length LHipJoint is skipped);
//  - left/right: the side the leg's joint names agree on (Label.h); failing
//    that, the rest pose: a BVH figure faces +z with its left at +x, so the hip
//    with the larger rest-pose x is the left one;
//  - up: the first joint of the pelvis's highest other chain farther than 5 %
//    of the reach from it;
//  - waist: WaistKind::Hips (left hip, right hip, pelvis, up);
//  - joint angles: at every joint with a parent and one child (both bones of
//    non-zero length), named by the joint;
//  - left/right pairs: joints whose names read the same but for the side.
#pragma once

#include "body/BodyModel.h"
#include "io/Take.h"

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace md::body {

// nullopt (and `why`) when the take has no hierarchy or no two legs are found.
std::optional<BodyModel> skeletonModel(const Take& take, std::string* why = nullptr);

// The hierarchy's bones (parent, child) without placement roots; empty for marker takes.
std::vector<std::pair<int, int>> skeletonBones(const Take& take);

// A named set's model of a skeleton take draws the hierarchy's bones, which
// reach joints the set does not name (fingers, eyes); their left/right pairs
// come from the joint names (Label.h: sidePairs), so a mirrored skeleton stays
// whole. Nothing changes for a marker take.
void drawHierarchy(BodyModel& model, const Take& take);

}  // namespace md::body
