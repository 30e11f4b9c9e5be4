#pragma once
// A skin's single spurious readings kept out of the filter: a contact point counts once a point
// within `radius` of it was also in each of the previous `readings − 1` contact sets. A real
// contact persists over consecutive readings (10 ms apart at 100 Hz, the hand moving a few mm at
// most); a taxel that fires once does not. With one or two contacts per step, one such outlier
// is enough to pull the estimate onto another face.
#include <cstddef>
#include <deque>
#include <vector>

#include "vtloc/geometry/pose.h"

namespace vtloc::mupf {

struct ContactPersistenceOptions {
  std::size_t readings = 2;  // 1: every point counts at once
  double radius = 0.005;     // m
};

class ContactPersistence {
 public:
  explicit ContactPersistence(ContactPersistenceOptions options = {});
  /// The points of `raw` that persisted; `raw` joins the history either way.
  std::vector<geometry::Vector3> filter(const std::vector<geometry::Vector3>& raw);
  void reset() { history_.clear(); }

 private:
  ContactPersistenceOptions options_;
  std::deque<std::vector<geometry::Vector3>> history_;  // the previous sets, newest last
};

}  // namespace vtloc::mupf
