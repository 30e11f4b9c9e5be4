#include "vtloc/control/hand_controller.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace vtloc::control {

std::string_view phase_name(Phase phase) {
  switch (phase) {
    case Phase::idle:
      return "idle";
    case Phase::localize:
      return "localize";
    case Phase::home_fingers:
      return "home-fingers";
    case Phase::home_arm:
      return "home-arm";
    case Phase::approach_arm:
      return "approach-arm";
    case Phase::approach_fingers:
      return "approach-fingers";
    case Phase::push:
      return "push";
    case Phase::pull:
      return "pull";
    case Phase::rotate:
      return "rotate";
  }
  return "unknown";
}

using geometry::FingerGeometry;
using geometry::fingertip_position;

namespace {
Vector3 horizontal(const Vector3& v) { return {v.x(), v.y(), 0.0}; }
}  // namespace

HandController::HandController(HandGeometry hand, ControllerConfig config,
                               geometry::TriangleMesh model)
    : hand_(std::move(hand)), config_(std::move(config)), model_(std::move(model)) {
  if (model_.vertices.empty()) throw std::invalid_argument("hand controller: empty object model");
  if (!(config_.closing_speed > 0) || !(config_.opening_rate > 0) || !(config_.arm_speed > 0) ||
      !(config_.push_duration > 0) || !(config_.pull_duration > 0) ||
      !(config_.rotate_duration > 0)) {
    throw std::invalid_argument("hand controller: speeds and durations must be > 0");
  }
}

void HandController::home() { pending_ = Pending::home; }
void HandController::localize(double duration) {
  pending_ = Pending::localize;
  pending_duration_ = duration;
}
void HandController::approach(const Pose& estimate, bool corner) {
  pending_ = Pending::approach;
  pending_estimate_ = estimate;
  pending_corner_ = corner;
}
void HandController::push() { pending_ = Pending::push; }
void HandController::pull() { pending_ = Pending::pull; }
void HandController::rotate(const Pose& estimate) {
  pending_ = Pending::rotate;
  pending_estimate_ = estimate;
}
void HandController::stop() { pending_ = Pending::stop; }

ApproachPlan HandController::plan_approach(const Pose& estimate, bool corner) const {
  const Vector3 centre = estimate.position;
  // Candidate face normals: the object's horizontal axes (the two most horizontal columns).
  const Eigen::Matrix3d r = estimate.rotation();
  std::array<int, 3> cols = {0, 1, 2};
  std::sort(cols.begin(), cols.end(),
            [&](int a, int b) { return std::abs(r(2, a)) < std::abs(r(2, b)); });
  Vector3 away = horizontal(centre);  // from the robot towards the object
  away = away.norm() > 1e-6 ? away.normalized() : Vector3(-1, 0, 0);
  Vector3 best = away;
  double best_score = -std::numeric_limits<double>::infinity();
  for (int k = 0; k < 2; ++k) {
    Vector3 axis = horizontal(r.col(cols[k]));
    if (axis.norm() < 1e-6) continue;
    axis.normalize();
    for (double sign : {1.0, -1.0}) {
      if (sign * axis.dot(away) > best_score) {
        best_score = sign * axis.dot(away);
        best = sign * axis;
      }
    }
  }
  const Vector3 n = best;
  const Vector3 e = Vector3::UnitZ().cross(n);
  double top = -std::numeric_limits<double>::infinity();
  double bottom = std::numeric_limits<double>::infinity();
  std::vector<Vector3> points;
  points.reserve(model_.vertices.size());
  for (const auto& v : model_.vertices) {
    points.push_back(estimate.transform(v));
    top = std::max(top, points.back().z());
    bottom = std::min(bottom, points.back().z());
  }
  const double knuckle_z = std::max(
      bottom + std::min(0.5 * (top - bottom), config_.max_contact_height) + config_.contact_drop,
      top + config_.top_clearance);
  // Extent of the object at the height where the fingertips will meet it (all of it if no
  // vertex lies in that band, e.g. a box's side faces between its top and bottom vertices).
  const double contact_z = knuckle_z - config_.contact_drop;
  auto extents = [&](bool band) {
    double far = -std::numeric_limits<double>::infinity();
    double e_min = std::numeric_limits<double>::infinity(), e_max = -e_min;
    for (const auto& p : points) {
      if (band && std::abs(p.z() - contact_z) > 0.015) continue;
      far = std::max(far, n.dot(p - centre));
      e_min = std::min(e_min, e.dot(p - centre));
      e_max = std::max(e_max, e.dot(p - centre));
    }
    return std::array<double, 3>{far, e_min, e_max};
  };
  std::array<double, 3> extent = extents(true);
  if (!std::isfinite(extent[0])) extent = extents(false);
  const double far = extent[0], e_min = extent[1], e_max = extent[2];
  ApproachPlan plan;
  plan.face_normal = n;
  plan.top = top;
  plan.yaw = std::atan2(-n.y(), -n.x());  // fingers (pointing along -x at yaw 0) along n
  double shift = 0.0;
  if (corner) {
    // A point at shift s along e turns with velocity rate * z x (s e) = -rate * s * n: it pulls
    // the face towards the robot (-n) when s has the sign of the rate.
    shift = config_.corner_fraction * (e_max - e_min) * (config_.rotate_rate < 0 ? -1.0 : 1.0);
  }
  plan.knuckle = horizontal(centre) + n * (far + config_.knuckle_outset) + e * shift;
  plan.knuckle.z() = knuckle_z;
  const Vector3 base =
      Eigen::AngleAxisd(plan.yaw, Vector3::UnitZ()) * hand_.finger(Finger::middle).base;
  plan.wrist = plan.knuckle - base;
  return plan;
}

