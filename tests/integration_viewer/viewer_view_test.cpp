// vtloc-viewer's view as a process: auto framing keeps a moved box in the picture (where the old
// fixed camera cuts it), and follows smoothly; the table, the root axes, the fingertips (from a
// robot state on hand:i) and the scale bar are drawn where the test's own projection puts them
// and are gone when switched off; the corner text and status follow the estimate's errors; the
// image overlay puts the estimate's and the tracker's box edges where the image camera's pinhole
// projection (computed here) puts them; bad images are dropped and counted.
#include "viewer_fixture.h"
#include "vtloc/ports/image.h"
#include "vtloc/robot/robot_messages.h"

using namespace vtloc::test;
using namespace vtloc::test::viewer;

namespace {

// The thesis box (24 x 17 x 5.5 cm) on the thesis table (top at z = -0.10 in the root frame).
vg::Pose thesis_pose(double dx) {
  return vg::Pose::from_euler_zyx(vg::Vector3(-0.40 + dx, 0.0, -0.0725), 2.17, 0.0, 0.0);
}

bool is_orange(const std::array<int, 3>& c) { return c[0] > c[1] + 30 && c[1] > c[2] + 30; }

/// Estimate-coloured pixels on the image's border and inside it.
std::pair<int, int> orange_border_and_inside(const Image& im) {
  int border = 0, inside = 0;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) {
      if (!is_orange(im.rgb[static_cast<std::size_t>(y * im.width + x)])) continue;
      const bool edge = x == 0 || y == 0 || x == im.width - 1 || y == im.height - 1;
      (edge ? border : inside)++;
    }
  return {border, inside};
}

/// Whether a pixel within `r` of `px` is within `tol` of `color`.
bool near_color(const Image& im, std::array<int, 2> px, const std::array<int, 3>& color, int tol,
                int r = 2) {
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx) {
      const int x = px[0] + dx, y = px[1] + dy;
      if (x < 0 || y < 0 || x >= im.width || y >= im.height) continue;
      if (distance(im.rgb[static_cast<std::size_t>(y * im.width + x)], color) <= tol) return true;
    }
  return false;
}

vg::Vector3 camera_target(const vp::Bottle& reply) {
  const vp::Bottle& c = reply.findGroup("camera");  // camera eye x y z target x y z
  EXPECT_EQ(c.size(), 7u) << reply.toString();
  if (c.size() != 7) return vg::Vector3::Zero();
  return {c.get(4).asFloat64(), c.get(5).asFloat64(), c.get(6).asFloat64()};
}

std::vector<std::string> default_camera_args(const std::filesystem::path& out,
                                             const std::string& mode) {
  return {"vtloc-viewer", "--output_dir",          out.string(), "--camera::mode",
          mode,           "--camera::follow_time", "0"};
}

// The image camera of the overlay test: vtloc-simulator's [rgb] defaults at 320x240.
constexpr int kImW = 320, kImH = 240;
const vg::Vector3 kImEye(-0.06, -0.034, 0.33), kImTarget(-0.40, 0.0, -0.07);

/// Pixel (x right, y down from the top) of a root-frame point, the test's own pinhole.
std::optional<std::array<double, 2>> image_pixel(const vg::Vector3& p) {
  const vg::Vector3 z = (kImTarget - kImEye).normalized();
  const vg::Vector3 x = z.cross(vg::Vector3::UnitZ()).normalized();
  const vg::Vector3 y = z.cross(x);
  const vg::Vector3 d = p - kImEye;
  if (d.dot(z) < 0.01) return std::nullopt;
  const double f = 0.5 * kImH / std::tan(std::numbers::pi / 6);  // fov 60 deg vertical
  return std::array<double, 2>{(kImW - 1) / 2.0 + f * d.dot(x) / d.dot(z),
                               (kImH - 1) / 2.0 + f * d.dot(y) / d.dot(z)};
}

