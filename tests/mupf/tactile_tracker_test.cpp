// The library's tactile tracker: mismatch correction end to end (touch sees the object through a
// miscalibrated kinematic frame; after matching, the corrected contacts keep the main filter on
// the visual estimate, also while the object is pushed), the estimate options, and its refusals.
#include "vtloc/mupf/tactile_tracker.h"

#include <gtest/gtest.h>

#include <memory>
#include <random>

#include "brute_force_backend.h"
#include "vtloc/geometry/primitives.h"
#include "vtloc/mupf/prior.h"

using namespace vtloc;

namespace {

struct TrackingScene {
  std::shared_ptr<test::BruteForceBackend> backend =
      std::make_shared<test::BruteForceBackend>(geometry::make_box(0.24, 0.17, 0.055));
  geometry::Pose t_vis = geometry::Pose::from_euler_zyx({0.40, 0.00, 0.10}, 0.3, 0.0, 0.0);
  mupf::FilterConfig cfg;
  std::mt19937 g{3};
  std::uniform_real_distribution<double> u{-1.0, 1.0};

  TrackingScene() {
    cfg.particles = 40;
    cfg.tactile.sigma = 0.003;
    // The auxiliary filter must move from the visual pose to the kinematic one.
    cfg.process_noise << 2e-5, 2e-5, 2e-5, 3e-4, 3e-4, 3e-4;
    cfg.memory = mupf::MemoryMode::motion_compensated;  // 3 contacts a cycle need the memory
    cfg.memory_window = 10;
  }
  mupf::TactileTracker tracker(mupf::TactileTrackerOptions options) {
    return mupf::TactileTracker(
        cfg, backend, t_vis, mupf::particles_around(t_vis, cfg.particles, 0.002, 0.01, 7), options);
  }
  std::vector<geometry::Vector3> contacts(const geometry::Pose& pose) {
    std::vector<geometry::Vector3> c;  // fingertips on the top and the +x / +y faces
    c.push_back(pose.transform({0.10 * u(g), 0.07 * u(g), 0.0275}));
    c.push_back(pose.transform({0.12, 0.07 * u(g), 0.02 * u(g)}));
    c.push_back(pose.transform({0.10 * u(g), 0.085, 0.02 * u(g)}));
    return c;
  }
};

double position_error(const geometry::Pose& a, const geometry::Pose& b) {
  return (a.position - b.position).norm();
}

}  // namespace

TEST(TactileTracker, CorrectedContactsAgreeWithVisionWhileThePushMovesTheObject) {
  TrackingScene s;
  // Kinematic error: contacts appear shifted by 2 cm and rotated by 5 degrees about z, an error
  // that moves with the hand (as an encoder offset does): E_k = D_k E₀ D_k⁻¹.
  const geometry::Pose e0 = geometry::Pose::from_euler_zyx({0.02, -0.01, 0.0}, 0.087, 0.0, 0.0);
  mupf::TactileTracker tracker = s.tracker({true, true, mupf::MismatchFrame::hand});
  mupf::MotionInput still;
  still.dt = 1.0;
  for (int k = 0; k < 40; ++k) tracker.match(s.contacts(e0 * s.t_vis), still);
  ASSERT_TRUE(tracker.correction().known());
  const geometry::Pose t_kin = e0 * s.t_vis;
  EXPECT_LT(position_error(tracker.auxiliary().mean_estimate(), t_kin), 0.006);
  EXPECT_LT(geometry::rotation_angle_between(tracker.auxiliary().mean_estimate().orientation,
                                             t_kin.orientation),
            0.03);
  // Push by 1 cm a cycle along root x for 8 cycles.
  geometry::Pose d = geometry::Pose::identity();
  mupf::MotionInput step;
  step.dt = 1.0;
  step.displacement.position = geometry::Vector3(0.01, 0.0, 0.0);
  for (int k = 0; k < 8; ++k) {
    d = step.displacement * d;
    const geometry::Pose ek = d * e0 * d.inverse();
    tracker.track(s.contacts(ek * d * s.t_vis), step);
  }
  // The main filter still agrees with vision, although the raw contacts are off by 2 cm / 5°.
  const geometry::Pose truth = d * s.t_vis;
  EXPECT_LT(position_error(tracker.estimate(), truth), 0.006);
  EXPECT_LT(geometry::rotation_angle_between(tracker.estimate().orientation, truth.orientation),
            0.03);
  EXPECT_EQ(tracker.estimate().position, tracker.main().mean_estimate().position);
}

