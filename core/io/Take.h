// The Take: one motion-capture recording, the data model every stage of
// MotionDiff works on. Positions are one contiguous frame-major block
// (frame, marker, axis) so a whole take is one allocation and a marker's
// trajectory is a strided view, never a per-frame object.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace md {

// frames x (3 * markers), row-major: row f holds x0 y0 z0 x1 y1 z1 ...
using Positions = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
// frames x markers, row-major; true where the marker was tracked.
using Validity = Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// One marker's trajectory: frames x 3, rows strided by the take's row length.
using Trajectory =
    Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>, 0, Eigen::OuterStride<>>;
using ConstTrajectory = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>,
                                   0, Eigen::OuterStride<>>;

enum class Axis { X, Y, Z };
char axisName(Axis a);

struct Event {
  std::string label;    // e.g. "Foot Strike"
  std::string context;  // e.g. "Left"; empty when the file has none
  double time_s = 0.0;  // seconds from the start of the file's time base
  int64_t frame = 0;    // frame number in the file's numbering (first_frame based)
};

struct Take {
  std::string name;                  // display name (file stem unless the file says better)
  std::filesystem::path source;      // where it was read from; empty when made in memory
  std::string format;                // "c3d", "trc", "bvh", ...
  double rate_hz = 0.0;              // point frame rate
  int64_t first_frame = 1;           // first frame number as stored in the file
  std::vector<std::string> labels;   // as stored (blanks and duplicates kept, in order)
  std::vector<std::string> names;    // clean names: subject prefix such as "vskvsk2:" removed
  Positions positions;               // millimetres; NaN where !valid
  Validity valid;                    // the truth about gaps
  std::string original_unit = "mm";  // unit the file stored ("mm", "cm", "m", ...)
  std::vector<Event> events;
  Axis vertical = Axis::Z;            // the lab's vertical axis as stored in the file
  std::vector<std::string> warnings;  // non-fatal oddities found while reading
  // Skeleton takes (BVH), marker i being joint i: its parent joint (-1 for a
  // root) and its position in the rest pose (every rotation zero; mm, in the
  // take's axes). Empty for marker takes.
  std::vector<int> joint_parent;
  std::vector<Eigen::Vector3d> joint_rest;

  int64_t frameCount() const { return positions.rows(); }
  int markerCount() const { return static_cast<int>(labels.size()); }
  double duration_s() const { return rate_hz > 0 ? frameCount() / rate_hz : 0.0; }

  // Allocates positions (NaN) and validity (false) for the given shape.
  void resize(int64_t frames, int markers);

  Trajectory trajectory(int marker);
  ConstTrajectory trajectory(int marker) const;

  // Index of the marker whose clean name (or stored label) equals `name`; -1 if none.
  int find(const std::string& name) const;

  // Number of frames in which `marker` is a gap.
  int64_t gapCount(int marker) const;
};

// Strips a subject prefix ("vskvsk2:LFWT" -> "LFWT") and surrounding blanks.
std::string cleanMarkerName(const std::string& label);

}  // namespace md
