// vtloc-simulator: the simulated thesis scene (libs/sim: MuJoCo world, thesis cloud or depth
// camera, fingertip contacts, hand controller) behind YARP-compatible ports. See
// simulator_module.h for the ports and conf/simulator.ini for every setting.
#include "simulator_module.h"

namespace {

constexpr const char* kHelp =
    R"(vtloc-simulator: the simulated object, table and hand, published on ports.

usage: vtloc-simulator [--from simulator.ini] [--key value] [--group::key value]

Configuration (ResourceFinder): --from FILE (default simulator.ini, found in conf/); any key can
be overridden on the command line, group keys as --cloud::points 200. Unknown keys are errors.
  name NAME               port prefix (default vtloc-simulator)
  object PRESET|FILE      thesis_box, rice_box, book, bottle, or a mesh file (default thesis_box)
  mass KG                 object mass (default 0.8)
  seed S                  seed of every sensor's noise (default 1)
  real_time_factor R      simulated s per wall s; 0 = as fast as possible (default 1)
  period S                module cycle in wall s (default 0.01)
  fast_step S             simulated s per cycle when as fast as possible (default 0.1)
  control_period S        controller, contacts and velocity period, simulated s (default 0.01)
  ground_truth_period S   (default 0.01)
  localize_duration S     default length of `phase localize` (default 3)
  [cloud]  mode thesis|camera|off, points, noise, period, observer x y z, occlusion
  [camera] width, height, fov_deg, noise, outliers, eye x y z, target x y z (mode camera)

Ports (prefix /<name>; envelope time = simulated time):
  cloud:o         yarp::sig::PointCloud<DataXYZ>, object points in the root frame (m)
  contacts:o      Bottle of (x y z) fingertip contacts, written when non-empty
  velocity:o      yarp::sig::Vector vx vy vz, commanded pushing-fingertip velocity (m/s)
  ground_truth:o  Bottle x y z qx qy qz qw, object frame -> root frame
  rpc             help, reset, phase NAME [duration], set-estimate x y z qx qy qz qw, status,
                  quit

Needs a running name server (vtloc-server). Stops on quit, SIGINT or SIGTERM.
)";

}  // namespace

int main(int argc, char** argv) {
  vtloc::ports::ResourceFinder rf;
  rf.setDefaultConfigFile("simulator.ini");
  vtloc::simulator::SimulatorModule module;
  return vtloc::ports::run_module_main(module, rf, argc, argv, kHelp);
}
