#include "trial.h"

#include <chrono>
#include <cmath>
#include <memory>
#include <numbers>
#include <random>

#include "filters.h"
#include "tracker_rig.h"
#include "vtloc/control/hand_controller.h"
#include "vtloc/geometry/object_library.h"
#include "vtloc/mupf/localization_setup.h"
#include "vtloc/mupf/prior.h"
#include "vtloc/robot/simulated_robot_loop.h"
#include "vtloc/sim/contact_sensor.h"
#include "vtloc/sim/depth_camera.h"
#include "vtloc/sim/thesis_cloud.h"
#include "vtloc/sim/world_errors.h"

namespace vtloc::experiment {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

constexpr double kControlPeriod = 0.01;  // s: controller, contacts and tactile steps at 100 Hz

/// The closed loop of the simulated robot and the controller, advanced one control period at a
/// time. The controller sees the robot as vtloc-controller does: encoder state, touch flags.
struct Loop {
  robot::SimulatedRobot& robot;
  control::HandController& controller;
  TrialRecord& record;
  double physics_s = 0.0;
  control::ControlOutput out;
  const sim::Contacts& contacts() const { return robot.contacts(); }

  void period() {
    const auto t0 = Clock::now();
    out = controller.update(robot.state());
    robot.command(out.command);
    robot.advance(kControlPeriod);
    if (!contacts().fingertips.empty()) record.contacts.push_back(contacts());
    physics_s += seconds_since(t0);
  }
};

std::vector<Vector3> measured_points(const sim::Contacts& c) {
  std::vector<Vector3> points;
  for (const auto& f : c.fingertips) points.push_back(f.point);
  return points;
}

}  // namespace

ObjectModel load_object(const std::string& spec, double largest_side) {
  ObjectModel o;
  o.name = spec;
  o.mesh = largest_side > 0 ? geometry::resolve_object(spec, largest_side)
                            : geometry::resolve_object(spec);
  o.box_symmetric = geometry::is_preset(spec) && geometry::is_box_preset(spec);
  o.mass = o.box_symmetric ? 0.8 : 0.5;  // the thesis's box and mustard bottle
  return o;
}

