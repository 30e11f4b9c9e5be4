// The RPC commands of vtloc-recorder. Replies start with the vocab [ok] or [fail]; a [fail] is
// followed by one string saying why.
#include <algorithm>

#include "recorder_module.h"
#include "vtloc/ports/rpc_reply.h"

namespace vtloc::recorder {

namespace {
using ports::rpc::add_pair;
using ports::rpc::fail;
}  // namespace

// One row per command: the help list and the dispatch come from the same table.
ports::rpc::CommandTable RecorderModule::make_commands() {
  using ports::Bottle;
  return ports::rpc::CommandTable({
      {"add",
       "add PORT [bottle|point_cloud|image|depth]: record PORT too (at once when recording); "
       "point_cloud records a yarp::sig::PointCloud<DataXYZ> as a Bottle of (x y z) points, "
       "image and depth each image as a file (.ppm, .pgm; .float)",
       [this](const Bottle& c, Bottle& r) { rpc_add(c, r); }},
      {"remove", "remove PORT: stop recording PORT (its folder is kept)",
       [this](const Bottle& c, Bottle& r) { rpc_remove(c, r); }},
      {"start",
       "start [SESSION]: record every port into output_dir/SESSION (default: the session "
       "setting; a _NNNNN suffix when it exists, unless overwrite); replies with the folder",
       [this](const Bottle& c, Bottle& r) { rpc_start(c, r); }},
      {"stop", "stop: disconnect, write what is queued and close the files",
       [this](const Bottle&, Bottle& r) { rpc_stop(r); }},
      {"status",
       "status: recording, the session folder, and per port its connection, records and "
       "messages not recorded",
       [this](const Bottle&, Bottle& r) { rpc_status(r); }},
  });
}

void RecorderModule::rpc_add(const ports::Bottle& command, ports::Bottle& reply) {
  const std::string port = command.get(1).asString();
  const std::string kind_name = command.size() >= 3 ? command.get(2).asString() : "bottle";
  const std::optional<PayloadKind> kind = payload_kind_from(kind_name);
  if (command.size() < 2 || command.size() > 3 || port.empty() || port.front() != '/' ||
      port.find_first_of(" \t") != std::string::npos || !kind) {
    fail(reply, "usage: add /PORT [bottle|point_cloud|image|depth]");
    return;
  }
  std::lock_guard<std::mutex> control(control_mutex_);
  std::lock_guard<std::mutex> lock(mutex_);
  if (std::any_of(sources_.begin(), sources_.end(),
                  [&](const SourceSpec& s) { return s.port == port; })) {
    fail(reply, port + " is recorded already");
    return;
  }
  const SourceSpec spec{port, *kind};
  try {
    if (recording_) start_port(spec);
  } catch (const std::exception& e) {
    fail(reply, e.what());
    return;
  }
  sources_.push_back(spec);
  next_connect_ = {};
  ports::rpc::ok(reply);
  if (recording_) reply.addString(ports_.at(port)->folder().string());
}

void RecorderModule::rpc_remove(const ports::Bottle& command, ports::Bottle& reply) {
  const std::string port = command.get(1).asString();
  if (command.size() != 2 || port.empty()) {
    fail(reply, "usage: remove /PORT");
    return;
  }
  std::lock_guard<std::mutex> control(control_mutex_);
  std::shared_ptr<RecordedPort> recorded;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = std::find_if(sources_.begin(), sources_.end(),
                                 [&](const SourceSpec& s) { return s.port == port; });
    if (it == sources_.end()) {
      fail(reply, port + " is not recorded");
      return;
    }
    sources_.erase(it);
    if (const auto p = ports_.find(port); p != ports_.end()) recorded = p->second;
  }
  if (recorded) {
    finish_port(recorded);
    std::lock_guard<std::mutex> lock(mutex_);
    ports_.erase(port);
  }
  ports::rpc::ok(reply);
  if (recorded) add_pair(reply, "records", recorded->records());
}

void RecorderModule::rpc_start(const ports::Bottle& command, ports::Bottle& reply) {
  if (command.size() > 2 || (command.size() == 2 && !command.get(1).isString())) {
    fail(reply, "usage: start [SESSION]");
    return;
  }
  std::lock_guard<std::mutex> control(control_mutex_);
  std::lock_guard<std::mutex> lock(mutex_);
  if (recording_) {
    fail(reply, "recording already into " + session_folder_.string() + " (stop first)");
    return;
  }
  try {
    start_session(command.size() == 2 ? command.get(1).asString() : settings_.session);
  } catch (const std::exception& e) {
    // A port that failed to open leaves the others open: undo them.
    recording_ = false;
    ports_.clear();
    fail(reply, std::string("refused: ") + e.what());
    return;
  }
  ports::rpc::ok(reply);
  reply.addString(session_folder_.string());
}

void RecorderModule::rpc_stop(ports::Bottle& reply) {
  std::lock_guard<std::mutex> control(control_mutex_);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!recording_) {
      fail(reply, "not recording");
      return;
    }
  }
  const std::uint64_t records = stop_session();
  ports::rpc::ok(reply);
  reply.addString(session_folder_.string());
  add_pair(reply, "records", records);
}

void RecorderModule::rpc_status(ports::Bottle& reply) {
  std::lock_guard<std::mutex> lock(mutex_);
  ports::rpc::ok(reply);
  add_pair(reply, "recording", recording_ ? 1 : 0);
  add_pair(reply, "session", recording_ ? session_folder_.string() : std::string());
  add_pair(reply, "output_dir", settings_.output_dir.string());
  std::uint64_t records = 0, undecodable = 0;
  int connected = 0;
  ports::Bottle& list = ports::rpc::add_key(reply, "ports");
  for (const SourceSpec& s : sources_) {
    ports::Bottle& p = list.addList();
    p.addString(s.port);
    add_pair(p, "kind", payload_kind_name(s.kind));
    const auto it = ports_.find(s.port);
    if (it == ports_.end()) continue;
    const RecordedPort& r = *it->second;
    add_pair(p, "connected", r.connected() ? 1 : 0);
    add_pair(p, "records", r.records());
    add_pair(p, "not_recorded", r.undecodable());
    add_pair(p, "folder", r.folder().string());
    if (!r.connected()) add_pair(p, "last_error", r.last_error());
    records += r.records();
    undecodable += r.undecodable();
    connected += r.connected() ? 1 : 0;
  }
  add_pair(reply, "connected", connected);
  add_pair(reply, "records", records);
  add_pair(reply, "not_recorded", undecodable);
  add_pair(reply, "dropped", queue_ ? queue_->dropped() : 0);
  add_pair(reply, "queued", static_cast<std::uint64_t>(queue_ ? queue_->pending() : 0));
}

}  // namespace vtloc::recorder
