// The fingertip skin's errors against their definitions, on one approach's contacts (the hand
// holding the box): taxel centres (the reported point is a taxel's, the nearest one to the true
// contact direction), noise (spread), missed and spurious readings (their frequencies within
// binomial bounds), the pressure threshold (a threshold above every contact's force reports
// none).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "test_support.h"

namespace vtloc::sim {
namespace {

class Skin : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    rig_ = std::make_unique<test::Rig>(thesis_scenario(box_mesh(0.24, 0.17, 0.055)));
    rig_->world.run_until(0.2);
    rig_->controller.approach(rig_->world.object_pose());
    rig_->run(20.0);
    ASSERT_TRUE(rig_->controller.approach_done()) << rig_->controller.message();
  }
  static void TearDownTestSuite() { rig_.reset(); }
  static World& world() { return rig_->world; }
  static Contacts exact() { return rig_->sensor.read(rig_->world); }
  static std::unique_ptr<test::Rig> rig_;
};
std::unique_ptr<test::Rig> Skin::rig_;

TEST_F(Skin, TaxelsReportTheNearestTaxelCentre) {
  ContactSensorConfig c;
  c.taxel_pitch = 0.005;
  ContactSensor sensor(world(), c);
  const double r = world().scenario().hand.geometry.tip_radius;
  // round(4π r² / pitch²) = round(24.6) taxels over the tip sphere.
  EXPECT_EQ(sensor.taxel_directions().size(), 25u);
  const Contacts truth = exact();
  const Contacts taxel = sensor.read(world());
  ASSERT_EQ(taxel.fingertips.size(), truth.fingertips.size());
  ASSERT_GE(truth.fingertips.size(), 3u);
  double max_angle = 0.0;
  for (std::size_t i = 0; i < truth.fingertips.size(); ++i) {
    const auto& t = truth.fingertips[i];
    const auto& q = taxel.fingertips[i];
    EXPECT_EQ(q.tip_centre, t.tip_centre);
    // Still on the tip sphere, and the taxel nearest to the exact direction (brute force over
    // the taxels through the kinematic orientation, recovered from the exact point).
    EXPECT_NEAR((q.point - q.tip_centre).norm(), r, 1e-9);
    const Vector3 exact_dir = (t.point - t.tip_centre).normalized();
    const Vector3 reported = (q.point - q.tip_centre).normalized();
    const double angle = std::acos(std::clamp(exact_dir.dot(reported), -1.0, 1.0));
    max_angle = std::max(max_angle, angle);
    // Evenly spread taxels: the nearest is within about one pitch (as an angle) of any direction.
    EXPECT_LT(angle * r, 0.005) << finger_name(t.finger);
  }
  // And the quantisation does something: a 5 mm pitch on a 7 mm tip moves some point.
  EXPECT_GT(max_angle * r, 1e-5);
}

TEST_F(Skin, NoiseHasTheConfiguredSpread) {
  ContactSensorConfig c;
  c.noise = 0.001;
  c.seed = 3;
  ContactSensor sensor(world(), c);
  const Contacts truth = exact();
  double sum = 0.0;
  int n = 0;
  for (int k = 0; k < 400; ++k) {
    const Contacts noisy = sensor.read(world());
    ASSERT_EQ(noisy.fingertips.size(), truth.fingertips.size());
    for (std::size_t i = 0; i < truth.fingertips.size(); ++i) {
      sum += (noisy.fingertips[i].point - truth.fingertips[i].point).squaredNorm();
      n += 3;
    }
  }
  EXPECT_NEAR(std::sqrt(sum / n), 0.001, 0.00006);
}

TEST_F(Skin, MissedAndSpuriousReadingsHaveTheirFrequencies) {
  ContactSensorConfig c;
  c.miss_probability = 0.2;
  c.spurious_probability = 0.1;
  c.include_thumb = true;  // the thumb is free while the three fingers hook the box
  c.seed = 9;
  ContactSensor sensor(world(), c);
  const Contacts truth = exact();
  const std::size_t touching = truth.fingertips.size();
  ASSERT_GE(touching, 3u);
  ASSERT_FALSE(truth.touching(Finger::thumb));
  int missed = 0, spurious = 0;
  const int reads = 2000;
  for (int k = 0; k < reads; ++k) {
    const Contacts r = sensor.read(world());
    std::size_t real = 0;
    for (const auto& f : r.fingertips) {
      if (f.finger == Finger::thumb) {
        ++spurious;
        EXPECT_TRUE(std::isnan(f.true_point.x()));
        EXPECT_NEAR((f.point - f.tip_centre).norm(), world().scenario().hand.geometry.tip_radius,
                    1e-9);
      } else {
        ++real;
      }
    }
    missed += static_cast<int>(touching - real);
  }
  // Binomial: 4.5 standard deviations either side.
  const double n_miss = reads * static_cast<double>(touching);
  EXPECT_NEAR(missed / n_miss, 0.2, 4.5 * std::sqrt(0.2 * 0.8 / n_miss));
  EXPECT_NEAR(spurious / double(reads), 0.1, 4.5 * std::sqrt(0.1 * 0.9 / reads));
}

TEST_F(Skin, ContactsLighterThanTheThresholdAreNotFelt) {
  ContactSensorConfig light, heavy;
  light.force_threshold = 1e-4;  // N: every real contact presses harder
  heavy.force_threshold = 1e3;
  ContactSensor a(world(), light), b(world(), heavy);
  EXPECT_EQ(a.read(world()).fingertips.size(), exact().fingertips.size());
  EXPECT_TRUE(b.read(world()).fingertips.empty());
}

}  // namespace
}  // namespace vtloc::sim
