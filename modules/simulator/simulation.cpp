#include "simulation.h"

#include <cmath>
#include <stdexcept>

#include "vtloc/geometry/object_library.h"
#include "vtloc/robot/simulated_robot.h"
#include "vtloc/sim/depth_camera.h"
#include "vtloc/sim/scenario.h"
#include "vtloc/sim/thesis_cloud.h"

namespace vtloc::simulator {

namespace {
// Independent streams for the sensors from the one configured seed.
constexpr std::uint64_t kCloudStream = 0x9e3779b97f4a7c15ULL;
constexpr std::uint64_t kCameraStream = 0xbf58476d1ce4e5b9ULL;
}  // namespace

Simulation::Simulation(const SimulatorSettings& settings) : settings_(settings) {
  const auto mesh = geometry::resolve_object(settings.object);
  sim::Scenario scenario = sim::thesis_scenario(mesh, settings.mass);
  if (settings.perturbation > 0)
    sim::perturb_thesis_pose(scenario, settings.seed, settings.perturbation);
  world_ = std::make_unique<sim::World>(scenario);
  sim::ContactSensorConfig sensing;
  sensing.encoder_offset = settings.encoder_offset;
  contact_sensor_ = std::make_unique<sim::ContactSensor>(*world_, sensing);
  if (settings.cloud_mode == CloudMode::thesis)
    thesis_cloud_ =
        std::make_unique<sim::ThesisCloud>(settings.thesis, settings.seed ^ kCloudStream);
  if (settings.cloud_mode == CloudMode::camera)
    camera_ = std::make_unique<sim::DepthCamera>(settings.camera, settings.seed ^ kCameraStream);
}

Simulation::~Simulation() = default;

double Simulation::time() const { return world_->time(); }

TickOutput Simulation::tick() {
  const sim::HandJoints& offset = contact_sensor_->config().encoder_offset;
  if (command_) {
    if (command_age() > settings_.command_timeout) {
      command_->linear_velocity.setZero();
      command_->angular_velocity.setZero();
    }
    world_->set_hand_command(robot::simulated_command(*command_, *world_, offset));
  }
  world_->run_until(world_->time() + settings_.control_period);
  TickOutput out;
  out.time = world_->time();
  out.contacts = contact_sensor_->read(*world_);
  contacts_ = out.contacts;
  out.state = robot::simulated_state(*world_, offset, out.contacts);
  encoder_velocity_.apply(out.state);
  out.velocity_pivot = encoder_velocity_.interval_start();

  if (thesis_cloud_) {
    sim::PointCloud cloud;
    if (thesis_cloud_->poll(*world_, cloud)) out.cloud = std::move(cloud);
  } else if (camera_ && out.time + 1e-9 >= next_camera_) {
    out.cloud = camera_->capture(*world_).object_points;
    next_camera_ = out.time + settings_.camera_period;
  }
  // Due at multiples of the period (a small tolerance absorbs the timestep's rounding).
  if (out.time + 1e-9 >= next_ground_truth_) {
    out.ground_truth = sim::TimedPose{out.time, world_->object_pose()};
    while (next_ground_truth_ <= out.time + 1e-9)
      next_ground_truth_ += settings_.ground_truth_period;
  }
  return out;
}

void Simulation::command(const robot::CommandMessage& c) {
  if (!command_) {
    // The first command: the fingers hold where they are unless it says otherwise.
    command_ = control::RobotCommand{};
    command_->fingers = state().fingers;
  }
  command_->wrist = c.wrist;
  command_->linear_velocity = c.linear_velocity;
  command_->angular_velocity = c.angular_velocity;
  if (c.fingers) command_->fingers = *c.fingers;
  command_time_ = world_->time();
}

double Simulation::command_age() const { return command_ ? world_->time() - command_time_ : -1.0; }

geometry::Pose Simulation::object_pose() const { return world_->object_pose(); }

control::RobotState Simulation::state() const {
  return robot::simulated_state(*world_, contact_sensor_->config().encoder_offset, contacts_);
}

}  // namespace vtloc::simulator
