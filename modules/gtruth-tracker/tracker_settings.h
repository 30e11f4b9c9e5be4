#pragma once
// What vtloc-gtruth-tracker reads from its ResourceFinder (gtruth-tracker.ini in context vtloc,
// or the defaults below), validated once; unknown keys and bad values throw ports::ConfigError
// naming the file, the group and the key. The camera's defaults are vtloc-simulator's [rgb]
// camera, so the two agree out of the box.
#include <filesystem>
#include <string>
#include <vector>

#include "vtloc/groundtruth/board.h"
#include "vtloc/groundtruth/smoother.h"
#include "vtloc/ports/resource_finder.h"

namespace vtloc::gtruth_tracker {

struct TrackerSettings {
  std::string name = "vtloc-gtruth-tracker";  // port prefix
  groundtruth::CameraModel camera;            // [camera]: intrinsics and pose in the root frame
  groundtruth::BoardSpec board;               // [board] spec
  /// The object frame in the board frame ([board] offset x y z [phi theta psi]); default:
  /// the printed sheet in the corner of the top face of a box of [board] box size.
  geometry::Pose object_in_board;
  groundtruth::EstimateOptions estimate;  // [board] min_markers
  bool smoothing = false;                 // [smoothing] enabled
  groundtruth::SmootherConfig smoother;   // [smoothing] the rest
  std::filesystem::path output_dir;       // snapshots go inside it (canonical, created)
  bool start = true;                      // publish from the start (RPC start / stop)
};

TrackerSettings read_settings(const ports::ResourceFinder& rf);

/// "x y z [phi theta psi]" (m; degrees, the ZYX Euler angles of geometry/pose.h, R = Rz(phi)
/// Ry(theta) Rx(psi), as the localizer's estimates print them) as a pose. Throws
/// std::invalid_argument for another count or non-finite numbers.
geometry::Pose offset_from_numbers(const std::vector<double>& numbers);

}  // namespace vtloc::gtruth_tracker
