// SettingsReader: typed, range-checked reads, each error located at the key's file and line
// (or the command line), with the group named.
#include "vtloc/ports/settings_reader.h"

#include <gtest/gtest.h>

#include <cstdint>

#include "config_error.h"
#include "temp_dir.h"
#include "vtloc/ports/ini_error.h"

namespace vp = vtloc::ports;

TEST(SettingsReader, ValuesWithinTheirRangesPass) {
  TempDir dir;
  dir.write("s.ini", "rate 2.5\nzero 0\nn 7\nmode fast\nv (1 2 3)\n[g]\nq 0 0.5 1\n");
  vp::ResourceFinder rf;
  ASSERT_TRUE(rf.configure({"--from", (dir.path() / "s.ini").string()}));
  const vp::SettingsReader top(rf);
  EXPECT_DOUBLE_EQ(top.positive("rate", 1.0), 2.5);
  EXPECT_DOUBLE_EQ(top.positive("absent", 1.5), 1.5);
  EXPECT_DOUBLE_EQ(top.non_negative("zero", 1.0), 0.0);
  EXPECT_DOUBLE_EQ(top.in_range("rate", 0, 2.5, 3.0), 2.5);  // bounds are inclusive
  EXPECT_EQ(top.integer("n", 0, 7, 7), 7);
  EXPECT_EQ(top.choice("mode", "slow", {"slow", "fast"}), "fast");
  EXPECT_EQ(top.finite_numbers("v", {0, 0, 0}), (std::vector<double>{1, 2, 3}));
  const vp::SettingsReader g(rf.findNestedResourceFinder("g"), "g");
  EXPECT_EQ(g.non_negative_numbers("q", {1, 1, 1}), (std::vector<double>{0, 0.5, 1}));
  EXPECT_EQ(g.fraction("absent", 0.25), 0.25);
}

TEST(SettingsReader, ErrorsNameFileLineGroupAndValue) {
  TempDir dir;
  dir.write("s.ini", "rate -1\nn 12\nmode medium\nv (1 nan 3)\n[g]\nq 0 -0.5 1\nf 1.5\n");
  vp::ResourceFinder rf;
  const std::string file = (dir.path() / "s.ini").string();
  ASSERT_TRUE(rf.configure({"--from", file, "--cli", "0"}));
  const vp::SettingsReader top(rf);
  const vp::SettingsReader g(rf.findNestedResourceFinder("g"), "g");
  EXPECT_EQ(error_of([&] { top.positive("rate", 1); }), file + ":1: rate must be > 0, got -1");
  EXPECT_EQ(error_of([&] { top.non_negative("rate", 1); }), file + ":1: rate must be >= 0, got -1");
  EXPECT_EQ(error_of([&] { top.positive("cli", 1); }), "<command line>: cli must be > 0, got 0");
  EXPECT_EQ(error_of([&] { top.integer("n", 0, 1, 10); }),
            file + ":2: n must be in [1, 10], got 12");
  EXPECT_EQ(error_of([&] {
              top.choice("mode", "slow", {"slow", "fast"});
            }),
            file + ":3: mode must be one of slow, fast, got 'medium'");
  EXPECT_EQ(error_of([&] {
              top.finite_numbers("v", {0, 0, 0});
            }),
            file + ":4: v must be 3 finite numbers");
  EXPECT_EQ(error_of([&] {
              g.non_negative_numbers("q", {0, 0, 0});
            }),
            file + ":6: [g] q must be 3 numbers >= 0");
  EXPECT_EQ(error_of([&] { g.fraction("f", 0); }), file + ":7: [g] f must be in [0, 1], got 1.5");
  EXPECT_EQ(error_of([&] { g.fail("", "is inconsistent"); }), file + ": [g] is inconsistent");
}
