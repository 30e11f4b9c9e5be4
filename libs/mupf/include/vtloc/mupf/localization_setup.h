#pragma once
// The one assembly of a static localisation, used by the localizer daemon (RPC `localize`) and
// by vtloc-localize: the object model (exact backend, optional grid, free-space term) built once
// per mesh, and a run on a cloud and/or contacts (preprocessing, prior centre, filter,
// schedule). The defaults here are the only ones: the daemon's settings reader and the CLI's
// options take their fallbacks from these structs, so the same cloud and settings give the same
// pose through either.
#include <cstddef>
#include <memory>
#include <optional>
#include <stop_token>
#include <vector>

#include "vtloc/geometry/exact_backend.h"
#include "vtloc/geometry/grid_backend.h"
#include "vtloc/geometry/nearest_point.h"
#include "vtloc/geometry/triangle_mesh.h"
#include "vtloc/mupf/filter_config.h"
#include "vtloc/mupf/localizer.h"

namespace vtloc::mupf {

enum class BackendKind { grid, exact };

/// The nearest-point backend the filter runs on. The exact backend always exists (it polishes
/// the result and signs the free space); the grid interpolates it for speed.
struct BackendSetup {
  BackendKind kind = BackendKind::grid;
  double grid_cell = 0.003;   // m
  double grid_margin = 0.12;  // m around the mesh: far-away particles stay on the grid
};

/// Cloud preprocessing before a visual localisation (contacts are used as given).
struct CloudPreprocessing {
  double voxel = 0.0;          // m; voxel-grid downsampling, 0 = off
  int outlier_neighbours = 0;  // statistical outlier removal: k, 0 = off
  double outlier_std_ratio = 2.0;
  std::size_t max_points = 1000;  // evenly spaced subset kept for the filter
};

/// Applies `p` to a cloud whose points are finite: voxel grid, outlier removal, subset.
std::vector<geometry::Vector3> preprocess_cloud(std::vector<geometry::Vector3> cloud,
                                                const CloudPreprocessing& p);

struct LocalizationSetup {
  FilterConfig filter;                 // particles, seed, noise, prior radius and rotation
  bool prior_center_from_data = true;  // prior centre = centroid of the cloud (or contacts)
  CloudPreprocessing preprocessing;
  LocalizerOptions schedule;                   // refine_backend and free_space come from the model
  std::optional<geometry::Vector3> viewpoint;  // camera (root frame): enables the free space
  double free_space_offset = 0.02;             // m along the ray from each point to the camera
};

/// What is built once per mesh.
struct ObjectModel {
  std::shared_ptr<const geometry::ExactBackend> exact;
  std::shared_ptr<const geometry::GridBackend> grid;             // null with BackendKind::exact
  std::shared_ptr<const geometry::NearestPointBackend> backend;  // the grid, or the exact one
  std::optional<FreeSpace> free_space;  // with a viewpoint: signed rule (closed) or rays (open)
};

ObjectModel build_object_model(const geometry::TriangleMesh& mesh, const BackendSetup& backend,
                               const std::optional<geometry::Vector3>& viewpoint);

/// A visual localisation needs this many distinct points (cells of kDistinctResolution).
inline constexpr std::size_t kMinDistinctCloudPoints = 10;
inline constexpr double kDistinctResolution = 0.001;  // m
/// Points in distinct cells of a `resolution` grid.
std::size_t distinct_points(const std::vector<geometry::Vector3>& points, double resolution);

struct LocalizationRun {
  LocalizationResult result;
  std::size_t cloud_points = 0;  // after preprocessing
  std::size_t contact_points = 0;
};

/// Localises from `cloud` (finite points; preprocessed here) and/or `contacts`. Throws
/// std::invalid_argument when nothing is left to localise from, the cloud has fewer than
/// kMinDistinctCloudPoints distinct points, or the setup is invalid.
LocalizationRun run_localization(const ObjectModel& model, const LocalizationSetup& setup,
                                 std::vector<geometry::Vector3> cloud,
                                 const std::vector<geometry::Vector3>& contacts,
                                 const ProgressFn& progress = {}, std::stop_token stop = {});

}  // namespace vtloc::mupf
