#pragma once
// The simulator's RGB-D images, rendered on a thread of their own from a snapshot of the world
// taken at the image's simulated time, so that rendering (tens of ms at 640 x 480) does not hold
// the physics back. An image due while the previous one is still rendering is dropped and
// counted, as a camera driver drops the frames its consumer is too slow for; when the
// simulation runs as fast as possible, offer() waits for the renderer instead, so every image
// is made. Each image's noise is drawn from the seed and the image's index (its simulated time
// over the period): the same images whatever the timing.
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>

#include "simulator_settings.h"
#include "vtloc/sim/colour_camera.h"

namespace vtloc::simulator {

class CameraImages {
 public:
  using Publish = std::function<void(const sim::RgbdImage&)>;
  /// Throws std::invalid_argument for a bad camera configuration.
  CameraImages(const ImageSettings& settings, const sim::World& world, std::uint64_t seed,
               Publish publish);
  ~CameraImages();  // waits for the image being rendered
  CameraImages(const CameraImages&) = delete;
  CameraImages& operator=(const CameraImages&) = delete;

  /// The world now, for an image: taken when the renderer is free (or, with `wait`, once it is).
  void offer(const sim::World& world, bool wait);
  std::uint64_t rendered() const;
  std::uint64_t dropped() const;

 private:
  void run();

  ImageSettings settings_;
  std::uint64_t seed_;
  Publish publish_;
  sim::ColourCamera camera_;
  sim::SceneSnapshot snapshot_;
  mutable std::mutex mutex_;
  std::condition_variable wake_, idle_;
  bool pending_ = false, stopping_ = false;
  std::uint64_t rendered_ = 0, dropped_ = 0;
  std::thread thread_;
};

}  // namespace vtloc::simulator
