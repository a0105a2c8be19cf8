#include "analysis/Identification.h"

#include "analysis/AutoCriterion.h"

#include "analysis/detail/LocalCosts.h"
#include "analysis/detail/Parallel.h"
#include "features/Attention.h"
#include "features/LocalCost.h"
#include "features/SegmentCost.h"
#include "features/SegmentFeatures.h"
#include "match/Cancelled.h"
#include "match/Dtw.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>

namespace md::analysis {

bool SegmentFilter::accepts(const std::string& label) const {
  return std::find(skip_labels.begin(), skip_labels.end(), label) == skip_labels.end();
}

namespace {

using features::Criterion;
using features::SegmentFeatures;

struct Item {
  SegmentId id;
  std::string identity;  // canonical file + frames: the same clip, mirrored or not
  SegmentFeatures f;
};

// The segments of both sides, each computed once: in the pool experiment the
// same clip is a reference and a target, and shares its features.
struct Pool {
  std::vector<Item> items;
  std::vector<size_t> refs, targets;
  // Mirror::Either: the reflected twin of each target (same order as targets).
  std::vector<size_t> twins;
  std::vector<PreparedTake> mirrored;  // owns mirrored target takes
  // The take (index into the references or targets given) of each refs / targets entry.
  std::vector<size_t> ref_take, target_take;
  std::vector<std::string> ref_files, target_files;  // canonical names of the takes

