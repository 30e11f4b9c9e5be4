#include "vtloc/groundtruth/board_texture.h"

#include <algorithm>
#include <cmath>
#include <opencv2/aruco.hpp>
#include <stdexcept>

#include "aruco_internal.h"

namespace vtloc::groundtruth {

BoardTexture::BoardTexture(const BoardSpec& spec, double margin) : spec_(spec) {
  validate(spec_);
  if (!std::isfinite(margin)) throw std::invalid_argument("board texture: margin must be finite");
  margin_ = margin < 0.0 ? 0.5 * spec_.marker_side : margin;
  // One value per bit cell (marker bits plus a one-cell black border) for every marker.
  const auto dict = detail::dictionary(spec_.dictionary);
  cells_ = dict->markerSize + 2;
  markers_.resize(static_cast<std::size_t>(spec_.marker_count()));
  for (int i = 0; i < spec_.marker_count(); ++i) {
    cv::Mat bits;
    cv::aruco::drawMarker(dict, spec_.first_marker + i, cells_, bits, 1);
    auto& cells = markers_[static_cast<std::size_t>(i)];
    cells.resize(static_cast<std::size_t>(cells_ * cells_));
    for (int r = 0; r < cells_; ++r) {
      for (int col = 0; col < cells_; ++col) {
        cells[static_cast<std::size_t>(r * cells_ + col)] = bits.at<unsigned char>(r, col);
      }
    }
  }
}

std::optional<double> BoardTexture::grey(double x, double y) const {
  // OpenCV's layout: marker rows counted from the top, bit rows from the marker's top.
  const double board_w = spec_.width(), board_h = spec_.height();
  const double X = x, Y = board_h - y;
  if (!(X >= -margin_ && Y >= -margin_ && X <= board_w + margin_ && Y <= board_h + margin_)) {
    return std::nullopt;
  }
  if (X < 0.0 || Y < 0.0 || X >= board_w || Y >= board_h) return 255.0;
  const double pitch = spec_.marker_side + spec_.marker_gap;
  const int col = static_cast<int>(std::floor(X / pitch));
  const int row = static_cast<int>(std::floor(Y / pitch));
  const double lx = X - col * pitch, ly = Y - row * pitch;
  if (col >= spec_.markers_x || row >= spec_.markers_y || lx >= spec_.marker_side ||
      ly >= spec_.marker_side) {
    return 255.0;  // in a gap
  }
  const auto& cells = markers_[static_cast<std::size_t>(row * spec_.markers_x + col)];
  const int cx = std::min(cells_ - 1, static_cast<int>(lx / spec_.marker_side * cells_));
  const int cy = std::min(cells_ - 1, static_cast<int>(ly / spec_.marker_side * cells_));
  return cells[static_cast<std::size_t>(cy * cells_ + cx)];
}

std::function<std::optional<double>(const geometry::Vector3&)> board_on_object(
    BoardTexture texture, const geometry::Pose& object_in_board) {
  return [texture = std::move(texture),
          object_in_board](const geometry::Vector3& p) -> std::optional<double> {
    const geometry::Vector3 q = object_in_board.transform(p);
    if (std::abs(q.z()) > 1e-3) return std::nullopt;
    const auto grey = texture.grey(q.x(), q.y());
    if (!grey) return std::nullopt;
    return *grey / 255.0;
  };
}

}  // namespace vtloc::groundtruth
