// vtloc-viewer: draws the object at the localizer's estimate and at the ground truth, with the
// cloud and the contacts, rendered off-screen by VTK to PNG files (on request or as a recorded
// sequence). See viewer_module.h for the ports and conf/contexts/vtloc/viewer.ini for every
// setting.
#include "viewer_module.h"

namespace {

constexpr const char* kHelp =
    R"(vtloc-viewer: off-screen pictures of the estimate, the ground truth, the cloud and contacts,
and the estimate's model edges drawn on camera images.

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
  max_image_mb MB      image:i messages larger than this are ignored (default 16)
  [camera]  mode auto|fixed (default auto: eye and target give only the viewing direction; the
            camera moves along it so that the estimate, both truths, the cloud, the contacts,
            the hand and the root axes fit, and follows them smoothly), follow_time S (time
            constant, 0: jumps; default 0.5), margin F (1.15), min_radius M (0.08), frame_axes
            (true), eye x y z, target x y z, up x y z (root frame, m), fov_deg (vertical),
            width, height
  [table]   show, centre x y z (the top's centre, root frame; default the thesis table's
            -0.45 0 -0.10), length (along x, 1.0), width (along y, 0.8), color
  [image_camera]  the camera of image:i, vtloc-simulator's [rgb] keys and defaults: width 640,
            height 480, fov_deg 60 (vertical; or fx fy cx cy in pixels), eye -0.06 -0.034 0.33,
            target -0.40 0.0 -0.07 (optical frame by look-at, z up)
  [style]   background, estimate_color, truth_color, tracker_color (r g b in [0, 1]),
            truth_opacity, truth_edges, cloud_color, point_size (px), contact_color,
            contact_radius (m), hand_color, fingertip_radius (m), legend (names of what is
            drawn, top left), axes, axes_length (m; x red, y green, z blue), scale_bar,
            scale_length (m; bottom right, true at the camera target's depth), info (bottom
            left: the estimate's error to the truth and to the tracker in mm and deg, modulo the
            object's symmetries, and the filter's steps), text_color, overlay_line_width (px)

Ports (prefix /<name>):
  estimate:i  pose: x y z qx qy qz qw [phi theta psi steps] (the localizer's estimate:o)
  truth:i     pose, same layouts (the simulator's ground_truth:o sends x y z qx qy qz qw)
  tracker:i   pose, same layouts: the ground-truth tracker's (a second truth, drawn as edges)
  cloud:i     yarp::sig::PointCloud<DataXYZ>, or a Bottle of (x y z) points (m, root frame)
  contacts:i  Bottle of (x y z) contact points
  hand:i      the robot state (the simulator's right_hand/state:o): fingertips from its joints
              by the hand model (without it, the contacts are the hand's only trace)
  image:i     yarp::sig::ImageOf<PixelRgb> of [image_camera]'s size (others: ignored)
  rpc         help, snapshot [FILE.png], clear, status, quit

snapshot FILE.png also writes FILE-image.png once an image has arrived: that image with the
mesh's feature edges (faces meeting at more than 30 degrees: a box's 12 edges; no silhouettes,
no hidden-line removal) at the tracker's pose and at the estimate, in their colours; recorded
frames likewise (frame-NNNNNN-image.png). status reports the errors (error_truth_mm,
error_truth_deg, error_tracker_mm, error_tracker_deg), steps, the last camera and what was
ignored (malformed, wrong-sized or oversized messages; logged at most once a second per port).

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
