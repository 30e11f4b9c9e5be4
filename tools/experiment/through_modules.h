#pragma once
// vtloc-experiment --through-modules: each trial run by the daemons a user launches. A private
// name server (vtloc-server on a free loopback port, its configuration in DIR/yarp) serves the
// whole run; per trial, vtloc-simulator (the same world and sensors from the same seed as the
// in-process trial), vtloc-localizer (configured from the same library setups) and
// vtloc-controller start, are connected as app/vtloc-thesis.xml connects them, and the
// controller's `run` drives the trial while the estimate and the ground truth are read from
// their ports. The daemons' configurations and logs are kept in DIR/trial_NNN/.
#include <filesystem>
#include <memory>

#include "options.h"
#include "trial.h"
#include "vtloc/ports/private_name_server.h"

namespace vtloc::experiment {

class ModuleSession {
 public:
  /// Starts the private name server; throws std::runtime_error with the reason.
  explicit ModuleSession(const Options& options);
  ModuleSession(const ModuleSession&) = delete;
  ModuleSession& operator=(const ModuleSession&) = delete;

  /// One trial through the daemons (the same seed as run_trial's trial `index`). Throws
  /// std::runtime_error when a daemon cannot be started or reached.
  TrialRecord run_trial(const ObjectModel& object, int index);

 private:
  Options options_;
  std::filesystem::path out_;
  ports::PrivateNameServer server_;
};

}  // namespace vtloc::experiment
