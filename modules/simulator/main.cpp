// vtloc-simulator: the simulated thesis scene (libs/sim: MuJoCo world, thesis cloud or depth
// camera, fingertip contacts) and the robot's hand behind YARP-compatible ports. See
// simulator_module.h for the ports and conf/simulator.ini for every setting.
#include "simulator_module.h"

namespace {

constexpr const char* kHelp =
    R"(vtloc-simulator: the simulated object, table and robot hand, behind ports.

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
  control_period S        robot state, contacts and velocity period, simulated s (default 0.01)
  ground_truth_period S   (default 0.01)
  [robot]  yaw_offset_deg, wrist_offset x y z (encoder offsets), command_timeout S (default 0.2)
  [cloud]  mode thesis|camera|off, points, noise, period, observer x y z, occlusion
  [camera] width, height, fov_deg, noise, outliers, eye x y z, target x y z (mode camera)
  [rgb]    enabled, width, height, fov_deg | fx fy cx cy, eye, target, period, supersample,
           noise, ambient, board SPEC|none, board_offset x y z: the RGB-D camera's images

Ports (prefix /<name>; envelope time = simulated time):
  cloud:o               yarp::sig::PointCloud<DataXYZ>, object points in the root frame (m)
  contacts:o            Bottle of (x y z) fingertip contacts, written when non-empty
  right_hand/state:o    (wrist x y z qx qy qz qw) (velocity vx vy vz wx wy wz)
                        (fingers q0..q7) (touch t0..t3): encoders and fingertip skin
  right_hand/command:i  (wrist x y z qx qy qz qw) [(velocity ...)] [(fingers q0..q7)]
  velocity:o            yarp::sig::Vector vx vy vz wx wy wz px py pz: the hand's motion
                        from the encoders (wrist velocity, angular velocity, wrist as pivot)
  ground_truth:o        Bottle x y z qx qy qz qw, object frame -> root frame
  clock:o               (sec nsec): the simulated time, every tick (YARP_CLOCK=/<name>/clock:o
                        makes other modules' Time::now, delays and periods follow it)
  camera/rgb:o          ImageOf<PixelRgb> with the marker board on the object ([rgb] enabled)
  camera/depth:o        ImageOf<PixelFloat>: depth registered to it (m along the optical axis)
  rpc                   help, reset, status, quit
The hand's phases (approach, push, rotate, ...) are vtloc-controller's.

Needs a running name server (vtloc-server). Stops on quit, SIGINT or SIGTERM.
)";

}  // namespace

int main(int argc, char** argv) {
  vtloc::ports::ResourceFinder rf;
  rf.setDefaultConfigFile("simulator.ini");
  vtloc::simulator::SimulatorModule module;
  // The simulator is the clock (clock:o): it keeps the system clock whatever YARP_CLOCK says.
  return vtloc::ports::run_module_main(module, rf, argc, argv, kHelp,
                                       vtloc::ports::ClockUse::system_clock);
}
