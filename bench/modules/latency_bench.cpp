// vtloc-latency-bench: the latency the localizer daemon adds to a tactile tracking step. The
// daemon (vtloc-localizer, on a private vtloc-server on loopback) tracks the thesis box; per
// sample a contact set and then a velocity message are written, as the simulator writes them
// each control period, and the time from the velocity message's write to the new estimate's
// arrival is measured. The same tracking step with the same settings (library assembly, grid
// backend, particles) is timed in this process; the difference of the medians is what the
// daemon adds (ports, wake-up, publication).
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "vtloc/geometry/object_library.h"
#include "vtloc/geometry/statistics.h"
#include "vtloc/mupf/localization_setup.h"
#include "vtloc/mupf/tracking_setup.h"
#include "vtloc/ports/admin_client.h"
#include "vtloc/ports/buffered_port.h"
#include "vtloc/ports/name_client.h"
#include "vtloc/ports/port.h"
#include "vtloc/ports/private_name_server.h"
#include "vtloc/ports/rpc.h"

namespace vg = vtloc::geometry;
namespace vp = vtloc::ports;
namespace vm = vtloc::mupf;
using Clock = std::chrono::steady_clock;

namespace {

const char* kHelp =
    "Usage: vtloc-latency-bench [--samples N] [--particles N] [--json]\n"
    "The latency vtloc-localizer adds to a tactile tracking step: per sample, contacts then a\n"
    "velocity message are written to the daemon and the new estimate awaited (median and p90\n"
    "from the velocity write to the estimate's arrival), against the same step timed in this\n"
    "process (median). Runs a private vtloc-server on 127.0.0.1; progress on stderr.\n"
    "  --samples N    tracking steps measured (default 300)\n"
    "  --particles N  tracking particles (default: the library's, 300)\n"
    "  --json         print the results as JSON instead of a table\n";

using vtloc::geometry::median;
using vtloc::geometry::quantile;

/// Three fingertips on the thesis box at `pose` (top face, +x and +y faces), jittered per sample.
std::vector<vg::Vector3> contacts_at(const vg::Pose& pose, int k) {
  const double j = 0.01 * std::sin(0.7 * k);
  return {pose.transform({0.05 + j, 0.02, 0.0275}), pose.transform({0.12, -0.03 + j, 0.01}),
          pose.transform({-0.04 + j, 0.085, -0.005})};
}

vp::Bottle as_bottle(const std::vector<vg::Vector3>& points) {
  vp::Bottle b;
  for (const auto& p : points) {
    vp::Bottle& l = b.addList();
    l.addFloat64(p.x());
    l.addFloat64(p.y());
    l.addFloat64(p.z());
  }
  return b;
}

struct Options {
  int samples = 300;
  int particles = vm::TrackingSetup{}.particles;
  bool json = false;
};

}  // namespace

