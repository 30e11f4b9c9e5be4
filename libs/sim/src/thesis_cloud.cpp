#include "vtloc/sim/thesis_cloud.h"

#include <algorithm>
#include <stdexcept>

#include "world_impl.h"

namespace vtloc::sim {

ThesisCloud::ThesisCloud(ThesisCloudConfig config, std::uint64_t seed)
    : config_(std::move(config)), rng_(seed) {
  if (config_.points <= 0 || config_.noise_sigma < 0 || !(config_.period > 0)) {
    throw std::invalid_argument("thesis cloud: points > 0, noise_sigma >= 0 and period > 0");
  }
}

PointCloud ThesisCloud::sample(const World& world) {
  const World::Impl& w = world.impl();
  const geometry::TriangleMesh& mesh = w.scenario.object.mesh;
  const Pose pose = w.object_pose_now();
  // Faces whose outward normal points towards the observer, with their areas for sampling.
  std::vector<std::array<Vector3, 3>> faces;
  std::vector<double> cumulative;
  double total = 0.0;
  for (const auto& f : mesh.faces) {
    const std::array<Vector3, 3> t = {pose.transform(mesh.vertices[f[0]]),
                                      pose.transform(mesh.vertices[f[1]]),
                                      pose.transform(mesh.vertices[f[2]])};
    const Vector3 n = (t[1] - t[0]).cross(t[2] - t[0]);
    const Vector3 centroid = (t[0] + t[1] + t[2]) / 3.0;
    if (n.dot(config_.observer - centroid) <= 0.0) continue;
    total += 0.5 * n.norm();
    faces.push_back(t);
    cumulative.push_back(total);
  }
  PointCloud cloud;
  cloud.time = w.data->time;
  if (faces.empty() || total <= 0.0) return cloud;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, config_.noise_sigma);
  const Vector3 eye_world = w.to_world(config_.observer);
  const mjtNum eye[3] = {eye_world.x(), eye_world.y(), eye_world.z()};
  // With the occlusion test some samples are rejected; bound the attempts.
  const int max_attempts = 20 * config_.points;
  for (int attempt = 0;
       attempt < max_attempts && static_cast<int>(cloud.points.size()) < config_.points;
       ++attempt) {
    const double pick = unit(rng_) * total;
    const std::size_t i = std::min<std::size_t>(
        std::lower_bound(cumulative.begin(), cumulative.end(), pick) - cumulative.begin(),
        faces.size() - 1);
    double a = unit(rng_), b = unit(rng_);
    if (a + b > 1.0) {  // fold the square onto the triangle: uniform barycentric coordinates
      a = 1.0 - a;
      b = 1.0 - b;
    }
    const auto& t = faces[i];
    const Vector3 p = t[0] + a * (t[1] - t[0]) + b * (t[2] - t[0]);
    if (config_.occlusion_test) {
      const Vector3 target = w.to_world(p);
      const Vector3 dir = (target - eye_world).normalized();
      const mjtNum vec[3] = {dir.x(), dir.y(), dir.z()};
      int geom = -1;
      const mjtNum dist = mj_ray(w.model, w.data, eye, vec, w.ray_groups.data(), 1, -1, &geom);
      if (dist >= 0 && geom != w.object_geom && dist < (target - eye_world).norm() - 1e-4) continue;
    }
    cloud.points.push_back(p + Vector3(noise(rng_), noise(rng_), noise(rng_)));
  }
  return cloud;
}

bool ThesisCloud::poll(const World& world, PointCloud& out) {
  const double now = world.time();
  if (last_time_ >= 0.0 && now < last_time_ + config_.period - 1e-9) return false;
  last_time_ = now;
  out = sample(world);
  return true;
}

}  // namespace vtloc::sim
