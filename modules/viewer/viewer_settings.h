#pragma once
// Everything vtloc-viewer reads from its ResourceFinder (viewer.ini in context vtloc, or the
// embedded defaults below), validated once. Unknown keys, wrong types and out-of-range values
// throw ports::ConfigError with one line naming the file, the group and the key.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "image_camera.h"
#include "vtloc/geometry/pose.h"
#include "vtloc/ports/resource_finder.h"

namespace vtloc::viewer {

/// A perspective camera ([camera] group). fov_deg is the vertical view angle (VTK's).
/// In auto mode eye and target give only the viewing direction: the camera is moved along it
/// so that everything drawn (camera_framing.h) fits, and follows the scene smoothly.
struct CameraSettings {
  bool auto_frame = true;                       // mode auto (true) or fixed
  geometry::Vector3 eye{-0.05, -0.30, 0.22};    // m, root frame
  geometry::Vector3 target{-0.40, 0.0, -0.07};  // m, the point at the image centre
  geometry::Vector3 up{0.0, 0.0, 1.0};          // the direction shown upwards
  double fov_deg = 40.0;
  int width = 640;           // pixels
  int height = 480;          // pixels
  double follow_time = 0.5;  // s, time constant of the auto camera's follow (0: jumps)
  double margin = 1.15;      // auto: the framed sphere's radius is enlarged by this factor
  double min_radius = 0.08;  // m, auto: never closer than a sphere this big needs
  bool frame_axes = true;    // auto: keep the root frame's axes in view (when drawn)
};

/// The table's top, a horizontal rectangle in the root frame ([table] group). The defaults are
/// the thesis scene's (libs/sim thesis_scenario: the top 0.50 m high in the world, 1.0 x 0.8 m,
/// centred 0.45 m in front of the robot whose root is 0.6 m high and turned by pi).
struct TableSettings {
  bool show = true;
  geometry::Vector3 centre{-0.45, 0.0, -0.10};  // m, root frame: the top's centre
  double length = 1.0;                          // m, along root x
  double width = 0.8;                           // m, along root y
  geometry::Vector3 color{0.80, 0.80, 0.78};
};

/// Colours (RGB in [0, 1]) and sizes of what is drawn ([style] group).
struct StyleSettings {
  geometry::Vector3 background{1.0, 1.0, 1.0};
  geometry::Vector3 estimate_color{0.95, 0.55, 0.10};  // the mesh at the estimate: opaque
  geometry::Vector3 truth_color{0.10, 0.70, 0.20};     // the mesh at the ground truth
  double truth_opacity = 0.35;                         // translucent surface ...
  bool truth_edges = true;                             // ... with its edges drawn opaque
  geometry::Vector3 cloud_color{0.15, 0.30, 0.90};
  double point_size = 3.0;  // pixels
  geometry::Vector3 contact_color{0.85, 0.10, 0.10};
  double contact_radius = 0.006;  // m, contacts are drawn as spheres
  bool legend = true;             // top left: the name of each kind drawn, in its colour
  geometry::Vector3 tracker_color{0.20, 0.45, 0.95};  // the ground-truth tracker's pose: edges
  geometry::Vector3 hand_color{0.55, 0.25, 0.80};     // fingertips and wrist-to-tip lines
  double fingertip_radius = 0.007;                    // m (iCub's, as libs/geometry's hand)
  bool axes = true;                                   // the root frame's x y z (red green blue)
  double axes_length = 0.1;                           // m
  bool scale_bar = true;                              // bottom right, true at the target depth
  double scale_length = 0.1;                          // m (labelled in cm)
  bool info = true;  // bottom left: the estimate's errors to the truths and the filter's steps
  geometry::Vector3 text_color{0.15, 0.15, 0.15};  // of the scale bar and the info
  int overlay_line_width = 2;                      // px, the model's edges on camera images
};

struct ViewerSettings {
  std::string name = "vtloc-viewer";  // port prefix: /<name>/estimate:i, ...
  std::string mesh = "thesis_box";    // preset name or mesh file (as the localizer's)
  std::optional<double> mesh_size;    // rescale a mesh file to this largest side (m)
  std::filesystem::path output_dir;   // absolute, canonical, created at start (key: ".")
  double period = 0.0;                // s between recorded frames; 0: no recording
  std::string record_dir = "frames";  // frames go to output_dir/record_dir/frame-NNNNNN.png
  std::size_t max_frames = 10000;     // recording stops after this many frames
  double max_output_mb = 1000.0;      // snapshots and frames together, per run (a disk quota)
  std::size_t max_cloud_points = 200000;
  std::size_t max_contacts = 64;
  double max_coordinate = 10.0;  // m; points and poses farther from the origin are dropped
  double max_image_mb = 16.0;    // image:i messages larger than this are dropped
  /// [image_camera]: the camera of image:i (vtloc-simulator's [rgb] keys and defaults: 640x480,
  /// fov_deg 60, eye -0.06 -0.034 0.33, target -0.40 0.0 -0.07; fx fy cx cy override fov_deg).
  ImageCamera image_camera;
  CameraSettings camera;
  TableSettings table;
  StyleSettings style;
};

/// Reads and validates the settings (creates output_dir when missing).
ViewerSettings read_settings(const ports::ResourceFinder& rf);

/// The keys accepted at the top level and in each group.
const std::vector<std::string>& top_level_keys();
const std::vector<std::string>& camera_keys();
const std::vector<std::string>& table_keys();
const std::vector<std::string>& image_camera_keys();
const std::vector<std::string>& style_keys();

}  // namespace vtloc::viewer
