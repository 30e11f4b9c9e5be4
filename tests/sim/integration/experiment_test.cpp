// vtloc-experiment end to end: one short trial per scenario with a fixed seed meets the accuracy
// measured for that seed with a margin, its outputs exist and parse, and bad input fails with a
// one-line reason.
#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

namespace {

std::string g_tool;

struct Result {
  int status = -1;
  std::string out;
};

Result run(const std::string& args) {
  Result r;
  const std::string command = g_tool + " " + args + " 2>/dev/null";
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe)) r.out += buffer.data();
  r.status = pclose(pipe);
  return r;
}

std::string temp_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("vtloc_sim_experiment_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  return dir.string();
}

// The ideal world unless `extra` says otherwise (a later --world wins).
nlohmann::json run_json(const std::string& scenario, const std::string& filters,
                        const std::string& dir, const std::string& extra = "", int trials = 1) {
  const Result r =
      run("--scenario " + scenario + " --filter " + filters + " --object box --trials " +
          std::to_string(trials) + " --seed 3 --json --quiet --no-plots --world ideal --out " +
          dir + " " + extra);
  EXPECT_EQ(r.status, 0);
  return nlohmann::json::parse(r.out);
}

double rmse_mm(const nlohmann::json& j, const char* filter) {
  return j["filters"][filter]["translation_rmse_mm"].get<double>();
}
double rmse_deg(const nlohmann::json& j, const char* filter) {
  return j["filters"][filter]["rotation_rmse_deg"].get<double>();
}

// Shared checks: visual localisation succeeds and is accurate, the hand reaches the object, and
// the tracking has enough steps. The per-scenario bounds below are those of seed 3 (measured
// with the tracking configuration of 2026-12-16: mean estimate, planar Q 1e-4 m^2/s and
// 1e-2 rad^2/s, rotation input about the pivot) with a margin of about 1.5-2x, against the
// simulated ground truth, so that a regression of the filter, the input or the simulator fails.
void check_common(const nlohmann::json& j, int trials = 1) {
  EXPECT_EQ(j["trials"], trials);
  EXPECT_EQ(j["localization_success_rate"], 1.0);
  EXPECT_EQ(j["approach_success_rate"], 1.0);
  EXPECT_LT(j["localization"]["translation_max_mm"].get<double>(), 5.0);
  EXPECT_LT(j["localization"]["rotation_max_deg"].get<double>(), 3.0);
  EXPECT_GT(j["tracking"]["steps"].get<int>(), 100);
}

TEST(Experiment, TranslationShortRun) {
  const std::string dir = temp_dir("translation");
  // Three trials (seeds 3-5) pooled: one push trial of the standard filter ranges from 1.8 to
  // 5.1 mm over seeds 1-10, and a change of float rounding alone (same algebra) moved seed 3
  // from 1.7 to 4.6 mm, so a single seed cannot carry a tight bound.
  // The filters' input velocity is 30 % too fast (--velocity-bias 0.3, the world unchanged).
  // Without it the input alone tracks the push (prediction-only 1.6 mm, standard 1.4 mm: the
  // test could not tell a filter that ignores the contacts); with it only the contacts can
  // hold the estimate on the box, which the input drags ahead by up to 0.3 x 0.17 m.
  const auto j = run_json("translation", "standard,prediction-only,vision-only", dir,
                          "--velocity-bias 0.3", 3);
  check_common(j, 3);
  // Seeds 3-5 measured (2026-12-17, push-aligned process noise --q-across 0.01, bias 0.3):
  // standard 1.5 mm / 1.2 deg pooled (max 3.0 mm); prediction-only 32.5 mm (max 52.6 mm); the
  // frozen estimate about 106 mm (the box moves 0.17 m). Issue 3's push target is 5 mm / 3 deg.
  EXPECT_LT(rmse_mm(j, "standard"), 5.0);
  EXPECT_LT(rmse_deg(j, "standard"), 2.5);
  EXPECT_LT(j["filters"]["standard"]["translation_max_mm"].get<double>(), 12.0);
  // Sensing: the contacts remove the input's bias (measured 21x better than without them).
  EXPECT_GT(rmse_mm(j, "prediction-only"), 5.0 * rmse_mm(j, "standard"));
  EXPECT_GT(rmse_mm(j, "prediction-only"), 20.0);
  EXPECT_GT(rmse_mm(j, "vision-only"), 50.0);
  for (const char* f : {"steps.csv", "contacts.csv", "ground_truth.csv", "cloud_000.ply"}) {
    EXPECT_TRUE(std::filesystem::exists(dir + "/trial_000/" + f)) << f;
  }
  EXPECT_TRUE(std::filesystem::exists(dir + "/summary.json"));
  std::ifstream steps(dir + "/trial_000/steps.csv");
  std::string header;
  std::getline(steps, header);
  EXPECT_NE(header.find("translation_error_mm"), std::string::npos);
  std::filesystem::remove_all(dir);
}

