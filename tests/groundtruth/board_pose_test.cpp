// ArUco board pose against the pose used to render the synthetic image (the renderer places the
// markers from the board layout by its own ray / plane geometry, independently of OpenCV's
// detector and its board model).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "vtloc/geometry/metrics.h"
#include "vtloc/groundtruth/board.h"
#include "vtloc/groundtruth/opencv.h"
#include "vtloc/groundtruth/synthetic.h"

namespace vtloc::groundtruth {
namespace {

using geometry::Pose;
using geometry::Vector3;

constexpr double kDeg = std::numbers::pi / 180.0;

CameraModel test_camera() {
  CameraModel c;
  c.fx = 600.0;
  c.fy = 600.0;
  c.cx = 319.5;
  c.cy = 239.5;
  c.width = 640;
  c.height = 480;
  // Camera 0.6 m above the table, 0.3 m behind the root origin, looking down at 60 degrees:
  // camera z (forward) tilted from straight down towards +x.
  const Eigen::Matrix3d look_down = (Eigen::AngleAxisd(std::numbers::pi, Vector3::UnitX()) *
                                     Eigen::AngleAxisd(-30.0 * kDeg, Vector3::UnitX()))
                                        .toRotationMatrix();
  Eigen::Matrix3d cam_in_root;
  // Root: x forward (away from the robot), z up. Camera x = -root y, camera z ~ forward & down.
  cam_in_root =
      Eigen::AngleAxisd(-std::numbers::pi / 2, Vector3::UnitZ()).toRotationMatrix() * look_down;
  c.pose.orientation = Eigen::Quaterniond(cam_in_root).normalized();
  c.pose.position = Vector3(-0.3, 0.02, 0.6);
  return c;
}

// Board facing the camera at `distance` along the optical axis (board centre on the axis
// shifted by `offset_px`-ish metres), tilted by `tilt_x`, `tilt_y` about its own axes and
// rotated by `spin` about its normal.
Pose board_facing_camera(const BoardSpec& spec, const CameraModel& camera, double distance,
                         double tilt_x, double tilt_y, double spin, const Vector3& shift) {
  const Eigen::Matrix3d facing =
      Eigen::AngleAxisd(std::numbers::pi, Vector3::UnitX()).toRotationMatrix();  // z to camera
  const Eigen::Matrix3d R = facing * Eigen::AngleAxisd(tilt_x, Vector3::UnitX()) *
                            Eigen::AngleAxisd(tilt_y, Vector3::UnitY()) *
                            Eigen::AngleAxisd(spin, Vector3::UnitZ());
  Pose in_camera;
  in_camera.orientation = Eigen::Quaterniond(R).normalized();
  const Vector3 centre(spec.width() / 2, spec.height() / 2, 0.0);
  in_camera.position = Vector3(0, 0, distance) + shift - R * centre;
  return camera.pose * in_camera;
}

template <typename F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no std::invalid_argument)";
}

struct Case {
  const char* name;
  double distance, tilt_x_deg, tilt_y_deg, spin_deg;
  double noise;
};

class RenderedBoard : public ::testing::TestWithParam<Case> {};

