#pragma once
// Everything vtloc-viewer reads from its ResourceFinder (viewer.ini in context vtloc, or the
// embedded defaults below), validated once. Unknown keys, wrong types and out-of-range values
// throw ports::ConfigError with one line naming the file, the group and the key.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "vtloc/geometry/pose.h"
#include "vtloc/ports/resource_finder.h"

namespace vtloc::viewer {

/// A perspective camera ([camera] group). fov_deg is the vertical view angle (VTK's).
struct CameraSettings {
  geometry::Vector3 eye{-0.05, -0.30, 0.22};    // m, root frame
  geometry::Vector3 target{-0.40, 0.0, -0.07};  // m, the point at the image centre
  geometry::Vector3 up{0.0, 0.0, 1.0};          // the direction shown upwards
  double fov_deg = 40.0;
  int width = 640;   // pixels
  int height = 480;  // pixels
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
  CameraSettings camera;
  StyleSettings style;
};

/// Reads and validates the settings (creates output_dir when missing).
ViewerSettings read_settings(const ports::ResourceFinder& rf);

/// The keys accepted at the top level and in each group.
const std::vector<std::string>& top_level_keys();
const std::vector<std::string>& camera_keys();
const std::vector<std::string>& style_keys();

}  // namespace vtloc::viewer
