// vtloc-localize: localise a static object from a PLY cloud and/or contact CSV with the MUPF.
#include <tbb/global_control.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "../common/cli_numbers.h"
#include "vtloc/geometry/object_library.h"
#include "vtloc/geometry/point_cloud.h"
#include "vtloc/mupf/localization_setup.h"
#include "vtloc/mupf/preprocessing.h"
#include "vtloc/ports/ini_error.h"
#include "vtloc/ports/resource_finder.h"
#include "vtloc/settings/localization_settings.h"

using namespace vtloc;

namespace {

// The defaults shown are the library's (mupf::LocalizationSetup), the daemon's fallbacks too.
std::string help_text() {
  const mupf::LocalizationSetup d;
  const mupf::BackendSetup b;
  char buf[4096];
  std::snprintf(buf, sizeof buf,
                R"(usage: vtloc-localize --mesh FILE|PRESET --cloud FILE.ply [options]
       vtloc-localize --mesh FILE|PRESET --contacts FILE.csv [options]

Localises a static object with the memory unscented particle filter and prints its pose. The
filter is assembled as the localizer daemon assembles it for RPC `localize`
(mupf::run_localization): the same cloud and settings give the same pose through either.

  --mesh FILE|PRESET       object mesh (OFF/OBJ/PLY/STL, recentred at its bounding-box centre) or
                           a preset: thesis_box, rice_box, book, bottle
  --mesh-size M            rescale the mesh file to this largest dimension (m)
  --cloud FILE.ply         visual point cloud (root frame, m)
  --contacts FILE.csv      contact points, one "x,y,z" per line (root frame, m)
  --config FILE.ini        read the backend keys and the [filter] and [localize] groups of a
                           vtloc-localizer configuration (conf/contexts/vtloc/localizer.ini); its
                           other keys and groups are the daemon's and are ignored here; the
                           options below override the file
  --prior-center x,y,z     centre of the position prior (default: centroid of the cloud, or of
                           the contacts when there is no cloud)
  --prior-radius R         half side of the position prior cube (default %g m)
  --prior-rotation thesis|full
                           thesis: Euler ZYX angles each uniform in +-pi/2 (default);
                           full: rotation uniform on SO(3)
  --preset fast|thorough   the schedule (default fast: %d particles, the best 40 of them go
                           on after a fifth of %d steps, hypotheses screened on few points;
                           thorough: %d particles for %d steps, every hypothesis refined on all
                           points: slower, for hard cases); the options below override it
  --thorough               --preset thorough
  --particles N            number of particles (default %d)
  --steps K                localisation steps over the data (default %d)
  --rotation-hypotheses K  after refining, also refine the estimate turned about each of its
                           axes by multiples of 360/K degrees and keep a clearly better fit
                           (default %d; 0 disables)
  --max-points N           evenly spaced subset of the cloud given to the filter (default %zu)
  --sigma-visual S         visual noise (default %g m); --sigma-tactile S (default %g m)
  --backend grid|exact     nearest-point backend (default grid, %g mm cells, %g m margin); the
                           final refinement always uses the exact backend
  --no-cache               do not read or store the grid in the grid cache
  --cache-dir DIR          the grid cache (default $VTLOC_CACHE_DIR, else $XDG_CACHE_HOME/vtloc,
                           else ~/.cache/vtloc): the grid of a mesh is built once and read back
                           by the next runs with the same mesh and grid settings
  --viewpoint x,y,z        camera position of the cloud (root frame): enables the free-space
                           term (the ray from each point to the camera must not cross the object;
                           open meshes too)
  --seed S                 random seed (default %llu)
  --threads T              worker threads (default: all cores; the result does not depend on it)
  --json                   print one JSON object instead of text
  --quiet                  no progress on stderr
  --help                   this text
)",
                d.filter.prior.radius, d.filter.particles, d.schedule.steps,
                mupf::preset_particles(mupf::Preset::thorough),
                mupf::preset_schedule(mupf::Preset::thorough).steps, d.filter.particles,
                d.schedule.steps, d.schedule.rotation_hypotheses, d.preprocessing.max_points,
                d.filter.visual.sigma, d.filter.tactile.sigma, 1000 * b.grid_cell, b.grid_margin,
                static_cast<unsigned long long>(d.filter.seed));
  return buf;
}

[[noreturn]] void usage_error(const std::string& msg) {
  std::fprintf(stderr, "vtloc-localize: %s (see --help)\n", msg.c_str());
  std::exit(2);
}

// The shared number parsers (finite numbers only), with their message as a usage error.
double parse_double(const std::string& flag, const std::string& v) {
  try {
    return cli::parse_double(flag, v);
  } catch (const std::invalid_argument& e) {
    usage_error(e.what());
  }
}

geometry::Vector3 parse_vec3(const std::string& flag, const std::string& v) {
  try {
    const std::vector<double> xs = cli::parse_list(flag, v, 3);
    return {xs[0], xs[1], xs[2]};
  } catch (const std::invalid_argument& e) {
    usage_error(e.what());
  }
}

