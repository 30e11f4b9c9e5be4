#include "camera_images.h"

#include <cmath>

#include "vtloc/groundtruth/board_texture.h"

namespace vtloc::simulator {

CameraImages::CameraImages(const ImageSettings& settings, const sim::World& world,
                           std::uint64_t seed, Publish publish)
    : settings_(settings),
      seed_(seed),
      publish_(std::move(publish)),
      camera_(settings.camera, seed),
      snapshot_(world) {
  if (settings_.board) {
    camera_.set_object_texture(groundtruth::board_on_object(
        groundtruth::BoardTexture(settings_.board_spec), settings_.object_in_board));
  }
  thread_ = std::thread([this] { run(); });
}

CameraImages::~CameraImages() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void CameraImages::offer(const sim::World& world, bool wait) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (pending_ && !wait) {
    ++dropped_;
    return;
  }
  idle_.wait(lock, [this] { return !pending_; });
  snapshot_.update(world);
  pending_ = true;
  wake_.notify_one();
}

void CameraImages::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    wake_.wait(lock, [this] { return pending_ || stopping_; });
    if (stopping_) return;
    // The snapshot is the renderer's until pending_ is cleared: render without the lock.
    lock.unlock();
    const auto index =
        static_cast<std::uint64_t>(std::llround(snapshot_.time() / settings_.period));
    camera_.reseed(seed_ ^ (index * 0x9e3779b97f4a7c15ULL));
    const sim::RgbdImage image = camera_.capture(snapshot_);
    publish_(image);
    lock.lock();
    ++rendered_;
    pending_ = false;
    idle_.notify_all();
  }
}

std::uint64_t CameraImages::rendered() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return rendered_;
}

std::uint64_t CameraImages::dropped() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return dropped_;
}

}  // namespace vtloc::simulator
