#pragma once
// The simulated session: the world and the robot of libs/sim advanced one control period at a
// time. The robot holds the last command it was given (robot/simulated_robot.h); the phases are
// vtloc-controller's. Knows nothing of ports or clocks; the module publishes what a tick yields.
#include <deque>
#include <memory>
#include <optional>

#include "simulator_settings.h"
#include "vtloc/control/robot.h"
#include "vtloc/robot/robot_messages.h"
#include "vtloc/robot/simulated_robot_loop.h"

namespace vtloc::simulator {

struct TickOutput {
  double time = 0.0;  // simulated time after the tick
  sim::Contacts contacts;
  control::RobotState state;                   // encoders and fingertip skin, now
  control::Vector3 velocity_pivot;             // wrist at the start of the velocity's interval
  std::optional<sim::PointCloud> cloud;        // when one is due
  std::optional<sim::TimedPose> ground_truth;  // when one is due
  bool image_due = false;                      // [rgb]: an RGB-D image of the world now
};

class Simulation {
 public:
  /// Builds the world; throws with a clear message (unknown object, MuJoCo failure).
  explicit Simulation(const SimulatorSettings& settings);
  ~Simulation();

  /// Runs the physics for one control period under the held command, then reads the sensors.
  TickOutput tick();
  double time() const;

  /// A robot command (command:i): the wrist's target and feed-forward velocity, and the finger
  /// targets when given. It holds until the next one; after `command_timeout` simulated seconds
  /// without one the feed-forward velocity drops to zero (a controller's watchdog).
  void command(const robot::CommandMessage& command);
  /// Simulated seconds since the last command (negative: none yet).
  double command_age() const;

  geometry::Pose object_pose() const;
  /// False once the object was pushed off the table (it then lies on the floor).
  bool object_on_table() const { return world_->object_on_table(); }
  control::RobotState state() const;
  /// The world, for the cameras' snapshots.
  const sim::World& world() const { return *world_; }

 private:
  SimulatorSettings settings_;
  std::unique_ptr<sim::World> world_;
  std::unique_ptr<robot::SimulatedRobot> robot_;  // encoders, skin, encoder velocity
  std::unique_ptr<sim::ThesisCloud> thesis_cloud_;
  std::unique_ptr<sim::DepthCamera> camera_;
  std::optional<control::RobotCommand> command_;
  double command_time_ = 0.0;
  double next_camera_ = 0.0;
  /// Captured clouds waiting for the camera's latency to pass (sim::WorldErrors::camera_latency).
  std::deque<sim::PointCloud> in_flight_;
  double next_ground_truth_ = 0.0;
  double next_image_ = 0.0;
};

}  // namespace vtloc::simulator
