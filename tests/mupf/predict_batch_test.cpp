// MeasurementModel::predict_batch: the proximity model's point-major batch gives bitwise the
// values of one predict() per pose (grid, exact and brute-force backends; queries inside and
// outside the grid; pose counts below and above the block size), the predictions are the closest
// surface points of an independent brute-force search, and the UKF correction through the batch
// equals the one through the pose-by-pose default.
#include <gtest/gtest.h>

#include <memory>
#include <random>
#include <stdexcept>
#include <vector>

#include "brute_force_backend.h"
#include "vtloc/geometry/exact_backend.h"
#include "vtloc/geometry/grid_backend.h"
#include "vtloc/geometry/primitives.h"
#include "vtloc/mupf/linear_gaussian_model.h"
#include "vtloc/mupf/pose_by_pose_model.h"
#include "vtloc/mupf/proximity_model.h"
#include "vtloc/mupf/ukf_update.h"

using namespace vtloc;

namespace {

geometry::Matrix6 random_spd6(std::mt19937& g, double scale) {
  std::normal_distribution<double> d;
  geometry::Matrix6 a;
  for (int i = 0; i < 36; ++i) a.data()[i] = d(g);
  return scale * (a * a.transpose() + 0.5 * geometry::Matrix6::Identity());
}

struct Backends {
  geometry::TriangleMesh mesh = geometry::make_box(0.24, 0.17, 0.055);
  std::shared_ptr<const geometry::ExactBackend> exact =
      std::make_shared<geometry::ExactBackend>(mesh);
  std::shared_ptr<const geometry::GridBackend> grid;
  std::shared_ptr<const test::BruteForceBackend> brute =
      std::make_shared<test::BruteForceBackend>(mesh);
  Backends() {
    geometry::GridOptions o;
    o.cell_size = 0.004;
    o.margin = 0.03;  // narrow: some sigma-point queries fall outside (exact fallback)
    grid = std::make_shared<geometry::GridBackend>(exact, o);
  }
};

// Root-frame points near the box's large faces at `pose`; with `far`, every 17th is far away.
std::vector<geometry::Vector3> cloud(const geometry::Pose& pose, int m, std::mt19937& g,
                                     bool far = true) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<geometry::Vector3> pts;
  for (int i = 0; i < m; ++i) {
    geometry::Vector3 p(0.12 * u(g), 0.085 * u(g), 0.0275 * (u(g) > 0 ? 1 : -1));
    p += 0.01 * geometry::Vector3(u(g), u(g), u(g));
    if (far && i % 17 == 0) p *= 3.0;  // outside the grid
    pts.push_back(pose.transform(p));
  }
  return pts;
}

std::vector<geometry::Pose> sigma_poses(const geometry::Pose& mean, const geometry::Matrix6& cov,
                                        int count) {
  const mupf::UnscentedTransform ut(6);
  const Eigen::Matrix<double, 6, 13> d = ut.pose_offsets(cov);
  std::vector<geometry::Pose> poses;
  for (int j = 0; j < count; ++j)
    poses.push_back(mean.oplus((1.0 + j / 13) * d.col(j % 13)));  // > 13: wider copies
  return poses;
}

}  // namespace

TEST(PredictBatch, ProximityBatchEqualsPredictBitwise) {
  const Backends be;
  std::mt19937 g(7);
  const geometry::Pose mean =
      geometry::Pose::from_euler_zyx(geometry::Vector3(0.3, -0.1, 0.2), 0.4, -0.3, 0.2);
  const std::vector<geometry::Vector3> pts = cloud(mean, 101, g);
  const std::vector<std::shared_ptr<const geometry::NearestPointBackend>> backends = {
      be.grid, be.exact, be.brute};
  int outside = 0;
  for (const auto& b : backends) {
    const mupf::ProximityModel model(b, pts, mupf::ProximityNoise{});
    for (int k : {1, 5, 13, 40, 500}) {  // 500 > the block of 416 queries: one point per block
      const auto poses = sigma_poses(mean, random_spd6(g, 1e-3), k);
      Eigen::MatrixXd batch(model.size(), k);
      model.predict_batch(poses, batch);
      Eigen::VectorXd one(model.size());
      for (int j = 0; j < k; ++j) {
        model.predict(poses[j], one);
        for (Eigen::Index r = 0; r < model.size(); ++r)
          ASSERT_EQ(batch(r, j), one[r])
              << b->name() << " k=" << k << " pose " << j << " row " << r;
      }
      if (b == be.grid) {
        for (const auto& x : poses)
          for (const auto& p : pts) outside += !be.grid->in_grid(x.inverse_transform(p));
      }
    }
  }
  EXPECT_GT(outside, 0);  // the exact fallback was exercised
}