int main(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> int {
      if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
      return std::stoi(argv[++i]);
    };
    try {
      if (a == "--help" || a == "-h") {
        std::fputs(kHelp, stdout);
        return 0;
      } else if (a == "--samples") {
        o.samples = next();
      } else if (a == "--particles") {
        o.particles = next();
      } else if (a == "--json") {
        o.json = true;
      } else {
        throw std::invalid_argument("unknown option '" + a + "'");
      }
      if (o.samples < 10 || o.particles < 1) throw std::invalid_argument("values out of range");
    } catch (const std::exception& e) {
      std::fprintf(stderr, "vtloc-latency-bench: %s (see --help)\n", e.what());
      return 2;
    }
  }
  const vg::Pose truth = vg::Pose::from_euler_zyx({0.32, -0.08, 0.05}, 0.6, 0.0, 0.0);
  try {
    // In-process: the library's tracking assembly on the daemon's default backend.
    const vm::ObjectModel model =
        vm::build_object_model(vg::resolve_object("thesis_box"), vm::BackendSetup{}, {});
    vm::TrackingSetup tracking;
    tracking.particles = o.particles;
    vm::TactileTracker tracker =
        vm::make_tactile_tracker(vm::FilterConfig{}, tracking, {}, model.backend, truth, false);
    std::vector<double> step_ms;
    for (int k = 0; k < o.samples; ++k) {
      vm::MotionInput still;
      still.dt = 0.01;
      const auto points = contacts_at(truth, k);
      const auto t0 = Clock::now();
      tracker.track(points, still);
      step_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    }
    std::fprintf(stderr, "in-process step: median %.3f ms\n", median(step_ms));

    // The daemon.
    const auto home = std::filesystem::temp_directory_path() /
                      ("vtloc-latency-bench-" + std::to_string(::getpid()));
    vp::PrivateNameServer server(home);
    vp::LaunchSpec spec;
    spec.executable = vp::find_executable("vtloc-localizer");
    if (spec.executable.empty()) throw std::runtime_error("vtloc-localizer not found");
    spec.args = {"--tracking::particles", std::to_string(o.particles), "--localize::steps", "10"};
    spec.environment = server.environment();
    spec.environment.emplace_back("VTLOC_PORTS_LOG", "warn");
    spec.output_file = (home / "vtloc-localizer.log").string();
    vp::ChildProcess localizer(spec);
    struct Stop {
      vp::ChildProcess& p;
      ~Stop() { vp::stop_child(p, std::chrono::seconds(5)); }
    } stop{localizer};
    const vp::NameClient names(server.address());
    for (int i = 0; !names.query("/vtloc-localizer/rpc"); ++i) {
      if (i > 9600 || !localizer.running())  // 240 s: an instrumented build is slow
        throw std::runtime_error("vtloc-localizer did not start (see " + spec.output_file + ")");
      std::this_thread::sleep_for(std::chrono::milliseconds(25));
    }
    vp::PortOptions po;
    po.name_server = server.address();
    vp::Port contacts_out, velocity_out, cloud_out;
    contacts_out.open("/latency-bench/contacts:o", po);
    velocity_out.open("/latency-bench/velocity:o", po);
    cloud_out.open("/latency-bench/cloud:o", po);
    std::mutex m;
    std::condition_variable arrived;
    std::int64_t last_steps = -1;
    Clock::time_point last_arrival;
    vp::BufferedPort<vp::Bottle> estimates;
    estimates.useCallback([&](vp::Bottle& b) {
      const auto now = Clock::now();
      std::lock_guard<std::mutex> lock(m);
      last_steps = b.get(10).asInt64();
      last_arrival = now;
      arrived.notify_all();
    });
    estimates.open("/latency-bench/estimate:i", po);
    for (const auto& [from, to] :
         {std::pair{"/latency-bench/contacts:o", "/vtloc-localizer/contacts:i"},
          std::pair{"/latency-bench/velocity:o", "/vtloc-localizer/velocity:i"},
          std::pair{"/latency-bench/cloud:o", "/vtloc-localizer/cloud:i"},
          std::pair{"/vtloc-localizer/estimate:o", "/latency-bench/estimate:i"}})
      if (!vp::connect_ports(names, from, to, "tcp").ok)
        throw std::runtime_error(std::string("cannot connect ") + from + " to " + to);
    vp::RpcClient rpc;
    rpc.open("/latency-bench/rpc", po);
    std::string why;
    if (!rpc.connect("/vtloc-localizer/rpc", &why)) throw std::runtime_error(why);
    rpc.setTimeout(std::chrono::seconds(120));
    // A visual estimate first (tactile-on needs one): a cloud of the box's top and sides.
    std::vector<vg::Vector3> cloud;
    for (int k = 0; k < 400; ++k) {
      const auto c = contacts_at(truth, k);
      cloud.insert(cloud.end(), c.begin(), c.end());
    }
    cloud_out.write(as_bottle(cloud));
    vp::Bottle reply;
    for (int i = 0;; ++i) {
      rpc.write(vp::Bottle::fromString("status"), reply);
      if (reply.find("clouds").asInt64() >= 1) break;
      if (i > 1000) throw std::runtime_error("the localizer received no cloud");
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    for (const char* c : {"localize", "tactile-on"}) {
      if (!rpc.write(vp::Bottle::fromString(c), reply) || reply.get(0).asString() != "ok")
        throw std::runtime_error(std::string(c) + ": " + reply.toString());
    }
    std::vector<double> latency_ms;
    vp::Bottle still = vp::Bottle::fromString("0 0 0");
    // The robot's velocity stream goes on while no estimate came: contacts handled after their
    // period's velocity message wait for the next one (as the simulator sends it 10 ms later).
    const auto patience = std::chrono::duration_cast<Clock::duration>(
        std::chrono::duration<double, std::milli>(std::max(50.0, 10.0 * median(step_ms))));
    int seq = 0, resent = 0;
    for (int k = 0; k < o.samples + 20; ++k) {  // the first 20 warm up
      // The step count before the contacts are written: at sample 0 no velocity stream runs
      // yet, so the daemon may step on the contacts at once (on wall time), and an estimate
      // arriving before this read would be taken for the old one, then waited past for ever.
      std::int64_t before;
      {
        std::lock_guard<std::mutex> lock(m);
        before = last_steps;
      }
      contacts_out.setEnvelope(vp::Stamp{seq, 0.01 * (seq + 1)});
      contacts_out.write(as_bottle(contacts_at(truth, k)));
      const auto give_up = Clock::now() + std::chrono::seconds(60);
      Clock::time_point sent;
      bool got = false;
      while (!got) {
        if (Clock::now() > give_up) {
          vp::Bottle status;
          rpc.write(vp::Bottle::fromString("status"), status);
          throw std::runtime_error("no estimate within 60 s of sample " + std::to_string(k) +
                                   " (last estimate steps " + std::to_string(before) +
                                   "; localizer status: " + status.toString() + ")");
        }
        velocity_out.setEnvelope(vp::Stamp{seq, 0.01 * (seq + 1)});
        ++seq;
        sent = Clock::now();
        velocity_out.write(still);
        std::unique_lock<std::mutex> lock(m);
        got = arrived.wait_for(lock, patience, [&] { return last_steps > before; });
        if (!got) ++resent;
      }
      {
        std::lock_guard<std::mutex> lock(m);
        if (k >= 20)
          latency_ms.push_back(
              std::chrono::duration<double, std::milli>(last_arrival - sent).count());
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));  // the robot's period
    }
    std::fprintf(stderr, "velocity messages sent again (contacts handled after them): %d\n",
                 resent);
    estimates.close();
    std::filesystem::remove_all(home);

    const double step = median(step_ms), lat = median(latency_ms);
    nlohmann::json j = {
        {"samples", o.samples},          {"velocity_resent", resent},
        {"particles", o.particles},      {"step_median_ms", step},
        {"latency_median_ms", lat},      {"latency_p90_ms", quantile(latency_ms, 0.9)},
        {"added_median_ms", lat - step}, {"latency_over_step", step > 0 ? lat / step : 0.0}};
    if (o.json) {
      std::cout << j.dump(2) << "\n";
    } else {
      std::printf("tracking step in-process (median)            %8.3f ms\n", step);
      std::printf("daemon: velocity written -> estimate arrived %8.3f ms (p90 %.3f)\n", lat,
                  j["latency_p90_ms"].get<double>());
      std::printf("added by the daemon (difference of medians)  %8.3f ms (ratio %.2f)\n",
                  lat - step, j["latency_over_step"].get<double>());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vtloc-latency-bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
