#include "simulator_module.h"

#include <cmath>
#include <cstdio>

#include "vtloc/ports/rpc_reply.h"

namespace vtloc::simulator {

const ports::LogComponent& simulator_log() {
  static const ports::LogComponent log("vtloc-simulator");
  return log;
}

SimulatorModule::SimulatorModule()
    : commands_table_({
          {"reset", "reset: rebuild the world at time 0 (same seed)",
           [this](const ports::Bottle&, ports::Bottle& reply) {
             reset();
             ports::rpc::ok(reply);
           }},
          {"status", "status: time, ground truth, wrist, message counts, command age",
           [this](const ports::Bottle&, ports::Bottle& reply) { reply = status(); }},
      }) {}

SimulatorModule::~SimulatorModule() = default;

bool SimulatorModule::configure(ports::ResourceFinder& rf) {
  // Errors propagate: RFModule prints them as one line "/<name>: configuration failed: why".
  setName(settings_.name);
  settings_ = read_settings(rf);
  setName(settings_.name);
  sim_ = std::make_unique<Simulation>(settings_);
  ports::PortOptions command_opts;
  command_opts.max_message_bytes = 4096;  // a command is about 300 bytes
  cloud_port_.open(getName("cloud:o"));
  contacts_port_.open(getName("contacts:o"));
  state_port_.open(getName("right_hand/state:o"));
  velocity_port_.open(getName("velocity:o"));
  ground_truth_port_.open(getName("ground_truth:o"));
  clock_port_.open(getName("clock:o"));
  command_port_.open(getName("right_hand/command:i"), command_opts);
  if (settings_.images.enabled) {
    rgb_port_.open(getName("camera/rgb:o"));
    depth_port_.open(getName("camera/depth:o"));
    make_images();
  }
  command_port_.useCallback([this](ports::Bottle& b) { onCommand(b); });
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
    if (out.image_due && images_) images_->offer(sim_->world(), settings_.real_time_factor == 0);
  }
  if (object_on_table_ && !sim_->object_on_table()) {
    object_on_table_ = false;
    const geometry::Vector3 p = sim_->object_pose().position;
    simulator_log().warn("the object left the table (now at " + std::to_string(p.x()) + " " +
                         std::to_string(p.y()) + " " + std::to_string(p.z()) +
                         " in the root frame, on the floor); send reset to restore the scene");
  }
  return true;
}

