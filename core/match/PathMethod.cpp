#include "match/PathMethod.h"

namespace md::match {

const char* toString(PathMethod m) {
  switch (m) {
    case PathMethod::DirectionMatrix:
      return "direction matrix";
    case PathMethod::Crossings:
      return "crossings";
    case PathMethod::DivideAndConquer:
      break;
  }
  return "divide and conquer";
}

}  // namespace md::match
