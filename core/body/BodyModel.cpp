#include "body/BodyModel.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <stdexcept>
#include <string_view>

namespace md::body {

namespace {

std::string join(const std::vector<std::string>& v, const char* sep = ", ") {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) s += (i ? sep : "") + v[i];
  return s;
}

// Resolves the roles of one waist alternative; `missing` receives the roles
// the take cannot build (as written in the file).
bool bindWaist(const WaistSpec& w, const std::unordered_map<std::string, int>& columns,
               WaistPoints& out, std::vector<std::string>& missing) {
  out = WaistPoints{};
  out.kind = w.kind;
  auto role = [&](const PointExpr& e, BodyPoint& p) {
    p = resolve(e, columns);
    if (p.empty()) missing.push_back(e.text);
  };
  switch (w.kind) {
    case WaistKind::Four:
      role(w.right_front, out.right_front);
      role(w.left_front, out.left_front);
      role(w.right_back, out.right_back);
      role(w.left_back, out.left_back);
      break;
    case WaistKind::Sacral:
      role(w.right_front, out.right_front);
      role(w.left_front, out.left_front);
      role(w.sacral, out.right_back);
      out.left_back = out.right_back;
      break;
    case WaistKind::Hips:
      role(w.left_hip, out.left_hip);
      role(w.right_hip, out.right_hip);
      role(w.root, out.root);
      role(w.up, out.up);
      break;
    case WaistKind::Cloud:
      missing.push_back("(not a file waist)");
      break;
  }
  return missing.empty();
}

int single(const BodyPoint& p) { return p.terms.size() == 1 ? p.terms[0].first : -1; }

constexpr const char* kLacksWaist = "the take lacks the waist markers ";

const std::string& waistProblem(const BodyModel& m) {
  for (const auto& w : m.warnings)
    if (w.rfind(kLacksWaist, 0) == 0) return w;
  static const std::string none;
  return none;
}

// "0.5 LASI + 0.5 LPSI": a point by the landmarks of its columns.
std::string byLandmark(const BodyPoint& p, const std::map<int, std::string>& landmark) {
  std::vector<std::string> terms;
  for (const auto& [m, w] : p.terms) {
    auto it = landmark.find(m);
    std::string name = "#";  // a column without a landmark (not expected)
    name = it == landmark.end() ? name.append(std::to_string(m)) : it->second;
    if (p.terms.size() == 1) {
      terms.push_back(name);
    } else {
      char b[32];
      std::snprintf(b, sizeof b, "%.4g ", w);
      terms.push_back(b + name);
    }
  }
  std::sort(terms.begin(), terms.end());
  return join(terms, " + ");
}

std::string waistName(const std::string& text, const BodyPoint& p, const Take& take) {
  if (p.terms.size() == 1) {
    const auto m = static_cast<size_t>(p.terms[0].first);
    return m < take.names.size() && !take.names[m].empty() ? take.names[m] : text;
  }
  return text;
}

}  // namespace

std::vector<int> WaistPoints::markers() const {
  std::vector<int> out;
  if (kind == WaistKind::Cloud) return cloud;
  for (const auto* p :
       {&right_front, &left_front, &right_back, &left_back, &left_hip, &right_hip, &root, &up})
    for (const auto& t : p->terms)
      if (std::find(out.begin(), out.end(), t.first) == out.end()) out.push_back(t.first);
  return out;
}

int BodyModel::featureIndex(int take_marker) const {
  auto it = std::find(markers.begin(), markers.end(), take_marker);
  return it == markers.end() ? -1 : static_cast<int>(it - markers.begin());
}