void SimulatorModule::onCommand(ports::Bottle& b) {
  robot::CommandMessage c;
  try {
    c = robot::read_command(b);
  } catch (const std::exception& e) {
    command_log_.ignored(e.what());
    return;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  sim_->command(c);
  ++commands_;
}

void SimulatorModule::publish(const TickOutput& out) {
  const ports::Stamp stamp{seq_++, out.time};
  {
    // The simulated time as YARP's network clock (YARP_CLOCK=/<name>/clock:o) reads it: the
    // same time as every envelope of this tick, so modules that follow it and the stamps agree.
    const double whole = std::floor(out.time);
    auto& b = clock_port_.prepare();
    b.clear();
    b.addInt32(static_cast<std::int32_t>(whole));
    b.addInt32(
        static_cast<std::int32_t>(std::min(std::lround((out.time - whole) * 1e9), 999999999L)));
    clock_port_.write();
  }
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
  // An empty cloud (the object out of the camera's view) is not sent: YARP's readers refuse it.
  if (out.cloud && !out.cloud->points.empty()) {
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
  robot::write_state(out.state, state_port_.prepare());
  state_port_.setEnvelope(stamp);
  state_port_.write();
  // The hand's rigid motion as the encoders measure it over the last control period: the wrist's
  // velocity and the angular velocity about the wrist where the period began (the rotation
  // about it, then the translation, move the wrist exactly as its encoders saw).
  auto& v = velocity_port_.prepare();
  const auto& s = out.state;
  const auto& w = out.velocity_pivot;
  v.values = {s.linear_velocity.x(),
              s.linear_velocity.y(),
              s.linear_velocity.z(),
              s.angular_velocity.x(),
              s.angular_velocity.y(),
              s.angular_velocity.z(),
              w.x(),
              w.y(),
              w.z()};
  velocity_port_.setEnvelope(stamp);
  velocity_port_.write();
}

void SimulatorModule::make_images() {
  images_ = std::make_unique<CameraImages>(
      settings_.images, sim_->world(), settings_.seed ^ 0x94d049bb133111ebULL,
      [this](const sim::RgbdImage& image) { publish_image(image); });
}

void SimulatorModule::publish_image(const sim::RgbdImage& image) {
  const ports::Stamp stamp{image_seq_++, image.time};
  auto& rgb = rgb_port_.prepare();
  rgb.resize(image.width, image.height);
  for (std::size_t i = 0; i < rgb.pixels.size(); ++i)
    rgb.pixels[i] = {image.rgb[3 * i], image.rgb[3 * i + 1], image.rgb[3 * i + 2]};
  rgb_port_.setEnvelope(stamp);
  rgb_port_.write();
  auto& depth = depth_port_.prepare();
  depth.width = image.width;
  depth.height = image.height;
  depth.pixels = image.depth;
  depth_port_.setEnvelope(stamp);
  depth_port_.write();
}

void SimulatorModule::reset() {
  std::lock_guard<std::mutex> lock(mutex_);
  images_.reset();  // its snapshot belongs to the old world
  sim_ = std::make_unique<Simulation>(settings_);
  if (settings_.images.enabled) make_images();
  object_on_table_ = sim_->object_on_table();
  wall_start_ = Clock::now();
  sim_start_ = sim_->time();
}

ports::Bottle SimulatorModule::status() const {
  using ports::rpc::add_pair;
  std::lock_guard<std::mutex> lock(mutex_);
  ports::Bottle b;
  ports::rpc::ok(b);
  add_pair(b, "time", sim_->time());
  auto add_pose = [](ports::Bottle& l, const geometry::Pose& p) {
    for (double v : {p.position.x(), p.position.y(), p.position.z(), p.orientation.x(),
                     p.orientation.y(), p.orientation.z(), p.orientation.w()})
      l.addFloat64(v);
  };
  add_pose(ports::rpc::add_key(b, "ground_truth"), sim_->object_pose());
  add_pose(ports::rpc::add_key(b, "wrist"), sim_->state().wrist);
  add_pair(b, "object_on_table", std::string(sim_->object_on_table() ? "yes" : "no"));
  add_pair(b, "clouds", clouds_);
  add_pair(b, "ground_truths", ground_truths_);
  add_pair(b, "contact_messages", contact_messages_);
  add_pair(b, "commands", commands_);
  add_pair(b, "command_age", sim_->command_age());
  add_pair(b, "ignored_commands", command_log_.total());
  if (images_) {
    add_pair(b, "images", images_->rendered());
    add_pair(b, "dropped_images", images_->dropped());
  }
  return b;
}

bool SimulatorModule::respond(const ports::Bottle& command, ports::Bottle& reply) {
  try {
    if (commands_table_.dispatch(command, reply)) return true;
  } catch (const std::exception& e) {
    ports::rpc::fail(reply, e.what());
    return true;
  }
  return false;  // a stop word: basicRespond says [bye] and stops
}

bool SimulatorModule::interruptModule() {
  command_port_.interrupt();
  rpc_.interrupt();
  return true;
}

bool SimulatorModule::close() {
  images_.reset();
  rpc_.close();
  rgb_port_.close();
  depth_port_.close();
  command_port_.close();
  cloud_port_.close();
  contacts_port_.close();
  state_port_.close();
  velocity_port_.close();
  ground_truth_port_.close();
  clock_port_.close();
  return true;
}

}  // namespace vtloc::simulator
