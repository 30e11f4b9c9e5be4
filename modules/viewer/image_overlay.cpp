#include "image_overlay.h"

#include <algorithm>
#include <cmath>

namespace vtloc::viewer {

namespace {

constexpr double kNear = 0.01;  // m: the part of an edge closer to the camera plane is cut

ports::PixelRgb to_pixel(const geometry::Vector3& c) {
  auto byte = [](double v) { return static_cast<std::uint8_t>(std::lround(255.0 * v)); };
  return {byte(c.x()), byte(c.y()), byte(c.z())};
}

void stamp(ports::ImageRgb& image, double x, double y, int width, ports::PixelRgb color) {
  const int x0 = static_cast<int>(std::lround(x)) - (width - 1) / 2;
  const int y0 = static_cast<int>(std::lround(y)) - (width - 1) / 2;
  for (int j = std::max(y0, 0); j < std::min(y0 + width, image.height); ++j)
    for (int i = std::max(x0, 0); i < std::min(x0 + width, image.width); ++i) image(i, j) = color;
}

/// A segment between two pixels, a stamp every half pixel along it (at most the image's
/// diagonal's worth: what lies outside is skipped, not walked).
void draw_segment(ports::ImageRgb& image, Eigen::Vector2d a, Eigen::Vector2d b, int width,
                  ports::PixelRgb color) {
  // Clip to the image enlarged by the line's width (Liang-Barsky on x and y).
  const double lo[2] = {-static_cast<double>(width), -static_cast<double>(width)};
  const double hi[2] = {image.width + static_cast<double>(width),
                        image.height + static_cast<double>(width)};
  double t0 = 0.0, t1 = 1.0;
  const Eigen::Vector2d d = b - a;
  for (int k = 0; k < 2; ++k) {
    if (d[k] == 0) {
      if (a[k] < lo[k] || a[k] > hi[k]) return;
      continue;
    }
    double ta = (lo[k] - a[k]) / d[k], tb = (hi[k] - a[k]) / d[k];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return;
  }
  const Eigen::Vector2d p = a + t0 * d, q = a + t1 * d;
  const int steps = static_cast<int>(std::ceil(2.0 * (q - p).norm())) + 1;
  for (int s = 0; s <= steps; ++s) {
    const Eigen::Vector2d r = p + (q - p) * (static_cast<double>(s) / steps);
    stamp(image, r.x(), r.y(), width, color);
  }
}

}  // namespace

void draw_edges(ports::ImageRgb& image, const ImageCamera& camera, const std::vector<Edge>& edges,
                const std::vector<OverlayPose>& poses, int line_width) {
  for (const OverlayPose& o : poses) {
    const ports::PixelRgb color = to_pixel(o.color);
    for (const Edge& e : edges) {
      geometry::Vector3 a = camera.to_optical(o.pose.position + o.pose.orientation * e[0]);
      geometry::Vector3 b = camera.to_optical(o.pose.position + o.pose.orientation * e[1]);
      if (a.z() < kNear && b.z() < kNear) continue;
      if (a.z() < kNear) a = b + (a - b) * ((b.z() - kNear) / (b.z() - a.z()));
      if (b.z() < kNear) b = a + (b - a) * ((a.z() - kNear) / (a.z() - b.z()));
      const auto pa = camera.project_optical(a, kNear * 0.999);
      const auto pb = camera.project_optical(b, kNear * 0.999);
      if (pa && pb) draw_segment(image, *pa, *pb, line_width, color);
    }
  }
}

}  // namespace vtloc::viewer
