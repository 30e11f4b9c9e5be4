#pragma once
// The simulated session: world, sensors and hand controller of libs/sim advanced one control
// period at a time. Knows nothing of ports or clocks; the module publishes what a tick yields.
#include <memory>
#include <optional>

#include "simulator_settings.h"
#include "vtloc/sim/contact_sensor.h"
#include "vtloc/sim/hand_controller.h"

namespace vtloc::simulator {

struct TickOutput {
  double time = 0.0;  // simulated time after the tick
  sim::Contacts contacts;
  sim::ControlOutput control;
  std::optional<sim::PointCloud> cloud;        // when one is due
  std::optional<sim::TimedPose> ground_truth;  // when one is due
};

class Simulation {
 public:
  /// Builds the world; throws with a clear message (unknown object, MuJoCo failure).
  explicit Simulation(const SimulatorSettings& settings);
  ~Simulation();

  /// Runs the controller and the physics for one control period, then reads the sensors.
  TickOutput tick();
  double time() const;

  // Controller phases (they start at the next tick). Those needing the object pose take the
  // estimate given with set_estimate(); throw std::logic_error when there is none.
  void set_estimate(const geometry::Pose& estimate) { estimate_ = estimate; }
  const std::optional<geometry::Pose>& estimate() const { return estimate_; }
  /// `duration` (> 0) overrides the configured length of `localize`.
  void start_phase(const std::string& phase, double duration = 0.0);

  geometry::Pose object_pose() const;
  std::string phase_name() const;
  const std::string& controller_message() const;

 private:
  SimulatorSettings settings_;
  std::unique_ptr<sim::World> world_;
  std::unique_ptr<sim::ContactSensor> contact_sensor_;
  std::unique_ptr<sim::HandController> controller_;
  std::unique_ptr<sim::ThesisCloud> thesis_cloud_;
  std::unique_ptr<sim::DepthCamera> camera_;
  std::optional<geometry::Pose> estimate_;
  std::array<bool, sim::kFingerCount> touching_{};
  double next_camera_ = 0.0;
  double next_ground_truth_ = 0.0;
};

}  // namespace vtloc::simulator
