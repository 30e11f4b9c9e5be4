#include "vtloc/ports/time.h"

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <memory>
#include <mutex>
#include <thread>
#include <utility>

#include "network_clock.h"
#include "vtloc/ports/log.h"

namespace vtloc::ports {
namespace {

std::mutex& clock_mutex() {
  static std::mutex m;
  return m;
}
// Shared: a replaced clock lives on while a thread still waits on it. Never destroyed (a
// port closed during static destruction could outlive what it uses).
std::shared_ptr<NetworkClock>& network_clock() {
  static auto* c = new std::shared_ptr<NetworkClock>();
  return *c;
}

// Whether a network clock is set: Time::now() on the system clock (every auto-stamped write)
// takes no lock.
std::atomic<bool> g_network_clock{false};

std::shared_ptr<NetworkClock> current() {
  if (!g_network_clock.load(std::memory_order_acquire)) return nullptr;
  std::lock_guard<std::mutex> lock(clock_mutex());
  return network_clock();
}

double system_now() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

}  // namespace

double Time::now() {
  const auto c = current();
  return c ? c->now() : system_now();
}

void Time::delay(double seconds) {
  if (seconds <= 1e-12) return;
  if (const auto c = current()) {
    c->wait_until(c->now() + seconds, {});
    return;
  }
  std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
}

bool Time::delayUntil(double t, const std::function<bool()>& stop) {
  if (const auto c = current()) return c->wait_until(t, stop);
  // The system clock: sleep in slices so that `stop` is seen within 100 ms.
  for (;;) {
    const double left = t - system_now();
    if (left <= 0) return true;
    if (stop && stop()) return false;
    std::this_thread::sleep_for(std::chrono::duration<double>(std::min(left, 0.1)));
  }
}

void Time::wakeWaiters() {
  if (const auto c = current()) c->wake_all();
}

void Time::useNetworkClock(const std::string& clock, const std::string& local) {
  auto c = std::make_shared<NetworkClock>(clock, local);
  std::shared_ptr<NetworkClock> old;
  {
    std::lock_guard<std::mutex> lock(clock_mutex());
    old = std::exchange(network_clock(), std::move(c));
    g_network_clock.store(true, std::memory_order_release);
  }
  if (old) old->wake_all();
}

void Time::useSystemClock() {
  std::shared_ptr<NetworkClock> old;
  {
    std::lock_guard<std::mutex> lock(clock_mutex());
    old = std::exchange(network_clock(), nullptr);
    g_network_clock.store(false, std::memory_order_release);
  }
  if (old) old->wake_all();
}

bool Time::useClockFromEnvironment() {
  const char* clock = std::getenv("YARP_CLOCK");
  if (clock == nullptr || *clock == '\0') return false;
  useNetworkClock(clock);
  const auto c = current();
  for (int i = 0; !c->valid(); ++i) {
    if (i % 50 == 0)
      ports_log().info(std::string("waiting for the clock ") + clock + " (YARP_CLOCK) to publish");
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return true;
}

bool Time::isNetworkClock() { return current() != nullptr; }

bool Time::isValid() {
  const auto c = current();
  return !c || c->valid();
}

}  // namespace vtloc::ports