/// The 12 edges of the thesis box's bounding box at `pose` (root frame).
std::vector<std::array<vg::Vector3, 2>> box_edges(const vg::Pose& pose) {
  const vg::Vector3 h(0.12, 0.085, 0.0275);
  std::vector<std::array<vg::Vector3, 2>> edges;
  for (int i = 0; i < 8; ++i)
    for (int k = 0; k < 3; ++k) {
      if (i & (1 << k)) continue;
      const int j = i | (1 << k);
      auto corner = [&](int c) {
        return vg::Vector3(c & 1 ? h.x() : -h.x(), c & 2 ? h.y() : -h.y(), c & 4 ? h.z() : -h.z());
      };
      edges.push_back({pose.position + pose.orientation * corner(i),
                       pose.position + pose.orientation * corner(j)});
    }
  return edges;
}

}  // namespace

TEST_F(ViewerEnv, AutoFramingKeepsAPushedBoxInViewWhereTheFixedCameraCutsIt) {
  for (const std::string mode : {"fixed", "auto"}) {
    start_viewer_with(default_camera_args(home_ / "out", mode));
    auto est = sender("estimate:o", "/vtloc-viewer/estimate:i");
    ASSERT_TRUE(est->write(estimate_bottle(thesis_pose(0.20))));  // pushed 20 cm towards the robot
    ASSERT_TRUE(wait_status(*rpc_, "estimates", 1));
    const vp::Bottle r = call(*rpc_, "snapshot " + mode + ".png");
    ASSERT_EQ(r.get(0).asString(), "ok") << r.toString();
    const auto im = read_png(out_ / (mode + ".png"));
    ASSERT_TRUE(im);
    const auto [border, inside] = orange_border_and_inside(*im);
    EXPECT_GT(inside, 2000) << mode;
    if (mode == "fixed")
      EXPECT_GT(border, 0) << "the old camera should cut the box";
    else
      EXPECT_EQ(border, 0) << "auto framing cut the box";
    quit();
    est.reset();
  }
}

TEST_F(ViewerEnv, AutoCameraFollowsSmoothly) {
  start_viewer_with({"vtloc-viewer", "--output_dir", (home_ / "out").string()});  // defaults
  auto est = sender("estimate:o", "/vtloc-viewer/estimate:i");
  ASSERT_TRUE(est->write(estimate_bottle(thesis_pose(0.0))));
  ASSERT_TRUE(wait_status(*rpc_, "estimates", 1));
  const vg::Vector3 t1 = camera_target(call(*rpc_, "snapshot"));
  ASSERT_TRUE(est->write(estimate_bottle(thesis_pose(0.20))));
  ASSERT_TRUE(wait_status(*rpc_, "estimates", 2));
  const vg::Vector3 t2 = camera_target(call(*rpc_, "snapshot"));
  std::this_thread::sleep_for(std::chrono::milliseconds(3000));
  const vg::Vector3 t3 = camera_target(call(*rpc_, "snapshot"));
  const vg::Vector3 t4 = camera_target(call(*rpc_, "snapshot"));
  EXPECT_GT((t2 - t1).norm(), 0.001) << "did not move";
  EXPECT_GT((t3 - t2).norm(), 0.005) << "jumped: not smooth";
  EXPECT_LT((t4 - t3).norm(), 0.001) << "did not settle";
  EXPECT_GT((t3 - t1).x(), 0.05) << "did not follow the box";
  quit();
}

