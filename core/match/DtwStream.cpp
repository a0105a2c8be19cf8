#include "match/DtwStream.h"

#include <algorithm>
#include <stdexcept>

namespace md::match {

namespace {

// The one row just pushed.
struct OneRow {
  const double* p;
  const double* row(Index, Index, Index, double*) const { return p; }
};

// Rows held in the pending buffer, row i at slot i - from.
struct PendingRows {
  const double* base;
  Index from, m;
  const double* row(Index i, Index, Index, double*) const { return base + (i - from) * m; }
};

}  // namespace

DtwStream::DtwStream(Index n, Index m, const DtwOptions& opts)
    : n_(n), m_(m), opts_(opts), band_(n, m, opts.band_percent) {
  detail::checkSize(n, m);
  if (opts_.step == StepPattern::Asymmetric) {
    rows_.reset(0, m - 1);
  } else {
    strip_.reset(0, m - 1, false, false);
    pending_.resize(static_cast<std::size_t>(detail::StripWork::KMax * m));
  }
}

void DtwStream::push(const double* row) {
  if (next_ >= n_) throw std::logic_error("DtwStream: more rows than N");
  const detail::Ranges rg{&band_, 0, m_ - 1};
  if (opts_.step == StepPattern::Asymmetric) {
    auto keep = [](Index, const double*, Index, Index, const std::uint8_t*) { return true; };
    const OneRow src{row};
    const double* g = detail::forwardRows<StepPattern::Asymmetric, false>(
        src, next_, next_, rg, 1.0, rows_, keep, opts_.cancel, next_ > 0, n_ - 1);
    ++next_;
    if (next_ == n_) raw_ = g[m_ - 1];
    return;
  }
  const Index slot = next_ - pendingFrom_;
  const Index lo = band_.lo(next_), hi = band_.hi(next_);
  std::copy(row + lo, row + hi + 1, pending_.data() + slot * m_ + lo);
  ++next_;
  if (next_ - pendingFrom_ == detail::StripWork::KMax || next_ == n_) flush();
}

void DtwStream::flush() {
  const detail::Ranges rg{&band_, 0, m_ - 1};
  const PendingRows src{pending_.data(), pendingFrom_, m_};
  auto none = [](Index, Index, Index, const std::uint8_t*) {};
  auto more = [](Index, const double*, Index, Index) { return true; };
  const double* g = detail::withPattern(opts_.step, [&]<StepPattern P>(detail::PatternTag<P>) {
    if constexpr (P == StepPattern::Asymmetric) {
      return static_cast<const double*>(nullptr);  // not buffered
    } else {
      return detail::stripForward<P, false>(src, pendingFrom_, next_ - 1, rg, strip_, none, more,
                                            opts_.cancel, pendingFrom_ > 0, n_ - 1);
    }
  });
  pendingFrom_ = next_;
  if (next_ == n_) raw_ = g[m_ - 1];
}

DtwResult DtwStream::result() const {
  if (next_ != n_) throw std::logic_error("DtwStream: not all rows pushed");
  DtwResult r;
  r.cost = raw_;
  r.normalized = raw_ / normaliser(opts_.step, n_, m_);
  return r;
}

}  // namespace md::match