// The robot world (every error of sim::WorldErrors::robot(): encoders, controller, friction,
// skin, RGB-D camera), the filters fed the encoders' measured motion: touch must still earn its
// keep in the push. Ten trials, seeds 1-10 (single push trials range 2.1-3.4 mm for the standard
// filter and 1.7-6.5 mm for prediction-only, so only the pooled run carries the comparison).
// Measured 2026-12-18: standard 2.69 mm / 0.99 deg, prediction-only 3.28 mm; issue 13's target
// for the standard filter is 3 mm / 2 deg.
TEST(Experiment, RobotWorldPushStandardBeatsPredictionOnly) {
  const std::string dir = temp_dir("robot");
  const Result r =
      run("--scenario translation --filter standard,prediction-only --object box "
          "--trials 10 --seed 1 --json --quiet --no-plots --no-exports --world robot "
          "--out " +
          dir);
  ASSERT_EQ(r.status, 0);
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["world"], "robot");
  EXPECT_EQ(j["input"], "measured");
  EXPECT_EQ(j["cloud"], "camera");
  EXPECT_EQ(j["localization_success_rate"], 1.0);
  EXPECT_EQ(j["approach_success_rate"], 1.0);
  EXPECT_LT(rmse_mm(j, "standard"), 3.5);
  EXPECT_LT(rmse_deg(j, "standard"), 2.0);
  EXPECT_LT(rmse_mm(j, "standard"), rmse_mm(j, "prediction-only"));
  std::filesystem::remove_all(dir);
}

// --tracker: the set-up's ground-truth tracker on the simulated colour camera during the push.
// Its poses agree with the simulator's truth within the tracker's targets (1.5 mm, 0.5 deg), so
// the filter's error to it is its error to the truth within that: the measure a lab has.
TEST(Experiment, TrackerReportsTheErrorAgainstTheBoard) {
  const std::string dir = temp_dir("tracker");
  const auto j = run_json("translation", "standard", dir, "--tracker --no-exports");
  check_common(j);
  const auto& t = j["tracker"];
  EXPECT_GT(t["images"].get<int>(), 30);
  EXPECT_GE(t["steps"].get<int>(), 0.8 * t["images"].get<int>());  // the board is seen
  EXPECT_LT(t["translation_rmse_mm"].get<double>(), 1.5);
  EXPECT_LT(t["rotation_rmse_deg"].get<double>(), 0.5);
  const auto& vs = j["filters"]["standard"]["vs_tracker"];
  EXPECT_GT(vs["steps"].get<int>(), 20);
  EXPECT_NEAR(vs["translation_rmse_mm"].get<double>(), rmse_mm(j, "standard"), 1.5);
  // Offline only: the daemons' tracker runs in app/vtloc-thesis.xml.
  EXPECT_NE(run("--scenario translation --filter standard --object box --tracker --through-modules")
                .status,
            0);
  std::filesystem::remove_all(dir);
}

TEST(Experiment, RotationShortRun) {
  const std::string dir = temp_dir("rotation");
  const auto j = run_json("rotation", "standard,prediction-only,vision-only", dir);
  check_common(j);
  // Seed 3 measured: standard 5.7 mm / 2.3 deg; prediction-only 35.9 mm / 18.5 deg (the box
  // turns about 26 deg of the commanded 60 and is dragged about 7 cm). Target 8 mm / 5 deg.
  EXPECT_LT(rmse_mm(j, "standard"), 9.0);
  EXPECT_LT(rmse_deg(j, "standard"), 4.0);
  EXPECT_GT(rmse_deg(j, "prediction-only"), 3.0 * rmse_deg(j, "standard"));
  EXPECT_GT(rmse_mm(j, "prediction-only"), 2.0 * rmse_mm(j, "standard"));
  std::filesystem::remove_all(dir);
}

