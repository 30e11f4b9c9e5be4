// Per-lookup cost of the nearest-point backends (exact CGAL AABB tree vs grid) on meshes of
// 12, ~5.5k and ~75k faces. Queries: fixed-seed points within 2 cm of the surface (where
// filter measurements live), cycled so that the timing includes cache effects of spread queries.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <map>
#include <memory>
#include <random>
#include <string>

#include "vtloc/geometry/grid_backend.h"
#include "vtloc/geometry/mesh_io.h"
#include "vtloc/geometry/primitives.h"
#include "vtloc/geometry/sampling.h"

namespace vg = vtloc::geometry;

namespace {

std::string data_dir() {
  const char* d = std::getenv("VTLOC_DATA_DIR");
  return d ? d : VTLOC_DEFAULT_DATA_DIR;
}

struct Fixture {
  std::shared_ptr<const vg::ExactBackend> exact;
  std::unique_ptr<vg::GridBackend> grid;
  std::vector<vg::Vector3> queries;
};

// Built once per mesh on first use (the grid build is not part of the timing).
Fixture& fixture(const std::string& mesh) {
  static std::map<std::string, Fixture> cache;
  auto it = cache.find(mesh);
  if (it != cache.end()) return it->second;
  vg::TriangleMesh m;
  if (mesh == "box") {
    m = vg::make_box(0.24, 0.17, 0.055);
  } else {
    vg::MeshLoadOptions o;
    o.largest_dimension = 0.2;
    o.recenter = true;
    m = vg::load_mesh(data_dir() + "/meshes/" + mesh + ".off", o);
  }
  Fixture f;
  f.exact = std::make_shared<const vg::ExactBackend>(m);
  vg::GridOptions opt;
  opt.resolution = 64;
  opt.margin = 0.03;
  f.grid = std::make_unique<vg::GridBackend>(f.exact, opt);
  std::mt19937_64 rng(1);
  std::normal_distribution<double> g(0.0, 0.01);
  for (const auto& s : vg::sample_surface(m, 4096, rng)) {
    f.queries.push_back(s.point + vg::Vector3(g(rng), g(rng), g(rng)));
  }
  return cache.emplace(mesh, std::move(f)).first->second;
}

void run(benchmark::State& state, const std::string& mesh, bool grid) {
  Fixture& f = fixture(mesh);
  const vg::NearestPointBackend& b = grid ? static_cast<const vg::NearestPointBackend&>(*f.grid)
                                          : static_cast<const vg::NearestPointBackend&>(*f.exact);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(b.closest(f.queries[i]));
    i = (i + 1) & 4095;
  }
  state.counters["faces"] = static_cast<double>(f.exact->mesh().faces.size());
  state.counters["ns_per_lookup"] =
      benchmark::Counter(static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// The filter's path: closest_batch over a chunk (no virtual call per point).
void run_batch(benchmark::State& state, const std::string& mesh) {
  Fixture& f = fixture(mesh);
  std::vector<vg::ClosestPoint> out(f.queries.size());
  for (auto _ : state) {
    f.grid->closest_batch(f.queries, out);
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["ns_per_lookup"] =
      benchmark::Counter(static_cast<double>(state.iterations() * f.queries.size()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// --accuracy: grid vs exact error statistics on the same near-surface queries as the timing.
int print_accuracy() {
  std::cout
      << "mesh       faces  h_mm   bound_mm  max|dd|_mm  mean|dd|_mm  mean|dp|_mm  p95|dp|_mm\n";
  for (const std::string mesh : {"box", "elephant", "bunny00"}) {
    Fixture& f = fixture(mesh);
    std::vector<double> dd, dp;
    for (const auto& q : f.queries) {
      if (!f.grid->in_grid(q)) continue;
      const vg::ClosestPoint e = f.exact->closest(q), g = f.grid->closest(q);
      dd.push_back(std::abs(std::sqrt(g.squared_distance) - std::sqrt(e.squared_distance)));
      dp.push_back((g.point - e.point).norm());
    }
    auto mean = [](const std::vector<double>& v) {
      double s = 0;
      for (double x : v) s += x;
      return s / static_cast<double>(v.size());
    };
    std::vector<double> sorted = dp;
    std::sort(sorted.begin(), sorted.end());
    std::printf("%-9s %6zu  %5.2f  %8.3f  %10.3f  %11.4f  %11.4f  %10.3f\n", mesh.c_str(),
                f.exact->mesh().faces.size(), 1e3 * f.grid->cell_size(),
                1e3 * f.grid->distance_error_bound(), 1e3 * *std::max_element(dd.begin(), dd.end()),
                1e3 * mean(dd), 1e3 * mean(dp), 1e3 * sorted[sorted.size() * 95 / 100]);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (std::string(argv[i]) == "--help") {
      std::cout << "vtloc-geometry-bench: ns per nearest-point lookup, exact vs grid (64 nodes\n"
                   "along the largest side, 3 cm margin), box / elephant / bunny00 scaled to\n"
                   "0.2 m. Meshes from $VTLOC_DATA_DIR/meshes (default " VTLOC_DEFAULT_DATA_DIR
                   "/meshes).\nGoogle Benchmark flags apply, e.g. --benchmark_format=json, "
                   "--benchmark_filter=grid.\n"
                   "--accuracy prints grid-vs-exact error statistics instead of timings.\n";
      return 0;
    }
    if (std::string(argv[i]) == "--accuracy") return print_accuracy();
  }
  for (const std::string mesh : {"box", "elephant", "bunny00"}) {
    benchmark::RegisterBenchmark(("exact/" + mesh).c_str(), run, mesh, false);
    benchmark::RegisterBenchmark(("grid/" + mesh).c_str(), run, mesh, true);
    benchmark::RegisterBenchmark(("grid_batch/" + mesh).c_str(), run_batch, mesh);
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  try {
    benchmark::RunSpecifiedBenchmarks();
  } catch (const std::exception& e) {
    std::cerr << "vtloc-geometry-bench: " << e.what() << "\n";
    return 1;
  }
  benchmark::Shutdown();
  return 0;
}
