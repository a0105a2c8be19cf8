#include "analysis/ComparisonFindings.h"

#include "analysis/ExpertCorridor.h"
#include "body/Mirror.h"

#include <algorithm>
#include <optional>

namespace md::analysis {

Findings comparisonFindings(const PreparedTake& reference, const PreparedTake& compared,
                            const Comparison& c, const MatchSettings& settings,
                            const std::vector<Segment>& reference_segments,
                            const FindingsOptions& options) {
  // compare() aligned copies restricted to the landmarks both sets have
  // (it says so in left_out): the findings are made on the same.
  std::optional<PreparedTake> refCommon, cmpCommon;
  if (!c.left_out.empty()) {
    refCommon = reference;
    cmpCommon = compared;
    keepCommonLandmarks({&*refCommon, &*cmpCommon});
  }
  const PreparedTake& ref = refCommon ? *refCommon : reference;
  const PreparedTake& cmp = cmpCommon ? *cmpCommon : compared;
  // The expert's repeats aligned as the pair was: with criterion auto, by the
  // criterion compare() chose, not the fixed default.
  MatchSettings used = settings;
  if (used.criterion.criterion == features::Criterion::Auto) used.criterion = c.criterion;
  const std::vector<Alignment> repeats =
      c.wholeTakes() ? std::vector<Alignment>{}
                     : alignRepeats(ref, c.alignment.reference, reference_segments, used);
  return computeFindings(ref, cmp, c.alignment, c.mirrored, used, repeats, options);
}

namespace {

void addPoint(const body::BodyPoint& p, std::vector<int>& out) {
  for (const auto& [m, w] : p.terms)
    if (w != 0.0) out.push_back(m);
}

std::vector<int> jointMarkers(const body::Joint& j) {
  std::vector<int> out;
  for (const auto* p : {&j.a, &j.b, &j.c}) addPoint(*p, out);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace

FindingMarkers findingMarkers(const Findings& findings, const Finding& f,
                              const PreparedTake& reference, const PreparedTake& compared) {
  FindingMarkers out;
  const AlignedQuantities& q = findings.quantities;
  if (f.item < 0) return out;
  const auto item = static_cast<size_t>(f.item);
  if (f.quantity == Quantity::Position || f.quantity == Quantity::Speed) {
    if (item >= q.markers.size()) return out;
    const ComparedItem& m = q.markers[item];
    if (m.reference_marker >= 0) out.reference.push_back(m.reference_marker);
    if (m.novice_marker >= 0) out.novice.push_back(m.novice_marker);
    return out;
  }
  if (f.quantity != Quantity::Angle || item >= q.joints.size()) return out;
  const ComparedItem& j = q.joints[item];
  const auto& rj = reference.model.joints;
  const auto& tj = compared.model.joints;
  if (j.reference_index >= 0 && static_cast<size_t>(j.reference_index) < rj.size())
    out.reference = jointMarkers(rj[static_cast<size_t>(j.reference_index)]);
  if (j.target_index >= 0 && static_cast<size_t>(j.target_index) < tj.size()) {
    out.novice = jointMarkers(tj[static_cast<size_t>(j.target_index)]);
    // Column k of a mirrored copy holds the novice's marker perm[k].
    if (findings.mirrored) {
      const std::vector<int> perm = body::mirrorPermutation(compared.model);
      for (int& m : out.novice)
        if (m >= 0 && static_cast<size_t>(m) < perm.size()) m = perm[static_cast<size_t>(m)];
      std::sort(out.novice.begin(), out.novice.end());
    }
  }
  return out;
}

}  // namespace md::analysis
