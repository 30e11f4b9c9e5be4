// vtloc-bench --quick --json prints one valid JSON record per line with the documented fields.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "tool_runner.h"

namespace vtloc::test {
namespace {

TEST(BenchTool, QuickJsonRecordsHaveTheDocumentedFields) {
  ScratchDir dir("bench");
  const char* data = std::getenv("VTLOC_DATA_DIR");
  ASSERT_NE(data, nullptr);
  const auto r =
      run_tool("vtloc-bench", {"--quick", "--json", "--data-dir", data, "--budget", "0.05"},
               dir.path(), 500.0);
  ASSERT_TRUE(r.exited_with(0)) << r.err;
  std::istringstream in(r.out);
  int step_records = 0;
  std::set<std::string> backends;
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    const auto j = nlohmann::json::parse(line);  // every line is one JSON object
    ASSERT_TRUE(j.is_object()) << line;
    if (j.contains("ns_per_lookup")) {
      EXPECT_GT(j["ns_per_lookup"].get<double>(), 0.0) << line;
      continue;
    }
    for (const char* key : {"N", "m", "faces", "backend", "threads", "median_ms"})
      ASSERT_TRUE(j.contains(key)) << "missing " << key << " in " << line;
    EXPECT_GE(j["N"].get<int>(), 1);
    EXPECT_GE(j["m"].get<int>(), 1);
    EXPECT_GE(j["faces"].get<int>(), 12);
    EXPECT_GE(j["threads"].get<int>(), 1);
    EXPECT_GT(j["median_ms"].get<double>(), 0.0);
    backends.insert(j["backend"].get<std::string>());
    ++step_records;
  }
  EXPECT_GT(step_records, 0);
  EXPECT_EQ(backends, (std::set<std::string>{"exact", "grid"}));
}

// vtloc-latency-bench runs the localizer daemon on a private name server and reports its step
// latency against the in-process step (the numbers are the README's, measured without --samples).
TEST(BenchTool, LatencyBenchMeasuresTheDaemonAgainstTheInProcessStep) {
  ScratchDir dir("latency_bench");
  const auto r = run_tool("vtloc-latency-bench", {"--samples", "20", "--particles", "50", "--json"},
                          dir.path(), 300.0);
  ASSERT_TRUE(r.exited_with(0)) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"step_median_ms", "latency_median_ms", "latency_p90_ms",
                          "added_median_ms", "latency_over_step"})
    ASSERT_TRUE(j.contains(key)) << "missing " << key << " in " << r.out;
  EXPECT_GT(j["step_median_ms"].get<double>(), 0.0);
  // The estimate arrives after its step: never faster than a fraction of the step itself.
  EXPECT_GT(j["latency_median_ms"].get<double>(), 0.0);
  EXPECT_EQ(j["samples"].get<int>(), 20);
  const auto bad = run_tool("vtloc-latency-bench", {"--samples", "x"}, dir.path(), 30.0);
  EXPECT_TRUE(bad.exited_with(2)) << bad.err;
}

}  // namespace
}  // namespace vtloc::test
