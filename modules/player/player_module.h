#pragma once
// vtloc-player: replays every dataset folder under --dir (vtloc-recorder's or YARP's
// yarpdatadumper's) with the recorded timing, each on the port its info.log names (under
// --prefix when given), as yarpdataplayer does.
//
//   <prefix><source>   one output per dataset: the recorded Bottles, each with the envelope
//                      Stamp(recorded seq, recorded time) when it was recorded with one
//   /<name>/rpc        help, play, pause, stop, seek T, speed F, loop on|off, status, quit
//
// yarpdataplayer differs in one point: its envelope counts the frames sent (Stamp(frame, t));
// vtloc's keeps the recorded count, so a reader sees the sequence numbers the source sent.
// A bad line of data.log is skipped (counted in status, logged at most a few lines a second);
// an unreadable or half-written folder stops the start with the file and line.
#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "player_settings.h"
#include "vtloc/dataset/dataset_reader.h"
#include "vtloc/dataset/playback.h"
#include "vtloc/ports/buffered_port.h"
#include "vtloc/ports/image.h"
#include "vtloc/ports/log.h"
#include "vtloc/ports/rf_module.h"
#include "vtloc/ports/rpc.h"
#include "vtloc/ports/rpc_commands.h"

namespace vtloc::player {

/// The daemon's log component: "vtloc-player: <message>" on stderr (warnings rate-limited).
const ports::LogComponent& player_log();

class PlayerModule : public ports::RFModule {
 public:
  PlayerModule();
  ~PlayerModule() override;

  bool configure(ports::ResourceFinder& rf) override;
  double getPeriod() override { return 1.0; }
  bool updateModule() override { return true; }
  bool respond(const ports::Bottle& command, ports::Bottle& reply) override;
  bool interruptModule() override;
  bool close() override;

 private:
  ports::rpc::CommandTable make_commands();  // player_rpc.cpp
  void rpc_seek(const ports::Bottle& command, ports::Bottle& reply);
  void rpc_speed(const ports::Bottle& command, ports::Bottle& reply);
  void rpc_loop(const ports::Bottle& command, ports::Bottle& reply);
  void rpc_status(ports::Bottle& reply);
  /// Runs `change` on the schedule at the current time and wakes the replay thread.
  void control(const std::function<void(dataset::Playback&, double now)>& change);

  void load(const std::filesystem::path& dir);  // throws DatasetError / runtime_error
  void run();                                   // the replay thread
  void send(const dataset::TimelineEntry& e);

  PlayerSettings settings_;
  std::vector<dataset::Dataset> datasets_;
  /// Per dataset: a Bottle port, or an image port for Image and Depth folders.
  struct Output {
    std::unique_ptr<ports::BufferedPort<ports::Bottle>> bottle;
    std::unique_ptr<ports::BufferedPort<ports::Image>> image;
    std::string name() const { return bottle ? bottle->name() : image->name(); }
    void finish() {  // what is queued goes out, then the port closes
      if (bottle) bottle->waitForWrite(), bottle->close();
      if (image) image->waitForWrite(), image->close();
    }
  };
  std::vector<Output> outputs_;
  std::atomic<std::uint64_t> bad_images_{0};  // image files that could not be read (skipped)
  std::size_t skipped_lines_ = 0, truncated_ = 0;
  ports::RpcServer rpc_;
  ports::rpc::CommandTable commands_ = make_commands();

  std::mutex mutex_;  // guards playback_, sent_, quit_
  std::condition_variable wake_;
  std::unique_ptr<dataset::Playback> playback_;
  std::uint64_t sent_ = 0;
  bool quit_ = false;
  std::thread thread_;
};

/// Seconds on the steady clock (the schedule's clock).
double steady_now();

}  // namespace vtloc::player
