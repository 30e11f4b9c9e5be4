#include "options.h"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include "vtloc/ports/ini_suggest.h"

namespace vtloc::experiment {

const char* to_string(ScenarioKind s) {
  return s == ScenarioKind::translation ? "translation" : "rotation";
}

const char* to_string(FilterKind f) {
  switch (f) {
    case FilterKind::standard:
      return "standard";
    case FilterKind::prediction_only:
      return "prediction-only";
    case FilterKind::vision_only:
      return "vision-only";
    case FilterKind::corrected:
      return "corrected";
  }
  return "?";
}

std::string usage() {
  return R"(vtloc-experiment: the thesis experiments in the simulated world (MuJoCo).

Each trial: the object rests on the table (pose randomly perturbed around the thesis pose),
visual localisation from the thesis prior with thesis clouds (100 points, sigma 5.5 mm, every
0.5 s), approach (corner approach for rotation), then a push (minimum-jerk, 0.17 m in 4 s) or a
rotation (-15 deg/s for 4 s) tracked with the fingertip contacts and the commanded fingertip
velocity as input. All filters of a run see the same trial; the first one drives the hand.

usage: vtloc-experiment --scenario translation|rotation
                        --filter standard|prediction-only|vision-only|corrected[,more...]
                        --object box|bottle|FILE [options]
options:
  --object-size L    rescale the object so that its largest side is L metres (mesh files often
                     come in other units)
  --world robot|ideal
                     the simulated world's errors (default robot: every category below but
                     extrinsics at its cited default, conf/README.md; ideal: none, the thesis's
                     perfect world)
  --errors LIST      the ideal world with only these categories on (comma separated: encoders,
                     controller, object, skin, camera, extrinsics; none = ideal)
  --world-set K=V    set one value of the world's errors (the keys of simulator.ini's [world]
                     group, conf/README.md); repeatable, applied after --world and --errors
  --input measured|commanded
                     the filters' input: the hand's motion from its encoders' readings (default
                     when the encoder errors are on, as on a real robot) or the commanded
                     fingertip velocity (default otherwise)
  --mismatch-deg A   kinematic offset of the wrist yaw encoder (deg) (default 0)
  --mismatch-frame hand|root
                     corrected filter: the offset moves with the hand (default) or is fixed in
                     the root frame (camera or torso calibration)
  --trials K         number of trials (default 1)
  --seed S           seed of trial 0; trial k uses S + k (default 1)
  --out DIR          output directory (default experiment-out)
  --json             print the summary as one JSON object on stdout
  --particles N      particles per filter (default 300)
  --clouds N         clouds used for visual localisation (default 4)
  --cloud thesis|depth
                     thesis: 100 points on the faces facing the thesis observer, sigma 5.5 mm
                     (default without the camera errors); depth: the ray-cast depth camera in
                     the head (160 x 120, occlusion by the hand, segmented by the geom each ray
                     hits; sigma 2 mm, or the RGB-D errors when on: the default then)
  --tracker          also measure the ground-truth tracker of the real set-up: the colour
                     camera's 640 x 480 image of the marker board on the object every 0.1 s
                     of tracking, its board pose (libs/groundtruth), and each filter's error
                     to it beside the error to the simulator's truth (box objects; offline)
  --localize-steps N filter steps of the localiser over the clouds (default 30)
  --perturbation F   scale of the initial pose perturbation, 0 = exact thesis pose (default 1:
                     +-2 cm in x and y, +-10 deg in yaw)
  --start vision|truth
                     start the approach and tracking from the visual estimate (default) or
                     from particles around the true pose (isolates tracking)
  --linear-input     rotation: feed only the commanded linear fingertip velocity as input, as
                     the thesis did; by default the input is the hand's commanded rotation about
                     the vertical through the estimated centre (--angular-input)
  --estimate mean|map
                     tracking estimate: weighted mean of the particles (default) or the Saha
                     MAP particle (the thesis)
  --drag-x           drag along root +x as the thesis did; by default the push drags along the
                     far face's inward normal, because at the thesis yaw +x is 34 deg off the
                     normal and the "translation" turns the box by about 20 deg
  --q-xy V           tracking process noise of x and y, m^2/s (default 1e-4)
  --q-yaw V          tracking process noise of the yaw, rad^2/s (default 1e-2)
  --q-across F       push: horizontal process noise across the pushing direction is F * q-xy
                     (along it q-xy; default 0.01; 1 is isotropic, as in the thesis); applied to
                     steps where the hand only translates, so not in the rotation (unless
                     --linear-input)
  --tactile-outliers P
                     outlier probability of the tactile likelihood (default: the library's)
  --resample-threshold F
                     tracking resamples when N_eff < F * N (default 0.5; 0 never resamples)
  --velocity-bias F  the filters receive (1 + F) times the commanded hand velocity as input
                     (the world is unchanged): an input error only the contacts can correct
                     (default 0; F in [-0.9, 2])
  --planar           z, roll and pitch nearly constant in the motion model: the object slides on
                     the table (default)
  --no-planar        the same process noise on every position and every rotation axis, as in
                     the thesis
  --layered-collision
                     simulate the object's collisions with the convex slabs of its mesh (exact
                     for solids of revolution such as the bottle) instead of its convex hull,
                     which fills in the bottle's neck where the fingertips hook it
  --through-modules  run each trial through the daemons instead of in this process: a private
                     vtloc-server on a free loopback port, vtloc-simulator (the same world from
                     the same seed), vtloc-localizer (the same filter settings) and
                     vtloc-controller, connected as in app/vtloc-thesis.xml; the controller's
                     `run` drives the trial, the estimate and the ground truth are read from
                     their ports; the same metrics, table and JSON (one filter: standard, or
                     corrected, matched by the localizer before the motion)
  --real-time-factor F
                     --through-modules: simulated seconds per wall-clock second (default 1)
  --no-plots         do not render PNG plots
  --no-exports       do not write clouds, contacts and ground truth
  --quiet            no progress on stderr
  --help             this text
