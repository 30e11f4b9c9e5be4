// The board glued on the simulated box, seen by the simulator's colour camera (ray cast through
// the MuJoCo scene, independent of OpenCV's detector and board model), gives the box's pose
// within the tracker's targets (1.5 mm, 0.5°) of the world's own ground truth, over trial
// poses of the experiments and with the camera's pixel noise.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "vtloc/geometry/metrics.h"
#include "vtloc/groundtruth/board.h"
#include "vtloc/groundtruth/board_texture.h"
#include "vtloc/sim/colour_camera.h"

namespace vtloc::groundtruth {
namespace {

const geometry::Vector3 kBox{0.24, 0.17, 0.055};

TEST(SimulatedCamera, BoardOnTheBoxGivesItsPoseWithinTheTargets) {
  const BoardSpec spec;  // 6 x 4 markers of 27 mm, as on the thesis's box
  double worst_mm = 0, worst_deg = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    sim::Scenario s = sim::thesis_scenario(sim::box_mesh(kBox.x(), kBox.y(), kBox.z()));
    sim::perturb_thesis_pose(s, seed, 1.0);
    sim::World world(s);
    world.step(20);  // settled on the table
    sim::ColourCameraConfig c;
    c.noise_sigma = 2.0;
    sim::ColourCamera camera(c, seed);
    camera.set_object_texture(board_on_object(BoardTexture(spec), sheet_to_object(spec, kBox)));
    const sim::RgbdImage image = camera.capture(world);
    const ImageView view{image.width, image.height, 3, 0, image.rgb.data()};
    const auto estimate = estimate_board_pose(view, spec, camera_model(c.intrinsics, c.pose));
    ASSERT_TRUE(estimate) << "seed " << seed;
    EXPECT_EQ(estimate->markers, spec.marker_count());
    const geometry::Pose measured = estimate->board_in_root * sheet_to_object(spec, kBox);
    const geometry::Pose truth = world.object_pose();
    const double mm = 1000 * (measured.position - truth.position).norm();
    const double deg = geometry::rotation_error(measured, truth) * 180 / std::numbers::pi;
    worst_mm = std::max(worst_mm, mm), worst_deg = std::max(worst_deg, deg);
    EXPECT_LT(mm, 1.5) << "seed " << seed;
    EXPECT_LT(deg, 0.5) << "seed " << seed;
  }
  std::printf("worst of 4 poses: %.2f mm, %.3f deg\n", worst_mm, worst_deg);
}

TEST(SimulatedCamera, TextureFollowsTheSheetInTheCorner) {
  const BoardSpec spec;
  const auto on_box = board_on_object(BoardTexture(spec), sheet_to_object(spec, kBox));
  const double m = spec.marker_side / 2, top = kBox.z() / 2;
  const double x0 = -kBox.x() / 2, y0 = -kBox.y() / 2;
  // The face's corner is the sheet's: its white margin, then the bottom-left marker's border.
  EXPECT_EQ(on_box({x0 + 0.001, y0 + 0.001, top}).value_or(-1), 1.0);
  EXPECT_EQ(on_box({x0 + m + 0.001, y0 + m + 0.001, top}).value_or(-1), 0.0);
  // Between two markers of the bottom row: the white gap.
  EXPECT_EQ(
      on_box({x0 + m + spec.marker_side + spec.marker_gap / 2, y0 + m + 0.001, top}).value_or(-1),
      1.0);
  // Off the top face's plane, and beyond the sheet: the object's own colour.
  EXPECT_FALSE(on_box({x0 + 0.01, y0 + 0.01, 0.0}));
  EXPECT_FALSE(on_box({x0 + spec.width() + 2 * m + 0.001, y0 + 0.01, top}));
  // A sheet larger than the face is refused.
  EXPECT_THROW(sheet_to_object(spec, {0.2, 0.1, 0.05}), std::invalid_argument);
}

}  // namespace
}  // namespace vtloc::groundtruth
