// The DTW recursions, templated on the row source and the step pattern so the
// inner loops are inlined and auto-vectorised (no per-cell virtual call).
// Internal header of md::match; the public entry points are in Dtw.h.
#pragma once

#include "match/Band.h"
#include "match/Cancelled.h"
#include "match/CostSource.h"
#include "match/StepPattern.h"

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <vector>

namespace md::match::detail {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

inline void pollCancel(const std::atomic<bool>* c) {
  if (c && c->load(std::memory_order_relaxed)) throw Cancelled();
}

// Row sources: row(i, lo, hi, scratch) returns p with p[j] = d(i, j) for j in
// [lo, hi]; scratch is a buffer valid for those j.
struct MatrixRows {
  const double* data;
  Index stride;
  const double* row(Index i, Index, Index, double*) const { return data + i * stride; }
};

struct FillRows {
  const RowFill* fill;
  const double* row(Index i, Index lo, Index hi, double* scratch) const {
    if (hi >= lo) (*fill)(i, lo, hi, scratch + lo);
    return scratch;
  }
};

template <class F>
struct CellRows {
  const F* f;
  const double* row(Index i, Index lo, Index hi, double* scratch) const {
    for (Index j = lo; j <= hi; ++j) scratch[j] = (*f)(i, j);
    return scratch;
  }
};

template <StepPattern P>
struct Weights {
  static constexpr double h = 1, v = 1, d = P == StepPattern::Symmetric2 ? 2 : 1;
};

// Allowed columns per row: the band clipped to the sub-rectangle [j0, j1].
struct Ranges {
  const Band* band;
  Index j0, j1;
  Index lo(Index i) const { return std::max(band->lo(i), j0); }
  Index hi(Index i) const { return std::min(band->hi(i), j1); }
};

// Two rows of g plus scratch, for columns [j0, j1] with two guard cells on the
// left (g[j0-2], g[j0-1]) and two on the right: linear memory.
struct Work {
  Index j0 = 0;
  bool flip = false;  // g of the last finished row is in b (else a)
  std::vector<double> a, b, cost;
  std::vector<std::uint8_t> dir;
  void reset(Index lo, Index hi) {
    j0 = lo;
    flip = false;
    const std::size_t w = static_cast<std::size_t>(hi - lo + 1);
    a.assign(w + 4, kInf);
    b.assign(w + 4, kInf);
    cost.assign(w, 0.0);  // finite, so stale reads never produce NaN
    dir.assign(w, 0);
  }
  double* ga() { return a.data() + 2 - j0; }
  double* gb() { return b.data() + 2 - j0; }
  double* scratch() { return cost.data() - j0; }
  std::uint8_t* dirs() { return dir.data() - j0; }
};

// Forward recursion over rows i0..i1, the path starting at (i0, lo(i0)) with
// value startW * d(i0, lo(i0)). Direction codes (Dirs): Symmetric*: 0 diagonal,
// 1 vertical (i-1, j), 2 horizontal (i, j-1); Asymmetric: 0 (i-1, j-1),
// 1 (i-1, j), 2 (i-1, j-2). After each row hook(i, g, lo, hi, dir) runs;
// returning false abandons (the function then returns nullptr). Returns the
// last row (g[j] for j in [lo(i1), hi(i1)]).
// resume: continue a run whose earlier rows were computed by earlier calls
// (the path started before i0); iLast: last row of the whole run.
template <StepPattern P, bool Dirs, class Src, class Hook>
const double* forwardRows(const Src& src, Index i0, Index i1, const Ranges& rg, double startW,
                          Work& wk, Hook&& hook, const std::atomic<bool>* cancel,
                          bool resume = false, Index iLast = -1) {
  using W = Weights<P>;
  if (!resume) wk.flip = false;
  if (iLast < 0) iLast = i1;
  const Index iStart = resume ? -1 : i0;
  double* prev = wk.flip ? wk.gb() : wk.ga();
  double* cur = wk.flip ? wk.ga() : wk.gb();
  std::uint8_t* dir = wk.dirs();
  double* scratch = wk.scratch();
  for (Index i = i0; i <= i1; ++i) {
    if ((i - i0) % 4 == 0) pollCancel(cancel);
    const Index lo = rg.lo(i), hi = rg.hi(i);
    const double* d = src.row(i, lo, hi, scratch);
    cur[lo - 1] = kInf;
    cur[lo - 2] = kInf;
    if (i == iStart) {
      cur[lo] = startW * d[lo];
      if constexpr (Dirs) dir[lo] = 0;
      for (Index j = lo + 1; j <= hi; ++j) {
        if constexpr (P == StepPattern::Asymmetric) {
          cur[j] = kInf;
        } else {
          cur[j] = cur[j - 1] + W::h * d[j];
        }
        if constexpr (Dirs) dir[j] = 2;
      }
    } else if constexpr (P == StepPattern::Asymmetric) {
      for (Index j = lo; j <= hi; ++j) {
        const double a = prev[j - 1], b = prev[j], c = prev[j - 2];
        double m = a;
        std::uint8_t k = 0;
        if (b < m) m = b, k = 1;
        if (c < m) m = c, k = 2;
        cur[j] = d[j] + m;
        if constexpr (Dirs) dir[j] = k;
      }
    } else {
      // Vertical and diagonal moves depend only on the previous row: a
      // vectorisable pass, then the serial horizontal pass.
      for (Index j = lo; j <= hi; ++j) {
        const double dv = prev[j] + W::v * d[j], dd = prev[j - 1] + W::d * d[j];
        cur[j] = dd <= dv ? dd : dv;
        if constexpr (Dirs) dir[j] = dd <= dv ? 0 : 1;
      }
      for (Index j = lo + 1; j <= hi; ++j) {
        const double hz = cur[j - 1] + W::h * d[j];
        if (hz < cur[j]) {
          cur[j] = hz;
          if constexpr (Dirs) dir[j] = 2;
        }
      }
    }
    if (i < iLast)  // cells the next row reads but this row did not write
      for (Index j = hi + 1, e = rg.hi(i + 1); j <= e; ++j) cur[j] = kInf;
    if (!hook(i, static_cast<const double*>(cur), lo, hi, static_cast<const std::uint8_t*>(dir)))
      return nullptr;
    std::swap(prev, cur);
    wk.flip = !wk.flip;
  }
  return prev;
}

// Backward recursion: B(i, j) = cheapest continuation from (i, j) to (i1, j1),
// excluding d(i, j), each later cell weighted by the step entering it.
// Computes rows i1 down to istop; returns row istop (b[j], j in [lo, hi]).
template <StepPattern P, class Src>
const double* backwardRows(const Src& src, Index istop, Index i1, const Ranges& rg, Work& wk,
                           std::vector<double>& cost2, const std::atomic<bool>* cancel) {
  using W = Weights<P>;
  double* nb = wk.ga();  // row i+1
  double* cb = wk.gb();  // row i
  double* sc = wk.scratch();
  double* sn = cost2.data() - wk.j0;
  const double* dn = nullptr;  // costs of row i+1
  Index nlo = 0, nhi = -1;
  for (Index i = i1; i >= istop; --i) {
    if ((i1 - i) % 4 == 0) pollCancel(cancel);
    const Index lo = rg.lo(i), hi = rg.hi(i);
    const double* dc = src.row(i, lo, hi, sc);
    for (Index j = hi; j >= lo; --j) {
      double v = kInf;
      if (i == i1) {
        if (j == hi) v = 0;
      } else if constexpr (P == StepPattern::Asymmetric) {
        for (Index k = 0; k <= 2; ++k)
          if (j + k >= nlo && j + k <= nhi) v = std::min(v, nb[j + k] + dn[j + k]);
      } else {
        if (j >= nlo && j <= nhi) v = nb[j] + W::v * dn[j];
        if (j + 1 >= nlo && j + 1 <= nhi) v = std::min(v, nb[j + 1] + W::d * dn[j + 1]);
      }
      if constexpr (P != StepPattern::Asymmetric)
        if (j < hi) v = std::min(v, cb[j + 1] + W::h * dc[j + 1]);
      cb[j] = v;
    }
    std::swap(nb, cb);
    std::swap(sc, sn);
    dn = dc;
    nlo = lo;
    nhi = hi;
  }
  return nb;
}

// Symmetric1/2 forward recursion by skewed strips of K rows: the strip is
// advanced one anti-diagonal at a time, row r at column t - r. The K cells of
// one step are independent (they read only the two previous steps), which
// turns the latency-bound horizontal chain of the row-by-row recursion into
// K-way instruction-level parallelism held in registers. Row r of the strip
// may only visit columns [lo[r], hi[r]] (band / sub-rectangle); outside, g is
// +inf. prev: g of the row above the strip (+inf outside its range, g[lo-1]
// included); out receives g of the strip's last row on its range.
template <StepPattern P, int K, bool Dirs>
void stripRows(const double* const* rowsIn, const Index* loIn, const Index* hiIn,
               const double* prev, double* out, std::uint8_t* const* dirsIn) {
  // Local copies: byte stores (directions) may alias anything reachable
  // through a pointer, which would force reloads every step.
  const double* rows[K];
  std::uint8_t* dirs[K];
  Index lo[K], hi[K];
  for (int r = 0; r < K; ++r) {
    rows[r] = rowsIn[r];
    dirs[r] = dirsIn[r];
    lo[r] = loIn[r];
    hi[r] = hiIn[r];
  }
  double v1[K], v2[K];  // g of each strip row at steps t-1 and t-2
  for (int r = 0; r < K; ++r) v1[r] = v2[r] = kInf;
  auto step = [&]<bool Checked>(Index t) {
    double n[K];
#pragma GCC unroll 16
    for (int r = 0; r < K; ++r) {
      const Index c = t - r;
      if (Checked && (c < lo[r] || c > hi[r])) {
        n[r] = kInf;
        continue;
      }
      const double up = r == 0 ? prev[c] : v1[r - 1];
      const double diag = r == 0 ? prev[c - 1] : v2[r - 1];
      const double d = rows[r][c];
      const double a = P == StepPattern::Symmetric2 ? diag + d : diag;
      if constexpr (Dirs) {
        // Values by min (no blends), the code by flag arithmetic (no
        // branches: random costs would mispredict half the time).
        const double mm = std::min(up, a);  // equal values: either code is right
        const unsigned dg = a <= up, hz = v1[r] < mm;
        dirs[r][c] = static_cast<std::uint8_t>((hz << 1) | (~hz & ~dg & 1u));
        n[r] = d + std::min(mm, v1[r]);
      } else {
        n[r] = d + std::min(std::min(up, a), v1[r]);
      }
    }
#pragma GCC unroll 16
    for (int r = 0; r < K; ++r) {
      v2[r] = v1[r];
      v1[r] = n[r];
    }
    const Index c = t - (K - 1);
    if (!Checked || (c >= lo[K - 1] && c <= hi[K - 1])) out[c] = n[K - 1];
  };
  // All rows are inside their range for t in [t0, t1] (lo[r] + r and
  // hi[r] + r increase with r since lo, hi are non-decreasing).
  Index t0 = lo[0], t1 = hi[0];
  for (int r = 1; r < K; ++r) {
    t0 = std::max(t0, lo[r] + r);
    t1 = std::min(t1, hi[r] + r);
  }
  const Index first = lo[0], last = hi[K - 1] + K - 1;
  Index t = first;
  for (; t < t0 && t <= last; ++t) step.template operator()<true>(t);
  for (; t <= t1; ++t) step.template operator()<false>(t);
  for (; t <= last; ++t) step.template operator()<true>(t);
}

// Buffers of the strip recursion over columns [j0, j1]: two g rows with
// guards, K cost rows (row fillers only) and K direction rows.
struct StripWork {
  static constexpr int KMax = 8;
  Index j0 = 0, w = 0;
  bool flip = false;  // g of the last finished row is in b (else a)
  std::vector<double> a, b, cost;
  std::vector<std::uint8_t> dir;
  void reset(Index lo, Index hi, bool needCost, bool needDirs) {
    j0 = lo;
    w = hi - lo + 1;
    flip = false;
    const std::size_t uw = static_cast<std::size_t>(w);
    a.assign(uw + 4, kInf);
    b.assign(uw + 4, kInf);
    cost.assign(needCost ? KMax * uw : 0, 0.0);
    dir.assign(needDirs ? KMax * uw : 0, 0);
  }
};

// Forward Symmetric1/2 recursion over rows i0..i1 by strips (resume, iLast:
// as forwardRows), the path
// starting at (i0, lo(i0)) with g = startWeight * d there (a virtual g = 0
// diagonally before it). dirRow(i, lo, hi, dir) receives each row's
// directions (Dirs; codes as forwardRows). stripEnd(i, g, lo, hi) sees the
// last row of each strip and returns false to abandon (-> nullptr).
// Returns the last row's g.
template <StepPattern P, bool Dirs, class Src, class DirRow, class StripEnd>
const double* stripForward(const Src& src, Index i0, Index i1, const Ranges& rg, StripWork& wk,
                           DirRow&& dirRow, StripEnd&& stripEnd, const std::atomic<bool>* cancel,
                           bool resume = false, Index iLast = -1) {
  constexpr int KMax = StripWork::KMax;
  if (!resume) wk.flip = false;
  if (iLast < 0) iLast = i1;
  double* prev = (wk.flip ? wk.b.data() : wk.a.data()) + 2 - wk.j0;
  double* out = (wk.flip ? wk.a.data() : wk.b.data()) + 2 - wk.j0;
  const Index s0 = rg.lo(i0);
  if (!resume) prev[s0 - 1] = 0;
  const double* rows[KMax];
  std::uint8_t* dirs[KMax];
  Index lo[KMax], hi[KMax];
  for (Index i = i0; i <= i1;) {
    pollCancel(cancel);
    const Index left = i1 - i + 1;
    const int K = left >= 8 ? 8 : left >= 4 ? 4 : left >= 2 ? 2 : 1;
    for (int r = 0; r < K; ++r) {
      lo[r] = rg.lo(i + r);
      hi[r] = rg.hi(i + r);
      double* sc = wk.cost.empty() ? nullptr : wk.cost.data() + r * wk.w - wk.j0;
      rows[r] = src.row(i + r, lo[r], hi[r], sc);
      dirs[r] = Dirs ? wk.dir.data() + r * wk.w - wk.j0 : nullptr;
    }
    switch (K) {
      case 8:
        stripRows<P, 8, Dirs>(rows, lo, hi, prev, out, dirs);
        break;
      case 4:
        stripRows<P, 4, Dirs>(rows, lo, hi, prev, out, dirs);
        break;
      case 2:
        stripRows<P, 2, Dirs>(rows, lo, hi, prev, out, dirs);
        break;
      default:
        stripRows<P, 1, Dirs>(rows, lo, hi, prev, out, dirs);
        break;
    }
    if (!resume && i == i0) prev[s0 - 1] = kInf;
    if constexpr (Dirs)
      for (int r = 0; r < K; ++r) dirRow(i + r, lo[r], hi[r], dirs[r]);
    const Index li = i + K - 1, llo = lo[K - 1], lhi = hi[K - 1];
    // Guards: cells the next strip's first row reads but this one did not write.
    out[llo - 1] = kInf;
    if (li < iLast)
      for (Index j = lhi + 1, e = rg.hi(li + 1); j <= e; ++j) out[j] = kInf;
    std::swap(prev, out);
    wk.flip = !wk.flip;
    if (!stripEnd(li, static_cast<const double*>(prev), llo, lhi)) return nullptr;
    i += K;
  }
  return prev;
}

}  // namespace md::match::detail
