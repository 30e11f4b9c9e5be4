// Every tool answers --help with exit 0, and bad input with exit 1 or 2 (never a signal) and a
// one-line reason on stderr that names the problem.
#include <gtest/gtest.h>

#include "tool_runner.h"

namespace vtloc::test {
namespace {

TEST(ToolHelp, EveryToolPrintsHelpAndExitsZero) {
  ScratchDir dir("help");
  for (const char* tool : {"vtloc-sample-cloud", "vtloc-localize", "vtloc-bench",
                           "vtloc-experiment", "vtloc-server", "vtloc", "vtloc-simulator"}) {
    ASSERT_TRUE(std::filesystem::exists(tool_path(tool))) << tool << " not built";
    const auto r = run_tool(tool, {"--help"}, dir.path());
    EXPECT_TRUE(r.exited_with(0)) << tool << ": exit " << r.exit_code << " signal " << r.signal;
    EXPECT_NE(r.out.find("--"), std::string::npos) << tool << " --help lists no options";
  }
}

struct BadInput {
  std::string name;  // test label
  std::string tool;
  std::vector<std::string> args;
  std::string reason;  // expected in the stderr line
};
void PrintTo(const BadInput& c, std::ostream* os) { *os << c.tool << " (" << c.name << ")"; }

// Files the cases refer to, written into the scratch directory as @name@.
void write_inputs(const ScratchDir& dir) {
  const std::string header3 =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nend_header\n";
  dir.write("nan.ply", header3 + "nan 0 0\n0 nan 0\n0 0 nan\n");
  dir.write("empty.ply",
            "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\n"
            "property float z\nend_header\n");
  dir.write("noxyz.ply",
            "ply\nformat ascii 1.0\nelement vertex 2\nproperty float u\nend_header\n1\n2\n");
  dir.write("truncated.ply",
            "ply\nformat binary_little_endian 1.0\nelement vertex 100\nproperty double x\n"
            "property double y\nproperty double z\nend_header\nabc");
  dir.write("garbage.ply", "this is not a ply file\n");
  dir.write("text.ply", header3 + "0 0 0\n1 one 1\n2 2 2\n");
  dir.write("good.ply", header3 + "0 0 0\n0.01 0 0\n0 0.01 0\n");
  dir.write("bad.csv", "0.1,0.2\n");
}

class ToolBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(ToolBadInput, ExitsNonZeroWithOneLineReason) {
  const auto& c = GetParam();
  ScratchDir dir("bad-" + c.name);
  write_inputs(dir);
  std::vector<std::string> args;
  for (auto a : c.args) {
    if (a.size() > 2 && a.front() == '@' && a.back() == '@')
      a = dir.file(a.substr(1, a.size() - 2));
    args.push_back(a);
  }
  const auto r = run_tool(c.tool, args, dir.path(), 60.0);
  ASSERT_FALSE(r.signaled) << c.tool << " died of signal " << r.signal << "; stderr: " << r.err;
  EXPECT_TRUE(r.exit_code == 1 || r.exit_code == 2) << "exit " << r.exit_code << "; " << r.err;
  const auto lines = r.err_lines();
  ASSERT_EQ(lines.size(), 1u) << "stderr:\n" << r.err;
  // Tools print "<tool>: why"; RFModule daemons "/<tool>: configuration failed: why".
  EXPECT_TRUE(lines[0].rfind(c.tool + ":", 0) == 0 || lines[0].rfind("/" + c.tool + ":", 0) == 0)
      << lines[0];
  EXPECT_NE(lines[0].find(c.reason), std::string::npos)
      << "expected '" << c.reason << "' in: " << lines[0];
}

const std::vector<std::string> kLoc = {"--mesh", "thesis_box", "--quiet"};
std::vector<std::string> loc(std::vector<std::string> extra) {
  auto a = kLoc;
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}
std::vector<std::string> sample(std::vector<std::string> extra) {
  std::vector<std::string> a = {"--object", "thesis_box", "--out", "@out.ply@"};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, ToolBadInput,
    ::testing::Values(
        BadInput{"localize_missing_file", "vtloc-localize", loc({"--cloud", "@nope.ply@"}),
                 "nope.ply"},
        BadInput{"localize_all_nan", "vtloc-localize", loc({"--cloud", "@nan.ply@"}), "finite"},
        BadInput{"localize_empty", "vtloc-localize", loc({"--cloud", "@empty.ply@"}), "empty.ply"},
        BadInput{"localize_no_xyz", "vtloc-localize", loc({"--cloud", "@noxyz.ply@"}), "noxyz.ply"},
        BadInput{"localize_truncated", "vtloc-localize", loc({"--cloud", "@truncated.ply@"}),
                 "truncated"},
        BadInput{"localize_not_ply", "vtloc-localize", loc({"--cloud", "@garbage.ply@"}),
                 "garbage.ply"},
        BadInput{"localize_text_value", "vtloc-localize", loc({"--cloud", "@text.ply@"}),
                 "text.ply"},
        BadInput{"localize_bad_csv", "vtloc-localize", loc({"--contacts", "@bad.csv@"}), "bad.csv"},
        BadInput{"localize_unknown_flag", "vtloc-localize",
                 loc({"--cloud", "@good.ply@", "--frobnicate"}), "--frobnicate"},
        BadInput{"localize_bad_number", "vtloc-localize",
                 loc({"--cloud", "@good.ply@", "--particles", "12x"}), "--particles"},
        BadInput{"localize_negative_count", "vtloc-localize",
                 loc({"--cloud", "@good.ply@", "--steps", "-3"}), "--steps"},
        BadInput{"localize_nan_radius", "vtloc-localize",
                 loc({"--cloud", "@good.ply@", "--prior-radius", "nan"}), "radius"},
        BadInput{"localize_unknown_mesh",
                 "vtloc-localize",
                 {"--mesh", "no_such_object", "--cloud", "@good.ply@"},
                 "no_such_object"},
        BadInput{"localize_no_data", "vtloc-localize", loc({}), "--cloud"},
        BadInput{"sample_unknown_flag", "vtloc-sample-cloud", sample({"--frobnicate"}),
                 "--frobnicate"},
        BadInput{"sample_bad_number", "vtloc-sample-cloud", sample({"--points", "abc"}),
                 "--points"},
        BadInput{"sample_nan_noise", "vtloc-sample-cloud", sample({"--noise", "nan"}), "--noise"},
        BadInput{"sample_short_pose", "vtloc-sample-cloud", sample({"--pose", "1,2,3"}), "--pose"},
        BadInput{"sample_unknown_object",
                 "vtloc-sample-cloud",
                 {"--object", "no_such_object", "--out", "@out.ply@"},
                 "no_such_object"},
        BadInput{"sample_malformed_mesh",
                 "vtloc-sample-cloud",
                 {"--object", "@garbage.ply@", "--out", "@out.ply@"},
                 "garbage.ply"},
        BadInput{"sample_unwritable",
                 "vtloc-sample-cloud",
                 {"--object", "thesis_box", "--out", "/nonexistent-dir/x.ply"},
                 "nonexistent"},
        BadInput{"bench_unknown_flag", "vtloc-bench", {"--frobnicate"}, "--frobnicate"},
        BadInput{"experiment_unknown_flag", "vtloc-experiment", {"--frobnicate"}, "--frobnicate"},
        BadInput{"server_unknown_flag", "vtloc-server", {"--frobnicate"}, "--frobnicate"},
        BadInput{"server_bad_port", "vtloc-server", {"--socket", "notaport"}, "notaport"},
        BadInput{"vtloc_unknown_command", "vtloc", {"frobnicate"}, "frobnicate"},
        BadInput{"simulator_unknown_flag", "vtloc-simulator", {"--frobnicate", "1"}, "frobnicate"},
        BadInput{"simulator_bad_number", "vtloc-simulator", {"--seed", "abc"}, "seed"},
        BadInput{"simulator_unknown_object",
                 "vtloc-simulator",
                 {"--object", "no_such_object"},
                 "no_such_object"}),
    [](const auto& info) { return info.param.name; });

// "--budget soon" used to be read with atof as 0 s and start the full sweep (minutes).
TEST(ToolBadInputBench, BadBudgetIsRejected) {
  ScratchDir dir("bad-bench-budget");
  const auto r = run_tool("vtloc-bench", {"--budget", "soon"}, dir.path(), 20.0);
  ASSERT_FALSE(r.signaled) << "still running after 20 s (killed)";
  EXPECT_TRUE(r.exit_code == 1 || r.exit_code == 2) << "exit " << r.exit_code;
  EXPECT_EQ(r.err_lines().size(), 1u) << r.err;
}

}  // namespace
}  // namespace vtloc::test
