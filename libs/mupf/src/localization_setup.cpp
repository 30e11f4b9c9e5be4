#include "vtloc/mupf/localization_setup.h"

#include <chrono>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <unordered_set>

#include "vtloc/mupf/free_space.h"
#include "vtloc/mupf/preprocessing.h"

namespace vtloc::mupf {

std::vector<geometry::Vector3> preprocess_cloud(std::vector<geometry::Vector3> cloud,
                                                const CloudPreprocessing& p) {
  if (p.voxel > 0) cloud = voxel_downsample(cloud, p.voxel);
  if (p.outlier_neighbours > 0 && cloud.size() > static_cast<std::size_t>(p.outlier_neighbours))
    cloud = remove_statistical_outliers(cloud, p.outlier_neighbours, p.outlier_std_ratio);
  return evenly_spaced_subset(cloud, p.max_points);
}

LocalizerOptions preset_schedule(Preset preset) {
  LocalizerOptions o;  // its defaults are the thorough schedule
  if (preset == Preset::thorough) return o;
  o.steps = 20;
  o.keep_particles = 40;
  o.keep_after_fraction = 0.2;
  o.refine_iterations = 40;  // converged (the loop stops once the trust region has collapsed)
  o.hypothesis_iterations = 4;
  o.hypothesis_points = 150;
  o.polish_iterations = 2;
  o.polish_max_points = 600;
  return o;
}

int preset_particles(Preset preset) { return preset == Preset::fast ? 200 : 300; }

FilterConfig preset_filter(Preset preset) {
  FilterConfig f;
  f.particles = preset_particles(preset);
  return f;
}

void apply_preset(Preset preset, LocalizationSetup& setup) {
  setup.schedule = preset_schedule(preset);
  setup.filter.particles = preset_particles(preset);
}

const char* to_string(Preset preset) { return preset == Preset::fast ? "fast" : "thorough"; }

Preset preset_from_string(const std::string& name) {
  if (name == "fast") return Preset::fast;
  if (name == "thorough") return Preset::thorough;
  throw std::invalid_argument("preset must be fast or thorough, got '" + name + "'");
}

ObjectModel build_object_model(const geometry::TriangleMesh& mesh, const BackendSetup& backend,
                               const std::optional<geometry::Vector3>& viewpoint) {
  using Clock = std::chrono::steady_clock;
  const auto seconds_since = [](Clock::time_point t) {
    return std::chrono::duration<double>(Clock::now() - t).count();
  };
  ObjectModel m;
  auto t = Clock::now();
  m.exact = std::make_shared<const geometry::ExactBackend>(mesh);
  m.backend = m.exact;
  m.timings.exact = seconds_since(t);
  if (backend.kind == BackendKind::grid) {
    t = Clock::now();
    geometry::GridOptions g;
    g.cell_size = backend.grid_cell;
    g.margin = backend.grid_margin;
    g.far_field = backend.far_field;
    g.band = backend.grid_band;
    const std::filesystem::path dir = !backend.grid_cache         ? std::filesystem::path()
                                      : backend.cache_dir.empty() ? geometry::default_cache_dir()
                                                                  : backend.cache_dir;
    m.grid = geometry::load_or_build_grid(m.exact, g, dir, m.grid_cache);
    m.backend = m.grid;
    m.timings.grid = seconds_since(t);
  }
  // Built once: the ray caster of an open mesh is a tree over its faces.
  t = Clock::now();
  if (viewpoint) m.free_space = make_free_space(m.exact, m.grid, *viewpoint);
  m.timings.free_space = seconds_since(t);
  return m;
}

std::size_t distinct_points(const std::vector<geometry::Vector3>& points, double resolution) {
  std::unordered_set<std::uint64_t> cells;
  for (const auto& p : points) {
    // 21 bits per axis of the cell index (±1 km at 1 mm): enough to tell points apart.
    std::uint64_t key = 0;
    for (int a = 0; a < 3; ++a) {
      const auto i = static_cast<std::int64_t>(std::floor(p[a] / resolution));
      key = (key << 21) ^ (static_cast<std::uint64_t>(i) & 0x1FFFFF);
    }
    cells.insert(key);
  }
  return cells.size();
}

LocalizationRun run_localization(const ObjectModel& model, const LocalizationSetup& setup,
                                 std::vector<geometry::Vector3> cloud,
                                 const std::vector<geometry::Vector3>& contacts,
                                 const ProgressFn& progress, std::stop_token stop) {
  LocalizationRun run;
  if (!cloud.empty()) {
    cloud = preprocess_cloud(std::move(cloud), setup.preprocessing);
    if (cloud.empty()) throw std::invalid_argument("no points left after preprocessing");
    // A cloud of one point, or of one point repeated, fits any pose touching it.
    const std::size_t distinct = distinct_points(cloud, kDistinctResolution);
    if (distinct < kMinDistinctCloudPoints)
      throw std::invalid_argument("the cloud has " + std::to_string(distinct) +
                                  " distinct points (at 1 mm); at least " +
                                  std::to_string(kMinDistinctCloudPoints) + " are needed");
  }
  if (cloud.empty() && contacts.empty())
    throw std::invalid_argument("nothing to localise from: no cloud and no contacts");
  FilterConfig config = setup.filter;
  if (setup.prior_center_from_data) {
    const auto& pts = cloud.empty() ? contacts : cloud;
    geometry::Vector3 c = geometry::Vector3::Zero();
    for (const auto& p : pts) c += p;
    config.prior.center = c / static_cast<double>(pts.size());
  }
  config.validate();
  LocalizerOptions options = setup.schedule;
  options.refine_backend = model.exact;
  options.free_space = {};
  if (model.free_space) {
    options.free_space = *model.free_space;
    options.free_space.offset = setup.free_space_offset;
  }
  run.cloud_points = cloud.size();
  run.contact_points = contacts.size();
  run.result = localize(config, model.backend, cloud, contacts, options, progress, stop);
  return run;
}

}  // namespace vtloc::mupf
