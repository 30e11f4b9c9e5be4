// The grid cache: a miss builds and stores, the next call reads back the same node values as a
// fresh build; truncated, corrupted or foreign files are rebuilt with a warning; keys tell
// meshes and options apart; an unwritable directory only costs the store; concurrent writers
// leave one valid file; the directory follows VTLOC_CACHE_DIR, XDG_CACHE_HOME and HOME.
#include "vtloc/geometry/grid_cache.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>
#include <vector>

#include "test_util.h"
#include "vtloc/geometry/primitives.h"

namespace vtloc::geometry {
namespace {

namespace fs = std::filesystem;
using Status = GridCacheOutcome::Status;

GridOptions options() {
  GridOptions o;
  o.resolution = 24;
  o.margin = 0.02;
  o.band = 0.01;
  return o;
}

std::shared_ptr<const ExactBackend> bottle(double scale = 1.0) {
  TriangleMesh m = make_bottle(24);
  for (auto& v : m.vertices) v *= scale;
  return std::make_shared<const ExactBackend>(m);
}

bool same_nodes(const GridBackend& a, const GridBackend& b) {
  const auto x = a.node_values(), y = b.node_values();
  return x.size() == y.size() && std::equal(x.begin(), x.end(), y.begin());
}

std::vector<fs::path> files_in(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path());
  return out;
}

TEST(GridCache, StoresOnAMissAndReadsTheSameNodesBack) {
  test::TempDir dir;
  const fs::path cache = dir.path("cache");  // created by the store
  const auto exact = bottle();
  const GridBackend fresh(exact, options());
  GridCacheOutcome first, second;
  const auto built = load_or_build_grid(exact, options(), cache, first);
  EXPECT_EQ(first.status, Status::stored) << first.warning;
  EXPECT_TRUE(first.warning.empty());
  ASSERT_TRUE(fs::exists(first.file));
  EXPECT_EQ(files_in(cache).size(), 1u);  // no temporary file left behind
  const auto read = load_or_build_grid(exact, options(), cache, second);
  EXPECT_EQ(second.status, Status::hit) << second.warning;
  EXPECT_EQ(second.file, first.file);
  EXPECT_TRUE(same_nodes(fresh, *built));
  EXPECT_TRUE(same_nodes(fresh, *read));
  EXPECT_EQ(read->node_counts(), fresh.node_counts());
  EXPECT_EQ(read->band(), fresh.band());
  // Off: nothing is read or written.
  GridCacheOutcome off;
  const auto uncached = load_or_build_grid(exact, options(), {}, off);
  EXPECT_EQ(off.status, Status::off);
  EXPECT_TRUE(same_nodes(fresh, *uncached));
}

TEST(GridCache, UnusableFilesAreRebuiltWithAWarning) {
  test::TempDir dir;
  const fs::path cache = dir.path("cache");
  const auto exact = bottle();
  GridCacheOutcome o;
  load_or_build_grid(exact, options(), cache, o);
  const fs::path file = o.file;
  const auto size = fs::file_size(file);
  std::string bytes;
  {
    std::ifstream in(file, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  ASSERT_EQ(bytes.size(), size);
  auto rewrite = [&](const std::string& content) {
    std::ofstream(file, std::ios::binary | std::ios::trunc) << content;
  };
  const GridBackend fresh(exact, options());
  struct Case {
    std::string content, reason;
  };
  std::string flipped = bytes;
  flipped[bytes.size() / 2] ^= 0x10;
  std::string foreign = bytes;
  foreign[0] = 'X';
  for (const Case& c : {Case{bytes.substr(0, bytes.size() / 3), "truncated"},
                        Case{bytes.substr(0, 20), "truncated header"},
                        Case{flipped, "checksum mismatch"}, Case{foreign, "not a vtloc grid"},
                        Case{bytes + "x", "trailing bytes"}, Case{"", "not a vtloc grid"}}) {
    rewrite(c.content);
    GridCacheOutcome r;
    const auto grid = load_or_build_grid(exact, options(), cache, r);
    EXPECT_EQ(r.status, Status::rebuilt) << c.reason;
    EXPECT_NE(r.warning.find(c.reason), std::string::npos) << r.warning;
    EXPECT_TRUE(same_nodes(fresh, *grid)) << c.reason;
    GridCacheOutcome again;
    load_or_build_grid(exact, options(), cache, again);
    EXPECT_EQ(again.status, Status::hit) << c.reason << ": the rebuilt file replaced the bad one";
  }
}

TEST(GridCache, KeysTellMeshesAndOptionsApart) {
  test::TempDir dir;
  const fs::path cache = dir.path("cache");
  GridCacheOutcome a, b, c, d;
  load_or_build_grid(bottle(), options(), cache, a);
  load_or_build_grid(bottle(1.01), options(), cache, b);
  GridOptions other = options();
  other.band = 0.02;
  load_or_build_grid(bottle(), other, cache, c);
  GridOptions exact_build = options();
  exact_build.band = 0.0;
  load_or_build_grid(bottle(), exact_build, cache, d);
  for (const auto* o : {&a, &b, &c, &d}) EXPECT_EQ(o->status, Status::stored);
  EXPECT_EQ(files_in(cache).size(), 4u);
  // The far field is not part of the nodes: the same file serves both.
  GridOptions clamped = options();
  clamped.far_field = FarField::clamped;
  GridCacheOutcome e;
  const auto grid = load_or_build_grid(bottle(), clamped, cache, e);
  EXPECT_EQ(e.status, Status::hit);
  EXPECT_EQ(grid->far_field(), FarField::clamped);
}

TEST(GridCache, AnUnwritableDirectoryOnlyCostsTheStore) {
  test::TempDir dir;
  const fs::path blocker = dir.file("not-a-directory", "x");
  GridCacheOutcome o;
  const auto grid = load_or_build_grid(bottle(), options(), blocker / "cache", o);
  EXPECT_EQ(o.status, Status::unstored);
  EXPECT_NE(o.warning.find("cannot create"), std::string::npos) << o.warning;
  ASSERT_TRUE(grid);
  EXPECT_TRUE(same_nodes(GridBackend(bottle(), options()), *grid));
}

TEST(GridCache, ConcurrentWritersLeaveOneValidFile) {
  test::TempDir dir;
  const fs::path cache = dir.path("cache");
  const auto exact = bottle();
  std::vector<GridCacheOutcome> outcomes(4);
  std::vector<std::thread> threads;
  for (auto& o : outcomes)
    threads.emplace_back([&, out = &o] { load_or_build_grid(exact, options(), cache, *out); });
  for (auto& t : threads) t.join();
  for (const auto& o : outcomes) {
    EXPECT_TRUE(o.status == Status::stored || o.status == Status::hit) << o.warning;
    EXPECT_TRUE(o.warning.empty()) << o.warning;
  }
  EXPECT_EQ(files_in(cache).size(), 1u);
  GridCacheOutcome after;
  load_or_build_grid(exact, options(), cache, after);
  EXPECT_EQ(after.status, Status::hit) << after.warning;
}

TEST(GridCache, DirectoryFromTheEnvironment) {
  const auto keep = [](const char* name) {
    const char* v = std::getenv(name);
    return v ? std::optional<std::string>(v) : std::nullopt;
  };
  const auto cache = keep("VTLOC_CACHE_DIR"), xdg = keep("XDG_CACHE_HOME"), home = keep("HOME");
  setenv("VTLOC_CACHE_DIR", "/a/b", 1);
  setenv("XDG_CACHE_HOME", "/x", 1);
  setenv("HOME", "/h", 1);
  EXPECT_EQ(default_cache_dir(), fs::path("/a/b"));
  setenv("VTLOC_CACHE_DIR", "", 1);
  EXPECT_EQ(default_cache_dir(), fs::path("/x/vtloc"));
  unsetenv("XDG_CACHE_HOME");
  EXPECT_EQ(default_cache_dir(), fs::path("/h/.cache/vtloc"));
  unsetenv("HOME");
  EXPECT_EQ(default_cache_dir(), fs::path());
  auto restore = [](const char* name, const std::optional<std::string>& v) {
    if (v)
      setenv(name, v->c_str(), 1);
    else
      unsetenv(name);
  };
  restore("VTLOC_CACHE_DIR", cache);
  restore("XDG_CACHE_HOME", xdg);
  restore("HOME", home);
}

}  // namespace
}  // namespace vtloc::geometry
