// vtloc-simulator end to end: started with vtloc-server in a private YARP environment, its
// clouds (read with the ports library) lie on the object at the published ground-truth pose
// within the configured noise, the ground truth is the thesis scene (box resting on the shelf at
// yaw 2.17 rad, spec §8), the RPC answers, and a wrong configuration key stops it with one line.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <thread>

#include "../support/child_process.h"
#include "tool_runner.h"
#include "vtloc/geometry/exact_backend.h"
#include "vtloc/geometry/metrics.h"
#include "vtloc/geometry/object_library.h"
#include "vtloc/ports/admin_client.h"
#include "vtloc/ports/buffered_port.h"
#include "vtloc/ports/image.h"
#include "vtloc/ports/name_client.h"
#include "vtloc/ports/point_cloud.h"
#include "vtloc/ports/rpc.h"

namespace vtloc::test {
namespace {

using geometry::Pose;
using geometry::Vector3;
using Clock = std::chrono::steady_clock;

class SimulatorTest : public ::testing::Test {
 public:
  void SetUp() override {
    ::setenv("YARP_CONFIG_HOME", dir_.path().c_str(), 1);
    ::setenv("VTLOC_PORTS_LOG", "warn", 1);
    ::unsetenv("YARP_NAMESPACE");
    server_ = std::make_unique<ChildProcess>(
        std::vector<std::string>{tool_path("vtloc-server").string(), "--socket", "0", "--write",
                                 "--json"},
        daemon_options("server.err"));
    const auto j = nlohmann::json::parse(server_->read_line());
    addr_ = {j.at("host").get<std::string>(), j.at("port").get<int>(), "yarp"};
    options_.name_server = addr_;
  }
  void TearDown() override {
    server_->signal(SIGTERM);
    server_->wait(20000);
  }
  void start_simulator(std::vector<std::string> args) {
    args.insert(args.begin(), tool_path("vtloc-simulator").string());
    sim_ = std::make_unique<ChildProcess>(args, daemon_options("simulator.err"));
    ports::NameClient nc(addr_);
    for (int i = 0; i < 800 && !nc.query("/vtloc-simulator/rpc"); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(25));
    ASSERT_TRUE(nc.query("/vtloc-simulator/rpc")) << slurp(dir_.file("simulator.err"));
  }
  void connect(const std::string& from, const std::string& to) {
    const auto r = ports::connect_ports(ports::NameClient(addr_), from, to);
    ASSERT_TRUE(r.ok) << from << " -> " << to << ": " << r.message;
  }
  ChildOptions daemon_options(const std::string& stderr_name) {
    ChildOptions o;
    o.stderr_path = dir_.file(stderr_name);
    o.pipe_stdin = false;
    return o;
  }
  ports::Bottle rpc(ports::RpcClient& client, const std::string& text) {
    ports::Bottle reply;
    std::string why;
    EXPECT_TRUE(client.write(ports::Bottle(text), reply, &why)) << text << ": " << why;
    return reply;
  }

