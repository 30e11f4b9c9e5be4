// vtloc-gtruth-tracker: the object's pose from the ArUco board glued on it, in the camera's
// images, behind YARP-compatible ports. See tracker_module.h for the ports and
// conf/gtruth-tracker.ini for every setting.
#include "tracker_module.h"

namespace {

constexpr const char* kHelp =
    R"(vtloc-gtruth-tracker: the ground truth from the marker board on the object.

usage: vtloc-gtruth-tracker [--from gtruth-tracker.ini] [--key value] [--group::key value]

Configuration (ResourceFinder): --from FILE (default gtruth-tracker.ini, found in conf/); any
key can be overridden on the command line, group keys as --board::min_markers 6. Unknown keys
are errors. The camera's defaults are vtloc-simulator's [rgb] camera.
  name NAME              port prefix (default vtloc-gtruth-tracker)
  output_dir DIR         snapshots go inside DIR (created; default: the working directory)
  start true|false       publish from the start (default true; RPC start / stop)
  [camera]    width, height (default 640 480), fov_deg (vertical, default 60) or fx fy cx cy
              (pixels), eye x y z, target x y z (root frame, m): the camera's pose
  [board]     spec MXxMY:SIDE:GAP[:DICTIONARY] (default 6x4:0.027:0.005), min_markers N
              (default 4), offset x y z [phi theta psi] (the object frame in the board frame,
              m and degrees) or box W D H (default 0.24 0.17 0.055: the printed sheet in the
              corner of the box's top face)
  [smoothing] enabled (default false), position_sigma, yaw_sigma, position_acceleration,
              yaw_acceleration, reset_after: constant-velocity Kalman smoothing of x y z yaw

Ports (prefix /<name>):
  image:i   yarp::sig::ImageOf<PixelRgb> (bgr, rgba, bgra, mono converted), with its Stamp
  pose:o    Bottle x y z qx qy qz qw, object frame -> root frame, with the image's Stamp;
            nothing is written for an image where the board is not seen (status says why)
  rpc       help, status, start, stop, set-offset x y z [phi theta psi], snapshot NAME.png, quit

snapshot writes inside output_dir only ('..', absolute paths outside it, symbolic links out of
it and names not ending in .png are refused).
Needs a running name server (vtloc-server). Stops on quit, SIGINT or SIGTERM.
)";

}  // namespace

int main(int argc, char** argv) {
  vtloc::ports::ResourceFinder rf;
  rf.setDefaultConfigFile("gtruth-tracker.ini");
  vtloc::gtruth_tracker::TrackerModule module;
  return vtloc::ports::run_module_main(module, rf, argc, argv, kHelp);
}
