#include "body/SkeletonModel.h"

#include "body/Label.h"
#include "body/LabelMatch.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace md::body {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double median(std::vector<double> v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  if (v.empty()) return kNaN;
  auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

class Hierarchy {
 public:
  explicit Hierarchy(const Take& t)
      : t_(t), M_(t.markerCount()), children_(static_cast<size_t>(M_)) {
    for (int j = 0; j < M_; ++j) {
      const int p = t.joint_parent[static_cast<size_t>(j)];
      if (p >= 0 && p < M_) children_[static_cast<size_t>(p)].push_back(j);
    }
    // A sample of frames is plenty for medians.
    const int64_t F = t.frameCount();
    const int64_t stride = std::max<int64_t>(1, F / 400);
    for (int64_t f = 0; f < F; f += stride) frames_.push_back(f);
  }

  const std::vector<int>& children(int j) const { return children_[static_cast<size_t>(j)]; }
  int parent(int j) const { return t_.joint_parent[static_cast<size_t>(j)]; }

  // The body root: the first root, or its child when the root has only one
  // (a placement node such as joint_Root, "Reference", an armature).
  int bodyRoot(std::vector<int>& placement) const {
    int r = -1;
    for (int j = 0; j < M_ && r < 0; ++j)
      if (parent(j) < 0) r = j;
    if (r < 0) return -1;
    if (children(r).size() == 1) {
      placement.push_back(r);
      r = children(r).front();
    }
    return r;
  }

  void subtree(int j, std::vector<int>& out) const {
    out.push_back(j);
    for (int c : children(j)) subtree(c, out);
  }

  // Median over frames of (z_j - z_ref), and of |p_j - p_ref|.
  double medianDz(int j, int ref) const {
    std::vector<double> v;
    for (int64_t f : frames_)
      if (t_.valid(f, j) && t_.valid(f, ref))
        v.push_back(t_.positions(f, 3 * j + 2) - t_.positions(f, 3 * ref + 2));
    return median(v);
  }
  double medianDistance(int j, int ref) const {
    std::vector<double> v;
    for (int64_t f : frames_)
      if (t_.valid(f, j) && t_.valid(f, ref))
        v.push_back(
            (t_.positions.row(f).segment<3>(3 * j) - t_.positions.row(f).segment<3>(3 * ref))
                .norm());
    return median(v);
  }
  // Lowest (most negative) and highest medianDz over a subtree.
  std::pair<double, double> reach(int j, int ref) const {
    std::vector<int> sub;
    subtree(j, sub);
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (int k : sub) {
      const double d = medianDz(k, ref);
      if (!std::isfinite(d)) continue;
      lo = std::min(lo, d);
      hi = std::max(hi, d);
    }
    return {lo, hi};
  }

 private:
  const Take& t_;
  int M_;
  std::vector<std::vector<int>> children_;
  std::vector<int64_t> frames_;
};

// The first joint from `start` down its chain farther than `tol` from `ref`,
// following the child that reaches lowest (`down`) or highest.
int firstAway(const Hierarchy& h, int start, int ref, double tol, bool down) {
  int j = start;
  for (int guard = 0; guard < 64; ++guard) {
    if (h.medianDistance(j, ref) > tol) return j;
    const auto& ch = h.children(j);
    if (ch.empty()) return -1;
    int best = ch.front();
    double bv = down ? h.reach(best, ref).first : h.reach(best, ref).second;
    for (int c : ch) {
      const double v = down ? h.reach(c, ref).first : h.reach(c, ref).second;
      if (down ? v < bv : v > bv) best = c, bv = v;
    }
    j = best;
  }
  return -1;
}

Side chainSide(const Hierarchy& h, const Take& t, int start) {
  std::vector<int> sub;
  h.subtree(start, sub);
  int l = 0, r = 0;
  for (int k : sub) {
    const Side s = labelSide(t.names[static_cast<size_t>(k)]);
    l += s == Side::Left;
    r += s == Side::Right;
  }
  return l > r ? Side::Left : r > l ? Side::Right : Side::None;
}

