// Thrown by every DTW routine when its cancel flag is raised.
#pragma once

#include <stdexcept>

namespace md::match {

class Cancelled : public std::runtime_error {
 public:
  Cancelled() : std::runtime_error("DTW cancelled") {}
};

}  // namespace md::match
