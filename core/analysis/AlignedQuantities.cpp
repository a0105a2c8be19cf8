#include "analysis/AlignedQuantities.h"

#include "body/Mirror.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace md::analysis {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The marker columns a point is made of, mapped through `perm` and sorted, so
// a joint and its mirror image compare equal.
std::vector<std::pair<int, double>> mappedTerms(const body::BodyPoint& p,
                                                const std::vector<int>& perm) {
  auto t = p.terms;
  for (auto& [m, w] : t)
    if (m >= 0 && static_cast<size_t>(m) < perm.size()) m = perm[static_cast<size_t>(m)];
  std::sort(t.begin(), t.end());
  return t;
}

// The joint of `model` whose three points are the mirror images of joint k's
// ("left elbow" -> "right elbow"); k itself when none is (the neck).
int mirrorJoint(const body::BodyModel& model, const std::vector<int>& perm, int k) {
  const auto& J = model.joints[static_cast<size_t>(k)];
  const std::vector<int> none;
  const auto a = mappedTerms(J.a, perm), b = mappedTerms(J.b, perm), c = mappedTerms(J.c, perm);
  for (size_t o = 0; o < model.joints.size(); ++o) {
    const auto& K = model.joints[o];
    if (mappedTerms(K.a, none) == a && mappedTerms(K.b, none) == b && mappedTerms(K.c, none) == c)
      return static_cast<int>(o);
  }
  return k;
}

// Whether the waist-frame position of take marker m at stored frame f is
// measured (after cleaning) rather than bridged: the marker and every waist
// marker tracked.
struct Tracked {
  const Take& take;
  std::vector<int> waist;
  bool waistAt(int64_t f) const {
    for (int w : waist)
      if (!take.valid(f, w)) return false;
    return true;
  }
  bool marker(int64_t f, int m) const { return take.valid(f, m) && waistAt(f); }
  // Central differences use the neighbours too (within [first, last]).
  bool speed(int64_t f, int m, int64_t first, int64_t last) const {
    for (int64_t g = std::max(first, f - 1); g <= std::min(last, f + 1); ++g)
      if (!marker(g, m)) return false;
    return true;
  }
  bool joint(int64_t f, const body::Joint& j) const {
    if (!waistAt(f)) return false;
    for (const auto* p : {&j.a, &j.b, &j.c})
      for (const auto& [m, w] : p->terms)
        if (!take.valid(f, m)) return false;
    return true;
  }
};

}  // namespace

void requireFits(const PreparedTake& reference, const PreparedTake& target, const Alignment& a) {
  requireInside(reference, a.reference);
  requireInside(target, a.target);
  if (a.path.empty()) throw std::invalid_argument("alignment: the warping path is empty");
  const int64_t N = a.reference.length(), M = a.target.length();
  for (const auto& [i, j] : a.path)
    if (i < 0 || i >= N || j < 0 || j >= M)
      throw std::invalid_argument("alignment: path point (" + std::to_string(i) + ", " +
                                  std::to_string(j) + ") is outside the aligned ranges (" +
                                  std::to_string(N) + " x " + std::to_string(M) + " frames)");
}

