#include "through_modules.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "filters.h"
#include "vtloc/geometry/exact_backend.h"
#include "vtloc/geometry/object_library.h"
#include "vtloc/ports/admin_client.h"
#include "vtloc/ports/buffered_port.h"
#include "vtloc/ports/name_client.h"
#include "vtloc/ports/rpc.h"

namespace vtloc::experiment {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

constexpr const char* kSimulatorRpc = "/vtloc-simulator/rpc";
constexpr const char* kLocalizerRpc = "/vtloc-localizer/rpc";
constexpr const char* kControllerRpc = "/vtloc-controller/rpc";
constexpr const char* kTruthIn = "/vtloc-experiment/truth:i";
constexpr const char* kEstimateIn = "/vtloc-experiment/estimate:i";

/// The connections of app/vtloc-thesis.xml without the viewer's, and this tool's two inputs.
const std::pair<const char*, const char*> kConnections[] = {
    {"/vtloc-simulator/right_hand/state:o", "/vtloc-controller/state:i"},
    {"/vtloc-controller/command:o", "/vtloc-simulator/right_hand/command:i"},
    {"/vtloc-simulator/cloud:o", "/vtloc-localizer/cloud:i"},
    {"/vtloc-simulator/contacts:o", "/vtloc-localizer/contacts:i"},
    {"/vtloc-simulator/velocity:o", "/vtloc-localizer/velocity:i"},
    {"/vtloc-simulator/ground_truth:o", kTruthIn},
    {"/vtloc-localizer/estimate:o", kEstimateIn},
};

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}
template <typename V>
std::string list(const V& v) {
  std::ostringstream s;
  s << '(';
  for (int i = 0; i < v.size(); ++i) s << (i ? " " : "") << num(v[i]);
  s << ')';
  return s.str();
}
const char* flag(bool b) { return b ? "true" : "false"; }

/// The localizer's configuration from the library setups the in-process trial uses (every key
/// written, so that no file of the user's context changes the run).
std::string localizer_ini(const Options& o, std::uint64_t seed, const fs::path& dir) {
  const mupf::LocalizationSetup setup = localization_setup(o, seed);
  const mupf::FilterConfig& f = setup.filter;
  const mupf::LocalizerOptions& l = setup.schedule;
  const mupf::TrackingSetup t = tracking_setup(o);
  std::ostringstream s;
  s << "// written by vtloc-experiment --through-modules: the in-process trial's settings\n"
    << "mesh thesis_box\nbackend grid\nperiod 0.01\nlocalize_clouds " << o.clouds
    << "\nmax_particles " << std::max(20000, o.particles) << "\noutput_dir " << dir.string()
    << "\n\n[filter]\n"
    << "particles " << f.particles << "\nseed " << f.seed << "\nut_alpha " << num(f.unscented.alpha)
    << "\nut_beta " << num(f.unscented.beta) << "\nut_kappa " << num(f.unscented.kappa)
    << "\nvisual_sigma " << num(f.visual.sigma) << "\nvisual_outlier_probability "
    << num(f.visual.outlier_probability) << "\nvisual_outlier_density "
    << num(f.visual.outlier_density) << "\ntactile_sigma " << num(f.tactile.sigma)
    << "\ntactile_outlier_probability " << num(f.tactile.outlier_probability)
    << "\ntactile_outlier_density " << num(f.tactile.outlier_density) << "\nrobust_update_scale "
    << num(f.robust_update_scale) << "\nresample_threshold " << num(f.resample_threshold)
    << "\nregularise " << flag(f.regularise) << "\ncompute_map " << flag(f.compute_map)
    << "\ncovariance_floor " << num(f.covariance_floor) << "\nprior_center " << list(f.prior.center)
    << "\nprior_radius " << num(f.prior.radius) << "\nprior_rotation "
    << (f.prior.rotation == mupf::PriorRotation::full ? "full" : "thesis")
    << "\nprior_kernel_scale " << num(f.prior.kernel_scale) << "\n\n[localize]\nsteps " << l.steps
    << "\npoints_per_step " << l.points_per_step << "\ncontacts_per_step " << l.contacts_per_step
    << "\nsigma_start " << num(l.sigma_start) << "\nanneal_fraction " << num(l.anneal_fraction)
    << "\nburn_in_fraction " << num(l.burn_in_fraction) << "\nq_start " << list(l.q_start)
    << "\nq_end " << list(l.q_end) << "\nmemory_window " << l.memory_window
    << "\nrefine_iterations " << l.refine_iterations << "\nrefine_max_points "
    << l.refine_max_points << "\nmax_points " << setup.preprocessing.max_points
    << "\n\n[tracking]\nparticles " << t.particles << "\ninit_position_sigma "
    << num(t.start_position_sigma) << "\ninit_rotation_sigma_deg "
    << num(t.start_rotation_sigma * 180.0 / std::numbers::pi) << "\nprocess_noise "
    << list(t.process_noise) << "\npush_cross_noise_ratio " << num(t.push_cross_noise_ratio)
    << "\npush_window " << num(t.push_window) << "\ncontact_persistence " << t.contact_persistence
    << "\nresample_threshold " << num(t.resample_threshold) << "\nestimate "
    << (t.mean_estimate ? "mean" : "map") << "\n\n[matching]\nframe "
    << mupf::to_string(o.mismatch_frame) << "\n";
  return s.str();
}

