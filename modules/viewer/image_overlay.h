#pragma once
// The image overlay: a camera image with the model's edges (model_edges.h) drawn at the
// estimate and at the tracker's pose, each in its colour, as the image camera (image_camera.h)
// projects them. Edges are clipped to the part in front of the camera and to the image.
#include <optional>
#include <vector>

#include "image_camera.h"
#include "model_edges.h"
#include "vtloc/geometry/pose.h"
#include "vtloc/ports/image.h"

namespace vtloc::viewer {

struct OverlayPose {
  geometry::Pose pose;      // object -> root
  geometry::Vector3 color;  // r g b in [0, 1]
};

/// Draws `edges` at each pose onto `image` (in the order given, so the last is on top), lines
/// `line_width` pixels wide.
void draw_edges(ports::ImageRgb& image, const ImageCamera& camera, const std::vector<Edge>& edges,
                const std::vector<OverlayPose>& poses, int line_width);

}  // namespace vtloc::viewer
