#include "match/SubsequenceDtw.h"

#include "match/Dtw.h"

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace md::match {

namespace {

using detail::kInf;

// Open-begin recursion: row 0 may start at any j (g(0,j) = min(startW d,
// horizontal continuation)); each cell carries the start column of its best
// path. Two rows of g and of starts: linear memory.
template <StepPattern P, class Src>
SubsequenceProfile profileImpl(const Src& src, Index n, Index m, const std::atomic<bool>* cancel) {
  using W = detail::Weights<P>;
  const std::size_t w = static_cast<std::size_t>(m) + 2;
  std::vector<double> ga(w, kInf), gb(w, kInf), scratch(static_cast<std::size_t>(m), 0.0);
  std::vector<Index> sa(w, 0), sb(w, 0);
  double* prev = ga.data() + 2;
  double* cur = gb.data() + 2;
  Index* sp = sa.data() + 2;
  Index* sc = sb.data() + 2;
  const double w0 = startWeight(P);
  for (Index i = 0; i < n; ++i) {
    if (i % 4 == 0) detail::pollCancel(cancel);
    const double* d = src.row(i, 0, m - 1, scratch.data());
    for (Index j = 0; j < m; ++j) {
      double g;
      Index s;
      if (i == 0) {
        g = w0 * d[j];
        s = j;
      } else if constexpr (P == StepPattern::Asymmetric) {
        g = prev[j - 1], s = sp[j - 1];
        if (prev[j] < g) g = prev[j], s = sp[j];
        if (prev[j - 2] < g) g = prev[j - 2], s = sp[j - 2];
        g += d[j];
      } else {
        const double dd = prev[j - 1] + W::d * d[j], dv = prev[j] + W::v * d[j];
        if (dd <= dv)
          g = dd, s = sp[j - 1];
        else
          g = dv, s = sp[j];
      }
      if constexpr (P != StepPattern::Asymmetric) {
        const double hz = cur[j - 1] + W::h * d[j];
        if (hz < g) g = hz, s = sc[j - 1];
      }
      cur[j] = g;
      sc[j] = s;
    }
    std::swap(prev, cur);
    std::swap(sp, sc);
  }
  SubsequenceProfile p;
  p.cost.resize(m);
  p.start.resize(static_cast<std::size_t>(m));
  for (Index j = 0; j < m; ++j) {
    p.cost[j] = prev[j];
    p.start[static_cast<std::size_t>(j)] = sp[j];
  }
  return p;
}

}  // namespace

SubsequenceProfile subsequenceProfile(const CostView& d, const SubsequenceOptions& o) {
  if (d.rows <= 0 || d.cols <= 0) throw std::invalid_argument("subsequenceDtw: empty sequence");
  return detail::withPattern(o.dtw.step, [&]<StepPattern P>(detail::PatternTag<P>) {
    if (d.data)
      return profileImpl<P>(detail::MatrixRows{d.data, d.stride}, d.rows, d.cols, o.dtw.cancel);
    return profileImpl<P>(detail::FillRows{&d.fill}, d.rows, d.cols, o.dtw.cancel);
  });
}

std::vector<SubsequenceMatch> subsequenceDtw(const CostView& d, const SubsequenceOptions& o) {
  const SubsequenceProfile prof = subsequenceProfile(d, o);
  const Index m = d.cols;
  std::vector<Index> ends(static_cast<std::size_t>(m));
  std::iota(ends.begin(), ends.end(), Index{0});
  std::stable_sort(ends.begin(), ends.end(),
                   [&](Index a, Index b) { return prof.cost[a] < prof.cost[b]; });
  std::vector<SubsequenceMatch> out;
  const double n = static_cast<double>(d.rows);
  for (Index e : ends) {
    if (out.size() >= o.k || !(prof.cost[e] < kInf)) break;
    const Index s = prof.start[static_cast<std::size_t>(e)];
    const bool overlaps = std::any_of(out.begin(), out.end(), [&](const SubsequenceMatch& q) {
      return s <= q.end && e >= q.start;
    });
    if (overlaps) continue;
    SubsequenceMatch mt;
    mt.start = s;
    mt.end = e;
    mt.cost = prof.cost[e];
    mt.normalized = prof.cost[e] / n;
    out.push_back(std::move(mt));
  }
  if (o.with_paths) {
    DtwOptions po = o.dtw;
    po.band_percent = 0;
    for (SubsequenceMatch& mt : out) {
      const Index len = mt.end - mt.start + 1;
      CostView win;
      if (d.data) {
        win = CostView{d.rows, len, d.data + mt.start, d.stride, {}};
      } else {
        win = CostView::rowFiller(d.rows, len,
                                  [&d, s = mt.start](Index i, Index j0, Index j1, double* out) {
                                    d.fill(i, j0 + s, j1 + s, out);
                                  });
      }
      DtwPathResult pr = dtwPath(win, po);
      for (auto& p : pr.path) p.second += mt.start;
      mt.path = std::move(pr.path);
    }
  }
  return out;
}

std::vector<SubsequenceMatch> subsequenceDtw(const CostRef& d, const SubsequenceOptions& o) {
  return subsequenceDtw(CostView::raw(d.data(), d.rows(), d.cols(), d.outerStride()), o);
}

}  // namespace md::match
