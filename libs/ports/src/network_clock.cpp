#include "network_clock.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>

#include "vtloc/ports/log.h"
#include "vtloc/ports/name_client.h"

namespace vtloc::ports {
namespace {

// YARP's default local name: /<host>/<program>/<pid>/clock:i.
std::string default_local_name() {
  char host[256] = {};
  if (::gethostname(host, sizeof host - 1) != 0 || host[0] == '\0') std::snprintf(host, 8, "host");
  std::string program;
  std::ifstream comm("/proc/self/comm");
  std::getline(comm, program);
  if (program.empty()) program = "process";
  // Appended piece by piece: GCC 12 warns (-Wrestrict, falsely) on the chained operator+.
  std::string name = "/";
  name.append(host).append("/").append(program).append("/");
  name.append(std::to_string(::getpid())).append("/clock:i");
  return name;
}

}  // namespace

NetworkClock::NetworkClock(const std::string& clock, const std::string& local) : source_(clock) {
  port_.setReader([this](const Message& msg, Bottle*) { on_tick(msg); });
  PortOptions opts;
  opts.allow_outputs = false;
  opts.max_message_bytes = 4096;  // a clock message is two integers
  port_.open(local.empty() ? default_local_name() : local, opts);
  // Persistent, as YARP's NetworkClock connects: the name server makes the connection whenever
  // both ends are announced, so a clock that starts later (or restarts) is followed.
  NameClient names;
  try {
    names.subscribe(clock, port_.name());
  } catch (const std::exception& e) {
    log_warn("network clock " + clock +
             ": the name server did not take the subscription: " + e.what());
  }
  if (!names.query(clock))
    log_warn("network clock: cannot find the time port \"" + clock +
             "\" yet; following it once it is registered");
}

NetworkClock::~NetworkClock() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closing_ = true;
  }
  ticked_.notify_all();
  port_.close();
}

void NetworkClock::on_tick(const Message& msg) {
  Bottle b;
  try {
    b = Bottle::fromBinary(msg.object, Dialect::yarp3, {});
  } catch (const std::exception& e) {
    log_warn("network clock: message from " + msg.sender + " ignored: " + e.what());
    return;
  }
  if (b.size() < 2 || !b.get(0).isInteger() || !b.get(1).isInteger()) {
    log_warn("network clock: message from " + msg.sender +
             " ignored: not (sec nsec): " + b.toString().substr(0, 80));
    return;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    time_ = static_cast<double>(b.get(0).asInt32()) + b.get(1).asInt32() * 1e-9;
    valid_ = true;
  }
  ticked_.notify_all();
}

double NetworkClock::now() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return time_;
}

bool NetworkClock::valid() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return valid_;
}

bool NetworkClock::wait_until(double t, const std::function<bool()>& stop) {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    if (time_ >= t) return true;
    if (closing_ || (stop && stop())) return false;
    // A clock running backwards (a simulation reset) moves the deadline with it: as YARP, the
    // wait ends when the time the caller asked for has elapsed on the new time line.
    const double before = time_;
    ticked_.wait_for(lock, std::chrono::milliseconds(100));
    if (time_ < before) t = time_ + (t - before);
  }
}

void NetworkClock::wake_all() { ticked_.notify_all(); }

}  // namespace vtloc::ports
