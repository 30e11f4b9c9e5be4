#include "vtloc/sim/contact_sensor.h"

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
}  // namespace

ContactSensor::ContactSensor(const World& world, ContactSensorConfig config)
    : config_(std::move(config)), kin_(std::make_unique<Kinematics>()) {
  if (config_.distance_threshold < 0) {
    throw std::invalid_argument("contact sensor: distance_threshold must be >= 0");
  }
  kin_->model = world.impl().model;
  kin_->data = mj_makeData(kin_->model);
}

ContactSensor::~ContactSensor() = default;

HandJoints ContactSensor::encoders(const World& world) const {
  return add(world.hand_joints(), config_.encoder_offset);
}

std::array<Vector3, kFingerCount> ContactSensor::kinematic_fingertips(const World& world) {
  const World::Impl& w = world.impl();
  if (w.model != kin_->model) throw std::logic_error("contact sensor: used with another world");
  w.write_joints(kin_->data, encoders(world));
  mj_kinematics(kin_->model, kin_->data);
  std::array<Vector3, kFingerCount> tips;
  for (std::size_t f = 0; f < kFingerCount; ++f) {
    tips[f] = w.to_root(kin_->data->geom_xpos + 3 * w.tip_geom[f]);
  }
  return tips;
}

Contacts ContactSensor::read(const World& world) {
  const World::Impl& w = world.impl();
  const mjData* d = w.data;
  Contacts out;
  out.time = d->time;
  // Deepest contact of each fingertip with the object.
  std::array<int, kFingerCount> best{-1, -1, -1, -1};
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    if (c.dist > config_.distance_threshold) continue;
    int other = -1;
    if (w.is_object_collision_geom(c.geom1)) other = c.geom2;
    if (w.is_object_collision_geom(c.geom2)) other = c.geom1;
    if (other < 0) continue;
    for (std::size_t f = 0; f < kFingerCount; ++f) {
      if (w.tip_geom[f] != other) continue;
      if (best[f] < 0 || c.dist < d->contact[best[f]].dist) best[f] = i;
    }
  }
  bool any = false;
  for (int b : best) any = any || b >= 0;
  if (!any) return out;

  const int radius_geom = w.tip_geom[0];
  const double radius = w.model->geom_size[3 * radius_geom];
  const auto tips = kinematic_fingertips(world);
  for (std::size_t f = 0; f < kFingerCount; ++f) {
    if (best[f] < 0) continue;
    const auto finger = static_cast<Finger>(f);
    if (finger == Finger::thumb && !config_.include_thumb) continue;
    const mjContact& c = d->contact[best[f]];
    // The contact frame's first row is the normal, pointing from geom1 to geom2.
    Vector3 normal = w.direction_to_root(c.frame);
    if (!w.is_object_collision_geom(c.geom1))
      normal = -normal;  // make it point from the object to the tip
    const int g = w.tip_geom[f];
    const Eigen::Matrix3d r_true =
        w.world_in_root.orientation.toRotationMatrix() * rotation_of(d->geom_xmat + 9 * g);
    const Eigen::Matrix3d r_kin =
        w.world_in_root.orientation.toRotationMatrix() * rotation_of(kin_->data->geom_xmat + 9 * g);
    const Vector3 towards_object_local = r_true.transpose() * (-normal);
    FingertipContact fc;
    fc.finger = finger;
    fc.tip_centre = tips[f];
    fc.point = tips[f] + radius * (r_kin * towards_object_local);
    fc.true_point = w.to_root(c.pos);
    fc.true_normal = normal;
    out.fingertips.push_back(fc);
  }
  return out;
}

}  // namespace vtloc::sim
