// Expert and novice recorded with different marker sets, or one of them
// missing markers: features name each marker by its landmark
// (BodyModel::landmarks), so a criterion pairs a landmark of one take with the
// same landmark of the other, never two different ones. Before comparing,
// every model keeps only the landmarks all takes have, and the joints all
// define from the same landmarks; what is left out is listed with the reason.
// Takes with the same markers are left as they are.
#pragma once

#include "body/BodyModel.h"

#include <cstddef>
#include <string>
#include <vector>

namespace md::body {

struct LeftOut {
  size_t take = 0;     // index into the models given
  std::string name;    // the landmark, or the joint's name
  bool joint = false;  // a joint angle rather than a marker
  std::string why;  // "not in B.c3d", "defined from other landmarks in B.c3d (...) than here (...)"
  // The reason without the definitions, which describeLeftOut groups by
  // ("defined from other landmarks in B.c3d"), and for a joint defined
  // differently one sentence with them ("the left knee is ... in B.c3d and ... here").
  std::string reason;
  std::string example;
};

// `names[i]` names model i in the reasons. Keeps markers and joints in order.
std::vector<LeftOut> keepCommonLandmarks(const std::vector<BodyModel*>& models,
                                         const std::vector<std::string>& names);

// One line per take and reason: "A.c3d: 5 markers left out (not in B.c3d): LFIN, ...";
// joints defined from other landmarks are one line with one of them as the
// example, not a line each (a PSIS take against a sacrum take differs in
// every pelvis-based joint).
std::vector<std::string> describeLeftOut(const std::vector<LeftOut>& left_out,
                                         const std::vector<std::string>& names);

}  // namespace md::body
