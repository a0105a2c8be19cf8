// The body of any take that has markers: never refuses one. In order
// (docs/body.md, "Recognition"):
//  1. a set whose waist the take builds (recognise()); a skeleton take keeps
//     the set's landmarks and angles but draws its hierarchy's bones;
//  2. a skeleton take (BVH): its hierarchy (SkeletonModel.h);
//  3. the set matching most markers without its waist, when it matches at
//     least 3 markers and a third of the take's body markers (below): that
//     set's markers, bones and angles, in a body frame made from the take over
//     those markers (TakeFrame.h);
//  4. no set: every body marker of the take in a body frame made from the take,
//     named by its label, left/right pairs from the labels' sides.
// Body markers (cases 3 and 4): markers whose clean name matches no set's
// non_body patterns (model outputs, props), that are not fixed in the lab
// (moving less than 10 mm over the take while the markers' median movement
// exceeds 100 mm: force-plate corners, calibration objects) and that are
// tracked in at least a tenth of the frames (not ghosts, not markers that fell
// off); when that rule would leave none, every marker tracked at least once.
#pragma once

#include "body/BodyModel.h"
#include "body/MarkerSet.h"
#include "io/Take.h"

#include <vector>

namespace md::body {

// Throws std::runtime_error naming the take when it has no marker, or none
// that is ever tracked (whatever its labels).
Recognition findBody(const std::vector<MarkerSet>& sets, const Take& take);

// The body markers of rule 3/4 above.
std::vector<int> bodyMarkers(const std::vector<MarkerSet>& sets, const Take& take);

}  // namespace md::body
