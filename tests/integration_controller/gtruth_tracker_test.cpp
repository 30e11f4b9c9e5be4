// vtloc-gtruth-tracker end to end: fed by the simulator's colour camera during a push run by
// vtloc-controller, its poses against the simulator's own ground truth at the same stamps; and
// what it does with images it cannot use (each case says why in status, nothing published).
#include <gtest/gtest.h>

#include <csignal>
#include <map>
#include <mutex>

#include "../integration_modules/module_fixture.h"
#include "vtloc/groundtruth/board.h"
#include "vtloc/groundtruth/synthetic.h"
#include "vtloc/ports/image.h"

using namespace vtloc::test;

namespace {

constexpr const char* kTracker = "/vtloc-gtruth-tracker/rpc";

/// x y z qx qy qz qw, as the tracker and the simulator's ground_truth:o write a pose.
std::optional<vg::Pose> pose7(const vp::Bottle& b) {
  if (b.size() != 7) return std::nullopt;
  for (std::size_t i = 0; i < 7; ++i)
    if (!b.get(i).isNumber()) return std::nullopt;
  vg::Pose p;
  p.position = {b.get(0).asFloat64(), b.get(1).asFloat64(), b.get(2).asFloat64()};
  p.orientation = Eigen::Quaterniond(b.get(6).asFloat64(), b.get(3).asFloat64(),
                                     b.get(4).asFloat64(), b.get(5).asFloat64())
                      .normalized();
  return p;
}

/// Poses read from a port with their envelope times (a callback keeps every message).
class PoseLog {
 public:
  PoseLog(const std::string& name, const vp::PortOptions& options) {
    port_.setStrict();
    port_.open(name, options);
    port_.useCallback([this](vp::Bottle& b) {
      vp::Stamp s;
      const auto p = pose7(b);
      if (!port_.getEnvelope(s) || !p) return;
      std::lock_guard<std::mutex> lock(mutex_);
      poses_[std::llround(s.time * 1e6)] = *p;  // microseconds: the stamps are multiples of 10 ms
    });
  }
  ~PoseLog() { port_.close(); }
  std::map<long long, vg::Pose> poses() {
    std::lock_guard<std::mutex> lock(mutex_);
    return poses_;
  }

