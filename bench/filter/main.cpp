// vtloc-bench: median time of one visual filter step, and the raw cost of one grid lookup.
#include <tbb/global_control.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "vtloc/geometry/exact_backend.h"
#include "vtloc/geometry/grid_backend.h"
#include "vtloc/geometry/object_library.h"
#include "vtloc/geometry/ray_caster.h"
#include "vtloc/geometry/sampling.h"
#include "vtloc/mupf/point_filter.h"
#include "vtloc/mupf/prior.h"

using namespace vtloc;
using Clock = std::chrono::steady_clock;

namespace {

const char* kHelp =
    R"(usage: vtloc-bench [--quick] [--full] [--json] [--data-dir DIR] [--budget S] [--grid-cell M]

Times one visual MUPF step (UKF proposal of every particle with m points, weights, Saha MAP,
resampling) for N in {50,100,200,500,1000}, m in {10,100,1000}, meshes thesis_box (12 faces),
elephant (~5k) and bunny00 (~75k) rescaled to 0.2 m, exact and grid backends, 1 and 2 threads,
and the raw cost of one grid lookup. Prints a table, or one JSON record per line with --json
(fields N, m, faces, backend, threads, median_ms, ns_per_particle_sigma_point). --quick runs a
small subset; exact-backend cases with N*m > 100000 are skipped (minutes per step) unless --full.
Meshes are read from DIR/meshes (default $VTLOC_DATA_DIR or build/data). The grid backend has
cells of M metres (default 0.002) and a 3 cm margin. Progress on stderr.
)";

