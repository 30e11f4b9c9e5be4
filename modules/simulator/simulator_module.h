#pragma once
// vtloc-simulator: the RFModule that steps a Simulation in simulated time and publishes it: the
// world (object, table, sensors) and the robot (the right hand behind its robot ports). The
// control phases are vtloc-controller's.
//
//   /<name>/cloud:o                yarp::sig::PointCloud<DataXYZ>, object points (root frame, m)
//   /<name>/contacts:o             Bottle of (x y z) fingertip contact points, when non-empty
//   /<name>/right_hand/state:o     the robot's state (libs/robot robot_messages.h), every
//                                  control period: wrist pose from the encoders, its velocity,
//                                  finger joints, fingertip touch flags
//   /<name>/right_hand/command:i   wrist pose [velocity] [finger] targets (robot_messages.h)
//   /<name>/velocity:o             yarp::sig::Vector vx vy vz wx wy wz px py pz: the hand's
//                                  motion from the encoders (wrist velocity, angular velocity,
//                                  the wrist as pivot), every control period
//   /<name>/ground_truth:o         Bottle x y z qx qy qz qw: object frame -> root frame
//   /<name>/camera/rgb:o           ImageOf<PixelRgb> ([rgb] enabled): the colour camera, the
//                                  marker board on the object
//   /<name>/camera/depth:o         ImageOf<PixelFloat>, the depth registered to it (m, 0: none)
//   /<name>/rpc                    help, reset, status, quit
// Every message carries an envelope stamp whose time is the simulated time of the data.
#include <chrono>
#include <memory>
#include <mutex>

#include "camera_images.h"
#include "simulation.h"
#include "vtloc/ports/buffered_port.h"
#include "vtloc/ports/ignored_input_log.h"
#include "vtloc/ports/image.h"
#include "vtloc/ports/log.h"
#include "vtloc/ports/point_cloud.h"
#include "vtloc/ports/rf_module.h"
#include "vtloc/ports/rpc.h"
#include "vtloc/ports/rpc_commands.h"
#include "vtloc/ports/sig_types.h"

namespace vtloc::simulator {

/// The daemon's log component: "vtloc-simulator: <message>" on stderr.
const ports::LogComponent& simulator_log();

class SimulatorModule : public ports::RFModule {
 public:
  SimulatorModule();
  ~SimulatorModule() override;

  bool configure(ports::ResourceFinder& rf) override;
  double getPeriod() override;
  bool updateModule() override;
  bool respond(const ports::Bottle& command, ports::Bottle& reply) override;
  bool interruptModule() override;
  bool close() override;

 private:
  using Clock = std::chrono::steady_clock;
  void publish(const TickOutput& out);
  void onCommand(ports::Bottle& b);
  void reset();  // with mutex_ held
  void make_images();
  void publish_image(const sim::RgbdImage& image);  // on the renderer's thread
  ports::Bottle status() const;

  SimulatorSettings settings_;
  mutable std::mutex mutex_;  // the simulation and the clock (RPC and command vs updateModule)
  std::unique_ptr<Simulation> sim_;
  Clock::time_point wall_start_;
  double sim_start_ = 0.0;
  std::uint64_t clouds_ = 0, ground_truths_ = 0, contact_messages_ = 0, commands_ = 0;
  std::int32_t seq_ = 0;
  bool object_on_table_ = true;  // said once when the object leaves the table

  ports::BufferedPort<ports::PointCloudXYZ> cloud_port_;
  ports::BufferedPort<ports::Bottle> contacts_port_;
  ports::BufferedPort<ports::Bottle> state_port_;
  ports::BufferedPort<ports::Bottle> command_port_;
  ports::BufferedPort<ports::Vector> velocity_port_;
  ports::BufferedPort<ports::Bottle> ground_truth_port_;
  ports::BufferedPort<ports::Bottle> clock_port_;  // YARP's network clock: (sec nsec)
  ports::BufferedPort<ports::ImageRgb> rgb_port_;
  ports::BufferedPort<ports::ImageFloat> depth_port_;
  std::int32_t image_seq_ = 0;            // the renderer's thread only
  std::unique_ptr<CameraImages> images_;  // [rgb] enabled; after sim_, before it dies
  ports::IgnoredInputLog command_log_{simulator_log(), "right_hand/command:i"};
  ports::RpcServer rpc_;
  ports::rpc::CommandTable commands_table_;
};

}  // namespace vtloc::simulator
