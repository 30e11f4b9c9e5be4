#include "vtloc/sim/depth_camera.h"

#include <cmath>
#include <stdexcept>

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

Pose look_at(const Vector3& eye, const Vector3& target) {
  const Vector3 forward = target - eye;
  if (forward.norm() < 1e-9) throw std::invalid_argument("look_at: eye and target coincide");
  const Vector3 z = forward.normalized();
  Vector3 x = z.cross(Vector3::UnitZ());  // image x (right) is horizontal
  if (x.norm() < 1e-9) throw std::invalid_argument("look_at: viewing direction is vertical");
  x.normalize();
  const Vector3 y = z.cross(x);  // image y points down
  Eigen::Matrix3d r;
  r.col(0) = x;
  r.col(1) = y;
  r.col(2) = z;
  Pose p;
  p.position = eye;
  p.orientation = Eigen::Quaterniond(r).normalized();
  return p;
}

DepthCamera::DepthCamera(DepthCameraConfig config, std::uint64_t seed)
    : config_(std::move(config)), rng_(seed) {
  const CameraIntrinsics& k = config_.intrinsics;
  if (k.width <= 0 || k.height <= 0 || !(k.fx > 0) || !(k.fy > 0)) {
    throw std::invalid_argument("depth camera: intrinsics need width, height, fx, fy > 0");
  }
  if (config_.noise_sigma < 0 || config_.outlier_fraction < 0 || config_.outlier_fraction > 1) {
    throw std::invalid_argument("depth camera: noise_sigma >= 0 and outlier_fraction in [0, 1]");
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
  std::normal_distribution<double> noise(0.0, config_.noise_sigma);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const mjtNum eye[3] = {eye_world.x(), eye_world.y(), eye_world.z()};
  for (int v = 0; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) {
      const Vector3 ray_cam((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0);
      const Vector3 dir = (cam_to_world * ray_cam).normalized();
      const mjtNum vec[3] = {dir.x(), dir.y(), dir.z()};
      int geom = -1;
      const mjtNum dist = mj_ray(m, d, eye, vec, w.ray_groups.data(), 1, -1, &geom);
      if (dist < 0 || dist > config_.max_range || geom < 0) continue;
      const int pixel = v * k.width + u;
      // Depth along the optical axis: the ray's length times the cosine to the axis.
      frame.depth[pixel] = static_cast<float>(dist / ray_cam.norm());
      PixelLabel label = PixelLabel::scene;
      if (geom == w.object_geom) {
        label = PixelLabel::object;
      } else if (m->body_rootid[m->geom_bodyid[geom]] == m->body_rootid[hand_root] &&
                 m->geom_bodyid[geom] != 0) {
        label = PixelLabel::hand;
      }
      frame.labels[pixel] = label;
      if (label != PixelLabel::object) continue;
      double range = dist;
      if (config_.outlier_fraction > 0 && unit(rng_) < config_.outlier_fraction) {
        range += (2.0 * unit(rng_) - 1.0) * config_.outlier_range;
      }
      Vector3 p = w.world_in_root.transform(eye_world + range * dir);
      if (config_.noise_sigma > 0) p += Vector3(noise(rng_), noise(rng_), noise(rng_));
      frame.object_points.points.push_back(p);
      frame.object_pixels.push_back(pixel);
    }
  }
  return frame;
}

}  // namespace vtloc::sim
