// Reader for Biovision BVH motion files: a joint hierarchy (ROOT / JOINT /
// End Site with OFFSET and CHANNELS) and one line of channel values per
// frame. Forward kinematics turns the channels into world joint positions,
// delivered as a Take whose markers are the joints; the Take also carries each
// joint's parent and rest-pose position (Take::joint_parent, joint_rest). See
// docs/formats-text.md.
#pragma once

#include "io/Take.h"

#include <Eigen/Core>

#include <cstdint>
#include <filesystem>
#include <span>
#include <string_view>
#include <vector>

namespace md::io {

struct BvhOptions {
  // Millimetres per file unit. BVH does not store its unit; centimetres is
  // the common case (CMU conversions, MotionBuilder exports).
  double unit_mm = 10.0;

  // How a non-root joint's position channels combine with its OFFSET.
  //  AddToOffset:   local translation = OFFSET + channels (the BVH definition).
  //  ReplaceOffset: local translation = channels (some exporters write the
  //                 full local translation into every joint's channels).
  //  Auto:          ReplaceOffset when, in the first frame, every non-root
  //                 joint with position channels carries its own OFFSET in
  //                 them (adding would double each such bone); else AddToOffset.
  enum class JointTranslation { Auto, AddToOffset, ReplaceOffset };
  JointTranslation joint_translation = JointTranslation::Auto;
};

// The hierarchy behind a BVH Take, marker for marker (Take marker i = joint i).
struct BvhSkeleton {
  std::vector<int> parent;                   // -1 for a root
  std::vector<bool> end_site;                // true for End Sites ("<parent>_end")
  std::vector<bool> has_translation;         // joint has position channels
  std::vector<Eigen::Vector3d> offset_mm;    // OFFSET in mm, in the Take's z-up frame
  bool translation_replaces_offset = false;  // the mode actually used
};

// True when `head` (the first bytes of a file) starts with "HIERARCHY"
// (after an optional UTF-8 byte-order mark and blanks).
bool looksLikeBvh(std::span<const uint8_t> head);

// Reads a BVH file. Throws md::ReadError naming the file, the line and the
// problem; std::invalid_argument for options that make no sense.
Take readBvh(const std::filesystem::path& path, const BvhOptions& options = {});

// The same from text in memory; `source` names it in errors and in the Take.
// `skeleton`, when given, receives the hierarchy.
Take parseBvh(std::string_view text, const std::filesystem::path& source,
              const BvhOptions& options = {}, BvhSkeleton* skeleton = nullptr);

}  // namespace md::io
