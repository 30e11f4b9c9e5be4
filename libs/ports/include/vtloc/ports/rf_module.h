#pragma once
// RFModule: the life cycle of a vtloc daemon, as YARP's (reference §6, os/RFModule.cpp).
//
//   runModule(rf): configure(rf); false (or an exception) returns 1 without calling close().
//   Then, until stopping: updateModule() (false ends the loop), then sleep until the next
//   deadline start + k * getPeriod() on the steady clock (an overrun restarts the schedule from
//   now instead of bursting to catch up); with a network clock (time.h, YARP_CLOCK) the same
//   schedule runs in that clock's seconds. stopModule() wakes the sleep at once. Finally close(),
//   and runModule returns 0 (1 if updateModule threw).
//
// Signals: while runModule runs, the first such module of the process owns SIGINT and SIGTERM.
// The handler only writes a byte to a pipe (async-signal-safe); a watcher thread reads it and
// calls stopModule(), which sets the flag and calls interruptModule() (so a blocked
// updateModule can be released), and close() then runs in the thread that called runModule
// (still owning the signals, so that a second signal during a slow close() forces the exit).
// A second signal restores the default action and re-raises it: the process dies at once.
//
// RPC: attach(server) makes an RpcServer (rpc.h; call it before server.open()) answer with
// handleRpc(), YARP's attach(): respond(), then basicRespond() when respond() returns false.
// YARP writes only non-empty replies; our RpcServer always replies, so an empty reply goes out
// as an empty Bottle. respond() runs in the RPC connection's thread, concurrently with
// updateModule(): protect shared state.

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>

#include "vtloc/ports/bottle.h"
#include "vtloc/ports/port_core.h"
#include "vtloc/ports/resource_finder.h"

namespace vtloc::ports {

class RFModule {
 public:
  RFModule() = default;
  virtual ~RFModule() = default;
  RFModule(const RFModule&) = delete;
  RFModule& operator=(const RFModule&) = delete;

  virtual bool configure(ResourceFinder& rf);  // default: true
  virtual double getPeriod() { return 1.0; }   // seconds between updateModule() starts
  virtual bool updateModule() = 0;
  // Default: basicRespond(). Return false to let basicRespond() add its answer.
  virtual bool respond(const Bottle& command, Bottle& reply);
  virtual bool interruptModule() { return true; }  // unblock whatever updateModule waits on
  virtual bool close() { return true; }

  int runModule(ResourceFinder& rf);  // configure, then the loop
  int runModule();                    // the loop only (configure already done)

  // Asks the loop to end (any thread); calls interruptModule() once. With wait, returns when
  // runModule has finished (do not wait from inside updateModule or respond).
  bool stopModule(bool wait = false);
  bool isStopping() const { return stopping_.load(); }

  // `quit`/`exit` (first four letters, as a vocab) or `bye`: reply [bye] and stop.
  // Anything else: reply "command not recognized" and return false.
  bool basicRespond(const Bottle& command, Bottle& reply);
  // One RPC request as attach() handles it; returns whether YARP would send the reply
  // (non-empty). An exception from respond() becomes the reply `[fail] "what"`.
  bool handleRpc(const Bottle& command, Bottle& reply);
  // Any server with setHandler(std::function<void(const Bottle&, Bottle&)>) and setTextReplies,
  // i.e. RpcServer.
  template <class Server>
  void attach(Server& server) {
    server.setHandler([this](const Bottle& command, Bottle& reply) { handleRpc(command, reply); });
    server.setTextReplies(TextReplies::rfmodule);
  }

  // YARP's naming helper: getName() is "/name", getName("rpc") is "/name/rpc".
  void setName(std::string name);
  std::string getName(const std::string& sub = "") const;

  // The next wake-up after `deadline` for a loop of period `period`, as runModule computes it:
  // deadline + period, or `now` if that is already past (no catch-up burst, no drift).
  static std::chrono::steady_clock::time_point nextDeadline(
      std::chrono::steady_clock::time_point deadline, double period,
      std::chrono::steady_clock::time_point now);

 private:
  int loop();
  std::string label() const { return name_.empty() ? std::string("RFModule") : name_; }

  std::atomic<bool> stopping_{false};
  std::atomic<bool> interrupted_{false};
  std::mutex mutex_;
  std::condition_variable wake_;
  bool running_ = false;  // guarded by mutex_
  std::string name_;
};

// Whether a module follows $YARP_CLOCK (as every YARP program does once yarp::os::Network is
// initialised) or keeps the system clock (the simulator, which publishes the clock).
enum class ClockUse { follow_yarp_clock, system_clock };

// The usual main() of a module: rf.configure(argc, argv), the clock from YARP_CLOCK (waiting
// for its first time), then module.runModule(rf). `--help` prints `help` to stdout and returns
// 0 without running the module (when help is non-empty). A bad command line or config file
// prints one line "<program>: <reason>" to stderr and returns 1.
int run_module_main(RFModule& module, ResourceFinder& rf, int argc, const char* const argv[],
                    const std::string& help = "", ClockUse clock = ClockUse::follow_yarp_clock);

}  // namespace vtloc::ports