 private:
  vp::BufferedPort<vp::Bottle> port_;
  std::mutex mutex_;
  std::map<long long, vg::Pose> poses_;
};

class TrackerEnv : public ModuleEnv {
 protected:
  void TearDown() override {
    for (auto* p : {&ctl_, &loc_, &sim_, &tracker_}) {
      if (*p) {
        (*p)->signal(SIGTERM);
        (*p)->wait();
      }
    }
    ModuleEnv::TearDown();
  }
  void start_tracker(std::vector<std::string> extra = {}) {
    std::vector<std::string> argv = {"vtloc-gtruth-tracker", "--output_dir", home_.string()};
    argv.insert(argv.end(), extra.begin(), extra.end());
    tracker_ = start(argv);
    ASSERT_TRUE(wait_registered(kTracker));
  }
  std::unique_ptr<ChildProcess> sim_, loc_, ctl_, tracker_;
};

// Measured: see the printout (RMS over the images where the board was seen).
TEST_F(TrackerEnv, FollowsAPushWithinItsTargetsOfTheSimulatorsTruth) {
  const double factor = 1.0 / timeout_scale();
  sim_ = start({"vtloc-simulator", "--seed", "3", "--real_time_factor", std::to_string(factor),
                "--rgb::enabled", "true"});
  ASSERT_TRUE(wait_registered("/vtloc-simulator/rpc"));
  loc_ = start({"vtloc-localizer"});
  ASSERT_TRUE(wait_registered("/vtloc-localizer/rpc"));
  ctl_ = start({"vtloc-controller"});
  ASSERT_TRUE(wait_registered("/vtloc-controller/rpc"));
  ASSERT_NO_FATAL_FAILURE(start_tracker());
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"/vtloc-simulator/cloud:o", "/vtloc-localizer/cloud:i"},
           {"/vtloc-simulator/contacts:o", "/vtloc-localizer/contacts:i"},
           {"/vtloc-simulator/velocity:o", "/vtloc-localizer/velocity:i"},
           {"/vtloc-simulator/right_hand/state:o", "/vtloc-controller/state:i"},
           {"/vtloc-controller/command:o", "/vtloc-simulator/right_hand/command:i"},
           {"/vtloc-simulator/camera/rgb:o", "/vtloc-gtruth-tracker/image:i"}})
    ASSERT_TRUE(connect(from, to));
  PoseLog tracked("/test/tracked:i", port_options());
  PoseLog truth("/test/truth:i", port_options());
  ASSERT_TRUE(connect("/vtloc-gtruth-tracker/pose:o", "/test/tracked:i"));
  ASSERT_TRUE(connect("/vtloc-simulator/ground_truth:o", "/test/truth:i"));
  auto ctl = rpc_client("/vtloc-controller/rpc");
  auto tracker = rpc_client(kTracker);
  ctl->setTimeout(std::chrono::seconds(300));
  EXPECT_TRUE(wait_status(*tracker, "poses", 3));
  const vp::Bottle r = call(*ctl, "run translation");
  EXPECT_EQ(r.get(0).asString(), "ok") << r.toString();
  const vp::Bottle status = call(*tracker, "status");
  std::printf("tracker: %s\n", status.toString().c_str());

  const auto t = tracked.poses(), g = truth.poses();
  double sum_mm2 = 0, sum_deg2 = 0, first_x = 0, last_x = 0;
  int matched = 0;
  for (const auto& [time, pose] : t) {
    const auto it = g.find(time);
    if (it == g.end()) continue;
    const PoseError e = pose_error(pose, it->second);
    sum_mm2 += std::pow(1000 * e.translation_m, 2);
    sum_deg2 += std::pow(e.rotation_deg, 2);
    if (matched++ == 0) first_x = it->second.position.x();
    last_x = it->second.position.x();
  }
  ASSERT_GT(matched, 20) << t.size() << " tracked, " << g.size() << " truths";
  const double rms_mm = std::sqrt(sum_mm2 / matched), rms_deg = std::sqrt(sum_deg2 / matched);
  std::printf(
      "%d tracked poses over the push (the box moved %.0f mm in x): RMS %.2f mm, %.3f deg\n",
      matched, 1000 * std::abs(last_x - first_x), rms_mm, rms_deg);
  EXPECT_GT(std::abs(last_x - first_x), 0.05);  // the poses span the push
  EXPECT_LT(rms_mm, 1.5);
  EXPECT_LT(rms_deg, 0.5);
}

