#include "viewer_module.h"

#include <cstdio>
#include <stdexcept>

#include "image_overlay.h"
#include "png_file.h"
#include "pose_message.h"
#include "vtloc/geometry/object_library.h"
#include "vtloc/ports/output_path.h"

namespace vtloc::viewer {

const ports::LogComponent& viewer_log() {
  static const ports::LogComponent log("vtloc-viewer");
  return log;
}

ViewerModule::ViewerModule() { setName(settings_.name); }

ViewerModule::~ViewerModule() { close(); }

bool ViewerModule::configure(ports::ResourceFinder& rf) {
  settings_ = read_settings(rf);  // throws with the file, group and key
  setName(settings_.name);
  geometry::TriangleMesh mesh = geometry::resolve_object(settings_.mesh, settings_.mesh_size);
  display_ = std::make_unique<render::OffscreenDisplay>();
  if (!display_->available()) throw std::runtime_error("no display for VTK: " + display_->reason());
  symmetries_ = geometry::symmetries_for_object(settings_.mesh);
  edges_ = feature_edges(mesh);
  renderer_ = std::make_unique<SceneRenderer>(std::move(mesh), settings_);

  ports::PortOptions pose_opts, cloud_opts, contacts_opts, image_opts, rpc_opts;
  // Up to twice max_image_mb reaches on_image, to be counted there; larger is the port's refusal.
  image_opts.max_message_bytes = static_cast<std::size_t>(2 * settings_.max_image_mb * 1e6) + 65536;
  pose_opts.max_message_bytes = 4096;
  cloud_opts.max_message_bytes = settings_.max_cloud_points * 48 + 4096;  // as the localizer's
  contacts_opts.max_message_bytes = settings_.max_contacts * 48 + 4096;
  rpc_opts.max_message_bytes = 64 * 1024;
  estimate_in_.open(getName("estimate:i"), pose_opts);
  estimate_in_.useCallback([this](ports::Bottle& b) { on_pose(b, PoseInput::estimate); });
  truth_in_.open(getName("truth:i"), pose_opts);
  truth_in_.useCallback([this](ports::Bottle& b) { on_pose(b, PoseInput::truth); });
  tracker_in_.open(getName("tracker:i"), pose_opts);
  tracker_in_.useCallback([this](ports::Bottle& b) { on_pose(b, PoseInput::tracker); });
  hand_in_.open(getName("hand:i"), pose_opts);
  hand_in_.useCallback([this](ports::Bottle& b) { on_hand(b); });
  image_in_.open(getName("image:i"), image_opts);
  image_in_.useCallback([this](RawImageMessage& m) { on_image(m); });
  cloud_in_.open(getName("cloud:i"), cloud_opts);
  cloud_in_.useCallback([this](localizer::CloudMessage& m) { on_cloud(m); });
  contacts_in_.open(getName("contacts:i"), contacts_opts);
  contacts_in_.useCallback([this](ports::Bottle& b) { on_contacts(b); });
  attach(rpc_);
  rpc_.open(getName("rpc"), rpc_opts);  // last: once it exists, everything is ready
  viewer_log().info(
      "ready: " + rpc_.name() +
      " (and estimate:i, truth:i, tracker:i, cloud:i, contacts:i, hand:i, image:i), mesh " +
      settings_.mesh + ", output " + settings_.output_dir.string() +
      (display_->started_xvfb() ? ", private Xvfb" : ", DISPLAY") +
      (settings_.period > 0 ? ", recording every " + std::to_string(settings_.period) + " s"
                            : std::string()));
  return true;
}

void ViewerModule::on_pose(ports::Bottle& b, PoseInput input) {
  PoseMessage m;
  try {
    m = pose_from_bottle(b, settings_.max_coordinate);
  } catch (const std::exception& e) {
    (input == PoseInput::truth     ? truth_log_
     : input == PoseInput::tracker ? tracker_log_
                                   : estimate_log_)
        .ignored(e.what());
    return;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  switch (input) {
    case PoseInput::truth:
      scene_.truth = m.pose;
      ++truths_;
      break;
    case PoseInput::tracker:
      scene_.tracker = m.pose;
      ++tracker_poses_;
      break;
    case PoseInput::estimate:
      scene_.estimate = m.pose;
      scene_.steps = m.steps;
      ++estimates_;
      break;
  }
}

void ViewerModule::on_hand(ports::Bottle& b) {
  HandDrawing hand;
  try {
    hand = hand_from_bottle(b, settings_.max_coordinate);
  } catch (const std::exception& e) {
    hand_log_.ignored(e.what());
    return;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  scene_.hand = hand;
  ++hand_states_;
}

void ViewerModule::on_cloud(localizer::CloudMessage& m) {
  localizer::ScreenedPoints s = localizer::screen_cloud(
      std::move(m.points), settings_.max_cloud_points, settings_.max_coordinate);
  if (!s.refused.empty()) {
    cloud_log_.ignored(s.refused);
    return;
  }
  if (s.dropped > 0) cloud_log_.ignored(s.dropped_note() + " (the others are kept)");
  std::lock_guard<std::mutex> lock(mutex_);
  scene_.cloud = std::move(s.points);  // an empty cloud clears the drawing
  ++clouds_;
}

void ViewerModule::on_contacts(ports::Bottle& b) {
  localizer::ScreenedPoints s =
      localizer::screen_contacts(b, settings_.max_contacts, settings_.max_coordinate);
  if (!s.refused.empty()) {
    contacts_log_.ignored(s.refused);
    return;
  }
  if (s.dropped > 0) contacts_log_.ignored(s.dropped_note() + " (the others are kept)");
  std::lock_guard<std::mutex> lock(mutex_);
  scene_.contacts = std::move(s.points);
  ++contact_messages_;
}

void ViewerModule::on_image(RawImageMessage& m) {
  const double limit = settings_.max_image_mb * 1e6;
  if (static_cast<double>(m.bytes.size()) > limit) {
    image_log_.ignored("message of " + std::to_string(m.bytes.size()) +
                       " bytes, over max_image_mb " + std::to_string(settings_.max_image_mb));
    return;
  }
  ports::ImageRgb image;
  try {
    ports::BottleLimits limits;
    limits.max_bytes = static_cast<std::size_t>(limit);
    ports::read_wire(image, m.bytes, m.dialect, limits);
  } catch (const std::exception& e) {
    image_log_.ignored(e.what());
    return;
  }
  const ImageCamera& cam = settings_.image_camera;
  if (image.width != cam.width || image.height != cam.height) {
    image_log_.ignored(std::to_string(image.width) + "x" + std::to_string(image.height) +
                       " image, [image_camera] is " + std::to_string(cam.width) + "x" +
                       std::to_string(cam.height));
    return;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  image_ = std::move(image);
  ++images_;
}

bool ViewerModule::write_overlay(const Scene& scene, const std::filesystem::path& png) {
  ports::ImageRgb image;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!image_) return false;
    image = *image_;
  }
  std::vector<OverlayPose> poses;
  if (scene.tracker) poses.push_back({*scene.tracker, settings_.style.tracker_color});
  if (scene.estimate) poses.push_back({*scene.estimate, settings_.style.estimate_color});
  draw_edges(image, settings_.image_camera, edges_, poses, settings_.style.overlay_line_width);
  write_png(image, png);
  std::lock_guard<std::mutex> lock(mutex_);
  ++overlays_;
  count_written(png);
  return true;
}

std::filesystem::path overlay_path(const std::filesystem::path& png) {
  return png.parent_path() / (png.stem().string() + "-image.png");
}

SceneInfo ViewerModule::current_info() {
  return scene_info(scene_.estimate, scene_.truth, scene_.tracker, scene_.steps, symmetries_);
}

Scene ViewerModule::current_scene() {
  std::lock_guard<std::mutex> lock(mutex_);
  Scene s = scene_;
  s.info = info_lines(current_info(), s.estimate.has_value());
  return s;
}

bool ViewerModule::updateModule() {
  if (settings_.period <= 0 || !renderer_) return true;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (recording_stopped_) return true;
    if (estimates_ + truths_ + tracker_poses_ + clouds_ + contact_messages_ + hand_states_ +
            images_ ==
        0)
      return true;  // nothing yet
    if (frames_ >= settings_.max_frames) {
      recording_stopped_ = true;
      viewer_log().info("recording stopped: max_frames " + std::to_string(settings_.max_frames) +
                        " frames written");
      return true;
    }
    if (const std::string why = quota_refusal(); !why.empty()) {
      recording_stopped_ = true;
      viewer_log().warn("recording stopped: " + why);
      return true;
    }
  }
  try {
    // The next frame number whose file does not exist (an earlier run's frames are kept).
    std::filesystem::path path;
    for (;;) {
      char name[32];
      std::snprintf(name, sizeof name, "/frame-%06llu.png",
                    static_cast<unsigned long long>(frame_names_++));
      path = ports::resolve_output_path(settings_.output_dir, settings_.record_dir + name, true);
      std::error_code ec;
      if (!std::filesystem::exists(path, ec) && !std::filesystem::exists(overlay_path(path), ec))
        break;
    }
    const Scene scene = current_scene();
    const CameraPose camera = renderer_->render(scene, path);
    write_overlay(scene, overlay_path(path));
    std::lock_guard<std::mutex> lock(mutex_);
    last_camera_ = camera;
    ++frames_;
    count_written(path);
    last_file_ = path.string();
  } catch (const std::exception& e) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (++render_failures_ <= 3 || render_failures_ % 100 == 0)
      viewer_log().warn("frame not written (" + std::to_string(render_failures_) +
                        " failures): " + e.what());
  }
  return true;
}

bool ViewerModule::interruptModule() {
  estimate_in_.interrupt();
  truth_in_.interrupt();
  tracker_in_.interrupt();
  hand_in_.interrupt();
  image_in_.interrupt();
  cloud_in_.interrupt();
  contacts_in_.interrupt();
  rpc_.interrupt();
  return true;
}

bool ViewerModule::close() {
  rpc_.close();
  estimate_in_.close();
  truth_in_.close();
  tracker_in_.close();
  hand_in_.close();
  image_in_.close();
  cloud_in_.close();
  contacts_in_.close();
  renderer_.reset();  // joins the render thread before the display goes away
  display_.reset();
  return true;
}

}  // namespace vtloc::viewer
