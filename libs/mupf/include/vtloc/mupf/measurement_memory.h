#pragma once
// The MUPF memory: the last W − 1 measurement sets kept for the weights of later steps (W is the
// window including the current set). Bounded. In motion-compensated mode past points are moved by
// the known object displacement of every step since they were taken, so that they stay comparable
// with the current pose; in static mode they are used as taken. A visual set keeps the free-space
// term of the camera it was taken from (its viewpoint is moved with the points), not the one of
// the current step.
#include <deque>
#include <vector>

#include "vtloc/mupf/filter_config.h"
#include "vtloc/mupf/proximity_model.h"

namespace vtloc::mupf {

struct MemoryEntry {
  std::vector<geometry::Vector3> points;  // root frame (compensated up to the latest step)
  Modality modality = Modality::visual;
  FreeSpace free_space;  // visual sets: the term of the camera that took them (else empty)
};

class MeasurementMemory {
 public:
  MeasurementMemory(MemoryMode mode = MemoryMode::off, int window = 1);

  MemoryMode mode() const { return mode_; }
  int window() const { return window_; }
  /// Called with each step's known displacement before the past sets are used.
  void apply_motion(const geometry::Pose& displacement);
  /// Store the set of the step just done (dropped when the mode is off or W = 1).
  void push(std::vector<geometry::Vector3> points, Modality modality, FreeSpace free_space = {});
  const std::deque<MemoryEntry>& past() const { return past_; }
  void clear() { past_.clear(); }

 private:
  MemoryMode mode_;
  int window_;
  std::deque<MemoryEntry> past_;
};

}  // namespace vtloc::mupf
