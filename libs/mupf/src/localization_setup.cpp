#include "vtloc/mupf/localization_setup.h"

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

ObjectModel build_object_model(const geometry::TriangleMesh& mesh, const BackendSetup& backend,
                               const std::optional<geometry::Vector3>& viewpoint) {
  ObjectModel m;
  m.exact = std::make_shared<const geometry::ExactBackend>(mesh);
  m.backend = m.exact;
  if (backend.kind == BackendKind::grid) {
    geometry::GridOptions g;
    g.cell_size = backend.grid_cell;
    g.margin = backend.grid_margin;
    m.grid = std::make_shared<const geometry::GridBackend>(m.exact, g);
    m.backend = m.grid;
  }
  // Built once: the ray caster of an open mesh is a tree over its faces.
  if (viewpoint) m.free_space = make_free_space(m.exact, m.grid, *viewpoint);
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
