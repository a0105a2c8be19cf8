// libFuzzer target for the TRC reader: any bytes must either read or throw
// md::ReadError; a take that reads must be consistent and survive a
// write/read round trip.
#include "io/ReadError.h"
#include "io/TrcReader.h"
#include "io/TrcWriter.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace {
void check(bool ok) {
  if (!ok) __builtin_trap();
}

void checkTake(const md::Take& t) {
  check(t.positions.rows() == t.valid.rows());
  check(t.positions.cols() == 3 * t.valid.cols());
  check(t.valid.cols() == t.markerCount());
  check(t.names.size() == t.labels.size());
  check(t.frameCount() > 0 && t.rate_hz > 0);
  for (Eigen::Index f = 0; f < t.positions.rows(); ++f)
    for (Eigen::Index c = 0; c < t.positions.cols(); ++c)
      check(t.valid(f, c / 3) ? std::isfinite(t.positions(f, c)) : std::isnan(t.positions(f, c)));
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  md::Take take;
  try {
    take = md::io::parseTrc(text, "fuzz.trc");
  } catch (const md::ReadError&) {
    return 0;
  }
  checkTake(take);
  // Round trip through the writer (skipped for absurd magnitudes whose fixed
  // notation would be hundreds of digits per cell).
  if (take.positions.size() > 0 && take.valid.any()) {
    double biggest = 0;
    for (Eigen::Index i = 0; i < take.positions.size(); ++i)
      if (std::isfinite(take.positions.data()[i]))
        biggest = std::max(biggest, std::abs(take.positions.data()[i]));
    if (biggest > 1e12) return 0;
  }
  const std::string written = md::io::formatTrc(take, "fuzz.trc");
  const md::Take back = md::io::parseTrc(written, "fuzz.trc");  // must not throw
  checkTake(back);
  check(back.frameCount() == take.frameCount());
  check(back.markerCount() == take.markerCount());
  check((back.valid == take.valid).all());
  return 0;
}
