// The RPC commands of vtloc-viewer. Replies start with the vocab [ok] or [fail]; a [fail] is
// followed by one string saying why.
#include <cstdio>

#include "output_path.h"
#include "viewer_module.h"

namespace vtloc::viewer {

namespace {

void fail(ports::Bottle& reply, const std::string& why) {
  reply.clear();
  reply.addVocab32("fail");
  reply.addString(why);
}

void add_count(ports::Bottle& reply, const std::string& key, std::uint64_t value) {
  ports::Bottle& l = reply.addList();
  l.addString(key);
  l.addInt64(static_cast<std::int64_t>(value));
}

void add_text(ports::Bottle& reply, const std::string& key, const std::string& value) {
  ports::Bottle& l = reply.addList();
  l.addString(key);
  l.addString(value);
}

void add_pose(ports::Bottle& reply, const std::string& key,
              const std::optional<geometry::Pose>& pose) {
  ports::Bottle& l = reply.addList();
  l.addString(key);
  if (!pose) return;
  const auto& p = pose->position;
  const auto& q = pose->orientation;
  for (double v : {p.x(), p.y(), p.z(), q.x(), q.y(), q.z(), q.w()}) l.addFloat64(v);
}

constexpr const char* kCommands[] = {
    "help: this list",
    "snapshot [FILE.png]: render the scene to FILE.png inside the output directory (default "
    "snapshot-NNNNNN.png); replies with the absolute path",
    "clear: forget the estimate, the ground truth, the cloud and the contacts",
    "status: inputs received, what is drawn, snapshots and recorded frames",
    "quit: stop the module",
};

}  // namespace

bool ViewerModule::respond(const ports::Bottle& command, ports::Bottle& reply) {
  if (command.empty()) {
    fail(reply, "empty command (send help for the list)");
    return true;
  }
  const ports::Value& head = command.get(0);
  const std::string cmd = head.isString() || head.isVocab() ? head.asString() : "";
  if (cmd == "bye" || cmd.rfind("quit", 0) == 0 || cmd.rfind("exit", 0) == 0)
    return false;  // basicRespond: [bye] and stop
  if (cmd == "help") {
    reply.clear();
    reply.addVocab32("many");
    for (const char* c : kCommands) reply.addString(c);
  } else if (cmd == "snapshot") {
    rpcSnapshot(command, reply);
  } else if (cmd == "clear") {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      scene_ = Scene{};
    }
    reply.clear();
    reply.addVocab32("ok");
  } else if (cmd == "status") {
    rpcStatus(reply);
  } else {
    fail(reply, "unknown command '" + head.toString().substr(0, 40) + "' (send help for the list)");
  }
  return true;
}

void ViewerModule::rpcSnapshot(const ports::Bottle& command, ports::Bottle& reply) {
  if (command.size() > 2 || (command.size() == 2 && !command.get(1).isString())) {
    fail(reply, "usage: snapshot [FILE.png] (a relative name inside the output directory)");
    return;
  }
  std::string request;
  if (command.size() == 2) {
    request = command.get(1).asString();
  } else {
    std::lock_guard<std::mutex> lock(mutex_);
    char name[32];
    std::snprintf(name, sizeof name, "snapshot-%06llu.png",
                  static_cast<unsigned long long>(++snapshot_names_));
    request = name;
  }
  std::filesystem::path path;
  try {
    path = resolve_output_path(settings_.output_dir, request, true);
  } catch (const std::exception& e) {
    fail(reply, std::string("refused: ") + e.what());
    return;
  }
  const Scene scene = currentScene();
  try {
    renderer_->render(scene, path);
  } catch (const std::exception& e) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      ++render_failures_;
    }
    fail(reply, std::string("render failed: ") + e.what());
    return;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++snapshots_;
    last_file_ = path.string();
  }
  reply.clear();
  reply.addVocab32("ok");
  reply.addString(path.string());
  add_count(reply, "estimate", scene.estimate ? 1 : 0);
  add_count(reply, "truth", scene.truth ? 1 : 0);
  add_count(reply, "cloud_points", scene.cloud.size());
  add_count(reply, "contacts", scene.contacts.size());
}

void ViewerModule::rpcStatus(ports::Bottle& reply) {
  std::lock_guard<std::mutex> lock(mutex_);
  reply.clear();
  reply.addVocab32("ok");
  add_count(reply, "estimates", estimates_);
  add_count(reply, "truths", truths_);
  add_count(reply, "clouds", clouds_);
  add_count(reply, "contact_messages", contact_messages_);
  add_pose(reply, "estimate", scene_.estimate);
  add_pose(reply, "truth", scene_.truth);
  add_count(reply, "cloud_points", scene_.cloud.size());
  add_count(reply, "contacts", scene_.contacts.size());
  add_count(
      reply, "ignored",
      estimate_log_.total() + truth_log_.total() + cloud_log_.total() + contacts_log_.total());
  add_count(reply, "snapshots", snapshots_);
  add_count(reply, "frames", frames_);
  add_count(reply, "render_failures", render_failures_);
  add_count(reply, "recording", settings_.period > 0 && !recording_stopped_ ? 1 : 0);
  add_text(reply, "output_dir", settings_.output_dir.string());
  add_text(reply, "last_file", last_file_);
  add_text(reply, "mesh", settings_.mesh);
}

}  // namespace vtloc::viewer
