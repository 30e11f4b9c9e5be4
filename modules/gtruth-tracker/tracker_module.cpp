#include "tracker_module.h"

#include <algorithm>
#include <chrono>

#include "vtloc/ports/time.h"

namespace vtloc::gtruth_tracker {

const ports::LogComponent& tracker_log() {
  static const ports::LogComponent log("vtloc-gtruth-tracker");
  return log;
}

TrackerModule::TrackerModule() : commands_(make_commands()) {}

TrackerModule::~TrackerModule() = default;

bool TrackerModule::configure(ports::ResourceFinder& rf) {
  // Errors propagate: RFModule prints them as one line "/<name>: configuration failed: why".
  setName(settings_.name);
  settings_ = read_settings(rf);
  setName(settings_.name);
  running_ = settings_.start;
  groundtruth::BoardTrackerConfig tracking{settings_.board, settings_.camera,
                                           settings_.object_in_board, settings_.estimate,
                                           std::nullopt};
  if (settings_.smoothing) tracking.smoothing = settings_.smoother;
  tracker_.emplace(tracking);
  ports::PortOptions image_opts;
  // The camera's image and a margin (3 bytes a pixel, rows padded, the header): larger
  // messages are refused before they are read.
  image_opts.max_message_bytes =
      static_cast<std::size_t>(settings_.camera.width + 8) * settings_.camera.height * 4 + 4096;
  image_port_.open(getName("image:i"), image_opts);
  pose_port_.open(getName("pose:o"));
  image_port_.useCallback([this](ImageMessage& m) { on_image(m); });
  attach(rpc_);
  rpc_.open(getName("rpc"));
  tracker_log().info("tracking board " + std::to_string(settings_.board.markers_x) + "x" +
                     std::to_string(settings_.board.markers_y) + " in " +
                     std::to_string(settings_.camera.width) + "x" +
                     std::to_string(settings_.camera.height) + " images" +
                     (running_ ? "" : " (stopped: send start)"));
  return true;
}

void TrackerModule::on_image(ImageMessage& m) {
  ports::Stamp stamp;
  const bool stamped = image_port_.getEnvelope(stamp);
  std::lock_guard<std::mutex> lock(mutex_);
  ++images_;
  if (!m.image) {
    last_reason_ = "unreadable image: " + m.error;
    image_log_.ignored(m.error);
    return;
  }
  const ports::ImageRgb& image = *m.image;
  const auto& cam = settings_.camera;
  if (image.width != cam.width || image.height != cam.height) {
    last_reason_ = "image " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                   " but the camera ([camera] width, height) is " + std::to_string(cam.width) +
                   "x" + std::to_string(cam.height);
    image_log_.ignored(last_reason_);
    return;
  }
  last_image_ = std::move(m.image);
  last_estimate_.reset();
  if (!running_) {
    ++stopped_images_;
    last_reason_ = "stopped (send start)";
    return;
  }
  if (!stamped) {
    stamp = {own_seq_++, ports::Time::now()};  // as Stamp::update()
  }
  const auto begin = std::chrono::steady_clock::now();
  // Three 8-bit channels: the detector converts them to grey (a black and white board looks
  // the same whatever the channel order).
  const groundtruth::ImageView view{
      image.width, image.height, 3, 0,
      reinterpret_cast<const std::uint8_t*>(last_image_->pixels.data())};
  std::optional<groundtruth::TrackedPose> tracked;
  try {
    tracked = tracker_->track(view, stamp.time);
  } catch (const std::exception& e) {
    last_reason_ = std::string("board estimation failed: ") + e.what();
    image_log_.ignored(last_reason_);
    return;
  }
  processing_ms_.push_back(
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - begin).count());
  if (processing_ms_.size() > 100) processing_ms_.pop_front();
  if (!tracked) {
    ++no_board_;
    last_reason_ = tracker_->why() + " in the last image";
    return;
  }
  last_estimate_ = tracked->board;
  last_pose_ = tracked->object_in_root;
  last_reason_ = "tracking";
  publish(tracked->object_in_root, stamp);
}

void TrackerModule::publish(const geometry::Pose& p, const ports::Stamp& stamp) {
  auto& b = pose_port_.prepare();
  b.clear();
  const auto& q = p.orientation;
  for (double v : {p.position.x(), p.position.y(), p.position.z(), q.x(), q.y(), q.z(), q.w()})
    b.addFloat64(v);
  pose_port_.setEnvelope(stamp);
  pose_port_.write();
  ++poses_;
}

bool TrackerModule::interruptModule() {
  image_port_.interrupt();
  rpc_.interrupt();
  return true;
}

bool TrackerModule::close() {
  rpc_.close();
  image_port_.close();
  pose_port_.close();
  return true;
}

}  // namespace vtloc::gtruth_tracker
