// What a file does not say for itself, for io::readTake. C3D and TRC state
// their units; BVH does not, so the user may give it (io/LengthUnit.h names
// the units). Its own header so MatchSettings carries it without the readers.
#pragma once

namespace md::io {

struct ReadOptions {
  double bvh_unit_mm = 10.0;  // millimetres per BVH unit: cm, BvhOptions' default
};

}  // namespace md::io