TrialRecord run_trial(const Options& options, const ObjectModel& object, int index) {
  const auto wall0 = Clock::now();
  TrialRecord record;
  record.index = index;
  record.seed = options.seed + static_cast<std::uint64_t>(index);

  // The world: the thesis pose, perturbed per trial.
  // The world: the thesis pose, perturbed per trial, with the errors of --world (per-trial
  // friction drawn from the trial's seed).
  sim::Scenario scenario = sim::thesis_scenario(object.mesh, object.mass);
  scenario.object.layered_collision = options.layered_collision;
  sim::perturb_thesis_pose(scenario, record.seed, options.perturbation);
  sim::apply_world_errors(options.world, record.seed, scenario);
  sim::World world(scenario);
  sim::ContactSensorConfig sensing;
  sensing.encoder_offset.yaw = options.mismatch_deg * std::numbers::pi / 180.0;
  sim::apply_skin_errors(options.world, sensing);
  robot::SimulatedRobot robot(world, sensing, options.world.encoders, record.seed);
  control::ControllerConfig control_config;
  control_config.drag_along_face_normal = options.drag_along_normal;
  control::HandController controller(scenario.hand.geometry, control_config, object.mesh);
  sim::ThesisCloud thesis_cloud({}, record.seed ^ 0x9e3779b97f4a7c15ULL);
  sim::DepthCameraConfig camera_config;
  sim::apply_camera_errors(options.world, camera_config);
  sim::DepthCamera depth_camera(camera_config, record.seed ^ 0x5851f42d4c957f2dULL);
  Loop loop{robot, controller, record, 0.0, {}};

  // The library's object model on the exact backend (the daemon's default is the grid).
  mupf::BackendSetup exact;
  exact.kind = mupf::BackendKind::exact;
  const mupf::ObjectModel model = mupf::build_object_model(object.mesh, exact, std::nullopt);
  const auto& backend = model.backend;
  const ErrorMetric metric(object.mesh, backend, geometry::symmetries_for_object(object.name), 300,
                           7);
  // --tracker: the set-up's ground-truth tracker on the simulator's colour camera.
  std::optional<TrackerRig> tracker_rig;
  if (options.tracker) tracker_rig.emplace(object.mesh, record.seed);
  std::optional<Pose> tracked_now;  // the tracker's pose of an image taken this period
  auto add_step = [&](const std::string& filter, int step, const std::string& phase,
                      const Pose& estimate, int points, double ms) {
    StepRecord s;
    s.filter = filter;
    s.step = step;
    s.time = world.time();
    s.phase = phase;
    s.truth = world.object_pose();
    s.estimate = estimate;
    s.error = metric(s.truth, estimate);
    if (tracked_now) s.error_to_tracker = metric(*tracked_now, estimate);
    s.points = points;
    s.step_ms = ms;
    record.steps.push_back(std::move(s));
  };

  // The one localisation assembly: the thesis cloud's noise for vision, the thesis prior.
  const mupf::LocalizationSetup setup = localization_setup(options, record.seed);
  const std::string main_name = to_string(options.filters.front());

  // Settle, then take the clouds with the hand at home and localise from the thesis prior.
  world.run_until(0.3);
  std::vector<Vector3> all_points;
  for (int c = 0; c < options.clouds; ++c) {
    while (world.time() < 0.3 + 0.5 * c - 1e-9) loop.period();
    sim::PointCloud cloud = options.depth_camera ? depth_camera.capture(world).object_points
                                                 : thesis_cloud.sample(world);
    all_points.insert(all_points.end(), cloud.points.begin(), cloud.points.end());
    record.clouds.push_back(std::move(cloud));
  }
  const auto t_loc = Clock::now();
  const mupf::LocalizationResult located =
      mupf::run_localization(model, setup, all_points, {}).result;
  const double loc_ms = 1000.0 * seconds_since(t_loc);
  int step = 0;
  add_step(main_name, step++, "visual", located.map, static_cast<int>(all_points.size()),
           loc_ms / std::max(1, located.steps));
  record.localization_ms = loc_ms;
  record.localization_error = record.steps.back().error;
  const PoseError& e = record.localization_error;
  record.localized = e.translation_mm <= kSuccessTranslationMm &&
                     (e.rotation_deg <= kSuccessRotationDeg || e.add_s_mm <= kSuccessAddSMm);

  // Tracking starts from particles around the visual estimate (or around the truth, to isolate
  // tracking from localisation), each with that spread as its covariance.
  const Pose estimate = options.start_from_truth ? world.object_pose() : located.map;
  TrackingStart start;
  start.visual_estimate = estimate;
  start.backend = backend;
  start.model = setup.filter;
  start.tracking = tracking_setup(options);
  start.matching.frame = options.mismatch_frame;
  if (options.start_from_truth) {
    start.tracking.start_position_sigma = 0.002;
    start.tracking.start_rotation_sigma = std::numbers::pi / 180.0;
  }

  // Approach the estimated object (the corner before a rotation).
  const bool rotation = options.scenario == ScenarioKind::rotation;
  controller.approach(estimate, rotation);
  const double approach_end = world.time() + 30.0;
  do {
    loop.period();
  } while (!controller.idle() && world.time() < approach_end);
  record.approached = controller.approach_done();
  if (!record.approached) {
    record.failure =
        controller.message().empty() ? "approach did not finish" : controller.message();
  } else {
    std::vector<std::unique_ptr<TrackingFilter>> filters;
    for (FilterKind k : options.filters) filters.push_back(make_tracking_filter(k, start));
    // Visuo-tactile matching while the hand holds still (only the corrected filter uses it).
    bool matching = false;
    for (const auto& f : filters) matching = matching || f->kind() == FilterKind::corrected;
    if (matching) {
      const double end = world.time() + start.matching.duration;
      while (world.time() < end - 1e-9) {
        loop.period();
        const auto points = measured_points(loop.contacts());
        if (points.size() < start.matching.min_contacts) continue;
        for (auto& f : filters) {
          if (f->kind() != FilterKind::corrected) continue;
          const auto t0 = Clock::now();
          f->match(points);
          add_step(to_string(f->kind()), step, "matching", f->estimate(),
                   static_cast<int>(points.size()), 1000.0 * seconds_since(t0));
        }
        ++step;
      }
      for (const auto& f : filters) {
        const auto c = f->matched_correction();
        if (!c) continue;
        // The encoder offset turns the kinematic hand about the vertical through the wrist; its
        // exact inverse maps the kinematic contacts back onto the true ones.
        const double offset = options.mismatch_deg * std::numbers::pi / 180.0;
        const Vector3 wrist = world.hand_joints().wrist;
        const Pose undo = mupf::rigid_motion(Vector3::Zero(), Vector3(0, 0, -offset), wrist);
        const Vector3 axis = geometry::log_so3(c->orientation);
        record.matched = true;
        record.matched_yaw_deg = axis.z() * 180.0 / std::numbers::pi;
        record.kinematic_yaw_deg = -options.mismatch_deg;
        double sum = 0.0;
        const auto points = measured_points(loop.contacts());
        for (const Vector3& p : points) sum += (c->transform(p) - undo.transform(p)).norm();
        record.matched_residual_mm = points.empty() ? 0.0 : 1000.0 * sum / points.size();
      }
    }
    // Push or rotation with tactile tracking; the input is the commanded fingertip velocity, or
    // the hand's motion as its encoders measured it (--input measured).
    if (rotation) {
      controller.rotate(estimate);
    } else {
      controller.push();
    }
    mupf::InputAccumulator input;
    const double input_gain = 1.0 + options.velocity_bias;  // the filters' input only
    do {
      loop.period();
      tracked_now.reset();
      if (tracker_rig && tracker_rig->due(world.time())) {
        ++record.tracker_images;
        tracked_now = tracker_rig->track(world);
        if (tracked_now)
          record.tracker_to_truth.push_back(metric(world.object_pose(), *tracked_now));
      }
      if (options.measured_input) {
        // The encoders' velocity over the period just run, about the wrist where it began: the
        // rigid motion the encoders saw (what vtloc-simulator publishes on velocity:o).
        const control::RobotState& s = robot.state();
        input.set_velocity(input_gain * s.linear_velocity, input_gain * s.angular_velocity,
                           robot.velocity_pivot());
      } else if (options.angular_input && loop.out.angular_velocity.squaredNorm() > 0.0) {
        // The hand turns about a fixed vertical through the pivot: the rigid motion is that
        // rotation alone (the fingertip's own velocity is a consequence of it, not an extra
        // translation on top of it).
        input.set_velocity(Vector3::Zero(), input_gain * loop.out.angular_velocity, loop.out.pivot);
      } else {
        input.set_velocity(input_gain * loop.out.fingertip_velocity);
      }
      input.advance(kControlPeriod);
      const auto points = measured_points(loop.contacts());
      if (points.size() < 2) continue;  // skipped step: the input keeps accumulating
      const mupf::MotionInput u = input.take();
      for (auto& f : filters) {
        const auto t0 = Clock::now();
        f->track(points, u);
        add_step(to_string(f->kind()), step, "tactile", f->estimate(),
                 static_cast<int>(f->last_points().size()), 1000.0 * seconds_since(t0));
      }
      ++step;
    } while (loop.out.tactile);
  }
  record.ground_truth = world.ground_truth();
  record.simulated_s = world.time();
  record.physics_wall_s = loop.physics_s;
  record.wall_s = seconds_since(wall0);
  return record;
}

}  // namespace vtloc::experiment
