#include "match/Ranking.h"

#include "match/Cancelled.h"
#include "match/Dtw.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>

namespace md::match {

namespace {

bool before(const RankedTarget& a, const RankedTarget& b) {
  return a.cost < b.cost || (a.cost == b.cost && a.target < b.target);
}

}  // namespace

RankingResult rankTargets(const std::vector<CostView>& targets, const RankingOptions& o) {
  const std::size_t total = targets.size();
  RankingResult res;
  std::vector<RankedTarget> done;
  done.reserve(total);
  std::vector<RankedTarget> best;  // the k best so far, a max-heap by `before`
  std::atomic<double> threshold{detail::kInf};
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> abandoned{0};
  std::atomic<bool> cancelled{false};
  std::mutex mu;
  std::exception_ptr error;

  auto work = [&] {
    for (;;) {
      const std::size_t t = next.fetch_add(1);
      if (t >= total || cancelled.load()) return;
      DtwResult r;
      try {
        if (o.top_k > 0)
          r = dtwCostBounded(targets[t], threshold.load(), o.dtw);
        else
          r = dtwCost(targets[t], o.dtw);
      } catch (const Cancelled&) {
        cancelled = true;
        return;
      } catch (...) {
        std::lock_guard lk(mu);
        if (!error) error = std::current_exception();
        cancelled = true;
        return;
      }
      std::lock_guard lk(mu);
      if (r.abandoned) {
        ++abandoned;
      } else {
        const RankedTarget e{t, r.normalized};
        done.push_back(e);
        if (o.top_k > 0) {
          best.push_back(e);
          std::push_heap(best.begin(), best.end(), before);
          if (best.size() > o.top_k) {
            std::pop_heap(best.begin(), best.end(), before);
            best.pop_back();
          }
          // Why it is exact: a target is abandoned only if its cost is
          // strictly above a k-th best that only ever decreases.
          if (best.size() == o.top_k) threshold = best.front().cost;
        }
      }
      if (o.progress) o.progress(done.size() + abandoned.load(), total);
    }
  };

  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  const unsigned nt = static_cast<unsigned>(
      std::min<std::size_t>(o.threads ? o.threads : hw, std::max<std::size_t>(total, 1)));
  if (nt <= 1) {
    work();
  } else {
    std::vector<std::jthread> pool;
    for (unsigned k = 0; k < nt; ++k) pool.emplace_back(work);
  }
  if (error) std::rethrow_exception(error);
  const bool complete = done.size() + abandoned.load() == total;
  std::sort(done.begin(), done.end(), before);
  if (o.top_k > 0 && done.size() > o.top_k) done.resize(o.top_k);
  res.ranked = std::move(done);
  res.abandoned = abandoned.load();
  res.cancelled = !complete;
  return res;
}

}  // namespace md::match
