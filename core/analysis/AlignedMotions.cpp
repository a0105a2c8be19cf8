#include "analysis/AlignedMotions.h"

#include "analysis/AlignedQuantities.h"
#include "body/Mirror.h"

namespace md::analysis {

namespace {

std::string labelOf(const Take& t, int k) {
  const std::string& n = t.names[static_cast<size_t>(k)];
  return n.empty() ? "marker" + std::to_string(k + 1) : n;
}

}  // namespace

Take alignedMotions(const PreparedTake& reference, const PreparedTake& target, const Alignment& a,
                    bool mirrored) {
  requireFits(reference, target, a);
  const Take& R = reference.take;
  const Take& T = target.take;
  const int mr = R.markerCount(), mt = T.markerCount();
  Take out;
  out.name =
      R.name + " vs " + T.name + (a.reference.label.empty() ? "" : " (" + a.reference.label + ")");
  out.format = "aligned";
  out.rate_hz = R.rate_hz;
  out.first_frame = 1;
  out.resize(static_cast<int64_t>(a.path.size()), mr + mt);
  out.labels.resize(static_cast<size_t>(mr + mt));
  out.names.resize(out.labels.size());
  for (int k = 0; k < mr; ++k) out.labels[static_cast<size_t>(k)] = kExpertPrefix + labelOf(R, k);
  for (int k = 0; k < mt; ++k)
    out.labels[static_cast<size_t>(mr + k)] = kNovicePrefix + labelOf(T, k);
  for (size_t k = 0; k < out.labels.size(); ++k) out.names[k] = cleanMarkerName(out.labels[k]);

  // The novice's marker k as recorded: in a mirrored copy it is column perm[k]
  // with x reflected (mirroring is its own inverse).
  const std::vector<int> perm =
      mirrored ? body::mirrorPermutation(target.model) : std::vector<int>{};
  for (size_t p = 0; p < a.path.size(); ++p) {
    const auto f = static_cast<Eigen::Index>(p);
    const int64_t i = a.reference.start + a.path[p].first, j = a.target.start + a.path[p].second;
    out.positions.row(f).head(3 * mr) = R.positions.row(i);
    out.valid.row(f).head(mr) = R.valid.row(i);
    for (int k = 0; k < mt; ++k) {
      const int src = static_cast<size_t>(k) < perm.size() ? perm[static_cast<size_t>(k)] : k;
      out.positions.row(f).segment<3>(3 * (mr + k)) = T.positions.row(j).segment<3>(3 * src);
      if (mirrored) out.positions(f, 3 * (mr + k)) *= -1.0;
      out.valid(f, mr + k) = T.valid(j, src);
    }
  }
  return out;
}

}  // namespace md::analysis
