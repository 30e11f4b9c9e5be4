#pragma once
// The printed board's surface: its markers (OpenCV's bit patterns), the white gaps between them
// and a white margin around them, as grey levels in the board's own plane. Shared by the
// synthetic images of synthetic.h and by the simulated colour camera (vtloc-simulator).
#include <functional>
#include <optional>
#include <vector>

#include "vtloc/groundtruth/board.h"

namespace vtloc::groundtruth {

class BoardTexture {
 public:
  /// margin: white border around the markers, m (< 0: half a marker side). Throws
  /// std::invalid_argument for a bad spec or a non-finite margin.
  explicit BoardTexture(const BoardSpec& spec, double margin = -1.0);

  /// Grey level (0 black .. 255 white) at (x, y) of the board frame (board.h: origin at the
  /// bottom-left marker's outer corner, y up), or nullopt outside the printed sheet.
  std::optional<double> grey(double x, double y) const;
  const BoardSpec& spec() const { return spec_; }
  double margin() const { return margin_; }

 private:
  BoardSpec spec_;
  double margin_ = 0.0;
  int cells_ = 0;                                    // bit cells per marker side, with border
  std::vector<std::vector<unsigned char>> markers_;  // per marker, cells_ x cells_, row-major
};

/// The board glued on an object: grey level 0..1 at a point of the object frame within 1 mm of
/// the board's plane and on the printed sheet, nullopt elsewhere. `object_in_board` is the
/// object frame in the board frame (board_to_object for a box with the board in the corner of
/// its top face). The result suits sim::ColourCamera::set_object_texture.
std::function<std::optional<double>(const geometry::Vector3&)> board_on_object(
    BoardTexture texture, const geometry::Pose& object_in_board);

}  // namespace vtloc::groundtruth
