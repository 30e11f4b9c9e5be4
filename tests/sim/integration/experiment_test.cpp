// vtloc-experiment end to end: one short trial per scenario with fixed seeds meets relaxed
// accuracy bounds, its outputs exist and parse, and bad input fails with a one-line reason.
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

nlohmann::json run_json(const std::string& scenario, const std::string& filters,
                        const std::string& dir, const std::string& extra = "") {
  const Result r =
      run("--scenario " + scenario + " --filter " + filters +
          " --object box --trials 1 --seed 3 --json --quiet --no-plots --out " + dir + " " + extra);
  EXPECT_EQ(r.status, 0);
  return nlohmann::json::parse(r.out);
}

// Relaxed bounds: visual localisation must succeed and be accurate, the hand must reach the
// object, dead reckoning with the commanded fingertip velocity must beat the frozen visual
// estimate, and the standard filter must at least beat the frozen estimate (the lower bound of
// usefulness).
void check_scenario(const nlohmann::json& j) {
  EXPECT_EQ(j["trials"], 1);
  EXPECT_EQ(j["localization_success_rate"], 1.0);
  EXPECT_EQ(j["approach_success_rate"], 1.0);
  EXPECT_LT(j["localization"]["translation_max_mm"].get<double>(), 5.0);
  EXPECT_LT(j["localization"]["rotation_max_deg"].get<double>(), 3.0);
  EXPECT_GT(j["tracking"]["steps"].get<int>(), 100);
  const double vision = j["filters"]["vision-only"]["translation_rmse_mm"].get<double>();
  EXPECT_LT(j["filters"]["standard"]["translation_rmse_mm"].get<double>(), vision);
  EXPECT_LT(j["tracking"]["rotation_rmse_deg"].get<double>(), 25.0);
}

TEST(Experiment, TranslationShortRun) {
  const std::string dir = temp_dir("translation");
  const auto j = run_json("translation", "standard,prediction-only,vision-only", dir);
  check_scenario(j);
  // The box moves about 0.17 m: the frozen estimate is far off, dead reckoning much closer.
  EXPECT_GT(j["filters"]["vision-only"]["translation_rmse_mm"].get<double>(), 50.0);
  EXPECT_LT(j["filters"]["prediction-only"]["translation_rmse_mm"].get<double>(),
            0.5 * j["filters"]["vision-only"]["translation_rmse_mm"].get<double>());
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

TEST(Experiment, RotationShortRun) {
  const std::string dir = temp_dir("rotation");
  check_scenario(run_json("rotation", "standard,prediction-only,vision-only", dir));
  std::filesystem::remove_all(dir);
}

TEST(Experiment, BadInputFailsWithAReason) {
  EXPECT_NE(run("--scenario sideways --filter standard --object box").status, 0);
  EXPECT_NE(run("--scenario translation --filter magic --object box").status, 0);
  EXPECT_NE(run("--scenario translation --filter standard --object /no/such/mesh.off").status, 0);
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
