#include "vtloc/mupf/measurement_memory.h"

#include <stdexcept>
#include <string>

namespace vtloc::mupf {

MeasurementMemory::MeasurementMemory(MemoryMode mode, int window) : mode_(mode), window_(window) {
  if (window < 1)
    throw std::invalid_argument("memory window must be >= 1, got " + std::to_string(window));
}

void MeasurementMemory::apply_motion(const geometry::Pose& displacement) {
  if (mode_ != MemoryMode::motion_compensated) return;
  for (auto& e : past_) {
    for (auto& p : e.points) p = displacement.transform(p);
    // The camera is fixed in the root frame, but seen from the object it moved with it: the
    // compensated set is what that camera would have seen of the object where it is now.
    if (e.free_space) e.free_space.viewpoint = displacement.transform(e.free_space.viewpoint);
  }
}

void MeasurementMemory::push(std::vector<geometry::Vector3> points, Modality modality,
                             FreeSpace free_space) {
  if (mode_ == MemoryMode::off || window_ <= 1 || points.empty()) return;
  if (modality != Modality::visual) free_space = {};
  past_.push_back({std::move(points), modality, std::move(free_space)});
  while (static_cast<int>(past_.size()) > window_ - 1) past_.pop_front();
}

}  // namespace vtloc::mupf
