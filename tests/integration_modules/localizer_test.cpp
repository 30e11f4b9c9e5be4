// vtloc-localizer as a process: visual localisation of a simulated thesis-box cloud against its
// ground truth, the estimate port, tactile tracking, hostile input and configuration errors.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <thread>
#include <utility>

#include "module_fixture.h"
#include "vtloc/geometry/point_cloud.h"

using namespace vtloc::test;
using namespace std::chrono_literals;

namespace {

constexpr const char* kRpc = "/vtloc-localizer/rpc";

bool is_fail(const vp::Bottle& r) {
  return r.get(0).asString() == "fail" && r.get(1).isString() && !r.get(1).asString().empty();
}

}  // namespace

TEST_F(ModuleEnv, LocalizesTheBoxFromAPointCloudAndPublishesTheEstimate) {
  auto loc = start({"vtloc-localizer", "--filter::particles", "100"});
  ASSERT_TRUE(wait_registered(kRpc));
  auto rpc = rpc_client(kRpc);
  EXPECT_TRUE(is_fail(call(*rpc, "localize")));  // no cloud yet
  EXPECT_TRUE(is_fail(call(*rpc, "get-estimate")));

  const vg::Pose truth = box_truth();
  const auto cloud = visible_box_cloud(truth, 1000, 0.005, 7);
  ASSERT_EQ(cloud.size(), 1000u);
  vp::Port out;
  out.open("/test/cloud:o", port_options());
  ASSERT_TRUE(connect("/test/cloud:o", "/vtloc-localizer/cloud:i"));
  ASSERT_TRUE(out.write(to_point_cloud(cloud)));
  ASSERT_TRUE(wait_status(*rpc, "clouds", 1));
  vp::Bottle status = call(*rpc, "status");
  EXPECT_EQ(status.find("cloud_format").asString(), "pointcloud");
  EXPECT_EQ(status.find("cloud_points").asInt64(), 1000);

  vp::BufferedPort<vp::Bottle> estimates;
  estimates.open("/test/estimate:i", port_options());
  ASSERT_TRUE(connect("/vtloc-localizer/estimate:o", "/test/estimate:i"));

  const vp::Bottle r = call(*rpc, "localize");
  ASSERT_EQ(r.get(0).asString(), "ok") << r.toString();
  const auto pose = pose_from(r, 1);
  ASSERT_TRUE(pose) << r.toString();
  const PoseError e = pose_error(*pose, truth);
  std::printf("localize over RPC: %.2f mm, %.2f deg, %s\n", 1000 * e.translation_m, e.rotation_deg,
              r.toString().c_str());
  EXPECT_LT(e.translation_m, 0.01);
  EXPECT_LT(e.rotation_deg, 5.0);
  EXPECT_EQ(r.get(11).asInt64(), 20);  // the estimate's steps: the fast preset's 20

  // The estimate port carries the same pose, stamped.
  vp::Bottle* published = read_within(estimates);
  ASSERT_NE(published, nullptr);
  const auto p2 = pose_from(*published, 0);
  ASSERT_TRUE(p2) << published->toString();
  EXPECT_LT(pose_error(*p2, truth).translation_m, 0.01);
  EXPECT_LT(pose_error(*p2, truth).rotation_deg, 5.0);
  EXPECT_EQ(published->get(10).asInt64(), r.get(11).asInt64());
  vp::Stamp stamp;
  EXPECT_TRUE(estimates.getEnvelope(stamp));
  EXPECT_GT(stamp.time, 0.0);

  const vp::Bottle g = call(*rpc, "get-estimate");
  ASSERT_EQ(g.get(0).asString(), "ok");
  EXPECT_LT(pose_error(*pose_from(g, 1), *pose).translation_m, 1e-9);

  // A preset for one localisation; anything else is refused with the usage.
  const vp::Bottle thorough = call(*rpc, "localize thorough");
  ASSERT_EQ(thorough.get(0).asString(), "ok") << thorough.toString();
  EXPECT_EQ(thorough.get(11).asInt64() - r.get(11).asInt64(), 30) << thorough.toString();
  const auto thorough_pose = pose_from(thorough, 1);
  ASSERT_TRUE(thorough_pose);
  EXPECT_LT(pose_error(*thorough_pose, truth).translation_m, 0.01);
  EXPECT_TRUE(is_fail(call(*rpc, "localize quick")));
  EXPECT_TRUE(is_fail(call(*rpc, "localize 3")));
  const vp::Bottle fast = call(*rpc, "localize fast");
  ASSERT_EQ(fast.get(0).asString(), "ok") << fast.toString();
  EXPECT_EQ(fast.get(11).asInt64() - thorough.get(11).asInt64(), 20);

  EXPECT_EQ(call(*rpc, "quit").toString(), "[bye]");
  EXPECT_EQ(loc->wait(), 0);
  EXPECT_TRUE(wait_unregistered(kRpc));
}

