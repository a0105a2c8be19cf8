#include "io/detail/TakeShape.h"

#include <stdexcept>
#include <string>

namespace md::io::detail {

void requireConsistentShape(const Take& take, const char* what) {
  const auto m = static_cast<Eigen::Index>(take.labels.size());
  if (take.positions.cols() != 3 * m || take.valid.cols() != m ||
      take.valid.rows() != take.positions.rows())
    throw std::invalid_argument(
        std::string(what) + ": take '" + take.name + "' has " + std::to_string(m) +
        " labels but positions of " + std::to_string(take.positions.rows()) + " x " +
        std::to_string(take.positions.cols()) + " and validity of " +
        std::to_string(take.valid.rows()) + " x " + std::to_string(take.valid.cols()));
}

double frameTime(const Take& take, int64_t index) {
  if (!(take.rate_hz > 0)) return 0.0;
  return static_cast<double>(take.first_frame - 1 + index) / take.rate_hz;
}

}  // namespace md::io::detail
