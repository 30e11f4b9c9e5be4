#pragma once
// What controller.ini (and the command line) may say, validated once into a plain struct.
#include <string>

#include "vtloc/control/hand_controller.h"
#include "vtloc/control/workspace.h"
#include "vtloc/ports/resource_finder.h"

namespace vtloc::controller {

struct ControllerSettings {
  std::string name = "vtloc-controller";           // port prefix
  std::string localizer = "/vtloc-localizer/rpc";  // the localizer's RPC port
  std::string object = "thesis_box";               // model for approach planning: preset or mesh
  double period = 0.01;                            // module cycle, s (the robot's state paces it)
  double state_timeout = 1.0;       // wall s without a robot state during a phase: robot gone
  double localize_timeout = 120.0;  // wall s for the localizer's answer to localize
  double poll_period = 0.25;  // wall s between liveness checks of the localizer while tracking
  control::ControllerConfig control;  // [control]
  control::Workspace workspace;       // [workspace] min, max: where phases may take the object
};

/// Throws ports::ConfigError (file, line, key, "did you mean") on unknown keys or bad values.
ControllerSettings read_settings(const ports::ResourceFinder& rf);

}  // namespace vtloc::controller
