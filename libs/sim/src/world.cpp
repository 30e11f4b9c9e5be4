#include "vtloc/sim/world.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <memory>
#include <mutex>
#include <stdexcept>

#include "frames.h"
#include "mjcf_builder.h"
#include "world_impl.h"

namespace vtloc::sim {

namespace {

// mj_loadXML keeps global parser state, so loading is serialised.
std::mutex& load_mutex() {
  static std::mutex m;
  return m;
}

mjModel* compile(const std::string& xml) {
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = "vtloc_world.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0) {
    throw std::runtime_error("sim: cannot create the MuJoCo virtual file for the model");
  }
  const int index = mj_findFileVFS(vfs.get(), name);
  std::memcpy(vfs->filedata[index], xml.data(), xml.size());
  char error[1000] = "";
  mjModel* model = nullptr;
  {
    std::lock_guard lock(load_mutex());
    model = mj_loadXML(name, vfs.get(), error, sizeof(error));
    mj_freeLastXML();  // the parsed XML is not needed once compiled
  }
  mj_deleteVFS(vfs.get());
  if (!model) throw std::runtime_error(std::string("sim: MuJoCo rejected the model: ") + error);
  return model;
}

int require_id(const mjModel* m, mjtObj type, const std::string& name) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) throw std::logic_error("sim: generated model lacks '" + name + "'");
  return id;
}

}  // namespace

World::Impl::~Impl() {
  if (data) mj_deleteData(data);
  if (model) mj_deleteModel(model);
}

HandJoints World::Impl::read_joints(const mjData* d) const {
  HandJoints j;
  for (int i = 0; i < 3; ++i) j.wrist[i] = d->qpos[wrist_qpos[i]];
  j.yaw = d->qpos[wrist_qpos[3]];
  for (std::size_t f = 0; f < kFingerCount; ++f) {
    for (int l = 0; l < 2; ++l) j.flexion[f][l] = d->qpos[finger_qpos[f][l]];
  }
  return j;
}

void World::Impl::write_joints(mjData* d, const HandJoints& j) const {
  for (int i = 0; i < 3; ++i) d->qpos[wrist_qpos[i]] = j.wrist[i];
  d->qpos[wrist_qpos[3]] = j.yaw;
  for (std::size_t f = 0; f < kFingerCount; ++f) {
    for (int l = 0; l < 2; ++l) d->qpos[finger_qpos[f][l]] = j.flexion[f][l];
  }
}

Pose World::Impl::object_pose_now() const {
  const mjtNum* q = data->qpos + object_qpos;
  Pose world;
  world.position = {q[0], q[1], q[2]};
  world.orientation = Eigen::Quaterniond(q[3], q[4], q[5], q[6]).normalized();
  return detail::compose(world_in_root, world);
}

