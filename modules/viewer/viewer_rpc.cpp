// The RPC commands of vtloc-viewer. Replies start with the vocab [ok] or [fail]; a [fail] is
// followed by one string saying why.
#include <cstdio>

#include "viewer_module.h"
#include "vtloc/ports/output_path.h"
#include "vtloc/ports/rpc_commands.h"
#include "vtloc/ports/rpc_reply.h"

namespace vtloc::viewer {

namespace {

using ports::rpc::add_pair;
using ports::rpc::fail;

void add_pose(ports::Bottle& reply, const std::string& key,
              const std::optional<geometry::Pose>& pose) {
  ports::Bottle& l = ports::rpc::add_key(reply, key);
  if (!pose) return;
  const auto& p = pose->position;
  const auto& q = pose->orientation;
  for (double v : {p.x(), p.y(), p.z(), q.x(), q.y(), q.z(), q.w()}) l.addFloat64(v);
}

void add_camera(ports::Bottle& reply, const std::optional<CameraPose>& camera) {
  ports::Bottle& l = ports::rpc::add_key(reply, "camera");  // eye x y z target x y z
  if (!camera) return;
  for (const auto* v : {&camera->eye, &camera->target})
    for (int i = 0; i < 3; ++i) l.addFloat64((*v)[i]);
}

/// key_mm and key_deg, or nothing when that error is unknown.
void add_error(ports::Bottle& reply, const std::string& key, const std::optional<PoseError>& e) {
  if (!e) return;
  add_pair(reply, key + "_mm", e->position_mm);
  add_pair(reply, key + "_deg", e->rotation_deg);
}

}  // namespace

// One row per command: the help list and the dispatch come from the same table.
ports::rpc::CommandTable ViewerModule::make_commands() {
  using ports::Bottle;
  return ports::rpc::CommandTable({
      {"snapshot",
       "snapshot [FILE.png [overwrite]]: render the scene to FILE.png inside the output "
       "directory (default snapshot-NNNNNN.png, the next free number) and, once image:i has "
       "had an image, its overlay to FILE-image.png; an existing file is replaced only with "
       "overwrite; replies with the absolute path, what was drawn, the camera and the image",
       [this](const Bottle& command, Bottle& reply) { rpc_snapshot(command, reply); }},
      {"clear",
       "clear: forget the estimate, both truths, the cloud, the contacts, the hand and the image",
       [this](const Bottle&, Bottle& reply) { rpc_clear(reply); }},
      {"status",
       "status: inputs received and ignored, what is drawn, the estimate's errors "
       "(error_truth_mm/deg, error_tracker_mm/deg), steps, the last camera, snapshots and "
       "recorded frames",
       [this](const Bottle&, Bottle& reply) { rpc_status(reply); }},
  });
}

bool ViewerModule::respond(const ports::Bottle& command, ports::Bottle& reply) {
  return commands_.dispatch(command, reply);  // false for a stop word: basicRespond says [bye]
}

void ViewerModule::rpc_clear(ports::Bottle& reply) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    scene_ = Scene{};
    image_.reset();
  }
  ports::rpc::ok(reply);
}

std::string ViewerModule::quota_refusal() const {
  const double limit = settings_.max_output_mb * 1e6;
  if (static_cast<double>(bytes_written_) < limit) return "";
  return "quota: " + std::to_string(bytes_written_ / 1000000) +
         " MB of PNGs written, max_output_mb " + std::to_string(settings_.max_output_mb);
}

void ViewerModule::count_written(const std::filesystem::path& png) {
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(png, ec);
  if (!ec) bytes_written_ += size;
}

