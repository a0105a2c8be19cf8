// The Sakoe-Chiba-like band: which cells (i, j) the warping path may visit.
//
// Definition (docs/dtw.md): with L = max(N, M), u = i/(N-1), v = j/(M-1), the
// cell is allowed when |u - v| * (L - 1) <= w, i.e. its distance to the line
// (0,0)-(N-1,M-1) measured along the longer axis is at most w cells, where
//   w = max(band_percent / 100 * L, (S + 1) / 2, 1),  S = (L-1)/(min(N,M)-1).
// The floor (S+1)/2 keeps every row's range non-empty and connected to the
// next one, so a path always exists (for Asymmetric also needs M-1 <= 2(N-1)).
// Per row the allowed columns form one interval [lo(i), hi(i)], and lo, hi are
// non-decreasing in i (the kernels rely on it).
#pragma once

#include <Eigen/Core>

#include <vector>

namespace md::match {

class Band {
 public:
  // percent <= 0, or N == 1, or M == 1 gives the full matrix.
  Band(Eigen::Index n, Eigen::Index m, double percent);

  Eigen::Index rows() const { return n_; }
  Eigen::Index cols() const { return m_; }
  bool full() const { return full_; }
  Eigen::Index lo(Eigen::Index i) const { return full_ ? 0 : lo_[i]; }
  Eigen::Index hi(Eigen::Index i) const { return full_ ? m_ - 1 : hi_[i]; }
  bool contains(Eigen::Index i, Eigen::Index j) const { return j >= lo(i) && j <= hi(i); }
  // Number of allowed cells.
  double cells() const;
  // Effective half-width w in cells along the longer axis (infinite when full).
  double halfWidth() const { return w_; }

 private:
  Eigen::Index n_, m_;
  bool full_ = true;
  double w_;
  std::vector<Eigen::Index> lo_, hi_;
};

}  // namespace md::match
