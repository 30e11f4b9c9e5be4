#pragma once
// Keeps this process's port names registered. A name server that restarts (kill -9, a reboot of
// its machine) without a port database has forgotten every name, and without this a module's
// ports could be reached by name again only after the module itself was restarted. One thread
// per process, running while at least one port is kept, calls each port's check every period.
#include <chrono>
#include <functional>
#include <memory>

namespace vtloc::ports {

/// One kept port: its check runs on the keeper's thread, never after `release` returned.
class KeptRegistration;

class RegistrationKeeper {
 public:
  using Handle = std::shared_ptr<KeptRegistration>;

  static RegistrationKeeper& instance();

  /// Starts checking `check` every period (and the thread, if it was not running).
  Handle keep(std::function<void()> check);
  /// Stops checking; waits for that entry's check in progress. Idempotent.
  void release(Handle& handle);

  /// How often each name is checked (default 2 s).
  void set_period(std::chrono::milliseconds period);
  std::chrono::milliseconds period() const;

 private:
  RegistrationKeeper();
  struct State;
  std::shared_ptr<State> state_;
};

}  // namespace vtloc::ports
