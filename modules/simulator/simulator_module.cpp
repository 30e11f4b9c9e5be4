#include "simulator_module.h"

#include <cmath>
#include <cstdio>

#include "vtloc/ports/rpc_reply.h"

namespace vtloc::simulator {

const ports::LogComponent& simulator_log() {
  static const ports::LogComponent log("vtloc-simulator");
  return log;
}

SimulatorModule::SimulatorModule() = default;
SimulatorModule::~SimulatorModule() = default;

bool SimulatorModule::configure(ports::ResourceFinder& rf) {
  // Errors propagate: RFModule prints them as one line "/<name>: configuration failed: why".
  setName(settings_.name);
  settings_ = read_settings(rf);
  setName(settings_.name);
  sim_ = std::make_unique<Simulation>(settings_);
  cloud_port_.open(getName("cloud:o"));
  contacts_port_.open(getName("contacts:o"));
  velocity_port_.open(getName("velocity:o"));
  ground_truth_port_.open(getName("ground_truth:o"));
  attach(rpc_);
  rpc_.open(getName("rpc"));
  wall_start_ = Clock::now();
  sim_start_ = sim_->time();
  simulator_log().info("running " + settings_.object + " (seed " + std::to_string(settings_.seed) +
                       ", real-time factor " +
                       (settings_.real_time_factor > 0 ? std::to_string(settings_.real_time_factor)
                                                       : std::string("as fast as possible")) +
                       ")");
  return true;
}

double SimulatorModule::getPeriod() {
  // As fast as possible still pauses 1 ms per cycle so that RPC requests get the lock.
  return settings_.real_time_factor > 0 ? settings_.period : 0.001;
}

bool SimulatorModule::updateModule() {
  std::unique_lock<std::mutex> lock(mutex_);
  double target = sim_->time() + settings_.fast_step;
  if (settings_.real_time_factor > 0) {
    const double wall = std::chrono::duration<double>(Clock::now() - wall_start_).count();
    target = sim_start_ + settings_.real_time_factor * wall;
    // More than half a second behind: drop the backlog instead of bursting through it.
    const double backlog = target - sim_->time();
    if (backlog > 0.5) {
      simulator_log().warn("falling behind real time by " + std::to_string(backlog) +
                           " s; resynchronising");
      wall_start_ = Clock::now();
      sim_start_ = sim_->time();
      target = sim_->time() + settings_.control_period;
    }
  }
  while (sim_->time() + 0.5 * settings_.control_period < target && !isStopping()) {
    const TickOutput out = sim_->tick();
    publish(out);
    if (out.control.phase != sim::Phase::idle || !last_phase_.empty()) {
      const std::string name = sim_->phase_name();
      if (name != last_phase_) {
        std::string note = sim_->controller_message();
        simulator_log().info("t=" + std::to_string(out.time) + " s: phase " + name +
                             (note.empty() ? "" : " (" + note + ")"));
        last_phase_ = name;
      }
    }
  }
  return true;
}

void SimulatorModule::publish(const TickOutput& out) {
  const ports::Stamp stamp{seq_++, out.time};
  const auto& p = out.ground_truth;
  if (p) {
    auto& b = ground_truth_port_.prepare();
    b.clear();
    const auto& q = p->pose.orientation;
    for (double v : {p->pose.position.x(), p->pose.position.y(), p->pose.position.z(), q.x(), q.y(),
                     q.z(), q.w()})
      b.addFloat64(v);
    ground_truth_port_.setEnvelope(stamp);
    ground_truth_port_.write();
    ++ground_truths_;
  }
  if (out.cloud) {
    auto& c = cloud_port_.prepare();
    c.points.clear();
    for (const auto& x : out.cloud->points)
      c.points.push_back(
          {static_cast<float>(x.x()), static_cast<float>(x.y()), static_cast<float>(x.z())});
    c.width = static_cast<std::int32_t>(c.points.size());
    c.height = 1;
    cloud_port_.setEnvelope(stamp);
    cloud_port_.write();
    ++clouds_;
  }
  if (!out.contacts.fingertips.empty()) {
    auto& b = contacts_port_.prepare();
    b.clear();
    for (const auto& f : out.contacts.fingertips) {
      auto& l = b.addList();
      l.addFloat64(f.point.x());
      l.addFloat64(f.point.y());
      l.addFloat64(f.point.z());
    }
    contacts_port_.setEnvelope(stamp);
    contacts_port_.write();
    ++contact_messages_;
  }
  auto& v = velocity_port_.prepare();
  const auto& u = out.control.fingertip_velocity;
  v.values = {u.x(), u.y(), u.z()};
  velocity_port_.setEnvelope(stamp);
  velocity_port_.write();
}

void SimulatorModule::reset() {
  sim_ = std::make_unique<Simulation>(settings_);
  wall_start_ = Clock::now();
  sim_start_ = sim_->time();
  last_phase_.clear();
}

ports::Bottle SimulatorModule::status() const {
  using ports::rpc::add_pair;
  ports::Bottle b;
  ports::rpc::ok(b);
  add_pair(b, "time", sim_->time());
  add_pair(b, "phase", sim_->phase_name());
  auto add_pose = [](ports::Bottle& l, const geometry::Pose& p) {
    for (double v : {p.position.x(), p.position.y(), p.position.z(), p.orientation.x(),
                     p.orientation.y(), p.orientation.z(), p.orientation.w()})
      l.addFloat64(v);
  };
  add_pose(ports::rpc::add_key(b, "ground_truth"), sim_->object_pose());
  ports::Bottle& estimate = ports::rpc::add_key(b, "estimate");
  if (sim_->estimate()) add_pose(estimate, *sim_->estimate());
  add_pair(b, "clouds", clouds_);
  add_pair(b, "ground_truths", ground_truths_);
  add_pair(b, "contact_messages", contact_messages_);
  add_pair(b, "message", sim_->controller_message());
  return b;
}

bool SimulatorModule::respond(const ports::Bottle& command, ports::Bottle& reply) {
  const std::string cmd = ports::rpc::command_word(command);
  if (ports::rpc::is_stop_word(cmd)) return false;  // basicRespond: [bye] and stop
  auto fail = [&](const std::string& why) {
    ports::rpc::fail(reply, why);
    return true;
  };
  std::lock_guard<std::mutex> lock(mutex_);
  try {
    if (cmd == "help") {
      ports::rpc::many(
          reply, {"help: this list", "reset: rebuild the world at time 0 (same seed)",
                  "phase NAME: localize [duration], approach, approach-corner, push, pull, "
                  "rotate, home, stop",
                  "set-estimate x y z qx qy qz qw: object pose for approach and rotate",
                  "status: time, phase, ground truth, estimate, message counts", "quit: stop"});
      return true;
    }
    if (cmd == "reset") {
      reset();
      ports::rpc::ok(reply);
      return true;
    }
    if (cmd == "status") {
      reply = status();
      return true;
    }
    if (cmd == "set-estimate") {
      if (command.size() != 8) return fail("set-estimate expects x y z qx qy qz qw");
      double v[7];
      for (std::size_t i = 0; i < 7; ++i) {
        if (!command.get(i + 1).isNumber()) return fail("set-estimate: values must be numbers");
        v[i] = command.get(i + 1).asFloat64();
        if (!std::isfinite(v[i])) return fail("set-estimate: values must be finite");
      }
      Eigen::Quaterniond q(v[6], v[3], v[4], v[5]);
      if (q.norm() < 1e-6) return fail("set-estimate: zero quaternion");
      geometry::Pose p;
      p.position = {v[0], v[1], v[2]};
      p.orientation = q.normalized();
      sim_->set_estimate(p);
      ports::rpc::ok(reply);
      return true;
    }
    if (cmd == "phase") {
      if (command.size() < 2) return fail("phase expects a name (see help)");
      const std::string name = command.get(1).asString();
      double duration = 0.0;
      if (name == "localize" && command.size() == 3) {
        duration = command.get(2).asFloat64(-1.0);
        if (!(duration > 0) || !std::isfinite(duration))
          return fail("phase localize: duration must be > 0");
      }
      sim_->start_phase(name, duration);
      ports::rpc::ok(reply);
      reply.addString(name);
      return true;
    }
  } catch (const std::exception& e) {
    return fail(e.what());
  }
  ports::rpc::fail_unknown(reply, command);
  return true;
}

bool SimulatorModule::close() {
  rpc_.close();
  cloud_port_.close();
  contacts_port_.close();
  velocity_port_.close();
  ground_truth_port_.close();
  return true;
}

}  // namespace vtloc::simulator
