// A simulated session recorded by vtloc-recorder (clouds, contacts, velocity, ground truth, the
// camera's colour and depth images) and replayed by vtloc-player into a fresh localizer: the
// fresh localizer's visual localisation equals the live one's, number for number (the clouds
// arrive in the same order and the recorded text keeps every bit of the float coordinates),
// and the images and the ground truth come back on their recorded ports.
#include <gtest/gtest.h>

#include <csignal>

#include "../integration_ports/rpc_env.h"
#include "vtloc/ports/buffered_port.h"
#include "vtloc/ports/image.h"

namespace vtloc::test {

namespace vp = vtloc::ports;

class ReplayEnv : public RpcEnv {
 protected:
  void TearDown() override {
    for (auto* p : {&player_, &recorder_, &live_, &fresh_, &sim_}) {
      if (*p) {
        (*p)->signal(SIGTERM);
        (*p)->wait();
      }
    }
    RpcEnv::TearDown();
  }
  // The pose in a localize reply: [ok] x y z qx qy qz qw ...
  static std::vector<double> pose_of(const vp::Bottle& reply) {
    std::vector<double> pose;
    for (std::size_t i = 1; i <= 7 && i < reply.size(); ++i)
      pose.push_back(reply.get(i).asFloat64());
    return pose;
  }
  std::unique_ptr<ChildProcess> sim_, live_, fresh_, recorder_, player_;
};

TEST_F(ReplayEnv, AReplayedSessionLocalisesAsTheLiveOne) {
  sim_ = start({"vtloc-simulator", "--seed", "3", "--rgb::enabled", "true", "--rgb::width", "160",
                "--rgb::height", "120", "--rgb::period", "0.5"});
  ASSERT_TRUE(wait_registered("/vtloc-simulator/rpc"));
  live_ = start({"vtloc-localizer"});
  ASSERT_TRUE(wait_registered("/vtloc-localizer/rpc"));
  const auto session = home_ / "rec";
  recorder_ = start({"vtloc-recorder", "--output_dir", session.string(), "--session", "trial",
                     "--point_cloud_ports", "/vtloc-simulator/cloud:o", "--ports",
                     "/vtloc-simulator/contacts:o /vtloc-simulator/velocity:o "
                     "/vtloc-simulator/ground_truth:o",
                     "--image_ports", "/vtloc-simulator/camera/rgb:o", "--depth_ports",
                     "/vtloc-simulator/camera/depth:o", "--connect_period", "0.1"});
  ASSERT_TRUE(wait_registered("/vtloc-recorder/rpc"));
  ASSERT_TRUE(wait_connected(addr_, "/vtloc-simulator/cloud:o",
                             "/vtloc-recorder/vtloc-simulator/cloud:o:i"));
  for (const char* in : {"cloud", "contacts", "velocity"})
    ASSERT_TRUE(connect(std::string("/vtloc-simulator/") + in + ":o",
                        std::string("/vtloc-localizer/") + in + ":i"));
  auto live = rpc_client("/vtloc-localizer/rpc");
  auto recorder = rpc_client("/vtloc-recorder/rpc");
  ASSERT_TRUE(wait_status(*live, "clouds", 6));
  // The session ends with the simulator: both got every cloud it sent after they connected.
  sim_->signal(SIGTERM);
  sim_->wait();
  sim_.reset();
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const vp::Bottle stopped = call(*recorder, "stop");
  ASSERT_EQ(stopped.get(0).asString(), "ok") << stopped.toString();
  const vp::Bottle live_estimate = call(*live, "localize");
  ASSERT_EQ(live_estimate.get(0).asString(), "ok") << live_estimate.toString();

  fresh_ = start({"vtloc-localizer", "--name", "/fresh"});
  ASSERT_TRUE(wait_registered("/fresh/rpc"));
  player_ = start({"vtloc-player", "--dir", (session / "trial").string(), "--prefix", "/replay"});
  ASSERT_TRUE(wait_registered("/vtloc-player/rpc"));
  for (const char* in : {"cloud", "contacts", "velocity"})
    ASSERT_TRUE(connect(std::string("/replay/vtloc-simulator/") + in + ":o",
                        std::string("/fresh/") + in + ":i"));
  vp::BufferedPort<vp::ImageRgb> images;
  vp::BufferedPort<vp::ImageFloat> depths;
  vp::BufferedPort<vp::Bottle> truths;
  images.open("/test/rgb:i", port_options());
  depths.open("/test/depth:i", port_options());
  truths.open("/test/truth:i", port_options());
  ASSERT_TRUE(connect("/replay/vtloc-simulator/camera/rgb:o", "/test/rgb:i"));
  ASSERT_TRUE(connect("/replay/vtloc-simulator/camera/depth:o", "/test/depth:i"));
  ASSERT_TRUE(connect("/replay/vtloc-simulator/ground_truth:o", "/test/truth:i"));
  auto player = rpc_client("/vtloc-player/rpc");
  EXPECT_EQ(call(*player, "speed 4").get(0).asString(), "ok");
  EXPECT_EQ(call(*player, "play").get(0).asString(), "ok");
  const vp::ImageRgb* image = images.read(true);
  ASSERT_NE(image, nullptr);
  EXPECT_EQ(image->width, 160);
  const vp::ImageFloat* depth = depths.read(true);
  ASSERT_NE(depth, nullptr);
  EXPECT_EQ(depth->height, 120);
  const vp::Bottle* truth = truths.read(true);
  ASSERT_NE(truth, nullptr);
  EXPECT_EQ(truth->size(), 7u);
  for (int i = 0; i < scaled_attempts(800); ++i) {
    if (call(*player, "status").find("state").asString() == "stopped") break;
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
  }
  auto fresh = rpc_client("/fresh/rpc");
  EXPECT_GE(call(*fresh, "status").find("clouds").asInt64(), 6);
  const vp::Bottle replayed_estimate = call(*fresh, "localize");
  ASSERT_EQ(replayed_estimate.get(0).asString(), "ok") << replayed_estimate.toString();
  std::printf("live: %s\nreplayed: %s\n", live_estimate.toString().c_str(),
              replayed_estimate.toString().c_str());
  EXPECT_EQ(pose_of(replayed_estimate), pose_of(live_estimate));
  EXPECT_EQ(replayed_estimate.find("points").asInt64(), live_estimate.find("points").asInt64());
}

}  // namespace vtloc::test
