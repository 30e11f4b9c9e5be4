#include "simulation.h"

#include <cmath>
#include <stdexcept>

#include "vtloc/geometry/object_library.h"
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
  world_ = std::make_unique<sim::World>(sim::thesis_scenario(mesh, settings.mass));
  contact_sensor_ = std::make_unique<sim::ContactSensor>(*world_, sim::ContactSensorConfig{});
  controller_ = std::make_unique<sim::HandController>(world_->scenario().hand.geometry,
                                                      sim::ControllerConfig{}, mesh);
  if (settings.cloud_mode == CloudMode::thesis)
    thesis_cloud_ =
        std::make_unique<sim::ThesisCloud>(settings.thesis, settings.seed ^ kCloudStream);
  if (settings.cloud_mode == CloudMode::camera)
    camera_ = std::make_unique<sim::DepthCamera>(settings.camera, settings.seed ^ kCameraStream);
}

Simulation::~Simulation() = default;

double Simulation::time() const { return world_->time(); }

TickOutput Simulation::tick() {
  TickOutput out;
  out.control = controller_->update(world_->time(), contact_sensor_->encoders(*world_), touching_);
  world_->set_hand_command(out.control.command);
  world_->run_until(world_->time() + settings_.control_period);
  out.time = world_->time();
  out.contacts = contact_sensor_->read(*world_);
  for (sim::Finger f : sim::kAllFingers)
    touching_[static_cast<std::size_t>(f)] = out.contacts.touching(f);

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

void Simulation::start_phase(const std::string& phase, double duration) {
  auto need_estimate = [&]() -> const geometry::Pose& {
    if (!estimate_)
      throw std::logic_error("phase " + phase + " needs an estimate: send set-estimate first");
    return *estimate_;
  };
  if (phase == "localize")
    controller_->localize(duration > 0 ? duration : settings_.localize_duration);
  else if (phase == "approach")
    controller_->approach(need_estimate(), false);
  else if (phase == "approach-corner")
    controller_->approach(need_estimate(), true);
  else if (phase == "push")
    controller_->push();
  else if (phase == "pull")
    controller_->pull();
  else if (phase == "rotate")
    controller_->rotate(need_estimate());
  else if (phase == "home")
    controller_->home();
  else if (phase == "stop")
    controller_->stop();
  else
    throw std::invalid_argument("unknown phase '" + phase +
                                "' (localize, approach, approach-corner, push, pull, rotate, "
                                "home, stop)");
}

geometry::Pose Simulation::object_pose() const { return world_->object_pose(); }

std::string Simulation::phase_name() const {
  return std::string(sim::phase_name(controller_->phase()));
}

const std::string& Simulation::controller_message() const { return controller_->message(); }

}  // namespace vtloc::simulator
