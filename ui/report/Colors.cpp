#include "report/Colors.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace md::report {

QColor expertColor() { return QColor(0x3b, 0x8e, 0xea); }
QColor noviceColor() { return QColor(0xf2, 0x8c, 0x28); }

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

QColor curveColor(int k) {
  static const std::array<QColor, 8> kColors{QColor(0xd6, 0x27, 0x28), QColor(0x2c, 0xa0, 0x2c),
                                             QColor(0x94, 0x67, 0xbd), QColor(0x8c, 0x56, 0x4b),
                                             QColor(0xe3, 0x77, 0xc2), QColor(0x17, 0xbe, 0xcf),
                                             QColor(0xbc, 0xbd, 0x22), QColor(0x7f, 0x7f, 0x7f)};
  return kColors[static_cast<size_t>(std::max(0, k)) % kColors.size()];
}

QColor spanColor() { return QColor(0xd8, 0x14, 0x5a, 38); }
QColor corridorColor() { return QColor(0x3b, 0x8e, 0xea, 70); }

}  // namespace md::report