  bool sameClip(size_t r, size_t t) const {
    return items[refs[r]].identity == items[targets[t]].identity;
  }
};

std::string canonicalName(const std::filesystem::path& p) {
  std::error_code ec;
  auto c = std::filesystem::weakly_canonical(p, ec);
  return ec ? p.string() : c.string();
}

Pool buildPool(const std::vector<PreparedTake>& references,
               const std::vector<PreparedTake>& targets, const MatchSettings& settings,
               const SegmentFilter& filter, const RunControl& control) {
  Pool pool;
  struct Job {
    const PreparedTake* take;
    const Segment* seg;
    bool mirrored;
  };
  std::vector<Job> jobs;
  std::map<std::string, size_t> byKey;
  // side gets each segment's item, sideTake the index of its take in its list.
  auto add = [&](const PreparedTake& t, size_t take, bool mirrored, std::vector<size_t>& side,
                 std::vector<size_t>& sideTake) {
    if (t.segments.empty())
      throw std::runtime_error(t.file.string() + ": no segments (give its segment file)");
    for (const auto& s : t.segments) {
      if (!filter.accepts(s.label)) continue;
      std::string identity =
          canonicalName(t.file) + "#" + std::to_string(s.start) + ".." + std::to_string(s.end);
      auto [it, fresh] = byKey.emplace(identity + (mirrored ? "#mirrored" : ""), pool.items.size());
      if (fresh) {
        pool.items.push_back({{t.file.string(), s.label, s.start, s.end}, identity, {}});
        jobs.push_back({&t, &s, mirrored});
      }
      side.push_back(it->second);
      sideTake.push_back(take);
    }
  };
  for (const auto& t : references) pool.ref_files.push_back(canonicalName(t.file));
  for (const auto& t : targets) pool.target_files.push_back(canonicalName(t.file));
  for (size_t k = 0; k < references.size(); ++k)
    add(references[k], k, false, pool.refs, pool.ref_take);
  using Mirror = MatchSettings::Mirror;
  if (settings.mirror != Mirror::On)
    for (size_t k = 0; k < targets.size(); ++k)
      add(targets[k], k, false, pool.targets, pool.target_take);
  if (settings.mirror != Mirror::Off) {
    pool.mirrored.reserve(targets.size());  // keeps the pointers in jobs valid
    for (const auto& t : targets) pool.mirrored.push_back(mirroredCopy(t));
    std::vector<size_t> twinTake;  // equals target_take: twins follow the targets' order
    for (size_t k = 0; k < pool.mirrored.size(); ++k)
      add(pool.mirrored[k], k, true, settings.mirror == Mirror::On ? pool.targets : pool.twins,
          settings.mirror == Mirror::On ? pool.target_take : twinTake);
  }
  detail::parallelFor(jobs.size(), control.threads, [&](size_t i) {
    const auto& j = jobs[i];
    pool.items[i].f = features::computeFeatures(j.take->take, j.take->model, j.seg->start,
                                                j.seg->end, settings.features);
  });
  return pool;
}

bool isCancelled(const RunControl& c) { return c.cancel && c.cancel->load(); }

// The normalised DTW cost of R against T under `terms`, costs computed a row
// at a time inside the recursion.
double dtwNormalized(const SegmentFeatures& R, const SegmentFeatures& T,
                     const std::vector<features::CostTerm>& terms, const std::string& target,
                     const match::DtwOptions& opts) {
  const features::LocalCostRows rows(R, T, terms, target);
  return match::dtwCost(detail::costView(rows), opts).normalized;
}

// The nested top-n costs of one pair: each ranked marker's x_k(i, j) once per
// row, then for every n its cost matrix (sum, or population variance over the
// first n) by the row kernel's arithmetic (sums in marker order, two passes),
// so a sweep row equals identify() with that n bit for bit on the project's
// build. Segments are short: n matrices of N x M fit, and the DTWs then read
// them directly.
class NestedCosts {
 public:
  // Whether `markers` cost matrices of R x T fit the memory allowed.
  static bool fits(const SegmentFeatures& R, const SegmentFeatures& T, int markers) {
    return static_cast<double>(markers) * R.frames * T.frames <= kMaxValues;
  }
  NestedCosts(const SegmentFeatures& R, const SegmentFeatures& T, Criterion c,
              const std::vector<int>& ranked, const std::string& target)
      : n_(R.frames),
        m_(T.frames),
        k_(static_cast<int>(ranked.size())),
        cells_(static_cast<size_t>(n_) * static_cast<size_t>(m_)),
        costs_(new double[cells_ * static_cast<size_t>(k_)]) {
    std::vector<features::LocalCostRows> one;
    for (int k = 0; k < k_; ++k)
      one.emplace_back(R, T,
                       std::vector<features::CostTerm>{
                           {features::baseQuantity(c), {ranked[static_cast<size_t>(k)]}, 1.0}},
                       target);
    const size_t M = static_cast<size_t>(m_);
    std::vector<double> x(static_cast<size_t>(k_) * M), sum(M), mean(M), dev(M);
    for (Eigen::Index i = 0; i < n_; ++i) {
      for (int k = 0; k < k_; ++k) one[static_cast<size_t>(k)].fill(i, 0, m_ - 1, &x[k * M]);
      std::fill(sum.begin(), sum.end(), 0.0);
      for (int n = 1; n <= k_; ++n) {
        const double* xn = &x[static_cast<size_t>(n - 1) * M];
        for (size_t j = 0; j < M; ++j) sum[j] += xn[j];
        double* out = row(n, i);
        if (!features::isVariance(c)) {
          std::copy(sum.begin(), sum.end(), out);
          continue;
        }
        const double inv = 1.0 / n;
        for (size_t j = 0; j < M; ++j) {
          mean[j] = sum[j] * inv;
          dev[j] = 0.0;
        }
        for (int k = 0; k < n; ++k) {
          const double* xk = &x[static_cast<size_t>(k) * M];
          for (size_t j = 0; j < M; ++j) {
            const double d = xk[j] - mean[j];
            dev[j] += d * d;
          }
        }
        for (size_t j = 0; j < M; ++j) out[j] = dev[j] * inv;
      }
    }
  }
  // The cost matrix of the first n markers, for the DTW.
  match::CostView view(int n) const { return match::CostView::raw(row(n, 0), n_, m_, m_); }