  ScratchDir dir_{"simulator-" +
                  std::string(::testing::UnitTest::GetInstance()->current_test_info()->name())};
  std::unique_ptr<ChildProcess> server_, sim_;
  ports::NameServerAddress addr_;
  ports::PortOptions options_;
};

struct StampedPose {
  double time;
  Pose pose;
};

// Reads clouds and ground truth from a running simulator whose clouds have noise `sigma` and
// (if > 0) exactly `points` points, and checks them against each other and the thesis scene.
void check_clouds(SimulatorTest& env, double sigma, std::size_t points) {
  ports::BufferedPort<ports::PointCloudXYZ> clouds;
  ports::BufferedPort<ports::Bottle> truths;
  clouds.setStrict();
  truths.setStrict();
  clouds.open("/qa/cloud:i", env.options_);
  truths.open("/qa/ground_truth:i", env.options_);
  ASSERT_NO_FATAL_FAILURE(env.connect("/vtloc-simulator/cloud:o", "/qa/cloud:i"));
  ASSERT_NO_FATAL_FAILURE(env.connect("/vtloc-simulator/ground_truth:o", "/qa/ground_truth:i"));

  std::vector<std::pair<double, std::vector<Vector3>>> got_clouds;
  std::vector<StampedPose> got_truths;
  const auto deadline = Clock::now() + std::chrono::seconds(30);
  // Clouds covered by ground-truth messages (the two connections start at different times).
  auto covered = [&] {
    std::size_t k = 0;
    for (const auto& c : got_clouds)
      k += !got_truths.empty() && c.first >= got_truths.front().time &&
           c.first <= got_truths.back().time;
    return k;
  };
  while (covered() < 4 && Clock::now() < deadline) {
    while (auto* b = truths.read(false)) {
      ports::Stamp s;
      ASSERT_TRUE(truths.getEnvelope(s));
      ASSERT_EQ(b->size(), 7u) << b->toString();
      StampedPose p{s.time, {}};
      p.pose.position = {b->get(0).asFloat64(), b->get(1).asFloat64(), b->get(2).asFloat64()};
      p.pose.orientation = Eigen::Quaterniond(b->get(6).asFloat64(), b->get(3).asFloat64(),
                                              b->get(4).asFloat64(), b->get(5).asFloat64());
      EXPECT_NEAR(p.pose.orientation.norm(), 1.0, 1e-9);
      got_truths.push_back(p);
    }
    while (auto* c = clouds.read(false)) {
      ports::Stamp s;
      ASSERT_TRUE(clouds.getEnvelope(s));
      EXPECT_EQ(c->width * c->height, static_cast<int>(c->points.size()));
      std::vector<Vector3> pts;
      for (const auto& p : c->points) pts.emplace_back(p.x, p.y, p.z);
      got_clouds.emplace_back(s.time, std::move(pts));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_GE(covered(), 4u) << slurp(env.dir_.file("simulator.err"));

  const auto mesh = geometry::make_preset("thesis_box");
  geometry::ExactBackend exact(mesh);
  // Thesis scene (spec §8.1, root frame): shelf top 0.50 m in the world, root at 0.6 m, so the
  // 0.055 m box rests with its centre at z = -0.0725, yaw 2.17 rad, about 0.40 m in front.
  const Pose thesis = Pose::from_euler_zyx({-0.40, 0.0, -0.0725}, 2.17, 0, 0);
  double sum_sq = 0.0, worst = 0.0;
  std::size_t n = 0;
  for (const auto& [t, pts] : got_clouds) {
    if (points > 0) {
      EXPECT_EQ(pts.size(), points) << "cloud at t=" << t;
    }
    EXPECT_GE(pts.size(), 50u) << "cloud at t=" << t;
    // The ground truth of the same tick (or, if a message was dropped, the nearest one).
    const StampedPose* best = &got_truths.front();
    for (const auto& g : got_truths)
      if (std::abs(g.time - t) < std::abs(best->time - t)) best = &g;
    if (std::abs(best->time - t) > 0.011) continue;  // none close enough to compare with
    EXPECT_NEAR(best->pose.position.z(), thesis.position.z(), 0.002);
    EXPECT_LT((best->pose.position - thesis.position).head<2>().norm(), 0.01);
    EXPECT_LT(geometry::symmetric_rotation_error(best->pose, thesis, geometry::box_symmetries()),
              std::numbers::pi / 180);
    for (const auto& p : pts) {
      const double d2 = exact.closest(best->pose.inverse_transform(p)).squared_distance;
      sum_sq += d2;
      worst = std::max(worst, std::sqrt(d2));
      ++n;
    }
  }
  std::ostringstream times;
  for (const auto& c : got_clouds) times << " " << c.first;
  times << "; ground truth " << got_truths.size() << " messages, t=" << got_truths.front().time
        << " .. " << got_truths.back().time;
  ASSERT_GE(n, 150u) << "too few clouds with a ground truth of the same time: clouds at"
                     << times.str();
  const double rms = std::sqrt(sum_sq / static_cast<double>(n));
  EXPECT_LT(worst, 5.5 * sigma);
  EXPECT_GT(rms, 0.75 * sigma);  // the noise is there ...
  EXPECT_LT(rms, 1.15 * sigma);  // ... and nothing else
  // Clouds come every 0.5 s of simulated time.
  ASSERT_GE(got_clouds.size(), 4u);
  for (std::size_t i = 1; i < got_clouds.size(); ++i)
    EXPECT_NEAR(got_clouds[i].first - got_clouds[i - 1].first, 0.5, 0.011);
}

TEST_F(SimulatorTest, ThesisCloudsLieOnTheObjectAtTheGroundTruthPose) {
  ASSERT_NO_FATAL_FAILURE(start_simulator({"--real_time_factor", "4", "--seed", "7",
                                           "--cloud::noise", "0.003", "--cloud::points", "100"}));
  check_clouds(*this, 0.003, 100);
}

TEST_F(SimulatorTest, CameraCloudsLieOnTheObjectAtTheGroundTruthPose) {
  ASSERT_NO_FATAL_FAILURE(start_simulator({"--real_time_factor", "4", "--seed", "8",
                                           "--cloud::mode", "camera", "--camera::noise", "0.002"}));
  check_clouds(*this, 0.002, 0);
}

// Reads the waiting Bottles of a strict port, again for up to `seconds` until `enough()`.
template <class Stop>
void drain(ports::BufferedPort<ports::Bottle>& port,
           std::vector<std::pair<double, ports::Bottle>>& out, double seconds, Stop enough) {
  const auto deadline = Clock::now() + std::chrono::duration<double>(seconds);
  for (;;) {
    while (auto* b = port.read(false)) {
      ports::Stamp s;
      port.getEnvelope(s);
      out.emplace_back(s.time, *b);
    }
    if (enough() || Clock::now() >= deadline) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

Pose pose_of(const ports::Bottle& b) {
  Pose p;
  p.position = {b.get(0).asFloat64(), b.get(1).asFloat64(), b.get(2).asFloat64()};
  p.orientation = Eigen::Quaterniond(b.get(6).asFloat64(), b.get(3).asFloat64(),
                                     b.get(4).asFloat64(), b.get(5).asFloat64());
  return p;
}

// The robot behind its ports: a wrist pose command is followed (the state's wrist, read from the
// encoders with the configured yaw offset, reaches the target given in encoder coordinates),
// every state carries the simulated time as its Stamp, velocity:o is the motion of that state
// (wrist velocity, angular velocity, wrist as pivot), and a malformed command is counted and
// ignored without stopping the robot.
TEST_F(SimulatorTest, RobotPortsFollowCommandsAndReportEncoderState) {
  ASSERT_NO_FATAL_FAILURE(start_simulator(
      {"--real_time_factor", "1", "--cloud::mode", "off", "--robot::yaw_offset_deg", "5"}));
  ports::BufferedPort<ports::Bottle> state, truths;
  ports::BufferedPort<ports::Vector> velocity;
  ports::BufferedPort<ports::Bottle> command;
  state.open("/qa/state:i", options_);
  velocity.open("/qa/velocity:i", options_);
  truths.open("/qa/ground_truth:i", options_);
  command.open("/qa/command:o", options_);
  ASSERT_NO_FATAL_FAILURE(connect("/vtloc-simulator/right_hand/state:o", "/qa/state:i"));
  ASSERT_NO_FATAL_FAILURE(connect("/vtloc-simulator/velocity:o", "/qa/velocity:i"));
  ASSERT_NO_FATAL_FAILURE(connect("/vtloc-simulator/ground_truth:o", "/qa/ground_truth:i"));
  ASSERT_NO_FATAL_FAILURE(connect("/qa/command:o", "/vtloc-simulator/right_hand/command:i"));
  ports::RpcClient client;
  client.open("/qa/rpc", options_);
  client.setTimeout(std::chrono::milliseconds(10000));
  ASSERT_TRUE(client.connect("/vtloc-simulator/rpc"));

  auto read_state = [&](double* stamp_time) {
    ports::Bottle* b = state.read(true);
    EXPECT_NE(b, nullptr);
    ports::Stamp s;
    EXPECT_TRUE(state.getEnvelope(s));
    *stamp_time = s.time;
    return *b;
  };
  auto numbers = [](const ports::Bottle& b, const char* key) {
    const ports::Bottle g = b.findGroup(key);
    std::vector<double> v;
    for (std::size_t i = 1; i < g.size(); ++i) v.push_back(g.get(i).asFloat64());
    return v;
  };
  double t0 = 0.0;
  const ports::Bottle first = read_state(&t0);
  const auto w0 = numbers(first, "wrist");
  ASSERT_EQ(w0.size(), 7u) << first.toString();
  ASSERT_EQ(numbers(first, "velocity").size(), 6u) << first.toString();
  ASSERT_EQ(numbers(first, "fingers").size(), 8u) << first.toString();
  ASSERT_EQ(numbers(first, "touch").size(), 4u) << first.toString();
  // The thesis home: wrist at (-0.25, 0.27, 0.11), true yaw 0; the encoders read yaw 5 degrees.
  const double offset = 5.0 * std::numbers::pi / 180.0;
  EXPECT_NEAR(w0[0], -0.25, 0.005);
  EXPECT_NEAR(w0[1], 0.27, 0.005);
  EXPECT_NEAR(w0[2], 0.11, 0.005);
  EXPECT_NEAR(2.0 * std::atan2(w0[5], w0[6]), offset, 0.01);

  // Wrist 5 cm towards the robot and 3 cm up, fingers as they are, yaw (encoders) 5 degrees.
  const Vector3 target(w0[0] + 0.05, w0[1], w0[2] + 0.03);
  ports::Bottle& c = command.prepare();
  c = ports::Bottle("(wrist " + std::to_string(target.x()) + " " + std::to_string(target.y()) +
                    " " + std::to_string(target.z()) + " 0 0 " +
                    std::to_string(std::sin(offset / 2)) + " " +
                    std::to_string(std::cos(offset / 2)) + ")");
  command.write();
  command.waitForWrite();
  double last_t = t0, t = 0.0;
  ports::Bottle s;
  for (int k = 0; k < 300; ++k) {  // 3 s of simulated time
    s = read_state(&t);
    EXPECT_GE(t, last_t);
    last_t = t;
  }
  const auto w = numbers(s, "wrist");
  ASSERT_EQ(w.size(), 7u);
  EXPECT_NEAR(w[0], target.x(), 0.002) << s.toString();
  EXPECT_NEAR(w[1], target.y(), 0.002) << s.toString();
  EXPECT_NEAR(w[2], target.z(), 0.002) << s.toString();
  EXPECT_NEAR(2.0 * std::atan2(w[5], w[6]), offset, 0.005) << s.toString();
  EXPECT_GT(t - t0, 2.5);  // Stamps in simulated time: 300 states of 0.01 s
  const auto status = rpc(client, "status");
  EXPECT_NEAR(status.findGroup("time").get(1).asFloat64(), t, 0.5) << status.toString();

  // velocity:o: 9 numbers, the pivot at the state's wrist, still hand: zero velocity.
  ports::Vector* v = nullptr;
  for (int k = 0; k < 50 && (v = velocity.read(true)) == nullptr; ++k) {
  }
  ASSERT_NE(v, nullptr);
  ASSERT_EQ(v->values.size(), 9u);
  EXPECT_NEAR(std::hypot(v->values[0], v->values[1], v->values[2]), 0.0, 0.005);
  EXPECT_NEAR(v->values[6], target.x(), 0.003);
  EXPECT_NEAR(v->values[8], target.z(), 0.003);

  // A malformed command is ignored: the wrist stays where it was sent.
  command.prepare() = ports::Bottle("(wrist 1 2 3)");
  command.write();
  command.waitForWrite();
  for (int k = 0; k < 50; ++k) s = read_state(&t);
  EXPECT_NEAR(numbers(s, "wrist")[0], target.x(), 0.002);
  for (int i = 0;
       i < 100 && rpc(client, "status").findGroup("ignored_commands").get(1).asInt64() < 1; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_EQ(rpc(client, "status").findGroup("ignored_commands").get(1).asInt64(), 1);
  EXPECT_EQ(rpc(client, "status").findGroup("commands").get(1).asInt64(), 1);
}

// The two daemons together, as in the thesis set-up: the simulator's thesis clouds feed
// vtloc-localizer, whose `localize` answer is within 1 cm / 5 degrees (box symmetries) of the
// simulator's ground truth.
TEST_F(SimulatorTest, LocalizerOnSimulatedCloudsFindsTheGroundTruth) {
  ASSERT_NO_FATAL_FAILURE(start_simulator({"--real_time_factor", "4", "--seed", "3"}));
  ChildProcess localizer({tool_path("vtloc-localizer").string()}, daemon_options("localizer.err"));
  ports::NameClient nc(addr_);
  for (int i = 0; i < 1200 && !nc.query("/vtloc-localizer/rpc"); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
  ASSERT_TRUE(nc.query("/vtloc-localizer/rpc")) << slurp(dir_.file("localizer.err"));
  ASSERT_NO_FATAL_FAILURE(connect("/vtloc-simulator/cloud:o", "/vtloc-localizer/cloud:i"));
  std::this_thread::sleep_for(std::chrono::milliseconds(800));  // a few clouds (0.125 s apart)

  ports::RpcClient loc, sim;
  loc.open("/qa/localizer-rpc", options_);
  sim.open("/qa/simulator-rpc", options_);
  loc.setTimeout(std::chrono::milliseconds(120000));
  sim.setTimeout(std::chrono::milliseconds(10000));
  ASSERT_TRUE(loc.connect("/vtloc-localizer/rpc"));
  ASSERT_TRUE(sim.connect("/vtloc-simulator/rpc"));
  const auto r = rpc(loc, "localize");
  ASSERT_GE(r.size(), 8u) << r.toString() << slurp(dir_.file("localizer.err"));
  ASSERT_EQ(r.get(0).asString(), "ok") << r.toString();
  ports::Bottle values;
  for (std::size_t i = 1; i < 8; ++i) values.addFloat64(r.get(i).asFloat64());
  Pose estimate = pose_of(values);
  estimate.orientation.normalize();
  const auto g = rpc(sim, "status").findGroup("ground_truth");
  ASSERT_EQ(g.size(), 8u) << g.toString();
  const Pose truth = pose_of(g.tail());
  EXPECT_LT(geometry::translation_error(estimate, truth), 0.01);
  EXPECT_LT(geometry::symmetric_rotation_error(estimate, truth, geometry::box_symmetries()),
            5 * std::numbers::pi / 180)
      << r.toString() << " vs " << g.toString();
  localizer.signal(SIGTERM);
  EXPECT_EQ(localizer.wait(20000), 0) << slurp(dir_.file("localizer.err"));
}

TEST_F(SimulatorTest, RpcAnswersAndQuitStops) {
  ASSERT_NO_FATAL_FAILURE(start_simulator({"--real_time_factor", "0", "--cloud::mode", "off"}));
  ports::RpcClient client;
  client.open("/qa/rpc", options_);
  client.setTimeout(std::chrono::milliseconds(10000));
  ASSERT_TRUE(client.connect("/vtloc-simulator/rpc"));

  EXPECT_GT(rpc(client, "help").size(), 3u);
  auto status = rpc(client, "status");
  ASSERT_GT(status.size(), 0u);
  EXPECT_EQ(status.get(0).asString(), "ok") << status.toString();
  EXPECT_EQ(status.find("object_on_table").asString(), "yes") << status.toString();
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const double t1 = rpc(client, "status").findGroup("time").get(1).asFloat64();
  EXPECT_GT(t1, 0.0);

  // The phases left the simulator for vtloc-controller.
  for (const char* bad : {"frobnicate", "phase approach", "set-estimate 1 2 3"}) {
    const auto r = rpc(client, bad);
    ASSERT_GE(r.size(), 2u) << bad;
    EXPECT_EQ(r.get(0).asString(), "fail") << bad << " -> " << r.toString();
    EXPECT_FALSE(r.get(1).asString().empty()) << bad;
  }
  // Simulated time never goes back unless reset restarts it. Let it run on for another second
  // of wall time (as fast as possible), then the reset and the status that follows it (a few
  // milliseconds) must find it below where it was: a reset that does nothing leaves it above.
  std::this_thread::sleep_for(std::chrono::milliseconds(1000));
  const double before_reset = rpc(client, "status").findGroup("time").get(1).asFloat64();
  EXPECT_GT(before_reset, t1);
  EXPECT_EQ(rpc(client, "reset").get(0).asString(), "ok");
  const double t2 = rpc(client, "status").findGroup("time").get(1).asFloat64();
  EXPECT_LT(t2, before_reset) << "time did not restart (before reset " << before_reset << " s)";
  rpc(client, "quit");
  EXPECT_EQ(sim_->wait(20000), 0) << slurp(dir_.file("simulator.err"));
}

TEST(SimulatorConfig, WrongKeyInTheFileIsOneLineErrorAndNonZeroExit) {
  ScratchDir dir("simulator-config");
  dir.write("sim.ini", "object thesis_box\nsedd 3\n");
  const auto r = run_tool("vtloc-simulator", {"--from", dir.file("sim.ini")}, dir.path(), 30.0);
  ASSERT_FALSE(r.signaled);
  EXPECT_EQ(r.exit_code, 1);
  const auto lines = r.err_lines();
  ASSERT_EQ(lines.size(), 1u) << r.err;
  EXPECT_NE(lines[0].find("sedd"), std::string::npos) << lines[0];
  EXPECT_NE(lines[0].find("sim.ini"), std::string::npos) << lines[0];
}

// Each (ini text, key) starts the simulator on that file: it exits 1 with one line naming key.
void expect_one_line_errors(const std::string& dir_name,
                            const std::vector<std::pair<std::string, std::string>>& cases) {
  ScratchDir dir(dir_name);
  for (const auto& [text, key] : cases) {
    dir.write("sim.ini", "object thesis_box\n" + text);
    const auto r = run_tool("vtloc-simulator", {"--from", dir.file("sim.ini")}, dir.path(), 30.0);
    ASSERT_FALSE(r.signaled);
    EXPECT_EQ(r.exit_code, 1) << text;
    const auto lines = r.err_lines();
    ASSERT_EQ(lines.size(), 1u) << r.err;
    EXPECT_NE(lines[0].find(key), std::string::npos) << lines[0];
  }
}

// [world]: a bad value or an unknown key of the world's errors is a one-line error naming it.
TEST(SimulatorConfig, BadWorldErrorsAreOneLineErrorsNamingTheKey) {
  expect_one_line_errors("simulator-world", {{"[world]\nskin_miss 2\n", "skin_miss"},
                                             {"[world]\nskin_mis 0.1\n", "skin_mis"},
                                             {"[world]\npreset real\n", "preset"},
                                             {"[world]\nerrors skin eyes\n", "eyes"}});
}

// [rgb]: a board that does not fit on the object, a bad spec or value: one line naming the key.
TEST(SimulatorConfig, BadCameraImageSettingsAreOneLineErrorsNamingTheKey) {
  expect_one_line_errors("simulator-rgb", {{"[rgb]\nenabled true\nboard 6x4:0.05:0.01\n",
                                            "board"},  // larger than the top
                                           {"[rgb]\nboard 6x4:0.027\n", "board"},  // not a spec
                                           {"[rgb]\nsupersample 9\n", "supersample"},
                                           {"[rgb]\nperiod 0\n", "period"},
                                           {"[rgb]\nwidht 320\n", "widht"}});
}

// [rgb] enabled: colour and depth images of the configured size at the configured period of
// simulated time, both with the image's stamp; the depth at the image centre is the distance
// along the optical axis to the box's top (the camera looks at a point 5 cm under its centre).
TEST_F(SimulatorTest, CameraImagesArriveWithTheirStampsAndTheirDepth) {
  ports::BufferedPort<ports::ImageRgb> rgb;
  ports::BufferedPort<ports::ImageFloat> depth;
  rgb.setStrict();
  depth.setStrict();
  rgb.open("/qa/rgb:i", options_);
  depth.open("/qa/depth:i", options_);
  ASSERT_NO_FATAL_FAILURE(
      start_simulator({"--real_time_factor", "0", "--rgb::enabled", "true", "--rgb::width", "160",
                       "--rgb::height", "120", "--rgb::period", "0.2"}));
  connect("/vtloc-simulator/camera/rgb:o", "/qa/rgb:i");
  connect("/vtloc-simulator/camera/depth:o", "/qa/depth:i");
  // The two connections start at different times: images are matched by their stamps.
  std::map<int, double> rgb_times, depth_times;
  std::map<int, float> centre_depth;
  for (int i = 0; i < 4; ++i) {
    const ports::ImageRgb* c = rgb.read(true);
    ASSERT_NE(c, nullptr);
    EXPECT_EQ(c->width, 160);
    EXPECT_EQ(c->height, 120);
    ports::Stamp stamp;
    ASSERT_TRUE(rgb.getEnvelope(stamp));
    rgb_times[stamp.seq] = stamp.time;
    const ports::ImageFloat* d = depth.read(true);
    ASSERT_NE(d, nullptr);
    ASSERT_EQ(d->width, 160);
    ASSERT_EQ(d->height, 120);
    ASSERT_TRUE(depth.getEnvelope(stamp));
    depth_times[stamp.seq] = stamp.time;
    centre_depth[stamp.seq] = 0.25f * ((*d)(79, 59) + (*d)(80, 59) + (*d)(79, 60) + (*d)(80, 60));
  }
  // The optical axis from the eye (-0.06, -0.034, 0.33) to (-0.40, 0, -0.07) meets the top of
  // the resting box (z = -0.045) at this depth.
  const Vector3 eye(-0.06, -0.034, 0.33), axis = (Vector3(-0.40, 0.0, -0.07) - eye).normalized();
  const double expected = (-0.045 - eye.z()) / axis.z();
  int both = 0;
  for (const auto& [seq, time] : depth_times) {
    EXPECT_NEAR(centre_depth[seq], expected, 0.003) << "image " << seq;
    if (rgb_times.count(seq)) {
      EXPECT_EQ(rgb_times[seq], time);
      ++both;
    }
  }
  EXPECT_GE(both, 2);
  // The first at the first tick, then at the multiples of the period.
  for (const auto& [seq, time] : rgb_times) {
    if (seq == 0) continue;
    EXPECT_NEAR(std::remainder(time, 0.2), 0.0, 1e-6) << "image " << seq;
  }
}

// The robot preset runs behind the same ports: the camera's first cloud (captured at the first
// tick) arrives after the camera's latency, mostly on the box, and the state carries the
// encoders' quantised wrist.
TEST_F(SimulatorTest, TheRobotWorldRunsBehindTheSamePorts) {
  ports::BufferedPort<ports::PointCloudXYZ> clouds;
  clouds.open("/qa/cloud:i", options_);
  ASSERT_NO_FATAL_FAILURE(start_simulator({"--real_time_factor", "1", "--seed", "8",
                                           "--cloud::mode", "camera", "--world::preset", "robot"}));
  connect("/vtloc-simulator/cloud:o", "/qa/cloud:i");
  const ports::PointCloudXYZ* c = clouds.read(true);
  ASSERT_NE(c, nullptr);
  ports::Stamp stamp;
  ASSERT_TRUE(clouds.getEnvelope(stamp));
  EXPECT_GE(stamp.time, 0.1 - 1e-9);  // camera_latency
  ASSERT_GT(c->points.size(), 100u);
  const auto mesh = geometry::make_preset("thesis_box");
  geometry::ExactBackend exact(mesh);
  const Pose thesis = Pose::from_euler_zyx({-0.40, 0.0, -0.0725}, 2.17, 0, 0);
  std::size_t near = 0;
  for (const auto& p : c->points) {
    const Vector3 q(p.x, p.y, p.z);
    near += exact.closest(thesis.inverse_transform(q)).squared_distance < 0.005 * 0.005;
  }
  EXPECT_GT(near, 0.9 * c->points.size());  // flying pixels are the rest
  ports::BufferedPort<ports::Bottle> state;
  state.open("/qa/state:i", options_);
  connect("/vtloc-simulator/right_hand/state:o", "/qa/state:i");
  const ports::Bottle* s = state.read(true);
  ASSERT_NE(s, nullptr);
  const ports::Bottle wrist = s->findGroup("wrist");
  ASSERT_EQ(wrist.size(), 8u);
  const double step = 2.0 * std::acos(-1.0) / 4096.0 * 0.3;  // encoder_position_step
  for (std::size_t i = 1; i <= 3; ++i) {
    const double k = wrist.get(i).asFloat64() / step;
    EXPECT_NEAR(k, std::round(k), 1e-6) << wrist.toString();
  }
}

}  // namespace
}  // namespace vtloc::test
