// vtloc-bench: median time of one visual filter step, and the raw cost of one grid lookup.
#include <tbb/global_control.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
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
#include "vtloc/geometry/simd.h"
#include "vtloc/geometry/statistics.h"
#include "vtloc/mupf/localization_setup.h"
#include "vtloc/mupf/point_filter.h"
#include "vtloc/mupf/pose_by_pose_model.h"
#include "vtloc/mupf/prior.h"
#include "vtloc/mupf/proximity_model.h"
#include "vtloc/mupf/ukf_update.h"

using namespace vtloc;
using Clock = std::chrono::steady_clock;

namespace {

const char* kHelp =
    R"(usage: vtloc-bench [--quick] [--full] [--json] [--data-dir DIR] [--budget S] [--grid-cell M]
                   [--grid-margin M] [--lookup-order point|sigma|both]
                   [--grid-path fused|generic|both] [--simd auto|portable|sse2|avx2|both|all]
                   [--mesh LIST]
                   [--particles LIST] [--points LIST] [--backend LIST] [--threads LIST]
                   [--breakdown]

Times one visual MUPF step (UKF proposal of every particle with m points, weights, Saha MAP,
resampling) for N in {50,100,200,500,1000}, m in {10,100,1000}, meshes thesis_box (12 faces),
elephant (~5k) and bunny00 (~75k) rescaled to 0.2 m, exact and grid backends, 1 and 2 threads,
and the raw cost of one grid lookup. Prints a table, or one JSON record per line with --json
(fields N, m, faces, mesh, backend, threads, lookup_order, grid_path, simd, steps,
median_ms, cpu_ms, ns_per_particle_sigma_point; median_ms is wall time, cpu_ms the median CPU
time of the process per step, which a loaded machine inflates less; raw-lookup records have
ns_per_lookup and cpu_ns_per_lookup). --quick runs a small subset; exact-backend cases with N*m > 100000 are
skipped (minutes per step) unless --full. Meshes are read from DIR/meshes (default
$VTLOC_DATA_DIR or build/data). The grid backend has cells of M metres and a margin of M metres
(default 0.003 and 0.05 with the clamped far field: mupf::BackendSetup, the localizer's and
tools' defaults; before: 0.003 and 0.12 with exact answers outside, and 0.002 and 0.03 before
that).

--lookup-order: point (default) predicts the 13 sigma points of a particle point by point
(MeasurementModel::predict_batch of the proximity model: the 13 queries of one point hit
neighbouring grid cells); sigma is the former order, one pass over all m points per sigma
point; both times the two orders alternately in the same run (two filters with the same seed,
whose estimates are checked to be identical) and prints one record for each.
--grid-path: fused (default) lets the proximity model use the grid's fused pose kernel
(GridBackend::closest_from_poses: transform, lookup and transform back in one SIMD loop);
generic hides the grid behind a plain NearestPointBackend (queries transformed to the object
frame, closest_batch, results transformed back: the path before the kernel); both alternates
them like --lookup-order both (their estimates differ by float rounding, so they are not
compared). With both options at "both", all four variants alternate.
--simd: the instruction set of the hand-vectorised kernels (the grid's pose kernel and the
UKF's moments): auto (default: the best the CPU has), portable (plain C++), sse2, avx2, or
alternately in one run both (avx2, sse2) or all three (their particles are checked to be
identical).
--mesh, --particles, --points, --backend, --threads take comma-separated lists that replace
the sweep's values (e.g. --mesh thesis_box,elephant --particles 100 --points 500 --backend grid
--threads 1,2). --breakdown adds, per case, the CPU time of the 13-pose predictions of all
particles, the rest of the UKF corrections, the weights' likelihoods and the remainder of the
step (re-run on the final particles), and of the predictions with a warm cache (one particle's
sigma points N times). Progress on stderr.
)";

// Hides that a backend is a grid, so the proximity model takes its generic path (queries
// transformed to the object frame, closest_batch, results transformed back) instead of the
// grid's fused pose kernel: the --grid-path generic baseline.
class Opaque final : public geometry::NearestPointBackend {
 public:
  explicit Opaque(std::shared_ptr<const geometry::NearestPointBackend> inner)
      : inner_(std::move(inner)) {}
  geometry::ClosestPoint closest(const geometry::Vector3& q) const override {
    return inner_->closest(q);
  }
  void closest_batch(std::span<const geometry::Vector3> q,
                     std::span<geometry::ClosestPoint> out) const override {
    inner_->closest_batch(q, out);
  }
  std::string name() const override { return inner_->name(); }

