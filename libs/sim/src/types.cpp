#include "vtloc/sim/types.h"

#include <algorithm>

namespace vtloc::sim {

std::string_view finger_name(Finger finger) {
  switch (finger) {
    case Finger::thumb:
      return "thumb";
    case Finger::index:
      return "index";
    case Finger::middle:
      return "middle";
    case Finger::ring:
      return "ring";
  }
  return "unknown";
}

bool Contacts::touching(Finger finger) const {
  return std::any_of(fingertips.begin(), fingertips.end(),
                     [finger](const FingertipContact& c) { return c.finger == finger; });
}

}  // namespace vtloc::sim