AlignedQuantities alignedQuantities(const PreparedTake& reference, const PreparedTake& target,
                                    const Alignment& a, bool mirrored,
                                    const features::FeatureOptions& options) {
  requireFits(reference, target, a);
  const auto R = features::computeFeatures(reference.take, reference.model, a.reference.start,
                                           a.reference.end, options);
  const auto T =
      features::computeFeatures(target.take, target.model, a.target.start, a.target.end, options);

  AlignedQuantities q;
  q.reference_frames = R.frames;
  q.target_frames = T.frames;
  q.reference_rate_hz = reference.take.rate_hz;
  q.target_rate_hz = target.take.rate_hz;
  q.mirrored = mirrored;
  q.reference_scale = R.scale;
  q.target_scale = T.scale;

  // Column c of a mirrored take holds the reflected data of marker perm[c].
  const std::vector<int> perm =
      mirrored ? body::mirrorPermutation(target.model) : std::vector<int>{};
  for (int k = 0; k < R.markers; ++k) {
    const std::string& name = R.marker_names[static_cast<size_t>(k)];
    const int t = T.markerIndex(name);
    if (t < 0) continue;
    const int takeMarker = T.take_markers[static_cast<size_t>(t)];
    int original = takeMarker, shown = t;
    if (mirrored && static_cast<size_t>(takeMarker) < perm.size()) {
      original = perm[static_cast<size_t>(takeMarker)];
      if (const int s = target.model.featureIndex(original); s >= 0) shown = s;
    }
    q.markers.push_back({name, reference.model.display[static_cast<size_t>(k)],
                         target.model.display[static_cast<size_t>(shown)], k, t,
                         R.take_markers[static_cast<size_t>(k)], original});
  }
  for (int k = 0; k < R.joints; ++k) {
    const std::string& name = R.joint_names[static_cast<size_t>(k)];
    const int t = T.jointIndex(name);
    if (t < 0) continue;
    const int shown = mirrored ? mirrorJoint(target.model, perm, t) : t;
    q.joints.push_back({name, name, T.joint_names[static_cast<size_t>(shown)], k, t});
  }

  const size_t P = a.path.size();
  const auto K = static_cast<Eigen::Index>(q.markers.size());
  const auto J = static_cast<Eigen::Index>(q.joints.size());
  q.offset.resize(static_cast<Eigen::Index>(P), 3 * K);
  q.distance.resize(static_cast<Eigen::Index>(P), K);
  q.reference_speed.resize(static_cast<Eigen::Index>(P), K);
  q.target_speed.resize(static_cast<Eigen::Index>(P), K);
  q.reference_angle.resize(static_cast<Eigen::Index>(P), J);
  q.target_angle.resize(static_cast<Eigen::Index>(P), J);

  const Tracked rt{reference.take, reference.model.waist.markers()};
  const Tracked tt{target.take, target.model.waist.markers()};
  const double N = static_cast<double>(R.frames);
  for (size_t p = 0; p < P; ++p) {
    const auto [i, j] = a.path[p];
    const int64_t fr = a.reference.start + i, ft = a.target.start + j;
    q.reference_frame.push_back(fr);
    q.target_frame.push_back(ft);
    q.percent.push_back(N > 1 ? 100.0 * static_cast<double>(i) / (N - 1) : 0.0);
    const auto row = static_cast<Eigen::Index>(p);
    for (Eigen::Index k = 0; k < K; ++k) {
      const auto& c = q.markers[static_cast<size_t>(k)];
      const int rm = R.take_markers[static_cast<size_t>(c.reference_index)];
      const int tm = T.take_markers[static_cast<size_t>(c.target_index)];
      const bool posOk = rt.marker(fr, rm) && tt.marker(ft, tm);
      const Eigen::Vector3d d = T.pos.row(j).segment<3>(3 * c.target_index) -
                                R.pos.row(i).segment<3>(3 * c.reference_index);
      q.offset.row(row).segment<3>(3 * k) = posOk ? d : Eigen::Vector3d::Constant(kNaN);
      q.distance(row, k) = posOk ? d.norm() : kNaN;
      const bool speedOk = rt.speed(fr, rm, a.reference.start, a.reference.end) &&
                           tt.speed(ft, tm, a.target.start, a.target.end);
      q.reference_speed(row, k) = speedOk ? R.speed(i, c.reference_index) : kNaN;
      q.target_speed(row, k) = speedOk ? T.speed(j, c.target_index) : kNaN;
    }
    for (Eigen::Index k = 0; k < J; ++k) {
      const auto& c = q.joints[static_cast<size_t>(k)];
      const bool ok =
          rt.joint(fr, reference.model.joints[static_cast<size_t>(c.reference_index)]) &&
          tt.joint(ft, target.model.joints[static_cast<size_t>(c.target_index)]);
      q.reference_angle(row, k) = ok ? R.angle(i, c.reference_index) : kNaN;
      q.target_angle(row, k) = ok ? T.angle(j, c.target_index) : kNaN;
    }
  }
  q.speed = q.target_speed - q.reference_speed;
  q.angle = q.target_angle - q.reference_angle;
  return q;
}

Eigen::MatrixXd meanPerReferenceFrame(const match::WarpingPath& path, int64_t N,
                                      const Eigen::MatrixXd& perPoint) {
  if (static_cast<size_t>(perPoint.rows()) != path.size())
    throw std::invalid_argument("meanPerReferenceFrame: " + std::to_string(perPoint.rows()) +
                                " rows for " + std::to_string(path.size()) + " path points");
  Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(N, perPoint.cols());
  Eigen::MatrixXi count = Eigen::MatrixXi::Zero(N, perPoint.cols());
  for (size_t p = 0; p < path.size(); ++p) {
    const auto i = static_cast<Eigen::Index>(path[p].first);
    if (i < 0 || i >= N) throw std::invalid_argument("meanPerReferenceFrame: path outside 0..N-1");
    for (Eigen::Index c = 0; c < perPoint.cols(); ++c)
      if (const double v = perPoint(static_cast<Eigen::Index>(p), c); std::isfinite(v)) {
        sum(i, c) += v;
        ++count(i, c);
      }
  }
  for (Eigen::Index i = 0; i < N; ++i)
    for (Eigen::Index c = 0; c < perPoint.cols(); ++c)
      sum(i, c) = count(i, c) ? sum(i, c) / count(i, c) : kNaN;
  return sum;
}

}  // namespace md::analysis