TEST_F(ViewerEnv, TableAxesFingertipsAndScaleBarAreDrawnWhereProjected) {
  const std::vector<std::string> table = {"--table::centre",
                                          "(0.30 0.0 -0.05)",
                                          "--table::length",
                                          "0.5",
                                          "--table::width",
                                          "0.5",
                                          "--camera::mode",
                                          "fixed",
                                          "--style::fingertip_radius",
                                          "0.015"};
  // The hand: wrist above the table, fingers slightly flexed (robot_messages.h's state).
  vtloc::control::RobotState state;
  state.wrist = vtloc::control::wrist_pose(vg::Vector3(0.45, 0.20, 0.25), 0.0);
  for (auto& f : state.fingers) f = {0.3, 0.3};
  vp::Bottle state_msg;
  vtloc::robot::write_state(state, state_msg);
  const vg::HandJoints joints = vtloc::control::joints_of(state);
  const vg::Vector3 tip = vg::fingertip_position(vg::HandGeometry{}, joints, vg::Finger::middle);

  const std::array<int, 3> white{255, 255, 255};
  for (bool on : {true, false}) {
    std::vector<std::string> extra = table;
    if (!on)
      extra.insert(extra.end(), {"--table::show", "false", "--style::axes", "false",
                                 "--style::scale_bar", "false"});
    start_viewer(extra, true);
    auto hand = sender("hand:o", "/vtloc-viewer/hand:i");
    if (on) {
      ASSERT_TRUE(hand->write(state_msg));
      ASSERT_TRUE(wait_status(*rpc_, "hand_states", 1));
      EXPECT_EQ(call(*rpc_, "status").find("fingertips").asInt64(), 4);
    }
    const std::string name = on ? "on.png" : "off.png";
    const vp::Bottle r = call(*rpc_, "snapshot " + name);
    ASSERT_EQ(r.get(0).asString(), "ok") << r.toString();
    const auto im = read_png(out_ / name);
    ASSERT_TRUE(im);
    // The table: lit grey (0.80 0.80 0.78), at a point of its top away from everything else.
    const auto t = im->at(project(vg::Vector3(0.40, -0.15, -0.05)));
    if (on) {
      EXPECT_GT(distance(t, white), 30) << str(t);
      EXPECT_LT(std::abs(t[0] - t[1]) + std::abs(t[1] - t[2]), 16) << str(t);
    } else {
      EXPECT_LE(distance(t, white), 3) << str(t);
    }
    // The axes: x red, y green, z blue, at 60 % of their 10 cm.
    EXPECT_EQ(near_color(*im, project(vg::Vector3(0.06, 0, 0)), {230, 0, 0}, 60), on);
    EXPECT_EQ(near_color(*im, project(vg::Vector3(0, 0.06, 0)), {0, 170, 0}, 60), on);
    EXPECT_EQ(near_color(*im, project(vg::Vector3(0, 0, 0.06)), {0, 0, 230}, 60), on);
    // The middle fingertip: a purple sphere (0.55 0.25 0.80, shaded).
    const auto f = im->at(project(tip));
    if (on) {
      EXPECT_GT(f[2], f[1] + 40) << str(f);
      EXPECT_GT(f[0], f[1] + 15) << str(f);
    } else {
      EXPECT_LE(distance(f, white), 3) << str(f);
    }
    // The scale bar, bottom right, row 16: 10 cm at the target's depth.
    const double d = (kTarget - kEye).norm();
    const double expected = 0.1 * kHeight / (2 * d * std::tan(kFovDeg * std::numbers::pi / 360));
    int dark = 0;
    for (int x = kWidth / 2; x < kWidth; ++x) dark += distance(im->at({x, 16}), white) > 200;
    if (on)
      EXPECT_NEAR(dark, expected, 3.0);
    else
      EXPECT_EQ(dark, 0);
    quit();
  }
}