TEST_F(ModuleEnv, MalformedInputAndUnknownCommandsLeaveTheModuleRunning) {
  auto loc = start({"vtloc-localizer", "--max_cloud_points", "2000", "--max_contacts", "8"});
  ASSERT_TRUE(wait_registered(kRpc));
  auto rpc = rpc_client(kRpc);
  vp::Port cloud_out, contacts_out, velocity_out;
  cloud_out.open("/test/cloud:o", port_options());
  contacts_out.open("/test/contacts:o", port_options());
  velocity_out.open("/test/velocity:o", port_options());
  ASSERT_TRUE(connect("/test/cloud:o", "/vtloc-localizer/cloud:i"));
  ASSERT_TRUE(connect("/test/contacts:o", "/vtloc-localizer/contacts:i"));
  ASSERT_TRUE(connect("/test/velocity:o", "/vtloc-localizer/velocity:i"));
  const double nan = std::numeric_limits<double>::quiet_NaN();

  // Clouds: all NaN, empty, wrong types, wrong arity, too deep, too many points, a lying header.
  cloud_out.write(to_point_cloud(std::vector<vg::Vector3>(50, vg::Vector3(nan, 0, 0))));
  cloud_out.write(vp::PointCloudXYZ{});
  cloud_out.write(vp::Bottle::fromString("hello world 1 2"));
  cloud_out.write(vp::Bottle::fromString("(1 2) (3 4 5)"));
  cloud_out.write(vp::Bottle::fromString("1 2 3 4"));
  cloud_out.write(vp::Bottle::fromString("((((((((1 2 3))))))))"));
  cloud_out.write(to_point_cloud(visible_box_cloud(box_truth(), 3000, 0.0, 1)));  // > 2000
  {
    std::string lie(21, '\0');
    const std::int32_t header[] = {1000000000, 1, 2};
    std::memcpy(lie.data(), header, sizeof header);
    lie[12] = 1;
    const std::int32_t tag_count[] = {256 + 10, 1000000000};
    std::memcpy(lie.data() + 13, tag_count, sizeof tag_count);
    cloud_out.write(RawBytes{lie});
    cloud_out.write(RawBytes{std::string("\x07\x01", 2)});
  }
  // Contacts and velocities: wrong types, NaN, too many, wrong sizes.
  contacts_out.write(vp::Bottle::fromString("a b c"));
  {
    vp::Bottle b;
    vp::Bottle& l = b.addList();
    l.addFloat64(0.1);
    l.addFloat64(nan);
    l.addFloat64(0.2);
    contacts_out.write(b);
  }
  contacts_out.write(to_bottle(std::vector<vg::Vector3>(9, vg::Vector3(0.3, 0, 0))));  // > 8
  velocity_out.write(vp::Bottle::fromString("1 2"));
  velocity_out.write(vp::Bottle::fromString("1 2 3 4"));
  velocity_out.write(vp::Bottle::fromString("fast"));
  {
    vp::Bottle b;
    for (double v : {0.0, nan, 0.0}) b.addFloat64(v);
    velocity_out.write(b);
  }

  // RPC: unknown, empty, wrong arguments, commands that need an estimate or a cloud.
  const vp::Bottle unknown = call(*rpc, "fly-away 3");
  EXPECT_TRUE(is_fail(unknown));
  EXPECT_NE(unknown.get(1).asString().find("fly-away"), std::string::npos);
  for (const char* bad : {"", "42", "(nested list)", "set-particles", "set-particles abc",
                          "set-particles 0", "set-particles 2.5", "set-particles 1000000000",
                          "tactile-on", "get-estimate", "localize"}) {
    EXPECT_TRUE(is_fail(call(*rpc, bad))) << "'" << bad << "'";
  }
  const vp::Bottle help = call(*rpc, "help");
  EXPECT_EQ(help.get(0).asString(), "many");
  // help, the 11 commands of the table, quit; each listed word is a command the module knows
  // (none is answered as unknown: "usage" or another [fail] reason is fine).
  ASSERT_EQ(help.size(), 14u) << help.toString();
  for (std::size_t i = 1; i < help.size(); ++i) {
    const std::string line = help.get(i).asString();
    const std::string word = line.substr(0, line.find_first_of(" :"));
    if (word == "quit" || word == "localize" || word == "reset" || word == "tactile-on") continue;
    const vp::Bottle r = call(*rpc, word);
    EXPECT_EQ(r.get(1).asString().find("unknown command"), std::string::npos) << line;
  }
  // An oversize request is discarded with a [fail] reply; the connection stays.
  {
    vp::Bottle huge;
    huge.addString(std::string(200000, 'x'));
    vp::Bottle reply;
    ASSERT_TRUE(rpc->write(huge, reply));
    EXPECT_EQ(reply.get(0).asString(), "fail") << reply.toString();
    EXPECT_NE(reply.get(1).asString().find("exceeds the limit"), std::string::npos)
        << reply.toString();
    EXPECT_GE(call(*rpc, "status").find("oversize_dropped").asInt64(), 1);
  }

  // Still alive and answering; nothing malformed was taken.
  vp::Bottle status = call(*rpc, "status");
  ASSERT_EQ(status.get(0).asString(), "ok") << status.toString();
  EXPECT_EQ(status.find("clouds").asInt64(), 0);
  EXPECT_EQ(status.find("contacts").asInt64(), 0);
  EXPECT_LT(status.find("velocity_age").asFloat64(), 0.0);  // no velocity accepted
  EXPECT_GE(status.find("ignored").asInt64(), 1);  // newest-only ports may drop some unread

  // A partly invalid Bottle cloud keeps its valid points.
  auto cloud = visible_box_cloud(box_truth(), 300, 0.005, 3);
  cloud.push_back(vg::Vector3(nan, 0, 0));
  cloud.push_back(vg::Vector3(1e6, 0, 0));  // beyond max_coordinate
  ASSERT_TRUE(cloud_out.write(to_bottle(cloud)));
  ASSERT_TRUE(wait_status(*rpc, "clouds", 1));
  status = call(*rpc, "status");
  EXPECT_EQ(status.find("cloud_format").asString(), "bottle");
  EXPECT_EQ(status.find("cloud_points").asInt64(), 300);

  // A message larger than the port's bound is refused before it is read; later ones still work.
  cloud_out.write(to_point_cloud(visible_box_cloud(box_truth(), 20000, 0.0, 2)));
  vp::Port again;
  again.open("/test/cloud2:o", port_options());
  ASSERT_TRUE(connect("/test/cloud2:o", "/vtloc-localizer/cloud:i"));
  ASSERT_TRUE(again.write(to_point_cloud(visible_box_cloud(box_truth(), 200, 0.005, 4))));
  ASSERT_TRUE(wait_status(*rpc, "clouds", 2));
  EXPECT_EQ(call(*rpc, "status").find("cloud_points").asInt64(), 200);
  EXPECT_EQ(call(*rpc, "set-particles 50").toString(), "[ok] 50");

  // SIGTERM during a long localisation: the module abandons it and exits cleanly; the caller
  // gets a [fail] or loses the connection.
  EXPECT_EQ(call(*rpc, "set-particles 4000").toString(), "[ok] 4000");
  vp::Bottle interrupted;
  std::thread caller([&] {
    auto other = rpc_client(kRpc);
    other->write(vp::Bottle::fromString("localize"), interrupted);  // may lose the connection
  });
  bool localizing = false;
  for (int i = 0; i < 400 && !localizing; ++i) {
    localizing = call(*rpc, "status").find("mode").asString() == "localizing";
    if (!localizing) std::this_thread::sleep_for(10ms);
  }
  EXPECT_TRUE(localizing);
  EXPECT_TRUE(is_fail(call(*rpc, "localize")));  // busy
  loc->signal(SIGTERM);
  EXPECT_EQ(loc->wait(), 0);
  caller.join();
  EXPECT_TRUE(interrupted.empty() || is_fail(interrupted)) << interrupted.toString();
}