/// The simulator's: the in-process trial's world (thesis scene, seeded perturbation, encoder
/// offset, the world's errors, thesis or camera clouds every 0.5 s, the 10 ms control period).
std::string simulator_ini(const Options& o, std::uint64_t seed, double mass) {
  std::ostringstream s;
  s << "// written by vtloc-experiment --through-modules\nobject thesis_box\nmass " << num(mass)
    << "\nseed " << seed << "\nperturbation " << num(o.perturbation) << "\nreal_time_factor "
    << num(o.real_time_factor) << "\ncontrol_period 0.01\nground_truth_period 0.01\n\n[robot]\n"
    << "yaw_offset_deg " << num(o.mismatch_deg) << "\n\n[cloud]\nmode "
    << (o.depth_camera ? "camera" : "thesis") << "\nperiod 0.5\n\n[world]\npreset ideal\n";
  for (const auto& k : sim::world_error_keys())
    s << k.name << ' ' << num(sim::get_world_error(o.world, k.name)) << '\n';
  return s.str();
}

void write_text(const fs::path& file, const std::string& text) {
  std::ofstream f(file);
  f << text;
  if (!f) throw std::runtime_error("cannot write " + file.string());
}

std::optional<Pose> pose_of(const ports::Bottle& b) {
  if (b.size() < 7) return std::nullopt;
  for (std::size_t i = 0; i < 7; ++i)
    if (!b.get(i).isNumber()) return std::nullopt;
  Pose p;
  p.position = {b.get(0).asFloat64(), b.get(1).asFloat64(), b.get(2).asFloat64()};
  p.orientation = Eigen::Quaterniond(b.get(6).asFloat64(), b.get(3).asFloat64(),
                                     b.get(4).asFloat64(), b.get(5).asFloat64())
                      .normalized();
  return p;
}

struct TimedTruth {
  Clock::time_point arrival;
  sim::TimedPose pose;
};
struct TimedEstimate {
  Clock::time_point arrival;
  Pose pose;
  std::int64_t steps = 0;
};

/// What the tool reads from the daemons' ports while a trial runs.
struct Streams {
  std::mutex mutex;
  std::vector<TimedTruth> truth;
  std::vector<TimedEstimate> estimates;
  ports::BufferedPort<ports::Bottle> truth_in, estimate_in;

  void open(const ports::PortOptions& po) {
    truth_in.useCallback([this](ports::Bottle& b) {
      ports::Stamp stamp;
      const auto p = pose_of(b);
      if (!p || !truth_in.getEnvelope(stamp)) return;
      std::lock_guard<std::mutex> lock(mutex);
      truth.push_back({Clock::now(), {stamp.time, *p}});
    });
    estimate_in.useCallback([this](ports::Bottle& b) {
      const auto p = pose_of(b);
      if (!p || b.size() < 11) return;
      std::lock_guard<std::mutex> lock(mutex);
      estimates.push_back({Clock::now(), *p, b.get(10).asInt64()});
    });
    truth_in.open(kTruthIn, po);
    estimate_in.open(kEstimateIn, po);
  }
};