 private:
  static constexpr double kMaxValues = 16e6;  // 128 MB of doubles per pair
  double* row(int n, Eigen::Index i) const {
    return costs_.get() + static_cast<size_t>(n - 1) * cells_ +
           static_cast<size_t>(i) * static_cast<size_t>(m_);
  }
  Eigen::Index n_, m_;
  int k_;
  size_t cells_;
  std::unique_ptr<double[]> costs_;  // not value-initialised: every cell is written
};

std::vector<std::string> attentionNames(const SegmentFeatures& R, Criterion c,
                                        const std::vector<int>& idx) {
  std::vector<std::string> names;
  const auto& all = features::usesJoints(c) ? R.joint_names : R.marker_names;
  for (int i : idx) names.push_back(all.at(static_cast<size_t>(i)));
  return names;
}

// Mirror::Either: each cell keeps the cheaper of as recorded and reflected, or
// (MirrorChoice::PerTakePair) the version its take pair chose.
CostTable chooseVersions(const Pool& pool, const MatchSettings& settings, CostTable recorded,
                         const CostTable& reflected, std::vector<TakePairMirror>* decisions) {
  if (pool.twins.empty()) return recorded;
  if (settings.mirror_choice == MatchSettings::MirrorChoice::PerTakePair)
    return choosePerTakePair(
        recorded, reflected, pool.ref_take, pool.target_take,
        [&](size_t a, size_t b) { return pool.ref_files[a] == pool.target_files[b]; }, decisions);
  for (size_t r = 0; r < recorded.size(); ++r)
    for (size_t t = 0; t < recorded[r].size(); ++t)
      if (!(recorded[r][t] <= reflected[r][t])) recorded[r][t] = reflected[r][t];
  return recorded;
}

// costs[r][t] (NaN where t is r itself) -> queries for scoring.
std::vector<Query> toQueries(const Pool& pool, const CostTable& costs) {
  std::vector<Query> qs;
  for (size_t r = 0; r < pool.refs.size(); ++r) {
    Query q{pool.items[pool.refs[r]].id.label, {}};
    for (size_t t = 0; t < pool.targets.size(); ++t)
      if (!pool.sameClip(r, t))
        q.candidates.push_back({pool.items[pool.targets[t]].id.label, costs[r][t]});
    qs.push_back(std::move(q));
  }
  return qs;
}

class ProgressCounter {
 public:
  ProgressCounter(const RunControl& c, size_t total) : c_(c), total_(total) {}
  void step() {
    std::lock_guard lock(m_);
    ++done_;
    if (c_.progress) c_.progress(done_, total_);
  }

