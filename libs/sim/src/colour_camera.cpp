#include "vtloc/sim/colour_camera.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "scene_rays.h"
#include "world_impl.h"

namespace vtloc::sim {

void validate(const ColourCameraConfig& c) {
  const CameraIntrinsics& k = c.intrinsics;
  const auto fail = [](const std::string& what) {
    throw std::invalid_argument("colour camera: " + what);
  };
  if (k.width <= 0 || k.height <= 0 || k.width > 8192 || k.height > 8192) {
    fail("width and height must be in 1..8192");
  }
  if (!(k.fx > 0) || !(k.fy > 0) || !std::isfinite(k.fx) || !std::isfinite(k.fy) ||
      !std::isfinite(k.cx) || !std::isfinite(k.cy)) {
    fail("fx, fy must be finite and > 0, cx, cy finite");
  }
  if (c.supersample < 1 || c.supersample > 4) fail("supersample must be in 1..4");
  if (!(c.ambient >= 0 && c.ambient <= 1)) fail("ambient must be in [0, 1]");
  if (!(c.noise_sigma >= 0) || !std::isfinite(c.noise_sigma)) fail("noise_sigma must be >= 0");
  if (!(c.max_range > 0)) fail("max_range must be > 0");
  if (!c.pose.position.allFinite() || std::abs(c.pose.orientation.norm() - 1.0) > 1e-6) {
    fail("pose must be finite with a unit quaternion");
  }
}

namespace {

// The outward normal of geom g at world point p: analytic for MuJoCo's primitives.
std::optional<Eigen::Vector3d> primitive_normal(const mjModel* m, const mjData* d, int g,
                                                const Eigen::Vector3d& p) {
  const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> rot(d->geom_xmat + 9 * g);
  const Eigen::Vector3d centre(d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1],
                               d->geom_xpos[3 * g + 2]);
  const Eigen::Vector3d local = rot.transpose() * (p - centre);
  const mjtNum* size = m->geom_size + 3 * g;
  Eigen::Vector3d n;
  switch (m->geom_type[g]) {
    case mjGEOM_PLANE:
      n = Eigen::Vector3d::UnitZ();
      break;
    case mjGEOM_SPHERE:
      n = local;
      break;
    case mjGEOM_ELLIPSOID:
      n = {local.x() / (size[0] * size[0]), local.y() / (size[1] * size[1]),
           local.z() / (size[2] * size[2])};
      break;
    case mjGEOM_CAPSULE:
      n = local - Eigen::Vector3d(0, 0, std::clamp(local.z(), -size[1], size[1]));
      break;
    case mjGEOM_CYLINDER: {
      const double radial = std::hypot(local.x(), local.y()) / size[0];
      n = std::abs(local.z()) / size[1] > radial ? Eigen::Vector3d(0, 0, local.z())
                                                 : Eigen::Vector3d(local.x(), local.y(), 0);
      break;
    }
    case mjGEOM_BOX: {
      int axis = 0;
      double best = -1;
      for (int i = 0; i < 3; ++i) {
        const double r = std::abs(local[i]) / size[i];
        if (r > best) best = r, axis = i;
      }
      n = Eigen::Vector3d::Zero();
      n[axis] = local[axis] < 0 ? -1.0 : 1.0;
      break;
    }
    default:
      return std::nullopt;
  }
  if (n.norm() < 1e-12) return std::nullopt;
  return (rot * n).normalized();
}

}  // namespace

// Only what rays read: the geoms' poses (mj_rayMesh and mju_rayGeom read nothing else of mjData).
struct SceneSnapshot::Impl {
  const World::Impl* world = nullptr;
  std::uint64_t world_id = 0;
  mjData* data = nullptr;
  Pose object_pose;
  ~Impl() {
    if (data) mj_deleteData(data);
  }
};

SceneSnapshot::SceneSnapshot(const World& world) : impl_(std::make_unique<Impl>()) {
  impl_->world = &world.impl();
  impl_->world_id = world.impl().id;
  impl_->data = mj_makeData(world.impl().model);
  if (!impl_->data) throw std::runtime_error("scene snapshot: MuJoCo could not allocate its data");
  update(world);
}

SceneSnapshot::~SceneSnapshot() = default;

void SceneSnapshot::update(const World& world) {
  const World::Impl& w = world.impl();
  if (&w != impl_->world)
    throw std::invalid_argument("scene snapshot: not the world it was made of");
  const int n = w.model->ngeom;
  std::copy_n(w.data->geom_xpos, 3 * n, impl_->data->geom_xpos);
  std::copy_n(w.data->geom_xmat, 9 * n, impl_->data->geom_xmat);
  impl_->data->time = w.data->time;
  impl_->object_pose = w.object_pose_now();
}

double SceneSnapshot::time() const { return impl_->data->time; }

bool SceneSnapshot::of(const World& world) const {
  return &world.impl() == impl_->world && world.impl().id == impl_->world_id;
}

ColourCamera::ColourCamera(ColourCameraConfig config, std::uint64_t seed)
    : config_(std::move(config)), rng_(seed) {
  validate(config_);
}

