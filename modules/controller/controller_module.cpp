#include "controller_module.h"

#include <cmath>
#include <cstdio>

#include "vtloc/geometry/object_library.h"
#include "vtloc/robot/robot_messages.h"

namespace vtloc::controller {

const ports::LogComponent& controller_log() {
  static const ports::LogComponent log("vtloc-controller");
  return log;
}

ControllerModule::ControllerModule() { setName(settings_.name); }

ControllerModule::~ControllerModule() { close(); }

bool ControllerModule::configure(ports::ResourceFinder& rf) {
  settings_ = read_settings(rf);  // throws with the file, group and key
  setName(settings_.name);
  model_ = geometry::resolve_object(settings_.object);
  hand_ = std::make_unique<control::HandController>(geometry::HandGeometry{}, settings_.control,
                                                    model_);
  ports::PortOptions state_opts, rpc_opts;
  state_opts.max_message_bytes = 4096;  // a state is about 400 bytes
  rpc_opts.max_message_bytes = 64 * 1024;
  localizer_ = std::make_unique<LocalizerClient>(getName("localizer"), settings_.localizer,
                                                 ports::PortOptions{});
  command_out_.open(getName("command:o"));
  state_in_.open(getName("state:i"), state_opts);
  state_in_.useCallback([this](ports::Bottle& b) { on_state(b); });
  table_ = std::make_unique<ports::rpc::CommandTable>(command_table());
  attach(rpc_);
  rpc_.open(getName("rpc"), rpc_opts);  // last: once it exists, everything is ready
  controller_log().info("ready: " + rpc_.name() + " (state:i, command:o), object " +
                        settings_.object + ", localizer " + settings_.localizer);
  return true;
}

void ControllerModule::on_state(ports::Bottle& b) {
  ports::Stamp stamp;
  if (!state_in_.getEnvelope(stamp)) {
    state_log_.ignored("no envelope Stamp (the robot's time)");
    return;
  }
  control::RobotState s;
  try {
    s = robot::read_state(b, stamp.time);
  } catch (const std::exception& e) {
    state_log_.ignored(e.what());
    return;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  if (state_ && s.time < state_->time) {
    // The robot restarted (a simulator reset): the phases start again from its new state.
    controller_log().info("the robot's time went back from " + std::to_string(state_->time) +
                          " to " + std::to_string(s.time) + " s: phases restarted");
    hand_ = std::make_unique<control::HandController>(geometry::HandGeometry{}, settings_.control,
                                                      model_);
    ++robot_generation_;
  }
  state_ = s;
  state_arrival_ = Clock::now();
  ++states_;
  changed_.notify_all();
}

bool ControllerModule::updateModule() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!state_ || states_used_ == states_) return true;
  states_used_ = states_;
  const control::ControlOutput out = hand_->update(*state_);
  robot::write_command(out.command, command_out_.prepare());
  command_out_.write();
  ++commands_sent_;
  changed_.notify_all();
  return true;
}

ControllerModule::PhaseResult ControllerModule::run_hand_phase(
    const std::function<void(control::HandController&)>& start, bool watch_localizer) {
  PhaseResult r;
  std::unique_lock<std::mutex> lock(mutex_);
  if (!state_) {
    r.why = "no robot state yet: connect the robot's state:o to " + state_in_.name();
    return r;
  }
  const control::RobotState s0 = *state_;
  const std::uint64_t generation = robot_generation_;
  start(*hand_);
  // Stops the hand and waits (bounded) until a robot state has carried the stop out, so that the
  // reply comes when the hand holds still.
  auto halt = [&] {
    hand_->stop();
    const auto until = Clock::now() + std::chrono::seconds(1);
    while (!hand_->idle() && Clock::now() < until)
      changed_.wait_for(lock, std::chrono::milliseconds(20));
  };
  const auto timeout = std::chrono::duration<double>(settings_.state_timeout);
  const auto poll = std::chrono::duration<double>(settings_.poll_period);
  auto next_poll = Clock::now() + std::chrono::duration_cast<Clock::duration>(poll);
  for (;;) {
    changed_.wait_for(lock, std::chrono::milliseconds(50));
    if (stop_requested_) {
      halt();  // the stop command has asked for it already; wait until it holds
      r.why = "interrupted by stop";
      return r;
    }
    if (generation != robot_generation_) {
      r.why = "the robot restarted during the phase (its time went back)";
      return r;
    }
    if (hand_->idle()) break;
    const auto now = Clock::now();
    if (now - state_arrival_ > timeout) {
      hand_->stop();
      r.why = "robot gone: no state on " + state_in_.name() + " for " +
              std::to_string(settings_.state_timeout) + " s";
      return r;
    }
    if (watch_localizer && now >= next_poll) {
      lock.unlock();
      const LocalizerReply alive = localizer_->call("status", std::chrono::milliseconds(2000));
      lock.lock();
      if (!alive.reachable) {
        halt();
        r.why = "localizer gone";
        return r;
      }
      next_poll = Clock::now() + std::chrono::duration_cast<Clock::duration>(poll);
    }
  }
  const control::RobotState& s1 = *state_;
  r.duration = s1.time - s0.time;
  r.displacement = s1.wrist.position - s0.wrist.position;
  const double yaw0 = control::wrist_yaw(s0.wrist);
  r.yaw_change = control::wrist_yaw(s1.wrist, yaw0) - yaw0;
  r.ok = true;
  if (!hand_->message().empty()) {
    r.ok = false;
    r.why = hand_->message();
  }
  return r;
}

