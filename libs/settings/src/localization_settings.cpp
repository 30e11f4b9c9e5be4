#include "vtloc/settings/localization_settings.h"

#include <cmath>
#include <cstdint>
#include <numbers>
#include <stdexcept>

#include "vtloc/ports/settings_reader.h"

namespace vtloc::settings {

using ports::ResourceFinder;

geometry::Vector3 GroupReader::vec3(const std::string& key,
                                    const geometry::Vector3& fallback) const {
  const auto v = finite_numbers(key, {fallback.x(), fallback.y(), fallback.z()});
  return {v[0], v[1], v[2]};
}

geometry::Vector6 GroupReader::vec6_non_negative(const std::string& key,
                                                 const geometry::Vector6& fallback) const {
  const auto v = non_negative_numbers(key, {fallback.data(), fallback.data() + 6});
  return Eigen::Map<const geometry::Vector6>(v.data());
}

namespace {

using Group = GroupReader;

void read_noise(const Group& g, const std::string& prefix, mupf::ModalityNoise& n) {
  n.sigma = g.positive(prefix + "_sigma", n.sigma);
  n.outlier_probability = g.fraction(prefix + "_outlier_probability", n.outlier_probability);
  n.outlier_density = g.positive(prefix + "_outlier_density", n.outlier_density);
}

void read_filter(const Group& g, mupf::LocalizationSetup& s, int max_particles) {
  mupf::FilterConfig& f = s.filter;
  f.particles = static_cast<int>(g.integer("particles", f.particles, 1, max_particles));
  f.seed = static_cast<std::uint64_t>(
      g.integer("seed", static_cast<std::int64_t>(f.seed), 0, INT64_MAX));
  f.unscented.alpha = g.positive("ut_alpha", f.unscented.alpha);
  f.unscented.beta = g.rf.getDouble("ut_beta", f.unscented.beta);
  f.unscented.kappa = g.rf.getDouble("ut_kappa", f.unscented.kappa);
  read_noise(g, "visual", f.visual);
  read_noise(g, "tactile", f.tactile);
  f.robust_update_scale = g.non_negative("robust_update_scale", f.robust_update_scale);
  f.resample_threshold = g.fraction("resample_threshold", f.resample_threshold);
  f.regularise = g.rf.getBool("regularise", f.regularise);
  f.compute_map = g.rf.getBool("compute_map", f.compute_map);
  f.covariance_floor = g.positive("covariance_floor", f.covariance_floor);
  s.prior_center_from_data = !g.rf.check("prior_center");
  f.prior.center = g.vec3("prior_center", f.prior.center);
  f.prior.radius = g.positive("prior_radius", f.prior.radius);
  const std::string rot =
      g.choice("prior_rotation", f.prior.rotation == mupf::PriorRotation::full ? "full" : "thesis",
               {"thesis", "full"});
  f.prior.rotation = rot == "full" ? mupf::PriorRotation::full : mupf::PriorRotation::thesis;
  f.prior.kernel_scale = g.rf.getDouble("prior_kernel_scale", f.prior.kernel_scale);
  try {
    f.validate();
  } catch (const std::invalid_argument& e) {
    ports::throw_setting_error(g.top, g.group(), "", e.what());
  }
}

void read_localize(const Group& g, mupf::LocalizationSetup& s) {
  mupf::LocalizerOptions& o = s.schedule;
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
  o.rotation_hypotheses =
      static_cast<int>(g.integer("rotation_hypotheses", o.rotation_hypotheses, 0, 360));
  o.hypothesis_iterations =
      static_cast<int>(g.integer("hypothesis_iterations", o.hypothesis_iterations, 0, 1000));
  o.hypothesis_points =
      static_cast<int>(g.integer("hypothesis_points", o.hypothesis_points, 0, 100000));
  o.polish_iterations =
      static_cast<int>(g.integer("polish_iterations", o.polish_iterations, 0, 1000));
  o.polish_max_points =
      static_cast<int>(g.integer("polish_max_points", o.polish_max_points, 0, 100000));
  o.keep_particles = static_cast<int>(g.integer("keep_particles", o.keep_particles, 0, 1000000));
  o.keep_after_fraction = g.fraction("keep_after_fraction", o.keep_after_fraction);
  o.rank_points = static_cast<int>(g.integer("rank_points", o.rank_points, 1, 100000));
  if (g.rf.check("viewpoint")) s.viewpoint = g.vec3("viewpoint", geometry::Vector3::Zero());
  mupf::CloudPreprocessing& p = s.preprocessing;
  p.voxel = g.non_negative("voxel", p.voxel);
  p.outlier_neighbours =
      static_cast<int>(g.integer("outlier_neighbours", p.outlier_neighbours, 0, 100));
  p.outlier_std_ratio = g.positive("outlier_std_ratio", p.outlier_std_ratio);
  p.max_points = static_cast<std::size_t>(
      g.integer("max_points", static_cast<std::int64_t>(p.max_points), 1, 1000000));
}

}  // namespace

void read_tracking(const GroupReader& g, mupf::TrackingSetup& t, int max_particles) {
  t.particles = static_cast<int>(g.integer("particles", t.particles, 1, max_particles));
  t.start_position_sigma = g.positive("init_position_sigma", t.start_position_sigma);
  t.start_rotation_sigma =
      g.positive("init_rotation_sigma_deg", t.start_rotation_sigma * 180.0 / std::numbers::pi) *
      std::numbers::pi / 180.0;
  t.process_noise = g.vec6_non_negative("process_noise", t.process_noise);
  t.push_cross_noise_ratio = g.non_negative("push_cross_noise_ratio", t.push_cross_noise_ratio);
  t.push_window = g.non_negative("push_window", t.push_window);
  t.contact_persistence =
      static_cast<int>(g.integer("contact_persistence", t.contact_persistence, 1, 100));
  t.resample_threshold = g.fraction("resample_threshold", t.resample_threshold);
  t.mean_estimate =
      g.choice("estimate", t.mean_estimate ? "mean" : "map", {"mean", "map"}) == "mean";
}

void read_matching(const GroupReader& g, mupf::MatchingSetup& m) {
  m.frame = g.choice("frame", mupf::to_string(m.frame), {"hand", "root"}) == "hand"
                ? mupf::MismatchFrame::hand
                : mupf::MismatchFrame::root;
  m.duration = g.positive("duration", m.duration);
  if (m.duration > 60.0)
    ports::throw_setting_error(g.top, g.group(), "duration", "must be <= 60 s");
  m.min_contacts = static_cast<std::size_t>(
      g.integer("min_contacts", static_cast<std::int64_t>(m.min_contacts), 1, 1000));
}

const std::vector<std::string>& tracking_keys() {
  static const std::vector<std::string> k = {
      "particles",           "init_position_sigma",    "init_rotation_sigma_deg",
      "process_noise",       "push_cross_noise_ratio", "push_window",
      "contact_persistence", "resample_threshold",     "estimate"};
  return k;
}
const std::vector<std::string>& matching_keys() {
  static const std::vector<std::string> k = {"frame", "duration", "min_contacts"};
  return k;
}

const std::vector<std::string>& backend_keys() {
  static const std::vector<std::string> k = {"backend",        "grid_cell", "grid_margin",
                                             "grid_far_field", "grid_band", "grid_cache",
                                             "grid_cache_dir"};
  return k;
}
const std::vector<std::string>& filter_keys() {
  static const std::vector<std::string> k = {"particles",
                                             "seed",
                                             "ut_alpha",
                                             "ut_beta",
                                             "ut_kappa",
                                             "visual_sigma",
                                             "visual_outlier_probability",
                                             "visual_outlier_density",
                                             "tactile_sigma",
                                             "tactile_outlier_probability",
                                             "tactile_outlier_density",
                                             "robust_update_scale",
                                             "resample_threshold",
                                             "regularise",
                                             "compute_map",
                                             "covariance_floor",
                                             "prior_center",
                                             "prior_radius",
                                             "prior_rotation",
                                             "prior_kernel_scale"};
  return k;
}
const std::vector<std::string>& localize_keys() {
  static const std::vector<std::string> k = {"steps",
                                             "points_per_step",
                                             "contacts_per_step",
                                             "sigma_start",
                                             "anneal_fraction",
                                             "burn_in_fraction",
                                             "q_start",
                                             "q_end",
                                             "memory_window",
                                             "refine_iterations",
                                             "refine_max_points",
                                             "viewpoint",
                                             "voxel",
                                             "outlier_neighbours",
                                             "outlier_std_ratio",
                                             "max_points",
                                             "preset",
                                             "rotation_hypotheses",
                                             "hypothesis_iterations",
                                             "hypothesis_points",
                                             "polish_iterations",
                                             "polish_max_points",
                                             "keep_particles",
                                             "keep_after_fraction",
                                             "rank_points"};
  return k;
}

mupf::BackendSetup read_backend(const ResourceFinder& rf, mupf::BackendSetup b) {
  const ports::SettingsReader top(rf);
  const bool grid = b.kind == mupf::BackendKind::grid;
  b.kind = top.choice("backend", grid ? "grid" : "exact", {"grid", "exact"}) == "grid"
               ? mupf::BackendKind::grid
               : mupf::BackendKind::exact;
  b.grid_cell = top.positive("grid_cell", b.grid_cell);
  b.grid_margin = top.non_negative("grid_margin", b.grid_margin);
  b.grid_band = top.non_negative("grid_band", b.grid_band);
  b.grid_cache = rf.getBool("grid_cache", b.grid_cache);
  b.cache_dir = rf.getString("grid_cache_dir", b.cache_dir.string());
  b.far_field =
      top.choice("grid_far_field", b.far_field == geometry::FarField::clamped ? "clamped" : "exact",
                 {"clamped", "exact"}) == "clamped"
          ? geometry::FarField::clamped
          : geometry::FarField::exact;
  return b;
}

void read_localization(const ResourceFinder& rf, mupf::LocalizationSetup& setup,
                       int max_particles) {
  rf.validateGroup("filter", filter_keys());
  rf.validateGroup("localize", localize_keys());
  // The preset first: the other keys of both groups override it.
  const Group localize{rf, rf.findNestedResourceFinder("localize"), "localize"};
  if (localize.rf.check("preset"))
    mupf::apply_preset(
        mupf::preset_from_string(localize.choice(
            "preset", "fast",
            {mupf::to_string(mupf::Preset::fast), mupf::to_string(mupf::Preset::thorough)})),
        setup);
  read_filter(Group{rf, rf.findNestedResourceFinder("filter"), "filter"}, setup, max_particles);
  read_localize(localize, setup);
}

}  // namespace vtloc::settings
