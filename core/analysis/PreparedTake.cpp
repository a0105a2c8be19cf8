#include "analysis/PreparedTake.h"

#include "body/Mirror.h"
#include "io/ReadTake.h"
#include "io/VerticalAxis.h"
#include "segment/SegmentFile.h"
#include "signal/Resample.h"

#include <cstdlib>
#include <mutex>
#include <stdexcept>
#include <system_error>

#ifndef MOTIONDIFF_SOURCE_RESOURCES
#define MOTIONDIFF_SOURCE_RESOURCES ""
#endif

namespace md::analysis {

std::filesystem::path markerSetDirectory() {
  namespace fs = std::filesystem;
  if (const char* env = std::getenv("MOTIONDIFF_MARKERSETS"); env && *env) return env;
  std::error_code ec;
  auto exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    auto installed = exe.parent_path().parent_path() / "share/motiondiff/markersets";
    if (fs::is_directory(installed, ec)) return installed;
  }
  return fs::path(MOTIONDIFF_SOURCE_RESOURCES) / "markersets";
}

const std::vector<body::MarkerSet>& builtinMarkerSets() {
  static std::once_flag once;
  static std::vector<body::MarkerSet> sets;
  std::call_once(once, [] { sets = body::loadMarkerSets(markerSetDirectory()); });
  return sets;
}

PreparedTake prepareTake(Take take, const MatchSettings& settings,
                         const std::vector<body::MarkerSet>& sets) {
  PreparedTake p;
  p.file = take.source;
  // Everything downstream assumes z-up (the waist frame's levelling, the floor).
  if (take.vertical == Axis::Y) io::rotateYUpToZUp(take);
  if (take.vertical == Axis::X)
    throw std::runtime_error(take.source.string() +
                             ": the lab's vertical axis is x; only y-up and z-up takes can be "
                             "matched");
  auto rec = body::recognise(sets, take);
  p.model = std::move(rec.model);
  p.set_name = p.model.set_name;
  if (settings.common_rate_hz > 0 && std::abs(take.rate_hz - settings.common_rate_hz) > 1e-9)
    take = signal::resample(take, settings.common_rate_hz);
  p.cleaning = signal::clean(take, settings.clean, p.model.rigid_groups);
  p.take = std::move(take);
  return p;
}

PreparedTake mirroredCopy(const PreparedTake& p) {
  PreparedTake m = p;
  m.take = body::mirrored(p.take, p.model);
  return m;
}

PreparedTake loadPreparedTake(const std::filesystem::path& file,
                              const std::optional<std::filesystem::path>& segments,
                              const MatchSettings& settings,
                              const std::vector<body::MarkerSet>& sets) {
  Take take = io::readTake(file);
  // Segment frames index stored frames; resampling would move them.
  if (segments && settings.common_rate_hz > 0 &&
      std::abs(take.rate_hz - settings.common_rate_hz) > 1e-9)
    throw std::runtime_error(file.string() + ": recorded at " + std::to_string(take.rate_hz) +
                             " Hz; a take with a segment file cannot be resampled to " +
                             std::to_string(settings.common_rate_hz) + " Hz");
  PreparedTake p = prepareTake(std::move(take), settings, sets);
  p.file = file;
  if (segments) p.segments = segment::readSegments(*segments, p.take.frameCount());
  return p;
}

}  // namespace md::analysis
