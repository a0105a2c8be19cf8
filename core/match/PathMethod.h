// How dtwPath recovers the warping path (PathPlan, Dtw.h).
#pragma once

namespace md::match {

// DirectionMatrix: 2 bits per allowed cell, one forward pass. When those do
// not fit in DtwOptions::path_memory_limit, Crossings (Symmetric1/2): one
// forward pass that also keeps, every `period` rows, where the optimal path
// to each cell crossed the previous such row (4 bytes a cell), then small
// direction blocks along the path only; else DivideAndConquer: checkpoint
// rows of g and direction blocks, about one more forward pass per level
// (docs/dtw.md). All three give the same path, ties included.
enum class PathMethod { DirectionMatrix, Crossings, DivideAndConquer };

const char* toString(PathMethod m);

}  // namespace md::match
