#include "body/Mirror.h"

#include <numeric>
#include <string_view>

namespace md::body {

std::vector<int> mirrorPermutation(const BodyModel& model) {
  std::vector<int> perm(static_cast<size_t>(model.take_markers));
  std::iota(perm.begin(), perm.end(), 0);
  for (const auto& [l, r] : model.lr_pairs) {
    perm[static_cast<size_t>(l)] = r;
    perm[static_cast<size_t>(r)] = l;
  }
  return perm;
}

Take mirrored(const Take& take, const BodyModel& model) {
  Take out = take;
  const auto perm = mirrorPermutation(model);
  const int M = take.markerCount();
  for (int k = 0; k < M && k < static_cast<int>(perm.size()); ++k) {
    const int src = perm[static_cast<size_t>(k)];
    out.positions.middleCols<3>(3 * k) = take.positions.middleCols<3>(3 * src);
    out.valid.col(k) = take.valid.col(src);
    out.positions.col(3 * k) *= -1.0;  // reflect through the lab's x = 0 plane (vertical)
  }
  constexpr std::string_view suffix = " (mirrored)";
  if (out.name.size() >= suffix.size() &&
      std::string_view(out.name).substr(out.name.size() - suffix.size()) == suffix)
    out.name.resize(out.name.size() - suffix.size());
  else
    out.name += suffix;
  return out;
}

}  // namespace md::body