TEST_F(ModuleEnv, TactileTrackingFollowsContactsAndHandVelocity) {
  auto loc = start({"vtloc-localizer", "--filter::particles", "100", "--tracking::particles", "100",
                    "--tracking::velocity_timeout", "0.2"});
  ASSERT_TRUE(wait_registered(kRpc));
  auto rpc = rpc_client(kRpc);
  EXPECT_TRUE(is_fail(call(*rpc, "tactile-on")));  // no estimate yet
  const vg::Pose truth = box_truth();
  vp::Port cloud_out, contacts_out, velocity_out;
  cloud_out.open("/test/cloud:o", port_options());
  contacts_out.open("/test/contacts:o", port_options());
  velocity_out.open("/test/velocity:o", port_options());
  ASSERT_TRUE(connect("/test/cloud:o", "/vtloc-localizer/cloud:i"));
  ASSERT_TRUE(connect("/test/contacts:o", "/vtloc-localizer/contacts:i"));
  ASSERT_TRUE(connect("/test/velocity:o", "/vtloc-localizer/velocity:i"));
  ASSERT_TRUE(cloud_out.write(to_point_cloud(visible_box_cloud(truth, 800, 0.005, 11))));
  ASSERT_TRUE(wait_status(*rpc, "clouds", 1));
  const vp::Bottle located = call(*rpc, "localize");
  ASSERT_EQ(located.get(0).asString(), "ok") << located.toString();
  const std::int64_t visual_steps = located.get(11).asInt64();

  ASSERT_EQ(call(*rpc, "tactile-on").get(0).asString(), "ok");
  EXPECT_EQ(call(*rpc, "status").find("mode").asString(), "tracking");
  // Contacts on the true surface (object still): the estimate stays on the truth.
  const vg::TriangleMesh mesh = vg::make_preset("thesis_box");
  for (int k = 0; k < 10; ++k) {
    std::vector<vg::Vector3> contacts;
    for (const auto& s : vg::sample_surface(mesh, 4, static_cast<std::uint64_t>(100 + k)))
      contacts.push_back(truth.transform(s.point));
    ASSERT_TRUE(contacts_out.write(to_bottle(contacts)));
    std::this_thread::sleep_for(40ms);
  }
  ASSERT_TRUE(wait_status(*rpc, "steps", static_cast<double>(visual_steps + 3)));
  vp::Bottle g = call(*rpc, "get-estimate");
  const vg::Pose touched = *pose_from(g, 1);
  EXPECT_LT(pose_error(touched, truth).translation_m, 0.01);
  EXPECT_LT(pose_error(touched, truth).rotation_deg, 5.0);

  // The hand pushes along root x at 10 cm/s for about 1 s, without contacts: the estimate moves
  // with it, by v times the time the velocity was fresh (the sending span plus the 0.2 s timeout;
  // the span is measured because a loaded machine stretches the sleeps). Fast enough that the
  // direction is measurable above the process noise (see below).
  const double speed = 0.1;
  vp::Bottle v;
  for (double x : {speed, 0.0, 0.0}) v.addFloat64(x);
  const auto t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < 20; ++k) {
    ASSERT_TRUE(velocity_out.write(v));
    std::this_thread::sleep_for(50ms);
  }
  const double span = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::this_thread::sleep_for(600ms);  // the velocity goes stale: the hand is still
  g = call(*rpc, "get-estimate");
  const vg::Pose pushed = *pose_from(g, 1);
  const vg::Vector3 d = pushed.position - touched.position;
  std::printf("pushed for %.2f s: displacement %.4f %.4f %.4f m\n", span, d.x(), d.y(), d.z());
  EXPECT_GT(d.x(), 0.5 * speed * span);
  EXPECT_LT(d.x(), speed * (span + 0.2) + 0.015);
  // Without contacts the particles spread with the process noise (≈ 3 mm/√s per axis) and the
  // MAP can jump between them: allow ~3σ after the ≈ 2 s without measurements.
  EXPECT_LT(std::abs(d.y()), 0.015);
  EXPECT_LT(std::abs(d.z()), 0.015);
  // The direction: along root x, not along the object's x axis. The box is turned (yaw 0.6,
  // pitch 0.12 rad), so a displacement applied in the object frame would leave at
  // acos(R(0,0)) = 35° from x; ≥ 10 cm of travel against ≤ 15 mm of wander is ≤ 9°.
  const double off_axis_deg = std::acos(d.x() / d.norm()) * 180.0 / M_PI;
  std::printf("displacement %.1f deg from the pushing direction\n", off_axis_deg);
  EXPECT_LT(off_axis_deg, 15.0);

  // An angular velocity (about the estimate's centre when no pivot is given) turns it in place.
  const double omega = 0.3;  // rad/s about z
  vp::Bottle w;
  for (double x : {0.0, 0.0, 0.0, 0.0, 0.0, omega}) w.addFloat64(x);
  const auto t1 = std::chrono::steady_clock::now();
  for (int k = 0; k < 10; ++k) {
    ASSERT_TRUE(velocity_out.write(w));
    std::this_thread::sleep_for(50ms);
  }
  const double turn_span =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  std::this_thread::sleep_for(600ms);
  const vg::Pose turned = *pose_from(call(*rpc, "get-estimate"), 1);
  const double angle = vg::rotation_angle_between(pushed.orientation, turned.orientation);
  const vg::Vector3 axis = vg::log_so3(turned.orientation * pushed.orientation.conjugate());
  std::printf("turned for %.2f s: %.4f rad, axis %.3f %.3f %.3f, moved %.4f m\n", turn_span, angle,
              axis.x(), axis.y(), axis.z(), (turned.position - pushed.position).norm());
  EXPECT_GT(angle, 0.5 * omega * turn_span);
  EXPECT_LT(angle, omega * (turn_span + 0.2) + 0.05);
  EXPECT_GT(axis.z(), 0.9 * axis.norm());  // about +z
  // Process noise lets the MAP wander (measured up to 16 mm on a loaded machine, see above); a
  // pivot at the origin instead of the centre would move it ≈ 7 cm.
  EXPECT_LT((turned.position - pushed.position).norm(), 0.03);

  EXPECT_EQ(call(*rpc, "tactile-off").get(0).asString(), "ok");
  EXPECT_EQ(call(*rpc, "status").find("mode").asString(), "idle");
  EXPECT_EQ(call(*rpc, "reset").get(0).asString(), "ok");
  EXPECT_TRUE(is_fail(call(*rpc, "get-estimate")));
  loc->signal(SIGTERM);  // an RFModule stops cleanly on SIGTERM
  EXPECT_EQ(loc->wait(), 0);
}

