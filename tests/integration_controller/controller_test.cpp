// vtloc-controller end to end: the thesis trials through the daemons (simulator = world and
// robot, localizer, controller) against the simulator's ground truth, and what the controller
// refuses or reports when a peer is missing or dies.
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <thread>

#include "../integration_modules/module_fixture.h"

using namespace vtloc::test;
using namespace std::chrono_literals;

namespace {

constexpr const char* kController = "/vtloc-controller/rpc";
constexpr const char* kLocalizer = "/vtloc-localizer/rpc";
constexpr const char* kSimulator = "/vtloc-simulator/rpc";

bool is_fail(const vp::Bottle& b) { return b.get(0).asString() == "fail"; }
std::string why(const vp::Bottle& b) { return b.get(1).asString(); }

class ControllerEnv : public ModuleEnv {
 protected:
  void start_simulator() {
    // Instrumented daemons compute several times slower: the world runs as much slower, so
    // that the filter gets as many steps per simulated second as in Release (the controller's
    // phases and the localizer's integration follow the robot's time stamps).
    const double factor = 1.0 / timeout_scale();
    sim_ = start({"vtloc-simulator", "--seed", "3", "--real_time_factor", std::to_string(factor)});
    ASSERT_TRUE(wait_registered(kSimulator));
  }
  void start_localizer() {
    loc_ = start({"vtloc-localizer"});
    ASSERT_TRUE(wait_registered(kLocalizer));
    ASSERT_TRUE(connect("/vtloc-simulator/cloud:o", "/vtloc-localizer/cloud:i"));
    ASSERT_TRUE(connect("/vtloc-simulator/contacts:o", "/vtloc-localizer/contacts:i"));
    ASSERT_TRUE(connect("/vtloc-simulator/velocity:o", "/vtloc-localizer/velocity:i"));
  }
  void start_controller() {
    ctl_ = start({"vtloc-controller"});
    ASSERT_TRUE(wait_registered(kController));
    ASSERT_TRUE(connect("/vtloc-simulator/right_hand/state:o", "/vtloc-controller/state:i"));
    ASSERT_TRUE(connect("/vtloc-controller/command:o", "/vtloc-simulator/right_hand/command:i"));
  }
  vg::Pose truth(vp::RpcClient& sim) {
    const vp::Bottle g = call(sim, "status").findGroup("ground_truth");
    EXPECT_EQ(g.size(), 8u) << g.toString();
    vg::Pose p;
    p.position = {g.get(1).asFloat64(), g.get(2).asFloat64(), g.get(3).asFloat64()};
    p.orientation = Eigen::Quaterniond(g.get(7).asFloat64(), g.get(4).asFloat64(),
                                       g.get(5).asFloat64(), g.get(6).asFloat64())
                        .normalized();
    return p;
  }
  /// `run SCENARIO` and the estimate's error to the ground truth once the hand has stopped.
  PoseError trial(const std::string& scenario, double min_object_motion) {
    start_simulator();
    start_localizer();
    start_controller();
    auto sim = rpc_client(kSimulator);
    auto loc = rpc_client(kLocalizer);
    auto ctl = rpc_client(kController);
    ctl->setTimeout(std::chrono::seconds(300));
    EXPECT_TRUE(wait_status(*ctl, "states", 10));
    EXPECT_TRUE(wait_status(*loc, "clouds", 1));
    const vg::Pose start = truth(*sim);
    const vp::Bottle r = call(*ctl, "run " + scenario);
    std::printf("run %s: %s\n", scenario.c_str(), r.toString().c_str());
    EXPECT_EQ(r.get(0).asString(), "ok") << r.toString();
    const vp::Bottle drag =
        r.get(r.size() - 1).asList() ? *r.get(r.size() - 1).asList() : vp::Bottle();
    EXPECT_GT(drag.find("steps").asInt64(), 50) << drag.toString();
    const vg::Pose end = truth(*sim);
    const double moved = vg::translation_error(end, start);
    const double turned = vg::rotation_angle_between(start.orientation, end.orientation);
    EXPECT_GT(std::max(moved, 0.3 * turned), min_object_motion);  // the object really moved
    const auto estimate = pose_from(call(*loc, "get-estimate"), 1);
    EXPECT_TRUE(estimate.has_value());
    if (!estimate) return {1.0, 180.0};
    const PoseError e = pose_error(*estimate, end);
    const vg::Vector3 off = estimate->position - end.position;
    std::printf("estimate - truth: %.1f %.1f %.1f mm\n", 1000 * off.x(), 1000 * off.y(),
                1000 * off.z());
    std::printf(
        "%s through the daemons: object moved %.1f mm, turned %.1f deg; estimate %.2f mm, "
        "%.2f deg off the ground truth\n",
        scenario.c_str(), 1000 * moved, turned * 180 / std::numbers::pi, 1000 * e.translation_m,
        e.rotation_deg);
    return e;
  }
  void TearDown() override {
    for (auto* p : {&ctl_, &loc_, &sim_}) {
      if (*p) {
        (*p)->signal(SIGTERM);
        (*p)->wait();
      }
    }
    ModuleEnv::TearDown();
  }
  std::unique_ptr<vtloc::test::ChildProcess> sim_, loc_, ctl_;
};

// Measured (seed 3, four runs): 2.9-5.0 mm, 1.3-3.4 deg after a 170 mm drag along the far face's
// normal (before
// the velocity messages were the encoders' finite differences and the push-aligned noise was
// the library's: 17.3 and 14.9 mm). The daemons are not deterministic (the localizer steps on
// whatever contacts and motion arrived in its wall-clock cycle), hence the margin.
TEST_F(ControllerEnv, TranslationTrialTracksTheGroundTruth) {
  const PoseError e = trial("translation", 0.08);
  EXPECT_LT(e.translation_m, 0.012);
  EXPECT_LT(e.rotation_deg, 5.0);
}

// Measured (seed 3, four runs): 4.2-20.6 mm, 2.5-4.4 deg at the end (before the hand's rotation
// reached the localizer: 79 mm); the in-process rotation of the same seed: 4.95 mm RMSE, 3.1 mm
// at its end. One trial's end error spreads widely (the rotation observes the box's position
// weakly); the suite's rotation accuracy is measured over 10 trials (README, --through-modules).
TEST_F(ControllerEnv, RotationTrialTracksTheGroundTruth) {
  const PoseError e = trial("rotation", 0.02);
  EXPECT_LT(e.translation_m, 0.030);
  EXPECT_LT(e.rotation_deg, 8.0);
}

// Commands out of order or without their peers are refused with the reason; nothing is [ok].
TEST_F(ControllerEnv, RefusesWhatItCannotDoAndSaysWhy) {
  ASSERT_NO_FATAL_FAILURE(start_simulator());
  ASSERT_NO_FATAL_FAILURE(start_controller());
  auto ctl = rpc_client(kController);
  ASSERT_TRUE(wait_status(*ctl, "states", 5));
  vp::Bottle r = call(*ctl, "push");
  ASSERT_TRUE(is_fail(r)) << r.toString();
  EXPECT_NE(why(r).find("approach"), std::string::npos) << r.toString();
  r = call(*ctl, "rotate");
  ASSERT_TRUE(is_fail(r)) << r.toString();
  EXPECT_NE(why(r).find("approach"), std::string::npos) << r.toString();
  r = call(*ctl, "frobnicate");
  ASSERT_TRUE(is_fail(r)) << r.toString();
  r = call(*ctl, "run sideways");
  ASSERT_TRUE(is_fail(r)) << r.toString();
  r = call(*ctl, "run translation sideways");  // only `corrected` may follow the scenario
  ASSERT_TRUE(is_fail(r)) << r.toString();
  EXPECT_NE(why(r).find("usage: run translation|rotation [corrected]"), std::string::npos)
      << r.toString();
  // No localizer: the estimate an approach needs cannot be had.
  for (const char* c : {"approach", "approach-corner", "localize", "run translation"}) {
    r = call(*ctl, c);
    ASSERT_TRUE(is_fail(r)) << c << ": " << r.toString();
    EXPECT_NE(why(r).find("localizer not reachable"), std::string::npos)
        << c << ": " << r.toString();
  }
  // A localizer whose estimate lies off the table (the box was pushed off): the approach is
  // refused before the hand moves.
  {
    vp::RpcServer fake;
    fake.setHandler([](const vp::Bottle& request, vp::Bottle& reply) {
      reply = vp::Bottle::fromString(request.get(0).asString() == "get-estimate"
                                         ? "[ok] 0.2 0.0 -0.5 0 0 0 1 0 0 0 7"
                                         : "[fail] \"not in this test\"");
    });
    fake.open(kLocalizer, port_options());
    r = call(*ctl, "approach");
    ASSERT_TRUE(is_fail(r)) << r.toString();
    EXPECT_NE(why(r).find("approach refused: the object is at (0.200 0.000 -0.500), outside "
                          "the workspace"),
              std::string::npos)
        << r.toString();
  }
  r = call(*ctl, "status");
  EXPECT_EQ(r.get(0).asString(), "ok") << r.toString();
  EXPECT_EQ(r.find("busy").asString(), "none") << r.toString();
  EXPECT_EQ(r.find("approach_done").asInt64(), 0) << r.toString();
  // A malformed state is counted and ignored; the controller keeps answering.
  vp::Port bad;
  bad.open("/test/bad-state:o", port_options());
  ASSERT_TRUE(connect("/test/bad-state:o", "/vtloc-controller/state:i"));
  bad.setEnvelope(vp::Stamp{1, 1e6});
  // state:i keeps only the newest message and the simulator's states arrive at 100 Hz: a bad
  // one can be replaced before the controller reads it, so it is sent until one is counted.
  bool counted = false;
  for (int i = 0; i < vtloc::test::scaled_attempts(200) && !counted; ++i) {
    ASSERT_TRUE(bad.write(vp::Bottle::fromString("(wrist 1 2 3)")));
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    counted = call(*ctl, "status").find("ignored_states").asInt64() >= 1;
  }
  ASSERT_TRUE(counted);
  EXPECT_EQ(call(*ctl, "home").get(0).asString(), "ok");
}

// The localizer killed while the hand pushes: the controller stops the hand and says so.
TEST_F(ControllerEnv, LocalizerKilledDuringAPushStopsTheHand) {
  ASSERT_NO_FATAL_FAILURE(start_simulator());
  ASSERT_NO_FATAL_FAILURE(start_localizer());
  ASSERT_NO_FATAL_FAILURE(start_controller());
  auto ctl = rpc_client(kController);
  auto loc = rpc_client(kLocalizer);
  ctl->setTimeout(std::chrono::seconds(300));
  ASSERT_TRUE(wait_status(*ctl, "states", 10));
  ASSERT_TRUE(wait_status(*loc, "clouds", 1));
  ASSERT_EQ(call(*ctl, "localize").get(0).asString(), "ok");
  const vp::Bottle a = call(*ctl, "approach");
  ASSERT_EQ(a.get(0).asString(), "ok") << a.toString();
  vp::Bottle pushed;
  std::thread push([&] { pushed = call(*ctl, "push"); });
  auto watcher = rpc_client(kController);
  for (int i = 0;
       i < scaled_attempts(400) && call(*watcher, "status").find("phase").asString() != "push"; ++i)
    std::this_thread::sleep_for(10ms);
  loc_->signal(SIGKILL);
  loc_->wait();
  loc_.reset();
  push.join();
  ASSERT_TRUE(is_fail(pushed)) << pushed.toString();
  EXPECT_NE(why(pushed).find("localizer gone"), std::string::npos) << pushed.toString();
  const vp::Bottle s = call(*watcher, "status");
  EXPECT_EQ(s.find("phase").asString(), "idle") << s.toString();
  EXPECT_EQ(s.find("busy").asString(), "none") << s.toString();
}

// app/vtloc-thesis.xml under vtloc-manager: every module up, the robot and localizer
// connections made, the controller's `localize` (through the localizer) within 1 cm / 5 deg
// of the simulator's ground truth, and the board tracker publishing from the camera's images.
TEST_F(ControllerEnv, TheThesisApplicationRunsUnderTheManager) {
  const char* source_dir = std::getenv("VTLOC_SOURCE_DIR");
  ASSERT_NE(source_dir, nullptr);
  const std::filesystem::path app = std::filesystem::path(source_dir) / "app" / "vtloc-thesis.xml";
  auto m = start({"vtloc-manager", "--application", app.string(), "--run", "--connect",
                  "--stop-after", "200"});
  for (const char* port :
       {kSimulator, kLocalizer, kController, "/vtloc-viewer/rpc", "/vtloc-gtruth-tracker/rpc"})
    ASSERT_TRUE(wait_registered(port)) << port;
  ASSERT_TRUE(
      wait_connected(addr_, "/vtloc-simulator/right_hand/state:o", "/vtloc-controller/state:i"));
  ASSERT_TRUE(wait_connected(addr_, "/vtloc-controller/command:o",
                             "/vtloc-simulator/right_hand/command:i"));
  ASSERT_TRUE(wait_connected(addr_, "/vtloc-simulator/velocity:o", "/vtloc-localizer/velocity:i"));
  ASSERT_TRUE(wait_connected(addr_, "/vtloc-simulator/cloud:o", "/vtloc-localizer/cloud:i"));
  ASSERT_TRUE(
      wait_connected(addr_, "/vtloc-simulator/camera/rgb:o", "/vtloc-gtruth-tracker/image:i"));
  auto sim = rpc_client(kSimulator);
  auto loc = rpc_client(kLocalizer);
  auto ctl = rpc_client(kController);
  ASSERT_TRUE(wait_status(*ctl, "states", 10));
  ASSERT_TRUE(wait_status(*loc, "clouds", 1));
  const vp::Bottle r = call(*ctl, "localize");
  ASSERT_EQ(r.get(0).asString(), "ok") << r.toString();
  const vp::Bottle g = r.findGroup("estimate");
  ASSERT_EQ(g.size(), 8u) << r.toString();
  vg::Pose estimate;
  estimate.position = {g.get(1).asFloat64(), g.get(2).asFloat64(), g.get(3).asFloat64()};
  estimate.orientation = Eigen::Quaterniond(g.get(7).asFloat64(), g.get(4).asFloat64(),
                                            g.get(5).asFloat64(), g.get(6).asFloat64())
                             .normalized();
  const PoseError e = pose_error(estimate, truth(*sim));
  std::printf("thesis application: localize %.2f mm, %.2f deg\n", 1000 * e.translation_m,
              e.rotation_deg);
  EXPECT_LT(e.translation_m, 0.01);
  EXPECT_LT(e.rotation_deg, 5.0);
  // The board tracker follows the simulator's camera.
  auto tracker = rpc_client("/vtloc-gtruth-tracker/rpc");
  EXPECT_TRUE(wait_status(*tracker, "poses", 1)) << call(*tracker, "status").toString();
  m->signal(SIGINT);
  EXPECT_EQ(m->wait(), 0);
  EXPECT_TRUE(wait_unregistered(kController));
}

}  // namespace
