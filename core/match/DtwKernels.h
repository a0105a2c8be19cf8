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
#include <chrono>
#include <cstdint>
#include <exception>
#include <limits>
#include <mutex>
#include <thread>
#include <type_traits>
#include <vector>

namespace md::match::detail {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

inline void pollCancel(const std::atomic<bool>* c) {
  if (c && c->load(std::memory_order_relaxed)) throw Cancelled();
}

// Row sources: row(i, lo, hi, scratch) returns p with p[j] = d(i, j) for j in
// [lo, hi]; scratch is a buffer valid for those j. kFills: the source writes
// costs into scratch (part(i, a, b, scratch) fills columns a..b only), so the
// strip kernel asks for them a tile at a time, just before it needs them.
struct MatrixRows {
  static constexpr bool kFills = false;
  const double* data;
  Index stride;
  const double* row(Index i, Index, Index, double*) const { return data + i * stride; }
  void part(Index, Index, Index, double*) const {}
};

struct FillRows {
  static constexpr bool kFills = true;
  const RowFill* fill;
  const double* row(Index i, Index lo, Index hi, double* scratch) const {
    part(i, lo, hi, scratch);
    return scratch;
  }
  void part(Index i, Index a, Index b, double* scratch) const {
    if (b >= a) (*fill)(i, a, b, scratch + a);
  }
};

template <class F>
struct CellRows {
  static constexpr bool kFills = true;
  const F* f;
  const double* row(Index i, Index lo, Index hi, double* scratch) const {
    part(i, lo, hi, scratch);
    return scratch;
  }
  void part(Index i, Index a, Index b, double* scratch) const {
    for (Index j = a; j <= b; ++j) scratch[j] = (*f)(i, j);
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

// Asymmetric forward recursion over rows i0..i1 (no horizontal step: each row
// is one vectorisable loop), the path starting at (i0, lo(i0)) with value
// startW * d(i0, lo(i0)). Direction codes (Dirs): 0 (i-1, j-1), 1 (i-1, j),
// 2 (i-1, j-2). After each row hook(i, g, lo, hi, dir) runs; returning false
// abandons (the function then returns nullptr). Returns the last row (g[j]
// for j in [lo(i1), hi(i1)]).
// resume: continue a run whose earlier rows were computed by earlier calls
// (the path started before i0); iLast: last row of the whole run.
template <StepPattern P, bool Dirs, class Src, class Hook>
const double* forwardRows(const Src& src, Index i0, Index i1, const Ranges& rg, double startW,
                          Work& wk, Hook&& hook, const std::atomic<bool>* cancel,
                          bool resume = false, Index iLast = -1) {
  static_assert(P == StepPattern::Asymmetric, "Symmetric1/2 run by strips (stripForward)");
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
        cur[j] = kInf;
        if constexpr (Dirs) dir[j] = 2;
      }
    } else {
      for (Index j = lo; j <= hi; ++j) {
        const double a = prev[j - 1], b = prev[j], c = prev[j - 2];
        double m = a;
        std::uint8_t k = 0;
        if (b < m) m = b, k = 1;
        if (c < m) m = c, k = 2;
        cur[j] = d[j] + m;
        if constexpr (Dirs) dir[j] = k;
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

// Steps of the strip kernel between two tile hooks: the cost rows of a row
// filler are produced a tile at a time just ahead of the recursion (they stay
// in the first-level cache), and parallel strips synchronise per tile.
inline constexpr Index kTile = 256;

// Symmetric1/2 forward recursion by skewed strips of K rows: the strip is
// advanced one anti-diagonal at a time, row r at column t - r. The K cells of
// one step are independent (they read only the two previous steps), which
// turns the latency-bound horizontal chain of the row-by-row recursion into
// K-way instruction-level parallelism held in registers. Row r of the strip
// may only visit columns [lo[r], hi[r]] (band / sub-rectangle); outside, g is
// +inf. prev: g of the row above the strip (+inf outside its range, g[lo-1]
// included); out receives g of the strip's last row on its range.
// tile.before(ta, tb) runs before steps ta..tb, tile.after(tb) after them.
// Orig: each cell also carries its origin, the column at which its optimal
// path left a reference row above the strip (chosen by the same comparisons
// as the direction codes, so ties go the same way): prevO holds the origins
// of the row above (the column itself when that row is the reference row),
// outO receives those of the strip's last row.
// Masked (Orig): origins picked by masks instead of branches (below).
template <StepPattern P, int K, bool Dirs, bool Orig, bool Masked, class Tile>
void stripRows(const double* const* rowsIn, const Index* loIn, const Index* hiIn,
               const double* prev, double* out, std::uint8_t* const* dirsIn, const Index* prevO,
               Index* outO, Tile& tile) {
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
  Index o1[K], o2[K];   // their origins (Orig)
  for (int r = 0; r < K; ++r) {
    v1[r] = v2[r] = kInf;
    o1[r] = o2[r] = 0;
  }
  auto step = [&]<bool Checked>(Index t) {
    double n[K];
    Index on[K];
#pragma GCC unroll 16
    for (int r = 0; r < K; ++r) {
      const Index c = t - r;
      if (Checked && (c < lo[r] || c > hi[r])) {
        n[r] = kInf;
        if constexpr (Orig) on[r] = 0;
        continue;
      }
      const double up = r == 0 ? prev[c] : v1[r - 1];
      const double diag = r == 0 ? prev[c - 1] : v2[r - 1];
      const double d = rows[r][c];
      const double a = P == StepPattern::Symmetric2 ? diag + d : diag;
      if constexpr (Dirs) {
        // Values by min (no blends), the code by flag arithmetic (no
        // branches: random costs would mispredict half the time).
        // Bit 0: vertical beats diagonal; bit 1: horizontal beats both.
        const double mm = std::min(up, a);  // equal values: either code is right
        const unsigned vt = a > up, hz = v1[r] < mm;
        dirs[r][c] = static_cast<std::uint8_t>(vt | hz << 1);
        n[r] = d + std::min(mm, v1[r]);
      } else if constexpr (Orig) {
        // The predecessor the direction code would name, by the same tests.
        const double mm = std::min(up, a);
        const Index upO = r == 0 ? prevO[c] : o1[r - 1];
        const Index diagO = r == 0 ? prevO[c - 1] : o2[r - 1];
        // Branches predict well when neighbouring cells decide alike (real
        // captures: 15-20 % faster than masks); with white-noise costs they
        // mispredict half the time (2-3 times slower than masks). Both give
        // the same origins; stripForward times them and keeps the faster.
        if constexpr (Masked) {
          const Index vt = -static_cast<Index>(a > up), hz = -static_cast<Index>(v1[r] < mm);
          const Index t = diagO ^ ((diagO ^ upO) & vt);
          on[r] = t ^ ((t ^ o1[r]) & hz);
        } else {
          const Index t = a > up ? upO : diagO;
          on[r] = v1[r] < mm ? o1[r] : t;
        }
        n[r] = d + std::min(mm, v1[r]);
      } else {
        n[r] = d + std::min(std::min(up, a), v1[r]);
      }
    }
#pragma GCC unroll 16
    for (int r = 0; r < K; ++r) {
      v2[r] = v1[r];
      v1[r] = n[r];
      if constexpr (Orig) {
        o2[r] = o1[r];
        o1[r] = on[r];
      }
    }
    const Index c = t - (K - 1);
    if (!Checked || (c >= lo[K - 1] && c <= hi[K - 1])) {
      out[c] = n[K - 1];
      if constexpr (Orig) outO[c] = on[K - 1];
    }
  };
  // All rows are inside their range for t in [t0, t1] (lo[r] + r and
  // hi[r] + r increase with r since lo, hi are non-decreasing).
  Index t0 = lo[0], t1 = hi[0];
  for (int r = 1; r < K; ++r) {
    t0 = std::max(t0, lo[r] + r);
    t1 = std::min(t1, hi[r] + r);
  }
  const Index first = lo[0], last = hi[K - 1] + K - 1;
  for (Index ta = first; ta <= last; ta += kTile) {
    const Index tb = std::min(last, ta + kTile - 1);
    tile.before(ta, tb);
    Index t = ta;
    for (const Index e = std::min(t0 - 1, tb); t <= e; ++t) step.template operator()<true>(t);
    for (const Index e = std::min(t1, tb); t <= e; ++t) step.template operator()<false>(t);
    for (; t <= tb; ++t) step.template operator()<true>(t);
    tile.after(tb);
  }
}

// Buffers of the strip recursion over columns [j0, j1], for `threads`
// workers: threads + 1 g rows with guards (strip s reads row s and writes row
// s + 1, modulo), and per worker K cost rows (row fillers only) and K
// direction rows.
struct StripWork {
  static constexpr int KMax = 8;
  Index j0 = 0, w = 0;
  int threads = 1;
  int cur = 0;  // the g row holding the last finished row
  std::vector<std::vector<double>> g;
  std::vector<std::vector<Index>> og;  // the origins of each g row (Orig only)
  std::vector<double> cost;
  std::vector<std::uint8_t> dir;
  void reset(Index lo, Index hi, bool needCost, bool needDirs, int nthreads = 1,
             bool needOrigins = false) {
    j0 = lo;
    w = hi - lo + 1;
    threads = std::max(1, nthreads);
    cur = 0;
    const std::size_t uw = static_cast<std::size_t>(w);
    // assign() keeps a buffer's memory when it is large enough: a reused
    // StripWork (divide and conquer's blocks) touches no fresh pages.
    g.resize(static_cast<std::size_t>(threads) + 1);
    for (auto& r : g) r.assign(uw + 4, kInf);
    og.resize(needOrigins ? g.size() : 0);
    for (auto& r : og) r.assign(uw + 4, 0);
    const std::size_t per = KMax * uw * static_cast<std::size_t>(threads);
    cost.assign(needCost ? per : 0, 0.0);
    dir.assign(needDirs ? per : 0, 0);
  }
  int buffers() const { return threads + 1; }
  double* row(int b) { return g[static_cast<std::size_t>(b)].data() + 2 - j0; }
  Index* origins(int b) { return og[static_cast<std::size_t>(b)].data() + 2 - j0; }
  double* costRow(int worker, int r) {
    return cost.data() + (static_cast<std::ptrdiff_t>(worker) * KMax + r) * w - j0;
  }
  std::uint8_t* dirRow(int worker, int r) {
    return dir.data() + (static_cast<std::ptrdiff_t>(worker) * KMax + r) * w - j0;
  }
};

// How many workers a strip recursion over `rows` x `width` cells should use
// when `wanted` threads are allowed (0: all cores): parallel strips meet once
// per tile, so narrow or short problems stay on the calling thread.
inline int stripThreads(unsigned wanted, Index rows, Index width) {
  unsigned t = wanted == 0 ? std::max(1u, std::thread::hardware_concurrency()) : wanted;
  if (width < 8 * kTile || rows < 16 * StripWork::KMax) t = 1;
  return static_cast<int>(std::min<unsigned>(t, 64));
}

inline void cpuRelax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#endif
}

// The progress of parallel strips: the last column of its last row each strip
// has finished (max once its guards are written too).
class StripSync {
 public:
  explicit StripSync(std::size_t strips) : done_(strips) {
    for (auto& d : done_) d.v.store(kNone, std::memory_order_relaxed);
  }
  bool ready(std::size_t s, Index c) const {
    return done_[s].v.load(std::memory_order_acquire) >= c;
  }
  // Blocks until strip s has finished its last row up to column c: spins up
  // to kSpinUs (the strip above is usually just ahead: two workers at the
  // same pace meet at every tile), then sleeps (a descheduled worker).
  void wait(std::size_t s, Index c) {
    std::atomic<Index>& d = done_[s].v;
    if (d.load(std::memory_order_acquire) >= c) return check();
    const auto until = std::chrono::steady_clock::now() + std::chrono::microseconds(kSpinUs);
    for (int spin = 1;; ++spin) {
      if (d.load(std::memory_order_acquire) >= c) return check();
      cpuRelax();
      if (spin % 64 == 0 && std::chrono::steady_clock::now() > until) break;
    }
    sleepers_.fetch_add(1);  // seq_cst: publish() sees it, or wait() sees the new value
    for (Index v; (v = d.load()) < c;) d.wait(v);
    sleepers_.fetch_sub(1);
    check();
  }
  // Wakes sleepers only when there are some: a wake is a system call, and
  // strips publish once per tile.
  void publish(std::size_t s, Index c) {
    done_[s].v.store(c);
    if (sleepers_.load() > 0) done_[s].v.notify_all();
  }
  // Stops every worker (abandoned, cancelled or failed): waiters wake and
  // leave by Stopped.
  void stop() {
    stopped_.store(true);
    for (auto& d : done_) {
      d.v.store(kAll);
      if (sleepers_.load() > 0) d.v.notify_all();
    }
  }
  bool stopped() const { return stopped_.load(std::memory_order_relaxed); }
  struct Stopped {};
  static constexpr Index kNone = std::numeric_limits<Index>::min();
  // Spin this long before sleeping: the strip above is usually a fraction of
  // a tile ahead, and a sleep costs a system call on each side plus a wake-up
  // (tens of microseconds in a VM), more than a tile's work.
  static constexpr int kSpinUs = 200;
  static constexpr Index kAll = std::numeric_limits<Index>::max();

 private:
  void check() const {
    if (stopped()) throw Stopped{};
  }
  // One cache line per strip: neighbouring strips run on different workers,
  // and a shared line would move between their cores at every publish.
  struct alignas(64) Slot {
    std::atomic<Index> v;
  };
  std::vector<Slot> done_;
  alignas(64) std::atomic<int> sleepers_{0};
  std::atomic<bool> stopped_{false};
};

// Which of two equivalent kernel variants runs a worker's next strip: each is
// timed per cell (a running mean over its last strips, each strip counted at
// most twice the mean: a strip that waited or was descheduled must not decide);
// the faster runs, the other again every 16th strip in case the data changed.
// A worker's first two strips (fresh buffers) are not counted.
class VariantClock {
 public:
  int pick(std::size_t strip) const {
    if (seen_[0] == 0) return 0;
    if (seen_[1] == 0) return 1;
    const int best = perCell_[1] < perCell_[0] ? 1 : 0;
    return strip % 16 == 15 ? 1 - best : best;
  }
  void record(int v, double seconds, double cells) {
    if (cells <= 0 || warmup_ > 0) {
      warmup_ -= warmup_ > 0;
      return;
    }
    const double x = seconds / cells;
    perCell_[v] = seen_[v]++ == 0 ? x : 0.75 * perCell_[v] + 0.25 * std::min(x, 2 * perCell_[v]);
  }

 private:
  double perCell_[2] = {0, 0};
  int seen_[2] = {0, 0};
  int warmup_ = 2;
};

// Forward Symmetric1/2 recursion over rows i0..i1 by strips, on wk.threads
// workers (strip s on worker s mod threads, each strip one tile behind the
// one above it: a wavefront). The path starts at (i0, lo(i0)) with
// g = startWeight * d there (a virtual g = 0 diagonally before it), or, with
// resume, continues from the g row wk.row(wk.cur) of row i0 - 1 (+inf outside
// its range). iLast: the last row of the whole run (guards for the row after
// i1 when more follow). dirRow(i, lo, hi, dir) receives each row's directions
// (Dirs; bit 1: horizontal (i, j-1), else bit 0: vertical (i-1, j), else
// diagonal); stripEnd(i, g, lo, hi) sees the last row of
// each strip and returns false to abandon (-> nullptr). With several workers
// both are called from the workers (for different rows at once), and so is
// the row source. Returns the last row's g (in wk.row(wk.cur)).
// Orig (wk reset with origins, no resume): the cells also carry their
// origins (stripRows) with respect to reference rows i0 - 1 and
// i0 + q * period - 1 (q >= 1; period a multiple of 8, so each is the last
// row of a strip); stripEnd then also receives the last row's origins,
// stripEnd(i, g, lo, hi, origins), and the last row's are in
// wk.origins(wk.cur).
template <StepPattern P, bool Dirs, bool Orig = false, class Src, class DirRow, class StripEnd>
const double* stripForward(const Src& src, Index i0, Index i1, const Ranges& rg, StripWork& wk,
                           DirRow&& dirRow, StripEnd&& stripEnd, const std::atomic<bool>* cancel,
                           bool resume = false, Index iLast = -1, Index period = 0) {
  static_assert(!(Orig && Dirs), "origins replace the directions");
  constexpr int KMax = StripWork::KMax;
  if (!resume) wk.cur = 0;
  if (iLast < 0) iLast = i1;
  struct Strip {
    Index i;
    int k;
  };
  std::vector<Strip> strips;
  for (Index i = i0; i <= i1;) {
    const Index left = i1 - i + 1;
    const int k = left >= 8 ? 8 : left >= 4 ? 4 : left >= 2 ? 2 : 1;
    strips.push_back({i, k});
    i += k;
  }
  const int nb = wk.buffers(), start = wk.cur;
  const Index s0 = rg.lo(i0);
  if (!resume) wk.row(start)[s0 - 1] = 0;
  const bool parallel = wk.threads > 1 && strips.size() > 1;
  StripSync sync(parallel ? strips.size() : 0);
  std::vector<VariantClock> clocks(Orig ? static_cast<std::size_t>(wk.threads) : 0);

  auto slot = [&](std::size_t s) {
    return static_cast<int>((static_cast<std::size_t>(start) + s) % nb);
  };
  auto buffer = [&](std::size_t s) { return wk.row(slot(s)); };
  // Origins of a reference row: the column itself (guards included).
  std::vector<Index> identity;
  if constexpr (Orig) {
    identity.resize(static_cast<std::size_t>(wk.w) + 4);
    for (std::size_t k = 0; k < identity.size(); ++k)
      identity[k] = wk.j0 - 2 + static_cast<Index>(k);
  }
  // Runs strip s on `worker`; false: abandoned.
  auto runStrip = [&](std::size_t s, int worker) {
    const Index i = strips[s].i;
    const int K = strips[s].k;
    const double* prev = buffer(s);
    double* out = buffer(s + 1);
    const Index* prevO = nullptr;
    Index* outO = nullptr;
    if constexpr (Orig) {
      const bool fresh = i == i0 || (period > 0 && (i - i0) % period == 0);
      prevO = fresh ? identity.data() + 2 - wk.j0 : wk.origins(slot(s));
      outO = wk.origins(slot(s + 1));
    }
    double* scratch[KMax];
    const double* rows[KMax];
    std::uint8_t* dirs[KMax];
    Index lo[KMax], hi[KMax];
    for (int r = 0; r < K; ++r) {
      lo[r] = rg.lo(i + r);
      hi[r] = rg.hi(i + r);
      scratch[r] = Src::kFills ? wk.costRow(worker, r) : nullptr;
      rows[r] = Src::kFills ? scratch[r] : src.row(i + r, lo[r], hi[r], nullptr);
      dirs[r] = Dirs ? wk.dirRow(worker, r) : nullptr;
    }
    // `out` was last written by strip s - nb (another worker): let it finish.
    if (parallel && s >= static_cast<std::size_t>(nb))
      sync.wait(s - static_cast<std::size_t>(nb), StripSync::kAll);
    const Index li = i + K - 1, llo = lo[K - 1], lhi = hi[K - 1];
    // Guard left of the last row, read by the next strip from its first step.
    out[llo - 1] = kInf;
    struct Tile {
      const Src& src;
      StripSync* sync;
      std::size_t s;
      Index i;
      int K;
      const Index* lo;
      const Index* hi;
      double* const* scratch;
      Index filled[KMax];  // row r's costs are in scratch up to column filled[r]
      // Costs of every step up to t (row r: columns up to t - r).
      void fillTo(Index t) {
        if constexpr (Src::kFills)
          for (int r = 0; r < K; ++r)
            if (const Index b = std::min(t - r, hi[r]); b > filled[r]) {
              src.part(i + r, filled[r] + 1, b, scratch[r]);
              filled[r] = b;
            }
      }
      void before(Index, Index tb) {
        // This tile's costs first: they do not depend on the strip above.
        fillTo(tb);
        if (!sync || s == 0) return;
        // Row 0 reads the row above at columns up to min(tb, hi[0]). While it
        // is not there yet, the next tiles' costs are useful work.
        const Index need = std::min(tb, hi[0]), last = hi[K - 1] + K - 1;
        for (Index ahead = tb; Src::kFills && ahead < last && !sync->ready(s - 1, need);)
          fillTo(ahead = std::min(last, ahead + kTile));
        sync->wait(s - 1, need);
      }
      void after(Index tb) {
        if (sync) sync->publish(s, tb - (K - 1));
      }
    } tile{src, parallel ? &sync : nullptr, s, i, K, lo, hi, scratch, {}};
    for (int r = 0; r < K; ++r) tile.filled[r] = lo[r] - 1;
    int variant = 0;
    std::chrono::steady_clock::time_point t0;
    if constexpr (Orig) {
      variant = clocks[static_cast<std::size_t>(worker)].pick(s);
      t0 = std::chrono::steady_clock::now();
    }
    auto kernel = [&]<int KK>() {
      if (Orig && variant == 1)  // (the masked variant exists for Orig only)
        stripRows<P, KK, Dirs, Orig, Orig>(rows, lo, hi, prev, out, dirs, prevO, outO, tile);
      else
        stripRows<P, KK, Dirs, Orig, false>(rows, lo, hi, prev, out, dirs, prevO, outO, tile);
    };
    switch (K) {
      case 8:
        kernel.template operator()<8>();
        break;
      case 4:
        kernel.template operator()<4>();
        break;
      case 2:
        kernel.template operator()<2>();
        break;
      default:
        kernel.template operator()<1>();
        break;
    }
    if constexpr (Orig) {
      double cells = 0;
      for (int r = 0; r < K; ++r) cells += static_cast<double>(hi[r] - lo[r] + 1);
      clocks[static_cast<std::size_t>(worker)].record(
          variant, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
          cells);
    }
    // Guards right of the last row: cells the next strip reads but this one
    // did not write.
    if (li < iLast)
      for (Index j = lhi + 1, e = rg.hi(li + 1); j <= e; ++j) out[j] = kInf;
    bool more;
    if constexpr (Orig)
      more =
          stripEnd(li, static_cast<const double*>(out), llo, lhi, static_cast<const Index*>(outO));
    else
      more = stripEnd(li, static_cast<const double*>(out), llo, lhi);
    if (parallel) sync.publish(s, StripSync::kAll);
    if constexpr (Dirs)
      for (int r = 0; r < K; ++r) dirRow(i + r, lo[r], hi[r], dirs[r]);
    return more;
  };

  bool abandoned = false;
  if (!parallel) {
    for (std::size_t s = 0; s < strips.size() && !abandoned; ++s) {
      pollCancel(cancel);
      abandoned = !runStrip(s, 0);
    }
  } else {
    std::exception_ptr error;
    std::mutex errorMutex;
    std::atomic<bool> gaveUp{false};
    auto work = [&](int worker) {
      try {
        for (std::size_t s = static_cast<std::size_t>(worker); s < strips.size();
             s += static_cast<std::size_t>(wk.threads)) {
          if (sync.stopped()) return;
          pollCancel(cancel);
          if (!runStrip(s, worker)) {
            gaveUp = true;
            sync.stop();
            return;
          }
        }
      } catch (const StripSync::Stopped&) {
      } catch (...) {
        {
          std::lock_guard lock(errorMutex);
          if (!error) error = std::current_exception();
        }
        sync.stop();
      }
    };
    {
      std::vector<std::jthread> pool;
      for (int t = 1; t < wk.threads; ++t) pool.emplace_back(work, t);
      work(0);
    }
    if (error) std::rethrow_exception(error);
    abandoned = gaveUp;
  }
  // The virtual start is read by the first strip only.
  if (!resume) wk.row(start)[s0 - 1] = kInf;
  if (abandoned) return nullptr;
  wk.cur = (start + static_cast<int>(strips.size() % nb)) % nb;
  return wk.row(wk.cur);
}

}  // namespace md::match::detail
