#pragma once
// vtloc-controller: the thesis's control module. It runs the hand's phases (libs/control) against
// a robot behind ports and drives the localizer through its RPC, handing the localizer's estimate
// to the phases that need one.
//
//   /<name>/state:i      the robot's state (libs/robot robot_messages.h), with a Stamp in the
//                        robot's time; each new state advances the phase and is answered with
//   /<name>/command:o    the robot command (wrist pose and velocity, finger targets)
//   /<name>/localizer    RPC client of the localizer (setting `localizer`, /vtloc-localizer/rpc)
//   /<name>/rpc          help, status, home, localize, approach, approach-corner, push, pull,
//                        rotate, match, stop, run translation|rotation, quit
//
// A phase command replies when the phase has ended: [ok] NAME with what happened, or [fail] with
// the reason. Malformed states are logged (rate-limited) and ignored.
#include <chrono>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "controller_settings.h"
#include "localizer_client.h"
#include "vtloc/control/hand_controller.h"
#include "vtloc/ports/buffered_port.h"
#include "vtloc/ports/ignored_input_log.h"
#include "vtloc/ports/rf_module.h"
#include "vtloc/ports/rpc.h"
#include "vtloc/ports/rpc_commands.h"

namespace vtloc::controller {

/// Logs "vtloc-controller: <message>" on stderr.
const ports::LogComponent& controller_log();

class ControllerModule : public ports::RFModule {
 public:
  ControllerModule();
  ~ControllerModule() override;

  bool configure(ports::ResourceFinder& rf) override;
  double getPeriod() override { return settings_.period; }
  bool updateModule() override;
  bool respond(const ports::Bottle& command, ports::Bottle& reply) override;
  bool interruptModule() override;
  bool close() override;

 private:
  using Clock = std::chrono::steady_clock;

  /// What a hand phase did, from the robot's states at its start and end.
  struct PhaseResult {
    bool ok = false;
    std::string why;  // when !ok
    double duration = 0.0;
    geometry::Vector3 displacement = geometry::Vector3::Zero();
    double yaw_change = 0.0;  // rad
    std::int64_t steps = -1;  // filter steps during the phase (tactile phases only)
  };

  void on_state(ports::Bottle& b);
  // The commands (controller_rpc.cpp); each fills `reply`.
  std::vector<ports::rpc::Command> command_table();
  void rpc_status(ports::Bottle& reply);
  void rpc_stop(ports::Bottle& reply);
  void rpc_match(ports::Bottle& reply);
  void rpc_run(const ports::Bottle& command, ports::Bottle& reply);
  /// Runs `body` as the one command in progress; [fail] busy when another one runs.
  void exclusive(const std::string& name, ports::Bottle& reply,
                 const std::function<void(ports::Bottle&)>& body);
  // Phases (their callers hold the command slot).
  PhaseResult home();
  PhaseResult localize(geometry::Pose& estimate);
  PhaseResult approach(bool corner);
  /// push, pull, rotate with tactile tracking. `corrected`: the localizer tracks with the
  /// visuo-tactile mismatch correction, matched (its RPC match) before the hand moves; the
  /// match's reply goes to `matched`.
  PhaseResult drag(const std::string& name, bool corrected = false,
                   ports::Bottle* matched = nullptr);
  /// Starts a hand phase and waits for its end, a stop, a silent robot or (`watch_localizer`)
  /// a localizer that no longer answers; the hand is stopped in the last two cases.
  PhaseResult run_hand_phase(const std::function<void(control::HandController&)>& start,
                             bool watch_localizer);
  static void report_phase(const std::string& name, const PhaseResult& r, ports::Bottle& reply);

  ControllerSettings settings_;
  geometry::TriangleMesh model_;
  std::unique_ptr<LocalizerClient> localizer_;
  ports::BufferedPort<ports::Bottle> state_in_;
  ports::BufferedPort<ports::Bottle> command_out_;
  ports::IgnoredInputLog state_log_{controller_log(), "state:i"};
  ports::RpcServer rpc_;
  std::unique_ptr<ports::rpc::CommandTable> table_;

  std::mutex mutex_;  // guards everything below
  std::condition_variable changed_;
  std::unique_ptr<control::HandController> hand_;
  std::optional<control::RobotState> state_;
  Clock::time_point state_arrival_{};
  std::uint64_t states_ = 0, states_used_ = 0, commands_sent_ = 0;
  std::uint64_t robot_generation_ = 0;  // bumped when the robot's time goes back (a restart)
  std::string busy_;                    // the command in progress (empty: none)
  bool stop_requested_ = false;
  std::string last_result_;
};

}  // namespace vtloc::controller
