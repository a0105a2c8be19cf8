// libFuzzer target for the BVH reader: any bytes must either read or throw
// md::ReadError, and a take that reads must be consistent.
#include "io/BvhReader.h"
#include "io/ReadError.h"

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace {
void check(bool ok) {
  if (!ok) __builtin_trap();
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  // The first byte picks the joint-translation mode so all three are explored.
  md::io::BvhOptions options;
  if (size > 0)
    options.joint_translation = static_cast<md::io::BvhOptions::JointTranslation>(data[0] % 3);
  try {
    md::io::BvhSkeleton skeleton;
    const md::Take t = md::io::parseBvh(text, "fuzz.bvh", options, &skeleton);
    check(t.frameCount() > 0 && t.rate_hz > 0);
    check(t.positions.rows() == t.valid.rows());
    check(t.positions.cols() == 3 * t.valid.cols());
    check(t.valid.cols() == t.markerCount());
    check(skeleton.parent.size() == t.labels.size());
    for (size_t j = 0; j < skeleton.parent.size(); ++j)
      check(skeleton.parent[j] < static_cast<int>(j));  // parents come first
  } catch (const md::ReadError&) {
  }
  return 0;
}
