#pragma once
// The camera whose images arrive on image:i ([image_camera] group): a pinhole with the
// simulator's [rgb] conventions (vtloc-simulator), so that its images and this projection agree:
// fx fy cx cy in pixels with the pixel centres at integers ((0, 0) the top-left pixel's centre,
// from fov_deg: fy = height / 2 / tan(fov / 2), fx = fy, cx = (width - 1) / 2, cy = (height - 1)
// / 2), and the optical frame placed by "look at" with the root's z up: z forward from eye to
// target, x right and horizontal, y down.
#include <optional>

#include "vtloc/geometry/pose.h"

namespace vtloc::viewer {

struct ImageCamera {
  int width = 640;
  int height = 480;
  double fx = 0.0, fy = 0.0, cx = 0.0, cy = 0.0;
  geometry::Pose optical_to_root;  // the optical frame in the root frame

  /// The pixel (x right, y down) of a point given in the optical frame; nullopt when it is not
  /// at least `near` metres in front of the camera.
  std::optional<Eigen::Vector2d> project_optical(const geometry::Vector3& p,
                                                 double near = 0.01) const;
  /// The point `root` (root frame) in the optical frame.
  geometry::Vector3 to_optical(const geometry::Vector3& root) const;
};

/// The optical frame at `eye` looking at `target`. Throws std::invalid_argument when they
/// coincide or the view is vertical.
geometry::Pose look_at_z_up(const geometry::Vector3& eye, const geometry::Vector3& target);

}  // namespace vtloc::viewer
