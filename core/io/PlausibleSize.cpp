#include "io/PlausibleSize.h"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <vector>

namespace md::io {

namespace {
double median(std::vector<double>& v) {
  if (v.empty()) return 0.0;
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}
}  // namespace

TakeSize medianFrameSize(const Take& take) {
  const int up = take.vertical == Axis::Y ? 1 : take.vertical == Axis::X ? 0 : 2;
  const int m = take.markerCount();
  std::vector<double> sides, heights;
  for (Eigen::Index f = 0; f < take.positions.rows(); ++f) {
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector3d hi = -lo;
    int n = 0;
    for (int i = 0; i < m; ++i) {
      if (!take.valid(f, i)) continue;
      const Eigen::Vector3d p = take.positions.block<1, 3>(f, 3 * i).transpose();
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
      ++n;
    }
    if (n < 2) continue;
    sides.push_back((hi - lo).maxCoeff());
    heights.push_back(hi[up] - lo[up]);
  }
  return {median(sides), median(heights)};
}

std::optional<std::string> implausibleSizeWarning(const Take& take) {
  // Fewer than ten markers may be a hand or a prop.
  if (take.markerCount() < 10) return std::nullopt;
  const TakeSize s = medianFrameSize(take);
  if (s.largest_side_mm == 0) return std::nullopt;
  const bool tooSmall = s.largest_side_mm < 500.0;
  const bool tooTall = s.height_mm > 3000.0;
  if (!tooSmall && !tooTall) return std::nullopt;
  char size[96];
  if (tooSmall)
    std::snprintf(size, sizeof size, " spans only %.2f m", s.largest_side_mm / 1000.0);
  else
    std::snprintf(size, sizeof size, " is %.2f m tall", s.height_mm / 1000.0);
  const bool bvh = take.format == "bvh";
  return std::string(bvh ? "the skeleton" : "the markers' figure") + size +
         " (median frame) with its unit taken as " + take.original_unit +
         ": if it is a person, the file uses another unit" +
         (bvh ? "; give it as the BVH unit," : ",") +
         " or distances to other takes are off by that factor";
}

}  // namespace md::io