TEST(PredictBatch, PredictionsAreBruteForceClosestPoints) {
  const Backends be;
  std::mt19937 g(8);
  const geometry::Pose mean =
      geometry::Pose::from_euler_zyx(geometry::Vector3(-0.2, 0.1, 0.4), -0.5, 0.2, 0.9);
  const std::vector<geometry::Vector3> pts = cloud(mean, 60, g);
  const auto poses = sigma_poses(mean, random_spd6(g, 1e-3), 13);
  const mupf::ProximityModel exact_model(be.exact, pts, mupf::ProximityNoise{});
  const mupf::ProximityModel grid_model(be.grid, pts, mupf::ProximityNoise{});
  Eigen::MatrixXd exact(exact_model.size(), 13), grid(grid_model.size(), 13);
  exact_model.predict_batch(poses, exact);
  grid_model.predict_batch(poses, grid);
  const double bound = be.grid->distance_error_bound();
  for (int j = 0; j < 13; ++j) {
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const geometry::Vector3 q = poses[j].inverse_transform(pts[i]);
      const geometry::ClosestPoint c = be.brute->closest(q);
      const geometry::Vector3 want = poses[j].transform(c.point);
      const auto row = 3 * static_cast<Eigen::Index>(i);
      // Exact: the same closest point (the box has a unique one almost everywhere).
      EXPECT_LT((exact.col(j).segment<3>(row) - want).norm(), 1e-9) << "pose " << j << " pt " << i;
      // Grid: its distance is within the stated bound of the true one.
      const double d_grid = (grid.col(j).segment<3>(row) - pts[i]).norm();
      EXPECT_NEAR(d_grid, std::sqrt(c.squared_distance), bound + 1e-9);
    }
  }
}

TEST(PredictBatch, DefaultBatchEqualsPredictAndShapesAreChecked) {
  std::mt19937 g(9);
  std::normal_distribution<double> d;
  Eigen::MatrixXd h(7, 6);
  for (int i = 0; i < h.size(); ++i) h.data()[i] = d(g);
  const mupf::LinearGaussianModel model(h, Eigen::VectorXd::Zero(7), 1e-3);
  const auto poses = sigma_poses(geometry::Pose(), random_spd6(g, 1e-2), 13);
  Eigen::MatrixXd batch(7, 13);
  model.predict_batch(poses, batch);
  Eigen::VectorXd one(7);
  for (int j = 0; j < 13; ++j) {
    model.predict(poses[j], one);
    EXPECT_EQ(batch.col(j), one);
    EXPECT_LT((one - h * mupf::tangent_coordinates(poses[j])).norm(), 1e-15);
  }
  Eigen::MatrixXd wrong(7, 12);
  EXPECT_THROW(model.predict_batch(poses, wrong), std::invalid_argument);
  const Backends be;
  const mupf::ProximityModel prox(be.grid, {geometry::Vector3(0.1, 0.0, 0.03)},
                                  mupf::ProximityNoise{});
  Eigen::MatrixXd wrong_rows(4, 13);
  EXPECT_THROW(prox.predict_batch(poses, wrong_rows), std::invalid_argument);
}

TEST(PredictBatch, UkfCorrectionThroughBatchEqualsPoseByPose) {
  const Backends be;
  std::mt19937 g(10);
  const geometry::Pose truth =
      geometry::Pose::from_euler_zyx(geometry::Vector3(0.1, 0.2, 0.3), 0.2, 0.1, -0.3);
  const std::vector<geometry::Vector3> pts = cloud(truth, 200, g, false);
  for (const auto& b :
       std::vector<std::shared_ptr<const geometry::NearestPointBackend>>{be.grid, be.exact}) {
    for (double robust : {0.0, 2.5}) {
      mupf::ProximityNoise noise;
      noise.robust_update_scale = robust;
      noise.outlier_probability = 0.05;
      const mupf::ProximityModel model(b, pts, noise);
      const mupf::PoseByPoseModel reference(model);
      mupf::PoseGaussian prior;
      prior.mean =
          truth.oplus((geometry::Vector6() << 0.01, -0.005, 0.004, 0.05, -0.03, 0.02).finished());
      prior.covariance = random_spd6(g, 1e-4);
      const mupf::UnscentedTransform ut(6);
      mupf::UkfWorkspace ws;
      const auto a = mupf::ukf_correct(prior, model, ut, ws);
      const auto c = mupf::ukf_correct(prior, reference, ut, ws);
      EXPECT_EQ(a.mean.position, c.mean.position) << b->name();
      EXPECT_EQ(a.mean.orientation.coeffs(), c.mean.orientation.coeffs()) << b->name();
      EXPECT_EQ(a.covariance, c.covariance) << b->name();
      EXPECT_GT(a.mean.ominus(prior.mean).norm(), 1e-4);  // the update did something
      // And it moved towards the truth.
      EXPECT_LT(a.mean.ominus(truth).norm(), prior.mean.ominus(truth).norm());
    }
  }
}