void ViewerModule::rpc_snapshot(const ports::Bottle& command, ports::Bottle& reply) {
  const bool overwrite = command.size() == 3 && command.get(2).asString() == "overwrite";
  if (command.size() > 3 || (command.size() >= 2 && !command.get(1).isString()) ||
      (command.size() == 3 && !overwrite)) {
    fail(reply,
         "usage: snapshot [FILE.png [overwrite]] (a relative name inside the output directory)");
    return;
  }
  std::filesystem::path path;
  try {
    std::lock_guard<std::mutex> lock(mutex_);
    if (const std::string why = quota_refusal(); !why.empty()) {
      fail(reply, "refused: " + why);
      return;
    }
    if (command.size() >= 2) {
      path = ports::resolve_output_path(settings_.output_dir, command.get(1).asString(), true);
      std::error_code ec;
      for (const auto& p : {path, overlay_path(path)}) {
        if (!overwrite && std::filesystem::exists(p, ec) && (p == path || image_)) {
          fail(reply, "refused: " + p.string() +
                          " exists (snapshot NAME overwrite replaces it; another name keeps it)");
          return;
        }
      }
    } else {
      // The next number whose file does not exist yet (an earlier run's are kept).
      for (;;) {
        char name[32];
        std::snprintf(name, sizeof name, "snapshot-%06llu.png",
                      static_cast<unsigned long long>(++snapshot_names_));
        path = ports::resolve_output_path(settings_.output_dir, name, true);
        std::error_code ec;
        if (!std::filesystem::exists(path, ec) && !std::filesystem::exists(overlay_path(path), ec))
          break;
      }
    }
  } catch (const std::exception& e) {
    fail(reply, std::string("refused: ") + e.what());
    return;
  }
  const Scene scene = current_scene();
  CameraPose camera;
  try {
    camera = renderer_->render(scene, path);
  } catch (const std::exception& e) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      ++render_failures_;
    }
    fail(reply, std::string("render failed: ") + e.what());
    return;
  }
  bool overlay = false;
  try {
    overlay = write_overlay(scene, overlay_path(path));
  } catch (const std::exception& e) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      ++render_failures_;
    }
    fail(reply, std::string("image overlay failed: ") + e.what());
    return;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++snapshots_;
    last_camera_ = camera;
    count_written(path);
    last_file_ = path.string();
  }
  ports::rpc::ok(reply);
  reply.addString(path.string());
  add_pair(reply, "estimate", scene.estimate ? 1 : 0);
  add_pair(reply, "truth", scene.truth ? 1 : 0);
  add_pair(reply, "cloud_points", scene.cloud.size());
  add_pair(reply, "contacts", scene.contacts.size());
  add_pair(reply, "fingertips", scene.hand ? scene.hand->fingertips.size() : 0);
  add_camera(reply, camera);
  add_pair(reply, "image", overlay ? overlay_path(path).string() : std::string());
}

void ViewerModule::rpc_status(ports::Bottle& reply) {
  std::lock_guard<std::mutex> lock(mutex_);
  ports::rpc::ok(reply);
  add_pair(reply, "estimates", estimates_);
  add_pair(reply, "truths", truths_);
  add_pair(reply, "clouds", clouds_);
  add_pair(reply, "contact_messages", contact_messages_);
  add_pair(reply, "tracker_poses", tracker_poses_);
  add_pair(reply, "hand_states", hand_states_);
  add_pair(reply, "images", images_);
  add_pair(reply, "overlays", overlays_);
  add_pose(reply, "estimate", scene_.estimate);
  add_pose(reply, "truth", scene_.truth);
  add_pose(reply, "tracker", scene_.tracker);
  const SceneInfo info = current_info();
  add_error(reply, "error_truth", info.to_truth);
  add_error(reply, "error_tracker", info.to_tracker);
  if (info.steps) add_pair(reply, "steps", *info.steps);
  add_pair(reply, "cloud_points", scene_.cloud.size());
  add_pair(reply, "contacts", scene_.contacts.size());
  add_pair(reply, "fingertips", scene_.hand ? scene_.hand->fingertips.size() : 0);
  add_pair(reply, "ignored",
           estimate_log_.total() + truth_log_.total() + tracker_log_.total() + cloud_log_.total() +
               contacts_log_.total() + hand_log_.total() + image_log_.total());
  add_pair(reply, "snapshots", snapshots_);
  add_pair(reply, "output_mb", static_cast<double>(bytes_written_) / 1e6);
  add_pair(reply, "frames", frames_);
  add_pair(reply, "render_failures", render_failures_);
  add_pair(reply, "recording", settings_.period > 0 && !recording_stopped_ ? 1 : 0);
  add_pair(reply, "output_dir", settings_.output_dir.string());
  add_pair(reply, "last_file", last_file_);
  add_camera(reply, last_camera_);
  add_pair(reply, "mesh", settings_.mesh);
}

}  // namespace vtloc::viewer
