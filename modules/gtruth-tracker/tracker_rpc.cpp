// The RPC commands of vtloc-gtruth-tracker. Replies start with the vocab [ok] or [fail]; a
// [fail] is followed by one string saying why.
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "tracker_module.h"
#include "vtloc/groundtruth/opencv.h"
#include "vtloc/ports/output_path.h"
#include "vtloc/ports/rpc_reply.h"

namespace vtloc::gtruth_tracker {

namespace {

using ports::Bottle;
using ports::rpc::add_pair;
using ports::rpc::fail;

void add_pose(Bottle& reply, const std::string& key, const std::optional<geometry::Pose>& pose) {
  Bottle& l = ports::rpc::add_key(reply, key);
  if (!pose) return;
  const auto& p = pose->position;
  const auto& q = pose->orientation;
  for (double v : {p.x(), p.y(), p.z(), q.x(), q.y(), q.z(), q.w()}) l.addFloat64(v);
}

}  // namespace

// One row per command: the help list and the dispatch come from the same table.
ports::rpc::CommandTable TrackerModule::make_commands() {
  return ports::rpc::CommandTable({
      {"status",
       "status: running or not and why nothing is published, images, poses, the last pose, "
       "markers and reprojection error, processing time, the board offset",
       [this](const Bottle&, Bottle& reply) { rpc_status(reply); }},
      {"start", "start: publish a pose for every image where the board is seen",
       [this](const Bottle&, Bottle& reply) {
         std::lock_guard<std::mutex> lock(mutex_);
         running_ = true;
         ports::rpc::ok(reply);
       }},
      {"stop", "stop: read images but publish nothing until start",
       [this](const Bottle&, Bottle& reply) {
         std::lock_guard<std::mutex> lock(mutex_);
         running_ = false;
         tracker_->reset();
         ports::rpc::ok(reply);
       }},
      {"set-offset",
       "set-offset x y z [phi theta psi]: the object frame in the board frame (m; degrees, "
       "ZYX Euler angles), e.g. the box centre from the board's corner",
       [this](const Bottle& command, Bottle& reply) { rpc_set_offset(command, reply); }},
      {"snapshot",
       "snapshot NAME.png: the last image with the markers found and the board's and the "
       "object's axes drawn, inside the output directory; replies with the absolute path",
       [this](const Bottle& command, Bottle& reply) { rpc_snapshot(command, reply); }},
  });
}

bool TrackerModule::respond(const Bottle& command, Bottle& reply) {
  return commands_.dispatch(command, reply);  // false for a stop word: basicRespond says [bye]
}

void TrackerModule::rpc_status(Bottle& reply) {
  std::lock_guard<std::mutex> lock(mutex_);
  ports::rpc::ok(reply);
  add_pair(reply, "running", std::string(running_ ? "yes" : "no"));
  add_pair(reply, "state", last_reason_);
  add_pair(reply, "images", images_);
  add_pair(reply, "poses", poses_);
  add_pair(reply, "no_board", no_board_);
  add_pair(reply, "ignored_images", image_log_.total());
  add_pair(reply, "stopped_images", stopped_images_);
  add_pose(reply, "pose", last_pose_);
  add_pair(reply, "markers", last_estimate_ ? last_estimate_->markers : 0);
  add_pair(reply, "reprojection_px", last_estimate_ ? last_estimate_->reprojection_error_px : 0.0);
  std::vector<double> ms(processing_ms_.begin(), processing_ms_.end());
  std::sort(ms.begin(), ms.end());
  add_pair(reply, "processing_ms_median", ms.empty() ? 0.0 : ms[ms.size() / 2]);
  add_pose(reply, "offset", tracker_->config().object_in_board);
  add_pair(reply, "smoothing", std::string(tracker_->config().smoothing ? "on" : "off"));
}

void TrackerModule::rpc_set_offset(const Bottle& command, Bottle& reply) {
  std::vector<double> v;
  for (std::size_t i = 1; i < command.size(); ++i) {
    if (!command.get(i).isFloat64() && !command.get(i).isInt32() && !command.get(i).isInt64()) {
      fail(reply, "set-offset: x y z [phi theta psi] must be numbers");
      return;
    }
    v.push_back(command.get(i).asFloat64());
  }
  try {
    const geometry::Pose offset = offset_from_numbers(v);
    std::lock_guard<std::mutex> lock(mutex_);
    tracker_->set_offset(offset);
  } catch (const std::exception& e) {
    fail(reply, std::string("set-offset: ") + e.what());
    return;
  }
  ports::rpc::ok(reply);
}

void TrackerModule::rpc_snapshot(const Bottle& command, Bottle& reply) {
  if (command.size() != 2 || !command.get(1).isString()) {
    fail(reply, "usage: snapshot NAME.png");
    return;
  }
  std::filesystem::path path;
  try {
    path = ports::resolve_output_path(settings_.output_dir, command.get(1).asString(), true);
  } catch (const std::exception& e) {
    fail(reply, std::string("snapshot: ") + e.what());
    return;
  }
  cv::Mat bgr;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!last_image_) {
      fail(reply, "snapshot: no image received yet");
      return;
    }
    const ports::ImageRgb& image = *last_image_;
    const cv::Mat rgb(image.height, image.width, CV_8UC3,
                      const_cast<ports::PixelRgb*>(image.pixels.data()));
    cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
    if (last_estimate_) {
      const geometry::Pose object =
          last_estimate_->board_in_root * tracker_->config().object_in_board;
      groundtruth::draw_estimate(bgr, *last_estimate_, settings_.board, settings_.camera,
                                 {last_estimate_->board_in_root, object});
    }
  }
  if (!cv::imwrite(path.string(), bgr)) {
    fail(reply, "snapshot: could not write " + path.string());
    return;
  }
  ports::rpc::ok(reply);
  reply.addString(path.string());
}

}  // namespace vtloc::gtruth_tracker
