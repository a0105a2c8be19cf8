#include "io/Take.h"

#include "io/detail/HugePages.h"

#include <limits>

namespace md {

char axisName(Axis a) {
  switch (a) {
    case Axis::X:
      return 'x';
    case Axis::Y:
      return 'y';
    case Axis::Z:
      return 'z';
  }
  return '?';
}

void Take::resize(int64_t frames, int markers) {
  io::detail::resizeForWrite(positions, frames, 3 * static_cast<Eigen::Index>(markers));
  io::detail::resizeForWrite(valid, frames, markers);
  positions.setConstant(std::numeric_limits<double>::quiet_NaN());
  valid.setConstant(false);
}

Trajectory Take::trajectory(int marker) {
  return Trajectory(positions.data() + 3 * marker, positions.rows(), 3,
                    Eigen::OuterStride<>(positions.cols()));
}

ConstTrajectory Take::trajectory(int marker) const {
  return ConstTrajectory(positions.data() + 3 * marker, positions.rows(), 3,
                         Eigen::OuterStride<>(positions.cols()));
}

int Take::find(const std::string& n) const {
  for (size_t i = 0; i < names.size(); ++i)
    if (names[i] == n) return static_cast<int>(i);
  for (size_t i = 0; i < labels.size(); ++i)
    if (labels[i] == n) return static_cast<int>(i);
  return -1;
}

int64_t Take::gapCount(int marker) const { return (!valid.col(marker)).count(); }

std::string cleanMarkerName(const std::string& label) {
  std::string s = label;
  auto colon = s.rfind(':');
  if (colon != std::string::npos) s = s.substr(colon + 1);
  const char* ws = " \t\r\n";
  auto b = s.find_first_not_of(ws);
  if (b == std::string::npos) return {};
  auto e = s.find_last_not_of(ws);
  return s.substr(b, e - b + 1);
}

}  // namespace md
