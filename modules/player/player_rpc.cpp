// The RPC commands of vtloc-player. Replies start with the vocab [ok] or [fail]; a [fail] is
// followed by one string saying why.
#include <algorithm>

#include "player_module.h"
#include "vtloc/ports/rpc_reply.h"

namespace vtloc::player {

namespace {
using ports::rpc::add_pair;
using ports::rpc::fail;

std::string state_name(dataset::Playback::State s) {
  switch (s) {
    case dataset::Playback::State::playing:
      return "playing";
    case dataset::Playback::State::paused:
      return "paused";
    case dataset::Playback::State::stopped:
      break;
  }
  return "stopped";
}
}  // namespace

// One row per command: the help list and the dispatch come from the same table.
ports::rpc::CommandTable PlayerModule::make_commands() {
  using dataset::Playback;
  using ports::Bottle;
  return ports::rpc::CommandTable({
      {"play", "play: start (from the position stop or seek left) or resume after pause",
       [this](const Bottle&, Bottle& r) {
         control([](Playback& p, double now) { p.play(now); });
         ports::rpc::ok(r);
       }},
      {"pause", "pause: hold the position (play resumes)",
       [this](const Bottle&, Bottle& r) {
         control([](Playback& p, double now) { p.pause(now); });
         ports::rpc::ok(r);
       }},
      {"stop", "stop: stop and rewind to the start",
       [this](const Bottle&, Bottle& r) {
         control([](Playback& p, double) { p.stop(); });
         ports::rpc::ok(r);
       }},
      {"seek",
       "seek T: go to T s after the first message (the next message sent is the first at or "
       "after it); keeps playing or paused",
       [this](const Bottle& c, Bottle& r) { rpc_seek(c, r); }},
      {"speed", "speed F: play F times as fast as recorded (0.01 to 100)",
       [this](const Bottle& c, Bottle& r) { rpc_speed(c, r); }},
      {"loop", "loop on|off: start again after the last message, or stop there",
       [this](const Bottle& c, Bottle& r) { rpc_loop(c, r); }},
      {"status",
       "status: state, position and duration (s), speed, loop, messages sent, lines skipped, "
       "and per dataset its folder and port",
       [this](const Bottle&, Bottle& r) { rpc_status(r); }},
  });
}

void PlayerModule::rpc_seek(const ports::Bottle& command, ports::Bottle& reply) {
  const double t = command.get(1).asFloat64(-1.0);
  if (command.size() != 2 || !command.get(1).isNumber() || !(t >= 0)) {
    fail(reply, "usage: seek T (s after the first message, >= 0)");
    return;
  }
  double duration = 0;
  control([&](dataset::Playback& p, double now) {
    duration = p.duration();
    p.seek(t, now);
  });
  ports::rpc::ok(reply);
  add_pair(reply, "position", std::min(t, duration));
}

void PlayerModule::rpc_speed(const ports::Bottle& command, ports::Bottle& reply) {
  const double f = command.get(1).asFloat64(0.0);
  if (command.size() != 2 || !command.get(1).isNumber() || !(f >= 0.01 && f <= 100.0)) {
    fail(reply, "usage: speed F (0.01 to 100)");
    return;
  }
  control([&](dataset::Playback& p, double now) { p.set_speed(f, now); });
  ports::rpc::ok(reply);
}

void PlayerModule::rpc_loop(const ports::Bottle& command, ports::Bottle& reply) {
  const std::string v = command.get(1).asString();
  if (command.size() != 2 || (v != "on" && v != "off")) {
    fail(reply, "usage: loop on|off");
    return;
  }
  control([&](dataset::Playback& p, double) { p.set_loop(v == "on"); });
  ports::rpc::ok(reply);
}

void PlayerModule::rpc_status(ports::Bottle& reply) {
  std::lock_guard<std::mutex> lock(mutex_);
  const dataset::Playback& p = *playback_;
  ports::rpc::ok(reply);
  add_pair(reply, "state", state_name(p.state()));
  add_pair(reply, "position", std::max(0.0, p.position(steady_now())));
  add_pair(reply, "duration", p.duration());
  add_pair(reply, "speed", p.speed());
  add_pair(reply, "loop", p.loop() ? 1 : 0);
  add_pair(reply, "sent", sent_);
  add_pair(reply, "messages", static_cast<std::uint64_t>(p.size()));
  add_pair(reply, "next", static_cast<std::uint64_t>(p.cursor()));
  add_pair(reply, "loops", p.loops());
  add_pair(reply, "finished", p.finished());
  add_pair(reply, "skipped_lines", static_cast<std::uint64_t>(skipped_lines_));
  add_pair(reply, "truncated", static_cast<std::uint64_t>(truncated_));
  add_pair(reply, "bad_images", bad_images_.load());
  add_pair(reply, "dir", settings_.dir.string());
  ports::Bottle& list = ports::rpc::add_key(reply, "datasets");
  for (std::size_t i = 0; i < datasets_.size(); ++i) {
    ports::Bottle& d = list.addList();
    d.addString(outputs_[i].name());
    add_pair(d, "folder", datasets_[i].folder.string());
    add_pair(d, "messages", static_cast<std::uint64_t>(datasets_[i].records.size()));
    add_pair(d, "skipped_lines", static_cast<std::uint64_t>(datasets_[i].skipped.size()));
  }
}

}  // namespace vtloc::player
