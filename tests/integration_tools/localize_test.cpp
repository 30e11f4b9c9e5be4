// vtloc-localize --json end to end on clouds from vtloc-sample-cloud: the estimate is within
// 1 cm / 5 degrees of the ground truth (modulo the object's symmetries), and the JSON has every
// documented key. The reference is the pose the cloud was sampled at, and the performance index
// at that pose is recomputed here with the exact backend, so a wrong answer can be told apart
// from an unobservable one (the estimate fitting the data better than the truth does).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>

#include "tool_runner.h"
#include "vtloc/geometry/exact_backend.h"
#include "vtloc/geometry/mesh_io.h"
#include "vtloc/geometry/metrics.h"
#include "vtloc/geometry/object_library.h"
#include "vtloc/geometry/point_cloud.h"

namespace vtloc::test {
namespace {

using geometry::Pose;
using geometry::Vector3;

constexpr double kDeg = std::numbers::pi / 180.0;

struct Outcome {
  Pose truth, estimate;
  double position_error = 0, rotation_error = 0, axis_error = 0;
  double pi_truth = 0, pi_estimate = 0, pi_printed = 0;
  std::string describe() const {
    std::ostringstream s;
    s << "position error " << position_error * 1000 << " mm, rotation error (symmetric) "
      << rotation_error / kDeg << " deg, z-axis error " << axis_error / kDeg
      << " deg; performance index: truth " << pi_truth * 1000 << " mm, estimate "
      << pi_estimate * 1000 << " mm (printed " << pi_printed * 1000 << " mm)";
    return s.str();
  }
};

Vector3 vec(const nlohmann::json& a) {
  return {a.at(0).get<double>(), a.at(1).get<double>(), a.at(2).get<double>()};
}

// Samples a cloud of `object` at the pose, localises it, checks the JSON, returns the errors.
Outcome sample_and_localize(const std::string& object, const Vector3& position,
                            const Vector3& euler, double noise, int seed, int particles) {
  ScratchDir dir("localize-" + object + "-" + std::to_string(seed));
  std::ostringstream pose;
  pose.precision(17);
  pose << position.x() << ',' << position.y() << ',' << position.z() << ',' << euler.x() << ','
       << euler.y() << ',' << euler.z();
  auto s = run_tool(
      "vtloc-sample-cloud",
      {"--object", object, "--pose", pose.str(), "--points", "300", "--noise",
       std::to_string(noise), "--seed", std::to_string(seed), "--out", dir.file("cloud.ply")},
      dir.path());
  EXPECT_TRUE(s.exited_with(0)) << s.err;
  auto r = run_tool(
      "vtloc-localize",
      {"--mesh", object, "--cloud", dir.file("cloud.ply"), "--particles", std::to_string(particles),
       "--seed", std::to_string(seed), "--threads", "2", "--json", "--quiet"},
      dir.path());
  EXPECT_TRUE(r.exited_with(0)) << r.err;
  const auto j = nlohmann::json::parse(r.out);  // throws (test error) on invalid JSON
  for (const char* key :
       {"position", "quaternion_xyzw", "euler_zyx", "performance_index", "time_s"})
    EXPECT_TRUE(j.contains(key)) << "missing key " << key << " in " << r.out;
  EXPECT_EQ(j.at("position").size(), 3u);
  EXPECT_EQ(j.at("quaternion_xyzw").size(), 4u);
  EXPECT_EQ(j.at("euler_zyx").size(), 3u);
  EXPECT_GE(j.at("time_s").get<double>(), 0.0);

  Outcome o;
  o.truth = Pose::from_euler_zyx(position, euler[0], euler[1], euler[2]);
  const auto& q = j.at("quaternion_xyzw");
  o.estimate.position = vec(j.at("position"));
  o.estimate.orientation = Eigen::Quaterniond(q[3].get<double>(), q[0].get<double>(),
                                              q[1].get<double>(), q[2].get<double>());
  EXPECT_NEAR(o.estimate.orientation.norm(), 1.0, 1e-6);
  o.estimate.orientation.normalize();
  // The printed Euler angles describe the same rotation as the printed quaternion.
  const auto e = vec(j.at("euler_zyx"));
  const Pose from_euler = Pose::from_euler_zyx(o.estimate.position, e[0], e[1], e[2]);
  EXPECT_LT(geometry::rotation_angle_between(from_euler.orientation, o.estimate.orientation), 1e-6);

  const auto syms = geometry::symmetries_for_object(object);
  o.position_error = geometry::translation_error(o.estimate, o.truth);
  o.rotation_error = geometry::symmetric_rotation_error(o.estimate, o.truth, syms);
  const Vector3 z_est = o.estimate.rotation().col(2), z_true = o.truth.rotation().col(2);
  o.axis_error = std::acos(std::clamp(std::abs(z_est.dot(z_true)), 0.0, 1.0));
  const auto mesh = geometry::make_preset(object);
  geometry::ExactBackend exact(mesh);
  const auto cloud = geometry::read_ply_cloud(dir.file("cloud.ply"));
  o.pi_truth = geometry::performance_index(exact, o.truth, cloud.points);
  o.pi_estimate = geometry::performance_index(exact, o.estimate, cloud.points);
  o.pi_printed = j.at("performance_index").get<double>();
  return o;
}

const Vector3 kThesisPosition{-0.40, 0.0, -0.08};

TEST(LocalizeTool, ThesisBoxSeed1) {
  const auto o = sample_and_localize("thesis_box", kThesisPosition, {2.17, 0, 0}, 0.002, 1, 200);
  EXPECT_LT(o.position_error, 0.01) << o.describe();
  EXPECT_LT(o.rotation_error, 5 * kDeg) << o.describe();
  // The printed index is the mean point-to-surface distance at the estimate (grid backend:
  // 2 mm cells, so allow a fraction of a millimetre).
  EXPECT_NEAR(o.pi_printed, o.pi_estimate, 5e-4) << o.describe();
}

TEST(LocalizeTool, ThesisBoxTiltedSeed2) {
  const auto o =
      sample_and_localize("thesis_box", {-0.35, 0.05, -0.06}, {0.7, 0.15, -0.1}, 0.002, 2, 200);
  EXPECT_LT(o.position_error, 0.01) << o.describe();
  EXPECT_LT(o.rotation_error, 5 * kDeg) << o.describe();
}

// An open mesh (the thesis box without its two +x end triangles, as a scan that missed a side)
// with --viewpoint: the free-space term works by rays (it used to exit "needs a closed mesh").
TEST(LocalizeTool, OpenMeshWithViewpoint) {
  ScratchDir dir("localize-open-mesh");
  geometry::TriangleMesh mesh = geometry::make_preset("thesis_box");
  std::erase_if(mesh.faces, [&](const auto& f) {
    for (const auto i : f)
      if (mesh.vertices[i].x() < 0.12 - 1e-9) return false;
    return true;
  });
  ASSERT_EQ(mesh.faces.size(), 10u);
  geometry::save_mesh(mesh, dir.file("open_box.off"));
  const std::string viewpoint = "0,-0.07,0.33";
  auto s = run_tool("vtloc-sample-cloud",
                    {"--object", dir.file("open_box.off"), "--pose",
                     "-0.40,0.05,-0.08,2.17,0.05,-0.03", "--viewpoint", viewpoint, "--points",
                     "300", "--noise", "0.002", "--seed", "3", "--out", dir.file("cloud.ply")},
                    dir.path());
  ASSERT_TRUE(s.exited_with(0)) << s.err;
  auto r = run_tool(
      "vtloc-localize",
      {"--mesh", dir.file("open_box.off"), "--cloud", dir.file("cloud.ply"), "--viewpoint",
       viewpoint, "--particles", "200", "--seed", "3", "--threads", "2", "--json", "--quiet"},
      dir.path());
  ASSERT_TRUE(r.exited_with(0)) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  Pose estimate;
  estimate.position = vec(j.at("position"));
  const auto& q = j.at("quaternion_xyzw");
  estimate.orientation = Eigen::Quaterniond(q[3].get<double>(), q[0].get<double>(),
                                            q[1].get<double>(), q[2].get<double>())
                             .normalized();
  const Pose truth = Pose::from_euler_zyx({-0.40, 0.05, -0.08}, 2.17, 0.05, -0.03);
  EXPECT_LT(geometry::translation_error(estimate, truth), 0.01) << r.out;
  EXPECT_LT(geometry::symmetric_rotation_error(estimate, truth,
                                               geometry::symmetries_for_object("thesis_box")),
            5 * kDeg)
      << r.out;
}

// The bottle: position and the direction of its axis are well determined by one view.
TEST(LocalizeTool, BottlePositionAndAxis) {
  for (int seed : {1, 2}) {
    const auto o =
        sample_and_localize("bottle", {-0.35, 0.05, -0.05}, {0.6, 0, 0}, 0.001, seed, 200);
    EXPECT_LT(o.position_error, 0.01) << "seed " << seed << ": " << o.describe();
    EXPECT_LT(o.axis_error, 5 * kDeg) << "seed " << seed << ": " << o.describe();
  }
}

// The bottle's yaw about its (almost round) axis: with 1 mm noise the filter alone stopped in a
// wrong basin (yaw near 0 or pi, 22 and 36 deg off, truth 0.6 rad) although the truth fits the
// cloud better; the localizer's rotation hypotheses (LocalizerOptions::rotation_hypotheses)
// find it. The symmetric error allows the bottle's own symmetries only.
TEST(LocalizeTool, BottleFullRotation) {
  for (int seed : {1, 2}) {
    const auto o =
        sample_and_localize("bottle", {-0.35, 0.05, -0.05}, {0.6, 0, 0}, 0.001, seed, 200);
    EXPECT_LT(o.position_error, 0.01) << "seed " << seed << ": " << o.describe();
    EXPECT_LT(o.rotation_error, 5 * kDeg) << "seed " << seed << ": " << o.describe();
  }
}

// The schedule presets: fast by default, thorough from --thorough, --preset or the configuration
// file's [localize] preset (its other keys override the preset); a bad name is refused.
TEST(LocalizeTool, PresetsFromTheCommandLineAndTheConfiguration) {
  ScratchDir dir("localize-presets");
  auto s = run_tool("vtloc-sample-cloud",
                    {"--object", "thesis_box", "--pose", "-0.4,0,-0.08,0.3,0.2,0.1", "--points",
                     "300", "--noise", "0.002", "--out", dir.file("cloud.ply")},
                    dir.path());
  ASSERT_TRUE(s.exited_with(0)) << s.err;
  {
    std::ofstream f(dir.file("thorough.ini"));
    f << "[localize]\npreset thorough\nsteps 12\n";
    std::ofstream g(dir.file("bogus.ini"));
    g << "[localize]\npreset quick\n";
  }
  auto localize = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = {"--mesh",    "thesis_box", "--cloud", dir.file("cloud.ply"),
                                     "--threads", "2",          "--json",  "--quiet"};
    args.insert(args.end(), extra.begin(), extra.end());
    return run_tool("vtloc-localize", args, dir.path());
  };
  struct Case {
    std::vector<std::string> args;
    int particles, steps;
  };
  for (const Case& c :
       {Case{{}, 200, 20}, Case{{"--thorough"}, 300, 30}, Case{{"--preset", "thorough"}, 300, 30},
        Case{{"--preset", "fast"}, 200, 20}, Case{{"--config", dir.file("thorough.ini")}, 300, 12},
        Case{{"--config", dir.file("thorough.ini"), "--preset", "fast"}, 200, 20},
        Case{{"--thorough", "--particles", "50"}, 50, 30}}) {
    const auto r = localize(c.args);
    ASSERT_TRUE(r.exited_with(0)) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j.at("particles").get<int>(), c.particles) << r.out;
    EXPECT_EQ(j.at("steps").get<int>(), c.steps) << r.out;
    for (const char* k : {"model_grid", "steps", "refine", "hypotheses", "polish", "localization"})
      EXPECT_GE(j.at("timings").at(k).get<double>(), 0.0) << k;
  }
  const auto bad = localize({"--preset", "quick"});
  EXPECT_TRUE(bad.exited_with(2)) << bad.err;
  EXPECT_NE(bad.err.find("--preset must be fast or thorough, got 'quick'"), std::string::npos)
      << bad.err;
  const auto bad_file = localize({"--config", dir.file("bogus.ini")});
  EXPECT_FALSE(bad_file.exited_with(0));
  EXPECT_NE(bad_file.err.find("preset"), std::string::npos) << bad_file.err;
}

}  // namespace
}  // namespace vtloc::test