World::World(Scenario scenario) : impl_(std::make_unique<Impl>()) {
  Impl& w = *impl_;
  static std::atomic<std::uint64_t> worlds{0};
  w.id = ++worlds;
  w.scenario = std::move(scenario);
  w.root_in_world = w.scenario.root_in_world;
  w.root_in_world.orientation.normalize();
  w.world_in_root = detail::inverse(w.root_in_world);
  w.xml = detail::build_mjcf(w.scenario);
  w.model = compile(w.xml);
  w.data = mj_makeData(w.model);
  const mjModel* m = w.model;

  w.object_body = require_id(m, mjOBJ_BODY, detail::kObjectBody);
  w.object_geom = require_id(m, mjOBJ_GEOM, detail::kObjectGeom);
  for (int k = 0;; ++k) {
    const int g = mj_name2id(m, mjOBJ_GEOM, (detail::kObjectPiece + std::to_string(k)).c_str());
    if (g < 0) break;
    w.object_collision_geoms.push_back(g);
  }
  if (w.object_collision_geoms.empty()) w.object_collision_geoms.push_back(w.object_geom);
  static_assert(detail::kPieceGroup < mjNGROUP);
  w.ray_groups.fill(1);
  w.ray_groups[detail::kPieceGroup] = 0;
  const int free_joint = require_id(m, mjOBJ_JOINT, "object_free");
  w.object_qpos = m->jnt_qposadr[free_joint];
  w.object_dof = m->jnt_dofadr[free_joint];
  const char* wrist_names[4] = {"wrist_x", "wrist_y", "wrist_z", "wrist_yaw"};
  for (int i = 0; i < 4; ++i) {
    const int j = require_id(m, mjOBJ_JOINT, wrist_names[i]);
    w.wrist_qpos[i] = m->jnt_qposadr[j];
    w.wrist_dof[i] = m->jnt_dofadr[j];
    w.hand_dofs.push_back(m->jnt_dofadr[j]);
  }
  for (Finger f : kAllFingers) {
    const auto fi = static_cast<std::size_t>(f);
    for (int l = 0; l < 2; ++l) {
      const int j = require_id(m, mjOBJ_JOINT, detail::joint_name(f, l));
      w.finger_qpos[fi][l] = m->jnt_qposadr[j];
      w.finger_dof[fi][l] = m->jnt_dofadr[j];
      w.hand_dofs.push_back(m->jnt_dofadr[j]);
    }
    w.tip_geom[fi] = require_id(m, mjOBJ_GEOM, detail::tip_geom_name(f));
  }
  w.first_actuator_pos = require_id(m, mjOBJ_ACTUATOR, "wrist_x_pos");

  const int table = require_id(m, mjOBJ_GEOM, detail::kTableGeom);
  for (int p = 0; p < m->npair; ++p) {
    if (m->pair_geom1[p] == table || m->pair_geom2[p] == table) w.table_pairs.push_back(p);
  }
  const TableConfig& t = w.scenario.table;
  if (t.friction_variation < 0 || !(t.friction_length > 0) || t.static_friction_ratio < 1 ||
      t.stick_speed < 0 || w.scenario.hand.reference_lag < 0 ||
      w.scenario.hand.tracking_error < 0 || !(w.scenario.hand.tracking_error_time > 0)) {
    throw std::invalid_argument(
        "sim: friction_variation >= 0, friction_length > 0, static_friction_ratio >= 1, "
        "stick_speed >= 0, reference_lag >= 0, tracking_error >= 0, tracking_error_time > 0");
  }
  w.friction_model = t.friction_variation > 0 || t.static_friction_ratio > 1;
  // Independent streams of the one world seed.
  w.friction_field =
      detail::FrictionField(t.friction_length, w.scenario.seed ^ 0x243f6a8885a308d3ULL);
  w.reference = std::make_unique<detail::ControllerReference>(
      w.scenario.hand, w.scenario.seed ^ 0x13198a2e03707344ULL);

  w.write_joints(w.data, w.scenario.hand.initial);
  w.command.position = w.scenario.hand.initial;
  w.reference->reset(w.command);
  mj_forward(w.model, w.data);
  if (w.scenario.record_ground_truth) w.ground_truth.push_back({0.0, w.object_pose_now()});
}

World::~World() = default;
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

const Scenario& World::scenario() const { return impl_->scenario; }
const std::string& World::mjcf() const { return impl_->xml; }
double World::time() const { return impl_->data->time; }
double World::timestep() const { return impl_->model->opt.timestep; }

void World::Impl::set_controls() {
  const HandCommand& c = reference->follow(command, model->opt.timestep);
  mjData* d = data;
  const int a = first_actuator_pos;
  for (int i = 0; i < 3; ++i) {
    d->ctrl[a + i] = c.position.wrist[i];
    d->ctrl[a + 4 + i] = c.wrist_velocity[i];
  }
  d->ctrl[a + 3] = c.position.yaw;
  d->ctrl[a + 7] = c.yaw_rate;
  for (std::size_t f = 0; f < kFingerCount; ++f) {
    for (int l = 0; l < 2; ++l)
      d->ctrl[a + 8 + 2 * static_cast<int>(f) + l] = c.position.flexion[f][l];
  }
}

