#pragma once
// vtloc-gtruth-tracker: the ground truth of the real set-up. It finds the ArUco board glued on
// the object in each camera image and publishes the object's pose (libs/groundtruth).
//
//   /<name>/image:i   yarp::sig::ImageOf<PixelRgb> (BGR, RGBA, BGRA and mono converted): the
//                     camera's images, with their envelope Stamp; only the newest is kept
//   /<name>/pose:o    Bottle x y z qx qy qz qw: object frame -> root frame (as the simulator's
//                     ground_truth:o), with the image's Stamp; nothing when no board is seen
//   /<name>/rpc       help, status, start, stop, set-offset, snapshot, quit
#include <cstdint>
#include <deque>
#include <mutex>
#include <optional>
#include <string>

#include "image_message.h"
#include "tracker_settings.h"
#include "vtloc/groundtruth/board.h"
#include "vtloc/groundtruth/board_tracker.h"
#include "vtloc/ports/buffered_port.h"
#include "vtloc/ports/ignored_input_log.h"
#include "vtloc/ports/log.h"
#include "vtloc/ports/rf_module.h"
#include "vtloc/ports/rpc.h"
#include "vtloc/ports/rpc_commands.h"
#include "vtloc/ports/sig_types.h"

namespace vtloc::gtruth_tracker {

/// The daemon's log component: "vtloc-gtruth-tracker: <message>" on stderr.
const ports::LogComponent& tracker_log();

class TrackerModule : public ports::RFModule {
 public:
  TrackerModule();
  ~TrackerModule() override;

  bool configure(ports::ResourceFinder& rf) override;
  double getPeriod() override { return 1.0; }
  bool updateModule() override { return true; }
  bool respond(const ports::Bottle& command, ports::Bottle& reply) override;
  bool interruptModule() override;
  bool close() override;

 private:
  void on_image(ImageMessage& m);
  void publish(const geometry::Pose& object_in_root, const ports::Stamp& stamp);
  ports::rpc::CommandTable make_commands();  // tracker_rpc.cpp
  void rpc_status(ports::Bottle& reply);
  void rpc_set_offset(const ports::Bottle& command, ports::Bottle& reply);
  void rpc_snapshot(const ports::Bottle& command, ports::Bottle& reply);

  TrackerSettings settings_;
  mutable std::mutex mutex_;  // everything below (image callback vs RPC)
  bool running_ = true;
  std::optional<groundtruth::BoardTracker> tracker_;  // made in configure
  std::uint64_t images_ = 0, poses_ = 0, no_board_ = 0, stopped_images_ = 0;
  std::string last_reason_ = "no image yet";
  std::optional<ports::ImageRgb> last_image_;
  std::optional<groundtruth::BoardEstimate> last_estimate_;  // of last_image_
  std::optional<geometry::Pose> last_pose_;                  // published, object in root
  std::deque<double> processing_ms_;                         // the last 100 images'
  std::int32_t own_seq_ = 0;                                 // for images that came without a Stamp

  ports::BufferedPort<ImageMessage> image_port_;
  ports::BufferedPort<ports::Bottle> pose_port_;
  ports::IgnoredInputLog image_log_{tracker_log(), "image:i"};
  ports::RpcServer rpc_;
  ports::rpc::CommandTable commands_;
};

}  // namespace vtloc::gtruth_tracker
