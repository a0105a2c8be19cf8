// libFuzzer target for the C3D reader: any bytes must either decode or throw
// md::ReadError; a take that decodes must be consistent, and what the writer
// makes of it must decode again to the same shape.
#include "io/C3dReader.h"
#include "io/C3dWriter.h"
#include "io/ReadError.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <span>
#include <stdexcept>
#include <vector>

// A failed check names itself before trapping, so a crash report says which.
#define MD_FUZZ_CHECK(ok)                                                            \
  do {                                                                               \
    if (!(ok)) {                                                                     \
      std::fprintf(stderr, "fuzz_c3d: check failed: %s (line %d)\n", #ok, __LINE__); \
      __builtin_trap();                                                              \
    }                                                                                \
  } while (0)

namespace {

void checkTake(const md::Take& t) {
  MD_FUZZ_CHECK(t.positions.rows() == t.valid.rows());
  MD_FUZZ_CHECK(t.positions.cols() == 3 * t.valid.cols());
  MD_FUZZ_CHECK(t.valid.cols() == t.markerCount());
  MD_FUZZ_CHECK(t.names.size() == t.labels.size());
  MD_FUZZ_CHECK(std::isfinite(t.rate_hz) && t.rate_hz > 0);
  for (const auto& n : t.names) MD_FUZZ_CHECK(!n.empty());  // blank labels get "#N"
  for (Eigen::Index f = 0; f < t.positions.rows(); ++f)
    for (Eigen::Index c = 0; c < t.positions.cols(); ++c)
      MD_FUZZ_CHECK(t.valid(f, c / 3) ? std::isfinite(t.positions(f, c))
                                      : std::isnan(t.positions(f, c)));
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  // decodeC3d is the reader proper (readC3d only loads the file first).
  md::Take take;
  try {
    take = md::io::decodeC3d(std::span<const uint8_t>(data, size), "fuzz.c3d");
  } catch (const md::ReadError&) {
    return 0;
  }
  checkTake(take);

  // Round trip through the writer. The writer may refuse a take C3D cannot
  // hold (std::runtime_error); what it does write must read back.
  std::vector<uint8_t> image;
  try {
    image = md::io::encodeC3d(take);
  } catch (const std::runtime_error&) {
    return 0;
  }
  const md::Take back = md::io::decodeC3d(image, "fuzz-back.c3d");  // must not throw
  checkTake(back);
  MD_FUZZ_CHECK(back.frameCount() == take.frameCount());
  MD_FUZZ_CHECK(back.markerCount() == take.markerCount());
  return 0;
}
