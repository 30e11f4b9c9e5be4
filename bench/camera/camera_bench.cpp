// Cost of the simulated camera images at 640 x 480 (vtloc-simulator's camera/rgb:o and
// camera/depth:o, the thesis box with its marker board, hand in view) and of the ground-truth
// tracker's board pose on one of them. Run with --benchmark_repetitions=N to get medians;
// `threads` is TBB's limit (the simulator renders with every core, the tracker uses OpenCV's).
#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include "scene_rays.h"
#include "vtloc/groundtruth/board.h"
#include "vtloc/groundtruth/board_texture.h"
#include "vtloc/sim/colour_camera.h"
#include "vtloc/sim/depth_camera.h"
#include "world_impl.h"

namespace {

using namespace vtloc;

const geometry::Vector3 kBox{0.24, 0.17, 0.055};

struct Scene {
  sim::World world{sim::thesis_scenario(sim::box_mesh(kBox.x(), kBox.y(), kBox.z()))};
  groundtruth::BoardSpec spec;
  Scene() { world.step(20); }
};

Scene& scene() {
  static Scene s;
  return s;
}

void BM_ColourCapture(benchmark::State& state) {
  tbb::global_control threads(tbb::global_control::max_allowed_parallelism, state.range(1));
  sim::ColourCameraConfig c;
  c.supersample = static_cast<int>(state.range(0));
  sim::ColourCamera camera(c, 1);
  camera.set_object_texture(groundtruth::board_on_object(
      groundtruth::BoardTexture(scene().spec), groundtruth::sheet_to_object(scene().spec, kBox)));
  // As vtloc-simulator renders: the state copied into a snapshot, the image made from it.
  sim::SceneSnapshot snapshot(scene().world);
  for (auto _ : state) {
    snapshot.update(scene().world);
    benchmark::DoNotOptimize(camera.capture(snapshot));
  }
  state.counters["images/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ColourCapture)
    ->ArgNames({"supersample", "threads"})
    ->Args({1, 1})
    ->Args({1, 2})
    ->Args({2, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_DepthCapture(benchmark::State& state) {
  tbb::global_control threads(tbb::global_control::max_allowed_parallelism, state.range(0));
  sim::DepthCameraConfig c;
  c.intrinsics = sim::CameraIntrinsics::from_fov(640, 480, 1.0471975511965976);
  sim::DepthCamera camera(c, 1);
  for (auto _ : state) benchmark::DoNotOptimize(camera.capture(scene().world));
}
BENCHMARK(BM_DepthCapture)
    ->ArgNames({"threads"})
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The baseline the image tiles replaced: one mj_ray per pixel over every geom (640 x 480, the
// depth camera's rays, one thread), against the tiled caster on the same rays.
void BM_RaysPerPixel(benchmark::State& state) {
  const sim::World::Impl& w = scene().world.impl();
  const auto k = sim::CameraIntrinsics::from_fov(640, 480, 1.0471975511965976);
  const sim::DepthCameraConfig c;
  const Eigen::Vector3d eye = w.to_world(c.pose.position);
  const Eigen::Quaterniond q = w.root_in_world.orientation * c.pose.orientation;
  const bool tiled = state.range(0) == 1;
  long hits = 0;
  for (auto _ : state) {
    const sim::detail::SceneRays rays(w.model, w.data, w.ray_groups, k, eye, q);
    const mjtNum pnt[3] = {eye.x(), eye.y(), eye.z()};
    for (int v = 0; v < k.height; ++v) {
      for (int u = 0; u < k.width; ++u) {
        if (tiled) {
          hits += rays.cast(u, v).geom >= 0;
        } else {
          const Eigen::Vector3d d = rays.direction(u, v);
          const mjtNum vec[3] = {d.x(), d.y(), d.z()};
          int geom = -1;
          mj_ray(w.model, w.data, pnt, vec, w.ray_groups.data(), 1, -1, &geom);
          hits += geom >= 0;
        }
      }
    }
  }
  benchmark::DoNotOptimize(hits);
}
BENCHMARK(BM_RaysPerPixel)
    ->ArgNames({"tiled"})
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_BoardPose(benchmark::State& state) {
  sim::ColourCameraConfig c;
  c.noise_sigma = 2.0;
  sim::ColourCamera camera(c, 1);
  camera.set_object_texture(groundtruth::board_on_object(
      groundtruth::BoardTexture(scene().spec), groundtruth::sheet_to_object(scene().spec, kBox)));
  const sim::RgbdImage image = camera.capture(scene().world);
  const groundtruth::CameraModel model = groundtruth::camera_model(c.intrinsics, c.pose);
  const groundtruth::ImageView view{image.width, image.height, 3, 0, image.rgb.data()};
  int markers = 0;
  for (auto _ : state) {
    const auto estimate = groundtruth::estimate_board_pose(view, scene().spec, model);
    markers = estimate ? estimate->markers : 0;
  }
  state.counters["markers"] = markers;
}
BENCHMARK(BM_BoardPose)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