 private:
  std::shared_ptr<const geometry::NearestPointBackend> inner_;
};

struct Mesh {
  std::string name;
  geometry::TriangleMesh mesh;
  std::shared_ptr<const geometry::ExactBackend> exact;
  std::shared_ptr<const geometry::GridBackend> grid;
};

// CPU time of the whole process (all threads), in ms. On a shared, loaded machine the wall time
// of a step includes the time the scheduler gave to others; the CPU time does not.
double process_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) * 1e-6;
}

using vtloc::geometry::median;

bool parse_positive(const char* text, double& value) {
  char* end = nullptr;
  value = std::strtod(text, &end);
  return end != text && *end == '\0' && std::isfinite(value) && value > 0.0;
}

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    out.push_back(text.substr(start, comma - start));
    start = comma + 1;
  }
  return out;
}

// Comma-separated positive integers; false on anything else.
bool parse_int_list(const std::string& text, std::vector<int>& out) {
  out.clear();
  for (const std::string& item : split(text)) {
    char* end = nullptr;
    const long v = std::strtol(item.c_str(), &end, 10);
    if (item.empty() || *end != '\0' || v < 1 || v > 1000000) return false;
    out.push_back(static_cast<int>(v));
  }
  return !out.empty();
}

enum class Order { point, sigma };
const char* order_name(Order o) { return o == Order::point ? "point" : "sigma"; }
struct Variant {
  Order order;
  bool fused;                // grid: the proximity model uses GridBackend::closest_from_poses
  geometry::SimdLevel simd;  // the hand-vectorised kernels' instruction set
};

}  // namespace

