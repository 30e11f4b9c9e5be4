#include "vtloc/robot/robot_messages.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace vtloc::robot {

namespace {

constexpr std::size_t kFingerValues = 2 * control::kFingerCount;

void add_group(ports::Bottle& out, const char* key, std::initializer_list<double> values) {
  ports::Bottle& l = out.addList();
  l.addString(key);
  for (double v : values) l.addFloat64(v);
}

/// The `count` finite numbers of the group headed by `key`; empty when the group is absent.
std::vector<double> numbers(const ports::Bottle& message, const char* key, std::size_t count) {
  const ports::Bottle g = message.findGroup(key);
  if (g.empty()) return {};
  if (g.size() != count + 1) {
    throw std::invalid_argument(std::string("(") + key + " ...) needs " + std::to_string(count) +
                                " numbers, got " + std::to_string(g.size() - 1));
  }
  std::vector<double> v(count);
  for (std::size_t i = 0; i < count; ++i) {
    const ports::Value& x = g.get(i + 1);
    if (!x.isNumber())
      throw std::invalid_argument(std::string("(") + key + " ...) holds a non-number");
    v[i] = x.asFloat64();
    if (!std::isfinite(v[i]))
      throw std::invalid_argument(std::string("(") + key + " ...) holds a non-finite number");
  }
  return v;
}

std::vector<double> required(const ports::Bottle& message, const char* key, std::size_t count) {
  std::vector<double> v = numbers(message, key, count);
  if (v.empty()) throw std::invalid_argument(std::string("missing (") + key + " ...)");
  return v;
}

control::Pose pose_of(const std::vector<double>& v) {
  const Eigen::Quaterniond q(v[6], v[3], v[4], v[5]);
  // A unit quaternion up to the rounding of a text or float32 peer.
  if (!(std::abs(q.norm() - 1.0) < 1e-3))
    throw std::invalid_argument("(wrist ...) quaternion is not of unit norm");
  control::Pose p;
  p.position = {v[0], v[1], v[2]};
  p.orientation = q.normalized();
  return p;
}

control::FingerJoints fingers_of(const std::vector<double>& v) {
  control::FingerJoints f{};
  for (std::size_t i = 0; i < kFingerValues; ++i) f[i / 2][i % 2] = v[i];
  return f;
}

void add_pose(ports::Bottle& out, const control::Pose& p) {
  const auto& q = p.orientation;
  add_group(out, "wrist",
            {p.position.x(), p.position.y(), p.position.z(), q.x(), q.y(), q.z(), q.w()});
}

void add_velocity(ports::Bottle& out, const control::Vector3& v, const control::Vector3& w) {
  add_group(out, "velocity", {v.x(), v.y(), v.z(), w.x(), w.y(), w.z()});
}

void add_fingers(ports::Bottle& out, const control::FingerJoints& f) {
  ports::Bottle& l = out.addList();
  l.addString("fingers");
  for (const auto& finger : f) {
    for (double q : finger) l.addFloat64(q);
  }
}

}  // namespace

void write_state(const control::RobotState& state, ports::Bottle& out) {
  out.clear();
  add_pose(out, state.wrist);
  add_velocity(out, state.linear_velocity, state.angular_velocity);
  add_fingers(out, state.fingers);
  ports::Bottle& t = out.addList();
  t.addString("touch");
  for (bool b : state.touching) t.addInt32(b ? 1 : 0);
}

control::RobotState read_state(const ports::Bottle& message, double time) {
  if (!std::isfinite(time)) throw std::invalid_argument("state time is not finite");
  control::RobotState s;
  s.time = time;
  s.wrist = pose_of(required(message, "wrist", 7));
  const auto v = required(message, "velocity", 6);
  s.linear_velocity = {v[0], v[1], v[2]};
  s.angular_velocity = {v[3], v[4], v[5]};
  s.fingers = fingers_of(required(message, "fingers", kFingerValues));
  const auto t = required(message, "touch", control::kFingerCount);
  for (std::size_t i = 0; i < control::kFingerCount; ++i) {
    if (t[i] != 0.0 && t[i] != 1.0)
      throw std::invalid_argument("(touch ...) values must be 0 or 1");
    s.touching[i] = t[i] == 1.0;
  }
  return s;
}

void write_command(const control::RobotCommand& command, ports::Bottle& out) {
  out.clear();
  add_pose(out, command.wrist);
  add_velocity(out, command.linear_velocity, command.angular_velocity);
  add_fingers(out, command.fingers);
}

CommandMessage read_command(const ports::Bottle& message) {
  CommandMessage c;
  c.wrist = pose_of(required(message, "wrist", 7));
  const auto v = numbers(message, "velocity", 6);
  if (!v.empty()) {
    c.linear_velocity = {v[0], v[1], v[2]};
    c.angular_velocity = {v[3], v[4], v[5]};
  }
  const auto f = numbers(message, "fingers", kFingerValues);
  if (!f.empty()) c.fingers = fingers_of(f);
  return c;
}

}  // namespace vtloc::robot
