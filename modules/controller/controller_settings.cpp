#include "controller_settings.h"

#include <numbers>

#include "vtloc/ports/settings_reader.h"

namespace vtloc::controller {

ControllerSettings read_settings(const ports::ResourceFinder& rf) {
  rf.validateKeys({"name", "localizer", "object", "period", "state_timeout", "localize_timeout",
                   "poll_period", "control", "workspace"});
  rf.validateGroup("control", {"closing_speed", "push_distance", "push_duration", "pull_distance",
                               "pull_duration", "rotate_rate_deg", "rotate_duration",
                               "approach_timeout", "drag_along_normal"});
  ControllerSettings s;
  const ports::SettingsReader top(rf);
  s.name = rf.getString("name", s.name);
  if (s.name.empty() || s.name.front() == '/') top.fail("name", "must be a plain port prefix");
  s.localizer = rf.getString("localizer", s.localizer);
  if (s.localizer.empty() || s.localizer.front() != '/')
    top.fail("localizer", "must be a port name starting with /");
  s.object = rf.getString("object", s.object);
  s.period = top.positive("period", s.period);
  s.state_timeout = top.positive("state_timeout", s.state_timeout);
  s.localize_timeout = top.positive("localize_timeout", s.localize_timeout);
  s.poll_period = top.positive("poll_period", s.poll_period);

  const auto control_rf = rf.findNestedResourceFinder("control");
  const ports::SettingsReader c(control_rf, "control");
  control::ControllerConfig& k = s.control;
  k.closing_speed = c.positive("closing_speed", k.closing_speed);
  // Drags towards the robot: along the far face's normal, or +x in the root frame (the thesis).
  k.push_delta.x() = c.positive("push_distance", k.push_delta.x());
  k.push_duration = c.positive("push_duration", k.push_duration);
  k.pull_delta.x() = c.positive("pull_distance", k.pull_delta.x());
  k.pull_duration = c.positive("pull_duration", k.pull_duration);
  constexpr double kDeg = std::numbers::pi / 180.0;
  k.rotate_rate = c.in_range("rotate_rate_deg", k.rotate_rate / kDeg, -90.0, 90.0) * kDeg;
  if (k.rotate_rate == 0.0) c.fail("rotate_rate_deg", "must not be 0");
  k.rotate_duration = c.positive("rotate_duration", k.rotate_duration);
  k.approach_timeout = c.positive("approach_timeout", k.approach_timeout);
  k.drag_along_face_normal = control_rf.getBool("drag_along_normal", k.drag_along_face_normal);

  rf.validateGroup("workspace", {"min", "max"});
  const ports::SettingsReader w(rf.findNestedResourceFinder("workspace"), "workspace");
  const auto v = [](const geometry::Vector3& p) {
    return std::vector<double>{p.x(), p.y(), p.z()};
  };
  const std::vector<double> lo = w.finite_numbers("min", v(s.workspace.min));
  const std::vector<double> hi = w.finite_numbers("max", v(s.workspace.max));
  s.workspace.min = {lo[0], lo[1], lo[2]};
  s.workspace.max = {hi[0], hi[1], hi[2]};
  if (!(s.workspace.min.array() < s.workspace.max.array()).all())
    w.fail("max", "must be above min on every axis");
  return s;
}

}  // namespace vtloc::controller
