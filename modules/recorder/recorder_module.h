#pragma once
// vtloc-recorder: records any set of ports into YARP's dataset format, one folder per port
// (info.log, data.log) as yarpdatadumper writes them, so that vtloc-player and YARP's own
// yarpdataplayer replay them.
//
//   /<name>/rpc            help, add, remove, start, stop, status, quit (recorder_rpc.cpp)
//   /<name><source>:i      one input per recorded source, connected from it via the name server
//
// A session is the folder output_dir/<session> (a new _NNNNN suffix when it exists, unless
// overwrite), holding a folder per port named as the dumper names it (/sim/cloud:o ->
// sim/cloud_o). Sources that do not exist yet are connected once they appear; a lost connection
// is noted in info.log and made again. Nothing is written outside output_dir.
#include <chrono>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "recorded_port.h"
#include "recorder_settings.h"
#include "vtloc/ports/log.h"
#include "vtloc/ports/rf_module.h"
#include "vtloc/ports/rpc.h"
#include "vtloc/ports/rpc_commands.h"
#include "write_queue.h"

namespace vtloc::recorder {

/// The daemon's log component: "vtloc-recorder: <message>" on stderr (warnings rate-limited).
const ports::LogComponent& recorder_log();

class RecorderModule : public ports::RFModule {
 public:
  RecorderModule();
  ~RecorderModule() override;

  bool configure(ports::ResourceFinder& rf) override;
  double getPeriod() override;
  bool updateModule() override;
  bool respond(const ports::Bottle& command, ports::Bottle& reply) override;
  bool interruptModule() override;
  bool close() override;

 private:
  ports::rpc::CommandTable make_commands();  // recorder_rpc.cpp
  void rpc_add(const ports::Bottle& command, ports::Bottle& reply);
  void rpc_remove(const ports::Bottle& command, ports::Bottle& reply);
  void rpc_start(const ports::Bottle& command, ports::Bottle& reply);
  void rpc_stop(ports::Bottle& reply);
  void rpc_status(ports::Bottle& reply);

  /// Starts a session in output_dir/<session>; throws std::runtime_error saying why not.
  void start_session(const std::string& session);  // under mutex_
  /// Opens the recording of one source in the session (under mutex_); throws.
  void start_port(const SourceSpec& spec);
  /// Stops a port: disconnects, writes what is queued, flushes (without mutex_ held).
  void finish_port(const std::shared_ptr<RecordedPort>& port);
  /// Stops the session; returns the records written.
  std::uint64_t stop_session();

  RecorderSettings settings_;
  ports::RpcServer rpc_;
  ports::rpc::CommandTable commands_ = make_commands();
  std::unique_ptr<WriteQueue> queue_;

  std::mutex control_mutex_;  // one start, stop, add or remove at a time (held across port I/O)
  std::mutex mutex_;  // guards what follows (held to open a port, never to connect or close one)
  std::vector<SourceSpec> sources_;
  bool recording_ = false;
  std::filesystem::path session_folder_;
  std::map<std::string, std::shared_ptr<RecordedPort>> ports_;  // by source, while recording
  std::chrono::steady_clock::time_point next_connect_{}, next_flush_{};
  std::uint64_t sessions_ = 0;
};

}  // namespace vtloc::recorder