BodyPoint point(int j, const Take& t) {
  return BodyPoint{{{j, 1.0}}, t.names[static_cast<size_t>(j)]};
}

}  // namespace

std::vector<std::pair<int, int>> skeletonBones(const Take& take) {
  std::vector<std::pair<int, int>> out;
  if (take.joint_parent.size() != static_cast<size_t>(take.markerCount())) return out;
  Hierarchy h(take);
  std::vector<int> placement;
  h.bodyRoot(placement);
  for (int j = 0; j < take.markerCount(); ++j) {
    const int p = h.parent(j);
    if (p < 0 || std::find(placement.begin(), placement.end(), p) != placement.end()) continue;
    out.emplace_back(p, j);
  }
  return out;
}

void drawHierarchy(BodyModel& model, const Take& take) {
  auto bones = skeletonBones(take);
  if (bones.empty()) return;
  model.links = std::move(bones);
  std::vector<int> unpaired;
  for (int k = 0; k < take.markerCount(); ++k)
    if (std::none_of(model.lr_pairs.begin(), model.lr_pairs.end(),
                     [&](const auto& p) { return p.first == k || p.second == k; }))
      unpaired.push_back(k);
  for (const auto& p : pairsByLabel(take, unpaired)) model.lr_pairs.push_back(p);
}

