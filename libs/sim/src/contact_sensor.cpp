#include "vtloc/sim/contact_sensor.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "world_impl.h"

namespace vtloc::sim {

// A second mjData of the same model, used only for forward kinematics at the encoder readings.
struct ContactSensor::Kinematics {
  const mjModel* model = nullptr;
  mjData* data = nullptr;
  ~Kinematics() {
    if (data) mj_deleteData(data);
  }
};

namespace {
HandJoints add(const HandJoints& a, const HandJoints& b) {
  HandJoints s = a;
  s.wrist += b.wrist;
  s.yaw += b.yaw;
  for (std::size_t f = 0; f < kFingerCount; ++f) {
    for (int l = 0; l < 2; ++l) s.flexion[f][l] += b.flexion[f][l];
  }
  return s;
}

Eigen::Matrix3d rotation_of(const mjtNum* xmat) {
  Eigen::Matrix3d r;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r(i, j) = xmat[3 * i + j];
  }
  return r;
}

/// `count` directions spread evenly over the sphere (a Fibonacci lattice).
std::vector<Vector3> even_directions(int count) {
  std::vector<Vector3> d;
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < count; ++i) {
    const double z = 1.0 - (2.0 * i + 1.0) / count;
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    d.emplace_back(r * std::cos(golden * i), r * std::sin(golden * i), z);
  }
  return d;
}

const Vector3& nearest(const std::vector<Vector3>& directions, const Vector3& d) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < directions.size(); ++i) {
    if (directions[i].dot(d) > directions[best].dot(d)) best = i;
  }
  return directions[best];
}
}  // namespace

ContactSensor::ContactSensor(const World& world, ContactSensorConfig config)
    : config_(std::move(config)), kin_(std::make_unique<Kinematics>()), rng_(config_.seed) {
  const auto& c = config_;
  if (c.distance_threshold < 0 || c.taxel_pitch < 0 || c.noise < 0 || c.force_threshold < 0 ||
      !(c.miss_probability >= 0 && c.miss_probability <= 1) ||
      !(c.spurious_probability >= 0 && c.spurious_probability <= 1)) {
    throw std::invalid_argument(
        "contact sensor: distance_threshold, taxel_pitch, noise, force_threshold >= 0 and "
        "miss_probability, spurious_probability in [0, 1]");
  }
  kin_->model = world.impl().model;
  kin_->data = mj_makeData(kin_->model);
  if (c.taxel_pitch > 0) {
    const double radius = world.scenario().hand.geometry.tip_radius;
    const double area = 4.0 * std::numbers::pi * radius * radius;
    taxels_ = even_directions(
        std::max(4, static_cast<int>(std::lround(area / (c.taxel_pitch * c.taxel_pitch)))));
  }
}

ContactSensor::~ContactSensor() = default;

HandJoints ContactSensor::encoders(const World& world) const {
  return add(world.hand_joints(), config_.encoder_offset);
}

std::array<Vector3, kFingerCount> ContactSensor::kinematic_fingertips(const World& world,
                                                                      const HandJoints& encoders) {
  const World::Impl& w = world.impl();
  if (w.model != kin_->model) throw std::logic_error("contact sensor: used with another world");
  w.write_joints(kin_->data, encoders);
  mj_kinematics(kin_->model, kin_->data);
  std::array<Vector3, kFingerCount> tips;
  for (std::size_t f = 0; f < kFingerCount; ++f) {
    tips[f] = w.to_root(kin_->data->geom_xpos + 3 * w.tip_geom[f]);
  }
  return tips;
}

