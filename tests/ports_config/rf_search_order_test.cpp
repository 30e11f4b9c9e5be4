// ResourceFinder::findFile's search order, rule by rule, against YARP 3.12.3's
// ResourceFinder.cpp (findFileBaseInner, configureProp): the same file name in several roots,
// and the one found. Expected results are YARP's, read from its source.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "isolated_env.h"
#include "temp_dir.h"
#include "vtloc/ports/resource_finder.h"

namespace vp = vtloc::ports;
namespace fs = std::filesystem;

namespace {

// Writes `name` into every directory of `order`, then checks that findFile finds them in that
// order, removing each winner to reveal the next; nothing is left at the end.
void expect_order(const TempDir& dir, const vp::ResourceFinder& rf, const std::string& name,
                  const std::vector<fs::path>& order) {
  for (const auto& d : order) dir.write((d / name).lexically_relative(dir.path()).string(), "x");
  for (const auto& d : order) {
    EXPECT_EQ(rf.findFile(name), (d / name).string());
    fs::remove(d / name);
  }
  EXPECT_EQ(rf.findFile(name), "");
}

// A path.d bundle file listing `roots` under [search NAME].
std::string bundle(const std::string& name, const std::vector<fs::path>& roots) {
  std::string text = "[search " + name + "]\npath";
  for (const auto& r : roots) {
    text += ' ';  // not `" " + string`: GCC 12 -O3 reports a false -Wrestrict on it
    text += r.string();
  }
  return text + "\n";
}

}  // namespace

// No main config file, a context, YARP_ROBOT_NAME unset: cwd, robots/default of every root,
// contexts/<ctx> of every root (the config home's included), the roots; each list in the order
// config home, data home, sysadmin, installed, path.d, then vtloc's conf/ last.
TEST(RfSearchOrder, EveryStepAndRootInOrder) {
  TempDir dir;
  IsolatedEnv env(dir.path());
  const fs::path& root = dir.path();
  dir.write("inst2/config/path.d/bundle.ini", bundle("b", {root / "pd1", root / "pd2"}));
  const std::vector<fs::path> roots = {root / "userconf", root / "user",   root / "etc",
                                       root / "inst1",    root / "inst2",  root / "pd1",
                                       root / "pd2",      root / "project"};
  std::vector<fs::path> order = {root / "cwd"};
  for (const auto& r : roots) order.push_back(r / "robots" / "default");
  for (const auto& r : roots) order.push_back(r / "contexts" / "ctx");
  order.insert(order.end(), roots.begin(), roots.end());
  vp::ResourceFinder rf;
  ASSERT_TRUE(rf.configure({"--context", "ctx"}));
  expect_order(dir, rf, "f.txt", order);
  EXPECT_EQ(rf.searchPath(), order);
}

// robots/$YARP_ROBOT_NAME when set; robots/default only when unset; set but empty: robots/.
TEST(RfSearchOrder, RobotDirectoryFollowsYarpRobotName) {
  TempDir dir;
  IsolatedEnv env(dir.path());
  const fs::path& root = dir.path();
  dir.write("inst2/robots/default/r.txt", "x");
  dir.write("inst1/robots/icub/r.txt", "x");
  dir.write("etc/robots/r.txt", "x");
  dir.write("user/contexts/ctx/r.txt", "x");  // robots come before contexts
  vp::ResourceFinder rf;
  ASSERT_TRUE(rf.configure({"--context", "ctx"}));
  EXPECT_EQ(rf.findFile("r.txt"), (root / "inst2/robots/default/r.txt").string());
  ::setenv("YARP_ROBOT_NAME", "icub", 1);
  EXPECT_EQ(rf.findFile("r.txt"), (root / "inst1/robots/icub/r.txt").string());
  fs::remove(root / "inst1/robots/icub/r.txt");
  // robots/default is not a fallback for a named robot: the context is next.
  EXPECT_EQ(rf.findFile("r.txt"), (root / "user/contexts/ctx/r.txt").string());
  ::setenv("YARP_ROBOT_NAME", "", 1);
  EXPECT_EQ(rf.findFile("r.txt"), (root / "etc/robots/r.txt").string());
}

// --from found in the working directory: "near main" (its directory, right after the cwd)
// and no contexts, for every later lookup too.
TEST(RfSearchOrder, FromFoundInWorkingDirectorySkipsContexts) {
  TempDir dir;
  IsolatedEnv env(dir.path());
  const fs::path& root = dir.path();
  dir.write("cwd/sub/mod.ini", "a 1\n");
  dir.write("user/contexts/ctx/mod.ini", "a 2\n");
  vp::ResourceFinder rf;
  ASSERT_TRUE(rf.configure({"--context", "ctx", "--from", "sub/mod.ini"}));
  EXPECT_EQ(rf.getInt("a", 0), 1);
  EXPECT_EQ(rf.configFile(), (root / "cwd/sub/mod.ini").string());
  expect_order(dir, rf, "f.txt",
               {root / "cwd", root / "cwd/sub", root / "inst1/robots/default", root / "userconf",
                root / "project"});
  dir.write("user/contexts/ctx/g.txt", "x");
  EXPECT_EQ(rf.findFile("g.txt"), "");  // the context is never searched
  EXPECT_EQ(rf.getHomeContextPath(), (root / "cwd/sub").string());
  // A nested finder shares the rule (YARP's shares its state).
  EXPECT_EQ(rf.findNestedResourceFinder("none").findFile("g.txt"), "");
}