Vector3 HandController::drag(const Vector3& delta) const {
  return config_.drag_along_face_normal ? Vector3(-delta.norm() * face_normal_) : delta;
}

double HandController::finger_rate(Finger f) const {
  const FingerGeometry& g = hand_.finger(f);
  return config_.closing_speed / (g.proximal_length + g.distal_length);
}

void HandController::plan_arm(double time, const std::vector<std::pair<Vector3, double>>& points) {
  segments_.clear();
  Vector3 from = ref_.position.wrist;
  double yaw = ref_.position.yaw;
  double t = time;
  for (const auto& [to, to_yaw] : points) {
    ArmSegment s;
    s.path.start = from;
    s.path.delta = to - from;
    // Average speed arm_speed; a minimum-jerk segment peaks at 1.875 times the average.
    s.path.duration = std::max({0.3, s.path.delta.norm() / config_.arm_speed,
                                std::abs(to_yaw - yaw) / config_.arm_yaw_speed});
    s.yaw0 = yaw;
    s.yaw1 = to_yaw;
    s.start = t;
    t += s.path.duration;
    segments_.push_back(s);
    from = to;
    yaw = to_yaw;
  }
}

bool HandController::follow_arm(double time) {
  for (const ArmSegment& s : segments_) {
    const double local = time - s.start;
    if (local >= s.path.duration) continue;
    ref_.position.wrist = s.path.position(local);
    ref_.wrist_velocity = s.path.velocity(local);
    // The yaw follows the same minimum-jerk timing law as the position.
    MinimumJerk law{Vector3::Zero(), Vector3::UnitX(), s.path.duration};
    ref_.position.yaw = s.yaw0 + (s.yaw1 - s.yaw0) * law.position(local).x();
    ref_.yaw_rate = (s.yaw1 - s.yaw0) * law.velocity(local).x();
    return false;
  }
  if (!segments_.empty()) {
    ref_.position.wrist = segments_.back().path.start + segments_.back().path.delta;
    ref_.position.yaw = segments_.back().yaw1;
  }
  ref_.wrist_velocity.setZero();
  ref_.yaw_rate = 0.0;
  return true;
}

void HandController::close_fingers(double dt, const std::array<bool, kFingerCount>& touching,
                                   bool latch, const HandJoints& encoders) {
  for (Finger f : config_.fingers) {
    const auto i = static_cast<std::size_t>(f);
    auto& target = ref_.position.flexion[i];
    if (latch && (latched_[i] || exhausted_[i])) continue;
    touch_count_[i] = touching[i] ? touch_count_[i] + 1 : 0;
    if (touching[i]) {
      // Stop where the finger touches and press slightly: the servo's spring is the grip.
      if (latch && touch_count_[i] >= config_.touch_confirm) {
        latched_[i] = true;
        for (int l = 0; l < 2; ++l) target[l] = encoders.flexion[i][l] + config_.press;
      }
      continue;
    }
    for (int l = 0; l < 2; ++l) {
      target[l] = std::min(target[l] + finger_rate(f) * dt, hand_.flexion_max);
    }
    if (latch && target[0] >= hand_.flexion_max &&
        encoders.flexion[i][0] > hand_.flexion_max - 0.05) {
      exhausted_[i] = true;
    }
  }
}