long parse_count(const std::string& flag, const std::string& v, long lo) {
  try {
    return static_cast<long>(cli::parse_integer(flag, v, lo, 1L << 40));
  } catch (const std::invalid_argument& e) {
    usage_error(e.what());
  }
}

// The setup a --config file describes, over the library's defaults.
void read_config(const std::string& path, mupf::LocalizationSetup& setup,
                 mupf::BackendSetup& backend) {
  if (!std::filesystem::is_regular_file(path))
    throw std::runtime_error(path + ": no such configuration file");
  ports::ResourceFinder rf;
  rf.configure({"--from", std::filesystem::absolute(path).string()});
  backend = settings::read_backend(rf, backend);
  settings::read_localization(rf, setup, std::numeric_limits<int>::max());
}

}  // namespace

int main(int argc, char** argv) {
  std::string mesh_spec, cloud_path, contacts_path, config_path;
  std::optional<std::string> backend_name, rotation;
  std::optional<double> mesh_size, prior_radius, sigma_visual, sigma_tactile;
  std::optional<geometry::Vector3> prior_center, viewpoint;
  std::optional<long> particles, steps, hypotheses, max_points;
  std::optional<mupf::Preset> preset;
  bool no_cache = false;
  std::optional<std::string> cache_dir;
  std::optional<unsigned long long> seed;
  long threads = 0;
  bool json = false, quiet = false;
  std::vector<std::string> args(argv + 1, argv + argc);
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= args.size()) usage_error(a + " needs a value");
      return args[++i];
    };
    auto integer = [&](long lo) { return parse_count(a, value(), lo); };
    if (a == "--help" || a == "-h") {
      std::fputs(help_text().c_str(), stdout);
      return 0;
    } else if (a == "--mesh")
      mesh_spec = value();
    else if (a == "--mesh-size")
      mesh_size = parse_double(a, value());
    else if (a == "--cloud")
      cloud_path = value();
    else if (a == "--contacts")
      contacts_path = value();
    else if (a == "--config")
      config_path = value();
    else if (a == "--prior-center")
      prior_center = parse_vec3(a, value());
    else if (a == "--viewpoint")
      viewpoint = parse_vec3(a, value());
    else if (a == "--prior-radius")
      prior_radius = parse_double(a, value());
    else if (a == "--prior-rotation")
      rotation = value();
    else if (a == "--preset") {
      const std::string v = value();
      try {
        preset = mupf::preset_from_string(v);
      } catch (const std::invalid_argument&) {
        usage_error("--preset must be fast or thorough, got '" + v + "'");
      }
    } else if (a == "--no-cache")
      no_cache = true;
    else if (a == "--cache-dir")
      cache_dir = value();
    else if (a == "--thorough")
      preset = mupf::Preset::thorough;
    else if (a == "--particles")
      particles = integer(1);
    else if (a == "--steps")
      steps = integer(1);
    else if (a == "--rotation-hypotheses")
      hypotheses = integer(0);
    else if (a == "--max-points")
      max_points = integer(1);
    else if (a == "--seed")
      seed = static_cast<unsigned long long>(integer(0));
    else if (a == "--threads")
      threads = integer(1);
    else if (a == "--sigma-visual")
      sigma_visual = parse_double(a, value());
    else if (a == "--sigma-tactile")
      sigma_tactile = parse_double(a, value());
    else if (a == "--backend")
      backend_name = value();
    else if (a == "--json")
      json = true;
    else if (a == "--quiet")
      quiet = true;
    else
      usage_error("unknown option '" + a + "'");
  }
  if (mesh_spec.empty()) usage_error("--mesh is required");
  if (cloud_path.empty() && contacts_path.empty()) usage_error("--cloud or --contacts is required");
  if (rotation && *rotation != "thesis" && *rotation != "full")
    usage_error("--prior-rotation must be thesis or full, got '" + *rotation + "'");
  if (backend_name && *backend_name != "grid" && *backend_name != "exact")
    usage_error("--backend must be grid or exact, got '" + *backend_name + "'");
  std::optional<tbb::global_control> limit;
  if (threads > 0) limit.emplace(tbb::global_control::max_allowed_parallelism, threads);
  try {
    const auto t0 = std::chrono::steady_clock::now();
    // The setup: the library's defaults, then the file, then the options.
    mupf::LocalizationSetup setup;
    mupf::BackendSetup backend;
    if (!config_path.empty()) read_config(config_path, setup, backend);
    if (preset) mupf::apply_preset(*preset, setup);
    if (no_cache) backend.grid_cache = false;
    if (cache_dir) backend.cache_dir = *cache_dir;
    mupf::FilterConfig& cfg = setup.filter;
    if (backend_name)
      backend.kind = *backend_name == "grid" ? mupf::BackendKind::grid : mupf::BackendKind::exact;
    if (particles) cfg.particles = static_cast<int>(*particles);
    if (seed) cfg.seed = *seed;
    if (prior_radius) cfg.prior.radius = *prior_radius;
    if (rotation)
      cfg.prior.rotation =
          *rotation == "full" ? mupf::PriorRotation::full : mupf::PriorRotation::thesis;
    if (sigma_visual) cfg.visual.sigma = *sigma_visual;
    if (sigma_tactile) cfg.tactile.sigma = *sigma_tactile;
    if (prior_center) {
      cfg.prior.center = *prior_center;
      setup.prior_center_from_data = false;
    }
    if (steps) setup.schedule.steps = static_cast<int>(*steps);
    if (hypotheses) setup.schedule.rotation_hypotheses = static_cast<int>(*hypotheses);
    if (max_points) setup.preprocessing.max_points = static_cast<std::size_t>(*max_points);
    if (viewpoint) setup.viewpoint = viewpoint;
    cfg.validate();

    const geometry::TriangleMesh mesh = geometry::resolve_object(mesh_spec, mesh_size);
    std::vector<geometry::Vector3> cloud, contacts;
    if (!cloud_path.empty())
      cloud = mupf::remove_non_finite(geometry::read_ply_cloud(cloud_path).points);
    if (!contacts_path.empty())
      contacts = mupf::remove_non_finite(geometry::read_contacts_csv(contacts_path).points);
    if (!cloud_path.empty() && cloud.empty())
      throw std::runtime_error(cloud_path + ": no finite points");
    if (!contacts_path.empty() && contacts.empty())
      throw std::runtime_error(contacts_path + ": no finite points");
    const std::size_t cloud_received = cloud.size();
    // Closed meshes: the probes' signed distance; open ones: rays from the probes to the camera.
    const mupf::ObjectModel model = mupf::build_object_model(mesh, backend, setup.viewpoint);
    if (!model.grid_cache.warning.empty())
      std::fprintf(stderr, "vtloc-localize: warning: %s\n", model.grid_cache.warning.c_str());
    mupf::ProgressFn progress;
    if (!quiet)
      progress = [](int k, int n) {
        std::fprintf(stderr, "\rvtloc-localize: step %d/%d", k, n);
        if (k == n) std::fputc('\n', stderr);
      };
    const mupf::LocalizationRun run =
        mupf::run_localization(model, setup, std::move(cloud), contacts, progress);
    const mupf::LocalizationResult& r = run.result;
    const double time_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const auto& q = r.map.orientation;
    const geometry::Vector3 e = r.map.euler_zyx();
    if (json) {
      nlohmann::json j;
      j["position"] = {r.map.position.x(), r.map.position.y(), r.map.position.z()};
      j["quaternion_xyzw"] = {q.x(), q.y(), q.z(), q.w()};
      j["euler_zyx"] = {e[0], e[1], e[2]};
      j["performance_index"] = r.performance_index;
      j["time_s"] = time_s;
      j["mean_position"] = {r.mean.position.x(), r.mean.position.y(), r.mean.position.z()};
      j["particles"] = cfg.particles;
      j["steps"] = r.steps;
      j["backend"] = backend.kind == mupf::BackendKind::grid ? "grid" : "exact";
      j["cloud_points"] = run.cloud_points;  // given to the filter (after preprocessing)
      j["cloud_points_read"] = cloud_received;
      j["contact_points"] = run.contact_points;
      // Where the time went (s): the model (once per mesh in the daemon) and the localisation.
      j["grid_cache"] = geometry::to_string(model.grid_cache.status);
      j["timings"] = {{"model_exact", model.timings.exact},
                      {"model_grid", model.timings.grid},
                      {"model_free_space", model.timings.free_space},
                      {"steps", r.timings.steps},
                      {"refine", r.timings.refine},
                      {"hypotheses", r.timings.hypotheses},
                      {"polish", r.timings.polish},
                      {"localization", r.timings.total}};
      std::cout << j.dump() << "\n";
    } else {
      std::printf("position (m):         %.6f %.6f %.6f\n", r.map.position.x(), r.map.position.y(),
                  r.map.position.z());
      std::printf("quaternion (xyzw):    %.6f %.6f %.6f %.6f\n", q.x(), q.y(), q.z(), q.w());
      std::printf("euler ZYX (rad):      %.6f %.6f %.6f\n", e[0], e[1], e[2]);
      std::printf("performance index (m): %.6f\n", r.performance_index);
      std::printf(
          "time (s):             %.3f (model %.3f: grid %.3f; localisation %.3f: steps "
          "%.3f, refinement %.3f, hypotheses %.3f, polish %.3f)\n",
          time_s, model.timings.exact + model.timings.grid + model.timings.free_space,
          model.timings.grid, r.timings.total, r.timings.steps, r.timings.refine,
          r.timings.hypotheses, r.timings.polish);
    }
  } catch (const std::exception& ex) {
    std::fprintf(stderr, "vtloc-localize: %s\n", ex.what());
    return 1;
  }
  return 0;
}
