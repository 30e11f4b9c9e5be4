#pragma once
// The one assembly of a static localisation, used by the localizer daemon (RPC `localize`) and
// by vtloc-localize: the object model (exact backend, optional grid, free-space term) built once
// per mesh, and a run on a cloud and/or contacts (preprocessing, prior centre, filter,
// schedule). The defaults here are the only ones: the daemon's settings reader and the CLI's
// options take their fallbacks from these structs, so the same cloud and settings give the same
// pose through either.
#include <cstddef>
#include <filesystem>
#include <memory>
#include <optional>
#include <stop_token>
#include <string>
#include <vector>

#include "vtloc/geometry/exact_backend.h"
#include "vtloc/geometry/grid_backend.h"
#include "vtloc/geometry/grid_cache.h"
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
  double grid_margin = 0.05;  // m around the mesh (beyond: far_field)
  /// Beyond the margin: the grid's answer at the clamped query (the prior's far particles only
  /// need a direction), or the exact backend.
  geometry::FarField far_field = geometry::FarField::clamped;
  /// Nodes within grid_band of the surface exact, the others blended from a 3× coarser exact
  /// lattice (geometry::GridOptions::band); 0: every node from an exact query (slower build).
  double grid_band = 0.01;  // m
  /// The grid cache (vtloc/geometry/grid_cache.h): on by default, in cache_dir or, when that is
  /// empty, geometry::default_cache_dir().
  bool grid_cache = true;
  std::filesystem::path cache_dir;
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

/// Ready-made schedules. `fast` (the default of LocalizationSetup, so of the tools and the
/// daemon): 200 particles of which the best 40 go on after a fifth of 20 steps, a converged
/// refinement, the rotation hypotheses screened on few points, a short exact polish. `thorough`
/// (the schedule before the fast one, for hard cases): 300 particles throughout 30 steps, every
/// hypothesis and the polish on all the refinement's points.
enum class Preset { fast, thorough };
/// "fast" or "thorough"; preset_from_string throws std::invalid_argument on anything else.
const char* to_string(Preset preset);
Preset preset_from_string(const std::string& name);
/// The preset's schedule, and its particle count.
LocalizerOptions preset_schedule(Preset preset);
int preset_particles(Preset preset);
/// FilterConfig with the preset's particle count.
FilterConfig preset_filter(Preset preset);

struct LocalizationSetup {
  FilterConfig filter = preset_filter(Preset::fast);  // particles, seed, noise, prior
  bool prior_center_from_data = true;  // prior centre = centroid of the cloud (or contacts)
  CloudPreprocessing preprocessing;
  LocalizerOptions schedule = preset_schedule(Preset::fast);  // backends: from the model
  std::optional<geometry::Vector3> viewpoint;  // camera (root frame): enables the free space
  double free_space_offset = 0.02;             // m along the ray from each point to the camera
};

/// Where building an object model's time went (wall seconds).
struct ModelTimings {
  double exact = 0.0;       // the exact backend (AABB tree, sign rule)
  double grid = 0.0;        // the grid (built, or read from the cache)
  double free_space = 0.0;  // the free-space term
};

/// Replaces the schedule and the particle count of `setup` by the preset's (the measurement
/// model, prior, preprocessing and free space stay).
void apply_preset(Preset preset, LocalizationSetup& setup);
inline LocalizationSetup localization_preset(Preset preset) {
  LocalizationSetup s;
  apply_preset(preset, s);
  return s;
}

/// What is built once per mesh.
struct ObjectModel {
  std::shared_ptr<const geometry::ExactBackend> exact;
  std::shared_ptr<const geometry::GridBackend> grid;             // null with BackendKind::exact
  std::shared_ptr<const geometry::NearestPointBackend> backend;  // the grid, or the exact one
  std::optional<FreeSpace> free_space;  // with a viewpoint: signed rule (closed) or rays (open)
  ModelTimings timings;
  geometry::GridCacheOutcome grid_cache;  // status off with BackendKind::exact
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
