#pragma once
// Helpers for the module tests: the private YARP environment of tests/integration_ports (own
// YARP_CONFIG_HOME, vtloc-server on an OS-chosen port), a simulated visible-side cloud of the
// thesis box at a known pose, RPC to the localizer, and checks of its estimates against the
// ground truth with the symmetry-aware rotation error of libs/geometry.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <numbers>
#include <optional>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "../integration_ports/fixture.h"
#include "../integration_ports/rpc_env.h"
#include "vtloc/geometry/metrics.h"
#include "vtloc/geometry/object_library.h"
#include "vtloc/geometry/ray_caster.h"
#include "vtloc/geometry/sampling.h"
#include "vtloc/ports/admin_client.h"
#include "vtloc/ports/buffered_port.h"
#include "vtloc/ports/point_cloud.h"
#include "vtloc/ports/port.h"
#include "vtloc/ports/rpc.h"

namespace vtloc::test {

namespace vg = vtloc::geometry;
namespace vp = vtloc::ports;

/// The ground truth of the tests: the thesis box on a table, turned, seen from above-front.
inline vg::Pose box_truth() {
  return vg::Pose::from_euler_zyx(vg::Vector3(0.32, -0.08, 0.05), 0.6, 0.12, -0.2);
}

/// `n` points of the visible side of the thesis box at `pose` (camera 0.5 m in front, 0.4 m
/// up), each with N(0, noise²) per coordinate; seeded.
inline std::vector<vg::Vector3> visible_box_cloud(const vg::Pose& pose, std::size_t n, double noise,
                                                  std::uint64_t seed) {
  const vg::TriangleMesh mesh = vg::make_preset("thesis_box");
  const vg::RayCaster caster(mesh);
  const vg::Vector3 camera = pose.position + vg::Vector3(-0.5, 0.0, 0.4);
  std::mt19937_64 rng(seed);
  const auto samples = vg::sample_visible(caster, pose.inverse_transform(camera), n, rng);
  std::normal_distribution<double> gauss(0.0, noise);
  std::vector<vg::Vector3> out;
  for (const auto& s : samples)
    out.push_back(pose.transform(s.point) + vg::Vector3(gauss(rng), gauss(rng), gauss(rng)));
  return out;
}

inline vp::PointCloudXYZ to_point_cloud(const std::vector<vg::Vector3>& points) {
  vp::PointCloudXYZ c;
  c.width = static_cast<std::int32_t>(points.size());
  for (const auto& p : points)
    c.points.push_back(
        {static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())});
  return c;
}

inline vp::Bottle to_bottle(const std::vector<vg::Vector3>& points) {
  vp::Bottle b;
  for (const auto& p : points) {
    vp::Bottle& l = b.addList();
    l.addFloat64(p.x());
    l.addFloat64(p.y());
    l.addFloat64(p.z());
  }
  return b;
}

/// Raw bytes as a message body (for malformed input the typed writers cannot produce).
struct RawBytes {
  std::string bytes;
};
inline void write_wire(const RawBytes& r, std::string& out, vp::Dialect) { out += r.bytes; }
inline void read_wire(RawBytes& r, std::string_view in, vp::Dialect, const vp::BottleLimits&) {
  r.bytes.assign(in);
}

/// The pose in an estimate layout x y z qx qy qz qw phi theta psi steps starting at `offset`.
inline std::optional<vg::Pose> pose_from(const vp::Bottle& b, std::size_t offset) {
  if (b.size() < offset + 11) return std::nullopt;
  for (std::size_t i = 0; i < 11; ++i)
    if (!b.get(offset + i).isNumber()) return std::nullopt;
  auto at = [&](std::size_t i) { return b.get(offset + i).asFloat64(); };
  vg::Pose p;
  p.position = {at(0), at(1), at(2)};
  p.orientation = Eigen::Quaterniond(at(6), at(3), at(4), at(5)).normalized();
  return p;
}

struct PoseError {
  double translation_m = 0;
  double rotation_deg = 0;
};
inline PoseError pose_error(const vg::Pose& estimate, const vg::Pose& truth) {
  const auto sym = vg::box_symmetries();
  return {vg::translation_error(estimate, truth),
          vg::symmetric_rotation_error(estimate, truth, sym) * 180.0 / std::numbers::pi};
}

class ModuleEnv : public RpcEnv {
 protected:
  /// Waits until the localizer has received the velocity message stamped `time` and a cycle has
  /// applied all the motion integrated up to it (a loaded machine delays both).
  bool wait_motion_applied(vp::RpcClient& c, double time) {
    for (int i = 0; i < test::scaled_attempts(400); ++i) {
      const vp::Bottle s = call(c, "status");
      if (s.find("motion_time").asFloat64(-1) >= time &&
          s.find("motion_pending").asFloat64(-1) == 0)
        return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(25));
    }
    return false;
  }

  /// Opens `port` as `name` and connects it to `to`.
  bool open_to(vp::Port& port, const std::string& name, const std::string& to) {
    port.open(name, port_options());
    return connect(name, to);
  }

  /// The next message on `in` within a bounded wait.
  vp::Bottle* read_within(vp::BufferedPort<vp::Bottle>& in, int attempts = 400) {
    for (int i = 0; i < test::scaled_attempts(attempts); ++i) {
      if (vp::Bottle* b = in.read(false)) return b;
      std::this_thread::sleep_for(std::chrono::milliseconds(25));
    }
    return nullptr;
  }

  /// Runs `command` through /bin/sh, stdout and stderr into one file; (status, output).
  std::pair<int, std::string> run_captured(const std::string& command) {
    const auto log = home_ / ("captured" + std::to_string(++captures_) + ".txt");
    ChildProcess p({"/bin/sh", "-c", "exec " + command + " >" + log.string() + " 2>&1"});
    const int rc = p.wait();
    std::ifstream in(log);
    return {rc, std::string(std::istreambuf_iterator<char>(in), {})};
  }

  std::filesystem::path write_file(const std::string& name, const std::string& text) {
    const auto path = home_ / name;
    std::ofstream(path) << text;
    return path;
  }

  int captures_ = 0;
};

}  // namespace vtloc::test