TEST_F(ViewerEnv, CornerTextAndStatusFollowTheErrors) {
  start_viewer({}, false);
  auto est = sender("estimate:o", "/vtloc-viewer/estimate:i");
  auto truth = sender("truth:o", "/vtloc-viewer/truth:i");
  auto tracker = sender("tracker:o", "/vtloc-viewer/tracker:i");
  ASSERT_TRUE(est->write(estimate_bottle(kEstimate)));  // 30 steps
  const vg::Pose truth1 = kEstimate * vg::Pose::from_euler_zyx(vg::Vector3(0.012, 0, 0), 0.1, 0, 0);
  ASSERT_TRUE(truth->write(truth_bottle(truth1)));
  ASSERT_TRUE(wait_status(*rpc_, "estimates", 1));
  ASSERT_TRUE(wait_status(*rpc_, "truths", 1));
  vp::Bottle s = call(*rpc_, "status");
  EXPECT_NEAR(s.find("error_truth_mm").asFloat64(), 12.0, 1e-6) << s.toString();
  EXPECT_NEAR(s.find("error_truth_deg").asFloat64(), 0.1 * 180 / std::numbers::pi, 1e-6);
  EXPECT_EQ(s.find("steps").asInt64(), 30);
  EXPECT_TRUE(s.find("error_tracker_mm").isNull()) << "no tracker yet";
  ASSERT_EQ(call(*rpc_, "snapshot a.png").get(0).asString(), "ok");

  const vg::Pose truth2 = kEstimate * vg::Pose::from_euler_zyx(vg::Vector3(0.047, 0, 0), 0, 0, 0);
  ASSERT_TRUE(truth->write(truth_bottle(truth2)));
  ASSERT_TRUE(tracker->write(truth_bottle(truth1)));
  ASSERT_TRUE(wait_status(*rpc_, "truths", 2));
  ASSERT_TRUE(wait_status(*rpc_, "tracker_poses", 1));
  s = call(*rpc_, "status");
  EXPECT_NEAR(s.find("error_truth_mm").asFloat64(), 47.0, 1e-6);
  EXPECT_NEAR(s.find("error_tracker_mm").asFloat64(), 12.0, 1e-6);
  ASSERT_EQ(call(*rpc_, "snapshot b.png").get(0).asString(), "ok");
  const auto a = read_png(out_ / "a.png"), b = read_png(out_ / "b.png");
  ASSERT_TRUE(a && b);
  // The text's corner (bottom left) differs, and has dark text in both.
  int differ = 0, dark_a = 0;
  for (int y = 4; y < 60; ++y)
    for (int x = 4; x < 260; ++x) {
      differ += distance(a->at({x, y}), b->at({x, y})) > 100;
      dark_a += distance(a->at({x, y}), {38, 38, 38}) < 60;
    }
  EXPECT_GT(differ, 20);
  EXPECT_GT(dark_a, 50);
  quit();
}

TEST_F(ViewerEnv, ImageOverlayDrawsTheBoxEdgesWhereTheImageCameraProjectsThem) {
  start_viewer(
      {"--image_camera::width", "320", "--image_camera::height", "240", "--max_image_mb", "0.25"});
  auto est = sender("estimate:o", "/vtloc-viewer/estimate:i");
  auto tracker = sender("tracker:o", "/vtloc-viewer/tracker:i");
  auto image = sender("image:o", "/vtloc-viewer/image:i");
  // No image yet: no overlay.
  vp::Bottle r = call(*rpc_, "snapshot none.png");
  EXPECT_EQ(r.find("image").asString(), "") << r.toString();
  EXPECT_FALSE(std::filesystem::exists(out_ / "none-image.png"));

  const vg::Pose pose = thesis_pose(0.0);
  const vg::Pose tracker_pose = thesis_pose(0.05);
  ASSERT_TRUE(est->write(estimate_bottle(pose)));
  ASSERT_TRUE(tracker->write(truth_bottle(tracker_pose)));
  ASSERT_TRUE(image->write(vp::ImageRgb(kImW, kImH, vp::PixelRgb{40, 40, 40})));
  ASSERT_TRUE(wait_status(*rpc_, "images", 1));
  ASSERT_TRUE(wait_status(*rpc_, "estimates", 1));
  ASSERT_TRUE(wait_status(*rpc_, "tracker_poses", 1));
  r = call(*rpc_, "snapshot o.png");
  ASSERT_EQ(r.get(0).asString(), "ok") << r.toString();
  EXPECT_EQ(r.find("image").asString(),
            (std::filesystem::canonical(out_) / "o-image.png").string());
  const auto im = read_png(out_ / "o-image.png");
  ASSERT_TRUE(im);
  ASSERT_EQ(im->width, kImW);
  ASSERT_EQ(im->height, kImH);
  // Pixels of the estimate's colour (the test's 0.9 0.5 0.1) along its projected edges; read_png's
  // rows start at the bottom, image rows at the top.
  const std::array<int, 3> orange{230, 128, 26}, blue{51, 115, 242};  // the test's colours
  auto check_edges = [&](const vg::Pose& p, const std::array<int, 3>& color) {
    int samples = 0, hits = 0;
    for (const auto& e : box_edges(p))
      for (int k = 1; k < 20; ++k) {
        const auto px = image_pixel(e[0] + (e[1] - e[0]) * (k / 20.0));
        if (!px || (*px)[0] < 2 || (*px)[1] < 2 || (*px)[0] > kImW - 3 || (*px)[1] > kImH - 3)
          continue;
        ++samples;
        const std::array<int, 2> at{static_cast<int>(std::lround((*px)[0])),
                                    kImH - 1 - static_cast<int>(std::lround((*px)[1]))};
        hits += near_color(*im, at, color, 10, 1);
      }
    return std::pair{samples, hits};
  };
  // The estimate is drawn last (on top): its edges must all be there; the tracker's mostly.
  const auto [es, eh] = check_edges(pose, orange);
  EXPECT_GT(es, 150);
  EXPECT_EQ(eh, es);
  const auto [ts, th] = check_edges(tracker_pose, blue);
  EXPECT_GT(th, ts * 8 / 10);
  // Nowhere else: the estimate's colour stays within 3 px of its projected edges.
  int stray = 0, orange_pixels = 0;
  for (int y = 0; y < kImH; ++y)
    for (int x = 0; x < kImW; ++x) {
      if (distance(im->at({x, kImH - 1 - y}), orange) > 10) continue;
      ++orange_pixels;
      double best = 1e9;
      for (const auto& e : box_edges(pose)) {
        const auto a = image_pixel(e[0]), b = image_pixel(e[1]);
        if (!a || !b) continue;
        const Eigen::Vector2d pa((*a)[0], (*a)[1]), pb((*b)[0], (*b)[1]), q(x, y);
        const double t = std::clamp((q - pa).dot(pb - pa) / (pb - pa).squaredNorm(), 0.0, 1.0);
        best = std::min(best, (pa + t * (pb - pa) - q).norm());
      }
      stray += best > 3.0;
    }
  EXPECT_GT(orange_pixels, 300);
  EXPECT_EQ(stray, 0);
  // The background is the image's own.
  EXPECT_EQ(distance(im->at({1, 1}), {40, 40, 40}), 0);
  quit();
}