void HandController::start_pending(double time, const HandJoints& encoders) {
  const Pending p = pending_;
  pending_ = Pending::none;
  message_.clear();
  phase_start_ = time;
  ref_.wrist_velocity.setZero();
  ref_.yaw_rate = 0.0;
  switch (p) {
    case Pending::none:
      return;
    case Pending::stop:
      ref_.position = encoders;
      phase_ = Phase::idle;
      approach_done_ = false;
      return;
    case Pending::localize:
      phase_ = Phase::localize;
      phase_duration_ = pending_duration_;
      return;
    case Pending::home:
      phase_ = Phase::home_fingers;
      approach_done_ = false;
      return;
    case Pending::approach: {
      const ApproachPlan plan = plan_approach(pending_estimate_, pending_corner_);
      face_normal_ = plan.face_normal;
      const double safe = plan.top + config_.clearance;
      Vector3 lift = ref_.position.wrist;
      lift.z() = std::max(lift.z(), safe);
      Vector3 above = plan.wrist;
      above.z() = std::max(plan.wrist.z(), safe);
      plan_arm(time, {{lift, ref_.position.yaw}, {above, plan.yaw}, {plan.wrist, plan.yaw}});
      for (Finger f : config_.fingers) {
        ref_.position.finger(f) = {config_.open_flexion, config_.open_flexion};
      }
      latched_.fill(false);
      touch_count_.fill(0);
      exhausted_.fill(false);
      approach_done_ = false;
      phase_ = Phase::approach_arm;
      return;
    }
    case Pending::push:
      if (!approach_done_) {
        message_ = "push refused: no successful approach";
        phase_ = Phase::idle;
        return;
      }
      approach_done_ = false;
      push_path_ = {ref_.position.wrist, drag(config_.push_delta), config_.push_duration};
      phase_ = Phase::push;
      return;
    case Pending::pull:
      if (!approach_done_) {
        message_ = "pull refused: no successful approach";
        phase_ = Phase::idle;
        return;
      }
      approach_done_ = false;
      pull_path_ = {ref_.position.wrist, drag(config_.pull_delta), config_.pull_duration};
      phase_ = Phase::pull;
      return;
    case Pending::rotate: {
      const Vector3 centre = horizontal(pending_estimate_.position);
      const Vector3 tip = fingertip_position(hand_, encoders, config_.pushing_finger);
      tip_rotation_ = {centre, tip, config_.rotate_rate, config_.rotate_duration};
      wrist_rotation_ = {centre, ref_.position.wrist, config_.rotate_rate, config_.rotate_duration};
      yaw_at_start_ = ref_.position.yaw;
      approach_done_ = false;
      phase_ = Phase::rotate;
      return;
    }
  }
}

