// vtloc-localize-bench: whole global localisations through mupf::build_object_model and
// mupf::run_localization (the assembly vtloc-localize and the localizer daemon use) on the
// accuracy test's meshes and clouds, with success, errors, time and its breakdown.
#include <tbb/global_control.h>
#include <tbb/info.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "cli_main.h"
#include "cli_numbers.h"
#include "scenario.h"
#include "vtloc/geometry/statistics.h"
#include "vtloc/mupf/localization_setup.h"

using namespace vtloc;

namespace {

const char* const kHelp =
    R"(usage: vtloc-localize-bench [--mesh LIST] [--trials N] [--threads LIST] [--preset LIST]
                            [--points LIST] [--grid-cell M] [--grid-margin M] [--grid-band M]
                            [--grid-far-field clamped|exact]
                            [--json]
                            [--data-dir DIR]

Runs whole global localisations the way vtloc-localize and the localizer daemon do
(mupf::build_object_model once per mesh, then mupf::run_localization per cloud) on the accuracy
test's trials (tests/accuracy/scenario.h: visible side seen from (0, 0, 0.3) m, 5 mm noise, 5 %
outliers, truth within 5 cm of (0.4, 0, 0.1) m and Euler angles in +-90 deg; thesis prior around
the cloud's centroid; free space from the camera). Per mesh, preset, cloud size and thread count
it prints the success rate (< 10 mm and < 5 deg, symmetric objects up to their symmetries), the
median errors, the median and 90th-percentile time of a localisation, the median of each part
of it (filter steps, refinement, rotation hypotheses, exact polish) and, per mesh, the time to
build the model (exact backend, grid, free space) and the median cost of one grid lookup then
(the machine's speed at the time: compare runs by it).

  --mesh LIST      comma-separated presets or libcgal-demo meshes rescaled to 0.2 m
                   (default thesis_box,elephant,cow: the accuracy test's)
  --trials N       trials per case (default 20; seeds 0..N-1 as in the accuracy test)
  --threads LIST   worker threads (default 1,A with A all cores; results do not depend on it)
  --preset LIST    fast (the default of the tools and the daemon), thorough, or both
                   (default fast,thorough)
  --points LIST    visible samples per cloud before outliers (default 800, the test's)
  --grid-cell M    grid cell (default: the tools' and the daemon's, mupf::BackendSetup)
  --grid-margin M  grid margin around the mesh (default: as --grid-cell)
  --grid-band M    the grid's exact band (default: as --grid-cell; 0: every node exact)
  --grid-far-field clamped|exact
                   answers beyond the grid (default: as --grid-cell)
The model is built with the grid cache off, so that its time is the build's.
  --json           one JSON record per case instead of the table
  --data-dir DIR   where meshes/ is (default $VTLOC_DATA_DIR, else build/data)
)";

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string t; std::getline(ss, t, ',');)
    if (!t.empty()) out.push_back(t);
  return out;
}

using vtloc::geometry::median;
using vtloc::geometry::quantile;

struct Case {
  std::string mesh, preset;
  std::size_t faces = 0;
  int points = 0, threads = 0, trials = 0, successes = 0;
  std::vector<double> translation_mm, rotation_deg, time_s, steps_s, refine_s, hypotheses_s,
      polish_s, cloud_points;
};

void print_header() {
  std::printf("%-11s %6s %-9s %5s %3s %8s %9s %8s %8s %8s %8s %8s %8s %8s\n", "mesh", "faces",
              "preset", "pts", "thr", "success", "err mm", "err deg", "t med", "t p90", "steps",
              "refine", "hypoth", "polish");
}

void print_case(const Case& c) {
  std::printf(
      "%-11s %6zu %-9s %5d %3d %3d/%-4d %9.2f %8.2f %7.0fms %7.0fms %6.0fms %6.0fms "
      "%6.0fms %6.0fms\n",
      c.mesh.c_str(), c.faces, c.preset.c_str(), c.points, c.threads, c.successes, c.trials,
      median(c.translation_mm), median(c.rotation_deg), 1e3 * median(c.time_s),
      1e3 * quantile(c.time_s, 0.9), 1e3 * median(c.steps_s), 1e3 * median(c.refine_s),
      1e3 * median(c.hypotheses_s), 1e3 * median(c.polish_s));
  std::fflush(stdout);
}

// The median cost of one grid lookup at random points of the grid box, on one thread: the
// machine's speed at the time of the run (a shared machine's varies), to compare runs by.
double grid_lookup_ns(const geometry::GridBackend& grid) {
  tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Eigen::AlignedBox3d box = grid.bounds();
  std::vector<geometry::Vector3> q(100000);
  for (auto& p : q)
    p = box.min() + box.sizes().cwiseProduct(geometry::Vector3(u(rng), u(rng), u(rng)));
  std::vector<double> ns;
  double sink = 0.0;
  for (int rep = 0; rep < 5; ++rep) {
    const auto t0 = std::chrono::steady_clock::now();
    for (const auto& p : q) sink += grid.squared_distance(p);
    ns.push_back(
        std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count() /
        static_cast<double>(q.size()));
  }
  if (sink < 0) std::printf("%g", sink);  // keeps the loop
  return median(ns);
}

nlohmann::json case_json(const Case& c, const mupf::ModelTimings& build, double lookup_ns) {
  return {{"record", "localization"},
          {"grid_lookup_ns", lookup_ns},
          {"mesh", c.mesh},
          {"faces", c.faces},
          {"preset", c.preset},
          {"cloud_points", c.points},
          {"filter_points_median", median(c.cloud_points)},
          {"threads", c.threads},
          {"trials", c.trials},
          {"successes", c.successes},
          {"success_rate", static_cast<double>(c.successes) / std::max(c.trials, 1)},
          {"median_translation_mm", median(c.translation_mm)},
          {"median_rotation_deg", median(c.rotation_deg)},
          {"median_s", median(c.time_s)},
          {"p90_s", quantile(c.time_s, 0.9)},
          {"median_steps_s", median(c.steps_s)},
          {"median_refine_s", median(c.refine_s)},
          {"median_hypotheses_s", median(c.hypotheses_s)},
          {"median_polish_s", median(c.polish_s)},
          {"model_exact_s", build.exact},
          {"model_grid_s", build.grid},
          {"model_free_space_s", build.free_space}};
}

int run(int argc, char** argv) {
  std::vector<std::string> meshes = {"thesis_box", "elephant", "cow"};
  std::vector<std::string> presets = {"fast", "thorough"};
  std::vector<int> threads = {1, tbb::info::default_concurrency()};
  std::vector<int> points = {800};
  int trials = 20;
  bool json = false;
  mupf::BackendSetup backend;
  backend.grid_cache = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
      return argv[++i];
    };
    auto int_list = [&](long long lo, long long hi) {
      std::vector<int> v;
      for (const auto& t : split(value()))
        v.push_back(static_cast<int>(cli::parse_integer(a, t, lo, hi)));
      if (v.empty()) throw std::invalid_argument(a + ": an empty list");
      return v;
    };
    if (a == "--mesh") {
      meshes = split(value());
    } else if (a == "--trials") {
      trials = static_cast<int>(cli::parse_integer(a, value(), 1, 100000));
    } else if (a == "--threads") {
      threads = int_list(1, 1024);
    } else if (a == "--points") {
      points = int_list(20, 1000000);
    } else if (a == "--preset") {
      presets = split(value());
      for (const auto& p : presets)
        if (p != "fast" && p != "thorough")
          throw std::invalid_argument("--preset: fast or thorough, got '" + p + "'");
    } else if (a == "--grid-cell") {
      backend.grid_cell = cli::parse_double(a, value());
    } else if (a == "--grid-far-field") {
      const std::string v = value();
      if (v != "clamped" && v != "exact")
        throw std::invalid_argument("--grid-far-field: clamped or exact, got '" + v + "'");
      backend.far_field = v == "clamped" ? geometry::FarField::clamped : geometry::FarField::exact;
    } else if (a == "--grid-band") {
      backend.grid_band = cli::parse_double(a, value());
    } else if (a == "--grid-margin") {
      backend.grid_margin = cli::parse_double(a, value());
    } else if (a == "--json") {
      json = true;
    } else if (a == "--data-dir") {
      setenv("VTLOC_DATA_DIR", value().c_str(), 1);
    } else {
      throw std::invalid_argument("unknown option '" + a + "' (see --help)");
    }
  }
  if (!std::getenv("VTLOC_DATA_DIR")) setenv("VTLOC_DATA_DIR", "build/data", 1);
  std::sort(threads.begin(), threads.end());
  threads.erase(std::unique(threads.begin(), threads.end()), threads.end());
  if (!json) print_header();
  for (const auto& mesh : meshes) {
    // The model is built on all cores, as the tools and the daemon build it at start-up.
    const auto object = test::load_object(mesh, backend);
    const mupf::ModelTimings build = object->model.timings;
    const double lookup_ns = grid_lookup_ns(*object->grid);
    if (!json)
      std::printf(
          "# %s: %zu faces; model built in %.0f ms (exact %.0f, grid %.0f, free space "
          "%.0f); one grid lookup takes %.1f ns on this machine now\n",
          mesh.c_str(), object->mesh.faces.size(),
          1e3 * (build.exact + build.grid + build.free_space), 1e3 * build.exact, 1e3 * build.grid,
          1e3 * build.free_space, lookup_ns);
    for (const auto& preset : presets) {
      for (int n : points) {
        // The clouds do not depend on the threads: made once per size.
        std::vector<test::Trial> clouds;
        for (int s = 0; s < trials; ++s)
          clouds.push_back(test::make_visual_trial(*object, static_cast<std::uint64_t>(s),
                                                   static_cast<std::size_t>(n)));
        for (int th : threads) {
          tbb::global_control limit(tbb::global_control::max_allowed_parallelism, th);
          Case c;
          c.mesh = mesh;
          c.preset = preset;
          c.faces = object->mesh.faces.size();
          c.points = n;
          c.threads = th;
          c.trials = trials;
          for (int s = 0; s < trials; ++s) {
            mupf::LocalizationSetup setup = preset == "fast"
                                                ? mupf::localization_preset(mupf::Preset::fast)
                                                : mupf::localization_preset(mupf::Preset::thorough);
            setup.filter.seed = 1000 + static_cast<std::uint64_t>(s);
            const auto t0 = std::chrono::steady_clock::now();
            const mupf::LocalizationRun run =
                mupf::run_localization(object->model, setup, clouds[s].cloud, {});
            const double dt =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            const test::Outcome out = test::evaluate(*object, run.result.map, clouds[s].truth, dt);
            c.successes += out.success();
            if (!out.success())
              std::fprintf(
                  stderr, "  miss: %s seed %d: %.1f mm, %.1f deg (unrefined %.1f mm)\n",
                  mesh.c_str(), s, 1e3 * out.translation_error, out.rotation_error_deg,
                  1e3 * geometry::translation_error(run.result.unrefined_map, clouds[s].truth));
            c.translation_mm.push_back(1e3 * out.translation_error);
            c.rotation_deg.push_back(out.rotation_error_deg);
            c.time_s.push_back(dt);
            c.steps_s.push_back(run.result.timings.steps);
            c.refine_s.push_back(run.result.timings.refine);
            c.hypotheses_s.push_back(run.result.timings.hypotheses);
            c.polish_s.push_back(run.result.timings.polish);
            c.cloud_points.push_back(static_cast<double>(run.cloud_points));
          }
          if (json)
            std::cout << case_json(c, build, lookup_ns).dump() << "\n" << std::flush;
          else
            print_case(c);
        }
      }
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return cli::tool_main("vtloc-localize-bench", kHelp, argc, argv, [&] { return run(argc, argv); });
}
