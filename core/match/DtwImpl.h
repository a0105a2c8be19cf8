// Template implementations behind Dtw.h (included at its end).
#pragma once

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <type_traits>
#include <vector>

namespace md::match::detail {

template <StepPattern P>
using PatternTag = std::integral_constant<StepPattern, P>;

// Calls fn(PatternTag<P>{}) for the runtime pattern: one instantiation each.
template <class Fn>
decltype(auto) withPattern(StepPattern p, Fn&& fn) {
  switch (p) {
    case StepPattern::Symmetric1:
      return fn(PatternTag<StepPattern::Symmetric1>{});
    case StepPattern::Asymmetric:
      return fn(PatternTag<StepPattern::Asymmetric>{});
    case StepPattern::Symmetric2:
      break;
  }
  return fn(PatternTag<StepPattern::Symmetric2>{});
}

inline void checkSize(Index n, Index m) {
  if (n <= 0 || m <= 0) throw std::invalid_argument("dtw: empty sequence");
}

template <class Src>
DtwResult costImpl(const Src& src, Index n, Index m, const DtwOptions& o, double abandonNorm) {
  checkSize(n, m);
  const double norm = normaliser(o.step, n, m);
  const Band band(n, m, o.band_percent);
  const Ranges rg{&band, 0, m - 1};
  // Exact early abandoning: costs are >= 0 and every path crosses every row,
  // so the final g is at least the minimum of any row.
  auto keepGoing = [&](Index i, const double* g, Index lo, Index hi) {
    if (abandonNorm == kInf || i == n - 1) return true;
    double mn = kInf;
    for (Index j = lo; j <= hi; ++j) mn = std::min(mn, g[j]);
    return !(mn / norm > abandonNorm);
  };
  bool abandoned = false;
  const double raw = withPattern(o.step, [&]<StepPattern P>(PatternTag<P>) -> double {
    const double* last;
    if constexpr (P != StepPattern::Asymmetric) {
      StripWork wk;
      wk.reset(0, m - 1, !std::is_same_v<Src, MatrixRows>, false);
      auto none = [](Index, Index, Index, const std::uint8_t*) {};
      last = stripForward<P, false>(src, 0, n - 1, rg, wk, none, keepGoing, o.cancel);
      if (last) return last[m - 1];
    } else {
      Work wk;
      wk.reset(0, m - 1);
      auto hook = [&](Index i, const double* g, Index lo, Index hi, const std::uint8_t*) {
        return keepGoing(i, g, lo, hi);
      };
      last = forwardRows<P, false>(src, 0, n - 1, rg, startWeight(P), wk, hook, o.cancel);
      if (last) return last[m - 1];
    }
    abandoned = true;
    return kInf;
  });
  DtwResult r;
  r.abandoned = abandoned;
  if (!abandoned) {
    r.cost = raw;
    r.normalized = raw / norm;
  }
  return r;
}

// 2-bit directions over the allowed cells of rows i0..i1 (4 cells per byte).
class PackedDirs {
 public:
  PackedDirs(const Ranges& rg, Index i0, Index i1) : i0_(i0) {
    const std::size_t rows = static_cast<std::size_t>(i1 - i0 + 1);
    off_.resize(rows + 1);
    lo_.resize(rows);
    off_[0] = 0;
    for (std::size_t k = 0; k < rows; ++k) {
      const Index i = i0 + static_cast<Index>(k);
      lo_[k] = rg.lo(i);
      off_[k + 1] = off_[k] + static_cast<std::size_t>(rg.hi(i) - lo_[k] + 1);
    }
    bits_.assign((off_[rows] + 3) / 4, 0);
  }
  void setRow(Index i, Index lo, Index hi, const std::uint8_t* dir) {
    std::size_t c = off_[static_cast<std::size_t>(i - i0_)];
    Index j = lo;
    for (; j <= hi && (c & 3) != 0; ++j, ++c)
      bits_[c >> 2] |= static_cast<std::uint8_t>(dir[j] << ((c & 3) * 2));
    // Whole bytes: four cells at a time, one plain store each.
    for (; j + 3 <= hi; j += 4, c += 4)
      bits_[c >> 2] =
          static_cast<std::uint8_t>(dir[j] | dir[j + 1] << 2 | dir[j + 2] << 4 | dir[j + 3] << 6);
    for (; j <= hi; ++j, ++c) bits_[c >> 2] |= static_cast<std::uint8_t>(dir[j] << ((c & 3) * 2));
  }
  int get(Index i, Index j) const {
    const std::size_t k = static_cast<std::size_t>(i - i0_);
    const std::size_t c = off_[k] + static_cast<std::size_t>(j - lo_[k]);
    return (bits_[c >> 2] >> ((c & 3) * 2)) & 3;
  }