RgbdImage ColourCamera::capture(const World& world) {
  if (scratch_ && scratch_->of(world)) {
    scratch_->update(world);
  } else {
    scratch_ = std::make_unique<SceneSnapshot>(world);
  }
  return capture(*scratch_);
}

RgbdImage ColourCamera::capture(const SceneSnapshot& scene) {
  const World::Impl& w = *scene.impl().world;
  const mjModel* m = w.model;
  const mjData* d = scene.impl().data;
  const ColourCameraConfig& c = config_;
  const CameraIntrinsics& k = c.intrinsics;
  const Eigen::Vector3d eye = w.to_world(c.pose.position);
  const detail::SceneRays rays(m, d, w.ray_groups, k, eye,
                               w.root_in_world.orientation * c.pose.orientation);
  const Pose object_from_root = scene.impl().object_pose.inverse();
  const Eigen::Vector3d up = w.root_in_world.orientation * Eigen::Vector3d::UnitZ();

  // Normal of a surface without an analytic one (meshes): from two neighbouring rays on it.
  const auto mesh_normal = [&](int g, double u, double v,
                               const Eigen::Vector3d& p) -> std::optional<Eigen::Vector3d> {
    Eigen::Vector3d q[2];
    for (int axis = 0; axis < 2; ++axis) {
      bool found = false;
      for (const double step : {0.5, -0.5}) {
        const Eigen::Vector3d dir =
            rays.direction(u + (axis == 0 ? step : 0.0), v + (axis == 1 ? step : 0.0));
        const double t = rays.cast_geom(g, dir);
        if (t < 0) continue;
        q[axis] = (eye + t * dir - p) * step;  // oriented as +u, +v
        found = true;
        break;
      }
      if (!found) return std::nullopt;
    }
    const Eigen::Vector3d n = q[0].cross(q[1]);
    if (n.norm() < 1e-15) return std::nullopt;
    return n.normalized();
  };

  const auto sample = [&](double u, double v, detail::RayHit& hit) -> Eigen::Vector3d {
    hit = rays.cast(u, v);
    if (hit.geom < 0 || hit.distance > c.max_range) {
      return {double(c.background[0]), double(c.background[1]), double(c.background[2])};
    }
    const Eigen::Vector3d p = eye + hit.distance * hit.direction;
    Eigen::Vector3d base;
    std::optional<double> grey;
    if (hit.geom == w.object_geom && texture_)
      grey = texture_(object_from_root.transform(w.to_root(p.data())));
    if (grey) {
      base.setConstant(255.0 * std::clamp(*grey, 0.0, 1.0));
    } else {
      const int material = m->geom_matid[hit.geom];
      const float* rgba = material >= 0 ? m->mat_rgba + 4 * material : m->geom_rgba + 4 * hit.geom;
      base = 255.0 * Eigen::Vector3d(rgba[0], rgba[1], rgba[2]);
    }
    std::optional<Eigen::Vector3d> n = primitive_normal(m, d, hit.geom, p);
    if (!n) n = mesh_normal(hit.geom, u, v, p);
    double light = 1.0;
    if (n) {
      if (n->dot(hit.direction) > 0) *n = -*n;  // the side the camera sees
      light = c.ambient +
              (1.0 - c.ambient) * (0.6 * -n->dot(hit.direction) + 0.4 * std::max(0.0, n->dot(up)));
    }
    return light * base;
  };

  RgbdImage image;
  image.time = d->time;
  image.width = k.width;
  image.height = k.height;
  const std::size_t pixels = static_cast<std::size_t>(k.width) * k.height;
  std::vector<float> linear(3 * pixels);
  image.depth.assign(pixels, 0.0f);
  const int s = c.supersample;
  tbb::parallel_for(0, k.height, [&](int v) {
    for (int u = 0; u < k.width; ++u) {
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      detail::RayHit hit, centre;
      for (int j = 0; j < s; ++j) {
        for (int i = 0; i < s; ++i) {
          sum += sample(u + (i + 0.5) / s - 0.5, v + (j + 0.5) / s - 0.5, hit);
          if (2 * i + 1 == s && 2 * j + 1 == s) centre = hit;  // odd s: a sample at the centre
        }
      }
      sum /= double(s * s);
      if (s % 2 == 0) centre = rays.cast(u, v);
      if (centre.geom >= 0 && centre.distance <= c.max_range) {
        const Eigen::Vector3d ray_cam((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0);
        image.depth[static_cast<std::size_t>(v) * k.width + u] =
            static_cast<float>(centre.distance / ray_cam.norm());
      }
      const std::size_t at = 3 * (static_cast<std::size_t>(v) * k.width + u);
      for (int ch = 0; ch < 3; ++ch) linear[at + ch] = static_cast<float>(sum[ch]);
    }
  });
  // Noise after the parallel pass, in pixel order: the same image whatever the threads.
  image.rgb.resize(3 * pixels);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (std::size_t i = 0; i < linear.size(); ++i) {
    double value = linear[i];
    if (c.noise_sigma > 0) value += c.noise_sigma * normal(rng_);
    image.rgb[i] = static_cast<std::uint8_t>(std::clamp(std::lround(value), 0L, 255L));
  }
  return image;
}

}  // namespace vtloc::sim
