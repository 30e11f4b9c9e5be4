#pragma once
// A ray-cast colour camera: the scene as an RGB image, one ray per pixel (or supersample² rays,
// box-averaged) and the exact depth of each pixel centre, each surface in its MuJoCo colour under a
// head light and a light from above, the object's surface optionally textured (e.g. with a printed
// marker board).
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <random>
#include <vector>

#include "vtloc/sim/depth_camera.h"

namespace vtloc::sim {

/// Grey level (0 black .. 1 white) of the object's surface at a point of the object frame, or
/// nullopt where the object shows its own colour.
using SurfaceTexture = std::function<std::optional<double>(const Vector3& point_in_object)>;

struct ColourCameraConfig {
  /// 640 x 480, 60° vertical field of view (an RGB-D sensor's colour camera).
  CameraIntrinsics intrinsics = CameraIntrinsics::from_fov(640, 480, 1.0471975511965976);
  /// Optical frame -> root frame; default: the depth camera's default pose.
  Pose pose = DepthCameraConfig{}.pose;
  int supersample = 1;       ///< rays per pixel along each axis, 1..4
  double ambient = 0.35;     ///< share of the light that reaches every surface
  double noise_sigma = 0.0;  ///< Gaussian noise per channel, grey levels (0..255 scale)
  double max_range = 3.0;    ///< m; beyond it (or no hit) the background
  std::array<std::uint8_t, 3> background{150, 160, 170};
};

/// Throws std::invalid_argument naming the first bad field.
void validate(const ColourCameraConfig& config);

/// A colour image and the depth image registered to it (same pixels), as an RGB-D sensor gives.
struct RgbdImage {
  double time = 0.0;  ///< simulated time of the capture
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  ///< row-major, 3 bytes per pixel (R, G, B), no padding
  std::vector<float> depth;       ///< row-major, along the optical axis (m), 0 = nothing
};

/// What a camera sees of a world at one instant, copied so that the image can be rendered on
/// another thread while the world steps on (the world must outlive the snapshot: they share
/// its model). update() copies the state again without allocating.
class SceneSnapshot {
 public:
  explicit SceneSnapshot(const World& world);
  ~SceneSnapshot();
  SceneSnapshot(const SceneSnapshot&) = delete;
  SceneSnapshot& operator=(const SceneSnapshot&) = delete;
  void update(const World& world);
  double time() const;
  bool of(const World& world) const;

  struct Impl;
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

class ColourCamera {
 public:
  ColourCamera(ColourCameraConfig config, std::uint64_t seed);
  void set_object_texture(SurfaceTexture texture) { texture_ = std::move(texture); }
  /// Restarts the pixel noise's generator.
  void reseed(std::uint64_t seed) { rng_.seed(seed); }
  /// Renders the world now (through a snapshot kept for the next capture of the same world:
  /// making one allocates MuJoCo's data, which costs more than the image).
  RgbdImage capture(const World& world);
  RgbdImage capture(const SceneSnapshot& scene);
  const ColourCameraConfig& config() const { return config_; }

 private:
  ColourCameraConfig config_;
  SurfaceTexture texture_;
  std::mt19937_64 rng_;
  std::unique_ptr<SceneSnapshot> scratch_;
};

}  // namespace vtloc::sim