 private:
  Index i0_;
  std::vector<std::size_t> off_;
  std::vector<Index> lo_;
  std::vector<std::uint8_t> bits_;
};

inline double allowedCells(const Ranges& rg, Index i0, Index i1) {
  double s = 0;
  for (Index i = i0; i <= i1; ++i) s += static_cast<double>(rg.hi(i) - rg.lo(i) + 1);
  return s;
}

// Optimal path (i0,j0) -> (i1,j1) with a full direction matrix over the
// allowed cells; appends it to path and returns its raw cost (kInf if none).
template <StepPattern P, class Src>
double solveDirect(const Src& src, Index i0, Index j0, Index i1, Index j1, double startW,
                   const Band& band, WarpingPath& path, const std::atomic<bool>* cancel) {
  const Ranges rg{&band, j0, j1};
  PackedDirs dirs(rg, i0, i1);
  double cost;
  if constexpr (P != StepPattern::Asymmetric) {
    StripWork wk;
    wk.reset(j0, j1, !std::is_same_v<Src, MatrixRows>, true);
    auto dirRow = [&](Index i, Index lo, Index hi, const std::uint8_t* dir) {
      dirs.setRow(i, lo, hi, dir);
    };
    auto more = [](Index, const double*, Index, Index) { return true; };
    cost = stripForward<P, true>(src, i0, i1, rg, wk, dirRow, more, cancel)[j1];
  } else {
    Work wk;
    wk.reset(j0, j1);
    auto hook = [&](Index i, const double*, Index lo, Index hi, const std::uint8_t* dir) {
      dirs.setRow(i, lo, hi, dir);
      return true;
    };
    cost = forwardRows<P, true>(src, i0, i1, rg, startW, wk, hook, cancel)[j1];
  }
  if (!(cost < kInf)) return kInf;
  const std::size_t first = path.size();
  Index i = i1, j = j1;
  path.emplace_back(i, j);
  while (i != i0 || j != j0) {
    const int k = dirs.get(i, j);
    if constexpr (P == StepPattern::Asymmetric) {
      i -= 1;
      j -= k == 0 ? 1 : k == 1 ? 0 : 2;
    } else {
      if (k != 2) --i;
      if (k != 1) --j;
    }
    path.emplace_back(i, j);
  }
  std::reverse(path.begin() + static_cast<std::ptrdiff_t>(first), path.end());
  return cost;
}

inline std::size_t leafCells(const DtwOptions& o) {
  // A quarter of the budget, at most 16 MiB (64 M cells): the leaves then cost
  // little next to the passes. A zero budget recurses down to single rows.
  const std::size_t bytes = std::min<std::size_t>(o.path_memory_limit / 4, 16u << 20);
  return bytes * 4;
}

// Linear-space path recovery (Hirschberg): split the rows at mid, meet a
// forward pass from (i0,j0) with a backward pass from (i1,j1), pick the best
// crossing step from row mid to row mid+1, recurse on both halves.
template <StepPattern P, class Src>
double solveSplit(const Src& src, Index i0, Index j0, Index i1, Index j1, double startW,
                  const Band& band, std::size_t leaf, WarpingPath& path,
                  const std::atomic<bool>* cancel) {
  const Ranges rg{&band, j0, j1};
  if (i0 == i1 || allowedCells(rg, i0, i1) <= static_cast<double>(leaf))
    return solveDirect<P>(src, i0, j0, i1, j1, startW, band, path, cancel);
  const Index mid = i0 + (i1 - i0) / 2;
  double best = kInf;
  Index bj = -1, bj2 = -1;
  {
    std::vector<double> fkeep;
    {
      const double* F;
      const Index flo = rg.lo(mid), fhi = rg.hi(mid);
      if constexpr (P != StepPattern::Asymmetric) {
        StripWork wf;
        wf.reset(j0, j1, !std::is_same_v<Src, MatrixRows>, false);
        auto none = [](Index, Index, Index, const std::uint8_t*) {};
        auto more = [](Index, const double*, Index, Index) { return true; };
        F = stripForward<P, false>(src, i0, mid, rg, wf, none, more, cancel);
        fkeep.assign(F + flo, F + fhi + 1);
      } else {
        Work wf;
        wf.reset(j0, j1);
        auto noop = [](Index, const double*, Index, Index, const std::uint8_t*) { return true; };
        F = forwardRows<P, false>(src, i0, mid, rg, startW, wf, noop, cancel);
        fkeep.assign(F + flo, F + fhi + 1);
      }
    }
    const double* F = fkeep.data() - rg.lo(mid);
    Work wb;
    wb.reset(j0, j1);
    std::vector<double> cost2(wb.cost.size(), 0.0);
    const double* B = backwardRows<P>(src, mid + 1, i1, rg, wb, cost2, cancel);
    std::vector<double> rowbuf(wb.cost.size(), 0.0);
    const Index lo1 = rg.lo(mid + 1), hi1 = rg.hi(mid + 1);
    const double* d1 = src.row(mid + 1, lo1, hi1, rowbuf.data() - j0);
    using W = Weights<P>;
    for (Index j = rg.lo(mid), e = rg.hi(mid); j <= e; ++j) {
      for (Index dj = 0; dj <= 2; ++dj) {
        const Index jn = j + dj;
        if (jn < lo1 || jn > hi1) continue;
        double w = 1;
        if constexpr (P == StepPattern::Asymmetric) {
        } else {
          if (dj == 2) continue;
          w = dj == 1 ? W::d : W::v;
        }
        const double tot = F[j] + w * d1[jn] + B[jn];
        if (tot < best) best = tot, bj = j, bj2 = jn;
      }
    }
  }
  if (!(best < kInf)) return kInf;
  solveSplit<P>(src, i0, j0, mid, bj, startW, band, leaf, path, cancel);
  solveSplit<P>(src, mid + 1, bj2, i1, j1, 0.0, band, leaf, path, cancel);
  return best;
}

template <class Src>
DtwPathResult pathImpl(const Src& src, Index n, Index m, const DtwOptions& o) {
  checkSize(n, m);
  const Band band(n, m, o.band_percent);
  DtwPathResult r;
  r.plan = planPath(n, m, o);
  r.path.reserve(static_cast<std::size_t>(n + m));
  const double raw = withPattern(o.step, [&]<StepPattern P>(PatternTag<P>) {
    if (r.plan.method == PathMethod::DirectionMatrix)
      return solveDirect<P>(src, 0, 0, n - 1, m - 1, startWeight(P), band, r.path, o.cancel);
    return solveSplit<P>(src, 0, 0, n - 1, m - 1, startWeight(P), band, leafCells(o), r.path,
                         o.cancel);
  });
  if (!(raw < kInf)) {
    r.path.clear();
    return r;
  }
  r.cost = raw;
  r.normalized = raw / normaliser(o.step, n, m);
  return r;
}

}  // namespace md::match::detail