ControllerModule::PhaseResult ControllerModule::home() {
  return run_hand_phase([](control::HandController& h) { h.home(); }, false);
}

ControllerModule::PhaseResult ControllerModule::localize(geometry::Pose& estimate) {
  PhaseResult r;
  const auto t0 = Clock::now();
  const LocalizerReply l = localizer_->call(
      "localize", std::chrono::milliseconds(static_cast<long>(1000 * settings_.localize_timeout)));
  r.duration = std::chrono::duration<double>(Clock::now() - t0).count();
  if (!l.ok) {
    r.why = l.reachable ? "localizer: " + l.why : l.why;
    return r;
  }
  std::string why;
  bool reachable = false;
  const auto e = localizer_->estimate(why, reachable);
  if (!e) {
    r.why = reachable ? "localizer: " + why : why;
    return r;
  }
  estimate = e->pose;
  r.steps = e->steps;
  r.ok = true;
  return r;
}

ControllerModule::PhaseResult ControllerModule::approach(bool corner) {
  PhaseResult r;
  std::string why;
  bool reachable = false;
  const auto e = localizer_->estimate(why, reachable);
  if (!e) {
    r.why = reachable ? "no estimate yet (" + why + ")" : why;
    return r;
  }
  const geometry::Pose estimate = e->pose;
  if (auto refused = settings_.workspace.refusal(estimate.position, geometry::Vector3::Zero())) {
    r.why = "approach refused: " + *refused;
    return r;
  }
  r = run_hand_phase([&](control::HandController& h) { h.approach(estimate, corner); }, false);
  if (!r.ok && r.why.rfind("approach failed", 0) == 0) r.why = "approach missed: " + r.why;
  return r;
}

ControllerModule::PhaseResult ControllerModule::drag(const std::string& name, bool corrected,
                                                     ports::Bottle* matched) {
  PhaseResult r;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!hand_->approach_done()) {
      r.why = name + " needs a successful approach first (send approach" +
              std::string(name == "rotate" ? "-corner" : "") + ")";
      return r;
    }
  }
  std::string why;
  bool reachable = false;
  const auto before = localizer_->estimate(why, reachable);
  if (!before) {
    r.why = reachable ? "no estimate yet (" + why + ")" : why;
    return r;
  }
  {
    // A rotation turns the object about its centre; a push or pull moves it by the drag.
    std::lock_guard<std::mutex> lock(mutex_);
    const geometry::Vector3 moved =
        name == "rotate" ? geometry::Vector3::Zero() : hand_->planned_drag(name == "push");
    if (auto refused = settings_.workspace.refusal(before->pose.position, moved)) {
      r.why = name + " refused: " + *refused;
      return r;
    }
  }
  const LocalizerReply on = localizer_->call(corrected ? "tactile-on corrected" : "tactile-on",
                                             std::chrono::milliseconds(10000));
  if (!on.ok) {
    r.why = on.reachable ? "localizer refused tactile-on: " + on.why : on.why;
    return r;
  }
  if (corrected) {
    // The hand holds still and touches: the localizer matches the visual and tactile frames.
    const LocalizerReply m = localizer_->call("match", std::chrono::milliseconds(70000));
    if (!m.ok) {
      localizer_->call("tactile-off", std::chrono::milliseconds(5000));
      r.why = m.reachable ? "match: localizer: " + m.why : m.why;
      return r;
    }
    if (matched) *matched = m.reply;
  }
  // The rotation turns about the vertical through the estimate at its start (the thesis's).
  const geometry::Pose estimate = before->pose;
  r = run_hand_phase(
      [&](control::HandController& h) {
        if (name == "push")
          h.push();
        else if (name == "pull")
          h.pull();
        else
          h.rotate(estimate);
      },
      true);
  if (r.why == "localizer gone") return r;
  localizer_->call("tactile-off", std::chrono::milliseconds(5000));
  const auto after = localizer_->estimate(why, reachable);
  if (after) r.steps = after->steps - before->steps;
  return r;
}

bool ControllerModule::respond(const ports::Bottle& command, ports::Bottle& reply) {
  return table_->dispatch(command, reply);  // false for a stop word: basicRespond stops
}

bool ControllerModule::interruptModule() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_requested_ = true;
    if (hand_) hand_->stop();
    changed_.notify_all();
  }
  state_in_.interrupt();
  rpc_.interrupt();
  return true;
}

bool ControllerModule::close() {
  rpc_.close();
  state_in_.close();
  command_out_.close();
  localizer_.reset();
  return true;
}

}  // namespace vtloc::controller