ControlOutput HandController::update(const RobotState& state) {
  const double time = state.time;
  const std::array<bool, kFingerCount>& touching = state.touching;
  const HandJoints encoders = joints_of(state, initialised_ ? ref_.position.yaw : 0.0);
  if (!initialised_) {
    ref_.position = encoders;
    home_ = config_.home.value_or(encoders);
    last_time_ = time;
    initialised_ = true;
  }
  const double dt = std::max(0.0, time - last_time_);
  last_time_ = time;
  if (pending_ != Pending::none) start_pending(time, encoders);
  const double t = time - phase_start_;
  ControlOutput out;
  switch (phase_) {
    case Phase::idle:
      break;
    case Phase::localize:
      if (t >= phase_duration_) phase_ = Phase::idle;
      break;
    case Phase::home_fingers: {
      bool open = true;
      for (Finger f : kAllFingers) {
        for (int l = 0; l < 2; ++l) {
          double& q = ref_.position.finger(f)[l];
          const double goal = home_.finger(f)[l];
          const double step = config_.opening_rate * dt;
          q = q > goal ? std::max(goal, q - step) : std::min(goal, q + step);
          open = open && std::abs(q - goal) < 1e-9 && std::abs(encoders.finger(f)[l] - goal) < 0.05;
        }
      }
      if (open || t > 5.0) {
        Vector3 lift = ref_.position.wrist;
        lift.z() += config_.clearance;
        Vector3 above = home_.wrist;
        above.z() = std::max(above.z(), lift.z());
        plan_arm(time, {{lift, ref_.position.yaw}, {above, home_.yaw}, {home_.wrist, home_.yaw}});
        phase_ = Phase::home_arm;
      }
      break;
    }
    case Phase::home_arm:
      if (follow_arm(time)) phase_ = Phase::idle;
      break;
    case Phase::approach_arm:
      if (follow_arm(time)) {
        phase_ = Phase::approach_fingers;
        phase_start_ = time;
      }
      break;
    case Phase::approach_fingers: {
      close_fingers(dt, touching, true, encoders);
      bool all = true;
      int touching_count = 0;
      for (Finger f : config_.fingers) {
        const auto i = static_cast<std::size_t>(f);
        all = all && (latched_[i] || exhausted_[i]);
        touching_count += latched_[i];
      }
      const int needed = std::min<int>(config_.min_touching, config_.fingers.size());
      if (all && touching_count >= needed) {
        approach_done_ = true;
        phase_ = Phase::idle;
      } else if (all) {
        message_ =
            "approach failed: fewer than " + std::to_string(needed) + " fingers touched the object";
        phase_ = Phase::idle;
      } else if (t > config_.approach_timeout) {
        message_ = "approach failed: not every finger touched within the timeout";
        phase_ = Phase::idle;
      }
      break;
    }
    case Phase::push:
      ref_.position.wrist = push_path_.position(t);
      ref_.wrist_velocity = push_path_.velocity(t);
      out.fingertip_velocity = horizontal(ref_.wrist_velocity);
      close_fingers(dt, touching, false, encoders);
      out.tactile = true;
      if (t >= config_.push_duration) {
        ref_.wrist_velocity.setZero();
        out.fingertip_velocity.setZero();
        phase_ = Phase::idle;
      }
      break;
    case Phase::pull:
      ref_.position.wrist = pull_path_.position(t);
      ref_.wrist_velocity = pull_path_.velocity(t);
      out.fingertip_velocity = horizontal(ref_.wrist_velocity);
      close_fingers(dt, touching, false, encoders);
      out.tactile = true;
      if (t >= config_.pull_duration) {
        ref_.wrist_velocity.setZero();
        out.fingertip_velocity.setZero();
        phase_ = Phase::idle;
      }
      break;
    case Phase::rotate:
      // The whole hand turns rigidly about the vertical through the estimated centre.
      ref_.position.wrist = wrist_rotation_.position(t);
      ref_.wrist_velocity = wrist_rotation_.velocity(t);
      ref_.position.yaw = yaw_at_start_ + wrist_rotation_.angle(t);
      ref_.yaw_rate = t < config_.rotate_duration ? config_.rotate_rate : 0.0;
      out.fingertip_velocity = horizontal(tip_rotation_.velocity(t));
      out.pivot = tip_rotation_.centre;
      if (t < config_.rotate_duration) out.angular_velocity = {0.0, 0.0, config_.rotate_rate};
      close_fingers(dt, touching, false, encoders);
      out.tactile = true;
      if (t >= config_.rotate_duration) {
        ref_.wrist_velocity.setZero();
        ref_.yaw_rate = 0.0;
        out.fingertip_velocity.setZero();
        phase_ = Phase::idle;
      }
      break;
  }
  if (phase_ == Phase::idle || phase_ == Phase::localize || phase_ == Phase::approach_fingers) {
    ref_.wrist_velocity.setZero();
    ref_.yaw_rate = 0.0;
  }
  out.command.wrist = wrist_pose(ref_.position.wrist, ref_.position.yaw);
  out.command.linear_velocity = ref_.wrist_velocity;
  out.command.angular_velocity = {0.0, 0.0, ref_.yaw_rate};
  out.command.fingers = ref_.position.flexion;
  out.phase = phase_;
  return out;
}

}  // namespace vtloc::control
