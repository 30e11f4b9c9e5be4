#include "scene_rays.h"

#include <algorithm>
#include <cmath>

namespace vtloc::sim::detail {

bool ray_sees_geom(const mjModel* m, int geom, const std::array<mjtByte, mjNGROUP>& groups) {
  const int material = m->geom_matid[geom];
  const float alpha = material >= 0 ? m->mat_rgba[4 * material + 3] : m->geom_rgba[4 * geom + 3];
  if (alpha == 0.0f) return false;
  const int group = std::clamp(m->geom_group[geom], 0, mjNGROUP - 1);
  return groups[static_cast<std::size_t>(group)] != 0;
}

SceneRays::SceneRays(const mjModel* model, const mjData* data,
                     const std::array<mjtByte, mjNGROUP>& groups,
                     const CameraIntrinsics& intrinsics, const Eigen::Vector3d& eye_world,
                     const Eigen::Quaterniond& camera_to_world)
    : model_(model),
      data_(data),
      intrinsics_(intrinsics),
      eye_(eye_world),
      camera_to_world_(camera_to_world.toRotationMatrix()) {
  const CameraIntrinsics& k = intrinsics_;
  tiles_x_ = (k.width + kTile - 1) / kTile;
  tiles_y_ = (k.height + kTile - 1) / kTile;
  const int tiles = tiles_x_ * tiles_y_;
  // Per geom, the tiles its bounding sphere may project into: the image of the sphere lies in
  // that of its enclosing cube (axes of the optical frame), whose 8 corners bound it when the
  // whole cube is in front of the eye; otherwise (or for planes, rbound 0) every tile.
  std::vector<std::array<int, 4>> rects;  // tx0, ty0, tx1, ty1 inclusive
  std::vector<int> seen;
  const Eigen::Matrix3d world_to_camera = camera_to_world_.transpose();
  for (int g = 0; g < model_->ngeom; ++g) {
    if (!ray_sees_geom(model_, g, groups)) continue;
    std::array<int, 4> rect{0, 0, tiles_x_ - 1, tiles_y_ - 1};
    const double r = model_->geom_rbound[g];
    const Eigen::Vector3d centre =
        world_to_camera * (Eigen::Vector3d(data_->geom_xpos[3 * g], data_->geom_xpos[3 * g + 1],
                                           data_->geom_xpos[3 * g + 2]) -
                           eye_);
    const bool bounded =
        model_->geom_type[g] != mjGEOM_PLANE && model_->geom_type[g] != mjGEOM_HFIELD && r > 0;
    if (bounded && centre.z() - r > 1e-6) {
      double u0 = 1e300, v0 = 1e300, u1 = -1e300, v1 = -1e300;
      for (int c = 0; c < 8; ++c) {
        const Eigen::Vector3d p =
            centre + r * Eigen::Vector3d(c & 1 ? 1 : -1, c & 2 ? 1 : -1, c & 4 ? 1 : -1);
        const double u = k.fx * p.x() / p.z() + k.cx, v = k.fy * p.y() / p.z() + k.cy;
        u0 = std::min(u0, u), u1 = std::max(u1, u), v0 = std::min(v0, v), v1 = std::max(v1, v);
      }
      // One pixel of margin for sub-pixel samples and rounding; off-image geoms get no tile.
      const auto tile_of = [](double x) { return static_cast<int>(std::floor((x + 0.5) / kTile)); };
      if (u1 < -1.0 || v1 < -1.0 || u0 > k.width || v0 > k.height) continue;
      rect = {std::max(0, tile_of(u0 - 1.0)), std::max(0, tile_of(v0 - 1.0)),
              std::min(tiles_x_ - 1, tile_of(u1 + 1.0)), std::min(tiles_y_ - 1, tile_of(v1 + 1.0))};
    } else if (bounded && centre.norm() > r && centre.z() < -r) {
      continue;  // entirely behind the eye
    }
    rects.push_back(rect);
    seen.push_back(g);
  }
  // Geom lists per tile in model order (mj_ray's tie rule).
  std::vector<int> counts(static_cast<std::size_t>(tiles), 0);
  for (const auto& rect : rects) {
    for (int ty = rect[1]; ty <= rect[3]; ++ty)
      for (int tx = rect[0]; tx <= rect[2]; ++tx)
        ++counts[static_cast<std::size_t>(ty * tiles_x_ + tx)];
  }
  tile_start_.assign(static_cast<std::size_t>(tiles) + 1, 0);
  for (int t = 0; t < tiles; ++t) tile_start_[t + 1] = tile_start_[t] + counts[t];
  tile_geoms_.resize(static_cast<std::size_t>(tile_start_.back()));
  std::vector<int> fill(tile_start_.begin(), tile_start_.end() - 1);
  for (std::size_t i = 0; i < rects.size(); ++i) {
    for (int ty = rects[i][1]; ty <= rects[i][3]; ++ty)
      for (int tx = rects[i][0]; tx <= rects[i][2]; ++tx)
        tile_geoms_[static_cast<std::size_t>(fill[ty * tiles_x_ + tx]++)] = seen[i];
  }
}

Eigen::Vector3d SceneRays::direction(double u, double v) const {
  const CameraIntrinsics& k = intrinsics_;
  return (camera_to_world_ * Eigen::Vector3d((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0))
      .normalized();
}

double SceneRays::cast_geom(int g, const Eigen::Vector3d& dir) const {
  const mjtNum pnt[3] = {eye_.x(), eye_.y(), eye_.z()};
  const mjtNum vec[3] = {dir.x(), dir.y(), dir.z()};
  switch (model_->geom_type[g]) {
    case mjGEOM_MESH:
      return mj_rayMesh(model_, data_, g, pnt, vec);
    case mjGEOM_HFIELD:
      return mj_rayHfield(model_, data_, g, pnt, vec);
    default:
      return mju_rayGeom(data_->geom_xpos + 3 * g, data_->geom_xmat + 9 * g,
                         model_->geom_size + 3 * g, pnt, vec, model_->geom_type[g]);
  }
}

RayHit SceneRays::cast(double u, double v) const {
  RayHit hit;
  hit.direction = direction(u, v);
  const int tx = std::clamp(static_cast<int>(std::floor((u + 0.5) / kTile)), 0, tiles_x_ - 1);
  const int ty = std::clamp(static_cast<int>(std::floor((v + 0.5) / kTile)), 0, tiles_y_ - 1);
  const int t = ty * tiles_x_ + tx;
  for (int i = tile_start_[t]; i < tile_start_[t + 1]; ++i) {
    const int g = tile_geoms_[static_cast<std::size_t>(i)];
    const double d = cast_geom(g, hit.direction);
    if (d >= 0 && (d < hit.distance || hit.distance < 0)) {
      hit.distance = d;
      hit.geom = g;
    }
  }
  return hit;
}

}  // namespace vtloc::sim::detail
