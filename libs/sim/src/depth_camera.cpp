#include "vtloc/sim/depth_camera.h"

#include <tbb/parallel_for.h>

#include <cmath>
#include <stdexcept>

#include "scene_rays.h"
#include "world_impl.h"

namespace vtloc::sim {

CameraIntrinsics CameraIntrinsics::from_fov(int width, int height, double fov_y) {
  if (width <= 0 || height <= 0 || !(fov_y > 0.0 && fov_y < 3.0)) {
    throw std::invalid_argument("camera: width, height must be > 0 and fov_y in (0, 3) rad");
  }
  CameraIntrinsics k;
  k.width = width;
  k.height = height;
  k.fy = 0.5 * height / std::tan(0.5 * fov_y);
  k.fx = k.fy;
  k.cx = 0.5 * (width - 1);
  k.cy = 0.5 * (height - 1);
  return k;
}

DepthCamera::DepthCamera(DepthCameraConfig config, std::uint64_t seed)
    : config_(std::move(config)), rng_(seed) {
  const CameraIntrinsics& k = config_.intrinsics;
  if (k.width <= 0 || k.height <= 0 || !(k.fx > 0) || !(k.fy > 0)) {
    throw std::invalid_argument("depth camera: intrinsics need width, height, fx, fy > 0");
  }
  const auto& c = config_;
  if (c.noise_sigma < 0 || c.outlier_fraction < 0 || c.outlier_fraction > 1) {
    throw std::invalid_argument("depth camera: noise_sigma >= 0 and outlier_fraction in [0, 1]");
  }
  if (c.axial_noise_base < 0 || c.axial_noise_quadratic < 0 || c.lateral_noise_px < 0 ||
      c.depth_step < 0 || !(c.flying_pixels >= 0 && c.flying_pixels <= 1) || !(c.edge_jump > 0) ||
      !(c.holes >= 0 && c.holes <= 1)) {
    throw std::invalid_argument(
        "depth camera: axial and lateral noise, depth_step >= 0, edge_jump > 0, flying_pixels "
        "and holes in [0, 1]");
  }
}

DepthFrame DepthCamera::capture(const World& world) {
  const World::Impl& w = world.impl();
  const mjModel* m = w.model;
  const mjData* d = w.data;
  const CameraIntrinsics& k = config_.intrinsics;
  const Pose& cam = config_.pose;
  const Vector3 eye_world = w.to_world(cam.position);
  const Eigen::Quaterniond cam_to_world = w.root_in_world.orientation * cam.orientation;
  const int hand_root = mj_name2id(m, mjOBJ_BODY, "wrist");

  DepthFrame frame;
  frame.time = d->time;
  frame.object_points.time = d->time;
  frame.width = k.width;
  frame.height = k.height;
  frame.depth.assign(static_cast<std::size_t>(k.width) * k.height, 0.0f);
  frame.labels.assign(frame.depth.size(), PixelLabel::none);
  // The true depth image first: the sensor's errors at edges need the neighbours' depths.
  const detail::SceneRays rays(m, d, w.ray_groups, k, eye_world, cam_to_world);
  tbb::parallel_for(0, k.height, [&](int v) {
    for (int u = 0; u < k.width; ++u) {
      const detail::RayHit hit = rays.cast(u, v);
      if (hit.distance < 0 || hit.distance > config_.max_range || hit.geom < 0) continue;
      const int pixel = v * k.width + u;
      const Vector3 ray_cam((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0);
      // Depth along the optical axis: the ray's length times the cosine to the axis.
      frame.depth[pixel] = static_cast<float>(hit.distance / ray_cam.norm());
      PixelLabel label = PixelLabel::scene;
      if (hit.geom == w.object_geom) {
        label = PixelLabel::object;
      } else if (m->body_rootid[m->geom_bodyid[hit.geom]] == m->body_rootid[hand_root] &&
                 m->geom_bodyid[hit.geom] != 0) {
        label = PixelLabel::hand;
      }
      frame.labels[pixel] = label;
    }
  });

  const auto& c = config_;
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const Pose believed = cam * c.extrinsics_error;  // optical frame -> root, as the robot thinks
  const std::vector<float> true_depth = frame.depth;
  const bool axial = c.axial_noise_base > 0 || c.axial_noise_quadratic > 0;
  for (int v = 0; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) {
      const int pixel = v * k.width + u;
      if (frame.labels[pixel] != PixelLabel::object) continue;
      double z = true_depth[pixel];
      if (c.holes > 0 && unit(rng_) < c.holes) {
        frame.depth[pixel] = 0.0f;
        continue;
      }
      if (c.flying_pixels > 0) {
        // The neighbour across the largest depth jump, if it is an edge.
        double jump = 0.0, other = z;
        const int du[4] = {1, -1, 0, 0}, dv[4] = {0, 0, 1, -1};
        for (int n = 0; n < 4; ++n) {
          const int uu = u + du[n], vv = v + dv[n];
          if (uu < 0 || vv < 0 || uu >= k.width || vv >= k.height) continue;
          const double zn = true_depth[vv * k.width + uu];
          if (zn > 0 && std::abs(zn - z) > jump) {
            jump = std::abs(zn - z);
            other = zn;
          }
        }
        if (jump > c.edge_jump && unit(rng_) < c.flying_pixels) z += unit(rng_) * (other - z);
      }
      if (axial) {
        const double dz = z - c.axial_noise_reference;
        z += (c.axial_noise_base + c.axial_noise_quadratic * dz * dz) * normal(rng_);
      }
      double pu = u, pv = v;
      if (c.lateral_noise_px > 0) {
        pu += c.lateral_noise_px * normal(rng_);
        pv += c.lateral_noise_px * normal(rng_);
      }
      if (c.depth_step > 0) {
        const double step = c.depth_step * z * z;
        z = step * std::round(z / step);
      }
      if (!(z > 0)) continue;
      frame.depth[pixel] = static_cast<float>(z);
      const Vector3 ray_cam((pu - k.cx) / k.fx, (pv - k.cy) / k.fy, 1.0);
      double range = z * ray_cam.norm();
      if (c.outlier_fraction > 0 && unit(rng_) < c.outlier_fraction) {
        range += (2.0 * unit(rng_) - 1.0) * c.outlier_range;
      }
      Vector3 p = believed.transform(range * ray_cam.normalized());
      if (c.noise_sigma > 0) p += c.noise_sigma * Vector3(normal(rng_), normal(rng_), normal(rng_));
      frame.object_points.points.push_back(p);
      frame.object_pixels.push_back(pixel);
    }
  }
  return frame;
}

}  // namespace vtloc::sim
