// The warping path: cells (i, j) from the start to the end of the alignment.
#pragma once

#include "match/CostSource.h"
#include "match/StepPattern.h"

#include <utility>
#include <vector>

namespace md::match {

using PathPoint = std::pair<Index, Index>;  // (reference i, query/target j)
using WarpingPath = std::vector<PathPoint>;

// True when every step between consecutive points is a step of the pattern
// (monotone and continuous in the pattern's sense) and the path is non-empty.
bool isValidStepSequence(const WarpingPath& path, StepPattern step);

// The weighted sum the recursion minimises, recomputed along the path: the
// first point weighted by startWeight(step), every other by the weight of the
// step that enters it (2 for a Symmetric2 diagonal, else 1).
double pathCost(const WarpingPath& path, const CostRef& d, StepPattern step);
double pathCost(const WarpingPath& path, const CostView& d, StepPattern step);

}  // namespace md::match
