// Template implementations behind Dtw.h (included at its end).
#pragma once

#include <algorithm>
#include <cstdint>
#include <memory>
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

// The widest row of the band clipped to [rg.j0, rg.j1], over rows i0..i1.
inline Index widestRow(const Ranges& rg, Index i0, Index i1) {
  Index w = 0;
  for (Index i = i0; i <= i1; ++i) w = std::max(w, rg.hi(i) - rg.lo(i) + 1);
  return w;
}

template <class Src>
DtwResult costImpl(const Src& src, Index n, Index m, const DtwOptions& o) {
  checkSize(n, m);
  const double norm = normaliser(o.step, n, m);
  const Band band(n, m, o.band_percent);
  const Ranges rg{&band, 0, m - 1};
  const double raw = withPattern(o.step, [&]<StepPattern P>(PatternTag<P>) -> double {
    if constexpr (P != StepPattern::Asymmetric) {
      StripWork wk;
      wk.reset(0, m - 1, Src::kFills, false, stripThreads(o.threads, n, widestRow(rg, 0, n - 1)));
      auto none = [](Index, Index, Index, const std::uint8_t*) {};
      auto more = [](Index, const double*, Index, Index) { return true; };
      return stripForward<P, false>(src, 0, n - 1, rg, wk, none, more, o.cancel)[m - 1];
    } else {
      Work wk;
      wk.reset(0, m - 1);
      auto more = [](Index, const double*, Index, Index, const std::uint8_t*) { return true; };
      return forwardRows<P, false>(src, 0, n - 1, rg, startWeight(P), wk, more, o.cancel)[m - 1];
    }
  });
  DtwResult r;
  r.cost = raw;
  r.normalized = raw / norm;
  return r;
}

// 2-bit directions over the allowed cells of rows i0..i1 (4 cells per byte).
// Each row starts on a byte, so workers filling different rows never share one.
class PackedDirs {
 public:
  PackedDirs() = default;
  PackedDirs(const Ranges& rg, Index i0, Index i1) { reset(rg, i0, i1); }
  // Every byte of a row is written by setRow: a reused PackedDirs keeps its
  // memory and needs no clearing.
  void reset(const Ranges& rg, Index i0, Index i1) {
    i0_ = i0;
    const std::size_t rows = static_cast<std::size_t>(i1 - i0 + 1);
    off_.resize(rows + 1);
    lo_.resize(rows);
    off_[0] = 0;
    for (std::size_t k = 0; k < rows; ++k) {
      const Index i = i0 + static_cast<Index>(k);
      lo_[k] = rg.lo(i);
      const std::size_t cells = static_cast<std::size_t>(std::max<Index>(rg.hi(i) - lo_[k] + 1, 0));
      off_[k + 1] = off_[k] + (cells + 3) / 4 * 4;
    }
    bits_.resize(off_[rows] / 4);
  }
  static std::size_t bytes(double cells, std::size_t rows) {
    return static_cast<std::size_t>(cells / 4) + rows * (1 + sizeof(std::size_t) + sizeof(Index));
  }
  void setRow(Index i, Index lo, Index hi, const std::uint8_t* dir) {
    std::uint8_t* b = bits_.data() + off_[static_cast<std::size_t>(i - i0_)] / 4;
    Index j = lo;
    // Whole bytes: four cells at a time, one plain store each.
    for (; j + 3 <= hi; j += 4)
      *b++ =
          static_cast<std::uint8_t>(dir[j] | dir[j + 1] << 2 | dir[j + 2] << 4 | dir[j + 3] << 6);
    std::uint8_t last = 0;
    for (int s = 0; j <= hi; ++j, s += 2) last = static_cast<std::uint8_t>(last | dir[j] << s);
    if (j > lo && (hi - lo + 1) % 4 != 0) *b = last;
  }
  int get(Index i, Index j) const {
    const std::size_t k = static_cast<std::size_t>(i - i0_);
    const std::size_t c = off_[k] + static_cast<std::size_t>(j - lo_[k]);
    return (bits_[c >> 2] >> ((c & 3) * 2)) & 3;
  }

