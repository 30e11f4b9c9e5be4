#include "vtloc/sim/types.h"

#include <algorithm>

namespace vtloc::sim {

bool Contacts::touching(Finger finger) const {
  return std::any_of(fingertips.begin(), fingertips.end(),
                     [finger](const FingertipContact& c) { return c.finger == finger; });
}

}  // namespace vtloc::sim