// The hand's motion is integrated over the velocity messages' Stamps (the robot's clock), not
// over their arrival: 0.5 s of stamps at 4 cm/s sent in about half of that wall time move the
// estimate 2 cm (the wall clock would give about 1 cm). A rotation about a given pivot turns the
// estimate about that pivot. The messages are those of vtloc-simulator's velocity:o: linear,
// angular and pivot.
TEST_F(ModuleEnv, HandMotionIsIntegratedOverTheMessagesStamps) {
  auto loc = start({"vtloc-localizer", "--filter::particles", "100"});
  ASSERT_TRUE(wait_registered(kRpc));
  auto rpc = rpc_client(kRpc);
  const vg::Pose truth = box_truth();
  vp::Port cloud_out, velocity_out;
  ASSERT_TRUE(open_to(cloud_out, "/test/cloud:o", "/vtloc-localizer/cloud:i"));
  ASSERT_TRUE(open_to(velocity_out, "/test/velocity:o", "/vtloc-localizer/velocity:i"));
  ASSERT_TRUE(cloud_out.write(to_point_cloud(visible_box_cloud(truth, 800, 0.005, 11))));
  ASSERT_TRUE(wait_status(*rpc, "clouds", 1));
  ASSERT_EQ(call(*rpc, "localize").get(0).asString(), "ok");
  ASSERT_EQ(call(*rpc, "tactile-on").get(0).asString(), "ok");
  const vg::Pose before = *pose_from(call(*rpc, "get-estimate"), 1);

  auto send = [&](double t, std::initializer_list<double> values) {
    vp::Bottle v;
    for (double x : values) v.addFloat64(x);
    velocity_out.setEnvelope(vp::Stamp{static_cast<std::int32_t>(1000 * t), t});
    ASSERT_TRUE(velocity_out.write(v));
  };
  const double speed = 0.04, t0 = 100.0;
  for (int k = 0; k <= 50; ++k) {
    send(t0 + 0.01 * k, {speed, 0, 0, 0, 0, 0, 0, 0, 0});
    std::this_thread::sleep_for(5ms);
  }
  send(t0 + 0.51, {0, 0, 0, 0, 0, 0, 0, 0, 0});
  ASSERT_TRUE(wait_motion_applied(*rpc, t0 + 0.51));
  const vg::Pose pushed = *pose_from(call(*rpc, "get-estimate"), 1);
  const vg::Vector3 d = pushed.position - before.position;
  std::printf("0.5 s of stamps at %.2f m/s: displacement %.4f %.4f %.4f m\n", speed, d.x(), d.y(),
              d.z());
  // Without contacts the particles diffuse with the process noise for 0.5 s (a few mm).
  EXPECT_NEAR(d.x(), speed * 0.5, 0.006);
  EXPECT_LT(std::abs(d.y()), 0.008);

  // 0.3 rad/s about the vertical through a pivot 10 cm from the estimate, for 0.5 s of stamps:
  // the estimate turns 0.15 rad and its centre swings about the pivot.
  const vg::Vector3 pivot = pushed.position + vg::Vector3(0.1, 0.0, 0.0);
  const double omega = 0.3, t1 = 200.0;
  for (int k = 0; k <= 50; ++k) {
    send(t1 + 0.01 * k, {0, 0, 0, 0, 0, omega, pivot.x(), pivot.y(), pivot.z()});
    std::this_thread::sleep_for(5ms);
  }
  send(t1 + 0.51, {0, 0, 0, 0, 0, 0, pivot.x(), pivot.y(), pivot.z()});
  ASSERT_TRUE(wait_motion_applied(*rpc, t1 + 0.51));
  const vg::Pose turned = *pose_from(call(*rpc, "get-estimate"), 1);
  const vg::Vector3 expected =
      pivot + Eigen::AngleAxisd(omega * 0.5, vg::Vector3::UnitZ()) * (pushed.position - pivot);
  const double angle = vg::rotation_angle_between(pushed.orientation, turned.orientation);
  std::printf("turned %.4f rad (expected %.4f), centre %.4f m from the expected\n", angle,
              omega * 0.5, (turned.position - expected).norm());
  EXPECT_NEAR(angle, omega * 0.5, 0.03);
  EXPECT_LT((turned.position - expected).norm(), 0.008);
  loc->signal(SIGTERM);
  EXPECT_EQ(loc->wait(), 0);
}

TEST_F(ModuleEnv, ConfigurationErrorsExitNonZeroNamingTheKey) {
  const std::string bin = (bin_ / "vtloc-localizer").string();
  const auto ini = write_file("bad.ini", "mesh thesis_box\n[filter]\nparticels 100\n");
  auto [rc, out] = run_captured(bin + " --from " + ini.string());
  EXPECT_NE(rc, 0);
  EXPECT_NE(out.find("particels"), std::string::npos) << out;
  EXPECT_NE(out.find("bad.ini:3"), std::string::npos) << out;
  EXPECT_NE(out.find("did you mean 'particles'"), std::string::npos) << out;

  // Command-line keys and values are checked the same way: (arguments, text the message names).
  const std::pair<const char*, const char*> cases[] = {
      {"--tracking::velocity_timeot 1", "velocity_timeot"},
      {"--filter::particles -5", "[filter] particles"},
      {"--filter::memory sometimes", "memory"},
      // Keys that the localisation role cannot use are refused, not read and then ignored.
      {"--filter::process_noise '(1 1 1 1 1 1)'", "'process_noise' in group [filter]"},
      {"--filter::burn_in_steps 3", "'burn_in_steps' in group [filter]"},
      {"--matching::frame camera", "[matching] frame"},
      {"--tracking::push_cross_noise_ratio -1", "[tracking] push_cross_noise_ratio"},
      {"--period fast", "period"},
      {"--mesh no_such_mesh.off", "no_such_mesh"},
  };
  for (const auto& [args, named] : cases) {
    std::tie(rc, out) = run_captured(bin + " " + args);
    EXPECT_NE(rc, 0) << args;
    EXPECT_NE(out.find(named), std::string::npos) << args << ": " << out;
    EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << args << ": " << out;  // one line
  }

  std::tie(rc, out) = run_captured(bin + " --help");
  EXPECT_EQ(rc, 0);
  EXPECT_NE(out.find("estimate:o"), std::string::npos) << out;
}