double group_number(const ports::Bottle& reply, const std::string& group, const std::string& key) {
  for (std::size_t i = 0; i < reply.size(); ++i) {
    const ports::Bottle* g = reply.get(i).asList();
    if (g && g->size() > 0 && g->get(0).asString() == group) return g->find(key).asFloat64(0.0);
  }
  return 0.0;
}
bool has_group(const ports::Bottle& reply, const std::string& group) {
  for (std::size_t i = 0; i < reply.size(); ++i) {
    const ports::Bottle* g = reply.get(i).asList();
    if (g && g->size() > 0 && g->get(0).asString() == group) return true;
  }
  return false;
}

}  // namespace

ModuleSession::ModuleSession(const Options& options)
    : options_(options), out_(fs::absolute(options.out)), server_(out_ / "yarp") {}

TrialRecord ModuleSession::run_trial(const ObjectModel& object, int index) {
  const auto wall0 = Clock::now();
  TrialRecord record;
  record.index = index;
  record.seed = options_.seed + static_cast<std::uint64_t>(index);
  char name[32];
  std::snprintf(name, sizeof name, "trial_%03d", index);
  const fs::path dir = out_ / name;
  fs::create_directories(dir);
  fs::remove_all(dir / "localizer");  // a trial's folder holds this run's trial only
  write_text(dir / "simulator.ini", simulator_ini(options_, record.seed, object.mass));
  write_text(dir / "localizer.ini", localizer_ini(options_, record.seed, dir));
  write_text(dir / "controller.ini",
             std::string("// written by vtloc-experiment --through-modules\n[control]\n"
                         "drag_along_normal ") +
                 flag(options_.drag_along_normal) + "\n");

  ports::PortOptions po;
  po.name_server = server_.address();
  const ports::NameClient names(server_.address());
  auto wait_registered = [&](const std::string& port, double seconds) {
    const auto end = Clock::now() + std::chrono::duration<double>(seconds);
    while (Clock::now() < end) {
      if (names.query(port)) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(25));
    }
    return false;
  };
  std::vector<std::unique_ptr<ports::ChildProcess>> daemons;
  auto start = [&](const std::string& module, const std::string& rpc) {
    ports::LaunchSpec spec;
    spec.executable = ports::find_executable(module);
    if (spec.executable.empty())
      throw std::runtime_error(module + " not found next to vtloc-experiment nor in $PATH");
    const std::string ini = module.substr(std::string("vtloc-").size()) + ".ini";
    spec.args = {"--from", (dir / ini).string()};
    spec.environment = server_.environment();
    spec.environment.emplace_back("VTLOC_PORTS_LOG", "warn");
    spec.output_file = (dir / (module + ".log")).string();
    daemons.push_back(std::make_unique<ports::ChildProcess>(spec));
    if (!wait_registered(rpc, 180.0))
      throw std::runtime_error(module + " did not register " + rpc + " within 180 s (see " +
                               spec.output_file + ")");
  };
  struct StopAll {
    std::vector<std::unique_ptr<ports::ChildProcess>>& d;
    ~StopAll() {
      for (auto it = d.rbegin(); it != d.rend(); ++it)
        ports::stop_child(**it, std::chrono::seconds(10));
    }
  } stop_all{daemons};
  Streams streams;
  streams.open(po);
  start("vtloc-simulator", kSimulatorRpc);
  start("vtloc-localizer", kLocalizerRpc);
  start("vtloc-controller", kControllerRpc);
  for (const auto& [from, to] : kConnections) {
    const ports::AdminResult r = ports::connect_ports(names, from, to, "tcp");
    if (!r.ok) throw std::runtime_error(std::string("cannot connect ") + from + " to " + to);
  }

  ports::RpcClient localizer, controller;
  localizer.open("/vtloc-experiment/localizer/rpc", po);
  controller.open("/vtloc-experiment/controller/rpc", po);
  std::string why;
  if (!localizer.connect(kLocalizerRpc, &why) || !controller.connect(kControllerRpc, &why))
    throw std::runtime_error("cannot reach the daemons' RPC: " + why);
  controller.setTimeout(std::chrono::seconds(600));
  // The localisation uses the last `clouds` clouds, as the in-process trial does.
  for (int i = 0;; ++i) {
    ports::Bottle status;
    if (localizer.write(ports::Bottle::fromString("status"), status) &&
        status.find("clouds").asInt64() >= options_.clouds)
      break;
    if (i > 6000) throw std::runtime_error("the localizer received no clouds within 60 s");
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  // The localizer's own record of the trial (steps, clouds, contacts) in DIR/trial_NNN/localizer.
  ports::Bottle recording;
  if (!localizer.write(ports::Bottle::fromString("record-start localizer"), recording) ||
      recording.get(0).asString() != "ok")
    throw std::runtime_error("the localizer refused record-start: " + recording.toString());
  const char* scenario = options_.scenario == ScenarioKind::rotation ? "rotation" : "translation";
  const FilterKind filter = options_.filters.front();
  const std::string run =
      std::string("run ") + scenario + (filter == FilterKind::corrected ? " corrected" : "");
  ports::Bottle reply;
  if (!controller.write(ports::Bottle::fromString(run), reply, &why))
    throw std::runtime_error("the controller did not answer run: " + why);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // the last estimates arrive
  localizer.write(ports::Bottle::fromString("record-stop"), recording);
  const bool ok = reply.get(0).asString() == "ok";
  record.approached = has_group(reply, "push") || has_group(reply, "rotate");
  if (!ok) record.failure = reply.size() > 1 ? reply.get(1).toString() : reply.toString();
  record.localization_ms = 1000.0 * group_number(reply, "localize", "duration");
  for (std::size_t i = 0; i < reply.size(); ++i) {  // the matching's correction (corrected)
    const ports::Bottle* g = reply.get(i).asList();
    if (!g || g->size() == 0 || g->get(0).asString() != "match") continue;
    const ports::Bottle c = g->findGroup("correction");
    if (c.size() != 7) continue;
    record.matched = true;
    record.matched_yaw_deg = c.get(6).asFloat64() * 180.0 / std::numbers::pi;
    record.kinematic_yaw_deg = -options_.mismatch_deg;
    record.matched_residual_mm = std::nan("");  // needs the contacts at the match's end
  }

  // Each new filter step (the estimate's step count grew) against the ground truth that had
  // arrived with it: the localisation's estimate first, then the tracking's.
  auto backend = std::shared_ptr<const geometry::NearestPointBackend>(
      geometry::make_exact_backend(object.mesh));
  const ErrorMetric metric(object.mesh, backend, geometry::symmetries_for_object(object.name), 300,
                           7);
  std::lock_guard<std::mutex> lock(streams.mutex);
  std::int64_t last_steps = 0;
  std::size_t truth_index = 0;
  int step = 0;
  for (const TimedEstimate& e : streams.estimates) {
    if (e.steps <= last_steps) continue;  // a repeated publication of the same estimate
    last_steps = e.steps;
    while (truth_index + 1 < streams.truth.size() &&
           streams.truth[truth_index + 1].arrival <= e.arrival)
      ++truth_index;
    if (streams.truth.empty()) break;
    const sim::TimedPose& t = streams.truth[truth_index].pose;
    StepRecord s;
    s.filter = to_string(filter);
    s.step = step;
    s.time = t.time;
    s.phase = step == 0 ? "visual" : "tactile";
    s.truth = t.pose;
    s.estimate = e.pose;
    s.error = metric(t.pose, e.pose);
    record.steps.push_back(std::move(s));
    ++step;
  }
  for (const TimedTruth& t : streams.truth) record.ground_truth.push_back(t.pose);
  if (!record.steps.empty()) {
    record.localization_error = record.steps.front().error;
    const PoseError& e = record.localization_error;
    record.localized = e.translation_mm <= kSuccessTranslationMm &&
                       (e.rotation_deg <= kSuccessRotationDeg || e.add_s_mm <= kSuccessAddSMm);
  } else if (record.failure.empty()) {
    record.failure = "no estimate arrived from the localizer";
  }
  record.simulated_s = streams.truth.empty() ? 0.0 : streams.truth.back().pose.time;
  record.wall_s = std::chrono::duration<double>(Clock::now() - wall0).count();
  return record;
}

}  // namespace vtloc::experiment
