// vtloc-viewer as a process: a pose on estimate:i (the localizer's 11 fields), a pose on
// truth:i (the simulator's 7), a cloud and a contact, then `snapshot`; the PNG is decoded with
// VTK's reader and each thing must appear, in its colour, at the pixel where the camera's
// pinhole projection (computed here, independently of VTK) puts it, while the image corners
// stay background. Also: paths outside the output directory are refused, bad input is ignored,
// recording stops at max_frames, configuration errors.
#include <fstream>

#include "viewer_fixture.h"

using namespace vtloc::test;
using namespace vtloc::test::viewer;

TEST_F(ViewerEnv, SnapshotDrawsEachInputWhereTheCameraProjectsIt) {
  start_viewer();
  auto est = sender("estimate:o", "/vtloc-viewer/estimate:i");
  auto truth = sender("truth:o", "/vtloc-viewer/truth:i");
  auto cloud = sender("cloud:o", "/vtloc-viewer/cloud:i");
  auto contacts = sender("contacts:o", "/vtloc-viewer/contacts:i");
  ASSERT_TRUE(est->write(estimate_bottle(kEstimate)));
  ASSERT_TRUE(truth->write(truth_bottle(kTruth)));
  ASSERT_TRUE(cloud->write(to_point_cloud(cloud_patch())));
  ASSERT_TRUE(contacts->write(to_bottle({kContact})));
  ASSERT_TRUE(wait_status(*rpc_, "estimates", 1));
  ASSERT_TRUE(wait_status(*rpc_, "truths", 1));
  ASSERT_TRUE(wait_status(*rpc_, "clouds", 1));
  ASSERT_TRUE(wait_status(*rpc_, "contact_messages", 1));

  const vp::Bottle r = call(*rpc_, "snapshot scene.png");
  ASSERT_EQ(r.get(0).asString(), "ok") << r.toString();
  EXPECT_EQ(r.get(1).asString(), (std::filesystem::canonical(out_) / "scene.png").string());
  EXPECT_EQ(r.find("cloud_points").asInt64(), 41 * 41);
  EXPECT_EQ(r.find("contacts").asInt64(), 1);
  const auto im = read_png(out_ / "scene.png");
  ASSERT_TRUE(im) << "not a PNG";
  EXPECT_EQ(im->width, kWidth);
  EXPECT_EQ(im->height, kHeight);
  ASSERT_GE(im->components, 3);

  const std::array<int, 3> white{255, 255, 255};
  for (std::array<int, 2> corner :
       {std::array<int, 2>{1, 1}, {kWidth - 2, 1}, {1, kHeight - 2}, {kWidth - 2, kHeight - 2}})
    EXPECT_LE(distance(im->at(corner), white), 3) << "corner " << str(im->at(corner));

  // The estimate: opaque orange, red > green > blue whatever the shading.
  const auto e = im->at(project(kEstimate.position));
  EXPECT_GT(distance(e, white), 120) << str(e);
  EXPECT_GT(e[0], e[1] + 20) << str(e);
  EXPECT_GT(e[1], e[2] + 20) << str(e);
  // The ground truth: translucent green over the background.
  const auto t = im->at(project(kTruth.position));
  EXPECT_GT(distance(t, white), 60) << str(t);
  EXPECT_GT(t[1], t[0] + 20) << str(t);
  EXPECT_GT(t[1], t[2] + 20) << str(t);
  // The cloud (unlit points): its colour exactly, give or take rounding.
  const auto c = im->at(project(kCloudCentre));
  EXPECT_LE(distance(c, {26, 51, 230}), 6) << str(c);
  // The contact: a red sphere.
  const auto k = im->at(project(kContact));
  EXPECT_GT(k[0], k[1] + 40) << str(k);
  EXPECT_GT(k[0], k[2] + 40) << str(k);
  // Between the two boxes on the table, nothing is drawn.
  const auto gap = im->at(project(vg::Vector3(0.30, 0.0, 0.03)));
  EXPECT_LE(distance(gap, white), 3) << str(gap);

  // The legend (top left, on by default) names what is drawn: orange text on the first line.
  int legend_pixels = 0;
  for (int x = 8; x < 100; ++x)
    for (int y = kHeight - 24; y < kHeight - 8; ++y) {
      const auto p = im->at({x, y});
      legend_pixels += p[0] > p[2] + 60 && distance(p, white) > 60;
    }
  EXPECT_GT(legend_pixels, 20);

  // `clear` forgets everything: the same view is background at the estimate's pixel.
  EXPECT_EQ(call(*rpc_, "clear").get(0).asString(), "ok");
  const vp::Bottle r2 = call(*rpc_, "snapshot");  // default name
  ASSERT_EQ(r2.get(0).asString(), "ok") << r2.toString();
  const std::filesystem::path auto_name = r2.get(1).asString();
  EXPECT_EQ(auto_name.parent_path(), std::filesystem::canonical(out_));
  const auto empty = read_png(auto_name);
  ASSERT_TRUE(empty);
  EXPECT_LE(distance(empty->at(project(kEstimate.position)), white), 3);
  quit();
}

