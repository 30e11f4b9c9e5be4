#include "vtloc/ports/rf_module.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>

#include "rf_module_signals.h"
#include "vtloc/ports/rpc_reply.h"
#include "vtloc/ports/time.h"

namespace vtloc::ports {
bool RFModule::configure(ResourceFinder& /*rf*/) { return true; }

bool RFModule::respond(const Bottle& command, Bottle& reply) {
  return basicRespond(command, reply);
}

int RFModule::runModule(ResourceFinder& rf) {
  bool configured = false;
  try {
    configured = configure(rf);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: configuration failed: %s\n", label().c_str(), e.what());
    return 1;
  }
  if (!configured) {
    std::fprintf(stderr, "%s: configure() failed\n", label().c_str());
    return 1;
  }
  return runModule();
}

int RFModule::runModule() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    running_ = true;
  }
  int rc = 0;
  {
    // close() runs with the handlers still installed: a signal during it changes nothing,
    // a second one forces the exit.
    SignalStopper signals(this);
    rc = loop();
    try {
      close();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s: close() threw: %s\n", label().c_str(), e.what());
      rc = 1;
    }
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    running_ = false;
  }
  wake_.notify_all();
  return rc;
}

int RFModule::loop() {
  // With a network clock the same schedule runs in its seconds (YARP's runModule measures its
  // period with Time::now() and sleeps with Time::delay): as fast as the clock advances.
  const bool network_clock = Time::isNetworkClock();
  auto deadline = std::chrono::steady_clock::now();
  double clock_deadline = network_clock ? Time::now() : 0.0;
  while (!isStopping()) {
    try {
      if (!updateModule()) break;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s: updateModule() threw: %s\n", label().c_str(), e.what());
      return 1;
    }
    if (network_clock) {
      const double now = Time::now();
      clock_deadline = std::max(clock_deadline + getPeriod(), now);
      Time::delayUntil(clock_deadline, [this] { return isStopping(); });
      continue;
    }
    deadline = nextDeadline(deadline, getPeriod(), std::chrono::steady_clock::now());
    std::unique_lock<std::mutex> lock(mutex_);
    wake_.wait_until(lock, deadline, [this] { return isStopping(); });
  }
  return 0;
}

std::chrono::steady_clock::time_point RFModule::nextDeadline(
    std::chrono::steady_clock::time_point deadline, double period,
    std::chrono::steady_clock::time_point now) {
  if (!(period > 0.0) || !std::isfinite(period)) period = 0.0;
  const auto next = deadline + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                   std::chrono::duration<double>(period));
  return next < now ? now : next;
}

bool RFModule::stopModule(bool wait) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_.store(true);
  }
  wake_.notify_all();
  Time::wakeWaiters();
  if (!interrupted_.exchange(true)) interruptModule();
  if (wait) {
    std::unique_lock<std::mutex> lock(mutex_);
    wake_.wait(lock, [this] { return !running_; });
  }
  return true;
}

bool RFModule::basicRespond(const Bottle& command, Bottle& reply) {
  if (rpc::is_stop_word(rpc::command_word(command))) {
    reply.addVocab32("bye");
    stopModule(false);
    return true;
  }
  reply.addString("command not recognized");
  return false;
}

bool RFModule::handleRpc(const Bottle& command, Bottle& reply) {
  try {
    if (!respond(command, reply)) basicRespond(command, reply);
  } catch (const std::exception& e) {
    reply.clear();
    reply.addVocab32("fail");
    reply.addString(e.what());
  }
  return !reply.empty();
}

void RFModule::setName(std::string name) {
  if (!name.empty() && name.front() != '/') name.insert(name.begin(), '/');
  name_ = std::move(name);
}

std::string RFModule::getName(const std::string& sub) const {
  if (sub.empty()) return name_;
  return name_ + (sub.front() == '/' ? "" : "/") + sub;
}

int run_module_main(RFModule& module, ResourceFinder& rf, int argc, const char* const argv[],
                    const std::string& help, ClockUse clock) {
  const std::string program = argc > 0 ? std::filesystem::path(argv[0]).filename().string() : "";
  try {
    rf.configure(argc, argv);  // throws ConfigError
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", program.c_str(), e.what());
    return 1;
  }
  if (!help.empty() && rf.check("help")) {
    std::fputs(help.c_str(), stdout);
    if (help.back() != '\n') std::fputc('\n', stdout);
    return 0;
  }
  if (clock == ClockUse::follow_yarp_clock) {
    try {
      Time::useClockFromEnvironment();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s: YARP_CLOCK: %s\n", program.c_str(), e.what());
      return 1;
    }
  }
  return module.runModule(rf);
}

}  // namespace vtloc::ports