struct Mesh {
  std::string name;
  geometry::TriangleMesh mesh;
  std::shared_ptr<const geometry::ExactBackend> exact;
  std::shared_ptr<const geometry::GridBackend> grid;
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false, json = false, full = false;
  double budget = 0.3;
  double grid_cell = 0.002;
  std::string data = std::getenv("VTLOC_DATA_DIR") ? std::getenv("VTLOC_DATA_DIR") : "build/data";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      std::fputs(kHelp, stdout);
      return 0;
    } else if (a == "--quick")
      quick = true;
    else if (a == "--json")
      json = true;
    else if (a == "--full")
      full = true;
    else if (a == "--data-dir" && i + 1 < argc)
      data = argv[++i];
    else if (a == "--grid-cell" && i + 1 < argc) {
      const char* text = argv[++i];
      char* end = nullptr;
      grid_cell = std::strtod(text, &end);
      if (end == text || *end != '\0' || !std::isfinite(grid_cell) || grid_cell <= 0.0) {
        std::fprintf(stderr, "vtloc-bench: --grid-cell needs a positive size in metres, got '%s'\n",
                     text);
        return 2;
      }
    } else if (a == "--budget" && i + 1 < argc) {
      // A typo must not silently become 0 and start the full sweep.
      const char* text = argv[++i];
      char* end = nullptr;
      budget = std::strtod(text, &end);
      if (end == text || *end != '\0' || !std::isfinite(budget) || budget <= 0.0) {
        std::fprintf(stderr, "vtloc-bench: --budget needs a positive number of seconds, got '%s'\n",
                     text);
        return 2;
      }
    } else {
      std::fprintf(stderr, "vtloc-bench: unknown option '%s' (see --help)\n", a.c_str());
      return 2;
    }
  }
  try {
    std::vector<std::string> names = {"thesis_box", "elephant", "bunny00"};
    std::vector<int> ns = {50, 100, 200, 500, 1000}, ms = {10, 100, 1000}, threads = {1, 2};
    std::vector<std::string> backends = {"exact", "grid"};
    if (quick) {
      names = {"thesis_box", "elephant"};
      ns = {100};
      ms = {100, 500};
      threads = {1};
    }
    std::vector<Mesh> meshes;
    for (const auto& n : names) {
      Mesh m;
      m.name = n;
      m.mesh = geometry::is_preset(n)
                   ? geometry::make_preset(n)
                   : geometry::resolve_object(data + "/meshes/" + n + ".off", 0.2);
      m.exact = std::make_shared<geometry::ExactBackend>(m.mesh);
      geometry::GridOptions g;
      g.cell_size = grid_cell;
      g.margin = 0.03;
      m.grid = std::make_shared<geometry::GridBackend>(m.exact, g);
      meshes.push_back(std::move(m));
    }
    if (!json)
      std::printf("%-10s %7s %6s %5s %7s %4s %12s %16s\n", "mesh", "faces", "N", "m", "backend",
                  "thr", "median_ms", "ns/(N*13*m)");
    for (const Mesh& mesh : meshes) {
      geometry::RayCaster caster(*mesh.exact);
      std::mt19937_64 rng(3);
      const geometry::Pose truth = geometry::Pose::from_euler_zyx({0.4, 0.0, 0.1}, 0.3, -0.4, 0.2);
      const auto samples =
          geometry::sample_visible(caster, truth.inverse_transform({0, 0, 0.3}), 1000, rng);
      std::normal_distribution<double> noise(0.0, 0.005);
      std::vector<geometry::Vector3> cloud;
      for (const auto& s : samples)
        cloud.push_back(truth.transform(s.point) +
                        geometry::Vector3(noise(rng), noise(rng), noise(rng)));
      // Raw grid lookup cost on these (object-frame) points.
      {
        std::vector<geometry::Vector3> q;
        for (int r = 0; r < 200; ++r)
          for (const auto& s : samples)
            q.push_back(s.point + geometry::Vector3(noise(rng), noise(rng), noise(rng)));
        std::vector<geometry::ClosestPoint> out(q.size());
        std::vector<double> times;
        for (int rep = 0; rep < 5; ++rep) {
          const auto t0 = Clock::now();
          mesh.grid->closest_batch(q, out);
          times.push_back(std::chrono::duration<double>(Clock::now() - t0).count() * 1e9 /
                          q.size());
        }
        const double ns = median(times);
        if (json) {
          std::cout << nlohmann::json{{"kind", "raw_lookup"},
                                      {"faces", mesh.mesh.face_count()},
                                      {"mesh", mesh.name},
                                      {"backend", "grid"},
                                      {"ns_per_lookup", ns}}
                           .dump()
                    << "\n";
        } else {
          std::printf("%-10s %7zu raw grid lookup: %.1f ns\n", mesh.name.c_str(),
                      mesh.mesh.face_count(), ns);
        }
      }
      for (const std::string& backend : backends) {
        std::shared_ptr<const geometry::NearestPointBackend> b =
            backend == "grid" ? std::shared_ptr<const geometry::NearestPointBackend>(mesh.grid)
                              : mesh.exact;
        for (int th : threads) {
          tbb::global_control limit(tbb::global_control::max_allowed_parallelism, th);
          for (int n : ns) {
            for (int m : ms) {
              if (backend == "exact" && !full && static_cast<long>(n) * m > 100000) continue;
              std::fprintf(stderr, "\r%s %s thr=%d N=%d m=%d        ", mesh.name.c_str(),
                           backend.c_str(), th, n, m);
              mupf::FilterConfig cfg;
              cfg.particles = n;
              cfg.prior.center = truth.position;
              cfg.prior.radius = 0.02;
              mupf::PointFilter filter(cfg, b);
              filter.initialise();
              mupf::PointStep step;
              step.points.assign(cloud.begin(),
                                 cloud.begin() + std::min<std::size_t>(m, cloud.size()));
              while (static_cast<int>(step.points.size()) < m)
                step.points.push_back(cloud[step.points.size() % cloud.size()]);
              step.input.dt = 0.01;
              std::vector<double> times;
              const auto start = Clock::now();
              do {
                const auto t0 = Clock::now();
                filter.step(step);
                times.push_back(std::chrono::duration<double>(Clock::now() - t0).count() * 1e3);
              } while (times.size() < 3 ||
                       (std::chrono::duration<double>(Clock::now() - start).count() < budget &&
                        times.size() < 50));
              const double ms_med = median(times);
              const double per = ms_med * 1e6 / (static_cast<double>(n) * 13.0 * m);
              if (json) {
                std::cout << nlohmann::json{{"N", n},
                                            {"m", m},
                                            {"faces", mesh.mesh.face_count()},
                                            {"mesh", mesh.name},
                                            {"backend", backend},
                                            {"threads", th},
                                            {"median_ms", ms_med},
                                            {"ns_per_particle_sigma_point", per}}
                                 .dump()
                          << "\n";
              } else {
                std::printf("%-10s %7zu %6d %5d %7s %4d %12.3f %16.1f\n", mesh.name.c_str(),
                            mesh.mesh.face_count(), n, m, backend.c_str(), th, ms_med, per);
              }
              std::fflush(stdout);
            }
          }
        }
      }
    }
    std::fputc('\n', stderr);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vtloc-bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