// The same through setDefaultConfigFile, and for an absolute --from (YARP's working-directory
// check passes an absolute name as itself).
TEST(RfSearchOrder, DefaultOrAbsoluteMainFileSkipsContextsToo) {
  TempDir dir;
  IsolatedEnv env(dir.path());
  const fs::path& root = dir.path();
  dir.write("cwd/mod.ini", "a 1\n");
  dir.write("elsewhere/abs.ini", "a 3\n");
  dir.write("elsewhere/near.txt", "x");
  dir.write("user/contexts/ctx/g.txt", "x");
  dir.write("user/contexts/ctx/near.txt", "x");
  vp::ResourceFinder by_default;
  by_default.setDefaultContext("ctx");
  by_default.setDefaultConfigFile("mod.ini");
  ASSERT_TRUE(by_default.configure(std::vector<std::string>{}));
  EXPECT_EQ(by_default.findFile("g.txt"), "");
  vp::ResourceFinder absolute;
  ASSERT_TRUE(absolute.configure(
      {"--context", "ctx", "--from", (root / "elsewhere/../elsewhere/abs.ini").string()}));
  EXPECT_EQ(absolute.getInt("a", 0), 3);
  EXPECT_EQ(absolute.findFile("g.txt"), "");
  EXPECT_EQ(absolute.findFile("near.txt"), (root / "elsewhere/near.txt").string());
  EXPECT_EQ(absolute.findFile((root / "inst1/none.txt").string()), "");  // absolute: only itself
  EXPECT_EQ(absolute.findFile((root / "cwd/mod.ini").string()), (root / "cwd/mod.ini").string());
}

// --from found anywhere but the working directory: contexts are searched and the main file's
// directory is not searched as such (here the config home: robots/default comes first).
TEST(RfSearchOrder, FromFoundElsewhereKeepsContextsAndNoNearMain) {
  TempDir dir;
  IsolatedEnv env(dir.path());
  const fs::path& root = dir.path();
  dir.write("userconf/mod.ini", "a 4\n");
  vp::ResourceFinder rf;
  ASSERT_TRUE(rf.configure({"--context", "ctx", "--from", "mod.ini"}));
  EXPECT_EQ(rf.getInt("a", 0), 4);
  expect_order(dir, rf, "f.txt",
               {root / "cwd", root / "etc/robots/default", root / "userconf/contexts/ctx",
                root / "userconf"});
  EXPECT_EQ(rf.getHomeContextPath(), (root / "user/contexts/ctx").string());
}

// [import CONTEXT FILE] asks a fresh finder: the importing file was found in the working
// directory, yet FILE is found in CONTEXT.
TEST(RfSearchOrder, ImportUsesAFreshFinder) {
  TempDir dir;
  IsolatedEnv env(dir.path());
  dir.write("cwd/mod.ini", "[import other inc.ini]\na 1\n");
  dir.write("user/contexts/other/inc.ini", "b 2\n");
  vp::ResourceFinder rf;
  ASSERT_TRUE(rf.configure({"--context", "ctx", "--from", "mod.ini"}));
  EXPECT_EQ(rf.getInt("a", 0), 1);
  EXPECT_EQ(rf.getInt("b", 0), 2);
}

// path.d: only the first YARP_DATA_DIRS entry holding config/path.d is read; its *.ini files
// in name order, as one text (each ends with `[]`); only bundles listed by [search NAME].
TEST(RfSearchOrder, PathDRootsFromTheFirstInstalledPathD) {
  TempDir dir;
  IsolatedEnv env(dir.path());
  const fs::path& root = dir.path();
  dir.write("inst1/config/path.d/c.ini", bundle("second", {root / "pdB"}));
  // a.ini ends inside group `open`, which b.ini's `path` would join without the `[]`.
  dir.write("inst1/config/path.d/a.ini", bundle("first", {root / "pdA"}) + "[search open]\n");
  dir.write("inst1/config/path.d/b.ini", "path " + (root / "pdGlued").string() + "\n");
  dir.write("inst1/config/path.d/d.txt", bundle("txt", {root / "pdTxt"}));
  dir.write("inst1/config/path.d/e.ini", "[unlisted]\npath " + (root / "pdU").string() + "\n");
  dir.write("inst2/config/path.d/z.ini", bundle("later", {root / "pdLater"}));
  dir.write("etc/config/path.d/s.ini", bundle("sysadmin", {root / "pdEtc"}));
  dir.write("user/config/path.d/u.ini", bundle("user", {root / "pdUser"}));
  vp::ResourceFinder rf;
  ASSERT_TRUE(rf.configure({"--context", "ctx"}));
  expect_order(dir, rf, "f.txt", {root / "inst2", root / "pdA", root / "pdB", root / "project"});
  for (const char* ignored : {"pdGlued", "pdTxt", "pdU", "pdLater", "pdEtc", "pdUser"}) {
    dir.write(std::string(ignored) + "/f.txt", "x");
  }
  EXPECT_EQ(rf.findFile("f.txt"), "");
  // path.d roots hold robots/ and contexts/ too, after the installed dirs'.
  expect_order(dir, rf, "h.txt",
               {root / "inst2/robots/default", root / "pdB/robots/default",
                root / "pdA/contexts/ctx", root / "userconf"});
}
