// What the free-space term buys on open meshes (scans with holes), where it works by rays from
// the probes to the camera: sparse, noisy visible-side clouds (20 points, 5 mm noise, 5 %
// outliers) of the thesis box without one end face, localised with and without the term (same
// trials, same seeds). VTLOC_OPEN_MESH_POINTS, _NOISE_MM and _CLOSED=1 (the closed box, signed
// rule) vary the setting.
#include <gtest/gtest.h>

#include <cstdio>

#include "scenario.h"
#include "vtloc/geometry/mesh_ops.h"

using namespace vtloc;

namespace {

// The thesis box (0.24 x 0.17 x 0.055 m) without its two +x end triangles, as a scan that
// missed one side.
geometry::TriangleMesh open_box() {
  geometry::TriangleMesh m = geometry::make_preset("thesis_box");
  const double end = geometry::bounding_box(m).max().x();
  std::erase_if(m.faces, [&](const auto& f) {
    for (const auto i : f)
      if (m.vertices[i].x() < end - 1e-9) return false;
    return true;
  });
  return m;
}

int env_int(const char* name, int fallback) {
  const char* s = std::getenv(name);
  return s ? std::atoi(s) : fallback;
}

}  // namespace

TEST(OpenMeshFreeSpace, RemovesFlipsOnSparseClouds) {
  const bool closed = env_int("VTLOC_OPEN_MESH_CLOSED", 0) != 0;  // the closed box, to compare
  const auto object =
      test::make_object("open_box", closed ? geometry::make_preset("thesis_box") : open_box(),
                        geometry::symmetries_for_object("thesis_box"));
  ASSERT_EQ(object->exact->is_closed(), closed);
  const double noise = 0.001 * env_int("VTLOC_OPEN_MESH_NOISE_MM", 5);
  const int seeds = env_int("VTLOC_ACCURACY_SEEDS", 20);
  const std::size_t points = static_cast<std::size_t>(env_int("VTLOC_OPEN_MESH_POINTS", 20));
  int ok[2] = {0, 0}, flips[2] = {0, 0};
  for (int s = 0; s < seeds; ++s) {
    const test::Trial trial =
        test::make_visual_trial(*object, static_cast<std::uint64_t>(s), points, noise, 0.05);
    for (int with = 0; with < 2; ++with) {
      mupf::FilterConfig cfg;
      cfg.particles = 300;
      cfg.seed = 1000 + static_cast<std::uint64_t>(s);
      geometry::Vector3 centroid = geometry::Vector3::Zero();
      for (const auto& p : trial.cloud) centroid += p;
      cfg.prior.center = centroid / static_cast<double>(trial.cloud.size());
      mupf::LocalizerOptions opt = test::visual_options(*object);
      ASSERT_TRUE(opt.free_space.rays || closed);
      if (!with) opt.free_space = {};
      const mupf::LocalizationResult r = mupf::localize(cfg, object->grid, trial.cloud, {}, opt);
      const test::Outcome out = test::evaluate(*object, r.map, trial.truth, 0.0);
      ok[with] += out.success();
      // Nearer the fit of the opposite face than the true one (half the 55 mm thickness).
      flips[with] += out.translation_error > 0.0275;
      std::printf("  seed %2d %-7s: dt %.1f mm, drot %.1f deg %s\n", s, with ? "with" : "without",
                  1000 * out.translation_error, out.rotation_error_deg,
                  out.success() ? "" : "FAIL");
      std::fflush(stdout);
    }
  }
  std::printf(
      "ACCURACY open box, %zu points: success without the free-space term %d/%d (%d flipped), "
      "with it (rays) %d/%d (%d flipped)\n",
      points, ok[0], seeds, flips[0], ok[1], seeds, flips[1]);
  // Measured (20 seeds, 20 points): 10/20 with 6 flips without the term, 11/20 with 2 flips with
  // it; the closed box with the signed rule (VTLOC_OPEN_MESH_CLOSED=1): 6/20, 5 -> 8/20, 1.
  EXPECT_GE(ok[1], ok[0]);
  EXPECT_LT(flips[1], flips[0]);
}