 private:
  Index i0_ = 0;
  std::vector<std::size_t> off_;
  std::vector<Index> lo_;
  std::vector<std::uint8_t> bits_;
};

inline double allowedCells(const Ranges& rg, Index i0, Index i1) {
  double s = 0;
  for (Index i = i0; i <= i1; ++i) s += static_cast<double>(rg.hi(i) - rg.lo(i) + 1);
  return s;
}

inline std::size_t leafCells(const DtwOptions& o) {
  // A quarter of the budget, at most 16 MiB (64 M cells): a leaf then costs
  // little next to the passes. At least one strip of 8 rows.
  const std::size_t bytes = std::min<std::size_t>(o.path_memory_limit / 4, 16u << 20);
  return bytes * 4;
}

// Checkpoint rows one level of divide and conquer may keep: a 16th of the
// budget. One level (a cost pass, then the blocks with directions) covers a
// band as wide as a 10 % band on two 10-minute takes within 256 MiB; a second
// level (one more cost pass) only whole matrices of that size.
inline std::size_t checkpointBytes(const DtwOptions& o) { return o.path_memory_limit / 16; }

// Crossings (PathMethod::Crossings): one forward pass that carries each
// cell's origin keeps, every `period` rows, the origins of a checkpoint row
// (4 bytes a cell); a block between two checkpoints is then solved with
// directions on at most period x width cells. The period: the smallest
// multiple of 8 whose checkpoint rows need at most a quarter of the budget
// left after the buffers every method needs (`fixed`), the worst block's
// directions and the origin rows fitting in the rest; 0 when none does.
struct CrossingPlan {
  Index period = 0;
  std::size_t bytes = 0;  // checkpoint rows + the worst block + origin rows
};
inline CrossingPlan planCrossings(Index rows, Index width, int threads, std::size_t fixed,
                                  const DtwOptions& o) {
  CrossingPlan c;
  if (o.step == StepPattern::Asymmetric || rows < 16 || o.path_memory_limit <= fixed) return c;
  const std::size_t avail = o.path_memory_limit - fixed, uw = static_cast<std::size_t>(width);
  const std::size_t origins =
      (static_cast<std::size_t>(threads) + 1) * (uw + 4) * sizeof(Index) + (uw + 4) * sizeof(Index);
  for (Index period = 8; period < rows; period += 8) {
    const std::size_t cps = static_cast<std::size_t>((rows - 1) / period);
    const std::size_t store = cps * (uw * sizeof(std::int32_t) + 64);
    if (store > avail / 4) continue;
    const std::size_t block = PackedDirs::bytes(
        static_cast<double>(period) * static_cast<double>(width), static_cast<std::size_t>(period));
    if (store + block + origins <= avail) c = {period, store + block + origins};
    return c;
  }
  return c;
}

// How divide and conquer cuts `rows` rows of width `width` into blocks: their
// count and rows per block (a multiple of 8, one strip, so the cost pass has a
// strip end at every block boundary). blocks == 1: a leaf.
struct Split {
  Index blocks = 1, rows = 0;
};
inline Split splitRows(Index rows, Index width, double cells, std::size_t leaf,
                       std::size_t cpBytes) {
  Split s{1, rows};
  if (rows <= 8 || cells <= static_cast<double>(leaf)) return s;
  const Index leafRows = std::max<Index>(
      8, static_cast<Index>(static_cast<double>(leaf) / std::max<Index>(width, 1)) / 8 * 8);
  const Index needed = (rows + leafRows - 1) / leafRows;
  const Index most = std::max<Index>(
      2, static_cast<Index>(cpBytes / (static_cast<std::size_t>(width) * sizeof(double) + 1)));
  s.blocks = std::max<Index>(2, std::min(needed, most));
  s.rows = ((rows + s.blocks - 1) / s.blocks + 7) / 8 * 8;
  s.blocks = (rows + s.rows - 1) / s.rows;
  return s;
}