TEST_F(ViewerEnv, BadImagesAreDroppedAndCounted) {
  start_viewer(
      {"--image_camera::width", "320", "--image_camera::height", "240", "--max_image_mb", "0.25"});
  auto image = sender("image:o", "/vtloc-viewer/image:i");
  std::int64_t ignored = 0;
  auto send_bad = [&](const auto& message) {
    ASSERT_TRUE(image->write(message));
    ASSERT_TRUE(wait_status(*rpc_, "ignored", static_cast<double>(++ignored)))
        << ignored << ": " << call(*rpc_, "status").toString();
  };
  send_bad(vp::ImageRgb(100, 80));                                 // not the camera's size
  send_bad(vp::ImageRgb(400, 300));                                // 360 kB: over max_image_mb
  send_bad(RawBytes{std::string("\x01\x02\x03\x04garbage", 11)});  // not an image
  send_bad(vp::Bottle::fromString("1 2 3"));                       // a Bottle
  vp::ImageFloat depth(200, 100, 0.5f);  // a pixel type with no RGB reading
  send_bad(depth);
  std::string truncated;
  vp::write_wire(vp::ImageRgb(kImW, kImH), truncated, vp::default_dialect());
  truncated.resize(truncated.size() - 7);
  send_bad(RawBytes{truncated});
  ASSERT_TRUE(image->write(vp::ImageRgb(kImW, kImH)));  // and a good one after them
  ASSERT_TRUE(wait_status(*rpc_, "images", 1));
  const vp::Bottle s = call(*rpc_, "status");
  EXPECT_EQ(s.find("ignored").asInt64(), 6) << s.toString();
  EXPECT_EQ(s.find("images").asInt64(), 1);
  const vp::Bottle r = call(*rpc_, "snapshot after.png");
  EXPECT_EQ(r.get(0).asString(), "ok") << r.toString();
  EXPECT_TRUE(read_png(out_ / "after-image.png"));
  quit();
}