// A long localisation (10000 steps) is cancelled by `stop` from a second client, then another by
// `reset` and a third by `quit`: each replies [fail] "cancelled (...) after K of 10000 steps"
// with K far below 10000 (counted in steps, not seconds), and no estimate is kept.
TEST_F(ModuleEnv, StopResetAndQuitCancelARunningLocalisation) {
  auto loc = start({"vtloc-localizer", "--filter::particles", "50", "--localize::steps", "10000"});
  ASSERT_TRUE(wait_registered(kRpc));
  auto rpc = rpc_client(kRpc);
  auto control = rpc_client(kRpc);
  vp::Port out;
  out.open("/test/cloud:o", port_options());
  ASSERT_TRUE(connect("/test/cloud:o", "/vtloc-localizer/cloud:i"));
  ASSERT_TRUE(out.write(to_point_cloud(visible_box_cloud(box_truth(), 300, 0.005, 3))));
  ASSERT_TRUE(wait_status(*control, "clouds", 1));

  // Runs `localize` on `rpc` while `command` is sent on `control` once two steps are done.
  auto cancelled_by = [&](const std::string& command) {
    vp::Bottle reply;
    std::thread worker([&] { reply = call(*rpc, "localize"); });
    // This run, two steps in (the step count is reset with the mode, under one lock).
    bool running = false;
    for (int i = 0; i < 800 && !running; ++i) {
      const vp::Bottle s = call(*control, "status");
      running = s.find("mode").asString() == "localizing" && s.find("localize_step").asInt64() >= 2;
      if (!running) std::this_thread::sleep_for(25ms);
    }
    const vp::Bottle answer = call(*control, command);
    worker.join();
    EXPECT_TRUE(running);
    return std::pair{reply, answer};
  };
  auto steps_done = [](const vp::Bottle& reply) {
    const std::string text = reply.get(1).asString();
    const auto at = text.find(") after ");
    return at == std::string::npos ? -1 : std::atoi(text.c_str() + at + 8);
  };

  auto [stopped, stop_answer] = cancelled_by("stop");
  ASSERT_TRUE(is_fail(stopped)) << stopped.toString();
  EXPECT_EQ(stopped.get(1).asString().rfind("cancelled (stop) after ", 0), 0u)
      << stopped.toString();
  EXPECT_GE(steps_done(stopped), 2);
  EXPECT_LT(steps_done(stopped), 10000);
  EXPECT_EQ(stop_answer.get(1).asString(), "localisation cancelled") << stop_answer.toString();
  EXPECT_EQ(call(*control, "status").find("estimate").asString(), "no");
  EXPECT_EQ(call(*control, "stop").get(1).asString(), "no localisation was running");

  auto [reset, reset_answer] = cancelled_by("reset");
  EXPECT_EQ(reset.get(1).asString().rfind("cancelled (reset) after ", 0), 0u) << reset.toString();
  EXPECT_LT(steps_done(reset), 10000);

  auto [quit, bye] = cancelled_by("quit");
  EXPECT_EQ(bye.toString(), "[bye]");
  EXPECT_EQ(quit.get(1).asString().rfind("cancelled (the module is stopping) after ", 0), 0u)
      << quit.toString();
  EXPECT_LT(steps_done(quit), 10000);
  EXPECT_EQ(loc->wait(), 0);
}

// One assembly (mupf::run_localization): the same cloud and configuration file through RPC
// `localize` and through `vtloc-localize --config` give the same pose, to 1e-9 (the cloud is
// rounded to float32 first, as the port carries it). The file changes defaults of every part
// (filter, noise, prior, schedule, preprocessing) and turns the final refinement off, so that a
// setting one side ignored would show in the pose.
TEST_F(ModuleEnv, LocalizeOverRpcEqualsTheCommandLineTool) {
  const std::string config = write_file("localizer.ini", R"(
mesh thesis_box
backend grid
grid_cell 0.004
[filter]
particles 80
seed 5
visual_sigma 0.004
visual_outlier_probability 0.05
robust_update_scale 2.5
prior_radius 0.15
[localize]
steps 12
points_per_step 30
sigma_start 0.02
refine_iterations 0
max_points 700
[tracking]
particles 50
)")
                                 .string();
  auto loc = start({"vtloc-localizer", "--from", config});
  ASSERT_TRUE(wait_registered(kRpc));
  auto rpc = rpc_client(kRpc);

  std::vector<vg::Vector3> cloud = visible_box_cloud(box_truth(), 1500, 0.004, 21);
  for (auto& p : cloud)
    p = vg::Vector3(static_cast<float>(p.x()), static_cast<float>(p.y()),
                    static_cast<float>(p.z()));
  vg::PointCloud ply;
  ply.points = cloud;
  const auto ply_path = home_ / "cloud.ply";
  vg::write_ply_cloud(ply, ply_path.string());

  vp::Port out;
  out.open("/test/cloud:o", port_options());
  ASSERT_TRUE(connect("/test/cloud:o", "/vtloc-localizer/cloud:i"));
  ASSERT_TRUE(out.write(to_point_cloud(cloud)));
  ASSERT_TRUE(wait_status(*rpc, "clouds", 1));
  const vp::Bottle r = call(*rpc, "localize");
  ASSERT_EQ(r.get(0).asString(), "ok") << r.toString();
  const auto daemon_pose = pose_from(r, 1);
  ASSERT_TRUE(daemon_pose) << r.toString();
  EXPECT_EQ(r.find("points").asInt64(), 700);

  const auto [rc, text] =
      run_captured((bin_ / "vtloc-localize").string() + " --mesh thesis_box --config " + config +
                   " --cloud " + ply_path.string() + " --quiet --json");
  ASSERT_EQ(rc, 0) << text;
  const auto j = nlohmann::json::parse(text);
  EXPECT_EQ(j["cloud_points"].get<int>(), 700);
  EXPECT_EQ(j["particles"].get<int>(), 80);
  vg::Pose tool_pose;
  tool_pose.position = vg::Vector3(j["position"][0].get<double>(), j["position"][1].get<double>(),
                                   j["position"][2].get<double>());
  const auto& q = j["quaternion_xyzw"];
  tool_pose.orientation = Eigen::Quaterniond(q[3].get<double>(), q[0].get<double>(),
                                             q[1].get<double>(), q[2].get<double>());
  EXPECT_LT((tool_pose.position - daemon_pose->position).norm(), 1e-9);
  EXPECT_LT(tool_pose.orientation.angularDistance(daemon_pose->orientation), 1e-9);
  // Both are a real localisation, not two equal failures.
  EXPECT_LT(pose_error(*daemon_pose, box_truth()).translation_m, 0.015);
  EXPECT_EQ(call(*rpc, "quit").toString(), "[bye]");
  EXPECT_EQ(loc->wait(), 0);
}