TEST_F(TrackerEnv, ImagesItCannotUseGiveNoPoseAndAReason) {
  ASSERT_NO_FATAL_FAILURE(start_tracker());
  auto tracker = rpc_client(kTracker);
  vp::BufferedPort<vp::ImageRgb> rgb_out;
  rgb_out.open("/test/rgb:o", port_options());
  vp::BufferedPort<vp::ImageFloat> float_out;
  float_out.open("/test/float:o", port_options());
  vp::BufferedPort<vp::Bottle> poses;
  poses.open("/test/poses:i", port_options());
  ASSERT_TRUE(connect("/test/rgb:o", "/vtloc-gtruth-tracker/image:i"));
  ASSERT_TRUE(connect("/test/float:o", "/vtloc-gtruth-tracker/image:i"));
  ASSERT_TRUE(connect("/vtloc-gtruth-tracker/pose:o", "/test/poses:i"));
  const auto state = [&] { return call(*tracker, "status").find("state").asString(); };

  // The wrong size.
  rgb_out.prepare() = vp::ImageRgb(320, 240, {128, 128, 128});
  rgb_out.write();
  ASSERT_TRUE(wait_status(*tracker, "ignored_images", 1));
  EXPECT_NE(state().find("640x480"), std::string::npos) << state();
  // A depth image: metres are not intensities.
  float_out.prepare() = vp::ImageFloat(640, 480, 0.5f);
  float_out.write();
  ASSERT_TRUE(wait_status(*tracker, "ignored_images", 2));
  EXPECT_NE(state().find("unreadable"), std::string::npos) << state();
  // No board in view.
  rgb_out.prepare() = vp::ImageRgb(640, 480, {128, 128, 128});
  rgb_out.write();
  ASSERT_TRUE(wait_status(*tracker, "no_board", 1));
  EXPECT_NE(state().find("board not seen"), std::string::npos) << state();
  EXPECT_EQ(poses.read(false), nullptr);

  // A board in view (the synthetic renderer's exact image) gives the object's pose with the
  // image's stamp, through the configured offset.
  vtloc::groundtruth::CameraModel camera;
  camera.fx = camera.fy = 0.5 * 480 / std::tan(M_PI / 6);
  camera.cx = 319.5, camera.cy = 239.5, camera.width = 640, camera.height = 480;
  camera.pose = vg::look_at({-0.06, -0.034, 0.33}, {-0.40, 0.0, -0.07});
  const vtloc::groundtruth::BoardSpec spec;
  const vg::Pose object = vg::Pose::from_euler_zyx({-0.40, 0.0, -0.0725}, 2.17, 0, 0);
  const vg::Vector3 box(0.24, 0.17, 0.055);
  const vg::Pose board = object * vtloc::groundtruth::sheet_to_object(spec, box).inverse();
  const auto grey = vtloc::groundtruth::render_board(spec, camera, board);
  vp::ImageRgb& image = rgb_out.prepare();
  image.resize(640, 480);
  for (std::size_t i = 0; i < image.pixels.size(); ++i)
    image.pixels[i] = {grey.pixels[i], grey.pixels[i], grey.pixels[i]};
  rgb_out.setEnvelope({42, 12.5});
  rgb_out.write();
  vp::Bottle* b = read_within(poses);
  ASSERT_NE(b, nullptr);
  vp::Stamp stamp;
  ASSERT_TRUE(poses.getEnvelope(stamp));
  EXPECT_EQ(stamp.seq, 42);
  EXPECT_DOUBLE_EQ(stamp.time, 12.5);
  const auto pose = pose7(*b);
  ASSERT_TRUE(pose);
  const PoseError e = pose_error(*pose, object);
  EXPECT_LT(e.translation_m, 0.0015);
  EXPECT_LT(e.rotation_deg, 0.5);

  // Stopped: read, not published.
  EXPECT_EQ(call(*tracker, "stop").get(0).asString(), "ok");
  rgb_out.prepare();
  rgb_out.write();
  ASSERT_TRUE(wait_status(*tracker, "stopped_images", 1));
  EXPECT_EQ(poses.read(false), nullptr);

  // RPC refusals.
  EXPECT_EQ(call(*tracker, "set-offset 1 2").get(0).asString(), "fail");
  EXPECT_EQ(call(*tracker, "set-offset a b c").get(0).asString(), "fail");
  EXPECT_EQ(call(*tracker, "snapshot ../outside.png").get(0).asString(), "fail");
  EXPECT_EQ(call(*tracker, "snapshot x.jpg").get(0).asString(), "fail");
  EXPECT_EQ(call(*tracker, "frobnicate").get(0).asString(), "fail");
  const vp::Bottle snap = call(*tracker, "snapshot board.png");
  ASSERT_EQ(snap.get(0).asString(), "ok") << snap.toString();
  EXPECT_TRUE(std::filesystem::exists(snap.get(1).asString()));
  EXPECT_EQ(call(*tracker, "status").find("running").asString(), "no");
}

}  // namespace