outputs in DIR: trial_NNN/steps.csv (every filter step), trial_NNN/cloud_NNN.ply,
trial_NNN/contacts.csv, trial_NNN/ground_truth.csv, summary.json, plots/*.png
)";
}

namespace {

template <class T>
T parse_number(const std::string& flag, const std::string& text) {
  T value{};
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc() || ptr != end) {
    throw std::invalid_argument(flag + ": not a number: '" + text + "'");
  }
  return value;
}

FilterKind parse_filter(const std::string& name) {
  if (name == "standard") return FilterKind::standard;
  if (name == "prediction-only") return FilterKind::prediction_only;
  if (name == "vision-only") return FilterKind::vision_only;
  if (name == "corrected") return FilterKind::corrected;
  throw std::invalid_argument("--filter: unknown filter '" + name +
                              "' (standard, prediction-only, vision-only, corrected)");
}

}  // namespace

std::optional<Options> parse_options(int argc, char** argv) {
  Options o;
  bool have_scenario = false, have_filter = false, have_object = false;
  std::optional<bool> measured_input, depth_camera;
  std::vector<std::pair<std::string, double>> world_values;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(flag + ": missing value");
      return argv[++i];
    };
    if (flag == "--help" || flag == "-h") {
      std::fputs(usage().c_str(), stdout);
      return std::nullopt;
    } else if (flag == "--scenario") {
      const std::string v = value();
      if (v == "translation") {
        o.scenario = ScenarioKind::translation;
      } else if (v == "rotation") {
        o.scenario = ScenarioKind::rotation;
      } else {
        throw std::invalid_argument("--scenario: expected translation or rotation, got '" + v +
                                    "'");
      }
      have_scenario = true;
    } else if (flag == "--filter") {
      o.filters.clear();
      std::stringstream list(value());
      for (std::string name; std::getline(list, name, ',');) {
        const FilterKind f = parse_filter(name);
        for (FilterKind g : o.filters) {
          if (g == f) throw std::invalid_argument("--filter: '" + name + "' given twice");
        }
        o.filters.push_back(f);
      }
      if (o.filters.empty()) throw std::invalid_argument("--filter: empty list");
      have_filter = true;
    } else if (flag == "--object") {
      o.object = value();
      have_object = true;
    } else if (flag == "--object-size") {
      o.object_size = parse_number<double>(flag, value());
      if (!(o.object_size > 0.01 && o.object_size < 1.0)) {
        throw std::invalid_argument("--object-size: must be in (0.01, 1) m");
      }
    } else if (flag == "--mismatch-frame") {
      const std::string v = value();
      if (v != "hand" && v != "root")
        throw std::invalid_argument("--mismatch-frame: expected hand or root, got '" + v + "'");
      o.mismatch_frame = v == "hand" ? mupf::MismatchFrame::hand : mupf::MismatchFrame::root;
    } else if (flag == "--mismatch-deg") {
      o.mismatch_deg = parse_number<double>(flag, value());
      if (std::abs(o.mismatch_deg) > 45) throw std::invalid_argument("--mismatch-deg: |A| <= 45");
    } else if (flag == "--world") {
      const std::string v = value();
      if (v == "robot") {
        o.world = sim::WorldErrors::robot();
      } else if (v == "ideal") {
        o.world = sim::WorldErrors::ideal();
      } else {
        throw std::invalid_argument("--world: expected robot or ideal, got '" + v + "'");
      }
      o.world_name = v;
    } else if (flag == "--errors") {
      const std::string v = value();
      std::vector<sim::ErrorCategory> on;
      if (v != "none") {
        std::stringstream list(v);
        for (std::string name; std::getline(list, name, ',');) {
          try {
            on.push_back(sim::error_category_from_string(name));
          } catch (const std::exception& e) {
            throw std::invalid_argument(std::string("--errors: ") + e.what());
          }
        }
      }
      o.world = sim::WorldErrors::only(on);
      o.world_name = v == "none" ? "ideal" : v;
    } else if (flag == "--world-set") {
      const std::string v = value();
      const auto eq = v.find('=');
      if (eq == std::string::npos || eq == 0)
        throw std::invalid_argument("--world-set: expected KEY=VALUE, got '" + v + "'");
      world_values.emplace_back(v.substr(0, eq), parse_number<double>(flag, v.substr(eq + 1)));
    } else if (flag == "--input") {
      const std::string v = value();
      if (v != "measured" && v != "commanded")
        throw std::invalid_argument("--input: expected measured or commanded, got '" + v + "'");
      measured_input = v == "measured";
    } else if (flag == "--trials") {
      o.trials = parse_number<int>(flag, value());
      if (o.trials < 1) throw std::invalid_argument("--trials: must be >= 1");
    } else if (flag == "--seed") {
      o.seed = parse_number<std::uint64_t>(flag, value());
    } else if (flag == "--out") {
      o.out = value();
      if (o.out.empty()) throw std::invalid_argument("--out: empty path");
    } else if (flag == "--json") {
      o.json = true;
    } else if (flag == "--particles") {
      o.particles = parse_number<int>(flag, value());
      if (o.particles < 1) throw std::invalid_argument("--particles: must be >= 1");
    } else if (flag == "--clouds") {
      o.clouds = parse_number<int>(flag, value());
      if (o.clouds < 1) throw std::invalid_argument("--clouds: must be >= 1");
    } else if (flag == "--cloud") {
      const std::string v = value();
      if (v != "thesis" && v != "depth") {
        throw std::invalid_argument("--cloud: expected thesis or depth, got '" + v + "'");
      }
      depth_camera = v == "depth";
    } else if (flag == "--tracker") {
      o.tracker = true;
    } else if (flag == "--localize-steps") {
      o.localize_steps = parse_number<int>(flag, value());
      if (o.localize_steps < 1) throw std::invalid_argument("--localize-steps: must be >= 1");
    } else if (flag == "--perturbation") {
      o.perturbation = parse_number<double>(flag, value());
      if (o.perturbation < 0 || o.perturbation > 3) {
        throw std::invalid_argument("--perturbation: must be in [0, 3]");
      }
    } else if (flag == "--start") {
      const std::string v = value();
      if (v != "vision" && v != "truth") {
        throw std::invalid_argument("--start: expected vision or truth, got '" + v + "'");
      }
      o.start_from_truth = v == "truth";
    } else if (flag == "--q-xy") {
      o.q_xy = parse_number<double>(flag, value());
      if (!(o.q_xy > 0)) throw std::invalid_argument("--q-xy: must be > 0");
    } else if (flag == "--q-yaw") {
      o.q_yaw = parse_number<double>(flag, value());
      if (!(o.q_yaw > 0)) throw std::invalid_argument("--q-yaw: must be > 0");
    } else if (flag == "--q-across") {
      o.q_across = parse_number<double>(flag, value());
      if (!(o.q_across > 0 && o.q_across <= 1e3))
        throw std::invalid_argument("--q-across: must be in (0, 1000]");
    } else if (flag == "--tactile-outliers") {
      o.tactile_outliers = parse_number<double>(flag, value());
      if (!(*o.tactile_outliers >= 0 && *o.tactile_outliers < 1))
        throw std::invalid_argument("--tactile-outliers: must be in [0, 1)");
    } else if (flag == "--resample-threshold") {
      o.resample_threshold = parse_number<double>(flag, value());
      if (!(o.resample_threshold >= 0 && o.resample_threshold <= 1))
        throw std::invalid_argument("--resample-threshold: must be in [0, 1]");
    } else if (flag == "--velocity-bias") {
      o.velocity_bias = parse_number<double>(flag, value());
      if (!(o.velocity_bias >= -0.9 && o.velocity_bias <= 2))
        throw std::invalid_argument("--velocity-bias: must be in [-0.9, 2]");
    } else if (flag == "--planar") {
      o.planar = true;
    } else if (flag == "--drag-x") {
      o.drag_along_normal = false;
    } else if (flag == "--angular-input") {
      o.angular_input = true;
    } else if (flag == "--linear-input") {
      o.angular_input = false;
    } else if (flag == "--layered-collision") {
      o.layered_collision = true;
    } else if (flag == "--no-planar") {
      o.planar = false;
    } else if (flag == "--estimate") {
      const std::string v = value();
      if (v != "mean" && v != "map") {
        throw std::invalid_argument("--estimate: expected mean or map, got '" + v + "'");
      }
      o.mean_estimate = v == "mean";
    } else if (flag == "--no-plots") {
      o.plots = false;
    } else if (flag == "--no-exports") {
      o.exports = false;
    } else if (flag == "--quiet") {
      o.quiet = true;
    } else if (flag == "--through-modules") {
      o.through_modules = true;
    } else if (flag == "--real-time-factor") {
      o.real_time_factor = parse_number<double>(flag, value());
      if (!(o.real_time_factor > 0 && o.real_time_factor <= 20))
        throw std::invalid_argument("--real-time-factor: must be in (0, 20]");
    } else {
      throw std::invalid_argument("unknown option '" + flag + "' (see --help)");
    }
  }
  const std::vector<std::string>& world_keys = sim::world_error_names();
  for (const auto& [key, v] : world_values) {
    try {
      sim::set_world_error(o.world, key, v);
    } catch (const std::exception& e) {
      const bool known = std::find(world_keys.begin(), world_keys.end(), key) != world_keys.end();
      throw std::invalid_argument(std::string("--world-set: ") + e.what() +
                                  (known ? std::string() : ports::did_you_mean(key, world_keys)));
    }
    o.world_name += "+" + key;
  }
  try {
    o.world.validate();
  } catch (const std::exception& e) {
    throw std::invalid_argument(std::string("--world-set: ") + e.what());
  }
  o.measured_input = measured_input.value_or(o.world.encoders_on());
  o.depth_camera = depth_camera.value_or(o.world.camera_on());
  if (!have_scenario) throw std::invalid_argument("--scenario is required (see --help)");
  if (!have_filter) throw std::invalid_argument("--filter is required (see --help)");
  if (!have_object) throw std::invalid_argument("--object is required (see --help)");
  if (o.through_modules) {
    // What the daemons cannot mirror is refused rather than silently run differently.
    const auto refuse = [](const std::string& what) {
      throw std::invalid_argument("--through-modules: " + what);
    };
    if (o.filters != std::vector<FilterKind>{FilterKind::standard} &&
        o.filters != std::vector<FilterKind>{FilterKind::corrected})
      refuse("the daemons run one tracking filter: use --filter standard or corrected");
    if (o.object != "box" && o.object != "thesis_box") refuse("only --object box for now");
    if (o.depth_camera && !o.world.camera_on())
      refuse("--cloud depth without a camera error is not mirrored by the simulator yet");
    if (o.start_from_truth) refuse("--start truth needs the true pose inside the filter");
    if (!o.angular_input) refuse("--linear-input is not a robot state the simulator publishes");
    if (o.velocity_bias != 0.0) refuse("--velocity-bias is not a robot error the simulator has");
    if (o.layered_collision || o.object_size > 0)
      refuse("--layered-collision and --object-size are not simulator settings");
    if (o.tracker)
      refuse(
          "--tracker runs the library's tracker in process (app/vtloc-thesis.xml runs the "
          "vtloc-gtruth-tracker daemon)");
  } else if (o.real_time_factor != 1.0) {
    throw std::invalid_argument("--real-time-factor needs --through-modules");
  }
  return o;
}

}  // namespace vtloc::experiment