 private:
  const RunControl& c_;
  size_t total_, done_ = 0;
  std::mutex m_;
};

}  // namespace

IdentifyResult identify(const std::vector<PreparedTake>& references,
                        const std::vector<PreparedTake>& targets, const MatchSettings& settings,
                        const SegmentFilter& filter, const RunControl& control) {
  if (settings.criterion.criterion == Criterion::Auto) {
    const AutoChoice choice = chooseAuto(references, settings, filter, control);
    IdentifyResult result =
        identify(references, targets, applyAuto(settings, choice), filter, control);
    result.choice = choice.reason;
    return result;
  }
  IdentifyResult result;
  result.criterion = settings.criterion.criterion;
  result.markers = settings.criterion.markers;
  Pool pool = buildPool(references, targets, settings, filter, control);

  std::unique_ptr<features::CriterionScales> scales;
  if (settings.criterion.criterion == Criterion::Combined) {
    std::vector<SegmentFeatures> refs;
    for (size_t r : pool.refs) refs.push_back(pool.items[r].f);
    scales = std::make_unique<features::CriterionScales>(
        features::estimateScales(refs, settings.criterion));
  }
  match::DtwOptions dtw = settings.dtw;
  dtw.cancel = control.cancel;
  dtw.threads = 1;  // the pairs run in parallel

  const size_t R = pool.refs.size(), T = pool.targets.size();
  CostTable costs(R, std::vector<double>(T, std::nan(""))), reflected = costs;
  std::vector<std::vector<std::string>> attention(R);
  ProgressCounter progress(control, R);
  std::atomic<bool> cancelled{false};
  detail::parallelFor(R, control.threads, [&](size_t r) {
    const auto& ref = pool.items[pool.refs[r]].f;
    const Criterion c = settings.criterion.criterion;
    if (c != Criterion::Combined)
      attention[r] = attentionNames(ref, c, features::selectAttention(ref, c, settings.criterion));
    try {
      const std::vector<features::CostTerm> terms =
          features::criterionTerms(ref, settings.criterion, scales.get());
      for (size_t t = 0; t < T; ++t) {
        if (pool.sameClip(r, t)) continue;
        if (isCancelled(control)) throw match::Cancelled();
        auto cost = [&](size_t item) {
          return dtwNormalized(ref, pool.items[item].f, terms, pool.items[item].id.file, dtw);
        };
        costs[r][t] = cost(pool.targets[t]);
        if (!pool.twins.empty()) reflected[r][t] = cost(pool.twins[t]);
      }
    } catch (const match::Cancelled&) {
      cancelled = true;
      return;
    }
    progress.step();
  });
  result.cancelled = cancelled;

  std::vector<TakePairMirror> decisions;
  costs = chooseVersions(pool, settings, std::move(costs), reflected, &decisions);
  for (const auto& d : decisions)
    result.mirror_decisions.push_back({references[d.reference_take].file.string(),
                                       targets[d.target_take].file.string(), d.reflected});
  result.score = score(toQueries(pool, costs));
  for (size_t r = 0; r < R; ++r) {
    ReferenceRanking rr{pool.items[pool.refs[r]].id, attention[r], {}};
    for (size_t t = 0; t < T; ++t)
      if (!pool.sameClip(r, t)) rr.targets.push_back({pool.items[pool.targets[t]].id, costs[r][t]});
    std::stable_sort(rr.targets.begin(), rr.targets.end(),
                     [](const auto& a, const auto& b) { return a.cost < b.cost; });
    result.ranking.push_back(std::move(rr));
  }
  return result;
}

SweepResult sweep(const std::vector<PreparedTake>& references,
                  const std::vector<PreparedTake>& targets, const MatchSettings& settings,
                  const std::vector<Criterion>& criteria, int max_markers,
                  const SegmentFilter& filter, const RunControl& control,
                  const std::vector<int>& only_markers) {
  if (max_markers < 1) throw std::invalid_argument("--max-markers must be at least 1");
  if (std::find(criteria.begin(), criteria.end(), Criterion::Auto) != criteria.end())
    throw std::invalid_argument("a sweep tries fixed criteria; 'auto' is not one");
  SweepResult out;
  Pool pool = buildPool(references, targets, settings, filter, control);
  const size_t R = pool.refs.size(), T = pool.targets.size();

  // One row per (criterion, n); costs[row][r][t].
  std::vector<SweepRow> rows;
  for (Criterion c : criteria)
    for (int n = features::isVariance(c) ? 2 : 1; n <= max_markers; ++n)
      if (only_markers.empty() ||
          std::find(only_markers.begin(), only_markers.end(), n) != only_markers.end())
        rows.push_back({c, n, {}});
  auto rowOf = [&](Criterion c, int n) {
    for (size_t i = 0; i < rows.size(); ++i)
      if (rows[i].criterion == c && rows[i].markers == n) return static_cast<int>(i);
    return -1;
  };
  // costs[row][r][t] as recorded; reflected: the same for the twins (Mirror::Either).
  std::vector<CostTable> costs(rows.size(), CostTable(R, std::vector<double>(T, std::nan(""))));
  std::vector<CostTable> reflected = pool.twins.empty() ? std::vector<CostTable>{} : costs;

  // Combined needs its scales per n, from the reference segments alone.
  std::vector<std::unique_ptr<features::CriterionScales>> scales(max_markers + 1);
  if (std::find(criteria.begin(), criteria.end(), Criterion::Combined) != criteria.end()) {
    std::vector<SegmentFeatures> refs;
    for (size_t r : pool.refs) refs.push_back(pool.items[r].f);
    for (int n = 1; n <= max_markers; ++n) {
      auto o = settings.criterion;
      o.criterion = Criterion::Combined;
      o.markers = n;
      o.attention.clear();
      scales[n] = std::make_unique<features::CriterionScales>(features::estimateScales(refs, o));
    }
  }

  match::DtwOptions dtw = settings.dtw;
  dtw.cancel = control.cancel;
  dtw.threads = 1;  // the jobs run in parallel
  ProgressCounter progress(control, R * criteria.size());
  std::atomic<bool> cancelled{false};
  detail::parallelFor(R * criteria.size(), control.threads, [&](size_t job) {
    const size_t r = job / criteria.size();
    const Criterion c = criteria[job % criteria.size()];
    const auto& ref = pool.items[pool.refs[r]].f;
    try {
      std::vector<int> rank;
      if (c != Criterion::Combined) rank = features::ranking(ref, c);
      for (size_t t = 0; t < T; ++t) {
        if (pool.sameClip(r, t)) continue;
        if (isCancelled(control)) throw match::Cancelled();
        // As recorded, then (Mirror::Either) the reflected twin.
        std::vector<size_t> versions = {pool.targets[t]};
        if (!pool.twins.empty()) versions.push_back(pool.twins[t]);
        for (size_t v = 0; v < versions.size(); ++v) {
          const auto& item = pool.items[versions[v]];
          auto keep = [&](int row, double cost) { (v ? reflected : costs)[row][r][t] = cost; };
          if (c == Criterion::Combined) {
            for (int n = 1; n <= max_markers; ++n) {
              if (rowOf(c, n) < 0) continue;
              auto o = settings.criterion;
              o.criterion = c;
              o.markers = n;
              o.attention.clear();
              keep(rowOf(c, n),
                   dtwNormalized(ref, item.f, features::criterionTerms(ref, o, scales[n].get()),
                                 item.id.file, dtw));
            }
            continue;
          }
          // Nested top-n lists: each marker's costs once, read after each n.
          const int limit = std::min<int>(max_markers, static_cast<int>(rank.size()));
          const std::vector<int> top(rank.begin(), rank.begin() + limit);
          if (!NestedCosts::fits(ref, item.f, limit)) {
            for (int n = 1; n <= limit; ++n)
              if (int row = rowOf(c, n); row >= 0)
                keep(row, dtwNormalized(ref, item.f, {{c, features::topN(rank, n), 1.0}},
                                        item.id.file, dtw));
            continue;
          }
          const NestedCosts nested(ref, item.f, c, top, item.id.file);
          for (int n = 1; n <= limit; ++n)
            if (int row = rowOf(c, n); row >= 0)
              keep(row, match::dtwCost(nested.view(n), dtw).normalized);
        }
      }
    } catch (const match::Cancelled&) {
      cancelled = true;
      return;
    }
    progress.step();
  });
  out.cancelled = cancelled;
  // A criterion has as many attention candidates as the marker set has markers
  // (or joints): rows asking for more are left out rather than scored on gaps.
  auto available = [&](Criterion c) {
    if (c == Criterion::Combined) return max_markers;
    size_t fewest = SIZE_MAX;
    for (size_t r : pool.refs)
      fewest =
          std::min(fewest, static_cast<size_t>(features::usesJoints(c) ? pool.items[r].f.joints
                                                                       : pool.items[r].f.markers));
    return static_cast<int>(std::min<size_t>(fewest, static_cast<size_t>(max_markers)));
  };
  for (size_t i = 0; i < rows.size(); ++i) {
    if (rows[i].markers > available(rows[i].criterion)) continue;
    if (!pool.twins.empty()) {
      SweepRow asRecorded = rows[i];
      asRecorded.score = score(toQueries(pool, costs[i]));
      out.recorded_rows.push_back(std::move(asRecorded));
    }
    const CostTable chosen =
        pool.twins.empty()
            ? std::move(costs[i])
            : chooseVersions(pool, settings, std::move(costs[i]), reflected[i], nullptr);
    rows[i].score = score(toQueries(pool, chosen));
    out.rows.push_back(rows[i]);
  }
  return out;
}

}  // namespace md::analysis