std::string describeWaist(const WaistPoints& w, const Take& take) {
  std::vector<std::string> n;
  switch (w.kind) {
    case WaistKind::Four:
      for (const auto* p : {&w.right_front, &w.left_front, &w.right_back, &w.left_back})
        n.push_back(waistName(p->text, *p, take));
      return "waist frame from " + join(n);
    case WaistKind::Sacral:
      for (const auto* p : {&w.right_front, &w.left_front, &w.right_back})
        n.push_back(waistName(p->text, *p, take));
      return "waist frame from " + join(n) + " (one sacral marker for both back markers)";
    case WaistKind::Hips:
      for (const auto* p : {&w.left_hip, &w.right_hip, &w.root, &w.up})
        n.push_back(waistName(p->text, *p, take));
      return "hip frame from the joints " + join(n) + " (left hip, right hip, root, up)";
    case WaistKind::Cloud:
      return "body frame made from the take (no pelvis found): origin at the centroid of " +
             std::to_string(w.cloud.size()) +
             " markers, x along their main horizontal direction, z up";
  }
  return {};
}

BodyModel bindWithoutWaist(const MarkerSet& set, const Take& take, const LabelMatch& match,
                           bool* waist_built) {
  BodyModel m;
  m.set_name = set.name;
  m.set_file = set.file;
  m.take_markers = take.markerCount();
  m.standard_size_mm = set.standard_size_mm;
  const auto& cols = match.names;

  std::map<int, std::string> landmarkOf;
  for (size_t e = 0; e < set.markers.size(); ++e) {
    const MarkerEntry& entry = set.markers[e];
    const int k = match.column[e];
    if (k < 0) {
      m.missing.push_back(entry.label.names().front());
      continue;
    }
    if (std::find(m.markers.begin(), m.markers.end(), k) != m.markers.end()) continue;
    // Two entries naming one landmark would make feature names ambiguous: the
    // later keeps its own name.
    std::string landmark = entry.landmark;
    if (std::find(m.landmarks.begin(), m.landmarks.end(), landmark) != m.landmarks.end())
      landmark = entry.label.names().front();
    m.markers.push_back(k);
    m.display.push_back(entry.display);
    m.landmarks.push_back(landmark);
    landmarkOf[k] = landmark;
  }

  std::vector<std::string> why;
  bool ok = false;
  for (size_t i = 0; i < set.waist.size() && !ok; ++i) {
    std::vector<std::string> missing;
    ok = bindWaist(set.waist[i], cols, m.waist, missing);
    if (!ok) why.push_back(join(missing));
  }
  if (waist_built) *waist_built = ok;
  if (ok) {
    m.frame = describeWaist(m.waist, take);
  } else {
    m.waist = WaistPoints{};
    m.warnings.push_back(kLacksWaist + join(why, "; or "));
  }

  for (const auto& [a, b] : set.links) {
    int i = single(resolve(a, cols)), j = single(resolve(b, cols));
    if (i >= 0 && j >= 0) m.links.emplace_back(i, j);
  }
  for (const auto& g : set.rigid_groups) {
    std::vector<int> idx;
    for (const auto& e : g)
      if (int k = single(resolve(e, cols)); k >= 0) idx.push_back(k);
    if (idx.size() >= 3)
      m.rigid_groups.push_back(std::move(idx));
    else if (!idx.empty())
      m.warnings.push_back("rigid group of " + g.front().text + " has fewer than 3 markers");
  }
  for (const auto& a : set.angles) {
    Joint j{a.name, resolve(a.a, cols), resolve(a.b, cols), resolve(a.c, cols), {}};
    if (j.a.empty() || j.b.empty() || j.c.empty()) {
      m.warnings.push_back("angle '" + a.name + "' left out: a point is missing");
      continue;
    }
    j.definition = byLandmark(j.a, landmarkOf) + " / " + byLandmark(j.b, landmarkOf) + " / " +
                   byLandmark(j.c, landmarkOf);
    m.joints.push_back(std::move(j));
  }
  for (const auto& [l, r] : set.lr_pairs) {
    int i = single(resolve(l, cols)), j = single(resolve(r, cols));
    if (i >= 0 && j >= 0 && i != j)
      m.lr_pairs.emplace_back(i, j);
    else if (i >= 0 || j >= 0)
      m.warnings.push_back("left/right pair " + l.text + "/" + r.text + " is incomplete");
  }
  for (const auto& e : set.head)
    if (int k = single(resolve(e, cols)); k >= 0) m.head.push_back(k);
  for (const auto& e : set.feet)
    if (int k = single(resolve(e, cols)); k >= 0) m.feet.push_back(k);
  for (const auto& c : set.size_chains) {
    std::vector<BodyPoint> pts;
    for (const auto& e : c) pts.push_back(resolve(e, cols));
    if (std::all_of(pts.begin(), pts.end(), [](const BodyPoint& p) { return !p.empty(); }))
      m.size_chains.push_back(std::move(pts));
  }
  return m;
}

