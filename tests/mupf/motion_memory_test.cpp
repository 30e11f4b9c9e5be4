// Input integration (zero-order hold, skipped steps, rotation about a pivot), the per-step
// process noise, and the memory.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "vtloc/mupf/measurement_memory.h"
#include "vtloc/mupf/motion_model.h"
#include "vtloc/mupf/unscented_particle_filter.h"

using namespace vtloc;

TEST(InputAccumulator, ZeroOrderHoldAccumulatesAcrossSkippedSteps) {
  mupf::InputAccumulator acc;
  acc.set_velocity({0.1, 0.0, -0.2});
  acc.advance(0.01);
  acc.advance(0.02);  // a skipped step: no take() in between
  acc.set_velocity({0.0, 0.3, 0.0});
  acc.advance(0.05);
  const mupf::MotionInput u = acc.take();
  EXPECT_NEAR(u.dt, 0.08, 1e-15);
  EXPECT_LT((u.displacement.position - geometry::Vector3(0.003, 0.015, -0.006)).norm(), 1e-15);
  EXPECT_NEAR(
      geometry::rotation_angle_between(u.displacement.orientation, Eigen::Quaterniond::Identity()),
      0.0, 1e-15);
  const mupf::MotionInput empty = acc.take();  // reset after take
  EXPECT_EQ(empty.dt, 0.0);
  EXPECT_THROW(acc.advance(-1.0), std::invalid_argument);
}

TEST(InputAccumulator, AngularVelocityRotatesAboutThePivot) {
  mupf::InputAccumulator acc;
  const geometry::Vector3 pivot(1.0, 0.0, 0.0);
  acc.set_velocity(geometry::Vector3::Zero(), {0.0, 0.0, M_PI / 2}, pivot);
  for (int i = 0; i < 100; ++i) acc.advance(0.01);  // 1 s at 90°/s about z through the pivot
  const mupf::MotionInput u = acc.take();
  geometry::Pose object;  // object at the origin, identity orientation
  const geometry::Pose moved = mupf::apply_motion(object, u);
  EXPECT_LT((moved.position - geometry::Vector3(1.0, -1.0, 0.0)).norm(), 1e-12);
  EXPECT_NEAR(moved.euler_zyx()[0], M_PI / 2, 1e-12);
  EXPECT_LT((u.displacement.transform(pivot) - pivot).norm(), 1e-12);  // the pivot stays put
}

TEST(MeasurementMemory, BoundedAndMotionCompensated) {
  mupf::MeasurementMemory mem(mupf::MemoryMode::motion_compensated, 3);
  for (int k = 0; k < 5; ++k) mem.push({geometry::Vector3(k, 0, 0)}, mupf::Modality::tactile);
  ASSERT_EQ(mem.past().size(), 2u);  // W − 1 past sets
  EXPECT_EQ(mem.past().front().points[0].x(), 3.0);
  geometry::Pose shift;
  shift.position = {0, 0.5, 0};
  mem.apply_motion(shift);
  EXPECT_EQ(mem.past().back().points[0], geometry::Vector3(4, 0.5, 0));
  mupf::MeasurementMemory fixed(mupf::MemoryMode::static_object, 3);
  fixed.push({geometry::Vector3(1, 0, 0)}, mupf::Modality::visual);
  fixed.apply_motion(shift);
  EXPECT_EQ(fixed.past().back().points[0], geometry::Vector3(1, 0, 0));
  // A visual set keeps its camera, moved with it in the compensated mode only; a tactile set
  // has no free-space term even if one is given.
  mupf::FreeSpace camera;
  camera.signed_distance = [](const geometry::Vector3&) { return 1.0; };
  camera.viewpoint = {1, 0, 0};
  geometry::Pose turn = geometry::Pose::from_euler_zyx({0, 0, 0.1}, std::numbers::pi / 2, 0, 0);
  mupf::MeasurementMemory seen(mupf::MemoryMode::motion_compensated, 3);
  seen.push({geometry::Vector3(0, 0, 0)}, mupf::Modality::visual, camera);
  seen.push({geometry::Vector3(0, 0, 0)}, mupf::Modality::tactile, camera);
  EXPECT_FALSE(seen.past().back().free_space);
  seen.apply_motion(turn);
  EXPECT_LT((seen.past().front().free_space.viewpoint - geometry::Vector3(0, 1, 0.1)).norm(),
            1e-12);
  fixed.push({geometry::Vector3(1, 0, 0)}, mupf::Modality::visual, camera);
  fixed.apply_motion(turn);
  EXPECT_EQ(fixed.past().back().free_space.viewpoint, geometry::Vector3(1, 0, 0));
  mupf::MeasurementMemory off(mupf::MemoryMode::off, 3);
  off.push({geometry::Vector3(1, 0, 0)}, mupf::Modality::visual);
  EXPECT_TRUE(off.past().empty());
  EXPECT_THROW(mupf::MeasurementMemory(mupf::MemoryMode::static_object, 0), std::invalid_argument);
}

