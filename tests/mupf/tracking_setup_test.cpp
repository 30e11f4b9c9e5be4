// The one tracking assembly (tracking_setup.h): the push-aligned process noise against its
// closed form, the tracker applying it to pure translations only (measured on the spread of the
// predicted particles), and the tracking filter's settings over the measurement model.
#include "vtloc/mupf/tracking_setup.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "brute_force_backend.h"
#include "vtloc/geometry/primitives.h"

using namespace vtloc;

namespace {

mupf::MotionInput translation(const geometry::Vector3& d, double dt) {
  mupf::MotionInput u;
  u.displacement.position = d;
  u.dt = dt;
  return u;
}

}  // namespace

TEST(TrackingSetup, PushAlignedNoiseHasItsClosedForm) {
  geometry::Vector6 q;
  q << 4e-4, 4e-4, 1e-9, 2e-9, 3e-9, 1e-2;
  const double r = 0.01;
  // Along (1, 1)/√2: Q_xy = q/2 · [[1 + r, 1 − r], [1 − r, 1 + r]]; the vertical part of the
  // motion does not tilt the direction.
  const auto out = mupf::push_aligned_noise(q, r, translation({0.003, 0.003, 0.002}, 0.01));
  ASSERT_TRUE(out.has_value());
  EXPECT_NEAR((*out)(0, 0), q[0] / 2 * (1 + r), 1e-15);
  EXPECT_NEAR((*out)(1, 1), q[0] / 2 * (1 + r), 1e-15);
  EXPECT_NEAR((*out)(0, 1), q[0] / 2 * (1 - r), 1e-15);
  EXPECT_NEAR((*out)(1, 0), q[0] / 2 * (1 - r), 1e-15);
  for (int i = 2; i < 6; ++i) EXPECT_DOUBLE_EQ((*out)(i, i), q[i]) << i;
  EXPECT_DOUBLE_EQ((*out)(0, 2), 0.0);
  EXPECT_DOUBLE_EQ((*out)(5, 0), 0.0);
  // Along x: the across variance is r·q on y exactly.
  const auto x = mupf::push_aligned_noise(q, r, translation({-0.01, 0, 0}, 0.01));
  ASSERT_TRUE(x.has_value());
  EXPECT_NEAR((*x)(0, 0), q[0], 1e-15);
  EXPECT_NEAR((*x)(1, 1), r * q[0], 1e-15);
  // Measured encoders turn a little while pushing: below kMaxPushTurnRate it is still a push.
  mupf::MotionInput jitter = translation({-0.01, 0, 0}, 0.01);
  jitter.displacement.orientation = Eigen::AngleAxisd(1e-6, geometry::Vector3::UnitZ());
  EXPECT_TRUE(mupf::push_aligned_noise(q, r, jitter).has_value());
  // Not a push: a turn, no horizontal motion, or the isotropic ratio.
  mupf::MotionInput turn = translation({0.01, 0, 0}, 0.01);
  turn.displacement.orientation = Eigen::AngleAxisd(0.01, geometry::Vector3::UnitZ());
  EXPECT_FALSE(mupf::push_aligned_noise(q, r, turn).has_value());
  EXPECT_FALSE(mupf::push_aligned_noise(q, r, translation({0, 0, 0.01}, 0.01)).has_value());
  EXPECT_FALSE(mupf::push_aligned_noise(q, r, translation({0, 0, 0}, 0.01)).has_value());
  EXPECT_FALSE(mupf::push_aligned_noise(q, 1.0, translation({0.01, 0, 0}, 0.01)).has_value());
}

TEST(TrackingSetup, TheTrackerAlignsTheNoiseOfAPushAndNotOfATurn) {
  auto backend = std::make_shared<test::BruteForceBackend>(geometry::make_box(0.24, 0.17, 0.055));
  mupf::FilterConfig model;
  model.correction = false;  // prediction only: the particles spread by Q alone
  mupf::TrackingSetup t;
  t.particles = 2000;
  t.start_position_sigma = 1e-9;
  t.start_rotation_sigma = 1e-9;
  t.process_noise << 1e-4, 1e-4, 1e-9, 1e-9, 1e-9, 1e-9;
  t.push_cross_noise_ratio = 0.01;
  t.resample_threshold = 0.0;
  const geometry::Pose start = geometry::Pose::identity();
  // Variances along x and y of the particles after one step of 1 s with input `u`.
  auto spread = [&](const mupf::MotionInput& u) {
    mupf::TactileTracker tracker = mupf::make_tactile_tracker(model, t, {}, backend, start, false);
    tracker.track({}, u);
    geometry::Vector3 mean = geometry::Vector3::Zero();
    const auto& set = tracker.main().core().particles();
    for (const auto& p : set) mean += p.state.position;
    mean /= static_cast<double>(set.size());
    double vx = 0, vy = 0;
    for (const auto& p : set) {
      vx += std::pow(p.state.position.x() - mean.x(), 2);
      vy += std::pow(p.state.position.y() - mean.y(), 2);
    }
    return std::pair{vx / set.size(), vy / set.size()};
  };
  const auto [push_x, push_y] = spread(translation({0.1, 0, 0}, 1.0));
  EXPECT_NEAR(push_x, 1e-4, 1e-5);  // 2000 samples: ±3.2 % (1σ) on a variance
  EXPECT_NEAR(push_y, 1e-6, 1e-7);
  mupf::MotionInput turn = translation({0.1, 0, 0}, 1.0);
  turn.displacement.orientation = Eigen::AngleAxisd(0.1, geometry::Vector3::UnitZ());
  const auto [turn_x, turn_y] = spread(turn);
  EXPECT_NEAR(turn_x, 1e-4, 1e-5);
  EXPECT_NEAR(turn_y, 1e-4, 1e-5);
}

TEST(TrackingSetup, TrackingTakesTheModelAndReplacesTheSchedule) {
  mupf::FilterConfig model;
  model.tactile.sigma = 0.0042;
  model.seed = 77;
  model.burn_in_steps = 9;
  model.resample_min_step = 10;
  model.memory = mupf::MemoryMode::static_object;
  model.memory_window = 4;
  mupf::TrackingSetup t;
  t.particles = 123;
  t.resample_threshold = 0.3;
  const mupf::FilterConfig c = mupf::tracking_filter_config(model, t);
  EXPECT_EQ(c.particles, 123);
  EXPECT_EQ(c.seed, 77u);
  EXPECT_DOUBLE_EQ(c.tactile.sigma, 0.0042);
  EXPECT_EQ(c.process_noise, t.process_noise);
  EXPECT_DOUBLE_EQ(c.resample_threshold, 0.3);
  EXPECT_EQ(c.burn_in_steps, 0);
  EXPECT_EQ(c.resample_min_step, 0);
  EXPECT_EQ(c.memory, mupf::MemoryMode::off);
}