// record-start / record-stop: the clouds and contact sets received, and a row per filter step,
// in the module's output directory only.
TEST_F(ModuleEnv, RecordsStepsCloudsAndContactsInsideTheOutputDirectory) {
  const auto out_dir = home_ / "records";
  auto loc = start({"vtloc-localizer", "--output_dir", out_dir.string(), "--filter::particles",
                    "60", "--localize::steps", "10"});
  ASSERT_TRUE(wait_registered(kRpc));
  auto rpc = rpc_client(kRpc);
  EXPECT_TRUE(is_fail(call(*rpc, "record-stop")));  // not recording
  EXPECT_TRUE(is_fail(call(*rpc, "record-start")));
  for (const char* bad : {"../escape", "a/b", "/tmp/abs"})
    EXPECT_TRUE(is_fail(call(*rpc, std::string("record-start \"") + bad + "\""))) << bad;
  const vp::Bottle started = call(*rpc, "record-start run1");
  ASSERT_EQ(started.get(0).asString(), "ok") << started.toString();
  EXPECT_TRUE(is_fail(call(*rpc, "record-start run2")));  // one at a time
  EXPECT_EQ(call(*rpc, "status").find("recording").asString(), "run1");

  const auto cloud = visible_box_cloud(box_truth(), 300, 0.004, 3);
  vp::Port cloud_out, contacts_out;
  ASSERT_TRUE(open_to(cloud_out, "/test/cloud:o", "/vtloc-localizer/cloud:i"));
  ASSERT_TRUE(open_to(contacts_out, "/test/contacts:o", "/vtloc-localizer/contacts:i"));
  ASSERT_TRUE(cloud_out.write(to_point_cloud(cloud)));
  ASSERT_TRUE(wait_status(*rpc, "clouds", 1));
  const std::vector<vg::Vector3> touch = {{0.31, -0.07, 0.05}, {0.33, -0.09, 0.06}};
  ASSERT_TRUE(contacts_out.write(to_bottle(touch)));
  ASSERT_TRUE(wait_status(*rpc, "contacts", 2));
  const vp::Bottle r = call(*rpc, "localize");
  ASSERT_EQ(r.get(0).asString(), "ok") << r.toString();
  const auto pose = pose_from(r, 1);
  ASSERT_TRUE(pose);
  const vp::Bottle stopped = call(*rpc, "record-stop");
  ASSERT_EQ(stopped.get(0).asString(), "ok") << stopped.toString();
  EXPECT_EQ(stopped.find("steps").asInt64(), 1);
  EXPECT_EQ(stopped.find("clouds").asInt64(), 1);
  EXPECT_TRUE(is_fail(call(*rpc, "record-start run1")));  // never overwritten

  // The files: the cloud as received (float32 on the wire), the contacts, the localize row.
  const auto dir = out_dir / "run1";
  const vg::PointCloud recorded = vg::read_ply_cloud((dir / "cloud_000.ply").string());
  ASSERT_EQ(recorded.size(), cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i)
    ASSERT_LT((recorded.points[i] - cloud[i]).norm(), 1e-6) << i;
  std::ifstream csv(dir / "contacts.csv");
  std::string header, line;
  std::getline(csv, header);
  EXPECT_EQ(header, "time,set,x,y,z");
  int rows = 0;
  while (std::getline(csv, line)) {
    const std::string xyz = line.substr(line.find(',', line.find(',') + 1) + 1);
    ASSERT_LT(rows, 2) << line;
    EXPECT_NEAR(std::stod(xyz), touch[rows].x(), 1e-9) << line;
    ++rows;
  }
  EXPECT_EQ(rows, 2);
  std::ifstream steps(dir / "steps.csv");
  std::getline(steps, header);
  EXPECT_EQ(header.rfind("time,robot_time,mode,x,y,z,qx,qy,qz,qw", 0), 0u) << header;
  ASSERT_TRUE(std::getline(steps, line));
  std::vector<std::string> cells;
  for (std::size_t a = 0, b; a <= line.size(); a = b + 1) {
    b = line.find(',', a);
    if (b == std::string::npos) b = line.size();
    cells.push_back(line.substr(a, b - a));
  }
  ASSERT_EQ(cells.size(), 16u) << line;
  EXPECT_EQ(cells[2], "localize");
  EXPECT_NEAR(std::stod(cells[3]), pose->position.x(), 1e-8);
  EXPECT_NEAR(std::stod(cells[4]), pose->position.y(), 1e-8);
  EXPECT_NEAR(std::stod(cells[5]), pose->position.z(), 1e-8);
  EXPECT_EQ(std::stoi(cells[14]), 300);  // points used
  EXPECT_FALSE(std::getline(steps, line));
  EXPECT_EQ(call(*rpc, "quit").toString(), "[bye]");
  EXPECT_EQ(loc->wait(), 0);
}

