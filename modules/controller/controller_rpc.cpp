// The RPC commands of vtloc-controller. Phase commands reply when the phase has ended: [ok] NAME
// followed by (key value) pairs saying what happened, or [fail] and one string saying why.
#include <cmath>
#include <numbers>

#include "controller_module.h"
#include "vtloc/ports/rpc_reply.h"

namespace vtloc::controller {

namespace {

using ports::rpc::add_key;
using ports::rpc::add_pair;

void add_pose(ports::Bottle& reply, const std::string& key, const geometry::Pose& p) {
  ports::Bottle& l = add_key(reply, key);
  for (double v : {p.position.x(), p.position.y(), p.position.z(), p.orientation.x(),
                   p.orientation.y(), p.orientation.z(), p.orientation.w()})
    l.addFloat64(v);
}

}  // namespace

std::vector<ports::rpc::Command> ControllerModule::command_table() {
  auto phase = [this](const std::string& name, std::function<PhaseResult()> run) {
    return [this, name, run](const ports::Bottle&, ports::Bottle& reply) {
      exclusive(name, reply, [&](ports::Bottle& r) { report_phase(name, run(), r); });
    };
  };
  return {
      {"status", "status: phase, command in progress, approach done, robot time and counters",
       [this](const ports::Bottle&, ports::Bottle& reply) { rpc_status(reply); }},
      {"home", "home: fingers open, wrist back to its start-up pose",
       phase("home", [this] { return home(); })},
      {"localize", "localize: visual localisation by the localizer; replies with the estimate",
       [this](const ports::Bottle&, ports::Bottle& reply) {
         exclusive("localize", reply, [&](ports::Bottle& r) {
           geometry::Pose estimate;
           const PhaseResult p = localize(estimate);
           report_phase("localize", p, r);
           if (p.ok) add_pose(r, "estimate", estimate);
         });
       }},
      {"approach", "approach: hand behind the estimated object's far face, fingers close on it",
       phase("approach", [this] { return approach(false); })},
      {"approach-corner", "approach-corner: the same, shifted along the face (before rotate)",
       phase("approach-corner", [this] { return approach(true); })},
      {"push", "push: minimum-jerk drag towards the robot while the localizer tracks",
       phase("push", [this] { return drag("push"); })},
      {"pull", "pull: constant-velocity drag towards the robot while the localizer tracks",
       phase("pull", [this] { return drag("pull"); })},
      {"rotate", "rotate: turn the object about its estimated centre while the localizer tracks",
       phase("rotate", [this] { return drag("rotate"); })},
      {"match", "match: visuo-tactile matching by the localizer (its RPC match)",
       [this](const ports::Bottle&, ports::Bottle& reply) { rpc_match(reply); }},
      {"stop", "stop: stop the hand and interrupt the command in progress",
       [this](const ports::Bottle&, ports::Bottle& reply) { rpc_stop(reply); }},
      {"run",
       "run translation|rotation [corrected]: home, localize, approach, push or rotate "
       "(corrected: with the visuo-tactile mismatch correction, matched before the motion)",
       [this](const ports::Bottle& c, ports::Bottle& reply) { rpc_run(c, reply); }},
  };
}

void ControllerModule::exclusive(const std::string& name, ports::Bottle& reply,
                                 const std::function<void(ports::Bottle&)>& body) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!busy_.empty()) {
      ports::rpc::fail(reply, "busy: " + busy_ + " is running (send stop first)");
      return;
    }
    busy_ = name;
    stop_requested_ = false;
  }
  struct Release {
    ControllerModule& m;
    ~Release() {
      std::lock_guard<std::mutex> lock(m.mutex_);
      m.busy_.clear();
    }
  } release{*this};
  reply.clear();
  body(reply);
  std::lock_guard<std::mutex> lock(mutex_);
  last_result_ = reply.toString();
}