TEST_P(RenderedBoard, EstimateMatchesTheRenderedPose) {
  const Case& c = GetParam();
  const BoardSpec spec;  // 6 x 4, 27 mm, 5 mm gap, DICT_4X4_250
  const CameraModel camera = test_camera();
  const Pose truth =
      board_facing_camera(spec, camera, c.distance, c.tilt_x_deg * kDeg, c.tilt_y_deg * kDeg,
                          c.spin_deg * kDeg, Vector3(0.01, -0.005, 0.0));
  RenderOptions render;
  render.noise_sigma = c.noise;
  render.seed = 7;
  const GrayImage image = render_board(spec, camera, truth, render);
  const auto estimate = estimate_board_pose(image.view(), spec, camera);
  ASSERT_TRUE(estimate.has_value()) << c.name;
  const double dt = geometry::translation_error(estimate->board_in_root, truth);
  const double dr = geometry::rotation_error(estimate->board_in_root, truth);
  std::printf(
      "[measure] %-12s d=%.2f m tilt=(%g,%g) spin=%g noise=%g: markers %d, "
      "translation error %.3f mm, rotation error %.3f deg, reprojection %.3f px\n",
      c.name, c.distance, c.tilt_x_deg, c.tilt_y_deg, c.spin_deg, c.noise, estimate->markers,
      dt * 1e3, dr / kDeg, estimate->reprojection_error_px);
  EXPECT_EQ(estimate->markers, spec.marker_count());
  EXPECT_EQ(estimate->marker_ids.size(), static_cast<std::size_t>(spec.marker_count()));
  // Bounds: see the [measure] lines (worst measured case x ~3 margin).
  EXPECT_LT(dt, 0.004) << c.name;
  EXPECT_LT(dr, 1.0 * kDeg) << c.name;
  EXPECT_LT(estimate->reprojection_error_px, 0.5) << c.name;
  // The camera-frame pose is consistent with the root-frame one.
  const Pose again = camera.pose * estimate->board_in_camera;
  EXPECT_LT((again.position - estimate->board_in_root.position).norm(), 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Poses, RenderedBoard,
                         ::testing::Values(Case{"frontal_35cm", 0.35, 0, 0, 0, 0},
                                           Case{"frontal_60cm", 0.60, 0, 0, 0, 0},
                                           Case{"tilt30_45cm", 0.45, 30, 0, 10, 0},
                                           Case{"tilt45_50cm", 0.50, -20, 40, -35, 0},
                                           Case{"spin90_70cm", 0.70, 10, -15, 90, 0},
                                           Case{"noisy_45cm", 0.45, 25, 15, 160, 8.0},
                                           Case{"far_noisy_90cm", 0.90, 15, 20, -60, 5.0},
                                           Case{"steep52_35cm", 0.35, 52, 0, 20, 4.0}),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(BoardPose, NoBoardInTheImageGivesNoEstimate) {
  const BoardSpec spec;
  const CameraModel camera = test_camera();
  // Board behind the camera: only the background is rendered (checked below).
  Pose behind = board_facing_camera(spec, camera, -0.5, 0, 0, 0, Vector3::Zero());
  RenderOptions render;
  render.noise_sigma = 6.0;
  const GrayImage image = render_board(spec, camera, behind, render);
  double mean = 0;
  for (auto p : image.pixels) mean += p;
  mean /= static_cast<double>(image.pixels.size());
  EXPECT_NEAR(mean, 128.0, 1.0);
  EXPECT_FALSE(estimate_board_pose(image.view(), spec, camera).has_value());
  // Markers of another dictionary are not this board's.
  BoardSpec other = spec;
  other.dictionary = "DICT_6X6_250";
  const Pose front = board_facing_camera(spec, camera, 0.4, 0, 0, 0, Vector3::Zero());
  const GrayImage six = render_board(other, camera, front);
  EXPECT_FALSE(estimate_board_pose(six.view(), spec, camera).has_value());
  // A board of other ids (first marker 100) is not this board either.
  BoardSpec shifted = spec;
  shifted.first_marker = 100;
  const GrayImage hundred = render_board(shifted, camera, front);
  EXPECT_FALSE(estimate_board_pose(hundred.view(), spec, camera).has_value());
  EXPECT_TRUE(estimate_board_pose(hundred.view(), shifted, camera).has_value());
}

TEST(BoardPose, HalfOccludedBoardIsStillEstimated) {
  const BoardSpec spec;
  const CameraModel camera = test_camera();
  const Pose truth =
      board_facing_camera(spec, camera, 0.45, 20 * kDeg, -10 * kDeg, 0, Vector3::Zero());
  GrayImage image = render_board(spec, camera, truth);
  // Black rectangle over the left of the image: the board centre is on the optical axis, so this
  // hides the three left columns of markers (x < 300 cuts through the third column). An occluder
  // edge right against the visible markers (x < 320, in the 5 mm gap) biases their sub-pixel
  // corners: 3.5 mm / 2.1 deg measured there.
  fill_rectangle(image, 0, 0, 300, 480, 0);
  const auto estimate = estimate_board_pose(image.view(), spec, camera);
  ASSERT_TRUE(estimate.has_value());
  const double dt = geometry::translation_error(estimate->board_in_root, truth);
  const double dr = geometry::rotation_error(estimate->board_in_root, truth);
  std::printf(
      "[measure] occluded: markers %d, translation error %.3f mm, rotation error %.3f "
      "deg\n",
      estimate->markers, dt * 1e3, dr / kDeg);
  EXPECT_GE(estimate->markers, 10);
  EXPECT_LE(estimate->markers, 12);
  for (int id : estimate->marker_ids) EXPECT_GE(id % 6, 2) << id;  // left columns are hidden
  EXPECT_LT(dt, 0.003);
  EXPECT_LT(dr, 1.0 * kDeg);
  EstimateOptions strict;
  strict.min_markers = 20;
  EXPECT_FALSE(estimate_board_pose(image.view(), spec, camera, strict).has_value());
}

TEST(BoardPose, ColourImagesAndStridesAreAccepted) {
  const BoardSpec spec;
  const CameraModel camera = test_camera();
  const Pose truth =
      board_facing_camera(spec, camera, 0.5, 10 * kDeg, 10 * kDeg, 5 * kDeg, Vector3::Zero());
  const GrayImage grey = render_board(spec, camera, truth);
  // BGR with 8 bytes of row padding.
  const std::size_t stride = 640 * 3 + 8;
  std::vector<std::uint8_t> bgr(stride * 480, 77);
  for (int y = 0; y < 480; ++y) {
    for (int x = 0; x < 640; ++x) {
      for (int ch = 0; ch < 3; ++ch) bgr[y * stride + x * 3 + ch] = grey.at(x, y);
    }
  }
  const ImageView view{640, 480, 3, stride, bgr.data()};
  const auto a = estimate_board_pose(grey.view(), spec, camera);
  const auto b = estimate_board_pose(view, spec, camera);
  ASSERT_TRUE(a && b);
  EXPECT_LT((a->board_in_root.position - b->board_in_root.position).norm(), 1e-4);
}

TEST(BoardPrintout, IsAFrontoParallelViewOfTheBoard) {
  // A printout at p pixels per metre is exactly what a pinhole camera with f = p * Z sees of the
  // board facing it at depth Z, with the principal point at the board's top-left marker corner
  // (margin m pixels): the board frame of board.h then has x = camera x, y = -camera y,
  // z = -camera z, origin at the bottom-left corner, (0, height, Z) in the camera.
  const BoardSpec spec;
  const double ppm = 4000.0, depth = 1.0;
  const GrayImage print = board_printout(spec, ppm);
  const int margin = static_cast<int>(std::lround(0.5 * spec.marker_side * ppm));
  EXPECT_EQ(print.width, static_cast<int>(std::lround(spec.width() * ppm)) + 2 * margin);
  EXPECT_EQ(print.height, static_cast<int>(std::lround(spec.height() * ppm)) + 2 * margin);
  CameraModel camera;
  camera.fx = camera.fy = ppm * depth;
  camera.cx = camera.cy = margin - 0.5;
  camera.width = print.width;
  camera.height = print.height;
  const auto estimate = estimate_board_pose(print.view(), spec, camera);
  ASSERT_TRUE(estimate.has_value());
  EXPECT_EQ(estimate->markers, 24);
  const Vector3 expected_position(0.0, spec.height(), depth);
  const Eigen::Quaterniond expected_rotation(0.0, 1.0, 0.0, 0.0);  // 180 degrees about x
  const double dt = (estimate->board_in_camera.position - expected_position).norm();
  const double dr =
      geometry::rotation_angle_between(estimate->board_in_camera.orientation, expected_rotation);
  std::printf("[measure] printout: translation error %.3f mm, rotation error %.3f deg\n", dt * 1e3,
              dr / kDeg);
  EXPECT_LT(dt, 0.003);
  EXPECT_LT(dr, 1.0 * kDeg);
  EXPECT_THROW(board_printout(spec, 100.0), std::invalid_argument);
}

TEST(BoardPose, CvMatFrontEnd) {
  const BoardSpec spec;
  const CameraModel camera = test_camera();
  const Pose truth = board_facing_camera(spec, camera, 0.5, 0, 0, 0, Vector3::Zero());
  const GrayImage grey = render_board(spec, camera, truth);
  cv::Mat bgra(480, 640, CV_8UC4);
  for (int y = 0; y < 480; ++y) {
    for (int x = 0; x < 640; ++x) {
      const std::uint8_t g = grey.at(x, y);
      bgra.at<cv::Vec4b>(y, x) = cv::Vec4b(g, g, g, 255);
    }
  }
  const auto e = estimate_board_pose(bgra, spec, camera);
  ASSERT_TRUE(e.has_value());
  EXPECT_LT((e->board_in_root.position - truth.position).norm(), 0.004);
  EXPECT_NE(error_of([&] { estimate_board_pose(cv::Mat(), spec, camera); }).find("empty image"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              estimate_board_pose(cv::Mat(480, 640, CV_16UC1), spec, camera);
            }).find("unsupported cv::Mat type CV_16UC1"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              estimate_board_pose(cv::Mat(480, 640, CV_8UC2), spec, camera);
            }).find("CV_8UC2"),
            std::string::npos);
}