void World::Impl::set_table_friction() {
  if (!friction_model) return;
  const TableConfig& t = scenario.table;
  const mjtNum* q = data->qpos + object_qpos;  // world frame
  const Vector3 local = Vector3(q[0], q[1], q[2]) - t.top_centre_world;
  double mu = t.friction *
              std::max(0.05, 1.0 + t.friction_variation * friction_field(local.x(), local.y()));
  const mjtNum* v = data->qvel + object_dof;
  if (std::hypot(v[0], v[1]) < t.stick_speed) mu *= t.static_friction_ratio;
  for (int p : table_pairs) {
    model->pair_friction[5 * p] = mu;
    model->pair_friction[5 * p + 1] = mu;
  }
}

double World::Impl::table_friction_now() const {
  return table_pairs.empty() ? 0.0 : model->pair_friction[5 * table_pairs.front()];
}

void World::step(int steps) {
  Impl& w = *impl_;
  mjData* d = w.data;
  for (int s = 0; s < steps; ++s) {
    w.set_controls();
    w.set_table_friction();
    // mj_step1 has already run for the current state (constructor or previous iteration), so
    // qfrc_bias is the exact gravity and Coriolis load of the hand now, and positions, contacts
    // and geom poses read between steps all describe the same state.
    if (w.scenario.hand.gravity_compensation) {
      for (int dof : w.hand_dofs) d->qfrc_applied[dof] = d->qfrc_bias[dof];
    }
    mj_step2(w.model, d);
    mj_step1(w.model, d);
    if (w.scenario.record_ground_truth) w.ground_truth.push_back({d->time, w.object_pose_now()});
  }
}

void World::run_until(double t) {
  const double dt = timestep();
  while (time() + 0.5 * dt < t) step();
}

void World::set_hand_command(const HandCommand& command) { impl_->command = command; }
const HandCommand& World::hand_command() const { return impl_->command; }
HandJoints World::hand_joints() const { return impl_->read_joints(impl_->data); }

HandJoints World::hand_joint_velocities() const {
  const Impl& w = *impl_;
  const mjtNum* v = w.data->qvel;
  HandJoints j;
  for (int i = 0; i < 3; ++i) j.wrist[i] = v[w.wrist_dof[i]];
  j.yaw = v[w.wrist_dof[3]];
  for (std::size_t f = 0; f < kFingerCount; ++f) {
    for (int l = 0; l < 2; ++l) j.flexion[f][l] = v[w.finger_dof[f][l]];
  }
  return j;
}

Vector3 World::fingertip_centre(Finger finger) const {
  const int g = impl_->tip_geom[static_cast<std::size_t>(finger)];
  return impl_->to_root(impl_->data->geom_xpos + 3 * g);
}

Pose World::object_pose() const { return impl_->object_pose_now(); }

bool World::object_on_table() const {
  const TableConfig& t = scenario().table;
  const Vector3 centre = root_in_world().transform(object_pose().position);
  const Vector3 d = centre - t.top_centre_world;
  return std::abs(d.x()) <= t.length / 2 && std::abs(d.y()) <= t.width / 2 && d.z() >= -0.05;
}

Vector3 World::object_linear_velocity() const {
  const mjtNum* v = impl_->data->qvel + impl_->object_dof;
  return impl_->direction_to_root(v);
}

Vector3 World::object_angular_velocity() const {
  // The free joint's angular velocity is in the body frame.
  const mjtNum* v = impl_->data->qvel + impl_->object_dof + 3;
  const Pose p = object_pose();
  return p.orientation * Vector3(v[0], v[1], v[2]);
}

const std::vector<TimedPose>& World::ground_truth() const { return impl_->ground_truth; }
void World::clear_ground_truth() { impl_->ground_truth.clear(); }
Pose World::root_in_world() const { return impl_->root_in_world; }
void World::apply_object_force(const Vector3& force) {
  const Vector3 f = impl_->root_in_world.orientation * force;
  mjtNum* x = impl_->data->xfrc_applied + 6 * impl_->object_body;
  for (int i = 0; i < 3; ++i) x[i] = f[i];
}

double World::table_friction() const { return impl_->table_friction_now(); }
HandCommand World::servo_reference() const { return impl_->reference->last(); }

}  // namespace vtloc::sim