// Optimal path recovery by directions (2 bits per allowed cell) and, when they
// do not fit, by crossings (crossings(), below) or divide and conquer over
// checkpoint rows: a cost-only pass keeps g at the block boundaries; the
// blocks are then solved last to first, each from its checkpoint with the
// columns cut at the path's end in the block (recursively when a block's
// directions still do not fit). Every pass computes each cell exactly as the
// direction pass does, so all methods give the same path, ties included.
template <StepPattern P, class Src>
class PathSolver {
 public:
  PathSolver(const Src& src, const Band& band, const DtwOptions& o, int threads, WarpingPath& rev)
      : src_(src),
        band_(band),
        o_(o),
        threads_(threads),
        leaf_(leafCells(o)),
        cp_(checkpointBytes(o)),
        rev_(rev) {}

  // Appends the path from (b, jEnd) back to its start, reversed; returns its
  // raw cost (kInf when there is none).
  double solveAll(Index b, Index jEnd, PathMethod method, Index period) {
    double cost = kInf;
    if (method == PathMethod::DirectionMatrix)
      cost = leafPass(0, b, jEnd, nullptr, nullptr);
    else if (method == PathMethod::Crossings && crossings(b + 1, jEnd + 1, period, cost))
      return cost;
    else
      trace(0, b, jEnd, nullptr, &cost);
    return cost;
  }

 private:
  // A checkpoint: g of one row on [lo, hi] (+inf elsewhere).
  struct Row {
    Index lo = 0, hi = -1;
    std::vector<double> g;
  };

  // Forward pass over rows a..b (columns of rg), from `start` (g of row a-1)
  // or from the path start; saves g of the row before each `cuts` entry
  // (ascending) into `saved` (strips may end in any order on several
  // workers: each finds its own slot). Returns g(b, rg.j1).
  double costPass(Index a, Index b, const Ranges& rg, const Row* start,
                  const std::vector<Index>& cuts, std::vector<Row>& saved) {
    auto keep = [&](Index i, const double* g, Index lo, Index hi) {
      const auto it = std::lower_bound(cuts.begin(), cuts.end(), i + 1);
      if (it != cuts.end() && *it == i + 1) {
        Row& r = saved[static_cast<std::size_t>(it - cuts.begin())];
        r.lo = lo;
        r.hi = hi;
        r.g.assign(g + lo, g + hi + 1);
      }
      return true;
    };
    if constexpr (P != StepPattern::Asymmetric) {
      StripWork& wk = strip_;
      wk.reset(rg.j0, rg.j1, Src::kFills, false, threads_);
      load(start, wk.row(0), rg.j1);
      auto none = [](Index, Index, Index, const std::uint8_t*) {};
      return stripForward<P, false>(src_, a, b, rg, wk, none, keep, o_.cancel, start != nullptr,
                                    b)[rg.j1];
    } else {
      Work& wk = rows_;
      wk.reset(rg.j0, rg.j1);
      load(start, wk.ga(), rg.j1);
      auto hook = [&](Index i, const double* g, Index lo, Index hi, const std::uint8_t*) {
        return keep(i, g, lo, hi);
      };
      return forwardRows<P, false>(src_, a, b, rg, startWeight(P), wk, hook, o_.cancel,
                                   start != nullptr, b)[rg.j1];
    }
  }

