#include "simulation.h"

#include <cmath>
#include <stdexcept>

#include "vtloc/geometry/object_library.h"
#include "vtloc/sim/depth_camera.h"
#include "vtloc/sim/scenario.h"
#include "vtloc/sim/thesis_cloud.h"
#include "vtloc/sim/world_errors.h"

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
  // The world's errors as vtloc-experiment applies them for the same seed.
  sim::apply_world_errors(settings.errors, settings.seed, scenario);
  world_ = std::make_unique<sim::World>(scenario);
  sim::ContactSensorConfig sensing;
  sensing.encoder_offset = settings.encoder_offset;
  sim::apply_skin_errors(settings.errors, sensing);
  robot_ = std::make_unique<robot::SimulatedRobot>(*world_, sensing, settings.errors.encoders,
                                                   settings.seed);
  if (settings.cloud_mode == CloudMode::thesis)
    thesis_cloud_ =
        std::make_unique<sim::ThesisCloud>(settings.thesis, settings.seed ^ kCloudStream);
  if (settings.cloud_mode == CloudMode::camera) {
    sim::DepthCameraConfig camera = settings.camera;
    sim::apply_camera_errors(settings.errors, camera);
    camera_ = std::make_unique<sim::DepthCamera>(camera, settings.seed ^ kCameraStream);
  }
}

Simulation::~Simulation() = default;

double Simulation::time() const { return world_->time(); }

TickOutput Simulation::tick() {
  if (command_) {
    if (command_age() > settings_.command_timeout) {
      command_->linear_velocity.setZero();
      command_->angular_velocity.setZero();
    }
    robot_->command(*command_);
  }
  robot_->advance(settings_.control_period);
  TickOutput out;
  out.time = world_->time();
  out.contacts = robot_->contacts();
  out.state = robot_->state();
  out.velocity_pivot = robot_->velocity_pivot();

  if (thesis_cloud_) {
    sim::PointCloud cloud;
    if (thesis_cloud_->poll(*world_, cloud)) out.cloud = std::move(cloud);
  } else if (camera_ && out.time + 1e-9 >= next_camera_) {
    in_flight_.push_back(camera_->capture(*world_).object_points);
    next_camera_ = out.time + settings_.camera_period;
  }
  // A camera cloud is delivered once its latency has passed, stamped with the delivery time:
  // it shows the scene as it was `camera_latency` before the hand state it arrives with.
  if (!in_flight_.empty() &&
      out.time + 1e-9 >= in_flight_.front().time + settings_.errors.camera_latency) {
    out.cloud = std::move(in_flight_.front());
    in_flight_.pop_front();
    out.cloud->time = out.time;
  }
  // Due at multiples of the period (a small tolerance absorbs the timestep's rounding).
  if (out.time + 1e-9 >= next_ground_truth_) {
    out.ground_truth = sim::TimedPose{out.time, world_->object_pose()};
    while (next_ground_truth_ <= out.time + 1e-9)
      next_ground_truth_ += settings_.ground_truth_period;
  }
  if (settings_.images.enabled && out.time + 1e-9 >= next_image_) {
    out.image_due = true;
    while (next_image_ <= out.time + 1e-9) next_image_ += settings_.images.period;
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

control::RobotState Simulation::state() const { return robot_->state(); }

}  // namespace vtloc::simulator
