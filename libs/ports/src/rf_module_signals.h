#pragma once
// SIGINT/SIGTERM ownership for RFModule::runModule (see rf_module.h for the behaviour).

#include <thread>

namespace vtloc::ports {

class RFModule;

// While alive, routes SIGINT/SIGTERM to module->stopModule() through a self-pipe and a
// watcher thread; a no-op when another module already owns the signals.
class SignalStopper {
 public:
  explicit SignalStopper(RFModule* module);
  ~SignalStopper();
  SignalStopper(const SignalStopper&) = delete;
  SignalStopper& operator=(const SignalStopper&) = delete;

 private:
  bool owner_ = false;
  std::thread watcher_;
};

}  // namespace vtloc::ports
