// A coach's note pinned to one frame of a take ("knee collapses here"). Kept
// beside the take's segments: both annotate its timeline, both go into
// project files and reports.
#pragma once

#include <cstdint>
#include <string>

namespace md {

struct Note {
  int64_t frame = 0;  // 0-based stored-frame index
  std::string text;

  bool operator==(const Note& o) const { return frame == o.frame && text == o.text; }
};

}  // namespace md
