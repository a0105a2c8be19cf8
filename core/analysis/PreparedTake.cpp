#include "analysis/PreparedTake.h"

#include "body/CommonLandmarks.h"
#include "body/FindBody.h"
#include "body/Mirror.h"
#include "body/SkeletonModel.h"
#include "body/TakeFrame.h"
#include "io/PlausibleSize.h"
#include "io/ReadTake.h"
#include "io/VerticalAxis.h"
#include "segment/SegmentFile.h"
#include "signal/Resample.h"

#include <algorithm>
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
  body::Recognition rec;
  bool found = false;
  if (!settings.marker_set_file.empty()) {
    const std::string f = settings.marker_set_file.string();
    try {
      rec = body::recognise({body::loadMarkerSet(settings.marker_set_file)}, take);
      body::drawHierarchy(rec.model, take);
      found = true;
    } catch (const body::MarkerSetError& e) {
      p.notes.push_back(std::string(e.what()) + "; the built-in marker sets are used instead");
    } catch (const std::runtime_error& e) {
      p.notes.push_back(f + ": " + e.what() + "; the built-in marker sets are used instead");
    }
  }
  if (!found) {
    try {
      rec = settings.take_frame_fallback ? body::findBody(sets, take) : body::recognise(sets, take);
    } catch (const std::runtime_error& e) {
      if (take.source.empty()) throw;
      throw std::runtime_error(take.source.string() + ": " + e.what());  // name the file
    }
  }
  p.model = std::move(rec.model);
  p.set_name = p.model.set_name;
  p.body_frame = p.model.frame;
  p.take_frame = p.model.takeFrame();
  const std::string who = take.source.empty() ? take.name : take.source.string();
  if (rec.fit == body::Recognition::Fit::PartialSet)
    p.notes.push_back(who + ": marker set " + p.set_name + " used for " +
                      std::to_string(p.model.markers.size()) +
                      " markers; its waist markers are missing");
  if (rec.fit == body::Recognition::Fit::Skeleton)
    p.notes.push_back(who + ": no marker set names its joints; bones and hips from the hierarchy");
  if (p.take_frame)
    p.notes.push_back(who + ": " + p.body_frame +
                      "; joint angles do not depend on it, distances, speeds and accelerations "
                      "are measured in it");
  // A unit the file did not state (BVH) or stated wrongly: every distance is
  // off by its factor, so the user is told (for BVH, `info` tells it too).
  if (auto w = io::implausibleSizeWarning(take)) p.notes.push_back(who + ": " + *w);
  if (settings.common_rate_hz > 0 && std::abs(take.rate_hz - settings.common_rate_hz) > 1e-9)
    take = signal::resample(take, settings.common_rate_hz);
  // Velocity and acceleration of the whole take are not kept: every criterion
  // differentiates the stretch it compares, and a 30-minute take's derivatives
  // would double its memory (2 x 360,000 frames x markers x 3 doubles).
  signal::CleanOptions clean = settings.clean;
  clean.derivatives = false;
  p.cleaning = signal::clean(take, clean, p.model.rigid_groups);
  p.take = std::move(take);
  return p;
}

PreparedTake mirroredCopy(const PreparedTake& p) {
  // Field by field, so the recorded take is never copied only to be replaced
  // (hundreds of MB for a long session); -Wextra names a field left out.
  PreparedTake m{p.file,       body::mirrored(p.take, p.model),
                 p.model,      p.set_name,
                 p.cleaning,   p.segments,
                 p.body_frame, p.take_frame,
                 p.notes};
  // A frame made from the take is made again from the reflected take.
  if (p.model.takeFrame()) m.model.waist = body::takeFrame(m.take, p.model.waist.cloud);
  return m;
}

std::vector<std::string> keepCommonLandmarks(const std::vector<PreparedTake*>& takes) {
  std::vector<PreparedTake*> unique;
  for (auto* t : takes)
    if (std::find(unique.begin(), unique.end(), t) == unique.end()) unique.push_back(t);
  std::vector<body::BodyModel*> models;
  std::vector<std::string> names;
  for (auto* t : unique) {
    models.push_back(&t->model);
    names.push_back(t->file.empty() ? t->take.name : t->file.filename().string());
  }
  return body::describeLeftOut(body::keepCommonLandmarks(models, names), names);
}

PreparedTake loadPreparedTake(const std::filesystem::path& file,
                              const std::optional<std::filesystem::path>& segments,
                              const MatchSettings& settings,
                              const std::vector<body::MarkerSet>& sets) {
  Take take = io::readTake(file, settings.read);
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