TEST(BoardOffset, HandComputedBoxCentre) {
  // Box 0.2 x 0.1 x 0.06; board frame rotated 90 degrees about root z at (1, 2, 3):
  // board x = root y, board y = -root x, board z = root z.
  Pose board;
  board.position = Vector3(1.0, 2.0, 3.0);
  board.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(std::numbers::pi / 2, Vector3::UnitZ()));
  const Vector3 size(0.2, 0.1, 0.06);
  const Pose offset = board_to_object(size);
  EXPECT_LT((offset.position - Vector3(0.1, 0.05, -0.03)).norm(), 1e-15);
  EXPECT_LT(geometry::rotation_angle_between(offset.orientation, Eigen::Quaterniond::Identity()),
            1e-15);
  // Centre = (1, 2, 3) + 0.1 * (0, 1, 0) + 0.05 * (-1, 0, 0) - 0.03 * (0, 0, 1).
  const Pose object = object_pose(board, size);
  EXPECT_LT((object.position - Vector3(0.95, 2.1, 2.97)).norm(), 1e-12);
  EXPECT_LT(geometry::rotation_angle_between(object.orientation, board.orientation), 1e-12);
  const Pose back = board_pose(object, size);
  EXPECT_LT((back.position - board.position).norm(), 1e-12);
  EXPECT_THROW(board_to_object(Vector3(0.2, 0.0, 0.1)), std::invalid_argument);
  EXPECT_THROW(board_to_object(Vector3(0.2, NAN, 0.1)), std::invalid_argument);
}

