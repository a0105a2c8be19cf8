#include "body/MarkerSwap.h"

#include <algorithm>
#include <set>
#include <tuple>

namespace md::body {

namespace {

using V3 = Eigen::Vector3d;

V3 at(const Take& t, int m, int64_t f) { return t.positions.row(f).segment<3>(3 * m).transpose(); }

bool both(const Take& t, int a, int b, int64_t f) { return t.valid(f, a) && t.valid(f, b); }

// Median residual of the raw constant-velocity prediction of both markers: the
// pair's ordinary frame-to-frame unpredictability.
double medianResidual(const Take& t, int a, int b) {
  std::vector<double> r;
  for (int64_t f = 2; f < t.frameCount(); ++f) {
    if (!both(t, a, b, f) || !both(t, a, b, f - 1) || !both(t, a, b, f - 2)) continue;
    for (int m : {a, b})
      r.push_back((at(t, m, f) - 2.0 * at(t, m, f - 1) + at(t, m, f - 2)).norm());
  }
  if (r.empty()) return 0.0;
  auto mid = r.begin() + static_cast<std::ptrdiff_t>(r.size() / 2);
  std::nth_element(r.begin(), mid, r.end());
  return *mid;
}

void detectPair(const Take& t, int a, int b, const SwapOptions& o, std::vector<MarkerSwap>& out) {
  const double thr = std::max(o.min_jump_mm, o.robust_k * medianResidual(t, a, b));
  bool swapped = false;
  MarkerSwap cur;
  // Corrected history: the last two samples of each identity, and how many are usable.
  V3 A1 = V3::Zero(), A2 = A1, B1 = A1, B2 = A1;
  int history = 0;
  for (int64_t f = 0; f < t.frameCount(); ++f) {
    if (!both(t, a, b, f)) {
      history = 0;  // no prediction across a gap
      continue;
    }
    V3 oa = at(t, a, f), ob = at(t, b, f);
    if (swapped) std::swap(oa, ob);
    if (history >= 2) {
      const V3 pa = 2.0 * A1 - A2, pb = 2.0 * B1 - B2;
      const double kept = (oa - pa).norm() + (ob - pb).norm();
      const double exchanged = (oa - pb).norm() + (ob - pa).norm();
      if (kept > thr && exchanged < o.ratio * kept) {
        std::swap(oa, ob);
        if (!swapped) {
          cur = MarkerSwap{std::min(a, b), std::max(a, b), f, t.frameCount() - 1, kept};
        } else {
          cur.last = f - 1;
          out.push_back(cur);
        }
        swapped = !swapped;
      }
    }
    A2 = A1;
    B2 = B1;
    A1 = oa;
    B1 = ob;
    history = std::min(history + 1, 2);
  }
  if (swapped) out.push_back(cur);
}

}  // namespace

std::vector<std::pair<int, int>> swapCandidates(const BodyModel& model, const SwapOptions& o) {
  std::set<std::pair<int, int>> s;
  auto add = [&](int i, int j) {
    if (i != j) s.emplace(std::min(i, j), std::max(i, j));
  };
  if (o.lr_pairs)
    for (const auto& [l, r] : model.lr_pairs) add(l, r);
  if (o.rigid_groups)
    for (const auto& g : model.rigid_groups)
      for (size_t i = 0; i < g.size(); ++i)
        for (size_t j = i + 1; j < g.size(); ++j) add(g[i], g[j]);
  return {s.begin(), s.end()};
}

std::vector<MarkerSwap> detectSwaps(const Take& take, const std::vector<std::pair<int, int>>& pairs,
                                    const SwapOptions& options) {
  std::vector<MarkerSwap> out;
  for (const auto& [a, b] : pairs) detectPair(take, a, b, options, out);
  std::sort(out.begin(), out.end(), [](const MarkerSwap& x, const MarkerSwap& y) {
    return std::tie(x.first, x.a, x.b) < std::tie(y.first, y.a, y.b);
  });
  return out;
}

std::vector<MarkerSwap> detectSwaps(const Take& take, const BodyModel& model,
                                    const SwapOptions& options) {
  return detectSwaps(take, swapCandidates(model, options), options);
}

void undoSwaps(Take& take, const std::vector<MarkerSwap>& swaps) {
  for (const auto& s : swaps) {
    const int64_t n = s.last - s.first + 1;
    if (n <= 0) continue;
    auto pa = take.positions.block(s.first, 3 * s.a, n, 3);
    auto pb = take.positions.block(s.first, 3 * s.b, n, 3);
    pa.swap(pb);
    auto va = take.valid.block(s.first, s.a, n, 1);
    auto vb = take.valid.block(s.first, s.b, n, 1);
    va.swap(vb);
  }
}

}  // namespace md::body
