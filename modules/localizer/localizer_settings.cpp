#include "localizer_settings.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "vtloc/ports/output_path.h"
#include "vtloc/ports/settings_reader.h"
#include "vtloc/settings/localization_settings.h"

namespace vtloc::localizer {

namespace {

using ports::ResourceFinder;

using Group = settings::GroupReader;

void read_tracking(const Group& g, LocalizerSettings& s) {
  TrackingSettings& t = s.tracking;
  settings::read_tracking(g, t.setup, s.max_particles);
  t.velocity_timeout = g.positive("velocity_timeout", t.velocity_timeout);
  t.max_dt = g.positive("max_dt", t.max_dt);
  t.max_speed = g.positive("max_speed", t.max_speed);
  t.max_angular_speed = g.positive("max_angular_speed", t.max_angular_speed);
  t.contact_gate = g.positive("contact_gate", t.contact_gate);
}

}  // namespace

const std::vector<std::string>& top_level_keys() {
  static const std::vector<std::string> k = {
      "name",          "mesh",           "mesh_size",      "localize_clouds",  "backend",
      "grid_cell",     "grid_margin",    "period",         "max_cloud_points", "max_contacts",
      "max_particles", "max_coordinate", "publish_period", "output_dir",       "max_record_clouds",
      "filter",        "localize",       "tracking",       "matching",         "grid_far_field",
      "grid_band",     "grid_cache",     "grid_cache_dir"};
  return k;
}
const std::vector<std::string>& tracking_keys() {
  static const std::vector<std::string> k = [] {
    std::vector<std::string> keys = settings::tracking_keys();
    keys.insert(keys.end(),
                {"velocity_timeout", "max_dt", "max_speed", "max_angular_speed", "contact_gate"});
    return keys;
  }();
  return k;
}

LocalizerSettings read_settings(const ResourceFinder& rf) {
  rf.validateKeys(top_level_keys());
  rf.validateGroup("tracking", tracking_keys());
  rf.validateGroup("matching", settings::matching_keys());

  LocalizerSettings s;
  const Group top{rf, rf, ""};
  s.name = rf.getString("name", s.name);
  while (!s.name.empty() && s.name.front() == '/') s.name.erase(s.name.begin());
  if (s.name.empty() || s.name.find_first_of(" \t\n") != std::string::npos)
    ports::throw_setting_error(rf, "", "name", "must be a non-empty port name without spaces");
  s.mesh = rf.getString("mesh", s.mesh);
  if (rf.check("mesh_size")) s.mesh_size = top.positive("mesh_size", 1.0);
  s.backend = settings::read_backend(rf, s.backend);
  s.period = top.positive("period", s.period);
  s.max_cloud_points = static_cast<std::size_t>(
      top.integer("max_cloud_points", static_cast<std::int64_t>(s.max_cloud_points), 1, 4000000));
  s.localize_clouds = static_cast<std::size_t>(
      top.integer("localize_clouds", static_cast<std::int64_t>(s.localize_clouds), 1, 16));
  s.max_contacts = static_cast<std::size_t>(
      top.integer("max_contacts", static_cast<std::int64_t>(s.max_contacts), 1, 10000));
  s.max_particles = static_cast<int>(top.integer("max_particles", s.max_particles, 1, 1000000));
  s.max_coordinate = top.positive("max_coordinate", s.max_coordinate);
  s.publish_period = top.non_negative("publish_period", s.publish_period);
  s.output_dir = ports::read_output_dir(top, "output_dir");
  s.max_record_clouds = static_cast<std::size_t>(
      top.integer("max_record_clouds", static_cast<std::int64_t>(s.max_record_clouds), 0, 1000000));

  settings::read_localization(rf, s.localization, s.max_particles);
  read_tracking(Group{rf, rf.findNestedResourceFinder("tracking"), "tracking"}, s);
  settings::read_matching(Group{rf, rf.findNestedResourceFinder("matching"), "matching"},
                          s.matching);
  return s;
}

}  // namespace vtloc::localizer