TEST_F(ViewerEnv, PathsOutsideTheOutputDirectoryAreRefused) {
  start_viewer();
  namespace fs = std::filesystem;
  const fs::path outside = home_ / "outside";
  fs::create_directories(outside);
  fs::create_directories(out_);
  fs::create_directory_symlink(outside, out_ / "link");
  for (const std::string& request : std::vector<std::string>{
           "../evil.png", "sub/../../evil.png", (outside / "evil.png").string(), "link/evil.png",
           "link/sub/evil.png", "evil.txt", "evil", "sub/"}) {
    const vp::Bottle r = call(*rpc_, "snapshot \"" + request + "\"");
    EXPECT_TRUE(is_fail(r)) << request << ": " << r.toString();
  }
  EXPECT_TRUE(fs::is_empty(outside)) << "something was written outside";
  EXPECT_FALSE(fs::exists(home_ / "evil.png"));
  // Inside: a subdirectory (created) and an absolute path inside are fine.
  EXPECT_EQ(call(*rpc_, "snapshot sub/a.png").get(0).asString(), "ok");
  EXPECT_TRUE(read_png(out_ / "sub" / "a.png"));
  const vp::Bottle abs = call(*rpc_, "snapshot \"" + (out_ / "b.png").string() + "\"");
  EXPECT_EQ(abs.get(0).asString(), "ok") << abs.toString();
  EXPECT_TRUE(read_png(out_ / "b.png"));
  EXPECT_TRUE(is_fail(call(*rpc_, "snapshot a.png b.png")));
  EXPECT_TRUE(is_fail(call(*rpc_, "snapshot 3")));
  EXPECT_EQ(call(*rpc_, "status").find("snapshots").asInt64(), 2);
  quit();
}

TEST_F(ViewerEnv, SnapshotsKeepExistingFiles) {
  start_viewer();
  namespace fs = std::filesystem;
  fs::create_directories(out_);
  std::ofstream(out_ / "old.png") << "keep me";
  std::ofstream(out_ / "snapshot-000001.png") << "an earlier run's";
  const vp::Bottle refused = call(*rpc_, "snapshot old.png");
  ASSERT_TRUE(is_fail(refused)) << refused.toString();
  EXPECT_NE(refused.get(1).asString().find("exists"), std::string::npos) << refused.toString();
  std::ifstream kept(out_ / "old.png");
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(kept), {}), "keep me");
  EXPECT_EQ(call(*rpc_, "snapshot old.png overwrite").get(0).asString(), "ok");
  EXPECT_TRUE(read_png(out_ / "old.png")) << "overwrite did not replace it";
  // An automatic name skips the numbers taken.
  const vp::Bottle automatic = call(*rpc_, "snapshot");
  ASSERT_EQ(automatic.get(0).asString(), "ok") << automatic.toString();
  EXPECT_EQ(fs::path(automatic.get(1).asString()).filename(), "snapshot-000002.png");
  std::ifstream earlier(out_ / "snapshot-000001.png");
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(earlier), {}), "an earlier run's");
  EXPECT_TRUE(is_fail(call(*rpc_, "snapshot x.png replace")));  // only `overwrite`
  quit();
}

TEST_F(ViewerEnv, SnapshotsStopAtTheOutputQuota) {
  start_viewer({"--max_output_mb", "0.000001"});  // one byte: the first PNG spends it
  EXPECT_EQ(call(*rpc_, "snapshot a.png").get(0).asString(), "ok");
  const vp::Bottle r = call(*rpc_, "snapshot b.png");
  ASSERT_TRUE(is_fail(r)) << r.toString();
  EXPECT_NE(r.get(1).asString().find("quota"), std::string::npos) << r.toString();
  EXPECT_FALSE(std::filesystem::exists(out_ / "b.png"));
  EXPECT_GT(call(*rpc_, "status").find("output_mb").asFloat64(), 0.0);
  quit();
}

