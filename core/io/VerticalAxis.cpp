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

}  // namespace

VerticalAxisCues::VerticalAxisCues(const Take& t, int64_t frames)
    : markers_(t.markerCount()), frames_(frames), step_(std::max<int64_t>(1, frames / 200)) {
  for (int m = 0; m < markers_; ++m) {
    const std::string n = upper(m < static_cast<int>(t.names.size()) ? t.names[m] : t.labels[m]);
    if (isHead(n)) head_.push_back(m);
    if (isFoot(n)) foot_.push_back(m);
    if (isHead(n) || isFoot(n)) traced_.push_back(m);
  }
  if (head_.empty() || foot_.empty()) traced_.clear();
  sums_.resize(static_cast<size_t>(markers_));
}

// The first frame the point-cloud rule samples at or after `f`.
int64_t VerticalAxisCues::nextSample(int64_t f) const { return (f + step_ - 1) / step_ * step_; }

bool VerticalAxisCues::samples(int64_t first, int64_t count) const {
  const int64_t f = nextSample(first);
  return f < first + count && f < frames_;
}

// Per marker, so that rows and columns give the same sums.
void VerticalAxisCues::add(int marker, int64_t count, const double* xyz, size_t stride,
                           const bool* valid, size_t validStride) {
  Sum& sum = sums_[static_cast<size_t>(marker)];
  for (int64_t f = 0; f < count; ++f) {
    const auto i = static_cast<size_t>(f);
    if (!valid[i * validStride]) continue;
    for (int a = 0; a < 3; ++a) sum.s[a] += xyz[i * stride + a];
    ++sum.n;
  }
}

void VerticalAxisCues::addMarker(int marker, int64_t count, const double* xyz, const bool* valid) {
  add(marker, count, xyz, 3, valid, 1);
}

void VerticalAxisCues::addFrames(int64_t first, int64_t count, const double* positions,
                                 const bool* valid) {
  const auto row = static_cast<size_t>(3 * markers_);
  for (int m : traced_)
    add(m, count, positions + 3 * m, row, valid + m, static_cast<size_t>(markers_));
  // Per-frame extent across markers, sampled on at most ~200 frames.
  for (int64_t fr = nextSample(first); fr < first + count && fr < frames_; fr += step_) {
    const double* p = positions + static_cast<size_t>(fr - first) * row;
    const bool* v = valid + static_cast<size_t>(fr - first) * static_cast<size_t>(markers_);
    std::array<double, 3> lo{INFINITY, INFINITY, INFINITY}, hi{-INFINITY, -INFINITY, -INFINITY};
    int n = 0;
    for (int m = 0; m < markers_; ++m) {
      if (!v[m]) continue;
      ++n;
      for (int a = 0; a < 3; ++a) {
        lo[a] = std::min(lo[a], p[3 * m + a]);
        hi[a] = std::max(hi[a], p[3 * m + a]);
      }
    }
    if (n >= 3)
      for (int a = 0; a < 3; ++a) extents_[a].push_back(hi[a] - lo[a]);
  }
}

Axis VerticalAxisCues::decide(std::string* why) {
  auto say = [&](const char* s) {
    if (why) *why = s;
  };
  // Mean position of the valid samples of the head and of the foot markers.
  auto mean = [&](const std::vector<int>& markers, std::array<double, 3>& out) {
    Sum total;
    for (int m : markers) {
      const Sum& s = sums_[static_cast<size_t>(m)];
      for (int a = 0; a < 3; ++a) total.s[a] += s.s[a];
      total.n += s.n;
    }
    for (int a = 0; a < 3; ++a) out[a] = total.s[a] / static_cast<double>(total.n);
    return total.n > 0;
  };
  std::array<double, 3> h{}, f{};
  if (!traced_.empty() && mean(head_, h) && mean(foot_, f)) {
    int best = 0;
    for (int a = 1; a < 3; ++a)
      if (std::abs(h[a] - f[a]) > std::abs(h[best] - f[best])) best = a;
    if (std::abs(h[best] - f[best]) > 300.0) {
      say("head markers above foot markers");
      return static_cast<Axis>(best);
    }
  }
  if (!extents_[0].empty()) {
    std::array<double, 3> med{};
    for (int a = 0; a < 3; ++a) {
      auto& v = extents_[a];
      std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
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

Axis detectVerticalAxis(const Take& t, std::string* why) {
  VerticalAxisCues cues(t, t.frameCount());
  if (t.frameCount() > 0 && t.markerCount() > 0)
    cues.addFrames(0, t.frameCount(), t.positions.data(), t.valid.data());
  return cues.decide(why);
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
