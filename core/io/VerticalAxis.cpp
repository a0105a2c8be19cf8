#include "io/VerticalAxis.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <vector>

namespace md::io {

std::optional<Axis> parseScreenAxis(const std::string& s) {
  std::string t;
  for (char c : s)
    if (!std::isspace(static_cast<unsigned char>(c))) t += c;
  if (!t.empty() && (t[0] == '+' || t[0] == '-')) t.erase(0, 1);
  if (t.size() != 1) return std::nullopt;
  switch (std::toupper(static_cast<unsigned char>(t[0]))) {
    case 'X':
      return Axis::X;
    case 'Y':
      return Axis::Y;
    case 'Z':
      return Axis::Z;
  }
  return std::nullopt;
}

namespace {

std::string upper(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

bool isHead(const std::string& n) {
  return n.find("HEAD") != std::string::npos || n == "LFHD" || n == "RFHD" || n == "LBHD" ||
         n == "RBHD";
}
bool isFoot(const std::string& n) {
  for (const char* k : {"TOE", "HEE", "ANK", "FOOT", "MT5", "MT1"})
    if (n.find(k) != std::string::npos) return true;
  return false;
}

// Mean position of the valid samples of the given markers; false if none.
bool meanOf(const Take& t, const std::vector<int>& markers, std::array<double, 3>& out) {
  std::array<double, 3> s{0, 0, 0};
  int64_t n = 0;
  for (int m : markers)
    for (int64_t f = 0; f < t.frameCount(); ++f)
      if (t.valid(f, m)) {
        for (int a = 0; a < 3; ++a) s[a] += t.positions(f, 3 * m + a);
        ++n;
      }
  if (n == 0) return false;
  for (int a = 0; a < 3; ++a) out[a] = s[a] / static_cast<double>(n);
  return true;
}

}  // namespace

Axis detectVerticalAxis(const Take& t, std::string* why) {
  auto say = [&](const char* s) {
    if (why) *why = s;
  };
  std::vector<int> head, foot;
  for (int m = 0; m < t.markerCount(); ++m) {
    const std::string n = upper(m < static_cast<int>(t.names.size()) ? t.names[m] : t.labels[m]);
    if (isHead(n)) head.push_back(m);
    if (isFoot(n)) foot.push_back(m);
  }
  std::array<double, 3> h{}, f{};
  if (!head.empty() && !foot.empty() && meanOf(t, head, h) && meanOf(t, foot, f)) {
    int best = 0;
    for (int a = 1; a < 3; ++a)
      if (std::abs(h[a] - f[a]) > std::abs(h[best] - f[best])) best = a;
    if (std::abs(h[best] - f[best]) > 300.0) {
      say("head markers above foot markers");
      return static_cast<Axis>(best);
    }
  }
  // Median per-frame extent across markers, sampled on at most ~200 frames.
  std::array<std::vector<double>, 3> extents;
  const int64_t frames = t.frameCount();
  const int64_t step = std::max<int64_t>(1, frames / 200);
  for (int64_t fr = 0; fr < frames; fr += step) {
    std::array<double, 3> lo{INFINITY, INFINITY, INFINITY}, hi{-INFINITY, -INFINITY, -INFINITY};
    int n = 0;
    for (int m = 0; m < t.markerCount(); ++m) {
      if (!t.valid(fr, m)) continue;
      ++n;
      for (int a = 0; a < 3; ++a) {
        lo[a] = std::min(lo[a], t.positions(fr, 3 * m + a));
        hi[a] = std::max(hi[a], t.positions(fr, 3 * m + a));
      }
    }
    if (n >= 3)
      for (int a = 0; a < 3; ++a) extents[a].push_back(hi[a] - lo[a]);
  }
  if (!extents[0].empty()) {
    std::array<double, 3> med{};
    for (int a = 0; a < 3; ++a) {
      auto& v = extents[a];
      std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
      med[a] = v[v.size() / 2];
    }
    std::array<int, 3> order{0, 1, 2};
    std::sort(order.begin(), order.end(), [&](int a, int b) { return med[a] > med[b]; });
    if (med[order[0]] > 1.2 * med[order[1]]) {
      say("largest per-frame extent of the point cloud");
      return static_cast<Axis>(order[0]);
    }
  }
  say("no clear cue; C3D default +Z");
  return Axis::Z;
}

void rotateYUpToZUp(Take& t) {
  if (t.vertical != Axis::Y) return;
  const Eigen::Index markers = t.positions.cols() / 3;
  for (Eigen::Index f = 0; f < t.positions.rows(); ++f) {
    double* row = t.positions.row(f).data();
    for (Eigen::Index m = 0; m < markers; ++m) {
      double* p = row + 3 * m;
      const double y = p[1], z = p[2];
      p[1] = -z;
      p[2] = y;
    }
  }
  t.vertical = Axis::Z;
}

}  // namespace md::io