int main(int argc, char** argv) {
  bool quick = false, json = false, full = false, breakdown = false;
  double budget = 0.3;
  const mupf::BackendSetup tools_backend;
  double grid_cell = tools_backend.grid_cell, grid_margin = tools_backend.grid_margin;
  std::vector<Order> orders = {Order::point};
  std::vector<bool> paths = {true};
  std::vector<geometry::SimdLevel> simds = {geometry::simd_level()};
  std::vector<std::string> names = {"thesis_box", "elephant", "bunny00"};
  std::vector<int> ns = {50, 100, 200, 500, 1000}, ms = {10, 100, 1000}, threads = {1, 2};
  std::vector<std::string> backends = {"exact", "grid"};
  bool names_set = false, ns_set = false, ms_set = false, threads_set = false;
  std::string data = std::getenv("VTLOC_DATA_DIR") ? std::getenv("VTLOC_DATA_DIR") : "build/data";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    const auto bad = [&](const char* what) {
      std::fprintf(stderr, "vtloc-bench: %s needs %s, got '%s'\n", a.c_str(), what, argv[i]);
      return 2;
    };
    if (a == "--help" || a == "-h") {
      std::fputs(kHelp, stdout);
      return 0;
    } else if (a == "--quick") {
      quick = true;
    } else if (a == "--json") {
      json = true;
    } else if (a == "--breakdown") {
      breakdown = true;
    } else if (a == "--full") {
      full = true;
    } else if (a == "--data-dir" && has_value) {
      data = argv[++i];
    } else if (a == "--grid-cell" && has_value) {
      if (!parse_positive(argv[++i], grid_cell)) return bad("a positive size in metres");
    } else if (a == "--grid-margin" && has_value) {
      ++i;
      char* end = nullptr;
      grid_margin = std::strtod(argv[i], &end);
      if (end == argv[i] || *end != '\0' || !std::isfinite(grid_margin) || grid_margin < 0.0)
        return bad("a size >= 0 in metres");
    } else if (a == "--budget" && has_value) {
      // A typo must not silently become 0 and start the full sweep.
      if (!parse_positive(argv[++i], budget)) return bad("a positive number of seconds");
    } else if (a == "--lookup-order" && has_value) {
      const std::string v = argv[++i];
      if (v == "point")
        orders = {Order::point};
      else if (v == "sigma")
        orders = {Order::sigma};
      else if (v == "both")
        orders = {Order::point, Order::sigma};
      else
        return bad("point, sigma or both");
    } else if (a == "--grid-path" && has_value) {
      const std::string v = argv[++i];
      if (v == "fused")
        paths = {true};
      else if (v == "generic")
        paths = {false};
      else if (v == "both")
        paths = {true, false};
      else
        return bad("fused, generic or both");
    } else if (a == "--simd" && has_value) {
      const std::string v = argv[++i];
      if (v == "auto")
        simds = {geometry::simd_level()};
      else if (v == "sse2")
        simds = {geometry::SimdLevel::sse2};
      else if (v == "avx2")
        simds = {geometry::SimdLevel::avx2};
      else if (v == "portable")
        simds = {geometry::SimdLevel::portable};
      else if (v == "both")
        simds = {geometry::SimdLevel::avx2, geometry::SimdLevel::sse2};
      else if (v == "all")
        simds = {geometry::SimdLevel::avx2, geometry::SimdLevel::sse2,
                 geometry::SimdLevel::portable};
      else
        return bad("auto, portable, sse2, avx2, both or all");
      for (geometry::SimdLevel l : simds) {
        if (!geometry::simd_level_available(l)) {
          std::fprintf(stderr, "vtloc-bench: --simd %s: this CPU or build cannot run %s\n",
                       v.c_str(), geometry::simd_level_name(l));
          return 2;
        }
      }
    } else if (a == "--mesh" && has_value) {
      names = split(argv[++i]);
      names_set = true;
      for (const auto& n : names)
        if (n.empty()) return bad("a comma-separated list of mesh names");
    } else if (a == "--backend" && has_value) {
      backends = split(argv[++i]);
      for (const auto& b : backends)
        if (b != "exact" && b != "grid") return bad("a comma-separated list of exact, grid");
    } else if (a == "--particles" && has_value) {
      ns_set = true;
      if (!parse_int_list(argv[++i], ns)) return bad("a comma-separated list of counts >= 1");
    } else if (a == "--points" && has_value) {
      ms_set = true;
      if (!parse_int_list(argv[++i], ms)) return bad("a comma-separated list of counts >= 1");
    } else if (a == "--threads" && has_value) {
      threads_set = true;
      if (!parse_int_list(argv[++i], threads)) return bad("a comma-separated list of counts >= 1");
    } else {
      std::fprintf(stderr, "vtloc-bench: unknown option '%s' (see --help)\n", a.c_str());
      return 2;
    }
  }
  try {
    if (quick) {
      if (!names_set) names = {"thesis_box", "elephant"};
      if (!ns_set) ns = {100};
      if (!ms_set) ms = {100, 500};
      if (!threads_set) threads = {1};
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
      g.margin = grid_margin;
      g.far_field = tools_backend.far_field;
      g.band = tools_backend.grid_band;
      m.grid = std::make_shared<geometry::GridBackend>(m.exact, g);
      meshes.push_back(std::move(m));
    }
    if (!json)
      std::printf("%-10s %7s %6s %5s %7s %4s %6s %7s %6s %12s %16s %10s\n", "mesh", "faces", "N",
                  "m", "backend", "thr", "order", "path", "simd", "median_ms", "ns/(N*13*m)",
                  "cpu_ms");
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
        std::vector<double> times, cpu_times;
        for (int rep = 0; rep < 5; ++rep) {
          const double c0 = process_cpu_ms();
          const auto t0 = Clock::now();
          mesh.grid->closest_batch(q, out);
          times.push_back(std::chrono::duration<double>(Clock::now() - t0).count() * 1e9 /
                          q.size());
          cpu_times.push_back((process_cpu_ms() - c0) * 1e6 / q.size());
        }
        const double ns_lookup = median(times), cpu_ns_lookup = median(cpu_times);
        if (json) {
          std::cout << nlohmann::json{{"kind", "raw_lookup"},
                                      {"faces", mesh.mesh.face_count()},
                                      {"mesh", mesh.name},
                                      {"backend", "grid"},
                                      {"ns_per_lookup", ns_lookup},
                                      {"cpu_ns_per_lookup", cpu_ns_lookup}}
                           .dump()
                    << "\n";
        } else {
          std::printf("%-10s %7zu raw grid lookup: %.1f ns (cpu %.1f ns)\n", mesh.name.c_str(),
                      mesh.mesh.face_count(), ns_lookup, cpu_ns_lookup);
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
              if (cfg.memory != mupf::MemoryMode::off)
                throw std::logic_error("the step below assumes memory off");
              std::vector<geometry::Vector3> points(
                  cloud.begin(), cloud.begin() + std::min<std::size_t>(m, cloud.size()));
              while (static_cast<int>(points.size()) < m)
                points.push_back(cloud[points.size() % cloud.size()]);
              mupf::MotionInput input;
              input.dt = 0.01;
              // One filter per variant, same seed: variants on the same grid path must stay
              // bitwise identical (neither the lookup order nor the SIMD level changes any
              // value).
              std::vector<Variant> variants;
              for (bool fused : paths) {
                if (!fused && backend != "grid") continue;
                for (Order o : orders)
                  for (geometry::SimdLevel l : simds) variants.push_back({o, fused, l});
              }
              const auto opaque = std::make_shared<Opaque>(b);
              std::vector<std::unique_ptr<mupf::PointFilter>> filters;
              for (const Variant& v : variants) {
                filters.push_back(std::make_unique<mupf::PointFilter>(
                    cfg,
                    v.fused ? b : std::shared_ptr<const geometry::NearestPointBackend>(opaque)));
                filters.back()->initialise();
              }
              // With memory off this is PointFilter::step: the current set drives the UKF
              // proposal and is the only weight model.
              const auto step = [&](mupf::PointFilter& filter, Order order) {
                const mupf::ProximityModel model(filter.backend(), points,
                                                 filter.noise(mupf::Modality::visual));
                const mupf::PoseByPoseModel sigma_major(model);  // --lookup-order sigma
                const mupf::MeasurementModel* update =
                    order == Order::point ? static_cast<const mupf::MeasurementModel*>(&model)
                                          : &sigma_major;
                filter.core().step(update, {&update, 1}, input);
              };
              const std::size_t nv = variants.size();
              std::vector<std::vector<double>> times(nv), cpu(nv);
              const auto start = Clock::now();
              do {
                // Rotate which variant goes first, so none always runs on a warm cache.
                const std::size_t iteration = times[0].size();
                for (std::size_t r = 0; r < nv; ++r) {
                  const std::size_t k = (iteration + r) % nv;
                  geometry::set_simd_level(variants[k].simd);
                  const double c0 = process_cpu_ms();
                  const auto t0 = Clock::now();
                  step(*filters[k], variants[k].order);
                  times[k].push_back(std::chrono::duration<double>(Clock::now() - t0).count() *
                                     1e3);
                  cpu[k].push_back(process_cpu_ms() - c0);
                }
              } while (times[0].size() < 3 ||
                       (std::chrono::duration<double>(Clock::now() - start).count() < budget &&
                        times[0].size() < 50));
              for (std::size_t k = 0; k < nv; ++k) {
                for (std::size_t k2 = k + 1; k2 < nv; ++k2) {
                  if (variants[k].fused != variants[k2].fused) continue;
                  const auto& a = filters[k]->core().particles();
                  const auto& c = filters[k2]->core().particles();
                  for (std::size_t i = 0; i < a.size(); ++i)
                    if (a[i].state.position != c[i].state.position ||
                        a[i].state.orientation.coeffs() != c[i].state.orientation.coeffs() ||
                        a[i].log_weight != c[i].log_weight)
                      throw std::logic_error(
                          "lookup orders or SIMD levels gave different particles (particle " +
                          std::to_string(i) + ")");
                }
              }
              for (std::size_t k = 0; k < nv; ++k) {
                const double ms_med = median(times[k]);
                const double cpu_med = median(cpu[k]);
                const double per = ms_med * 1e6 / (static_cast<double>(n) * 13.0 * m);
                const char* path = backend != "grid"   ? "-"
                                   : variants[k].fused ? "fused"
                                                       : "generic";
                const char* simd = geometry::simd_level_name(variants[k].simd);
                if (json) {
                  std::cout << nlohmann::json{{"N", n},
                                              {"m", m},
                                              {"faces", mesh.mesh.face_count()},
                                              {"mesh", mesh.name},
                                              {"backend", backend},
                                              {"threads", th},
                                              {"lookup_order", order_name(variants[k].order)},
                                              {"grid_path", path},
                                              {"simd", simd},
                                              {"steps", times[k].size()},
                                              {"median_ms", ms_med},
                                              {"cpu_ms", cpu_med},
                                              {"ns_per_particle_sigma_point", per}}
                                   .dump()
                            << "\n";
                } else {
                  std::printf("%-10s %7zu %6d %5d %7s %4d %6s %7s %6s %12.3f %16.1f %10.3f\n",
                              mesh.name.c_str(), mesh.mesh.face_count(), n, m, backend.c_str(), th,
                              order_name(variants[k].order), path, simd, ms_med, per, cpu_med);
                }
              }
              if (breakdown) {
                // Where the step's time goes, on the first variant's particles after the run:
                // CPU time of the 13-pose predictions of every particle, of the whole UKF
                // corrections (predictions + algebra), and of the weights' likelihoods.
                const auto& filter = *filters[0];
                geometry::set_simd_level(variants[0].simd);
                const auto& parts = filter.core().particles();
                const mupf::ProximityModel model(filter.backend(), points,
                                                 filter.noise(mupf::Modality::visual));
                const mupf::PoseByPoseModel sigma_major(model);  // --lookup-order sigma
                const mupf::MeasurementModel& update =
                    variants[0].order == Order::point
                        ? static_cast<const mupf::MeasurementModel&>(model)
                        : sigma_major;
                const mupf::UnscentedTransform& ut = filter.core().unscented();
                const geometry::Matrix6 q =
                    (cfg.process_noise * input.dt).cwiseMax(cfg.covariance_floor).asDiagonal();
                mupf::UkfWorkspace ws;
                Eigen::MatrixXd y(model.size(), 13);
                std::vector<double> t_pred, t_ukf, t_ll;
                double sink = 0.0;
                for (int rep = 0; rep < 5; ++rep) {
                  double c0 = process_cpu_ms();
                  for (const auto& p : parts) {
                    const Eigen::Matrix<double, 6, 13> d = ut.pose_offsets(p.covariance + q);
                    std::array<geometry::Pose, 13> sigma;
                    for (int j = 0; j < 13; ++j) sigma[j] = p.state.oplus(d.col(j));
                    update.predict_batch(sigma, y);
                    sink += y(0, 0);
                  }
                  t_pred.push_back(process_cpu_ms() - c0);
                  c0 = process_cpu_ms();
                  for (const auto& p : parts) {
                    const auto post =
                        mupf::ukf_correct({p.state, p.covariance + q}, update, ut, ws,
                                          mupf::UkfSolver::push_through, cfg.covariance_floor);
                    sink += post.mean.position.x();
                  }
                  t_ukf.push_back(process_cpu_ms() - c0);
                  c0 = process_cpu_ms();
                  for (const auto& p : parts) sink += update.log_likelihood_at(p.state);
                  t_ll.push_back(process_cpu_ms() - c0);
                }
                // The same predictions with a warm cache: particle 0's sigma points, N times.
                std::vector<double> t_warm;
                for (int rep = 0; rep < 5; ++rep) {
                  const double c0 = process_cpu_ms();
                  const auto& p = parts[0];
                  const Eigen::Matrix<double, 6, 13> d = ut.pose_offsets(p.covariance + q);
                  std::array<geometry::Pose, 13> sigma;
                  for (int j = 0; j < 13; ++j) sigma[j] = p.state.oplus(d.col(j));
                  for (std::size_t r = 0; r < parts.size(); ++r) {
                    update.predict_batch(sigma, y);
                    sink += y(0, 0);
                  }
                  t_warm.push_back(process_cpu_ms() - c0);
                }
                std::printf("  warm-cache predictions: %.2f ms\n", median(t_warm));
                const double pred = median(t_pred), ukf = median(t_ukf), ll = median(t_ll);
                std::printf(
                    "  breakdown (cpu ms, %s/%s/%s): 13-pose predictions %.2f, UKF algebra %.2f, "
                    "weight likelihoods %.2f, rest of the step %.2f (checksum %g)\n",
                    order_name(variants[0].order), variants[0].fused ? "fused" : "generic",
                    geometry::simd_level_name(variants[0].simd), pred, ukf - pred, ll,
                    median(cpu[0]) - ukf - ll, sink);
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