TEST(TactileTracker, RootFrameCorrectionHoldsUnderACalibrationError) {
  TrackingScene s;
  // An error fixed in the root frame (camera calibration): E stays E₀ while the object moves.
  const geometry::Pose e0 = geometry::Pose::from_euler_zyx({0.02, -0.01, 0.0}, 0.087, 0.0, 0.0);
  mupf::TactileTracker tracker = s.tracker({true, true, mupf::MismatchFrame::root});
  mupf::MotionInput still;
  still.dt = 1.0;
  for (int k = 0; k < 40; ++k) tracker.match(s.contacts(e0 * s.t_vis), still);
  const std::uint64_t aux_steps = tracker.auxiliary().core().step_count();
  geometry::Pose d = geometry::Pose::identity();
  mupf::MotionInput step;
  step.dt = 1.0;
  step.displacement.position = geometry::Vector3(0.01, 0.0, 0.0);
  for (int k = 0; k < 8; ++k) {
    d = step.displacement * d;
    tracker.track(s.contacts(e0 * d * s.t_vis), step);
  }
  const geometry::Pose truth = d * s.t_vis;
  EXPECT_LT(position_error(tracker.estimate(), truth), 0.006);
  EXPECT_LT(geometry::rotation_angle_between(tracker.estimate().orientation, truth.orientation),
            0.03);
  // The root-frame correction is fixed at matching: the auxiliary filter no longer steps.
  EXPECT_EQ(tracker.auxiliary().core().step_count(), aux_steps);
}

TEST(TactileTracker, UncorrectedFollowsTheRawContactsAndReportsTheChosenEstimate) {
  TrackingScene s;
  const geometry::Pose off = geometry::Pose::from_euler_zyx({0.015, 0.0, 0.0}, 0.0, 0.0, 0.0);
  mupf::TactileTracker tracker = s.tracker({false, false, mupf::MismatchFrame::hand});
  EXPECT_EQ(tracker.estimate().position, s.t_vis.position);  // before the first step
  mupf::MotionInput still;
  still.dt = 1.0;
  EXPECT_THROW(tracker.match(s.contacts(s.t_vis), still), std::logic_error);
  for (int k = 0; k < 30; ++k) tracker.track(s.contacts(off * s.t_vis), still);
  EXPECT_FALSE(tracker.correction().known());
  EXPECT_LT(position_error(tracker.estimate(), off * s.t_vis), 0.006);  // touch wins
  EXPECT_EQ(tracker.estimate().position, tracker.main().map_estimate().position);
  EXPECT_EQ(tracker.last_points().size(), 3u);
}

// The README's claim for touch too: with the default tactile likelihood one stray contact (a
// finger on the table, a false contact 4 cm off the surface) cannot drag the estimate; the same
// tracking with a pure Gaussian likelihood (outlier probability 0) is dragged off by it.
TEST(TactileTracker, OneStrayContactCannotDragTheDefaultTactileLikelihood) {
  auto track_with = [](double outlier_probability) {
    TrackingScene s;
    s.cfg = mupf::FilterConfig{};
    s.cfg.particles = 60;
    s.cfg.process_noise << 1e-5, 1e-5, 1e-5, 1e-4, 1e-4, 1e-4;
    s.cfg.tactile.outlier_probability = outlier_probability;
    mupf::TactileTracker tracker = s.tracker({});
    mupf::MotionInput still;
    still.dt = 1.0;
    for (int k = 0; k < 20; ++k) {
      auto c = s.contacts(s.t_vis);
      c.push_back(s.t_vis.transform({0.0, 0.0, -0.0275 - 0.04}));  // 4 cm below the bottom face
      tracker.track(c, still);
    }
    return position_error(tracker.estimate(), s.t_vis);
  };
  const double robust = track_with(mupf::FilterConfig{}.tactile.outlier_probability);
  const double gaussian = track_with(0.0);
  std::printf("one stray contact: default %.1f mm, Gaussian %.1f mm\n", 1e3 * robust,
              1e3 * gaussian);
  EXPECT_LT(robust, 0.004);
  EXPECT_GT(gaussian, 0.008);
}

// Whether the hand pushes, and along which direction, is judged over the recent motion: steps
// that zig-zag ±60° about root x (what a push looks like through quantised encoders, 10 ms at a
// time) still get their noise along x, so the particles spread along the push and hardly across
// it; judged step by step (push_window 0) they spread across it as much.
TEST(TactileTracker, ThePushDirectionIsJudgedOverTheRecentMotion) {
  auto spread_across = [](double window) {
    TrackingScene s;
    s.cfg.particles = 200;
    s.cfg.process_noise << 1e-4, 1e-4, 1e-9, 1e-9, 1e-9, 1e-9;
    mupf::TactileTrackerOptions o;
    o.push_cross_noise_ratio = 0.01;
    o.push_window = window;
    mupf::TactileTracker tracker = s.tracker(o);
    const double a = 60.0 * std::acos(-1.0) / 180.0;
    for (int k = 0; k < 100; ++k) {
      mupf::MotionInput step;
      step.dt = 0.01;
      const double side = k % 2 ? 1.0 : -1.0;
      step.displacement.position = 0.0008 * geometry::Vector3(std::cos(a), side * std::sin(a), 0);
      tracker.track({}, step);  // prediction only
    }
    double mean = 0, var = 0;
    const auto& p = tracker.main().core().particles();
    for (const auto& q : p) mean += q.state.position.y() / p.size();
    for (const auto& q : p) var += std::pow(q.state.position.y() - mean, 2) / p.size();
    return std::sqrt(var);
  };
  const double windowed = spread_across(0.3), per_step = spread_across(0.0);
  EXPECT_LT(windowed, 0.4 * per_step) << windowed << " m against " << per_step << " m";
}
