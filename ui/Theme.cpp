#include "Theme.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace md::ui {

QColor dancerColor(Role role) {
  return role == Role::Reference ? QColor(0x3b, 0x8e, 0xea) : QColor(0xf2, 0x8c, 0x28);
}

QColor differenceColor(double mm, double scale_mm) {
  // Three stops, interpolated in RGB; brightness falls as the difference grows.
  struct Stop {
    double at;
    int r, g, b;
  };
  static constexpr std::array<Stop, 3> kStops{
      {{0.0, 0xe4, 0xea, 0xf2}, {0.5, 0xf5, 0x8f, 0xb1}, {1.0, 0xd8, 0x14, 0x5a}}};
  double t = scale_mm > 0 && std::isfinite(mm) ? std::clamp(mm / scale_mm, 0.0, 1.0) : 0.0;
  size_t k = t <= kStops[1].at ? 0 : 1;
  const Stop& a = kStops[k];
  const Stop& b = kStops[k + 1];
  const double u = (t - a.at) / (b.at - a.at);
  auto mix = [u](int x, int y) { return static_cast<int>(std::lround(x + (y - x) * u)); };
  return QColor(mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b));
}

}  // namespace md::ui
