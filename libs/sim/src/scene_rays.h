#pragma once
// First-hit ray casting of the MuJoCo scene for whole camera images. mj_ray tests every geom for
// every ray; here each geom is tested only for the pixels of the image tiles its bounding sphere
// can cover, with MuJoCo's own per-geom tests, the same rules for which geoms a ray sees
// (mj_ray's: visible, in an enabled group, static geoms included) and the same tie rule (the
// first geom in model order), so every ray's result equals mj_ray's at a fraction of the cost.
#include <mujoco/mujoco.h>

#include <array>
#include <vector>

#include "vtloc/sim/depth_camera.h"

namespace vtloc::sim::detail {

struct RayHit {
  double distance = -1.0;  // along the unit ray, m; < 0: no hit
  int geom = -1;
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();  // unit ray, world frame
};

class SceneRays {
 public:
  /// Rays from a pinhole camera (intrinsics, optical frame -> world frame) through the scene of
  /// `data` as it is now; `groups` as mj_ray's geomgroup. The scene must not change while the
  /// object is used. Safe to cast from several threads at once.
  SceneRays(const mjModel* model, const mjData* data, const std::array<mjtByte, mjNGROUP>& groups,
            const CameraIntrinsics& intrinsics, const Eigen::Vector3d& eye_world,
            const Eigen::Quaterniond& camera_to_world);

  /// The ray through image point (u, v) (pixel centres at integers; |offset| <= 0.5 from one).
  RayHit cast(double u, double v) const;
  /// The distance at which the ray `direction` from the eye meets geom `geom` (< 0: misses).
  double cast_geom(int geom, const Eigen::Vector3d& direction) const;
  Eigen::Vector3d direction(double u, double v) const;

 private:
  static constexpr int kTile = 16;
  const mjModel* model_;
  const mjData* data_;
  CameraIntrinsics intrinsics_;
  Eigen::Vector3d eye_;
  Eigen::Matrix3d camera_to_world_;
  int tiles_x_ = 0, tiles_y_ = 0;
  std::vector<int> tile_start_;  // CSR: geoms of tile t are tile_geoms_[start[t], start[t+1])
  std::vector<int> tile_geoms_;
};

/// Whether mj_ray with these groups (flg_static on, no excluded body) considers geom `geom`.
bool ray_sees_geom(const mjModel* model, int geom, const std::array<mjtByte, mjNGROUP>& groups);

}  // namespace vtloc::sim::detail
