#include "localizer_settings.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "vtloc/ports/settings_reader.h"

namespace vtloc::localizer {

namespace {

using ports::ResourceFinder;

// The localizer's reads: ports::SettingsReader plus Eigen vectors; `top` locates errors that
// concern a whole group (FilterConfig::validate()).
struct Group : ports::SettingsReader {
  Group(const ResourceFinder& top_rf, ResourceFinder group_rf, std::string group_name)
      : SettingsReader(std::move(group_rf), std::move(group_name)), top(top_rf) {}
  const ResourceFinder& top;
  const ResourceFinder& rf = finder();

  geometry::Vector3 vec3(const std::string& key, const geometry::Vector3& fallback) const {
    const auto v = finite_numbers(key, {fallback.x(), fallback.y(), fallback.z()});
    return {v[0], v[1], v[2]};
  }
  geometry::Vector6 vec6_non_negative(const std::string& key,
                                      const geometry::Vector6& fallback) const {
    const auto v = non_negative_numbers(key, {fallback.data(), fallback.data() + 6});
    return Eigen::Map<const geometry::Vector6>(v.data());
  }
};

void read_noise(const Group& g, const std::string& prefix, mupf::ModalityNoise& n) {
  n.sigma = g.positive(prefix + "_sigma", n.sigma);
  n.outlier_probability = g.fraction(prefix + "_outlier_probability", n.outlier_probability);
  n.outlier_density = g.positive(prefix + "_outlier_density", n.outlier_density);
}

void read_filter(const Group& g, LocalizerSettings& s) {
  mupf::FilterConfig& f = s.filter;
  f.particles = static_cast<int>(g.integer("particles", 200, 1, s.max_particles));
  f.seed = static_cast<std::uint64_t>(g.integer("seed", 1, 0, INT64_MAX));
  f.unscented.alpha = g.positive("ut_alpha", f.unscented.alpha);
  f.unscented.beta = g.rf.getDouble("ut_beta", f.unscented.beta);
  f.unscented.kappa = g.rf.getDouble("ut_kappa", f.unscented.kappa);
  f.process_noise = g.vec6_non_negative("process_noise", f.process_noise);
  read_noise(g, "visual", f.visual);
  read_noise(g, "tactile", f.tactile);
  f.robust_update_scale = g.non_negative("robust_update_scale", f.robust_update_scale);
  f.correction = g.rf.getBool("correction", f.correction);
  f.resample_threshold = g.fraction("resample_threshold", f.resample_threshold);
  f.resample_min_step = static_cast<int>(g.integer("resample_min_step", 0, 0, 1000000));
  f.burn_in_steps = static_cast<int>(g.integer("burn_in_steps", 0, 0, 1000000));
  f.regularise = g.rf.getBool("regularise", f.regularise);
  f.compute_map = g.rf.getBool("compute_map", f.compute_map);
  const std::string memory =
      g.choice("memory", mupf::to_string(f.memory), {"off", "static_object", "motion_compensated"});
  f.memory = memory == "off"             ? mupf::MemoryMode::off
             : memory == "static_object" ? mupf::MemoryMode::static_object
                                         : mupf::MemoryMode::motion_compensated;
  f.memory_window = static_cast<int>(g.integer("memory_window", f.memory_window, 1, 1000));
  f.covariance_floor = g.positive("covariance_floor", f.covariance_floor);
  s.prior_center_from_cloud = !g.rf.check("prior_center");
  f.prior.center = g.vec3("prior_center", f.prior.center);
  f.prior.radius = g.positive("prior_radius", 0.2);
  const std::string rot = g.choice("prior_rotation", "thesis", {"thesis", "full"});
  f.prior.rotation = rot == "full" ? mupf::PriorRotation::full : mupf::PriorRotation::thesis;
  f.prior.kernel_scale = g.rf.getDouble("prior_kernel_scale", f.prior.kernel_scale);
  try {
    f.validate();
  } catch (const std::invalid_argument& e) {
    ports::throw_setting_error(g.top, g.group(), "", e.what());
  }
}

void read_localize(const Group& g, LocalizerSettings& s) {
  mupf::LocalizerOptions& o = s.localize;
  o.steps = static_cast<int>(g.integer("steps", o.steps, 1, 10000));
  o.points_per_step = static_cast<int>(g.integer("points_per_step", o.points_per_step, 1, 100000));
  o.contacts_per_step =
      static_cast<int>(g.integer("contacts_per_step", o.contacts_per_step, 1, 1000));
  o.sigma_start = g.positive("sigma_start", o.sigma_start);
  o.anneal_fraction = g.fraction("anneal_fraction", o.anneal_fraction);
  o.burn_in_fraction = g.fraction("burn_in_fraction", o.burn_in_fraction);
  o.q_start = g.vec6_non_negative("q_start", o.q_start);
  o.q_end = g.vec6_non_negative("q_end", o.q_end);
  o.memory_window = static_cast<int>(g.integer("memory_window", o.memory_window, 1, 1000));
  o.refine_iterations =
      static_cast<int>(g.integer("refine_iterations", o.refine_iterations, 0, 1000));
  o.refine_max_points =
      static_cast<int>(g.integer("refine_max_points", o.refine_max_points, 1, 100000));
  if (g.rf.check("viewpoint")) s.viewpoint = g.vec3("viewpoint", geometry::Vector3::Zero());
  CloudPreprocessing& p = s.preprocessing;
  p.voxel = g.non_negative("voxel", p.voxel);
  p.outlier_neighbours = static_cast<int>(g.integer("outlier_neighbours", 0, 0, 100));
  p.outlier_std_ratio = g.positive("outlier_std_ratio", p.outlier_std_ratio);
  p.max_points = static_cast<std::size_t>(
      g.integer("max_points", static_cast<std::int64_t>(p.max_points), 1, 1000000));
}

void read_tracking(const Group& g, LocalizerSettings& s) {
  TrackingSettings& t = s.tracking;
  t.particles = static_cast<int>(g.integer("particles", 0, 0, s.max_particles));
  t.init_position_sigma = g.positive("init_position_sigma", t.init_position_sigma);
  t.init_rotation_sigma =
      g.positive("init_rotation_sigma_deg", t.init_rotation_sigma * 180.0 / std::numbers::pi) *
      std::numbers::pi / 180.0;
  t.process_noise = g.vec6_non_negative("process_noise", t.process_noise);
  t.velocity_timeout = g.positive("velocity_timeout", t.velocity_timeout);
  t.max_dt = g.positive("max_dt", t.max_dt);
  t.mean_estimate =
      g.choice("estimate", t.mean_estimate ? "mean" : "map", {"mean", "map"}) == "mean";
}

}  // namespace

const std::vector<std::string>& top_level_keys() {
  static const std::vector<std::string> k = {
      "name",           "mesh",           "mesh_size",        "backend",      "grid_cell",
      "grid_margin",    "period",         "max_cloud_points", "max_contacts", "max_particles",
      "max_coordinate", "publish_period", "filter",           "localize",     "tracking"};
  return k;
}
const std::vector<std::string>& filter_keys() {
  static const std::vector<std::string> k = {"particles",
                                             "seed",
                                             "ut_alpha",
                                             "ut_beta",
                                             "ut_kappa",
                                             "process_noise",
                                             "visual_sigma",
                                             "visual_outlier_probability",
                                             "visual_outlier_density",
                                             "tactile_sigma",
                                             "tactile_outlier_probability",
                                             "tactile_outlier_density",
                                             "robust_update_scale",
                                             "correction",
                                             "resample_threshold",
                                             "resample_min_step",
                                             "burn_in_steps",
                                             "regularise",
                                             "compute_map",
                                             "memory",
                                             "memory_window",
                                             "covariance_floor",
                                             "prior_center",
                                             "prior_radius",
                                             "prior_rotation",
                                             "prior_kernel_scale"};
  return k;
}
const std::vector<std::string>& localize_keys() {
  static const std::vector<std::string> k = {
      "steps",           "points_per_step",    "contacts_per_step", "sigma_start",
      "anneal_fraction", "burn_in_fraction",   "q_start",           "q_end",
      "memory_window",   "refine_iterations",  "refine_max_points", "viewpoint",
      "voxel",           "outlier_neighbours", "outlier_std_ratio", "max_points"};
  return k;
}
const std::vector<std::string>& tracking_keys() {
  static const std::vector<std::string> k = {
      "particles",     "init_position_sigma", "init_rotation_sigma_deg",
      "process_noise", "velocity_timeout",    "max_dt",
      "estimate"};
  return k;
}

LocalizerSettings read_settings(const ResourceFinder& rf) {
  rf.validateKeys(top_level_keys());
  rf.validateGroup("filter", filter_keys());
  rf.validateGroup("localize", localize_keys());
  rf.validateGroup("tracking", tracking_keys());

  LocalizerSettings s;
  const Group top{rf, rf, ""};
  s.name = rf.getString("name", s.name);
  while (!s.name.empty() && s.name.front() == '/') s.name.erase(s.name.begin());
  if (s.name.empty() || s.name.find_first_of(" \t\n") != std::string::npos)
    ports::throw_setting_error(rf, "", "name", "must be a non-empty port name without spaces");
  s.mesh = rf.getString("mesh", s.mesh);
  if (rf.check("mesh_size")) s.mesh_size = top.positive("mesh_size", 1.0);
  s.backend = top.choice("backend", s.backend, {"grid", "exact"});
  s.grid_cell = top.positive("grid_cell", s.grid_cell);
  s.grid_margin = top.non_negative("grid_margin", s.grid_margin);
  s.period = top.positive("period", s.period);
  s.max_cloud_points = static_cast<std::size_t>(
      top.integer("max_cloud_points", static_cast<std::int64_t>(s.max_cloud_points), 1, 4000000));
  s.max_contacts = static_cast<std::size_t>(
      top.integer("max_contacts", static_cast<std::int64_t>(s.max_contacts), 1, 10000));
  s.max_particles = static_cast<int>(top.integer("max_particles", s.max_particles, 1, 1000000));
  s.max_coordinate = top.positive("max_coordinate", s.max_coordinate);
  s.publish_period = top.non_negative("publish_period", s.publish_period);

  read_filter(Group{rf, rf.findNestedResourceFinder("filter"), "filter"}, s);
  read_localize(Group{rf, rf.findNestedResourceFinder("localize"), "localize"}, s);
  read_tracking(Group{rf, rf.findNestedResourceFinder("tracking"), "tracking"}, s);
  return s;
}

}  // namespace vtloc::localizer
