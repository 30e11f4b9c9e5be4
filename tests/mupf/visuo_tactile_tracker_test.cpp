// Mismatch correction end to end: touch sees the object through a miscalibrated kinematic frame;
// after matching, the corrected contacts keep the main filter on the visual estimate.
#include "vtloc/mupf/visuo_tactile_tracker.h"

#include <gtest/gtest.h>

#include <memory>
#include <random>

#include "brute_force_backend.h"
#include "vtloc/geometry/primitives.h"

using namespace vtloc;

TEST(VisuoTactileTracker, CorrectedContactsAgreeWithVision) {
  const auto mesh = geometry::make_box(0.24, 0.17, 0.055);
  auto backend = std::make_shared<test::BruteForceBackend>(mesh);
  const geometry::Pose t_vis = geometry::Pose::from_euler_zyx({0.40, 0.00, 0.10}, 0.3, 0.0, 0.0);
  // Kinematic error: contacts appear shifted by 2 cm and rotated by 5 degrees about z.
  const geometry::Pose kin_error =
      geometry::Pose::from_euler_zyx({0.02, -0.01, 0.0}, 0.087, 0.0, 0.0);
  const geometry::Pose t_kin = kin_error * t_vis;
  mupf::FilterConfig cfg;
  cfg.particles = 40;
  cfg.tactile.sigma = 0.003;
  cfg.process_noise << 1e-6, 1e-6, 1e-6, 1e-5, 1e-5, 1e-5;
  cfg.memory = mupf::MemoryMode::motion_compensated;  // 3 contacts a cycle need the memory
  cfg.memory_window = 10;
  mupf::PointFilter main(cfg, backend);
  mupf::ParticleSet set(40);
  std::mt19937 g(3);
  std::normal_distribution<double> n(0.0, 1.0);
  for (auto& p : set) {
    p.state = t_vis.oplus((geometry::Vector6() << 0.002 * n(g), 0.002 * n(g), 0.002 * n(g),
                           0.01 * n(g), 0.01 * n(g), 0.01 * n(g))
                              .finished());
    p.covariance =
        (geometry::Vector6() << 1e-4, 1e-4, 1e-4, 3e-3, 3e-3, 3e-3).finished().asDiagonal();
  }
  main.initialise(set);
  // The auxiliary filter must move from the visual pose to the kinematic one: larger noise.
  mupf::FilterConfig aux = cfg;
  aux.process_noise << 2e-5, 2e-5, 2e-5, 3e-4, 3e-4, 3e-4;
  mupf::VisuoTactileTracker tracker(main, aux);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto contacts = [&](const geometry::Pose& pose) {
    std::vector<geometry::Vector3> c;  // fingertips on the top and the +x / +y faces
    c.push_back(pose.transform({0.10 * u(g), 0.07 * u(g), 0.0275}));
    c.push_back(pose.transform({0.12, 0.07 * u(g), 0.02 * u(g)}));
    c.push_back(pose.transform({0.10 * u(g), 0.085, 0.02 * u(g)}));
    return c;
  };
  mupf::MotionInput still;
  still.dt = 1.0;
  for (int k = 0; k < 40; ++k) tracker.match(contacts(t_kin), still);
  tracker.finish_matching();
  ASSERT_TRUE(tracker.correction().known());
  EXPECT_LT((tracker.auxiliary().map_estimate().position - t_kin.position).norm(), 0.006);
  EXPECT_LT(geometry::rotation_angle_between(tracker.auxiliary().map_estimate().orientation,
                                             t_kin.orientation),
            0.03);
  for (int k = 0; k < 10; ++k) tracker.track(contacts(t_kin), still);
  // The main filter still agrees with vision, although the raw contacts are off by 2 cm / 5°.
  EXPECT_LT((tracker.main().map_estimate().position - t_vis.position).norm(), 0.006);
  EXPECT_LT(geometry::rotation_angle_between(tracker.main().map_estimate().orientation,
                                             t_vis.orientation),
            0.03);
}
