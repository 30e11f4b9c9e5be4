#pragma once
// vtloc-localizer: the RFModule that wires the ports to vtloc::mupf.
//
//   /<name>/cloud:i      yarp::sig::PointCloud<DataXYZ>, or a Bottle of (x y z) points
//   /<name>/contacts:i   Bottle of (x y z) contact points (root frame)
//   /<name>/velocity:i   hand velocity: vx vy vz [wx wy wz [px py pz]], integrated over the
//                        messages' envelope times (the robot's clock; arrival time without one)
//   /<name>/estimate:o   x y z qx qy qz qw phi theta psi steps, with an envelope stamp
//   /<name>/rpc          help, localize, stop, tactile-on, tactile-off, reset, get-estimate,
//                        set-particles N, status, quit
//
// Inputs are decoded in their ports' callback threads and only the newest message of each is
// kept; a malformed one is logged (rate-limited) and dropped. `localize` runs in the RPC thread
// that asked (other clients are still answered) with a std::stop_token: `stop`, `reset`, `quit`
// and the module stopping cancel it at its next step. Tactile tracking steps in updateModule().
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <stop_token>
#include <string>

#include "localizer_settings.h"
#include "point_messages.h"
#include "recorder.h"
#include "tactile_tracker.h"
#include "vtloc/mupf/localization_setup.h"
#include "vtloc/ports/buffered_port.h"
#include "vtloc/ports/ignored_input_log.h"
#include "vtloc/ports/log.h"
#include "vtloc/ports/rf_module.h"
#include "vtloc/ports/rpc.h"
#include "vtloc/ports/rpc_commands.h"

namespace vtloc::localizer {

/// The daemon's log component: "vtloc-localizer: <message>" on stderr.
const ports::LogComponent& localizer_log();

class LocalizerModule : public ports::RFModule {
 public:
  LocalizerModule();
  ~LocalizerModule() override;

  bool configure(ports::ResourceFinder& rf) override;
  /// 0: the loop does not sleep; updateModule() waits itself for new contacts or velocity (at
  /// most `period`), so that a step starts when its input arrives, not at the next tick.
  double getPeriod() override { return 0.0; }
  bool updateModule() override;
  bool respond(const ports::Bottle& command, ports::Bottle& reply) override;
  bool interruptModule() override;
  bool close() override;

 private:
  using Clock = std::chrono::steady_clock;
  struct Estimate {
    geometry::Pose pose;
    std::uint64_t steps = 0;
    double performance_index = -1.0;  // of the last visual localisation (-1: unknown)
  };

  // Input callbacks (their ports' threads).
  void on_cloud(CloudMessage& m);
  void on_contacts(ports::Bottle& b);
  void on_velocity(ports::Vector& v);

  // RPC commands (localizer_rpc.cpp), each filling `reply`, dispatched by commands_.
  ports::rpc::CommandTable make_commands();
  void rpc_localize(const ports::Bottle& command, ports::Bottle& reply);
  void rpc_stop(ports::Bottle& reply);
  void rpc_tactile_on(const ports::Bottle& command, ports::Bottle& reply);
  void rpc_match(const ports::Bottle& command, ports::Bottle& reply);
  void rpc_tactile_off(ports::Bottle& reply);
  void rpc_reset(ports::Bottle& reply);
  void rpc_get_estimate(ports::Bottle& reply);
  void rpc_set_particles(const ports::Bottle& command, ports::Bottle& reply);
  void rpc_status(ports::Bottle& reply);
  void rpc_record_start(const ports::Bottle& command, ports::Bottle& reply);
  void rpc_record_stop(ports::Bottle& reply);
  /// A received cloud or contact set into the recording, if one runs (takes record_mutex_).
  void record_input(const Points& points, bool cloud);
  /// A step row when recording (takes record_mutex_); `mode` localize | contacts | prediction.
  void record_step(const std::string& mode, const geometry::Pose& estimate, double n_eff,
                   std::size_t points, std::size_t contacts, std::optional<double> robot_time);

  /// Requests the running localisation (if any) to stop; it replies [fail] "cancelled (why) ...".
  /// Returns whether one was running. Takes mutex_.
  bool cancel_localization(const std::string& why);

  void publish(const Estimate& e);
  void build_backend();
  void open_ports();

  LocalizerSettings settings_;
  mupf::ObjectModel model_;  // backends and free-space term, built once (build_backend)

  ports::BufferedPort<CloudMessage> cloud_in_;
  ports::BufferedPort<ports::Bottle> contacts_in_;
  ports::BufferedPort<ports::Vector> velocity_in_;
  ports::BufferedPort<ports::Bottle> estimate_out_;
  ports::BufferedPort<ports::Bottle> aux_out_;  // estimate/aux:o: the matching filter's estimate
  ports::RpcServer rpc_;
  ports::rpc::CommandTable commands_ = make_commands();
  std::mutex publish_mutex_;
  Clock::time_point last_publish_{};

  ports::IgnoredInputLog cloud_log_{localizer_log(), "cloud:i"};
  ports::IgnoredInputLog contacts_log_{localizer_log(), "contacts:i"};
  ports::IgnoredInputLog velocity_log_{localizer_log(), "velocity:i"};

  std::atomic<bool> localizing_{false};
  std::atomic<int> localize_step_{0};      // steps done by the running (or last) localisation
  std::mutex mutex_;                       // guards everything below
  std::condition_variable input_arrived_;  // contacts or velocity (or the module stopping)
  std::uint64_t input_seq_ = 0, input_seen_ = 0;
  bool stopping_ = false;
  Points cloud_;               // the last cloud
  std::deque<Points> clouds_;  // the last localize_clouds clouds (cloud_ the newest)
  bool cloud_from_point_cloud_ = false;
  std::uint64_t clouds_received_ = 0;
  /// Why the newest cloud message was refused ("" when it was used): localize then fails
  /// instead of silently using an older cloud.
  std::string last_cloud_refusal_;
  std::string lost_;  // why tracking stopped by itself ("" after a localisation)
  /// The last status reply, answered (with its age) while a step holds mutex_ for longer than
  /// kStatusWait.
  static constexpr std::chrono::milliseconds kStatusWait{50};
  std::mutex status_mutex_;
  ports::Bottle status_snapshot_;
  Clock::time_point status_time_{};
  Clock::time_point cloud_time_{};
  Points contacts_;
  std::uint64_t contacts_seq_ = 0, contacts_used_seq_ = 0;
  std::optional<HandVelocity> velocity_;
  Clock::time_point velocity_time_{};
  /// The hand's motion since the last tracking cycle, integrated message by message over their
  /// times (`motion_time_`: the last message's), while tracking.
  mupf::InputAccumulator motion_;
  std::optional<double> motion_time_;
  std::optional<Estimate> estimate_;
  std::uint64_t steps_offset_ = 0;  // steps before the current tracker started
  std::unique_ptr<TactileTracker> tracker_;
  /// While set (RPC match), cycles with fresh contacts match instead of tracking.
  std::optional<Clock::time_point> matching_until_;
  std::uint64_t match_steps_ = 0;

  std::mutex record_mutex_;  // guards recorder_ (taken after mutex_ when both are needed)
  std::unique_ptr<Recorder> recorder_;
  Clock::time_point record_start_{};
  Clock::time_point last_cycle_{};
  std::stop_source localize_stop_;  // of the running localisation
  std::string cancel_reason_;
  int particles_ = 0;           // of the next localisation (set-particles)
  int tracking_particles_ = 0;  // of the next tracking (set-particles sets both)
  std::uint64_t localizations_ = 0, tracking_starts_ = 0;
};

}  // namespace vtloc::localizer