  // PathMethod::Crossings over the whole n x m problem. Within a block's
  // rectangle [x0, x1] (the path's crossings of the checkpoint rows around
  // it), from the exact g of the crossing cell, every g is at least the whole
  // problem's and equal on the path, so the comparisons name the same
  // predecessors, ties included: the same path. Returns false (nothing
  // appended) if a block disagreed with the forward pass, which that argument
  // rules out; divide and conquer then runs.
  bool crossings(Index n, Index m, Index period, double& cost) {
    if constexpr (P == StepPattern::Asymmetric) {
      return false;
    } else {
      std::vector<Index> cps;  // checkpoint rows: the last of every period
      for (Index r = period; r < n; r += period) cps.push_back(r - 1);
      // Each checkpoint row's origins, allocated (not cleared) as its strip
      // ends: the pass touches that memory once, and stays cancellable.
      struct Cross {
        Index lo = 0, len = 0;
        std::unique_ptr<std::int32_t[]> o;
      };
      std::vector<Cross> store(cps.size());
      const Ranges rg{&band_, 0, m - 1};
      StripWork& wk = strip_;
      wk.reset(0, m - 1, Src::kFills, false, threads_, true);
      auto none = [](Index, Index, Index, const std::uint8_t*) {};
      auto keep = [&](Index i, const double*, Index lo, Index hi, const Index* org) {
        if ((i + 1) % period == 0 && i + 1 < n) {
          Cross& c = store[static_cast<std::size_t>((i + 1) / period - 1)];
          c.lo = lo;
          c.len = hi - lo + 1;
          c.o.reset(new std::int32_t[static_cast<std::size_t>(c.len)]);
          for (Index j = lo; j <= hi; ++j) c.o[j - lo] = static_cast<std::int32_t>(org[j]);
        }
        return true;
      };
      const double total = stripForward<P, false, true>(src_, 0, n - 1, rg, wk, none, keep,
                                                        o_.cancel, false, n - 1, period)[m - 1];
      if (!(total < kInf)) {
        cost = kInf;
        return true;
      }
      // The path's last column in each checkpoint row, from the end back.
      std::vector<Index> x(cps.size());
      Index o = wk.origins(wk.cur)[m - 1];
      for (std::size_t q = cps.size(); q-- > 0;) {
        const Cross& c = store[q];
        if (!c.o || o < c.lo || o >= c.lo + c.len) return false;
        x[q] = o;
        o = c.o[o - c.lo];
      }
      store = std::vector<Cross>();  // freed before the blocks
      // The blocks first to last (each needs the g its predecessor ends
      // with); leafPass appends to rev_ (reversed), so each block is traced
      // into its own piece, and the pieces go into rev_ last block first.
      std::vector<WarpingPath> pieces(cps.size() + 1);
      Row start;  // g of the crossing cell above the block
      for (std::size_t q = 0; q <= cps.size(); ++q) {
        const Index a = q == 0 ? 0 : cps[q - 1] + 1, b = q < cps.size() ? cps[q] : n - 1;
        const Index x0 = q == 0 ? 0 : x[q - 1], x1 = q < cps.size() ? x[q] : m - 1;
        if (x1 < x0) return false;
        Index enter = -1;
        rev_.swap(pieces[q]);
        const double g = leafPass(a, b, x1, q == 0 ? nullptr : &start, &enter, x0,
                                  stripThreads(threads_, b - a + 1, x1 - x0 + 1));
        rev_.swap(pieces[q]);
        if (!(g < kInf) || (q > 0 && enter != x0)) return false;
        if (q == cps.size() && g != total) return false;
        start.lo = start.hi = x1;
        start.g.assign(1, g);
      }
      for (std::size_t q = pieces.size(); q-- > 0;)
        rev_.insert(rev_.end(), pieces[q].begin(), pieces[q].end());
      cost = total;
      return true;
    }
  }

  // A checkpoint into a fresh (+inf) g row of columns up to j1.
  static void load(const Row* r, double* g, Index j1) {
    if (r && r->lo <= j1)
      std::copy(r->g.begin(), r->g.begin() + (std::min(r->hi, j1) - r->lo + 1), g + r->lo);
  }

