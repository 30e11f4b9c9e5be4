#pragma once
// A ray-cast depth camera: one MuJoCo ray per pixel, so whatever is in front of the object (the
// hand) hides it. Points of the object are segmented by the geom each ray hits.
#include <cstdint>
#include <random>
#include <vector>

#include "vtloc/sim/world.h"

namespace vtloc::sim {

struct CameraIntrinsics {
  int width = 160;
  int height = 120;
  double fx = 140.0;  // pixels
  double fy = 140.0;
  double cx = 79.5;  // principal point (pixel centres are at integer coordinates)
  double cy = 59.5;

  /// Square pixels, principal point at the image centre, vertical field of view in radians.
  static CameraIntrinsics from_fov(int width, int height, double fov_y);
};

using geometry::look_at;

struct DepthCameraConfig {
  CameraIntrinsics intrinsics;
  /// Optical frame -> root frame. Default: iCub's left eye looking at the thesis object.
  Pose pose = look_at({-0.06, -0.034, 0.33}, {-0.40, 0.0, -0.07});
  double noise_sigma = 0.002;     // Gaussian noise per coordinate of every point (m)
  double outlier_fraction = 0.0;  // fraction of object points moved along their ray
  double outlier_range = 0.05;    // outliers move by U(-range, range) along the ray (m)
  double max_range = 3.0;         // m
  // An RGB-D sensor's errors (sim::WorldErrors, category camera; off by default), on the
  // object's pixels:
  /// Axial noise σ_z = base + quadratic · (z − reference)² along the optical axis (m) and
  /// lateral noise of σ_px pixels (σ_L = σ_px · z / f), as Nguyen et al. (2012) measured.
  double axial_noise_base = 0.0;
  double axial_noise_quadratic = 0.0;  // 1/m
  double axial_noise_reference = 0.4;  // m
  double lateral_noise_px = 0.0;
  /// Depth quantised in steps of depth_step · z² (disparity quantisation, Khoshelham and
  /// Elberink 2012); 0 = none.
  double depth_step = 0.0;  // 1/m
  /// At a depth edge (a 4-neighbour nearer or farther by more than edge_jump) a pixel takes,
  /// with this probability, a depth drawn between its own and the neighbour's (flying pixels).
  double flying_pixels = 0.0;
  double edge_jump = 0.02;  // m
  double holes = 0.0;       // fraction of object pixels with no depth
  /// The camera's pose as the robot believes it: points are expressed through `pose * error`
  /// while the rays leave from `pose` (identity: exact extrinsics).
  Pose extrinsics_error = Pose::identity();
};

enum class PixelLabel : std::uint8_t { none = 0, object = 1, hand = 2, scene = 3 };

struct DepthFrame {
  double time = 0.0;
  int width = 0;
  int height = 0;
  std::vector<float> depth;        // row-major, along the optical axis (m), 0 = no hit
  std::vector<PixelLabel> labels;  // row-major
  PointCloud object_points;        // segmented object points with noise, root frame
  std::vector<int> object_pixels;  // pixel index of each object point
};

class DepthCamera {
 public:
  DepthCamera(DepthCameraConfig config, std::uint64_t seed);
  DepthFrame capture(const World& world);
  const DepthCameraConfig& config() const { return config_; }

 private:
  DepthCameraConfig config_;
  std::mt19937_64 rng_;
};

}  // namespace vtloc::sim
