#pragma once
// The hand's state machine for the thesis's control phases. It is independent of the filter and
// of the robot's implementation: it takes the current object estimate as input when a phase needs
// one (approach, rotate), reads the robot's state (robot.h) once per control period and answers
// with the robot command, plus the commanded velocity of the pushing fingertip (root frame,
// z = 0), the input the thesis gave the filter during touch.
//
// Phases: localize (hand away, clouds are taken), approach (wrist above the estimated object,
// fingers reaching beyond its far face, then fingers close until each touches), approach-corner
// (the same, shifted along the far edge), push (minimum-jerk), pull (constant velocity), rotate
// (the hand turns about the vertical through the estimated centre), follow (during push, pull and
// rotate every finger that loses contact closes again), home (fingers open, wrist back home).
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "vtloc/control/robot.h"
#include "vtloc/control/trajectories.h"
#include "vtloc/geometry/triangle_mesh.h"

namespace vtloc::control {

enum class Phase {
  idle,
  localize,
  home_fingers,
  home_arm,
  approach_arm,
  approach_fingers,
  push,
  pull,
  rotate
};
std::string_view phase_name(Phase phase);

struct ControllerConfig {
  std::vector<Finger> fingers = {Finger::index, Finger::middle, Finger::ring};
  Finger pushing_finger = Finger::middle;  // its velocity is the filter's input
  double closing_speed = 0.02;             // fingertip speed while closing (m/s)
  double opening_rate = 1.75;              // joint rate while opening (rad/s, 100 deg/s)
  double open_flexion = 0.17;              // both joints when open (rad)
  double press = 0.015;  // target beyond the touching angle (rad): grip force, kept below friction
  double approach_timeout = 15.0;  // fingers approach (s)
  /// The approach succeeds when every finger touches or is fully closed without touching (it
  /// passed beside a narrow object), and at least this many touch.
  int min_touching = 2;
  /// A finger latches once its skin has reported touch in this many consecutive updates (it
  /// stops closing from the first): a single spurious reading of the skin does not stop it.
  int touch_confirm = 3;
  // Approach geometry: the middle knuckle sits `knuckle_outset` beyond the far face (the palm
  // stays outside the object's footprint), high enough that the curling fingertip, which drops
  // about `contact_drop` below the knuckle before it comes back, meets the face at
  // min(half the object's height, max_contact_height) above its bottom. Transfers happen
  // `clearance` above the estimated top.
  // The palm lies over the object, so the knuckle stays at least `top_clearance` above the top:
  // tall objects are hooked below their top, and the far face is taken at the contact height.
  double knuckle_outset = 0.02;
  double contact_drop = 0.043;
  double max_contact_height = 0.08;
  double top_clearance = 0.015;
  double clearance = 0.06;
  double corner_fraction = 0.25;  // shift along the far edge for approach-corner (of its length)
  double arm_speed = 0.15;        // average wrist speed of transfers (m/s)
  double arm_yaw_speed = 1.0;     // rad/s
  // Thesis trajectories (root frame: +x is towards the robot).
  Vector3 push_delta{0.17, 0.0, 0.0};
  /// Drag along the far face's inward normal (|push_delta| and |pull_delta| long) instead of
  /// along the root-frame deltas. The thesis dragged along root +x whatever the object's yaw,
  /// which with the thesis yaw pulls 34 degrees off the face normal and turns the box by about
  /// 25 degrees (vtloc-experiment --drag-x, vtloc-controller [control] drag_along_normal false).
  bool drag_along_face_normal = true;
  double push_duration = 4.0;
  Vector3 pull_delta{0.10, 0.0, 0.0};
  double pull_duration = 2.0;
  double rotate_rate = -0.2617993877991494;  // -15 deg/s
  double rotate_duration = 4.0;
  /// Wrist and finger joints of `home`; unset: the state at the first update (as the thesis
  /// recorded the arm's pose at start-up).
  std::optional<HandJoints> home;
};

struct ControlOutput {
  RobotCommand command;
  /// Commanded velocity of the pushing fingertip in the root frame with z = 0 (the filter input).
  Vector3 fingertip_velocity = Vector3::Zero();
  /// Commanded angular velocity of the hand (root frame) and the point it turns about: non-zero
  /// only while rotating. The thesis fed only the linear velocity to the filter.
  Vector3 angular_velocity = Vector3::Zero();
  Vector3 pivot = Vector3::Zero();
  /// True while a push, pull or rotation runs: the filter tracks with touch.
  bool tactile = false;
  Phase phase = Phase::idle;
};

/// Where an approach puts the hand for a given estimate.
struct ApproachPlan {
  Vector3 wrist = Vector3::Zero();
  double yaw = 0.0;
  Vector3 face_normal = Vector3::Zero();  // horizontal outward normal of the far face
  Vector3 knuckle = Vector3::Zero();      // middle knuckle target
  double top = 0.0;                       // estimated top height (root z)
};

class HandController {
 public:
  HandController(HandGeometry hand, ControllerConfig config, geometry::TriangleMesh model);

