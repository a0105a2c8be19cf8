// Grouping segments that are the same motion: repeats of one figure in a take
// cut without labels get one name (A, B, ...), so the coach sees the routine's
// structure and a figure's repeats can be compared with each other.
#pragma once

#include <Eigen/Core>

#include <string>
#include <vector>

namespace md::segment {

// Average-linkage agglomerative clustering of n items from a symmetric n x n
// distance matrix: the two groups with the smallest mean pairwise distance are
// merged while that mean is below `threshold`. Returns each item's group,
// numbered 0, 1, ... in order of each group's first item.
std::vector<int> groupByDistance(const Eigen::MatrixXd& distance, double threshold);

// 0 -> "A", 25 -> "Z", 26 -> "AA", 27 -> "AB", ...
std::string groupName(int group);

}  // namespace md::segment