TEST(Experiment, MismatchIsMatchedAndCorrected) {
  const std::string dir = temp_dir("mismatch");
  const auto j = run_json("translation", "standard,corrected", dir, "--mismatch-deg 5");
  check_common(j);
  // The 5 deg encoder offset is a real visuo-tactile offset: the standard filter turns the
  // estimate by about the offset (seed 3: 4.9 deg); matching finds it (exact correction -5 deg)
  // and the corrected filter removes it (0.55 deg, 3.3 mm).
  ASSERT_TRUE(j.contains("matching"));
  EXPECT_NEAR(j["matching"]["correction_yaw_deg"].get<double>(), -5.0, 1.0);
  EXPECT_DOUBLE_EQ(j["matching"]["exact_yaw_deg"].get<double>(), -5.0);
  EXPECT_GT(rmse_deg(j, "standard"), 3.5);
  EXPECT_LT(rmse_deg(j, "corrected"), 2.0);
  EXPECT_LT(rmse_deg(j, "corrected"), 0.5 * rmse_deg(j, "standard"));
  EXPECT_LT(rmse_mm(j, "corrected"), 6.0);
  std::filesystem::remove_all(dir);
}

// --through-modules: the trial runs in the daemons (private vtloc-server, simulator, localizer,
// controller) and is measured from their ports against the simulator's ground truth. Seed 3
// measured: push 1.90 mm / 0.58 deg RMSE (the in-process trial of the same seed: 3.93 mm / 0.83
// deg; the daemons are not deterministic, their cycles follow the wall clock).
TEST(Experiment, ThroughModulesRunsTheTrialInTheDaemons) {
  const std::string dir = temp_dir("through_modules");
  const auto j = run_json("translation", "standard", dir, "--through-modules");
  check_common(j);
  EXPECT_LT(rmse_mm(j, "standard"), 5.0);
  EXPECT_LT(rmse_deg(j, "standard"), 2.5);
  // 400 steps at 100 Hz over the 4 s push on an idle machine; a loaded one merges cycles.
  EXPECT_GT(j["filters"]["standard"]["steps"].get<int>(), 150);
  // The daemons' configurations, logs and the localizer's own recording are kept.
  for (const char* f : {"localizer.ini", "simulator.ini", "controller.ini", "vtloc-localizer.log",
                        "localizer/steps.csv", "steps.csv", "ground_truth.csv"}) {
    EXPECT_TRUE(std::filesystem::exists(dir + "/trial_000/" + f)) << f;
  }
  // What the daemons cannot mirror is refused with a reason.
  EXPECT_NE(run("--scenario translation --filter standard,prediction-only --object box "
                "--through-modules")
                .status,
            0);
  EXPECT_NE(
      run("--scenario translation --filter standard --object box --real-time-factor 2").status, 0);
  std::filesystem::remove_all(dir);
}

TEST(Experiment, BadInputFailsWithAReason) {
  EXPECT_NE(run("--scenario sideways --filter standard --object box").status, 0);
  EXPECT_NE(run("--scenario translation --filter magic --object box").status, 0);
  EXPECT_NE(run("--scenario translation --filter standard --object /no/such/mesh.off").status, 0);
  EXPECT_NE(run("--scenario translation --filter standard --object box --estimate median").status,
            0);
  EXPECT_NE(
      run("--scenario translation --filter standard --object box --resample-threshold 2").status,
      0);
  EXPECT_NE(
      run("--scenario translation --filter standard --object box --resample-threshold nan").status,
      0);
  EXPECT_NE(run("--scenario translation --filter standard --object box --velocity-bias -1").status,
            0);
  EXPECT_NE(run("--scenario translation --filter standard --object box --velocity-bias x").status,
            0);
  EXPECT_NE(run("--scenario translation --filter standard --object box --world real").status, 0);
  EXPECT_NE(run("--scenario translation --filter standard --object box --errors skn").status, 0);
  EXPECT_NE(
      run("--scenario translation --filter standard --object box --world-set skin_miss=2").status,
      0);
  EXPECT_NE(
      run("--scenario translation --filter standard --object box --world-set skin=0.1").status, 0);
  EXPECT_NE(run("--scenario translation --filter standard --object box --input both").status, 0);
  EXPECT_EQ(run("--help").status, 0);
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  if (argc < 2) {
    std::fprintf(stderr, "usage: test_sim_experiment <path to vtloc-experiment>\n");
    return 2;
  }
  g_tool = argv[1];
  return RUN_ALL_TESTS();
}