TEST_F(ViewerEnv, MalformedInputIsIgnoredAndCounted) {
  start_viewer();
  auto truth = sender("truth:o", "/vtloc-viewer/truth:i");
  auto est = sender("estimate:o", "/vtloc-viewer/estimate:i");
  auto cloud = sender("cloud:o", "/vtloc-viewer/cloud:i");
  auto contacts = sender("contacts:o", "/vtloc-viewer/contacts:i");
  ASSERT_TRUE(truth->write(truth_bottle(kTruth)));
  ASSERT_TRUE(wait_status(*rpc_, "truths", 1));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  vp::Bottle short_pose = vp::Bottle::fromString("0.1 0.2 0.3");
  vp::Bottle nan_pose;
  for (double v : {nan, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0}) nan_pose.addFloat64(v);
  vp::Bottle zero_quaternion = vp::Bottle::fromString("0.1 0.2 0.3 0 0 0 0");
  vp::Bottle far_pose = vp::Bottle::fromString("100 0 0 0 0 0 1");
  vp::Bottle text_pose = vp::Bottle::fromString("a b c d e f g");
  // An input port keeps only its newest message, so each bad one is awaited before the next.
  std::int64_t ignored = 0;
  auto send_bad = [&](vp::Port& port, const auto& message) {
    ASSERT_TRUE(port.write(message));
    ASSERT_TRUE(wait_status(*rpc_, "ignored", static_cast<double>(++ignored)))
        << ignored << ": " << call(*rpc_, "status").toString();
  };
  for (const vp::Bottle* b : {&short_pose, &nan_pose, &zero_quaternion, &far_pose, &text_pose}) {
    send_bad(*truth, *b);
    send_bad(*est, *b);
  }
  send_bad(*contacts, vp::Bottle::fromString("hello"));
  send_bad(*cloud, to_point_cloud({vg::Vector3(nan, 0, 0), kCloudCentre}));  // 1 point kept
  // Bytes that are neither a point cloud nor a Bottle of points, and a Bottle that is not
  // points, are refused by the port layer (logged there, never reach the module).
  ASSERT_TRUE(cloud->write(RawBytes{std::string("\x01\x02\x03\x04garbage", 11)}));
  ASSERT_TRUE(cloud->write(vp::Bottle::fromString("(1 2) (3 4)")));
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  const vp::Bottle s = call(*rpc_, "status");
  EXPECT_EQ(s.find("ignored").asInt64(), 12);
  EXPECT_EQ(s.find("truths").asInt64(), 1);
  EXPECT_EQ(s.find("estimates").asInt64(), 0);
  EXPECT_EQ(s.find("clouds").asInt64(), 1);
  EXPECT_EQ(s.find("cloud_points").asInt64(), 1);
  EXPECT_EQ(s.find("contact_messages").asInt64(), 0);
  // The last good truth is kept.
  const vp::Value& t = s.find("truth");
  ASSERT_TRUE(t.isNumber()) << s.toString();
  EXPECT_NEAR(t.asFloat64(), kTruth.position.x(), 1e-12);
  EXPECT_EQ(call(*rpc_, "snapshot after.png").get(0).asString(), "ok");
  EXPECT_TRUE(is_fail(call(*rpc_, "no-such-command")));
  quit();
}

TEST_F(ViewerEnv, RecordsFramesUntilMaxFrames) {
  start_viewer({"--period", "0.05", "--record_dir", "seq", "--max_frames", "3"});
  // Nothing is recorded before an input arrives.
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  EXPECT_EQ(call(*rpc_, "status").find("frames").asInt64(), 0);
  auto est = sender("estimate:o", "/vtloc-viewer/estimate:i");
  ASSERT_TRUE(est->write(estimate_bottle(kEstimate)));
  ASSERT_TRUE(wait_status(*rpc_, "frames", 3));
  for (int i = 0; i < 400 && call(*rpc_, "status").find("recording").asInt64() != 0; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
  const vp::Bottle s = call(*rpc_, "status");
  EXPECT_EQ(s.find("recording").asInt64(), 0);
  EXPECT_EQ(s.find("frames").asInt64(), 3);
  for (const char* f : {"frame-000000.png", "frame-000001.png", "frame-000002.png"}) {
    const auto im = read_png(out_ / "seq" / f);
    ASSERT_TRUE(im) << f;
    EXPECT_GT(distance(im->at(project(kEstimate.position)), {255, 255, 255}), 120) << f;
  }
  EXPECT_FALSE(std::filesystem::exists(out_ / "seq" / "frame-000003.png"));
  quit();
}

TEST_F(ViewerEnv, HelpAndConfigurationErrors) {
  auto [rc, text] = run_captured((bin_ / "vtloc-viewer").string() + " --help");
  EXPECT_EQ(rc, 0);
  EXPECT_NE(text.find("snapshot [FILE.png]"), std::string::npos) << text;
  std::tie(rc, text) = run_captured((bin_ / "vtloc-viewer").string() + " --camera::fov 30");
  EXPECT_EQ(rc, 1);
  EXPECT_NE(text.find("fov"), std::string::npos) << text;
  std::tie(rc, text) = run_captured((bin_ / "vtloc-viewer").string() + " --style::truth_opacity 2");
  EXPECT_EQ(rc, 1);
  EXPECT_NE(text.find("truth_opacity must be in [0, 1]"), std::string::npos) << text;
  std::tie(rc, text) = run_captured((bin_ / "vtloc-viewer").string() + " --mesh no_such_mesh");
  EXPECT_EQ(rc, 1);
  EXPECT_NE(text.find("no_such_mesh"), std::string::npos) << text;
  std::tie(rc, text) = run_captured((bin_ / "vtloc-viewer").string() + " --record_dir ../up");
  EXPECT_EQ(rc, 1);
  EXPECT_NE(text.find("'..' is not allowed"), std::string::npos) << text;
}
