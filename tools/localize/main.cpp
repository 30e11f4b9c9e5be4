// vtloc-localize: localise a static object from a PLY cloud and/or contact CSV with the MUPF.
#include <tbb/global_control.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "../common/cli_numbers.h"
#include "vtloc/geometry/exact_backend.h"
#include "vtloc/geometry/grid_backend.h"
#include "vtloc/geometry/object_library.h"
#include "vtloc/geometry/point_cloud.h"
#include "vtloc/mupf/free_space.h"
#include "vtloc/mupf/localizer.h"
#include "vtloc/mupf/preprocessing.h"

using namespace vtloc;

namespace {

const char* kHelp = R"(usage: vtloc-localize --mesh FILE|PRESET --cloud FILE.ply [options]
       vtloc-localize --mesh FILE|PRESET --contacts FILE.csv [options]

Localises a static object with the memory unscented particle filter and prints its pose.

  --mesh FILE|PRESET       object mesh (OFF/OBJ/PLY/STL, recentred at its bounding-box centre) or
                           a preset: thesis_box, rice_box, book, bottle
  --mesh-size M            rescale the mesh file to this largest dimension (m)
  --cloud FILE.ply         visual point cloud (root frame, m)
  --contacts FILE.csv      contact points, one "x,y,z" per line (root frame, m)
  --prior-center x,y,z     centre of the position prior (default: centroid of the cloud, or of
                           the contacts when there is no cloud)
  --prior-radius R         half side of the position prior cube (default 0.4 m)
  --prior-rotation thesis|full
                           thesis: Euler ZYX angles each uniform in +-pi/2 (default);
                           full: rotation uniform on SO(3)
  --particles N            number of particles (default 400)
  --steps K                localisation steps over the data (default 30)
  --rotation-hypotheses K  after refining, also refine the estimate turned about each of its
                           axes by multiples of 360/K degrees and keep a clearly better fit
                           (default 12; 0 disables)
  --sigma-visual S         visual noise (default 0.005 m); --sigma-tactile S (default 0.003 m)
  --backend grid|exact     nearest-point backend (default grid, 3 mm cells, 0.12 m margin); the
                           final refinement always uses the exact backend
  --viewpoint x,y,z        camera position of the cloud (root frame): enables the free-space
                           term (the ray from each point to the camera must not cross the object;
                           open meshes too)
  --seed S                 random seed (default 1)
  --threads T              worker threads (default: all cores)
  --json                   print one JSON object instead of text
  --quiet                  no progress on stderr
  --help                   this text
)";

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

geometry::Vector3 centroid(const std::vector<geometry::Vector3>& pts) {
  geometry::Vector3 c = geometry::Vector3::Zero();
  for (const auto& p : pts) c += p;
  return c / static_cast<double>(pts.size());
}

}  // namespace

int main(int argc, char** argv) {
  std::string mesh_spec, cloud_path, contacts_path, backend_name = "grid", rotation = "thesis";
  std::optional<double> mesh_size;
  std::optional<geometry::Vector3> prior_center, viewpoint;
  double prior_radius = 0.4;
  long particles = 400, steps = 30, threads = 0, hypotheses = 12;
  unsigned long long seed = 1;
  bool json = false, quiet = false;
  mupf::FilterConfig cfg;
  std::vector<std::string> args(argv + 1, argv + argc);
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= args.size()) usage_error(a + " needs a value");
      return args[++i];
    };
    auto integer = [&](long lo) { return parse_count(a, value(), lo); };
    if (a == "--help" || a == "-h") {
      std::fputs(kHelp, stdout);
      return 0;
    } else if (a == "--mesh")
      mesh_spec = value();
    else if (a == "--mesh-size")
      mesh_size = parse_double(a, value());
    else if (a == "--cloud")
      cloud_path = value();
    else if (a == "--contacts")
      contacts_path = value();
    else if (a == "--prior-center")
      prior_center = parse_vec3(a, value());
    else if (a == "--viewpoint")
      viewpoint = parse_vec3(a, value());
    else if (a == "--prior-radius")
      prior_radius = parse_double(a, value());
    else if (a == "--prior-rotation")
      rotation = value();
    else if (a == "--particles")
      particles = integer(1);
    else if (a == "--steps")
      steps = integer(1);
    else if (a == "--rotation-hypotheses")
      hypotheses = integer(0);
    else if (a == "--seed")
      seed = static_cast<unsigned long long>(integer(0));
    else if (a == "--threads")
      threads = integer(1);
    else if (a == "--sigma-visual")
      cfg.visual.sigma = parse_double(a, value());
    else if (a == "--sigma-tactile")
      cfg.tactile.sigma = parse_double(a, value());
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
  if (rotation != "thesis" && rotation != "full")
    usage_error("--prior-rotation must be thesis or full, got '" + rotation + "'");
  if (backend_name != "grid" && backend_name != "exact")
    usage_error("--backend must be grid or exact, got '" + backend_name + "'");
  std::optional<tbb::global_control> limit;
  if (threads > 0) limit.emplace(tbb::global_control::max_allowed_parallelism, threads);
  try {
    const auto t0 = std::chrono::steady_clock::now();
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
    auto exact = std::make_shared<geometry::ExactBackend>(mesh);
    std::shared_ptr<const geometry::NearestPointBackend> backend = exact;
    std::shared_ptr<const geometry::GridBackend> grid;
    if (backend_name == "grid") {
      geometry::GridOptions g;
      g.cell_size = 0.003;
      g.margin = 0.12;  // far-away particles stay on the grid (outside it the exact one answers)
      grid = std::make_shared<geometry::GridBackend>(exact, g);
      backend = grid;
    }
    cfg.particles = static_cast<int>(particles);
    cfg.seed = seed;
    cfg.prior.center = prior_center ? *prior_center : centroid(cloud.empty() ? contacts : cloud);
    cfg.prior.radius = prior_radius;
    cfg.prior.rotation =
        rotation == "full" ? mupf::PriorRotation::full : mupf::PriorRotation::thesis;
    cfg.validate();
    mupf::LocalizerOptions opt;
    opt.steps = static_cast<int>(steps);
    opt.rotation_hypotheses = static_cast<int>(hypotheses);
    opt.refine_backend = exact;
    // Closed meshes: the probes' signed distance; open ones: rays from the probes to the camera.
    if (viewpoint) opt.free_space = mupf::make_free_space(exact, grid, *viewpoint);
    mupf::ProgressFn progress;
    if (!quiet)
      progress = [](int k, int n) {
        std::fprintf(stderr, "\rvtloc-localize: step %d/%d", k, n);
        if (k == n) std::fputc('\n', stderr);
      };
    const mupf::LocalizationResult r = mupf::localize(cfg, backend, cloud, contacts, opt, progress);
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
      j["backend"] = backend_name;
      j["cloud_points"] = cloud.size();
      j["contact_points"] = contacts.size();
      std::cout << j.dump() << "\n";
    } else {
      std::printf("position (m):         %.6f %.6f %.6f\n", r.map.position.x(), r.map.position.y(),
                  r.map.position.z());
      std::printf("quaternion (xyzw):    %.6f %.6f %.6f %.6f\n", q.x(), q.y(), q.z(), q.w());
      std::printf("euler ZYX (rad):      %.6f %.6f %.6f\n", e[0], e[1], e[2]);
      std::printf("performance index (m): %.6f\n", r.performance_index);
      std::printf("time (s):             %.3f\n", time_s);
    }
  } catch (const std::exception& ex) {
    std::fprintf(stderr, "vtloc-localize: %s\n", ex.what());
    return 1;
  }
  return 0;
}
