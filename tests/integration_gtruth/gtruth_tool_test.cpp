// vtloc-gtruth run as a user runs it: --render writes a synthetic board image of an object at a
// known pose, --image estimates the object pose back from it; the estimate is compared with the
// pose asked for, and the board block with the box-centre offset computed here by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

#include "../integration_tools/tool_runner.h"
#include "vtloc/geometry/pose.h"

namespace vtloc::test {
namespace {

using geometry::Pose;
using geometry::Vector3;

constexpr const char* kCamera = "600,600,319.5,239.5";
// Camera 0.55 m above the root origin looking straight down (camera z = -root z).
constexpr const char* kCameraPose = "0.05,-0.02,0.55,0,0,3.141592653589793";
constexpr const char* kBox = "0.2,0.15,0.06";

std::string csv(std::initializer_list<double> v) {
  std::ostringstream s;
  s.precision(17);
  bool first = true;
  for (double x : v) {
    s << (first ? "" : ",") << x;
    first = false;
  }
  return s.str();
}

Pose pose_of(const nlohmann::json& j) {
  const auto& p = j.at("position");
  const auto& q = j.at("quaternion_xyzw");
  Pose pose;
  pose.position = Vector3(p[0].get<double>(), p[1].get<double>(), p[2].get<double>());
  pose.orientation = Eigen::Quaterniond(q[3].get<double>(), q[0].get<double>(), q[1].get<double>(),
                                        q[2].get<double>());
  return pose;
}

struct Case {
  const char* name;
  double x, y, z, phi, theta, psi;
  double noise;
  int markers;  // board markers in view (the rest are cut by the image border)
};

class GtruthRoundTrip : public ::testing::TestWithParam<Case> {};

TEST_P(GtruthRoundTrip, EstimatedObjectPoseIsTheRenderedOne) {
  const Case& c = GetParam();
  ScratchDir dir(std::string("gtruth-") + c.name);
  const std::string image = dir.file("board.png");
  const std::string pose = csv({c.x, c.y, c.z, c.phi, c.theta, c.psi});
  auto r = run_tool(
      "vtloc-gtruth",
      {"--render", image, "--pose", pose, "--camera", kCamera, "--camera-pose", kCameraPose,
       "--object-size", kBox, "--noise", std::to_string(c.noise), "--seed", "3", "--json"},
      dir.path());
  ASSERT_TRUE(r.exited_with(0)) << r.err;
  const Pose truth = Pose::from_euler_zyx(Vector3(c.x, c.y, c.z), c.phi, c.theta, c.psi);
  EXPECT_LT((pose_of(nlohmann::json::parse(r.out)).position - truth.position).norm(), 1e-12);

  r = run_tool("vtloc-gtruth",
               {"--image", image, "--camera", kCamera, "--camera-pose", kCameraPose,
                "--object-size", kBox, "--json"},
               dir.path());
  ASSERT_TRUE(r.exited_with(0)) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j.at("found").get<bool>());
  EXPECT_EQ(j.at("markers").get<int>(), c.markers);
  const Pose object = pose_of(j);
  const double dt = (object.position - truth.position).norm();
  const double dr = geometry::rotation_angle_between(object.orientation, truth.orientation);
  std::printf(
      "[measure] %s: translation error %.3f mm, rotation error %.3f deg, "
      "reprojection %.3f px\n",
      c.name, dt * 1e3, dr * 180 / std::numbers::pi, j.at("reprojection_error_px").get<double>());
  EXPECT_LT(dt, 0.004);
  EXPECT_LT(dr, 1.0 * std::numbers::pi / 180);
  EXPECT_LT(j.at("reprojection_error_px").get<double>(), 0.5);
  // Euler angles printed agree with the quaternion.
  const auto& e = j.at("euler_zyx");
  const Pose from_euler = Pose::from_euler_zyx(object.position, e[0].get<double>(),
                                               e[1].get<double>(), e[2].get<double>());
  EXPECT_LT(geometry::rotation_angle_between(from_euler.orientation, object.orientation), 1e-9);
  // Box centre = board origin + R_board (w/2, d/2, -h/2), by hand from the board's rotation.
  const Pose board = pose_of(j.at("board"));
  const Eigen::Matrix3d R = board.orientation.normalized().toRotationMatrix();
  const Vector3 centre = board.position + 0.1 * R.col(0) + 0.075 * R.col(1) - 0.03 * R.col(2);
  EXPECT_LT((centre - object.position).norm(), 1e-9);
  EXPECT_LT(geometry::rotation_angle_between(board.orientation, object.orientation), 1e-9);
}

INSTANTIATE_TEST_SUITE_P(
    Poses, GtruthRoundTrip,
    ::testing::Values(Case{"flat", 0.0, 0.0, 0.03, 0.0, 0.0, 0.0, 0.0, 24},
                      Case{"yawed", 0.03, -0.04, 0.03, 0.7, 0.0, 0.0, 3.0, 24},
                      Case{"tilted", 0.05, 0.0, 0.08, -1.2, 0.35, -0.25, 5.0, 24},
                      // Marker 0 is cut by the top border of the image.
                      Case{"at_the_border", -0.02, 0.05, 0.08, -1.2, 0.35, -0.25, 5.0, 23}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(Gtruth, NoBoardExitsOneWithOneLine) {
  ScratchDir dir("gtruth-none");
  const std::string image = dir.file("empty.png");
  // Object below the table, 0.6 m behind the camera's field of view: a grey image.
  auto r = run_tool("vtloc-gtruth",
                    {"--render", image, "--pose", "0,0,1.5,0,0,0", "--camera", kCamera,
                     "--camera-pose", kCameraPose, "--object-size", kBox},
                    dir.path());
  ASSERT_TRUE(r.exited_with(0)) << r.err;
  r = run_tool("vtloc-gtruth", {"--image", image, "--camera", kCamera, "--json"}, dir.path());
  EXPECT_TRUE(r.exited_with(1)) << r.err;
  EXPECT_FALSE(nlohmann::json::parse(r.out).at("found").get<bool>());
  ASSERT_EQ(r.err_lines().size(), 1u) << r.err;
  EXPECT_NE(r.err.find("no board found"), std::string::npos);
}

TEST(Gtruth, PrintedBoardHasTheRequestedScale) {
  ScratchDir dir("gtruth-print");
  const std::string out = dir.file("print.png");
  auto r = run_tool("vtloc-gtruth", {"--print-board", out, "--dpi", "254"}, dir.path());
  ASSERT_TRUE(r.exited_with(0)) << r.err;
  // 254 dpi = 10 px/mm: board 187 x 123 mm plus 13.5 mm margins -> 2140 x 1500 px (rounded).
  EXPECT_NE(r.out.find("(2140x1500 at 254 dpi"), std::string::npos) << r.out;
  // Seen by a camera with f = 10000 px at 1 m facing it, it is the board at 1 m.
  r = run_tool("vtloc-gtruth", {"--image", out, "--camera", "10000,10000,134.5,134.5", "--json"},
               dir.path());
  ASSERT_TRUE(r.exited_with(0)) << r.err;
  const Pose board = pose_of(nlohmann::json::parse(r.out));
  EXPECT_LT((board.position - Vector3(0.0, 0.123, 1.0)).norm(), 0.003) << r.out;
}

TEST(Gtruth, HelpAndBadInput) {
  ScratchDir dir("gtruth-bad");
  auto r = run_tool("vtloc-gtruth", {"--help"}, dir.path());
  EXPECT_TRUE(r.exited_with(0));
  EXPECT_NE(r.out.find("usage: vtloc-gtruth"), std::string::npos);
  dir.write("junk.png", "not a png");
  const std::string out = dir.file("x.png");
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{}, "exactly one of"},
      {{"--image", dir.file("junk.png")}, "--camera"},
      {{"--print-board", out, "--dpi", "5"}, "under 8 pixels"},
      {{"--image", dir.file("missing.png"), "--camera", kCamera}, "no such file"},
      {{"--image", dir.file("junk.png"), "--camera", kCamera}, "cannot read image"},
      {{"--image", dir.file("junk.png"), "--camera", "600,600,319.5"}, "expected 4"},
      {{"--image", dir.file("junk.png"), "--camera", "0,600,319.5,239.5"}, "cannot read"},
      {{"--render", out, "--camera", kCamera}, "--render needs --pose"},
      {{"--render", out, "--pose", "0,0,1,0,0,0", "--camera", "0,600,319.5,239.5"}, "focal"},
      {{"--render", out, "--pose", "0,0,1,0,0,0", "--camera", kCamera, "--board", "6x4:0.027"},
       "board spec"},
      {{"--render", out, "--pose", "0,0,1,0,0,nan", "--camera", kCamera}, "finite"},
      {{"--render", out, "--pose", "0,0,1,0,0,0", "--camera", kCamera, "--object-size", "1,0,1"},
       "> 0"},
      {{"--render", out, "--image", out, "--pose", "0,0,1,0,0,0", "--camera", kCamera},
       "exactly one"},
      {{"--image", out, "--camera", kCamera, "--frobnicate"}, "unknown argument"},
      {{"--render", dir.file("no/such/dir/x.png"), "--pose", "0,0,1,0,0,0", "--camera", kCamera},
       "cannot write"},
  };
  for (const auto& [args, message] : cases) {
    r = run_tool("vtloc-gtruth", args, dir.path());
    std::string joined;
    for (const auto& a : args) joined += a + " ";
    EXPECT_TRUE(r.exited_with(2)) << joined << ": " << r.err;
    ASSERT_EQ(r.err_lines().size(), 1u) << joined << ": " << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << joined << ": " << r.err;
    EXPECT_EQ(r.err.rfind("vtloc-gtruth: ", 0), 0u) << r.err;
  }
}

}  // namespace
}  // namespace vtloc::test
