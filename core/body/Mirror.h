// Left/right mirroring, so a dancer can be compared with a model who dances the
// mirrored figure: positions are reflected through a vertical lab plane
// (x -> -x) and the data of each left/right pair exchange places, so the
// column named "LELB" then holds the reflected right elbow. Gaps move with
// their data. A reflection turns the waist frame into its mirror image: for a
// waist whose markers sit symmetrically on the pelvis, the mirrored take's p''
// equals the original's with x negated and L/R swapped; for real marker
// placement this holds approximately.
#pragma once

#include "body/BodyModel.h"
#include "io/Take.h"

#include <vector>

namespace md::body {

// perm[k] = the take marker whose data goes to column k (identity outside pairs).
std::vector<int> mirrorPermutation(const BodyModel& model);

// The mirrored take; name gets a " (mirrored)" suffix once (mirroring twice
// restores the data and drops the suffix).
Take mirrored(const Take& take, const BodyModel& model);

}  // namespace md::body