// RPC match: with corrected tracking, contact sets that are the surface shifted by a constant
// offset (a kinematic error) give a correction that undoes it, and the matching filter's estimate
// is published on estimate/aux:o. Without corrected tracking match is refused.
TEST_F(ModuleEnv, MatchEstimatesTheVisuoTactileOffset) {
  auto loc = start({"vtloc-localizer", "--filter::particles", "100", "--tracking::particles", "200",
                    "--localize::steps", "12"});
  ASSERT_TRUE(wait_registered(kRpc));
  auto rpc = rpc_client(kRpc);
  const vg::Pose truth = box_truth();
  vp::Port cloud_out, contacts_out;
  ASSERT_TRUE(open_to(cloud_out, "/test/cloud:o", "/vtloc-localizer/cloud:i"));
  ASSERT_TRUE(open_to(contacts_out, "/test/contacts:o", "/vtloc-localizer/contacts:i"));
  vp::BufferedPort<vp::Bottle> aux;
  aux.open("/test/aux:i", port_options());
  ASSERT_TRUE(connect("/vtloc-localizer/estimate/aux:o", "/test/aux:i"));
  ASSERT_TRUE(cloud_out.write(to_point_cloud(visible_box_cloud(truth, 800, 0.003, 5))));
  ASSERT_TRUE(wait_status(*rpc, "clouds", 1));
  ASSERT_EQ(call(*rpc, "localize").get(0).asString(), "ok");

  EXPECT_TRUE(is_fail(call(*rpc, "match")));  // not tracking
  ASSERT_EQ(call(*rpc, "tactile-on").get(0).asString(), "ok");
  EXPECT_TRUE(is_fail(call(*rpc, "match")));  // tracking, but not corrected
  EXPECT_TRUE(is_fail(call(*rpc, "tactile-on sideways")));
  const vp::Bottle on = call(*rpc, "tactile-on corrected");
  ASSERT_EQ(on.get(0).asString(), "ok") << on.toString();
  EXPECT_TRUE(is_fail(call(*rpc, "match -1")));

  // The kinematic contacts: visible surface points shifted by 8 mm along x, sent every 20 ms.
  const vg::Vector3 shift(0.008, 0.0, 0.0);
  std::vector<vg::Vector3> touch = visible_box_cloud(truth, 12, 0.0, 9);
  for (auto& p : touch) p += shift;
  std::atomic<bool> sending{true};
  std::thread sender([&] {
    while (sending) {
      contacts_out.write(to_bottle(touch));
      std::this_thread::sleep_for(20ms);
    }
  });
  const vp::Bottle m = call(*rpc, "match 1.5");
  sending = false;
  sender.join();
  ASSERT_EQ(m.get(0).asString(), "ok") << m.toString();
  EXPECT_GT(m.find("steps").asInt64(), 10) << m.toString();
  const vp::Bottle c = m.findGroup("correction");
  ASSERT_EQ(c.size(), 7u) << m.toString();
  vg::Pose correction;
  correction.position =
      vg::Vector3(c.get(1).asFloat64(), c.get(2).asFloat64(), c.get(3).asFloat64());
  correction.orientation =
      vg::exp_so3(vg::Vector3(c.get(4).asFloat64(), c.get(5).asFloat64(), c.get(6).asFloat64()));
  std::printf("match: %s\n", m.toString().c_str());
  // The correction maps the raw contacts back onto the surface they touched: the mean error of
  // the corrected points is well below the 8 mm shift.
  double error = 0.0;
  for (const auto& p : touch) error += (correction.transform(p) - (p - shift)).norm();
  error /= static_cast<double>(touch.size());
  std::printf("corrected contacts: %.2f mm from the touched points (raw: 8 mm)\n", 1000 * error);
  EXPECT_LT(error, 0.003) << m.toString();
  vp::Bottle* published = read_within(aux);
  ASSERT_NE(published, nullptr);
  const auto aux_pose = pose_from(*published, 0);
  ASSERT_TRUE(aux_pose);
  EXPECT_LT((aux_pose->position - (truth.position + shift)).norm(), 0.006);
  EXPECT_EQ(call(*rpc, "quit").toString(), "[bye]");
  EXPECT_EQ(loc->wait(), 0);
}

// localize_clouds 3: localize uses the union of the last three clouds (the object is still), so
// four clouds of 200 points give 600 points; with the default (1), the last cloud alone.
TEST_F(ModuleEnv, LocalizeUsesTheLastCloudsConfigured) {
  for (const auto& [clouds, expected] : {std::pair{"3", 600}, std::pair{"1", 200}}) {
    auto loc = start({"vtloc-localizer", "--filter::particles", "50", "--localize::steps", "4",
                      "--localize_clouds", clouds});
    ASSERT_TRUE(wait_registered(kRpc));
    auto rpc = rpc_client(kRpc);
    vp::Port out;
    ASSERT_TRUE(open_to(out, "/test/cloud:o", "/vtloc-localizer/cloud:i"));
    for (int k = 0; k < 4; ++k) {  // one at a time: a busy reader keeps only the newest
      ASSERT_TRUE(out.write(to_point_cloud(visible_box_cloud(box_truth(), 200, 0.003, 20 + k))));
      ASSERT_TRUE(wait_status(*rpc, "clouds", k + 1));
    }
    const vp::Bottle r = call(*rpc, "localize");
    ASSERT_EQ(r.get(0).asString(), "ok") << r.toString();
    EXPECT_EQ(r.find("points").asInt64(), expected) << clouds << ": " << r.toString();
    out.close();
    loc->signal(SIGTERM);
    EXPECT_EQ(loc->wait(), 0);
    ASSERT_TRUE(wait_unregistered(kRpc));
  }
}

// localize uses a cloud it can trust: after a refused cloud it fails rather than reuse an older
// one, a cloud of one repeated point fails (any pose touching it would fit), and the reply says
// how old the cloud used is.
TEST_F(ModuleEnv, LocalizeRefusesStaleAndDegenerateClouds) {
  auto loc = start({"vtloc-localizer", "--filter::particles", "50", "--localize::steps", "4"});
  ASSERT_TRUE(wait_registered(kRpc));
  auto rpc = rpc_client(kRpc);
  vp::Port out;
  ASSERT_TRUE(open_to(out, "/test/cloud:o", "/vtloc-localizer/cloud:i"));
  ASSERT_TRUE(out.write(to_point_cloud(visible_box_cloud(box_truth(), 300, 0.003, 3))));
  ASSERT_TRUE(wait_status(*rpc, "clouds", 1));
  vp::Bottle r = call(*rpc, "localize");
  ASSERT_EQ(r.get(0).asString(), "ok") << r.toString();
  EXPECT_GE(r.find("cloud_age").asFloat64(-1.0), 0.0) << r.toString();

  const double nan = std::numeric_limits<double>::quiet_NaN();
  ASSERT_TRUE(out.write(to_point_cloud(std::vector<vg::Vector3>(50, vg::Vector3(nan, 0, 0)))));
  ASSERT_TRUE(wait_status(*rpc, "ignored", 1));
  r = call(*rpc, "localize");
  ASSERT_TRUE(is_fail(r)) << r.toString();
  EXPECT_NE(r.get(1).asString().find("newest cloud was refused"), std::string::npos)
      << r.toString();

  ASSERT_TRUE(out.write(to_point_cloud(std::vector<vg::Vector3>(50, vg::Vector3(0.3, 0, 0.1)))));
  ASSERT_TRUE(wait_status(*rpc, "clouds", 2));
  r = call(*rpc, "localize");
  ASSERT_TRUE(is_fail(r)) << r.toString();
  EXPECT_NE(r.get(1).asString().find("1 distinct points"), std::string::npos) << r.toString();

  ASSERT_TRUE(out.write(to_point_cloud(visible_box_cloud(box_truth(), 300, 0.003, 4))));
  ASSERT_TRUE(wait_status(*rpc, "clouds", 3));
  EXPECT_EQ(call(*rpc, "localize").get(0).asString(), "ok");
}

