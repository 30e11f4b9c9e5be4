// vtloc-controller: the thesis's control module (home, localize, approach, push, pull, rotate,
// run) behind YARP-compatible ports. See controller_module.h for the ports and
// conf/controller.ini for every setting.
#include "controller_module.h"

namespace {

constexpr const char* kHelp =
    R"(vtloc-controller: the hand's phases, driving the robot and the localizer.

usage: vtloc-controller [--from controller.ini] [--key value] [--group::key value]

Configuration (ResourceFinder): --from FILE (default controller.ini, found in conf/); any key
can be overridden on the command line, group keys as --control::push_duration 2. Unknown keys
are errors.
  name NAME             port prefix (default vtloc-controller)
  localizer PORT        the localizer's RPC port (default /vtloc-localizer/rpc)
  object PRESET|FILE    object model for approach planning (default thesis_box)
  period S              module cycle (default 0.01)
  state_timeout S       no robot state for this long during a phase: robot gone (default 1)
  localize_timeout S    wait for the localizer's localize (default 120)
  poll_period S         liveness check of the localizer while tracking (default 0.25)
  [control]  closing_speed, push_distance, push_duration, pull_distance, pull_duration,
             rotate_rate_deg, rotate_duration, approach_timeout, drag_along_normal
  [workspace] min (x y z), max (x y z): the region of the root frame where phases may take
             the object's centre (default: the thesis table less 10 cm); approach, push,
             pull and rotate are refused when the estimate, or the push's end, is outside

Ports (prefix /<name>):
  state:i     robot state: (wrist x y z qx qy qz qw) (velocity vx vy vz wx wy wz)
              (fingers q0..q7) (touch t0..t3), Stamp = the robot's time
  command:o   robot command: (wrist x y z qx qy qz qw) (velocity ...) (fingers q0..q7)
  localizer   RPC client of the localizer
  rpc         help, status, home, localize, approach, approach-corner, push, pull, rotate,
              match, stop, run translation|rotation [corrected], quit

A phase command replies when the phase has ended: [ok] NAME (duration s) (displacement dx dy
dz) (distance m) (yaw_change_deg d) [(steps n)], or [fail] "why".
Needs a running name server (vtloc-server). Stops on quit, SIGINT or SIGTERM.
)";

}  // namespace

int main(int argc, char** argv) {
  vtloc::ports::ResourceFinder rf;
  rf.setDefaultConfigFile("controller.ini");
  vtloc::controller::ControllerModule module;
  return vtloc::ports::run_module_main(module, rf, argc, argv, kHelp);
}