  // Commands start at the next update(). They replace the running phase.
  void home();
  void localize(double duration);
  void approach(const Pose& estimate, bool corner = false);
  void push();
  void pull();
  void rotate(const Pose& estimate);
  void stop();

  /// One control period: the phase advances to `state.time` and returns the command.
  ControlOutput update(const RobotState& state);

  Phase phase() const { return phase_; }
  bool idle() const { return phase_ == Phase::idle && pending_ == Pending::none; }
  bool approach_done() const { return approach_done_; }
  /// Why the last phase ended early (empty if it did not).
  const std::string& message() const { return message_; }
  ApproachPlan plan_approach(const Pose& estimate, bool corner) const;
  /// The wrist's drag in a push (or a pull), root frame: the object's planned displacement.
  Vector3 planned_drag(bool push) const {
    return drag(push ? config_.push_delta : config_.pull_delta);
  }

 private:
  enum class Pending { none, home, localize, approach, push, pull, rotate, stop };
  /// Joint-space references of the reduced hand (wrist slides and yaw, fingers).
  struct Reference {
    HandJoints position;
    Vector3 wrist_velocity = Vector3::Zero();
    double yaw_rate = 0.0;
  };
  struct ArmSegment {
    MinimumJerk path;
    double yaw0 = 0.0, yaw1 = 0.0;
    double start = 0.0;
  };
  void start_pending(double time, const HandJoints& encoders);
  void plan_arm(double time, const std::vector<std::pair<Vector3, double>>& waypoints);
  bool follow_arm(double time);  // true when the segments are done
  void close_fingers(double dt, const std::array<bool, kFingerCount>& touching, bool latch,
                     const HandJoints& encoders);
  double finger_rate(Finger f) const;
  Vector3 drag(const Vector3& delta) const;

  HandGeometry hand_;
  ControllerConfig config_;
  geometry::TriangleMesh model_;
  Phase phase_ = Phase::idle;
  Pending pending_ = Pending::none;
  Pose pending_estimate_;
  bool pending_corner_ = false;
  double pending_duration_ = 0.0;
  bool initialised_ = false;
  double last_time_ = 0.0;
  double phase_start_ = 0.0;
  double phase_duration_ = 0.0;
  bool approach_done_ = false;
  std::string message_;
  Reference ref_;
  HandJoints home_;
  std::vector<ArmSegment> segments_;
  std::array<bool, kFingerCount> latched_{};
  std::array<int, kFingerCount> touch_count_{};  // consecutive touching updates per finger
  std::array<bool, kFingerCount> exhausted_{};   // closed to the limit without touching
  MinimumJerk push_path_;
  ConstantVelocity pull_path_;
  VerticalRotation tip_rotation_, wrist_rotation_;
  double yaw_at_start_ = 0.0;
  Vector3 face_normal_ = Vector3(-1, 0, 0);  // of the last approach
};

}  // namespace vtloc::control