std::optional<BodyModel> skeletonModel(const Take& take, std::string* why) {
  auto fail = [&](const std::string& w) -> std::optional<BodyModel> {
    if (why) *why = w;
    return std::nullopt;
  };
  const int M = take.markerCount();
  if (M == 0 || take.joint_parent.size() != static_cast<size_t>(M))
    return fail("the take has no joint hierarchy");
  Hierarchy h(take);
  std::vector<int> placement;
  int pelvis = h.bodyRoot(placement);
  if (pelvis < 0) return fail("the hierarchy has no root");

  std::vector<int> legs;
  double lowest = 0;
  for (int depth = 0; depth < 4 && legs.size() != 2; ++depth) {
    std::vector<std::pair<double, int>> byReach;
    for (int c : h.children(pelvis)) byReach.emplace_back(h.reach(c, pelvis).first, c);
    std::sort(byReach.begin(), byReach.end());
    if (byReach.empty() || !(byReach.front().first < 0))
      return fail("no joint chain reaches below the root '" +
                  take.names[static_cast<size_t>(pelvis)] + "'");
    lowest = byReach.front().first;
    legs.clear();
    for (const auto& [r, c] : byReach)
      if (r < 0.6 * lowest && legs.size() < 2) legs.push_back(c);
    if (legs.size() == 1) pelvis = legs.front();  // the legs hang below a joint of their own
  }
  if (legs.size() != 2) return fail("no two legs found below the root");
  const double tol = 0.05 * std::abs(lowest);
  int hip[2] = {firstAway(h, legs[0], pelvis, tol, true), firstAway(h, legs[1], pelvis, tol, true)};
  if (hip[0] < 0 || hip[1] < 0) return fail("the legs have no joint away from the pelvis");

  BodyModel m;
  m.set_name = "bvh hierarchy";
  m.take_markers = M;
  m.standard_size_mm = 850;
  // Left/right: the names, else the rest pose (left at +x).
  const Side s0 = chainSide(h, take, legs[0]), s1 = chainSide(h, take, legs[1]);
  bool firstIsLeft = true;
  if (s0 != Side::None && s1 != Side::None && s0 != s1) {
    firstIsLeft = s0 == Side::Left;
  } else if (take.joint_rest.size() == static_cast<size_t>(M) &&
             std::abs(take.joint_rest[static_cast<size_t>(hip[0])].x() -
                      take.joint_rest[static_cast<size_t>(hip[1])].x()) > 1e-6) {
    firstIsLeft = take.joint_rest[static_cast<size_t>(hip[0])].x() >
                  take.joint_rest[static_cast<size_t>(hip[1])].x();
  } else {
    m.warnings.push_back(
        "left and right legs told apart by neither names nor rest pose: the "
        "first in the file is taken as left");
  }
  const int left = firstIsLeft ? hip[0] : hip[1], right = firstIsLeft ? hip[1] : hip[0];

  int up = -1;
  double upReach = -std::numeric_limits<double>::infinity();
  for (int c : h.children(pelvis)) {
    if (c == legs[0] || c == legs[1]) continue;
    const double hi = h.reach(c, pelvis).second;
    if (hi > upReach) upReach = hi, up = c;
  }
  if (up >= 0) up = firstAway(h, up, pelvis, tol, false);
  if (up < 0) return fail("no chain above the pelvis (spine) found");

  m.waist.kind = WaistKind::Hips;
  m.waist.left_hip = point(left, take);
  m.waist.right_hip = point(right, take);
  m.waist.root = point(pelvis, take);
  m.waist.up = point(up, take);
  m.frame = describeWaist(m.waist, take);

  auto isPlacement = [&](int j) {
    return std::find(placement.begin(), placement.end(), j) != placement.end();
  };
  for (int j = 0; j < M; ++j) {
    if (isPlacement(j)) continue;
    m.markers.push_back(j);
    m.display.push_back(take.names[static_cast<size_t>(j)]);
    m.landmarks.push_back(take.names[static_cast<size_t>(j)]);
  }
  m.links = skeletonBones(take);
  auto boneLength = [&](int a, int b) {
    if (take.joint_rest.size() == static_cast<size_t>(M))
      return (take.joint_rest[static_cast<size_t>(a)] - take.joint_rest[static_cast<size_t>(b)])
          .norm();
    return h.medianDistance(a, b);
  };
  for (int j = 0; j < M; ++j) {
    const int p = h.parent(j);
    if (isPlacement(j) || p < 0 || isPlacement(p) || h.children(j).size() != 1) continue;
    const int c = h.children(j).front();
    if (!(boneLength(p, j) > 1e-6) || !(boneLength(j, c) > 1e-6)) continue;
    const std::string& n = take.names[static_cast<size_t>(j)];
    m.joints.push_back(Joint{n, point(p, take), point(j, take), point(c, take),
                             take.names[static_cast<size_t>(p)] + " / " + n + " / " +
                                 take.names[static_cast<size_t>(c)]});
  }
  m.lr_pairs = pairsByLabel(take, m.markers);  // "LeftArm" / "RightArm"

  // Head: the highest leaf above the pelvis; feet: the leaves of the legs.
  std::vector<int> sub;
  h.subtree(h.children(pelvis).empty() ? pelvis : up, sub);
  int head = -1;
  double headZ = -std::numeric_limits<double>::infinity();
  for (int k : sub)
    if (h.children(k).empty())
      if (const double z = h.medianDz(k, pelvis); z > headZ) headZ = z, head = k;
  if (head >= 0) m.head.push_back(head);
  for (int leg : legs) {
    std::vector<int> ls;
    h.subtree(leg, ls);
    for (int k : ls)
      if (h.children(k).empty()) m.feet.push_back(k);
  }
  // Size: hip -> knee -> ankle, the next two joints down each leg.
  for (int hp : {left, right}) {
    std::vector<BodyPoint> chain{point(hp, take)};
    int j = hp;
    for (int step = 0; step < 2; ++step) {
      const int nx = firstAway(h, h.children(j).empty() ? j : h.children(j).front(), j, tol, true);
      if (nx < 0 || nx == j) break;
      chain.push_back(point(nx, take));
      j = nx;
    }
    if (chain.size() == 3) m.size_chains.push_back(std::move(chain));
  }
  return m;
}

}  // namespace md::body