BodyModel bind(const MarkerSet& set, const Take& take, const LabelMatch& match) {
  bool ok = false;
  BodyModel m = bindWithoutWaist(set, take, match, &ok);
  if (!ok) {
    const std::string& w = waistProblem(m);
    throw std::runtime_error(
        "marker set '" + set.name + "' does not fit take '" + take.name + "': " + w +
        (take.names.empty() ? std::string(" (the take has no markers)") : std::string()));
  }
  return m;
}

BodyModel bind(const MarkerSet& set, const Take& take) {
  return bind(set, take, matchLabels(set, take, allColumns(take)));
}

bool betterFit(int matched, int exact, int total, int best_matched, int best_exact,
               int best_total) {
  if (matched != best_matched) return matched > best_matched;
  if (exact != best_exact) return exact > best_exact;
  return total < best_total;  // the set the take explains more fully
}

Recognition recognise(const std::vector<MarkerSet>& sets, const Take& take) {
  Recognition best;
  int bestExact = -1;
  std::vector<std::string> reasons;
  auto groups = subjectGroups(take);
  if (groups.size() > 1) groups.push_back(allColumns(take));
  for (size_t i = 0; i < sets.size(); ++i) {
    std::string reason;
    for (const auto& g : groups) {
      const LabelMatch match = matchLabels(sets[i], take, g);
      bool ok = false;
      BodyModel m = bindWithoutWaist(sets[i], take, match, &ok);
      if (!ok) {
        if (reason.empty())
          reason = sets[i].name + " lacks the waist markers " +
                   waistProblem(m).substr(std::string_view(kLacksWaist).size());
        continue;
      }
      const int matched = static_cast<int>(m.markers.size());
      const int total = static_cast<int>(sets[i].markers.size());
      if (best.set_index < 0 ||
          betterFit(matched, match.exact_count, total, best.matched, bestExact, best.total)) {
        best.set_index = static_cast<int>(i);
        best.matched = matched;
        best.total = total;
        best.model = std::move(m);
        bestExact = match.exact_count;
      }
      reason.clear();
      break;  // the first subject whose waist this set builds
    }
    if (!reason.empty()) reasons.push_back(reason);
  }
  if (best.set_index < 0)
    throw std::runtime_error(
        "no marker set fits take '" + take.name + "' (" + std::to_string(take.markerCount()) +
        " markers): " +
        (sets.empty() ? std::string("no marker sets loaded") : join(reasons, "; ")));
  return best;
}

double headAboveFeet(const Take& take, const BodyModel& model) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (model.head.empty() || model.feet.empty()) return nan;
  std::vector<double> d;
  for (Eigen::Index f = 0; f < take.frameCount(); ++f) {
    double h = 0, ft = 0;
    int nh = 0, nf = 0;
    for (int k : model.head)
      if (take.valid(f, k)) h += take.positions(f, 3 * k + 2), ++nh;
    for (int k : model.feet)
      if (take.valid(f, k)) ft += take.positions(f, 3 * k + 2), ++nf;
    if (nh && nf) d.push_back(h / nh - ft / nf);
  }
  if (d.empty()) return nan;
  auto mid = d.begin() + static_cast<std::ptrdiff_t>(d.size() / 2);
  std::nth_element(d.begin(), mid, d.end());
  return *mid;
}

}  // namespace md::body