void ControllerModule::report_phase(const std::string& name, const PhaseResult& r,
                                    ports::Bottle& reply) {
  if (!r.ok) {
    ports::rpc::fail(reply, name + ": " + r.why);
    return;
  }
  ports::rpc::ok(reply);
  reply.addString(name);
  add_pair(reply, "duration", r.duration);
  ports::Bottle& d = add_key(reply, "displacement");
  for (int i = 0; i < 3; ++i) d.addFloat64(r.displacement[i]);
  add_pair(reply, "distance", r.displacement.norm());
  add_pair(reply, "yaw_change_deg", r.yaw_change * 180.0 / std::numbers::pi);
  if (r.steps >= 0) add_pair(reply, "steps", static_cast<std::int64_t>(r.steps));
}

void ControllerModule::rpc_status(ports::Bottle& reply) {
  std::lock_guard<std::mutex> lock(mutex_);
  ports::rpc::ok(reply);
  add_pair(reply, "phase", std::string(control::phase_name(hand_->phase())));
  add_pair(reply, "busy", busy_.empty() ? std::string("none") : busy_);
  add_pair(reply, "approach_done", hand_->approach_done() ? 1 : 0);
  add_pair(reply, "robot_time", state_ ? state_->time : -1.0);
  add_pair(reply, "states", states_);
  add_pair(reply, "ignored_states", state_log_.total());
  add_pair(reply, "commands", commands_sent_);
  if (state_) add_pose(reply, "wrist", state_->wrist);
  add_pair(reply, "last", last_result_);
}

void ControllerModule::rpc_stop(ports::Bottle& reply) {
  std::string interrupted;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    interrupted = busy_;
    stop_requested_ = !busy_.empty();
    hand_->stop();
    changed_.notify_all();
  }
  // Tracking ends with the motion; best effort (the localizer may be the reason for the stop).
  localizer_->call("tactile-off", std::chrono::milliseconds(2000));
  ports::rpc::ok(reply);
  reply.addString("stop");
  add_pair(reply, "interrupted", interrupted.empty() ? std::string("none") : interrupted);
}

void ControllerModule::rpc_match(ports::Bottle& reply) {
  exclusive("match", reply, [&](ports::Bottle& r) {
    const LocalizerReply m = localizer_->call("match", std::chrono::milliseconds(30000));
    if (!m.ok) {
      ports::rpc::fail(r, "match: " + (m.reachable ? "localizer: " + m.why : m.why));
      return;
    }
    r = m.reply;
  });
}

void ControllerModule::rpc_run(const ports::Bottle& command, ports::Bottle& reply) {
  const std::string scenario = command.get(1).asString();
  const bool corrected = command.size() == 3 && command.get(2).asString() == "corrected";
  if ((command.size() != 2 && !corrected) ||
      (scenario != "translation" && scenario != "rotation")) {
    ports::rpc::fail(reply, "usage: run translation|rotation [corrected]");
    return;
  }
  const bool rotation = scenario == "rotation";
  exclusive("run " + scenario, reply, [&](ports::Bottle& r) {
    // The thesis sequence; each step's report is kept, the first failure ends the run.
    ports::Bottle steps;
    auto step = [&](const std::string& name, const PhaseResult& p) {
      ports::Bottle one;
      report_phase(name, p, one);
      if (!p.ok) {
        ports::rpc::fail(r, "run " + scenario + ": " + one.get(1).asString());
        return false;
      }
      ports::Bottle& l = steps.addList();
      l.append(one.tail());
      return true;
    };
    geometry::Pose estimate;
    if (!step("home", home())) return;
    if (!step("localize", localize(estimate))) return;
    const std::string approach_name = rotation ? "approach-corner" : "approach";
    if (!step(approach_name, approach(rotation))) return;
    const std::string drag_name = rotation ? "rotate" : "push";
    ports::Bottle matched;
    if (!step(drag_name, drag(drag_name, corrected, &matched))) return;
    if (corrected) {  // the localizer's match reply: (steps N) (correction x y z rx ry rz)
      ports::Bottle& l = steps.addList();
      l.addString("match");
      l.append(matched.tail());
    }
    ports::rpc::ok(r);
    r.addString("run " + scenario);
    r.append(steps);
  });
}

}  // namespace vtloc::controller