// Inputs the tracker must not believe (issue 14): a finite but absurd hand velocity and a
// contact set metres from the object are ignored (the estimate does not move); a plausible
// velocity that carries the estimate out of the workspace stops tracking, says so in status and
// withdraws the estimate until the next localisation.
TEST_F(ModuleEnv, ImplausibleInputsAreIgnoredAndALostTrackerSaysSo) {
  auto loc = start({"vtloc-localizer", "--filter::particles", "50", "--localize::steps", "4",
                    "--tracking::particles", "50", "--max_coordinate", "1.0"});
  ASSERT_TRUE(wait_registered(kRpc));
  auto rpc = rpc_client(kRpc);
  vp::Port cloud_out, contacts_out, velocity_out;
  ASSERT_TRUE(open_to(cloud_out, "/test/cloud:o", "/vtloc-localizer/cloud:i"));
  ASSERT_TRUE(open_to(contacts_out, "/test/contacts:o", "/vtloc-localizer/contacts:i"));
  ASSERT_TRUE(open_to(velocity_out, "/test/velocity:o", "/vtloc-localizer/velocity:i"));
  ASSERT_TRUE(cloud_out.write(to_point_cloud(visible_box_cloud(box_truth(), 300, 0.003, 5))));
  ASSERT_TRUE(wait_status(*rpc, "clouds", 1));
  ASSERT_EQ(call(*rpc, "localize").get(0).asString(), "ok");
  ASSERT_EQ(call(*rpc, "tactile-on").get(0).asString(), "ok");
  const vg::Pose before = *pose_from(call(*rpc, "get-estimate"), 1);
  auto velocity = [&](double vx, double t) {
    vp::Bottle v;
    for (double x : {vx, 0.0, 0.0}) v.addFloat64(x);
    velocity_out.setEnvelope(vp::Stamp{static_cast<std::int32_t>(t * 100), t});
    return velocity_out.write(v);
  };
  // (A busy reader keeps only the newest message: count at least one refusal of each kind.)
  const double ignored0 = call(*rpc, "status").find("ignored").asFloat64();
  for (int k = 0; k < 20; ++k) ASSERT_TRUE(velocity(1e300, 0.01 * k));  // finite, absurd
  ASSERT_TRUE(wait_status(*rpc, "ignored", ignored0 + 1));
  const double ignored1 = call(*rpc, "status").find("ignored").asFloat64();
  ASSERT_TRUE(contacts_out.write(to_bottle({vg::Vector3(0.9, 0.0, 0.0)})));  // 0.6 m away
  ASSERT_TRUE(wait_status(*rpc, "ignored", ignored1 + 1));
  const auto after = pose_from(call(*rpc, "get-estimate"), 1);
  ASSERT_TRUE(after.has_value()) << call(*rpc, "status").toString();
  EXPECT_LT((after->position - before.position).norm(), 0.01);

  // 1.5 m/s along x for 1 s of stamps: within max_speed, out of the 1 m workspace.
  for (int k = 0; k <= 100; ++k) {
    ASSERT_TRUE(velocity(1.5, 1.0 + 0.01 * k));
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  bool lost = false;
  for (int i = 0; i < scaled_attempts(400) && !lost; ++i) {
    lost = call(*rpc, "status").find("mode").asString() == "lost";
    if (!lost) std::this_thread::sleep_for(std::chrono::milliseconds(25));
  }
  ASSERT_TRUE(lost) << call(*rpc, "status").toString();
  EXPECT_NE(call(*rpc, "status").find("lost").asString().find("workspace"), std::string::npos);
  EXPECT_TRUE(is_fail(call(*rpc, "get-estimate")));
  ASSERT_EQ(call(*rpc, "localize").get(0).asString(), "ok");  // recovers
  EXPECT_EQ(call(*rpc, "status").find("mode").asString(), "idle");
}

// status answers while a long tracking step holds the state (20,000 particles: each step takes
// hundreds of ms): from the last status taken, marked step_in_progress, within about 50 ms
// instead of after the step (issue 14, item 5).
TEST_F(ModuleEnv, StatusAnswersDuringALongStep) {
  auto loc = start({"vtloc-localizer", "--filter::particles", "50", "--localize::steps", "4",
                    "--tracking::particles", "20000"});
  ASSERT_TRUE(wait_registered(kRpc));
  auto rpc = rpc_client(kRpc);
  vp::Port cloud_out, contacts_out;
  ASSERT_TRUE(open_to(cloud_out, "/test/cloud:o", "/vtloc-localizer/cloud:i"));
  ASSERT_TRUE(open_to(contacts_out, "/test/contacts:o", "/vtloc-localizer/contacts:i"));
  const vg::Pose truth = box_truth();
  ASSERT_TRUE(cloud_out.write(to_point_cloud(visible_box_cloud(truth, 300, 0.003, 6))));
  ASSERT_TRUE(wait_status(*rpc, "clouds", 1));
  ASSERT_EQ(call(*rpc, "localize").get(0).asString(), "ok");
  ASSERT_EQ(call(*rpc, "tactile-on").get(0).asString(), "ok");
  call(*rpc, "status");                      // the snapshot a busy status answers from
  rpc->setTimeout(std::chrono::seconds(5));  // a status stuck behind the steps fails the test
  std::atomic<bool> sending{true};
  std::thread feeder([&] {
    int k = 0;
    while (sending) {
      const auto touch = visible_box_cloud(truth, 8, 0.001, 100 + k++);
      contacts_out.write(to_bottle(touch));
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  });
  double slowest = 0.0;
  int in_progress = 0;
  for (int i = 0; i < 40; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    const vp::Bottle s = call(*rpc, "status");
    slowest = std::max(
        slowest, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    EXPECT_EQ(s.get(0).asString(), "ok") << s.toString();
    in_progress += s.find("step_in_progress").asInt64(0) == 1 ? 1 : 0;
    std::this_thread::sleep_for(std::chrono::milliseconds(30));
  }
  sending = false;
  feeder.join();
  std::printf(
      "status during 20,000-particle steps: slowest reply %.0f ms, %d of 40 from the "
      "snapshot\n",
      1000 * slowest, in_progress);
  EXPECT_GT(in_progress, 0);  // the steps were long enough to matter
  // No bound on the reply time here (speed belongs in bench/): a status stuck behind the steps
  // fails through the 5 s RPC timeout above, and the snapshot replies show the path taken.
}
