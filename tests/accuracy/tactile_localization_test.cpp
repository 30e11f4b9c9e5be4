// Tactile-only localisation of the thesis box from contact points (a few per step, with the
// MUPF memory window), from the thesis prior around the contacts' centroid. Contacts only bound
// the faces they touch, so some poses stay ambiguous: the test asserts a modest floor.
#include <gtest/gtest.h>

#include <set>
#include <tuple>

#include "scenario.h"

using namespace vtloc;

TEST(TactileLocalization, ThesisBoxWithMemory) {
  const auto object = test::load_object("thesis_box");
  const int seeds =
      std::getenv("VTLOC_ACCURACY_SEEDS") ? std::atoi(std::getenv("VTLOC_ACCURACY_SEEDS")) : 20;
  int ok = 0;
  for (int s = 0; s < seeds; ++s) {
    std::mt19937_64 g(static_cast<std::uint64_t>(s) * 31 + 5);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::normal_distribution<double> n(0.0, 0.002);
    const double h = 0.5 * std::numbers::pi;
    const geometry::Pose truth = geometry::Pose::from_euler_zyx(
        geometry::Vector3(0.4 + 0.05 * u(g), 0.05 * u(g), 0.05 * u(g)), h * u(g), h * u(g),
        h * u(g));
    // 30 contacts on the side a hand can reach from its approach point (the faces seen from
    // there, with occlusion), 2 mm noise.
    const geometry::Vector3 hand(0.4, 0.35, 0.25);
    std::vector<geometry::Vector3> contacts;
    for (const auto& p :
         geometry::sample_visible(*object->caster, truth.inverse_transform(hand), 30, g))
      contacts.push_back(truth.transform(p.point) + geometry::Vector3(n(g), n(g), n(g)));
    mupf::FilterConfig cfg;
    cfg.particles = 300;
    cfg.seed = 500 + static_cast<std::uint64_t>(s);
    cfg.tactile.sigma = 0.002;
    geometry::Vector3 c = geometry::Vector3::Zero();
    for (const auto& p : contacts) c += p;
    cfg.prior.center = c / static_cast<double>(contacts.size());
    mupf::LocalizerOptions opt;
    opt.contacts_per_step = 4;
    opt.memory_window = 8;
    const auto r = mupf::localize(cfg, object->grid, {}, contacts, opt);
    const auto out = test::evaluate(*object, r.map, truth, 0.0);
    ok += out.success();
    // The box sides the contacts touch (their closest faces' normals at the truth).
    std::set<std::tuple<int, int, int>> sides;
    for (const auto& p : contacts) {
      std::size_t face = 0;
      object->exact->closest(truth.inverse_transform(p), face);
      const auto& f = object->mesh.faces[face];
      const geometry::Vector3 n =
          (object->mesh.vertices[f[1]] - object->mesh.vertices[f[0]])
              .cross(object->mesh.vertices[f[2]] - object->mesh.vertices[f[0]])
              .normalized();
      sides.insert({static_cast<int>(std::lround(n.x())), static_cast<int>(std::lround(n.y())),
                    static_cast<int>(std::lround(n.z()))});
    }
    std::printf("  tactile box seed %2d: dt %.1f mm, drot %.2f deg, %zu sides touched %s\n", s,
                1000 * out.translation_error, out.rotation_error_deg, sides.size(),
                out.success() ? "" : "FAIL");
    std::fflush(stdout);
  }
  const double rate = static_cast<double>(ok) / seeds;
  std::printf(
      "ACCURACY tactile thesis_box (30 contacts on the reachable side, 2 mm noise, 4 per step, "
      "memory 8): success %d/%d (%.0f %%)\n",
      ok, seeds, 100 * rate);
  EXPECT_GE(rate, 0.5);  // a modest floor: contacts are far less informative than a cloud
}
