// vtloc-viewer: draws the object at the localizer's estimate and at the ground truth, with the
// cloud and the contacts, rendered off-screen by VTK to PNG files (on request or as a recorded
// sequence). See viewer_module.h for the ports and conf/contexts/vtloc/viewer.ini for every
// setting.
#include "viewer_module.h"

namespace {

constexpr const char* kHelp =
    R"(vtloc-viewer: off-screen pictures of the estimate, the ground truth, the cloud and contacts.

usage: vtloc-viewer [--from viewer.ini] [--context vtloc] [--key value] [--group::key value]

Configuration (ResourceFinder): --from FILE (default viewer.ini) in --context (default vtloc);
without a file the defaults below apply. Any key can be overridden on the command line, group
keys as --camera::width 800. Unknown keys are errors.
  name NAME            port prefix (default vtloc-viewer)
  mesh PRESET|FILE     object: thesis_box, rice_box, book, bottle, or a mesh file (mesh_size M
                       rescales a file to that largest side)
  output_dir DIR       every PNG goes inside DIR (created; default: the working directory)
  period S             record a frame every S seconds once an input arrived (0: off, default)
  record_dir DIR       frames go to output_dir/DIR/frame-NNNNNN.png (default frames)
  max_frames N         recording stops after N frames (default 10000)
  max_output_mb MB     PNGs this run may write in all (default 1000): then snapshots fail and
                       recording stops
  max_cloud_points N, max_contacts N, max_coordinate M   input bounds (larger: ignored)
  [camera]  eye x y z, target x y z, up x y z (root frame, m), fov_deg (vertical), width, height
  [style]   background, estimate_color, truth_color (r g b in [0, 1]), truth_opacity,
            truth_edges, cloud_color, point_size (px), contact_color, contact_radius (m),
            legend (names of what is drawn, top left)

Ports (prefix /<name>):
  estimate:i  pose: x y z qx qy qz qw [phi theta psi steps] (the localizer's estimate:o)
  truth:i     pose, same layouts (the simulator's ground_truth:o sends x y z qx qy qz qw)
  cloud:i     yarp::sig::PointCloud<DataXYZ>, or a Bottle of (x y z) points (m, root frame)
  contacts:i  Bottle of (x y z) contact points
  rpc         help, snapshot [FILE.png], clear, status, quit

snapshot FILE.png never replaces an existing file unless asked (snapshot FILE.png overwrite);
automatic names and frames skip the numbers already taken. It writes inside output_dir only: '..', absolute paths outside it, paths
through symbolic links leading out of it and names not ending in .png are refused.
Rendering needs X: without DISPLAY a private Xvfb is started (package xvfb).
Needs a running name server (vtloc-server). Stops on quit, SIGINT or SIGTERM.
)";

}  // namespace

int main(int argc, char** argv) {
  vtloc::ports::ResourceFinder rf;
  rf.setDefaultContext("vtloc");
  rf.setDefaultConfigFile("viewer.ini");
  vtloc::viewer::ViewerModule module;
  return vtloc::ports::run_module_main(module, rf, argc, argv, kHelp);
}
