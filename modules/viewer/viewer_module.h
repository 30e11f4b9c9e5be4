#pragma once
// vtloc-viewer: the RFModule that draws what the other daemons publish.
//
//   /<name>/estimate:i   pose: the localizer's estimate (x y z qx qy qz qw phi theta psi steps)
//                        or x y z qx qy qz qw
//   /<name>/truth:i      pose, the same two layouts (the simulator's ground_truth:o sends 7)
//   /<name>/tracker:i    pose, the same layouts: the ground-truth tracker's (a second truth)
//   /<name>/cloud:i      yarp::sig::PointCloud<DataXYZ>, or a Bottle of (x y z) points
//   /<name>/contacts:i   Bottle of (x y z) contact points
//   /<name>/hand:i       the robot state (libs/robot robot_messages.h; the simulator's
//                        right_hand/state:o): the fingertips are drawn from its joints
//   /<name>/image:i      yarp::sig::ImageOf<PixelRgb> from the [image_camera]: snapshots and
//                        frames also write NAME-image.png, the model's edges at the estimate
//                        and at the tracker's pose drawn on the newest image
//   /<name>/rpc          help, snapshot [FILE.png], clear, status, quit
//
// Only the newest message of each input is kept; a malformed one is logged (at most one line
// per port per second) and dropped. Snapshots and recorded frames are rendered off-screen by
// SceneRenderer (its own thread) and written only inside output_dir.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>

#include "image_message.h"
#include "model_edges.h"
#include "point_messages.h"
#include "scene_info.h"
#include "scene_renderer.h"
#include "viewer_settings.h"
#include "vtloc/ports/buffered_port.h"
#include "vtloc/ports/ignored_input_log.h"
#include "vtloc/ports/image.h"
#include "vtloc/ports/log.h"
#include "vtloc/ports/rf_module.h"
#include "vtloc/ports/rpc.h"
#include "vtloc/ports/rpc_commands.h"
#include "vtloc/render/offscreen_display.h"

namespace vtloc::viewer {

/// Where the image overlay of the 3D view `png` goes: NAME.png -> NAME-image.png.
std::filesystem::path overlay_path(const std::filesystem::path& png);

/// The daemon's log component: "vtloc-viewer: <message>" on stderr.
const ports::LogComponent& viewer_log();

class ViewerModule : public ports::RFModule {
 public:
  ViewerModule();
  ~ViewerModule() override;

  bool configure(ports::ResourceFinder& rf) override;
  double getPeriod() override { return settings_.period > 0 ? settings_.period : 0.2; }
  bool updateModule() override;
  bool respond(const ports::Bottle& command, ports::Bottle& reply) override;
  bool interruptModule() override;
  bool close() override;

 private:
  enum class PoseInput { estimate, truth, tracker };
  void on_pose(ports::Bottle& b, PoseInput input);
  void on_hand(ports::Bottle& b);
  void on_image(RawImageMessage& m);
  /// Writes the overlay of the newest image to `png`; false when no image has arrived.
  bool write_overlay(const Scene& scene, const std::filesystem::path& png);
  void on_cloud(localizer::CloudMessage& m);
  void on_contacts(ports::Bottle& b);

  ports::rpc::CommandTable make_commands();  // viewer_rpc.cpp, dispatched by commands_
  void rpc_snapshot(const ports::Bottle& command, ports::Bottle& reply);
  void rpc_clear(ports::Bottle& reply);
  void rpc_status(ports::Bottle& reply);
  Scene current_scene();     // with its info lines
  SceneInfo current_info();  // under mutex_

  ViewerSettings settings_;
  std::unique_ptr<render::OffscreenDisplay> display_;  // outlives renderer_
  std::unique_ptr<SceneRenderer> renderer_;

  ports::BufferedPort<ports::Bottle> estimate_in_;
  ports::BufferedPort<ports::Bottle> truth_in_;
  ports::BufferedPort<ports::Bottle> tracker_in_;
  ports::BufferedPort<ports::Bottle> hand_in_;
  ports::BufferedPort<RawImageMessage> image_in_;
  ports::BufferedPort<localizer::CloudMessage> cloud_in_;
  ports::BufferedPort<ports::Bottle> contacts_in_;
  ports::RpcServer rpc_;
  ports::rpc::CommandTable commands_ = make_commands();

  ports::IgnoredInputLog estimate_log_{viewer_log(), "estimate:i"};
  ports::IgnoredInputLog truth_log_{viewer_log(), "truth:i"};
  ports::IgnoredInputLog cloud_log_{viewer_log(), "cloud:i"};
  ports::IgnoredInputLog contacts_log_{viewer_log(), "contacts:i"};
  ports::IgnoredInputLog tracker_log_{viewer_log(), "tracker:i"};
  ports::IgnoredInputLog hand_log_{viewer_log(), "hand:i"};
  ports::IgnoredInputLog image_log_{viewer_log(), "image:i"};

  std::mutex mutex_;  // guards the scene and the counters below
  Scene scene_;
  std::uint64_t estimates_ = 0, truths_ = 0, clouds_ = 0, contact_messages_ = 0;
  std::uint64_t tracker_poses_ = 0, hand_states_ = 0, images_ = 0, overlays_ = 0;
  std::optional<ports::ImageRgb> image_;  // the newest good image:i
  std::vector<Edge> edges_;               // the mesh's, drawn on images
  geometry::SymmetryGroup symmetries_;    // of the mesh, for the rotation errors
  std::optional<CameraPose> last_camera_;
  std::uint64_t snapshots_ = 0, snapshot_names_ = 0, frames_ = 0, render_failures_ = 0;
  std::uint64_t frame_names_ = 0;     // the next frame number tried (existing files are skipped)
  std::uintmax_t bytes_written_ = 0;  // PNGs of this run, against max_output_mb
  /// Why no more PNG may be written (the quota is spent), or "" (under mutex_).
  std::string quota_refusal() const;
  /// Counts a written PNG against the quota (under mutex_).
  void count_written(const std::filesystem::path& png);
  std::string last_file_;
  bool recording_stopped_ = false;
};

}  // namespace vtloc::viewer