  // Rows a..b with directions from `start` (g of row a-1) or from the path
  // start, then the path from (b, jEnd) back to row a; *enter: the column
  // it enters row a - 1 at. Returns g(b, jEnd) (kInf: no path, none traced).
  // j0 > 0 (crossings): columns from j0 only, `start` then holding g at j0.
  double leafPass(Index a, Index b, Index jEnd, const Row* start, Index* enter, Index j0 = 0,
                  int threads = 0) {
    const Ranges rg{&band_, j0, jEnd};
    PackedDirs& dirs = dirs_;
    dirs.reset(rg, a, b);
    double cost;
    if constexpr (P != StepPattern::Asymmetric) {
      StripWork& wk = strip_;
      wk.reset(j0, jEnd, Src::kFills, true, threads > 0 ? threads : threads_);
      load(start, wk.row(0), jEnd);
      auto dirRow = [&](Index i, Index lo, Index hi, const std::uint8_t* dir) {
        dirs.setRow(i, lo, hi, dir);
      };
      auto more = [](Index, const double*, Index, Index) { return true; };
      cost = stripForward<P, true>(src_, a, b, rg, wk, dirRow, more, o_.cancel, start != nullptr,
                                   b)[jEnd];
    } else {
      Work& wk = rows_;
      wk.reset(j0, jEnd);
      load(start, wk.ga(), jEnd);
      auto hook = [&](Index i, const double*, Index lo, Index hi, const std::uint8_t* dir) {
        dirs.setRow(i, lo, hi, dir);
        return true;
      };
      cost = forwardRows<P, true>(src_, a, b, rg, startWeight(P), wk, hook, o_.cancel,
                                  start != nullptr, b)[jEnd];
    }
    if (!(cost < kInf)) return kInf;
    Index i = b, j = jEnd;
    for (;;) {
      rev_.emplace_back(i, j);
      if (!start && i == a && j == rg.lo(a)) break;  // the path start
      const int k = dirs.get(i, j);
      if constexpr (P == StepPattern::Asymmetric) {
        i -= 1;
        j -= k == 0 ? 1 : k == 1 ? 0 : 2;
      } else if (k & 2) {  // strip kernel codes: bit 1 horizontal, else bit 0 vertical
        --j;
      } else {
        --i;
        if (!(k & 1)) --j;
      }
      if (i < a) break;
    }
    if (enter) *enter = j;
    return cost;
  }

  // The path from (b, jEnd) back to row a (from `start`, the g of row a-1,
  // or the path start); returns the column it enters row a - 1 at. With
  // `cost` (the top level): also g(b, jEnd), the pass then covering every row.
  Index trace(Index a, Index b, Index jEnd, const Row* start, double* cost = nullptr) {
    const Ranges rg{&band_, 0, jEnd};
    const Split sp = splitRows(b - a + 1, widestRow(rg, a, b), allowedCells(rg, a, b), leaf_, cp_);
    Index enter = -1;
    if (sp.blocks <= 1) {
      const double c = leafPass(a, b, jEnd, start, &enter);
      if (cost) *cost = c;
      return enter;
    }
    std::vector<Index> cuts;  // first row of each block but the first
    for (Index q = 1; q < sp.blocks; ++q) cuts.push_back(a + q * sp.rows);
    std::vector<Row> saved(cuts.size());
    const double c = costPass(a, cost ? b : cuts.back() - 1, rg, start, cuts, saved);
    if (cost) {
      *cost = c;
      if (!(c < kInf)) return -1;
    }
    Index j = jEnd;
    for (Index q = sp.blocks - 1; q >= 0; --q) {
      const Index ba = a + q * sp.rows, bb = q == sp.blocks - 1 ? b : ba + sp.rows - 1;
      j = trace(ba, bb, j, q == 0 ? start : &saved[static_cast<std::size_t>(q - 1)]);
      if (q > 0) saved.pop_back();  // used: free it before the next block
    }
    return j;
  }

  const Src& src_;
  const Band& band_;
  const DtwOptions& o_;
  int threads_;
  std::size_t leaf_, cp_;
  WarpingPath& rev_;
  // Buffers reused by every pass and block (fresh pages cost a fault each).
  StripWork strip_;
  Work rows_;
  PackedDirs dirs_;
};

template <class Src>
DtwPathResult pathImpl(const Src& src, Index n, Index m, const DtwOptions& o) {
  checkSize(n, m);
  const Band band(n, m, o.band_percent);
  DtwPathResult r;
  r.plan = planPath(n, m, o);
  r.path.reserve(static_cast<std::size_t>(n + m));
  const Ranges rg{&band, 0, m - 1};
  const int threads = stripThreads(o.threads, n, widestRow(rg, 0, n - 1));
  const double raw = withPattern(o.step, [&]<StepPattern P>(PatternTag<P>) {
    PathSolver<P, Src> solver(src, band, o, threads, r.path);
    return solver.solveAll(n - 1, m - 1, r.plan.method, r.plan.period);
  });
  if (!(raw < kInf)) {
    r.path.clear();
    return r;
  }
  std::reverse(r.path.begin(), r.path.end());
  r.cost = raw;
  r.normalized = raw / normaliser(o.step, n, m);
  return r;
}

}  // namespace md::match::detail