// A per-step process noise (MotionInput::process_noise) replaces the configured diagonal Q: in a
// prediction-only step from particles at one pose, the sample covariance of the drawn positions
// is that Q·Δt (anisotropic and correlated here), not the configured one.
TEST(ProcessNoise, PerStepOverrideIsTheDrawnCovariance) {
  mupf::FilterConfig config;
  config.particles = 20000;
  config.correction = false;
  config.compute_map = false;  // the Saha MAP is O(N²): not what this test is about
  config.process_noise << 1e-2, 1e-2, 1e-2, 1e-2, 1e-2, 1e-2;  // what must NOT be drawn
  mupf::UnscentedParticleFilter filter(config);
  filter.initialise(mupf::ParticleSet(config.particles));
  // Along the direction (cos 30°, sin 30°): 4e-4 m²/s, across it 4e-6 m²/s; z 1e-6.
  const double c = std::cos(M_PI / 6), s = std::sin(M_PI / 6);
  Eigen::Matrix2d r;
  r << c, -s, s, c;
  geometry::Matrix6 q = geometry::Matrix6::Zero();
  q.topLeftCorner<2, 2>() = r * Eigen::Vector2d(4e-4, 4e-6).asDiagonal() * r.transpose();
  q(2, 2) = 1e-6;
  q.bottomRightCorner<3, 3>() = 1e-6 * Eigen::Matrix3d::Identity();
  mupf::MotionInput input;
  input.dt = 0.5;
  input.process_noise = q;
  filter.step(nullptr, {}, input);
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const mupf::Particle& p : filter.particles())
    cov += p.state.position * p.state.position.transpose();
  cov /= static_cast<double>(filter.particles().size());
  const Eigen::Matrix3d want = 0.5 * q.topLeftCorner<3, 3>();
  // Sample variances of 20000 draws: relative standard error sqrt(2/N) = 1 %; 5 % is > 4 sigma.
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(cov(i, i), want(i, i), 0.05 * want(i, i)) << i;
  // The along/across split: the variance across the direction is 100× smaller than along it.
  const Eigen::Vector2d along(c, s), across(-s, c);
  const Eigen::Matrix2d cxy = cov.topLeftCorner<2, 2>();
  EXPECT_NEAR(along.dot(cxy * along), 2e-4, 1e-5);
  EXPECT_NEAR(across.dot(cxy * across), 2e-6, 1.5e-7);

  geometry::Matrix6 asymmetric = q;
  asymmetric(0, 1) += 1e-4;
  input.process_noise = asymmetric;
  EXPECT_THROW(filter.step(nullptr, {}, input), std::invalid_argument);
}

// Perturbations move with the motion: f(x ⊕ δ) = f(x) ⊕ Aδ exactly, A = tangent_transport(u).
TEST(TangentTransport, PerturbationsMoveWithTheDisplacement) {
  const mupf::MotionInput u{mupf::rigid_motion({0.02, -0.01, 0.005}, {0.3, -0.2, 1.1}, {0.4, 0, 0}),
                            0.1, std::nullopt};
  const geometry::Pose x = geometry::Pose::from_euler_zyx({0.4, 0.1, -0.05}, 2.1, 0.2, -0.3);
  const geometry::Matrix6 a = mupf::tangent_transport(u);
  for (int k = 0; k < 5; ++k) {
    const geometry::Vector6 d = 0.1 * geometry::Vector6::Random();
    const geometry::Pose lhs = mupf::apply_motion(x.oplus(d), u);
    const geometry::Pose rhs = mupf::apply_motion(x, u).oplus(a * d);
    EXPECT_LT((lhs.position - rhs.position).norm(), 1e-12);
    EXPECT_LT(geometry::rotation_angle_between(lhs.orientation, rhs.orientation), 1e-12);
  }
}

// A carried covariance is rotated with the motion: after a quarter turn about z (through a
// pivot), P⁻ = A P Aᵀ + QΔt, worked out by hand: x ← −y, y ← x, z ← z for both the translation
// and the rotation vector.
TEST(TangentTransport, CarriedCovarianceTurnsWithTheMotion) {
  mupf::FilterConfig config;
  config.particles = 3;
  config.correction = false;
  config.carry_covariance = true;
  config.compute_map = false;
  config.process_noise.setConstant(1e-6);
  mupf::UnscentedParticleFilter filter(config);
  mupf::ParticleSet set(3);
  geometry::Matrix6 p = geometry::Matrix6::Zero();
  p.diagonal() << 1e-4, 4e-4, 9e-4, 16e-4, 25e-4, 36e-4;
  p(0, 2) = p(2, 0) = 2e-4;  // x–z correlation: becomes y–z
  p(3, 4) = p(4, 3) = 3e-4;  // rotation x–y correlation: changes sign
  for (auto& particle : set) particle.covariance = p;
  filter.initialise(set);
  mupf::MotionInput u;
  u.displacement = mupf::rigid_motion({0.01, 0, 0}, {0, 0, M_PI / 2}, {0.3, 0.1, 0});
  u.dt = 1.0;
  filter.step(nullptr, {}, u);
  geometry::Matrix6 want = geometry::Matrix6::Zero();
  want.diagonal() << 4e-4, 1e-4, 9e-4, 25e-4, 16e-4, 36e-4;
  want(1, 2) = want(2, 1) = 2e-4;
  want(3, 4) = want(4, 3) = -3e-4;
  want.diagonal().array() += 1e-6;  // QΔt
  for (const mupf::Particle& particle : filter.particles())
    EXPECT_LT((particle.covariance - want).cwiseAbs().maxCoeff(), 1e-15) << particle.covariance;
}
