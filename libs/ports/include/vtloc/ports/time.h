#pragma once
// yarp::os::Time: the process's clock. By default the system clock (seconds since the epoch).
// With a network clock (useNetworkClock, or YARP_CLOCK=/port in the environment read by
// useClockFromEnvironment, as yarp::os::Network's initialisation does), now() is the time that
// port last published -- a Bottle (int32 sec) (int32 nsec), read as YARP's NetworkClock reads
// it -- and delay() and RFModule periods wait for that time to pass: a simulator's clock
// drives every module that follows it. vtloc-simulator publishes its simulated time on
// /vtloc-simulator/clock:o, the same time as its messages' envelopes.
#include <functional>
#include <string>

namespace vtloc::ports {

class Time {
 public:
  static double now();
  // Waits `seconds` on the current clock (returns at once for <= 1e-12 s, as YARP).
  static void delay(double seconds);
  // Waits until now() >= t, or until `stop` returns true (checked at every tick of the network
  // clock, at every wakeWaiters() and at least every 100 ms). False when stopped.
  static bool delayUntil(double t, const std::function<bool()>& stop);
  // Wakes every delayUntil so that it checks its stop condition.
  static void wakeWaiters();

  // Follows the clock port `clock`: opens `local` (default /<host>/<program>/<pid>/clock:i),
  // connects clock -> local persistently (the name server restores it when the clock port
  // comes back) and returns. Throws with the reason when the local port cannot be opened.
  static void useNetworkClock(const std::string& clock, const std::string& local = "");
  static void useSystemClock();
  // YARP_CLOCK set: useNetworkClock($YARP_CLOCK), then waits until the first time arrives
  // (saying so every 5 s, as YARP does). Returns whether a network clock is now used.
  static bool useClockFromEnvironment();
  static bool isNetworkClock();
  static bool isSystemClock() { return !isNetworkClock(); }
  // The network clock has received a time (always true for the system clock).
  static bool isValid();
};

}  // namespace vtloc::ports