Contacts ContactSensor::read(const World& world, const HandJoints& encoders) {
  const World::Impl& w = world.impl();
  const mjData* d = w.data;
  Contacts out;
  out.time = d->time;
  // Deepest contact of each fingertip with the object that presses hard enough to be felt.
  std::array<int, kFingerCount> best{-1, -1, -1, -1};
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    if (c.dist > config_.distance_threshold) continue;
    int other = -1;
    if (w.is_object_collision_geom(c.geom1)) other = c.geom2;
    if (w.is_object_collision_geom(c.geom2)) other = c.geom1;
    if (other < 0) continue;
    if (config_.force_threshold > 0) {
      mjtNum force[6];
      mj_contactForce(w.model, d, i, force);
      if (force[0] < config_.force_threshold) continue;
    }
    for (std::size_t f = 0; f < kFingerCount; ++f) {
      if (w.tip_geom[f] != other) continue;
      if (best[f] < 0 || c.dist < d->contact[best[f]].dist) best[f] = i;
    }
  }
  // The skin's draws, in a fixed order per reading so that a run is reproducible.
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::array<bool, kFingerCount> missed{}, spurious{};
  std::array<std::size_t, kFingerCount> spurious_taxel{};
  const bool skin = config_.miss_probability > 0 || config_.spurious_probability > 0;
  for (std::size_t f = 0; f < kFingerCount && skin; ++f) {
    const double u = unit(rng_);
    if (best[f] >= 0) {
      missed[f] = u < config_.miss_probability;
    } else {
      spurious[f] = u < config_.spurious_probability;
      const std::size_t n = taxels_.empty() ? 1 : taxels_.size();
      spurious_taxel[f] = std::min(n - 1, static_cast<std::size_t>(unit(rng_) * n));
    }
  }
  bool any = false;
  for (std::size_t f = 0; f < kFingerCount; ++f)
    any = any || (best[f] >= 0 && !missed[f]) || spurious[f];
  if (!any) return out;

  const int radius_geom = w.tip_geom[0];
  const double radius = w.model->geom_size[3 * radius_geom];
  const auto tips = kinematic_fingertips(world, encoders);
  const Eigen::Matrix3d root_from_world = w.world_in_root.orientation.toRotationMatrix();
  for (std::size_t f = 0; f < kFingerCount; ++f) {
    const auto finger = static_cast<Finger>(f);
    if (finger == Finger::thumb && !config_.include_thumb) continue;
    if ((best[f] < 0 || missed[f]) && !spurious[f]) continue;
    const int g = w.tip_geom[f];
    const Eigen::Matrix3d r_kin = root_from_world * rotation_of(kin_->data->geom_xmat + 9 * g);
    FingertipContact fc;
    fc.finger = finger;
    fc.tip_centre = tips[f];
    if (best[f] >= 0) {
      const mjContact& c = d->contact[best[f]];
      // The contact frame's first row is the normal, pointing from geom1 to geom2.
      Vector3 normal = w.direction_to_root(c.frame);
      if (!w.is_object_collision_geom(c.geom1))
        normal = -normal;  // make it point from the object to the tip
      const Eigen::Matrix3d r_true = root_from_world * rotation_of(d->geom_xmat + 9 * g);
      Vector3 towards_object_local = r_true.transpose() * (-normal);
      if (!taxels_.empty()) towards_object_local = nearest(taxels_, towards_object_local);
      fc.point = tips[f] + radius * (r_kin * towards_object_local);
      fc.true_point = w.to_root(c.pos);
      fc.true_normal = normal;
    } else {
      // A spurious reading: a taxel of a free fingertip; no true contact behind it.
      const Vector3 local = taxels_.empty() ? Vector3(-1, 0, 0) : taxels_[spurious_taxel[f]];
      fc.point = tips[f] + radius * (r_kin * local);
      fc.true_point = Vector3::Constant(std::numeric_limits<double>::quiet_NaN());
      fc.true_normal = Vector3::Zero();
    }
    if (config_.noise > 0) {
      for (int i = 0; i < 3; ++i) fc.point[i] += config_.noise * normal(rng_);
    }
    out.fingertips.push_back(fc);
  }
  return out;
}

}  // namespace vtloc::sim
