#include "body/BodyModel.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace md::body {

namespace {

std::string join(const std::vector<std::string>& v, const char* sep = ", ") {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) s += (i ? sep : "") + v[i];
  return s;
}

// Resolves the roles of one waist alternative; `missing` receives the roles
// the take cannot build (as written in the file).
bool bindWaist(const WaistSpec& w, const Take& take, WaistPoints& out,
               std::vector<std::string>& missing) {
  out = WaistPoints{};
  out.kind = w.kind;
  auto role = [&](const PointExpr& e, BodyPoint& p) {
    p = resolve(e, take);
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
  }
  return missing.empty();
}

int single(const BodyPoint& p) { return p.terms.size() == 1 ? p.terms[0].first : -1; }

}  // namespace

std::vector<int> WaistPoints::markers() const {
  std::vector<int> out;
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

BodyModel bind(const MarkerSet& set, const Take& take) {
  BodyModel m;
  m.set_name = set.name;
  m.set_file = set.file;
  m.take_markers = take.markerCount();
  m.standard_size_mm = set.standard_size_mm;

  for (const auto& e : set.markers) {
    int k = single(resolve(e.label, take));
    if (k < 0) {
      m.missing.push_back(e.label.names().front());
    } else if (std::find(m.markers.begin(), m.markers.end(), k) == m.markers.end()) {
      m.markers.push_back(k);
      m.display.push_back(e.display);
    }
  }

  std::vector<std::string> why;
  bool ok = false;
  for (size_t i = 0; i < set.waist.size() && !ok; ++i) {
    std::vector<std::string> missing;
    ok = bindWaist(set.waist[i], take, m.waist, missing);
    if (!ok) why.push_back(join(missing));
  }
  if (!ok)
    throw std::runtime_error(
        "marker set '" + set.name + "' does not fit take '" + take.name +
        "': the take lacks the waist markers " + join(why, "; or ") +
        (take.names.empty() ? std::string(" (the take has no markers)") : std::string()));

  for (const auto& [a, b] : set.links) {
    int i = single(resolve(a, take)), j = single(resolve(b, take));
    if (i >= 0 && j >= 0) m.links.emplace_back(i, j);
  }
  for (const auto& g : set.rigid_groups) {
    std::vector<int> idx;
    for (const auto& e : g)
      if (int k = single(resolve(e, take)); k >= 0) idx.push_back(k);
    if (idx.size() >= 3)
      m.rigid_groups.push_back(std::move(idx));
    else if (!idx.empty())
      m.warnings.push_back("rigid group of " + g.front().text + " has fewer than 3 markers");
  }
  for (const auto& a : set.angles) {
    Joint j{a.name, resolve(a.a, take), resolve(a.b, take), resolve(a.c, take)};
    if (j.a.empty() || j.b.empty() || j.c.empty())
      m.warnings.push_back("angle '" + a.name + "' left out: a point is missing");
    else
      m.joints.push_back(std::move(j));
  }
  for (const auto& [l, r] : set.lr_pairs) {
    int i = single(resolve(l, take)), j = single(resolve(r, take));
    if (i >= 0 && j >= 0 && i != j)
      m.lr_pairs.emplace_back(i, j);
    else if (i >= 0 || j >= 0)
      m.warnings.push_back("left/right pair " + l.text + "/" + r.text + " is incomplete");
  }
  for (const auto& e : set.head)
    if (int k = single(resolve(e, take)); k >= 0) m.head.push_back(k);
  for (const auto& e : set.feet)
    if (int k = single(resolve(e, take)); k >= 0) m.feet.push_back(k);
  for (const auto& c : set.size_chains) {
    std::vector<BodyPoint> pts;
    for (const auto& e : c) pts.push_back(resolve(e, take));
    if (std::all_of(pts.begin(), pts.end(), [](const BodyPoint& p) { return !p.empty(); }))
      m.size_chains.push_back(std::move(pts));
  }
  return m;
}

Recognition recognise(const std::vector<MarkerSet>& sets, const Take& take) {
  Recognition best;
  std::vector<std::string> reasons;
  for (size_t i = 0; i < sets.size(); ++i) {
    try {
      BodyModel m = bind(sets[i], take);
      const int matched = static_cast<int>(m.markers.size());
      if (matched > best.matched || best.set_index < 0) {
        best.set_index = static_cast<int>(i);
        best.matched = matched;
        best.total = static_cast<int>(sets[i].markers.size());
        best.model = std::move(m);
      }
    } catch (const std::runtime_error& e) {
      std::string w = e.what();
      auto p = w.find("lacks ");
      reasons.push_back(sets[i].name + " lacks " + (p == std::string::npos ? w : w.substr(p + 6)));
    }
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