TEST(BoardPose, BadInputsThrowClearly) {
  const BoardSpec spec;
  const CameraModel camera = test_camera();
  const GrayImage image =
      render_board(spec, camera, board_facing_camera(spec, camera, 0.5, 0, 0, 0, Vector3::Zero()));
  EXPECT_NE(error_of([&] { estimate_board_pose(ImageView{}, spec, camera); }).find("empty image"),
            std::string::npos);
  ImageView two = image.view();
  two.channels = 2;
  two.width = 320;
  EXPECT_NE(error_of([&] { estimate_board_pose(two, spec, camera); }).find("2 channels"),
            std::string::npos);
  ImageView small = image.view();
  small.width = 320;
  EXPECT_NE(error_of([&] { estimate_board_pose(small, spec, camera); }).find("camera is 640x480"),
            std::string::npos);
  BoardSpec bad = spec;
  bad.dictionary = "DICT_9X9";
  EXPECT_NE(error_of([&] {
              estimate_board_pose(image.view(), bad, camera);
            }).find("unknown dictionary 'DICT_9X9'"),
            std::string::npos);
  bad = spec;
  bad.markers_x = 0;
  EXPECT_NE(error_of([&] { validate(bad); }).find("marker counts"), std::string::npos);
  bad = spec;
  bad.marker_side = -0.01;
  EXPECT_NE(error_of([&] { validate(bad); }).find("marker side"), std::string::npos);
  bad = spec;
  bad.dictionary = "DICT_4X4_50";
  bad.markers_x = 10;
  bad.markers_y = 6;
  EXPECT_NE(error_of([&] { validate(bad); }).find("do not fit in DICT_4X4_50 (50 markers)"),
            std::string::npos);
  CameraModel cam = camera;
  cam.fx = 0;
  EXPECT_NE(error_of([&] { estimate_board_pose(image.view(), spec, cam); }).find("focal"),
            std::string::npos);
  EXPECT_NE(error_of([&] { render_board(spec, cam, Pose{}); }).find("focal"), std::string::npos);
  RenderOptions ro;
  ro.supersample = 0;
  EXPECT_NE(error_of([&] { render_board(spec, camera, Pose{}, ro); }).find("supersample"),
            std::string::npos);
}

TEST(BoardSpecParse, AcceptsTheDocumentedFormAndRejectsTheRest) {
  const BoardSpec s = parse_board_spec("6x4:0.027:0.005");
  EXPECT_EQ(s.markers_x, 6);
  EXPECT_EQ(s.markers_y, 4);
  EXPECT_DOUBLE_EQ(s.marker_side, 0.027);
  EXPECT_DOUBLE_EQ(s.marker_gap, 0.005);
  EXPECT_EQ(s.dictionary, "DICT_4X4_250");
  EXPECT_NEAR(s.width(), 6 * 0.027 + 5 * 0.005, 1e-15);
  EXPECT_NEAR(s.height(), 4 * 0.027 + 3 * 0.005, 1e-15);
  const BoardSpec t = parse_board_spec("5x7:0.04:0.01:DICT_5X5_100");
  EXPECT_EQ(t.dictionary, "DICT_5X5_100");
  EXPECT_EQ(t.markers_y, 7);
  for (const char* text : {"6x4", "6*4:0.027:0.005", "6x4:abc:0.005", "6x4:0.027:0.005:NOPE",
                           "0x4:0.027:0.005", "6x4:0.027:-1", "6.5x4:0.027:0.005", ""}) {
    EXPECT_THROW(parse_board_spec(text), std::invalid_argument) << text;
  }
  EXPECT_NE(error_of([] { parse_board_spec("6x4"); }).find("expected MXxMY:SIDE:GAP"),
            std::string::npos);
  EXPECT_EQ(dictionary_size("DICT_4X4_250"), 250);
  EXPECT_EQ(dictionary_size("DICT_ARUCO_ORIGINAL"), 1024);
}

}  // namespace
}  // namespace vtloc::groundtruth
